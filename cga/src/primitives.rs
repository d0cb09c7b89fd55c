//! Geometric primitives in outer-product (OPNS) form: point, point pair, line, circle, plane,
//! sphere, each a graded container with constructors, extraction and the motor sandwich.

use crate::generated::*;
use crate::motor::Motor;
use crate::multivector::Multivector;
use cdts_algebra::{lit, AlgebraError, ConformalPrimitive, RigidMotion, Scalar};
use nalgebra::Vector3;

/// What CGA's primitives offer beyond [`ConformalPrimitive`] (coefficients, the motion
/// `M X M̃` by a motor, the commutator with a point pair, the multivector): conversion from the
/// general multivector, their blades, and incidence tests.
pub trait Primitive<T: Scalar>: ConformalPrimitive<Motor<T>> {
    /// The part of `m` on this primitive's blades.
    fn from_multivector(m: &Multivector<T>) -> Self;
    /// The derivative of `X' = M X M̃` along a motor velocity `Ṁ` (paper eq. 13's
    /// `Ṁ X M̃ + M X Ṁ~`), from `X'` itself and the velocity bivector `Ξ = Ṁ M̃`
    /// ([`Motor::velocity_bivector`]): `Ξ X' - X' Ξ = -2 X' × Ξ`, one commutator instead of four
    /// products.
    #[inline]
    fn moved_rate(moved: &Self, velocity: &PointPair<T>) -> Self {
        let mut out = moved.commutator_with_point_pair(velocity);
        out.coefficients_mut().iter_mut().for_each(|x| *x *= lit::<T>(-2.0));
        out
    }
    /// The blade bitmasks of the coefficients.
    fn blades() -> &'static [u8];
    /// The outer product `X ∧ self` with a point: zero iff the point lies on the primitive.
    fn outer_with_point(&self, x: &Point<T>) -> Multivector<T> {
        x.to_multivector().outer(&self.to_multivector())
    }
    /// `max |X ∧ self|`.
    fn incidence(&self, x: &Point<T>) -> T {
        self.outer_with_point(x).amax()
    }
}

macro_rules! primitive {
    ($(#[$doc:meta])* $name:ident, $n:literal, $blades:ident, $grade:literal, $left:ident, $right:ident, $cp:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct $name<T: Scalar> {
            /// Coefficients on the blades of this grade, in canonical (ascending bitmask) order.
            pub c: [T; $n],
        }

        impl<T: Scalar> $name<T> {
            /// The blade bitmasks of the coefficients.
            pub const BLADES: [u8; $n] = $blades;

            /// Names of the coefficients' blades, in order.
            pub fn basis() -> [&'static str; $n] {
                core::array::from_fn(|i| BLADE_NAMES[$blades[i] as usize])
            }

            /// This primitive scaled by `s` (the same geometric object for `s ≠ 0`).
            pub fn scaled(&self, s: T) -> Self {
                $name { c: self.c.map(|x| x * s) }
            }
        }

        impl<T: Scalar> $name<T> {
            /// As a general multivector.
            pub fn to_multivector(&self) -> Multivector<T> {
                Multivector::from_blades(&$blades, &self.c)
            }

            /// `M X M̃`.
            #[inline]
            pub fn transform(&self, motor: &Motor<T>) -> Self {
                self.between(motor, motor)
            }

            /// `A X B̃` for two motor-shaped elements (the terms of eq. 13's `J X M̃ + M X J̃`).
            #[inline]
            pub fn between(&self, left: &Motor<T>, right: &Motor<T>) -> Self {
                let mx = $left(&left.c, &self.c);
                $name { c: $right(&mx, &right.reverse().c) }
            }

            /// The commutator `self × P = ½(self P - P self)` with a point pair
            /// (grade-preserving): zero when both points of `P` lie on `self` (paper eq. 19).
            #[inline]
            pub fn commutator_with_point_pair(&self, pair: &PointPair<T>) -> Self {
                $name { c: $cp(&self.c, &pair.c) }
            }
        }

        impl<T: Scalar> ConformalPrimitive<Motor<T>> for $name<T> {
            const GRADE: u32 = $grade;
            fn zero() -> Self {
                $name { c: [T::zero(); $n] }
            }
            fn basis() -> Vec<String> {
                $name::<T>::basis().iter().map(|s| s.to_string()).collect()
            }
            fn coefficients(&self) -> &[T] {
                &self.c
            }
            fn coefficients_mut(&mut self) -> &mut [T] {
                &mut self.c
            }
            #[inline]
            fn between(&self, left: &Motor<T>, right: &Motor<T>) -> Self {
                $name::between(self, left, right)
            }
            #[inline]
            fn commutator_with_point_pair(&self, pair: &PointPair<T>) -> Self {
                $name::commutator_with_point_pair(self, pair)
            }
            fn to_multivector(&self) -> Multivector<T> {
                $name::to_multivector(self)
            }
            /// `D e0 D̃ = e0 / s`, `D ei D̃ = s ei` and `D ek D̃ = ek` (the dilator commutes with
            /// the Euclidean vectors), so each blade scales by `s` to the power (has `ei`) -
            /// (has `e0`); checked against the sandwich by the dilator in the tests.
            fn dilated(&self, half_log_scale: T) -> Self {
                let s = (half_log_scale * lit::<T>(2.0)).exp();
                let mut c = self.c;
                for (x, &blade) in c.iter_mut().zip($blades.iter()) {
                    match (blade & 1 != 0, blade & 16 != 0) {
                        (true, false) => *x /= s,
                        (false, true) => *x *= s,
                        _ => {}
                    }
                }
                $name { c }
            }
        }

        impl<T: Scalar> Primitive<T> for $name<T> {
            fn from_multivector(m: &Multivector<T>) -> Self {
                $name { c: m.to_blades(&$blades) }
            }
            fn blades() -> &'static [u8] {
                &$blades
            }
        }
    };
}

