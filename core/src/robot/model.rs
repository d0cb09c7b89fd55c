//! The immutable arm model.

use nalgebra::{Matrix3, Unit, UnitQuaternion, Vector3};

/// A rigid transform: rotate by `rotation`, then translate by `translation`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Rotation.
    pub rotation: UnitQuaternion<f64>,
    /// Translation.
    pub translation: Vector3<f64>,
}

impl Pose {
    /// The identity.
    pub fn identity() -> Self {
        Pose { rotation: UnitQuaternion::identity(), translation: Vector3::zeros() }
    }

    /// From URDF `xyz` and `rpy` (fixed-axis roll, pitch, yaw: `R = Rz(y) Ry(p) Rx(r)`).
    pub fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Self {
        Pose {
            rotation: UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
            translation: Vector3::new(xyz[0], xyz[1], xyz[2]),
        }
    }

    /// `self ∘ other`: apply `other` first, then `self`.
    pub fn compose(&self, other: &Pose) -> Pose {
        Pose {
            rotation: self.rotation * other.rotation,
            translation: self.rotation * other.translation + self.translation,
        }
    }
}

/// How a joint moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the axis (revolute or continuous).
    Revolute,
    /// Translation along the axis.
    Prismatic,
}

/// Mass properties of a body, expressed in the frame of the joint that moves it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertial {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass.
    pub com: Vector3<f64>,
    /// Rotational inertia about the centre of mass, in the joint frame's axes.
    pub inertia: Matrix3<f64>,
}

/// One actuated joint of a chain.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// URDF name.
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Pose of this joint's frame (at q = 0) in the previous joint's frame (or the root link's),
    /// with the fixed joints in between folded in.
    pub placement: Pose,
    /// Unit axis in the joint frame.
    pub axis: Unit<Vector3<f64>>,
    /// Position limits.
    pub lower: f64,
    /// Position limits.
    pub upper: f64,
    /// Velocity limit.
    pub velocity: f64,
    /// Effort limit.
    pub effort: f64,
    /// Mass properties of everything rigidly attached to this joint up to the next one.
    pub inertial: Option<Inertial>,
}

/// A collision primitive of a body from its URDF `<collision>`: the points within `radius` of the
/// segment `a`-`b` (a cylinder's axis, its ends; a sphere's centre twice), in the frame of the
/// joint that moves the body.
#[derive(Clone, Debug, PartialEq)]
pub struct CollisionShape {
    /// The link it belongs to.
    pub link: String,
    /// The joint whose frame carries it (0-based).
    pub joint: usize,
    /// One end of the axis.
    pub a: Vector3<f64>,
    /// The other end.
    pub b: Vector3<f64>,
    /// The radius.
    pub radius: f64,
}

/// A mesh of a body from its URDF `<visual>`, in the frame of the joint that moves the body (or
/// of the chain's root, for the base), fixed links merged into the body that carries them.
#[derive(Clone, Debug, PartialEq)]
pub struct VisualMesh {
    /// The link it belongs to.
    pub link: String,
    /// The joint whose frame carries it (0-based); `None` for the root link's (the base).
    pub joint: Option<usize>,
    /// The mesh's file name as the URDF writes it (relative to the URDF's directory, or a
    /// `package://` address).
    pub filename: String,
    /// The mesh's scale along its own axes.
    pub scale: [f64; 3],
    /// The mesh's frame in the carrying frame.
    pub placement: Pose,
}

/// An immutable serial chain from a root link to an end-effector frame.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmModel {
    /// Robot name.
    pub name: String,
    /// Root link.
    pub root: String,
    /// End-effector frame (a link name).
    pub ee_frame: String,
    /// The actuated joints, root first.
    pub joints: Vec<Joint>,
    /// Pose of the end-effector frame in the last joint's frame.
    pub tip: Pose,
    /// What the URDF reader noticed in the chain's bodies without refusing it (an inertia that
    /// no rigid body has); empty for a clean file.
    pub warnings: Vec<String>,
    /// The bodies' `<collision>` cylinders and spheres (empty when the URDF has none).
    pub collisions: Vec<CollisionShape>,
    /// The bodies' `<visual>` meshes, the root link's first (empty when the URDF has none).
    pub visuals: Vec<VisualMesh>,
}

impl ArmModel {
    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// Lower position limits.
    pub fn lower_limits(&self) -> Vec<f64> {
        self.joints.iter().map(|j| j.lower).collect()
    }

    /// Upper position limits.
    pub fn upper_limits(&self) -> Vec<f64> {
        self.joints.iter().map(|j| j.upper).collect()
    }
}
