//! CGA motors as a [`ConformalAlgebra`]: the primitives of [`crate::primitives`] as its associated
//! types, with the generated kernels for every product the conformal tasks take.

use crate::generated::{vector_op_bivector, vector_op_trivector, BLADE_NAMES, OUTER_TERMS_BY_GRADE};
use crate::motor::Motor;
use crate::multivector::Multivector;
use crate::primitives::{Circle, Line, Plane, Point, PointPair, Sphere};
use cdts_algebra::{lit, AlgebraError, ConformalAlgebra, Scalar};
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
        let infinity = Point { c: [T::zero(), T::zero(), T::zero(), T::zero(), T::one()] }.to_multivector();
        let (e, de) = (infinity.left_contraction(x), infinity.left_contraction(dx));
        let (n, d) = (x.geometric(&x.reverse()).scalar(), e.geometric(&e.reverse()).scalar());
        // ⟨A B̃⟩ is symmetric: d⟨X X̃⟩ = 2⟨dX X̃⟩.
        let two = lit::<T>(2.0);
        let (dn, dd) = (two * dx.geometric(&x.reverse()).scalar(), two * de.geometric(&e.reverse()).scalar());
        // A flat (or NaN): no radius.
        if d.abs() <= lit::<T>(1e-300) * n.abs().max(T::one()) || !d.is_finite() {
            return None;
        }
        Some((-n / d, -(dn * d - n * dd) / (d * d)))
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
