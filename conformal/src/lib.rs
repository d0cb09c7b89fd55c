//! # cdts-conformal: the conformal extensions of the cooperative dual-task space
//!
//! What needs CGA's primitives, on top of the algebra-generic `cdts-core`:
//!
//! - [`point_pair`]: the cooperative point pair `X1 ∧ X2` (paper eq. 11-14) and its Jacobian;
//! - [`primitive`]: the cooperative primitive of N = 2, 3, 4 end effectors (point pair, circle,
//!   sphere) and its Jacobian;
//! - [`similarity`]: the cooperative similarity `V = T R D` of three or four end effectors, its
//!   seven-coordinate logarithm and Jacobian;
//! - [`cooperative_tasks`]: residuals on them: reaching a target similarity `log(V_t⁻¹ V)`, the
//!   radius, containment in a sphere or plane;
//! - [`state`]: [`ConformalState`] (the CDTS and the point pair) and [`ConformalDualArm`], the
//!   evaluator that fills it; [`ConformalView`], what conformal tasks read;
//! - [`tasks`]: tasks on conformal primitives (eq. 16-25): primitive reaching, the cooperative
//!   point pair reaching a point or contained in a circle / sphere / plane / line, the conformal
//!   distance, collinear end-effector lines, the absolute axis.
//!
//! Everything here is written against [`cdts_algebra::ConformalAlgebra`] and its associated
//! primitive types, not against a particular algebra (this crate does not depend on `cdts-cga`,
//! which implements the trait for its motors); a dual-quaternion instantiation cannot reach it.

pub mod cooperative_tasks;
pub mod point_pair;
pub mod primitive;
pub mod similarity;
pub mod state;
pub mod tasks;

pub use point_pair::ConformalBackend;
pub use state::{ConformalDualArm, ConformalState, ConformalView};