primitive!(
    /// A point `X = e0 + x + ½|x|² ei`, coefficients `[e0, e1, e2, e3, ei]`.
    Point, 5, VECTOR_BLADES, 1, motor_gp_vector, odd_gp_motor_to_vector, vector_cp_bivector
);
primitive!(
    /// A point pair `X1 ∧ X2`, coefficients `[e01, e02, e12, e03, e13, e23, e0i, e1i, e2i, e3i]`.
    PointPair, 10, BIVECTOR_BLADES, 2, motor_gp_bivector, even_gp_motor_to_bivector, bivector_cp_bivector
);
primitive!(
    /// A line `X1 ∧ X2 ∧ ei` (stored as a full trivector; only the six blades with `ei` and not
    /// both `e0` ... are non-zero).
    Line, 10, TRIVECTOR_BLADES, 3, motor_gp_trivector, odd_gp_motor_to_trivector, trivector_cp_bivector
);
primitive!(
    /// A circle `X1 ∧ X2 ∧ X3`, a trivector.
    Circle, 10, TRIVECTOR_BLADES, 3, motor_gp_trivector, odd_gp_motor_to_trivector, trivector_cp_bivector
);
primitive!(
    /// A plane `X1 ∧ X2 ∧ X3 ∧ ei`, a quadvector (coefficients `[e0123, e012i, e013i, e023i, e123i]`).
    Plane, 5, QUADVECTOR_BLADES, 4, motor_gp_quadvector, even_gp_motor_to_quadvector, quadvector_cp_bivector
);
primitive!(
    /// A sphere `X1 ∧ X2 ∧ X3 ∧ X4`, a quadvector.
    Sphere, 5, QUADVECTOR_BLADES, 4, motor_gp_quadvector, even_gp_motor_to_quadvector, quadvector_cp_bivector
);

/// `x` is finite and clearly above zero (false for NaN).
fn positive<T: Scalar>(x: T) -> bool {
    x.is_finite() && x > lit::<T>(1e-300)
}

fn finite3<T: Scalar>(v: &Vector3<T>) -> bool {
    v.iter().all(|x| x.is_finite())
}

impl<T: Scalar> Point<T> {
    /// The point at position `x`.
    #[inline]
    pub fn new(x: &Vector3<T>) -> Self {
        Point { c: [T::one(), x.x, x.y, x.z, x.norm_squared() * lit::<T>(0.5)] }
    }

    /// The origin `e0`.
    pub fn origin() -> Self {
        Self::new(&Vector3::zeros())
    }

    /// The position of a normalized point (`e0` coefficient 1).
    #[inline]
    pub fn position(&self) -> Vector3<T> {
        Vector3::new(self.c[1], self.c[2], self.c[3]) / self.c[0]
    }

