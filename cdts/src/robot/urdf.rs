//! Reading chains from URDF (urdf-rs), and the built-in Panda.

use super::model::{ArmModel, Inertial, Joint, JointKind, Pose};
use nalgebra::{Matrix3, Unit, Vector3};
use std::fmt;

/// The built-in Franka Emika Panda description (kinematics, limits, inertias).
pub const PANDA_URDF: &str = include_str!("../../robots/panda.urdf");

/// Why a model could not be built.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    /// The URDF text is malformed.
    Urdf(String),
    /// The URDF file could not be read.
    Io(String),
    /// No link of that name, or it is not reachable from a root.
    UnknownFrame {
        /// The requested frame.
        frame: String,
        /// Links that exist.
        available: Vec<String>,
    },
    /// A joint type the chain does not support (floating, planar, spherical).
    UnsupportedJoint(String),
    /// A joint axis of zero length, a non-finite number.
    Invalid(String),
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Urdf(e) => write!(f, "malformed URDF: {e}"),
            ModelError::Io(e) => write!(f, "cannot read URDF: {e}"),
            ModelError::UnknownFrame { frame, available } => {
                write!(f, "unknown frame '{frame}'; links: {}", available.join(", "))
            }
            ModelError::UnsupportedJoint(j) => write!(f, "unsupported joint type in the chain: {j}"),
            ModelError::Invalid(e) => write!(f, "invalid model: {e}"),
        }
    }
}

impl std::error::Error for ModelError {}

fn pose(p: &urdf_rs::Pose) -> Pose {
    Pose::from_xyz_rpy(*p.xyz, *p.rpy)
}

fn finite(p: &Pose) -> bool {
    p.translation.iter().chain(p.rotation.coords.iter()).all(|x| x.is_finite())
}

/// Mass properties of `link`, moved into the frame `frame_of_link` (pose of the link in the
/// joint frame).
fn inertial_in(link: &urdf_rs::Link, frame_of_link: &Pose) -> Option<Inertial> {
    let i = &link.inertial;
    if i.mass.value <= 0.0 {
        return None;
    }
    let origin = frame_of_link.compose(&pose(&i.origin));
    let r = origin.rotation.to_rotation_matrix().into_inner();
    let local = Matrix3::new(
        i.inertia.ixx,
        i.inertia.ixy,
        i.inertia.ixz,
        i.inertia.ixy,
        i.inertia.iyy,
        i.inertia.iyz,
        i.inertia.ixz,
        i.inertia.iyz,
        i.inertia.izz,
    );
    Some(Inertial { mass: i.mass.value, com: origin.translation, inertia: r * local * r.transpose() })
}

/// Combines two bodies' mass properties (same frame) into one.
fn merge(a: Option<Inertial>, b: Option<Inertial>) -> Option<Inertial> {
    match (a, b) {
        (None, x) | (x, None) => x,
        (Some(a), Some(b)) => {
            let mass = a.mass + b.mass;
            let com = (a.com * a.mass + b.com * b.mass) / mass;
            let shift = |i: &Inertial| {
                let d = i.com - com;
                i.inertia + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * i.mass
            };
            Some(Inertial { mass, com, inertia: shift(&a) + shift(&b) })
        }
    }
}

/// Mass properties of `link` and of every link below it (reached through any joint at its zero
/// position, except the joint `stop`), in the frame where `link` sits at `frame`.
fn subtree_inertial(
    robot: &urdf_rs::Robot,
    link: &str,
    stop: Option<&str>,
    frame: &Pose,
    depth: usize,
) -> Result<Option<Inertial>, ModelError> {
    if depth > robot.links.len() {
        return Err(ModelError::Invalid("the joint graph has a cycle".into()));
    }
    let mut total = robot.links.iter().find(|l| l.name == link).and_then(|l| inertial_in(l, frame));
    for j in robot.joints.iter().filter(|j| j.parent.link == link && Some(j.name.as_str()) != stop) {
        let child_frame = frame.compose(&pose(&j.origin));
        total = merge(total, subtree_inertial(robot, &j.child.link, stop, &child_frame, depth + 1)?);
    }
    Ok(total)
}

impl ArmModel {
    /// The chain of `urdf` from its root link to the link `ee_frame`. Fixed joints are folded
    /// into the next joint's placement (or the tip); every link rigidly attached to a joint's
    /// child link (through fixed joints, or through joints off the chain locked at zero, such as
    /// the Panda's fingers) is merged into that joint's body.
    pub fn from_urdf_str(urdf: &str, ee_frame: &str) -> Result<Self, ModelError> {
        let robot = urdf_rs::read_from_string(urdf).map_err(|e| ModelError::Urdf(e.to_string()))?;
        Self::from_robot(&robot, ee_frame)
    }

