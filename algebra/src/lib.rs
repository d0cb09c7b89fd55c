//! # cdts-algebra: the motor-algebra trait layer
//!
//! Everything above this crate (kinematics, the cooperative dual-task space, tasks, optimal
//! control) is written once against [`MotorAlgebra`] and instantiated for each algebra: dual
//! quaternions (`cdts-dq`) and conformal geometric algebra motors (`cdts-cga`).
//!
//! - [`MotorAlgebra`]: identity, composition, reverse, rotation/translation conversions,
//!   homogeneous matrices, left/right multiplication matrices, `exp`/`log`/`pow` and the
//!   Jacobians of exp (8x6) and log (6x8) under either [`LogConvention`].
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
pub mod double_double;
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
pub use chart_derived::MotorChart;
pub use conformal::{ConformalAlgebra, ConformalPrimitive, RoundReading};
pub use error::AlgebraError;
pub use isomorphism::{check_isomorphism, Isomorphism, IsomorphismReport};
pub use motor::{inverse_of, Coefficients, ExpJacobian, Generator, LogJacobian, LogWithJacobian, MotorAlgebra};
pub use projective::ProjectiveAlgebra;
pub use scalar::{lit, to_f64, Scalar};
pub use similarity::{Similarity, SimilarityAlgebra, SimilarityLog};