    /// The position of a finite point of any weight; an error for a point at infinity.
    pub fn try_position(&self) -> Result<Vector3<T>, AlgebraError> {
        if !positive(self.c[0].abs()) || !self.c.iter().all(|x| x.is_finite()) {
            return Err(AlgebraError::Degenerate { what: "point: zero e0 weight (point at infinity) or non-finite" });
        }
        Ok(self.position())
    }

    /// The inner product `X1·X2 = -½|x1 - x2|²` of normalized points.
    #[inline]
    pub fn inner(&self, other: &Self) -> T {
        vector_ip_vector(&self.c, &other.c)[0]
    }

    /// The point pair `self ∧ other`.
    #[inline]
    pub fn wedge(&self, other: &Self) -> PointPair<T> {
        PointPair { c: vector_op_vector(&self.c, &other.c) }
    }
}

impl<T: Scalar> PointPair<T> {
    /// `X1 ∧ X2`.
    pub fn from_points(x1: &Vector3<T>, x2: &Vector3<T>) -> Self {
        Point::new(x1).wedge(&Point::new(x2))
    }

    /// The two points `(x1, x2)` of `X1 ∧ X2`: `X1 ∝ (P - √P²)(ei ⌋ P)`, `X2 ∝ (P + √P²)(ei ⌋ P)`.
    /// An error for an imaginary (`P² < 0`) or degenerate (coincident points) pair.
    pub fn points(&self) -> Result<(Vector3<T>, Vector3<T>), AlgebraError> {
        let p = self.to_multivector();
        let p2 = p.geometric(&p).scalar();
        if !p2.is_finite() || p2 <= lit::<T>(1e-300) {
            return Err(AlgebraError::Degenerate { what: "point pair: imaginary, coincident or non-finite points" });
        }
        let root = Multivector::scalar_value(p2.sqrt());
        let contraction = Multivector::blade(16).left_contraction(&p);
        let x1 = Point::from_multivector(&(p - root).geometric(&contraction)).try_position()?;
        let x2 = Point::from_multivector(&(p + root).geometric(&contraction)).try_position()?;
        Ok((x1, x2))
    }
}

impl<T: Scalar> Line<T> {
    /// The line through `x1` and `x2`: `X1 ∧ X2 ∧ ei`.
    pub fn through(x1: &Vector3<T>, x2: &Vector3<T>) -> Result<Self, AlgebraError> {
        if !(finite3(x1) && finite3(x2)) || (x2 - x1).norm() <= lit::<T>(1e-300) {
            return Err(AlgebraError::Degenerate { what: "line: coincident or non-finite points" });
        }
        let pp = PointPair::from_points(x1, x2);
        let ei = [T::zero(), T::zero(), T::zero(), T::zero(), T::one()];
        Ok(Line { c: reorder_op(&ei, &pp.c) })
    }

    /// The line through `point` along `direction`.
    pub fn from_point_direction(point: &Vector3<T>, direction: &Vector3<T>) -> Result<Self, AlgebraError> {
        Self::through(point, &(point + direction))
    }

    /// The direction `u` (scaled by the line's weight; unit for a line through two points one
    /// unit apart): the coefficients of `e0 ∧ u ∧ ei`.
    pub fn direction(&self) -> Vector3<T> {
        let m = self.to_multivector();
        Vector3::new(m.c[0b10011], m.c[0b10101], m.c[0b11001])
    }

    /// The moment `p × u` of the line (the coefficients of `(p ∧ u) ∧ ei`).
    pub fn moment(&self) -> Vector3<T> {
        let m = self.to_multivector();
        Vector3::new(m.c[0b11100], -m.c[0b11010], m.c[0b10110])
    }

    /// The commutator `self × other` of two lines, a bivector (stored in the point-pair
    /// container): zero iff the lines are collinear (paper eq. 24).
    #[inline]
    pub fn commutator(&self, other: &Line<T>) -> PointPair<T> {
        PointPair { c: trivector_cp_trivector(&self.c, &other.c) }
    }

    /// The point of the line closest to the origin, `u × m / |u|²`.
    pub fn closest_point_to_origin(&self) -> Result<Vector3<T>, AlgebraError> {
        let u = self.direction();
        let n2 = u.norm_squared();
        if !positive(n2) {
            return Err(AlgebraError::Degenerate { what: "line: zero direction" });
        }
        Ok(u.cross(&self.moment()) / n2)
    }
}