    /// As [`ArmModel::from_urdf_str`], reading a file.
    pub fn from_urdf_file(path: &std::path::Path, ee_frame: &str) -> Result<Self, ModelError> {
        let text = std::fs::read_to_string(path).map_err(|e| ModelError::Io(format!("{}: {e}", path.display())))?;
        Self::from_urdf_str(&text, ee_frame)
    }

    fn from_robot(robot: &urdf_rs::Robot, ee_frame: &str) -> Result<Self, ModelError> {
        let unknown = || ModelError::UnknownFrame {
            frame: ee_frame.to_string(),
            available: robot.links.iter().map(|l| l.name.clone()).collect(),
        };
        if !robot.links.iter().any(|l| l.name == ee_frame) {
            return Err(unknown());
        }
        let parent_joint = |link: &str| robot.joints.iter().find(|j| j.child.link == link);
        // Walk from the end effector to the root.
        let mut path = vec![];
        let mut link = ee_frame.to_string();
        while let Some(j) = parent_joint(&link) {
            if path.len() > robot.joints.len() {
                return Err(ModelError::Invalid("the joint graph has a cycle".into()));
            }
            path.push(j);
            link = j.parent.link.clone();
        }
        path.reverse();
        let root = link;

        let mut joints: Vec<Joint> = vec![];
        // Pose of the current link in the current joint frame (or the root frame).
        let mut pending = Pose::identity();
        for j in &path {
            let origin = pose(&j.origin);
            if !finite(&origin) {
                return Err(ModelError::Invalid(format!("joint {}: non-finite origin", j.name)));
            }
            let kind = match j.joint_type {
                urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => Some(JointKind::Revolute),
                urdf_rs::JointType::Prismatic => Some(JointKind::Prismatic),
                urdf_rs::JointType::Fixed => None,
                ref other => return Err(ModelError::UnsupportedJoint(format!("{} ({other:?})", j.name))),
            };
            match kind {
                None => pending = pending.compose(&origin),
                Some(kind) => {
                    let axis = Vector3::new(j.axis.xyz[0], j.axis.xyz[1], j.axis.xyz[2]);
                    let axis = Unit::try_new(axis, 1e-12)
                        .filter(|a| a.iter().all(|x| x.is_finite()))
                        .ok_or_else(|| ModelError::Invalid(format!("joint {}: zero or non-finite axis", j.name)))?;
                    let (lower, upper) = match j.joint_type {
                        urdf_rs::JointType::Continuous => (f64::NEG_INFINITY, f64::INFINITY),
                        _ => (j.limit.lower, j.limit.upper),
                    };
                    joints.push(Joint {
                        name: j.name.clone(),
                        kind,
                        placement: pending.compose(&origin),
                        axis,
                        lower,
                        upper,
                        velocity: j.limit.velocity,
                        effort: j.limit.effort,
                        inertial: None, // filled below, with everything rigidly attached
                    });
                    pending = Pose::identity();
                }
            }
        }
        // Each joint's body: its child link and everything rigidly attached to it, on the path to
        // the end effector or off it (the Panda's hand and fingers, finger joints locked at 0),
        // up to the next actuated joint of the chain.
        let actuated: Vec<&str> = path
            .iter()
            .filter(|j| !matches!(j.joint_type, urdf_rs::JointType::Fixed))
            .map(|j| j.name.as_str())
            .collect();
        for (i, joint) in joints.iter_mut().enumerate() {
            let next = actuated.get(i + 1).copied();
            let start = path.iter().find(|j| j.name == joint.name).map(|j| j.child.link.clone()).unwrap_or_default();
            joint.inertial = subtree_inertial(robot, &start, next, &Pose::identity(), 0)?;
        }
        Ok(ArmModel { name: robot.name.clone(), root, ee_frame: ee_frame.to_string(), joints, tip: pending })
    }
}

/// The built-in Panda with end effector `ee_frame` (`panda_link8`, `panda_hand` or
/// `panda_hand_tcp`, or any other link of the description).
pub fn panda(ee_frame: &str) -> Result<ArmModel, ModelError> {
    ArmModel::from_urdf_str(PANDA_URDF, ee_frame)
}
