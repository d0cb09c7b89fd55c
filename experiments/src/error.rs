//! Why an experiment could not run: a typed error for every library it calls, and the
//! experiment's own failures.

use cdts_algebra::AlgebraError;
use cdts_conformal::primitive::UnsupportedCount;
use cdts_conformal::similarity::SimilarityError;
use cdts_core::dynamics::DynamicsError;
use cdts_core::kinematics::KinematicsError;
use cdts_core::multi_arm::TooFewChains;
use cdts_core::qp_control::ControlError;
use cdts_core::robot::ModelError;
use cdts_core::space::CdtsError;
use cdts_core::tasks::TaskError;
use std::fmt;

/// Why an experiment could not run (its checks failing is not an error: they are in its result).
#[derive(Debug)]
pub enum ExperimentError {
    /// No experiment has this name.
    Unknown {
        /// The name asked for.
        name: String,
    },
    /// The algebra asked for does not express the experiment's tasks.
    NotExpressed {
        /// The algebra asked for.
        algebra: String,
        /// The experiment.
        experiment: String,
        /// The algebras that do.
        solved_in: Vec<&'static str>,
    },
    /// The robot model.
    Model(ModelError),
    /// The rigid-body dynamics.
    Dynamics(DynamicsError),
    /// A configuration refused by the kinematics.
    Kinematics(KinematicsError),
    /// The CDTS or the cooperative task space.
    Cdts(CdtsError),
    /// A task.
    Task(TaskError),
    /// An algebra operation (a logarithm, a primitive's construction).
    Algebra(AlgebraError),
    /// The cooperative similarity.
    Similarity(SimilarityError),
    /// The cooperative primitive of an unsupported number of arms.
    Primitive(UnsupportedCount),
    /// A cooperative task space of fewer than two arms.
    Arms(TooFewChains),
    /// The QP controller could not take a step (a task or a distance failed; a QP that fails
    /// to solve is a status in the result instead).
    Control(ControlError),
    /// A result could not be written.
    Output {
        /// The file or folder.
        path: String,
        /// Why.
        message: String,
    },
    /// The experiment's own run failed: a simulation diverged, a solve left the finite numbers.
    Failed(String),
}

impl fmt::Display for ExperimentError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExperimentError::Unknown { name } => {
                write!(f, "unknown experiment '{name}' (available: {})", crate::NAMES.join(", "))
            }
            ExperimentError::NotExpressed { algebra, experiment, solved_in } => {
                write!(f, "{algebra} does not express '{experiment}' (it is solved in {})", solved_in.join(", "))
            }
            ExperimentError::Model(e) => write!(f, "{e}"),
            ExperimentError::Dynamics(e) => write!(f, "{e}"),
            ExperimentError::Kinematics(e) => write!(f, "{e}"),
            ExperimentError::Cdts(e) => write!(f, "{e}"),
            ExperimentError::Task(e) => write!(f, "{e}"),
            ExperimentError::Algebra(e) => write!(f, "{e}"),
            ExperimentError::Similarity(e) => write!(f, "{e}"),
            ExperimentError::Primitive(e) => write!(f, "{e}"),
            ExperimentError::Arms(e) => write!(f, "{e}"),
            ExperimentError::Control(e) => write!(f, "{e}"),
            ExperimentError::Output { path, message } => write!(f, "{path}: {message}"),
            ExperimentError::Failed(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for ExperimentError {}

/// The message, for programs whose errors are messages.
impl From<ExperimentError> for String {
    fn from(e: ExperimentError) -> String {
        e.to_string()
    }
}

impl From<String> for ExperimentError {
    fn from(message: String) -> Self {
        ExperimentError::Failed(message)
    }
}

impl From<&str> for ExperimentError {
    fn from(message: &str) -> Self {
        ExperimentError::Failed(message.to_string())
    }
}

macro_rules! from {
    ($($source:ty => $variant:ident),* $(,)?) => {
        $(impl From<$source> for ExperimentError {
            fn from(e: $source) -> Self {
                ExperimentError::$variant(e)
            }
        })*
    };
}

from!(
    ModelError => Model,
    DynamicsError => Dynamics,
    KinematicsError => Kinematics,
    CdtsError => Cdts,
    TaskError => Task,
    AlgebraError => Algebra,
    SimilarityError => Similarity,
    UnsupportedCount => Primitive,
    TooFewChains => Arms,
    ControlError => Control,
);
