//! The richer trait of motor algebras with a projective model of flats: points and planes as
//! associated types, moved by the algebra's own motors, and their incidence.
//!
//! PGA implements it (`cdts-pga`: planes are vectors, points trivectors, `p ∧ X` their incidence);
//! tasks written against it (`cdts_core::tasks::projective`) are PGA's own formulations of what the
//! dual-quaternion stack states with translations.

use crate::error::AlgebraError;
use crate::motor::MotorAlgebra;
use nalgebra::Vector3;
use std::fmt::Debug;

/// A [`MotorAlgebra`] with points and planes of its own.
pub trait ProjectiveAlgebra: MotorAlgebra {
    /// A point.
    type Point: Copy + Debug + Send + Sync + 'static;
    /// A plane.
    type Plane: Copy + Debug + Send + Sync + 'static;

    /// The point at `x` (weight 1).
    fn point(x: &Vector3<Self::Scalar>) -> Self::Point;
    /// The plane `n·x = d` (`n` normalized; a typed error for a zero or non-finite normal).
    fn plane(normal: &Vector3<Self::Scalar>, d: Self::Scalar) -> Result<Self::Plane, AlgebraError>;
    /// `L X R̃` for two motor-shaped elements (`M X M̃` for `L = R = M`, the terms of
    /// `J X M̃ + M X J̃` otherwise).
    fn point_between(x: &Self::Point, left: &Self, right: &Self) -> Self::Point;
    /// The incidence `p ∧ X` as a number: zero iff the point lies on the plane (the signed distance,
    /// up to a sign fixed by the algebra, for a unit normal and a unit-weight point). Linear in `X`.
    fn incidence(plane: &Self::Plane, x: &Self::Point) -> Self::Scalar;
    /// `a - b`: for two unit-weight points an ideal point (weight 0), their separation.
    fn point_difference(a: &Self::Point, b: &Self::Point) -> Self::Point;
    /// The ideal inner product of two points (the Euclidean inner product of their ideal, weight-free
    /// parts): for `D = X1 - X2` of unit-weight points, `⟨D, D⟩∞ = |x1 - x2|²` (the squared ideal
    /// norm). Bilinear.
    fn ideal_inner(a: &Self::Point, b: &Self::Point) -> Self::Scalar;
}