/// `ei ∧ P` as `P ∧ ei` (grade 1 ∧ grade 2 commutes): the line kernel with the vector first.
fn reorder_op<T: Scalar>(v: &[T; 5], b: &[T; 10]) -> [T; 10] {
    vector_op_bivector(v, b)
}

impl<T: Scalar> Circle<T> {
    /// The circle through three points, `X1 ∧ X2 ∧ X3`.
    pub fn through(x1: &Vector3<T>, x2: &Vector3<T>, x3: &Vector3<T>) -> Result<Self, AlgebraError> {
        if !(finite3(x1) && finite3(x2) && finite3(x3)) || (x2 - x1).cross(&(x3 - x1)).norm() <= lit::<T>(1e-300) {
            return Err(AlgebraError::Degenerate { what: "circle: collinear, coincident or non-finite points" });
        }
        let pp = PointPair::from_points(x2, x3);
        Ok(Circle { c: vector_op_bivector(&Point::new(x1).c, &pp.c) })
    }

    /// The circle with this centre, radius and (normalized) normal.
    pub fn from_center_radius_normal(
        center: &Vector3<T>,
        radius: T,
        normal: &Vector3<T>,
    ) -> Result<Self, AlgebraError> {
        let (u, v) = orthonormal_pair(normal)?;
        if !(positive(radius) && finite3(center)) {
            return Err(AlgebraError::Degenerate { what: "circle: radius must be positive and finite" });
        }
        Self::through(&(center + u * radius), &(center + v * radius), &(center - u * radius))
    }

    /// The centre, `C ei C` normalized.
    pub fn center(&self) -> Result<Vector3<T>, AlgebraError> {
        let c = self.to_multivector();
        Point::from_multivector(&c.geometric(&Multivector::blade(16)).geometric(&c)).try_position()
    }

    /// The unit normal, oriented by the right-hand rule of `X1 → X2 → X3`.
    pub fn normal(&self) -> Result<Vector3<T>, AlgebraError> {
        Ok(Plane::containing(self).normal_distance()?.0)
    }

    /// The radius: `ρ² = -C Ĉ / (ei ⌋ C)²`, an error for an imaginary circle.
    pub fn radius(&self) -> Result<T, AlgebraError> {
        let c = self.to_multivector();
        let num = c.geometric(&c).scalar();
        let e = Multivector::blade(16).left_contraction(&c);
        let den = e.geometric(&e).scalar();
        let r2 = -num / den;
        if !(r2.is_finite() && r2 >= T::zero()) {
            return Err(AlgebraError::Degenerate { what: "circle: imaginary or degenerate" });
        }
        Ok(r2.sqrt())
    }
}

impl<T: Scalar> Plane<T> {
    /// The plane through three points, `ei ∧ X1 ∧ X2 ∧ X3`, oriented so that its normal
    /// follows the right-hand rule of `x1 → x2 → x3`.
    pub fn through(x1: &Vector3<T>, x2: &Vector3<T>, x3: &Vector3<T>) -> Result<Self, AlgebraError> {
        Ok(Self::containing(&Circle::through(x1, x2, x3)?))
    }

    /// The plane of a circle, `ei ∧ C`.
    pub fn containing(circle: &Circle<T>) -> Self {
        let ei = [T::zero(), T::zero(), T::zero(), T::zero(), T::one()];
        Plane { c: vector_op_trivector(&ei, &circle.c) }
    }

    /// The plane `{x : n·x = d}` for the (normalized) normal n: `(n + d ei) I`.
    pub fn from_normal_distance(normal: &Vector3<T>, distance: T) -> Result<Self, AlgebraError> {
        let n = normal.norm();
        if !(n.is_finite() && n > lit::<T>(1e-300) && distance.is_finite()) {
            return Err(AlgebraError::Degenerate { what: "plane: zero or non-finite normal or distance" });
        }
        let dual =
            Multivector::from_blades(&VECTOR_BLADES, &[T::zero(), normal.x / n, normal.y / n, normal.z / n, distance]);
        Ok(Plane::from_multivector(&dual.undual()))
    }

