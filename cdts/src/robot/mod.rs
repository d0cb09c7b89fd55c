//! Robot models: kinematic chains read from URDF, and the built-in Franka Emika Panda.
//!
//! An [`ArmModel`] is immutable and algebra-free (poses in `f64` rotation quaternion +
//! translation); kinematics instantiate it for an algebra ([`crate::kinematics::Chain`]).

mod model;
mod urdf;

pub use model::{ArmModel, Inertial, Joint, JointKind, Pose};
pub use urdf::{panda, ModelError, PANDA_URDF};
