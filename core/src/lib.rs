//! # cdts-core: robots, kinematics and the cooperative dual-task space
//!
//! Generic over [`cdts_algebra::MotorAlgebra`]: this crate knows the traits, not a particular
//! algebra (its tests instantiate dual quaternions).
//!
//! - [`robot`]: immutable arm models from URDF, the built-in Panda.
//! - [`collision`]: capsules on the links, distances between links and the workcell with their
//!   Jacobians, over any algebra that measures.
//! - [`qp_control`]: constrained differential kinematics (a QP over the task stack with joint
//!   limits and vector-field inequalities between the links).
//! - [`multi_arm`]: the task space of N ≥ 2 chains and their mean motor.
//! - [`dynamics`]: inverse dynamics, mass matrix, gravity, forward dynamics of a chain.
//! - [`kinematics`]: forward kinematics and Jacobians of a chain, generic over the algebra.
//! - [`space`]: the two-arm cooperative dual-task space (relative and absolute motors).
//! - [`tasks`]: residuals with Jacobians and weighted stacks, written against the motor-algebra
//!   traits alone (the conformal ones, which need CGA's primitives, are in `cdts-conformal`).
//! - [`workcell`]: the built-in default, two table-top Pandas side by side.

pub mod collision;
pub mod dynamics;
pub mod kinematics;
pub mod multi_arm;
pub mod qp_control;
pub mod robot;
pub mod space;
pub mod tasks;
pub mod workcell;
