//! `cdts eval`: the batch interface. One JSON request in, one JSON response out.
//!
//! ```text
//! request:  {"algebra": "cga"|"dq"|"pga", "log": "decoupled"|"screw",    (defaults: cga, decoupled)
//!            "backend": "native"|"canonical",                           (default: native)
//!            "robot": "panda" | "<path to a URDF>", "ee_frame": "...",  (defaults: panda, panda_hand_tcp)
//!            "bases": [{"translation": [x,y,z], "quaternion": [w,x,y,z]}, ...],  (1 or 2 arms;
//!                                                    default: the built-in two-Panda workcell)
//!            "configurations": [[q_1 ... q_2n], ...],
//!            "velocities": [[q̇_1 ... q̇_2n], ...],        (optional; 1 or 2 arms)
//!            "arms": [{"robot", "ee_frame", "base"}, ...]}  (instead of robot, ee_frame, bases:
//!                                                    each arm its own; 1 to 16 arms)
//! response: {"algebra", "log", "backend", "motor_basis": [8 names],
//!            "results": [{"M1","M2","Mr","Ma": [8], "J1","J2": 8 x n, "Jr","Ja": 8 x 2n,
//!                         "T1","T2","Tr","Ta": 4 x 4,          (matrices are lists of rows)
//!                         "pointpair": {"basis": [10], "value": [10], "jacobian": 10 x 2n,
//!                                       "distance", "degenerate"},   (CGA only)
//!                         "J1_dot","J2_dot","Jr_dot","Ja_dot",   (with "velocities": J̇ along q̇;
//!                                                                 "pointpair" adds "jacobian_dot")
//!                         "outside_limits": [joint indices]}]}      (only when some are)
//! ```
//!
//! A request with one base returns `M1`, `J1`, `T1` only. Every error is an [`EvalError`]; the
//! batch is all or nothing: every configuration is evaluated and checked (finite, in range)
//! before the first result is written, then the results are written as they are computed again
//! ([`crate::batch`]), so that memory does not grow with the batch.

use crate::batch::BatchError;
use cdts_algebra::{Backend, LogConvention};
use cdts_core::robot::ModelError;
use cdts_core::space::CdtsError;
use std::fmt;

/// How far from 1 a base quaternion's norm may be before it is refused.
pub const QUATERNION_TOLERANCE: f64 = 1e-6;

/// Which algebra evaluates a request: the program's one list of algebras.
pub use crate::registry::Algebra as AlgebraName;

/// Parses a request's `"algebra"`.
fn parse_algebra(s: &str) -> Result<AlgebraName, EvalError> {
    AlgebraName::parse(s).map_err(EvalError::Request)
}

/// Parses `"native"` or `"canonical"`.
pub fn parse_backend(s: &str) -> Result<Backend, EvalError> {
    s.parse().map_err(EvalError::Request)
}

/// Parses `"decoupled"` or `"screw"`.
pub fn parse_convention(s: &str) -> Result<LogConvention, EvalError> {
    LogConvention::ALL.into_iter().find(|c| c.name() == s).ok_or_else(|| {
        EvalError::Request(format!("unknown log convention '{s}' (expected \"decoupled\" or \"screw\")"))
    })
}

/// Why a request was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum EvalError {
    /// Not JSON, not a request, or larger than [`REQUEST_LIMIT`](crate::batch::REQUEST_LIMIT).
    Json(String),
    /// A field with a wrong value or length.
    Request(String),
    /// The robot could not be loaded.
    Model(ModelError),
    /// A sample of a `cdts dynamics` request could not be evaluated.
    Sample {
        /// Index in `samples`.
        index: usize,
        /// Why.
        message: String,
    },
    /// A configuration was refused by the kinematics or the CDTS.
    Configuration {
        /// Index in `configurations`.
        index: usize,
        /// Why.
        error: CdtsError,
    },
    /// A configuration outside the validity range, or whose results would not be finite.
    Unanswerable {
        /// Index in `configurations`.
        index: usize,
        /// Which value or quantity, and why.
        message: String,
    },
    /// The response could not be written.
    Output(String),
}

impl fmt::Display for EvalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EvalError::Json(e) => write!(f, "invalid request JSON: {e}"),
            EvalError::Request(e) => write!(f, "invalid request: {e}"),
            EvalError::Model(e) => write!(f, "robot: {e}"),
            EvalError::Configuration { index, error } => write!(f, "configuration {index}: {error}"),
            EvalError::Unanswerable { index, message } => write!(f, "configuration {index}: {message}"),
            EvalError::Sample { index, message } => write!(f, "sample {index}: {message}"),
            EvalError::Output(e) => write!(f, "cannot write the response: {e}"),
        }
    }
}

impl From<BatchError> for EvalError {
    fn from(e: BatchError) -> Self {
        match e {
            BatchError::Json(e) | BatchError::Shape(e) => EvalError::Json(e),
            BatchError::Output(e) => EvalError::Output(e),
        }
    }
}

impl std::error::Error for EvalError {}

mod evaluate;
mod types;

pub use evaluate::{evaluate, evaluate_models, load_model, run};
pub use types::{
    ArmSpec, BaseSpec, EvalResult, MotorResult, Overrides, PointPairResult, PrimitiveResult, Request, Response,
    SimilarityResult, MAX_BASES,
};