    /// Unit normal n and distance d with `n·x = d` on the plane (from the dual `n + d ei`).
    pub fn normal_distance(&self) -> Result<(Vector3<T>, T), AlgebraError> {
        let d = self.to_multivector().dual();
        let n = Vector3::new(d.c[2], d.c[4], d.c[8]);
        let w = n.norm();
        if !(w.is_finite() && w > lit::<T>(1e-300)) {
            return Err(AlgebraError::Degenerate { what: "plane: zero normal" });
        }
        Ok((n / w, d.c[16] / w))
    }
}

impl<T: Scalar> Sphere<T> {
    /// The sphere through four points, `X1 ∧ X2 ∧ X3 ∧ X4`.
    pub fn through(x1: &Vector3<T>, x2: &Vector3<T>, x3: &Vector3<T>, x4: &Vector3<T>) -> Result<Self, AlgebraError> {
        let circle = Circle::through(x1, x2, x3)?;
        let s = Sphere { c: vector_op_trivector(&Point::new(x4).c, &circle.c) };
        if !positive(s.c.iter().fold(T::zero(), |m, x| m.max(x.abs()))) {
            return Err(AlgebraError::Degenerate { what: "sphere: coplanar points" });
        }
        Ok(s)
    }

    /// The sphere with this centre and radius: `(C - ½ r² ei) I` with C the centre point.
    pub fn from_center_radius(center: &Vector3<T>, radius: T) -> Result<Self, AlgebraError> {
        if !(radius.is_finite() && radius > T::zero() && finite3(center)) {
            return Err(AlgebraError::Degenerate { what: "sphere: radius must be positive and finite" });
        }
        let mut dual = Point::new(center);
        dual.c[4] -= radius * radius * lit::<T>(0.5);
        Ok(Sphere::from_multivector(&dual.to_multivector().undual()))
    }

    /// Centre and radius (from the dual `e0 + c + ½(c² - r²) ei`); an error for an imaginary
    /// sphere or a plane.
    pub fn center_radius(&self) -> Result<(Vector3<T>, T), AlgebraError> {
        let d = Point::from_multivector(&self.to_multivector().dual());
        let c = d.try_position()?;
        let r2 = c.norm_squared() - lit::<T>(2.0) * d.c[4] / d.c[0];
        if !(r2.is_finite() && r2 >= T::zero()) {
            return Err(AlgebraError::Degenerate { what: "sphere: imaginary" });
        }
        Ok((c, r2.sqrt()))
    }
}

/// Two unit vectors completing the unit `normal` to a right-handed frame `(u, v, n)`.
fn orthonormal_pair<T: Scalar>(normal: &Vector3<T>) -> Result<(Vector3<T>, Vector3<T>), AlgebraError> {
    let n = normal.norm();
    if !(n.is_finite() && n > lit::<T>(1e-300)) {
        return Err(AlgebraError::Degenerate { what: "zero or non-finite normal" });
    }
    let n = normal / n;
    let helper = if n.x.abs() < lit::<T>(0.9) { Vector3::x() } else { Vector3::y() };
    let u = helper.cross(&n).normalize();
    Ok((u, n.cross(&u)))
}

impl<T: Scalar> Motor<T> {
    /// The velocity bivector `Ξ = Ṁ M̃` of a motion with motor `self` and derivative `rate`
    /// (its scalar and pseudoscalar parts vanish for a unit motor), in the bivector container.
    #[inline]
    pub fn velocity_bivector(&self, rate: &Motor<T>) -> PointPair<T> {
        let x = motor_gp_motor(&rate.c, &self.reverse().c);
        let z = T::zero();
        // Motor order [1, e12, e13, e23, e1i, e2i, e3i, e123i] into [e01, e02, e12, e03, e13, e23, e0i, e1i, e2i, e3i].
        PointPair { c: [z, z, x[1], z, x[2], x[3], z, x[4], x[5], x[6]] }
    }

    /// `M X M̃` for any primitive.
    #[inline]
    pub fn sandwich<X: Primitive<T>>(&self, x: &X) -> X {
        x.transform(self)
    }

    /// `M X M̃` for a point.
    #[inline]
    pub fn sandwich_point(&self, x: &Point<T>) -> Point<T> {
        x.transform(self)
    }

    /// `M e0 M̃`: the point at the motor's position.
    #[inline]
    pub fn position_point(&self) -> Point<T> {
        Point::new(&self.translation())
    }
}
