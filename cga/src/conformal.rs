//! CGA motors as a [`ConformalAlgebra`]: the primitives of [`crate::primitives`] as its associated
//! types, with the generated kernels for every product the conformal tasks take.

use crate::generated::{vector_op_bivector, vector_op_trivector, BLADE_NAMES, OUTER_TERMS_BY_GRADE};
use crate::motor::Motor;
use crate::multivector::Multivector;
use crate::primitives::{Circle, Line, Plane, Point, PointPair, Sphere};
use cdts_algebra::RigidMotion as _;
use cdts_algebra::{lit, AlgebraError, ConformalAlgebra, RoundReading, Scalar, SimilarityAlgebra};
use nalgebra::Vector3;

/// The blades of one grade, in ascending bitmask order.
fn blades_of_grade(grade: u32) -> impl Iterator<Item = usize> {
    (0..32usize).filter(move |b| b.count_ones() == grade)
}

impl<T: Scalar> ConformalAlgebra for Motor<T> {
    type Point = Point<T>;
    type PointPair = PointPair<T>;
    type Line = Line<T>;
    type Circle = Circle<T>;
    type Plane = Plane<T>;
    type Sphere = Sphere<T>;
    type Multivector = Multivector<T>;

    #[inline]
    fn point(x: &Vector3<T>) -> Point<T> {
        Point::new(x)
    }

    fn line(point: &Vector3<T>, direction: &Vector3<T>) -> Result<Line<T>, AlgebraError> {
        Line::from_point_direction(point, direction)
    }

    #[inline]
    fn inner(a: &Point<T>, b: &Point<T>) -> T {
        a.inner(b)
    }

    #[inline]
    fn wedge(a: &Point<T>, b: &Point<T>) -> PointPair<T> {
        a.wedge(b)
    }

    #[inline]
    fn wedge_point_pair(x: &Point<T>, pair: &PointPair<T>) -> Circle<T> {
        Circle { c: vector_op_bivector(&x.c, &pair.c) }
    }

    #[inline]
    fn wedge_point_circle(x: &Point<T>, circle: &Circle<T>) -> Sphere<T> {
        Sphere { c: vector_op_trivector(&x.c, &circle.c) }
    }

    fn squared_radius_rate(x: &Multivector<T>, dx: &Multivector<T>) -> Option<(T, T)> {
        RadiusParts::of(x).map(|r| (r.value(), r.rate(dx)))
    }

    fn round_center_rate(x: &Multivector<T>, dx: &Multivector<T>) -> Option<(Vector3<T>, Vector3<T>)> {
        CenterParts::of(x).map(|c| (c.value(), c.rate(x, dx)))
    }

    fn circle_normal_rate(x: &Multivector<T>, dx: &Multivector<T>) -> (Vector3<T>, Vector3<T>) {
        (carrier_normal(x), carrier_normal(dx))
    }

    /// The parts that depend on `X` alone (`CenterParts`, `RadiusParts`) once; per direction
    /// a few products whose left operand is a single blade or a sparse one.
    fn round_rates(
        x: &Multivector<T>,
        circle: bool,
        directions: &[Multivector<T>],
        rates: &mut [RoundReading<T>],
    ) -> Option<RoundReading<T>> {
        let (center, radius) = (CenterParts::of(x)?, RadiusParts::of(x)?);
        let normal = |m: &Multivector<T>| if circle { carrier_normal(m) } else { Vector3::zeros() };
        for (dx, out) in directions.iter().zip(rates.iter_mut()) {
            *out = RoundReading { center: center.rate(x, dx), squared_radius: radius.rate(dx), normal: normal(dx) };
        }
        Some(RoundReading { center: center.value(), squared_radius: radius.value(), normal: normal(x) })
    }

    fn dual_contraction(y: &Multivector<T>, x: &Multivector<T>, grade: u32, out: &mut [T]) {
        let e = y.dual().left_contraction(x);
        for (o, blade) in out.iter_mut().zip(blades_of_grade(grade.saturating_sub(1))) {
            *o = e.c[blade];
        }
    }

    #[inline]
    fn line_commutator(a: &Line<T>, b: &Line<T>) -> PointPair<T> {
        a.commutator(b)
    }

    /// [`Motor::velocity_bivector`].
    #[inline]
    fn velocity_bivector(m: &Self, rate: &Self) -> PointPair<T> {
        m.velocity_bivector(rate)
    }

    fn outer_grade(a: &Multivector<T>, b: &Multivector<T>, grade: u32, out: &mut [T]) {
        // Only the terms landing in `grade` (the full wedge would walk all 243).
        let mut e = Multivector::<T>::zero();
        for &(i, j, k, coef) in OUTER_TERMS_BY_GRADE.get(grade as usize).copied().unwrap_or(&[]) {
            let (x, y) = (a.c[i as usize], b.c[j as usize]);
            if x != T::zero() && y != T::zero() {
                e.c[k as usize] += x * y * lit::<T>(coef);
            }
        }
        for (o, blade) in out.iter_mut().zip(blades_of_grade(grade)) {
            *o = e.c[blade];
        }
    }

    fn grade_basis(grade: u32) -> Vec<String> {
        blades_of_grade(grade).map(|b| BLADE_NAMES[b].to_string()).collect()
    }
}

/// The parts of a round's centre `X e∞ X` that depend on `X` alone: `X e∞`, and the point's
/// weight (its `e0` coefficient) and Euclidean part.
struct CenterParts<T: Scalar> {
    x_infinity: Multivector<T>,
    weight: T,
    euclidean: Vector3<T>,
}

