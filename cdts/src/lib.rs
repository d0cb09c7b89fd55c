//! # cdts-core: robots, kinematics and the cooperative dual-task space
//!
//! - [`robot`]: immutable arm models from URDF, the built-in Panda.
//! - [`kinematics`]: forward kinematics and Jacobians of a chain, generic over the algebra.
//! - [`space`]: the two-arm cooperative dual-task space (relative and absolute motors).
//! - [`workcell`]: the built-in default, two table-top Pandas side by side.

pub mod kinematics;
pub mod robot;
pub mod space;
pub mod workcell;
