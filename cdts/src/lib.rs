//! # cdts-core: robots, kinematics and the cooperative dual-task space
//!
//! - [`robot`]: immutable arm models from URDF, the built-in Panda.
//! - [`dynamics`]: inverse dynamics, mass matrix, gravity, forward dynamics of a chain.
//! - [`kinematics`]: forward kinematics and Jacobians of a chain, generic over the algebra.
//! - [`space`]: the two-arm cooperative dual-task space (relative and absolute motors).
//! - [`cooperative`]: the cooperative point pair `X1 ∧ X2` (conformal algebras only).
//! - [`tasks`]: residuals with Jacobians, weighted stacks, generic and conformal.
//! - [`workcell`]: the built-in default, two table-top Pandas side by side.

pub mod cooperative;
pub mod dynamics;
pub mod kinematics;
pub mod robot;
pub mod space;
pub mod tasks;
pub mod workcell;