fn euclidean<T: Scalar>(m: &Multivector<T>) -> Vector3<T> {
    Vector3::new(m.c[2], m.c[4], m.c[8])
}

impl<T: Scalar> CenterParts<T> {
    /// `None` for a flat, whose centre is at infinity (weight zero), or NaN.
    fn of(x: &Multivector<T>) -> Option<Self> {
        let x_infinity = x.geometric(&Multivector::blade(16));
        let c = x_infinity.geometric(x);
        let weight = c.c[1];
        (weight != T::zero() && weight.is_finite()).then(|| CenterParts {
            x_infinity,
            weight,
            euclidean: euclidean(&c),
        })
    }

    fn value(&self) -> Vector3<T> {
        self.euclidean / self.weight
    }

    /// Along `dx`: `d(X e∞ X) = dX e∞ X + X e∞ dX`, then the quotient rule of the position.
    fn rate(&self, x: &Multivector<T>, dx: &Multivector<T>) -> Vector3<T> {
        let dc = dx.geometric(&Multivector::blade(16)).geometric(x) + self.x_infinity.geometric(dx);
        let w = self.weight;
        (euclidean(&dc) * w - self.euclidean * dc.c[1]) / (w * w)
    }
}

/// The parts of `ρ² = -⟨X X̃⟩ / ⟨(e∞⌋X)(e∞⌋X)~⟩` that depend on `X` alone.
struct RadiusParts<T: Scalar> {
    reverse: Multivector<T>,
    contracted_reverse: Multivector<T>,
    numerator: T,
    denominator: T,
}

impl<T: Scalar> RadiusParts<T> {
    /// `None` for a flat (the denominator vanishes) or NaN.
    fn of(x: &Multivector<T>) -> Option<Self> {
        let reverse = x.reverse();
        let e = Multivector::blade(16).left_contraction(x);
        let contracted_reverse = e.reverse();
        let (n, d) = (x.geometric(&reverse).scalar(), e.geometric(&contracted_reverse).scalar());
        let flat = d.abs() <= lit::<T>(1e-300) * n.abs().max(T::one()) || !d.is_finite();
        (!flat).then_some(RadiusParts { reverse, contracted_reverse, numerator: n, denominator: d })
    }

    fn value(&self) -> T {
        -self.numerator / self.denominator
    }

    /// Along `dx` (`⟨A B̃⟩` is symmetric: `d⟨X X̃⟩ = 2⟨dX X̃⟩`).
    fn rate(&self, dx: &Multivector<T>) -> T {
        let two = lit::<T>(2.0);
        let dn = two * dx.geometric(&self.reverse).scalar();
        let dd = two * Multivector::blade(16).left_contraction(dx).geometric(&self.contracted_reverse).scalar();
        let (n, d) = (self.numerator, self.denominator);
        -(dn * d - n * dd) / (d * d)
    }
}

/// The Euclidean part of `(X ∧ e∞)*`, negated: for `X1 ∧ X2 ∧ X3` along `(x2 - x1) × (x3 - x1)`.
fn carrier_normal<T: Scalar>(m: &Multivector<T>) -> Vector3<T> {
    -euclidean(&m.outer(&Multivector::blade(16)).dual())
}

/// Blade `e0i`, the dilators' bivector.
const E0I: usize = 17;

impl<T: Scalar> SimilarityAlgebra for Motor<T> {
    fn dilator(half_log_scale: T) -> Multivector<T> {
        let mut d = Multivector::scalar_value(half_log_scale.cosh());
        d.c[E0I] = half_log_scale.sinh();
        d
    }

    /// The rotation's blades commute with `e0i`; `D e_ki D̃ = s e_ki` and `D e123i D̃ = s e123i`
    /// (checked against the sandwich in the tests).
    fn conjugate_by_dilator(m: &Self, half_log_scale: T) -> Self {
        let s = (half_log_scale * lit::<T>(2.0)).exp();
        let mut c = m.c;
        c[4..].iter_mut().for_each(|x| *x *= s);
        Motor { c }
    }

    fn versor(m: &Self, half_log_scale: T) -> Multivector<T> {
        m.to_multivector().geometric(&Self::dilator(half_log_scale))
    }

    fn factor_versor(v: &Multivector<T>) -> Result<(Self, T), AlgebraError> {
        if v.c.iter().any(|x| !x.is_finite()) {
            return Err(AlgebraError::NonFinite { operation: "similarity from a versor" });
        }
        let moved = Multivector::<T>::blade(16).sandwich_by(v);
        let s = moved.c[16];
        let tolerance = lit::<T>(cdts_algebra::canonical::unit_tolerance::<T>());
        let off = (moved - Multivector::blade(16) * s).amax();
        if s.partial_cmp(&T::zero()) != Some(std::cmp::Ordering::Greater) || off > tolerance * s {
            return Err(AlgebraError::Degenerate {
                what: "similarity from a versor: V e∞ Ṽ is not a positive multiple of e∞",
            });
        }
        let mu = s.ln() * lit::<T>(0.5);
        let rest = v.geometric(&Self::dilator(-mu));
        let m = Motor::from_multivector(&rest);
        if (rest - m.to_multivector()).amax() > tolerance || !m.is_unit(tolerance) {
            return Err(AlgebraError::Degenerate { what: "similarity from a versor: V D(-μ) is not a unit motor" });
        }
        Ok((m, mu))
    }
}
