//! Robot models: kinematic chains read from URDF, and the built-in Franka Emika Panda.
//!
//! An [`ArmModel`] is immutable and algebra-free (poses in `f64` rotation quaternion +
//! translation); kinematics instantiate it for an algebra ([`crate::kinematics::Chain`]).

mod meshes;
mod model;
mod urdf;
pub mod urdf_xml;

pub use meshes::built_in_mesh;
pub use model::{ArmModel, CollisionShape, Inertial, Joint, JointKind, Pose, VisualMesh};

/// The validity range of lengths, in metres: a URDF origin (and, in the command-line program,
/// a base translation or a prismatic joint value) beyond it in magnitude is refused. Double
/// precision at coordinates of size L resolves about `2e-16 L`; the relative motor `M̃2 M1` of
/// two arms at such coordinates is off the unit manifold by about `3e-17 L` (measured), which at
/// 1e6 m is 3e-11, five orders below the logarithm's tolerance, while at 1e12 m it exceeds it.
pub const LENGTH_LIMIT: f64 = 1e6;

/// The largest URDF file read, in bytes (64 MiB; each of `example-robot-data`'s 69 files is
/// under 1 MiB): a larger file, or an endless one such as `/dev/zero`, is refused.
pub const URDF_SIZE_LIMIT: u64 = 64 << 20;
pub use urdf::{panda, read_urdf_file, ChainCut, LockedJoint, ModelError, PANDA_URDF};

/// A number for a message: plain where it reads well (`0.3`, `1500`), in exponent notation
/// otherwise (`1e7`, `2.5e-9`).
pub fn show_number(x: f64) -> String {
    if x == 0.0 || (1e-4..1e6).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}
