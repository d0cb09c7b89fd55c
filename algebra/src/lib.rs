//! # cdts-algebra: the motor-algebra trait layer
//!
//! Everything above this crate (kinematics, the cooperative dual-task space, tasks, optimal
//! control) is written once against [`RigidMotion`] and instantiated for each representation:
//! dual quaternions (`cdts-dq`), conformal and projective geometric algebra motors (`cdts-cga`,
//! `cdts-pga`), or one brought from outside (a unit quaternion and a translation, in
//! `examples/pose-algebra`).
//!
//! - [`RigidMotion`]: composition, reverse, `exp`/`log` and their Jacobians in the
//!   representation's own coefficients ([`CoefficientVector`]: any count), the rates of its
//!   product, its readings of translation and twists, and its chart onto the unit dual
//!   quaternion (a smooth map with its differential).
//! - [`MotorAlgebra`]: an 8-blade motor of a Clifford algebra, with its blade table and a
//!   constant signed-permutation chart: the sparse kernels and lines as elements.
//! - [`canonical`]: the exp/log formulas themselves, written once on the unit dual quaternion.
//! - [`Isomorphism`] and [`check_isomorphism`]: linear maps between algebras and their proof.
//! - [`finite_difference`]: central differences for the test suites.
//!
//! Nothing here knows a robot.

pub mod backend;
pub mod canonical;
pub mod chart;
pub mod chart_derived;
pub mod conformal;
pub mod conformance;
pub mod counted;
pub mod distance;
pub mod double_double;
pub mod dual;
pub mod error;
pub mod factored;
pub mod finite_difference;
pub mod isomorphism;
pub mod motor;
pub mod own;
pub mod projective;
pub mod quaternion;
pub mod rotor;
pub mod scalar;
pub mod series;
pub mod similarity;
pub mod sparse;
pub mod trig;

pub use backend::{Backend, Canonical, MotorBackend, Native};
pub use canonical::{LogConvention, UNIT_TOLERANCE};
pub use chart::Chart;
pub use chart_derived::{BladeMatrices, MotorChart};
pub use conformal::{ConformalAlgebra, ConformalPrimitive, RoundReading};
pub use distance::DistanceAlgebra;
pub use dual::{Differentiable, Dual};
pub use error::AlgebraError;
pub use isomorphism::{check_isomorphism, Isomorphism, IsomorphismReport};
pub use motor::{
    inverse_of, CoefficientVector, Coefficients, CoefficientsOf, ExpJacobian, ExpJacobianOf, Generator, LogJacobian,
    LogJacobianOf, LogWithJacobian, LogWithJacobianOf, MotorAlgebra, RigidMotion, ScalarOf,
};
pub use projective::ProjectiveAlgebra;
pub use scalar::{lit, to_f64, Scalar};
pub use similarity::{Similarity, SimilarityAlgebra, SimilarityLog};
