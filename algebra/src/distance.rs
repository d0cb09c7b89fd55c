//! The richer trait of motor algebras that measure: points, lines and planes of their own, moved
//! by their motors, and the distances between them with their rates, each algebra in its own
//! formulation (DQ Robotics' formulas on pure dual quaternions, CGA's inner products of conformal
//! points and its dual lines, PGA's ideal norms, incidence and line products).
//!
//! Distances are squared where DQ Robotics squares them (point-point, point-line, line-line:
//! `D = d²`, smooth everywhere), signed where it does not (point-plane). The rates are the
//! directional derivatives along the primitives' rates: with `Ẋ` from
//! [`DistanceAlgebra::point_rate`] for a motor velocity, they are the rows of the distance
//! Jacobians (`cdts_core::collision` writes them for links of arms).

use crate::error::AlgebraError;
use crate::motor::MotorAlgebra;
use nalgebra::Vector3;
use std::fmt::Debug;

/// A [`MotorAlgebra`] with points, lines and planes, their motion and their distances.
///
/// `W` below is a motor velocity `W = Ṁ M̃` (a bivector in the motor's container): a primitive
/// `X = M X₀ M̃` moved by `M` has the rate `Ẋ = W X - X W`.
pub trait DistanceAlgebra: MotorAlgebra {
    /// A point.
    type Point: Copy + Debug + Send + Sync + 'static;
    /// A line (with a unit direction).
    type Line: Copy + Debug + Send + Sync + 'static;
    /// A plane (with a unit normal).
    type Plane: Copy + Debug + Send + Sync + 'static;

    /// The point at `x`.
    fn point(x: &Vector3<Self::Scalar>) -> Self::Point;
    /// The line through `point` along `direction` (normalized; an error for a zero direction).
    fn line(point: &Vector3<Self::Scalar>, direction: &Vector3<Self::Scalar>) -> Result<Self::Line, AlgebraError>;
    /// The plane `n·x = d` (`n` normalized; an error for a zero normal).
    fn plane(normal: &Vector3<Self::Scalar>, d: Self::Scalar) -> Result<Self::Plane, AlgebraError>;
    /// The position of a point (of unit weight, as every point this trait makes is).
    fn position(x: &Self::Point) -> Vector3<Self::Scalar>;

    /// `M X M̃`.
    fn moved_point(x: &Self::Point, m: &Self) -> Self::Point;
    /// `M L M̃`.
    fn moved_line(l: &Self::Line, m: &Self) -> Self::Line;
    /// `M Π M̃`.
    fn moved_plane(p: &Self::Plane, m: &Self) -> Self::Plane;
    /// `Ẋ = W X - X W` for the velocity `W`.
    fn point_rate(x: &Self::Point, w: &Self) -> Self::Point;
    /// `L̇ = W L - L W`.
    fn line_rate(l: &Self::Line, w: &Self) -> Self::Line;
    /// `Π̇ = W Π - Π W`.
    fn plane_rate(p: &Self::Plane, w: &Self) -> Self::Plane;

    /// The squared distance `D = |a - b|²`.
    fn point_point(a: &Self::Point, b: &Self::Point) -> Self::Scalar;
    /// `Ḋ` of [`point_point`](Self::point_point) along the rates `da`, `db`.
    fn point_point_rate(a: &Self::Point, da: &Self::Point, b: &Self::Point, db: &Self::Point) -> Self::Scalar;
    /// The signed distance of the point from the plane (positive on the normal's side).
    fn point_plane(x: &Self::Point, p: &Self::Plane) -> Self::Scalar;
    /// The rate of [`point_plane`](Self::point_plane).
    fn point_plane_rate(x: &Self::Point, dx: &Self::Point, p: &Self::Plane, dp: &Self::Plane) -> Self::Scalar;
    /// The squared distance of the point from the line.
    fn point_line(x: &Self::Point, l: &Self::Line) -> Self::Scalar;
    /// The rate of [`point_line`](Self::point_line).
    fn point_line_rate(x: &Self::Point, dx: &Self::Point, l: &Self::Line, dl: &Self::Line) -> Self::Scalar;
    /// The squared distance between two lines (of parallel lines too).
    fn line_line(a: &Self::Line, b: &Self::Line) -> Self::Scalar;
    /// The rate of [`line_line`](Self::line_line) (for lines that are not parallel, where it is
    /// smooth; for parallel ones, the rate of the parallel formula).
    fn line_line_rate(a: &Self::Line, da: &Self::Line, b: &Self::Line, db: &Self::Line) -> Self::Scalar;
}

/// Below this `sin²` of the angle between two lines, [`DistanceAlgebra::line_line`] treats them
/// as parallel (the switch between DQ Robotics' two formulas of `line_to_line_squared_distance`).
pub const PARALLEL_SIN2: f64 = 1e-12;

/// The squared distance of two unit lines from what a geometric algebra's products give: their
/// reciprocal moment `s = d sin θ` (an outer product) and the Euclidean part `c_E = sin θ n` and
/// ideal part `c_I` of their commutator. `s² / |c_E|²`; for parallel lines `|c_I|² = d²`.
pub fn line_line_from_products<T: crate::Scalar>(s: T, euclidean: &Vector3<T>, ideal: &Vector3<T>) -> T {
    let c2 = euclidean.norm_squared();
    if c2 > crate::lit::<T>(PARALLEL_SIN2) {
        s * s / c2
    } else {
        ideal.norm_squared()
    }
}

/// The rate of [`line_line_from_products`] along the rates `ds`, `d_euclidean`, `d_ideal`.
pub fn line_line_rate_from_products<T: crate::Scalar>(
    (s, ds): (T, T),
    (euclidean, d_euclidean): (&Vector3<T>, &Vector3<T>),
    (ideal, d_ideal): (&Vector3<T>, &Vector3<T>),
) -> T {
    let two = crate::lit::<T>(2.0);
    let c2 = euclidean.norm_squared();
    if c2 > crate::lit::<T>(PARALLEL_SIN2) {
        two * s * ds / c2 - s * s * two * euclidean.dot(d_euclidean) / (c2 * c2)
    } else {
        two * ideal.dot(d_ideal)
    }
}
