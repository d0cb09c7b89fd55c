//! PGA's primitives and their motion: planes (vectors), lines (bivectors) and points (trivectors),
//! moved by the sandwich `M X M̃` with the generated kernels.
//!
//! Conventions (checked in `pga/tests/primitives.rs`), fixed by the motors' (whose translator
//! `1 + ½ (t1 e01 + t2 e02 + t3 e03)` is the dual quaternion `1 + ½ ε t`): the point at `x` is
//! `X = x e023 + y e031 + z e012 + e123`, coefficients `[e012, e013, e023, e123] = [z, -y, x, 1]`;
//! the plane `n·x = d` is `p = n1 e1 + n2 e2 + n3 e3 + d e0`; the line through the origin along
//! `u` is `u1 e23 - u2 e13 + u3 e12`, moved to a point by a translator. A point lies on a plane iff
//! `p ∧ X = 0`.

use crate::generated::{
    even_gp_motor_to_bivector, motor_gp_bivector, motor_gp_trivector, motor_gp_vector, odd_gp_motor_to_trivector,
    odd_gp_motor_to_vector, vector_op_trivector,
};
use crate::motor::Motor;
use cdts_algebra::MotorChart;
use cdts_algebra::{lit, AlgebraError, ProjectiveAlgebra, RigidMotion, Scalar};
use nalgebra::Vector3;

/// A plane, coefficients `[e0, e1, e2, e3]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plane<T: Scalar> {
    /// Coefficients `[e0, e1, e2, e3]`.
    pub c: [T; 4],
}

/// A line, coefficients `[e01, e02, e12, e03, e13, e23]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line<T: Scalar> {
    /// Coefficients `[e01, e02, e12, e03, e13, e23]`.
    pub c: [T; 6],
}

/// A point, coefficients `[e012, e013, e023, e123]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point<T: Scalar> {
    /// Coefficients `[e012, e013, e023, e123]`.
    pub c: [T; 4],
}

fn finite<T: Scalar>(v: &Vector3<T>) -> bool {
    v.iter().all(|x| x.is_finite())
}

impl<T: Scalar> Plane<T> {
    /// The plane `n·x = d` (`n` normalized here; a zero or non-finite normal is an error).
    pub fn from_normal_distance(normal: &Vector3<T>, d: T) -> Result<Self, AlgebraError> {
        let n = normal.norm();
        if !(finite(normal) && d.is_finite() && n > lit::<T>(1e-300)) {
            return Err(AlgebraError::Degenerate { what: "plane: zero or non-finite normal" });
        }
        let u = normal / n;
        Ok(Plane { c: [d, u.x, u.y, u.z] })
    }

    /// `M p M̃`.
    pub fn transform(&self, m: &Motor<T>) -> Self {
        Plane { c: odd_gp_motor_to_vector(&motor_gp_vector(&m.c, &self.c), &m.reverse().c) }
    }

    /// `p ∧ X` (the `e0123` coefficient): the signed distance of the point from the plane, scaled
    /// by the point's weight and the normal's length; zero iff the point lies on the plane.
    pub fn incidence(&self, x: &Point<T>) -> T {
        vector_op_trivector(&self.c, &x.c)[0]
    }
}

impl<T: Scalar> Point<T> {
    /// The point at `x`.
    pub fn new(x: &Vector3<T>) -> Self {
        Point { c: [x.z, -x.y, x.x, T::one()] }
    }

    /// The position of a finite point (an error for a point at infinity, weight 0).
    pub fn position(&self) -> Result<Vector3<T>, AlgebraError> {
        let w = self.c[3];
        if !(w.is_finite() && w.abs() > lit::<T>(1e-300)) {
            return Err(AlgebraError::Degenerate { what: "point at infinity" });
        }
        Ok(Vector3::new(self.c[2], -self.c[1], self.c[0]) / w)
    }

    /// `M X M̃`.
    pub fn transform(&self, m: &Motor<T>) -> Self {
        self.between(m, m)
    }

    /// `L X R̃` for two motor-shaped elements.
    pub fn between(&self, left: &Motor<T>, right: &Motor<T>) -> Self {
        Point { c: odd_gp_motor_to_trivector(&motor_gp_trivector(&left.c, &self.c), &right.reverse().c) }
    }
}

impl<T: Scalar> ProjectiveAlgebra for Motor<T> {
    type Point = Point<T>;
    type Plane = Plane<T>;

    fn point(x: &Vector3<T>) -> Point<T> {
        Point::new(x)
    }

    fn plane(normal: &Vector3<T>, d: T) -> Result<Plane<T>, AlgebraError> {
        Plane::from_normal_distance(normal, d)
    }

    fn point_between(x: &Point<T>, left: &Self, right: &Self) -> Point<T> {
        x.between(left, right)
    }

    fn incidence(plane: &Plane<T>, x: &Point<T>) -> T {
        plane.incidence(x)
    }

    fn point_difference(a: &Point<T>, b: &Point<T>) -> Point<T> {
        Point { c: core::array::from_fn(|i| a.c[i] - b.c[i]) }
    }

    fn ideal_inner(a: &Point<T>, b: &Point<T>) -> T {
        // The e012, e013, e023 coefficients: the ideal (Euclidean) part of a trivector.
        a.c[0] * b.c[0] + a.c[1] * b.c[1] + a.c[2] * b.c[2]
    }
}

impl<T: Scalar> Line<T> {
    /// The line through `point` along `direction` (a zero or non-finite direction is an error).
    pub fn from_point_direction(point: &Vector3<T>, direction: &Vector3<T>) -> Result<Self, AlgebraError> {
        let n = direction.norm();
        if !(finite(point) && finite(direction) && n > lit::<T>(1e-300)) {
            return Err(AlgebraError::Degenerate { what: "line: zero or non-finite direction" });
        }
        let u = direction / n;
        let z = T::zero();
        let through_origin = Line { c: [z, z, u.z, z, -u.y, u.x] };
        Ok(through_origin.transform(&Motor::from_translation(point)))
    }

    /// `M L M̃`.
    pub fn transform(&self, m: &Motor<T>) -> Self {
        Line { c: even_gp_motor_to_bivector(&motor_gp_bivector(&m.c, &self.c), &m.reverse().c) }
    }

    /// The unit direction `u` and the moment `p × u` (Plücker coordinates) of a Euclidean line.
    pub fn plucker(&self) -> (Vector3<T>, Vector3<T>) {
        let c = &self.c;
        (Vector3::new(c[5], -c[4], c[2]), -Vector3::new(c[0], c[1], c[3]))
    }
}
