//! Chains from URDF, and the built-in Panda.
//!
//! The text is read by [`super::urdf_xml`]; this module checks the whole description as
//! urdfdom (and so Pinocchio) would, and stricter where a silent acceptance would give wrong
//! numbers: every link and joint name once, every joint's parent and child links defined, one
//! parent per link, one root, known joint types, `<limit>` on revolute and prismatic joints with
//! `lower <= upper`, finite origins inside [`LENGTH_LIMIT`], non-zero axes, finite masses
//! `>= 0` and inertias with non-negative diagonals. Each refusal names the element and its
//! line. Inertias no rigid body has (indefinite, or breaking the triangle inequality of
//! principal moments), common in real files, load with a warning in [`ArmModel::warnings`].

use super::model::{ArmModel, CollisionShape, Inertial, Joint, JointKind, Pose, VisualMesh};
use super::urdf_xml::{self, Description, InertialElement, JointElement};
use super::{LENGTH_LIMIT, URDF_SIZE_LIMIT};
use nalgebra::{Matrix3, Unit, Vector3};
use std::collections::HashMap;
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

/// `Invalid` with the element's line.
fn invalid(line: usize, message: impl fmt::Display) -> ModelError {
    ModelError::Invalid(format!("line {line}: {message}"))
}

/// Relative tolerance of the inertia checks: URDF files round their inertias to a few digits.
const INERTIA_TOLERANCE: f64 = 1e-6;

fn check_origin(pose: &Pose, line: usize, what: &str) -> Result<(), ModelError> {
    if !pose.translation.iter().chain(pose.rotation.coords.iter()).all(|x| x.is_finite()) {
        return Err(invalid(line, format_args!("{what}: non-finite origin")));
    }
    if let Some(x) = pose.translation.iter().find(|x| x.abs() > LENGTH_LIMIT) {
        return Err(invalid(
            line,
            format_args!("{what}: origin coordinate {x:e} m is outside the validity range of ±{LENGTH_LIMIT:e} m"),
        ));
    }
    Ok(())
}

/// What makes an inertial element no body at all: refused.
fn check_inertial(i: &InertialElement, link: &str) -> Result<(), ModelError> {
    let what = format!("link '{link}'");
    check_origin(&i.origin, i.line, &what)?;
    if !(i.mass.is_finite() && i.mass >= 0.0) {
        return Err(invalid(i.line, format_args!("{what}: mass {} is not a finite non-negative number", i.mass)));
    }
    if !i.inertia.iter().all(|x| x.is_finite()) {
        return Err(invalid(i.line, format_args!("{what}: non-finite inertia")));
    }
    // Rounding noise passes (iCub writes ixx="-5.42101e-20"); a negative moment does not.
    let largest = i.inertia[0].max(i.inertia[3]).max(i.inertia[5]);
    for (k, name) in [(0, "ixx"), (3, "iyy"), (5, "izz")] {
        if i.inertia[k] < -(INERTIA_TOLERANCE * largest + 1e-12) {
            return Err(invalid(i.line, format_args!("{what}: {name}=\"{}\" is negative", i.inertia[k])));
        }
    }
    Ok(())
}

/// What no rigid body has but real URDF files carry (20 of the 69 in example-robot-data, among
/// them PR2, Tiago, iCub, ANYmal, Allegro): an indefinite inertia, or principal moments that
/// violate the triangle inequality. Pinocchio loads them; so does this reader, with a warning
/// for each such body that the chain uses.
fn inertia_warning(i: &InertialElement, link: &str) -> Option<String> {
    let moments = nalgebra::SymmetricEigen::new(inertia_matrix(&i.inertia)).eigenvalues;
    let mut m = [moments[0], moments[1], moments[2]];
    m.sort_by(f64::total_cmp);
    // Relative to the largest moment, with a floor far below any physical inertia (1e-12 kg m²).
    let tolerance = INERTIA_TOLERANCE * m[2].abs() + 1e-12;
    let problem = if m[0] < -tolerance {
        "has a negative principal moment"
    } else if m[2] > m[0] + m[1] + tolerance {
        "violates the triangle inequality of principal moments"
    } else {
        return None;
    };
    Some(format!(
        "line {}: link '{link}': the inertia (principal moments {:e}, {:e}, {:e}) {problem}: no rigid body has it",
        i.line, m[0], m[1], m[2]
    ))
}

fn inertia_matrix(i: &[f64; 6]) -> Matrix3<f64> {
    let [xx, xy, xz, yy, yz, zz] = *i;
    Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
}

/// The joint types of URDF.
const JOINT_TYPES: [&str; 6] = ["revolute", "continuous", "prismatic", "fixed", "floating", "planar"];

/// A joint axis as a unit vector, scaled by its largest coefficient before normalising: the
/// squares of `1e200` overflow and those of `1e-160` vanish, but `[1e200, 0, 0] / 1e200` does
/// neither. The axis is finite and not zero ([`check_joint`]).
fn unit_axis(a: [f64; 3]) -> Unit<Vector3<f64>> {
    let scale = a.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    Unit::new_normalize(Vector3::from(a) / scale)
}

fn check_joint(j: &JointElement) -> Result<(), ModelError> {
    let what = format!("joint '{}'", j.name);
    if !JOINT_TYPES.contains(&j.kind.as_str()) {
        return Err(invalid(
            j.line,
            format_args!("{what}: unknown type '{}' (expected one of {})", j.kind, JOINT_TYPES.join(", ")),
        ));
    }
    check_origin(&j.origin, j.line, &what)?;
    if matches!(j.kind.as_str(), "revolute" | "continuous" | "prismatic") {
        let a = j.axis;
        if !(a.iter().all(|x| x.is_finite()) && a.iter().any(|x| *x != 0.0)) {
            return Err(invalid(j.line, format_args!("{what}: zero or non-finite axis")));
        }
    }
    if let Some(l) = &j.limit {
        if [l.lower, l.upper, l.effort, l.velocity].iter().any(|x| x.is_nan()) {
            return Err(invalid(j.line, format_args!("{what}: <limit> holds NaN")));
        }
        if matches!(j.kind.as_str(), "revolute" | "prismatic") && l.lower > l.upper {
            return Err(invalid(j.line, format_args!("{what}: lower limit {} > upper limit {}", l.lower, l.upper)));
        }
    } else if matches!(j.kind.as_str(), "revolute" | "prismatic") {
        return Err(invalid(j.line, format_args!("{what} ({}) has no <limit>", j.kind)));
    }
    Ok(())
}

/// The description's tree: links and joints by name, each link's parent joint and child joints.
struct Tree<'a> {
    d: &'a Description,
    link: HashMap<&'a str, usize>,
    parent: HashMap<&'a str, usize>,
    children: HashMap<&'a str, Vec<usize>>,
}

impl<'a> Tree<'a> {
    /// Checks the description whole and indexes it.
    fn new(d: &'a Description) -> Result<Self, ModelError> {
        let mut link = HashMap::new();
        for (k, l) in d.links.iter().enumerate() {
            if let Some(first) = link.insert(l.name.as_str(), k) {
                return Err(invalid(
                    l.line,
                    format_args!("link '{}' is defined twice (first at line {})", l.name, d.links[first].line),
                ));
            }
            if let Some(i) = &l.inertial {
                check_inertial(i, &l.name)?;
            }
        }
        let (mut joint, mut parent, mut children) =
            (HashMap::new(), HashMap::new(), HashMap::<&str, Vec<usize>>::new());
        for (k, j) in d.joints.iter().enumerate() {
            if let Some(first) = joint.insert(j.name.as_str(), k) {
                return Err(invalid(
                    j.line,
                    format_args!("joint '{}' is defined twice (first at line {})", j.name, d.joints[first].line),
                ));
            }
            check_joint(j)?;
            for (role, name) in [("parent", &j.parent), ("child", &j.child)] {
                if !link.contains_key(name.as_str()) {
                    return Err(invalid(
                        j.line,
                        format_args!("joint '{}': {role} link '{name}' does not exist", j.name),
                    ));
                }
            }
            if let Some(first) = parent.insert(j.child.as_str(), k) {
                let f = &d.joints[first];
                return Err(invalid(
                    j.line,
                    format_args!(
                        "link '{}' has two parent joints, '{}' (line {}) and '{}'",
                        j.child, f.name, f.line, j.name
                    ),
                ));
            }
            children.entry(j.parent.as_str()).or_default().push(k);
        }
        if d.links.is_empty() {
            return Err(ModelError::Invalid("the robot has no links".into()));
        }
        let roots: Vec<usize> =
            (0..d.links.len()).filter(|&k| !parent.contains_key(d.links[k].name.as_str())).collect();
        let root = match roots[..] {
            [root] => root,
            [] => return Err(ModelError::Invalid("no root link: every link has a parent joint (a cycle)".into())),
            [a, b, ..] => {
                let (a, b) = (&d.links[a], &d.links[b]);
                return Err(invalid(
                    b.line,
                    format_args!(
                        "two root links, '{}' (line {}) and '{}': every link but one needs a parent joint",
                        a.name, a.line, b.name
                    ),
                ));
            }
        };
        let tree = Tree { d, link, parent, children };
        // One root and one parent per link: the joints form a tree unless some links form a cycle
        // apart from the root; count the links reached from it.
        let mut reached = 0;
        let mut stack = vec![d.links[root].name.as_str()];
        while let Some(l) = stack.pop() {
            reached += 1;
            stack.extend(tree.children_of(l).map(|j| j.child.as_str()));
        }
        if reached != d.links.len() {
            return Err(ModelError::Invalid(format!(
                "{} links are not connected to the root link '{}' (their joints form a cycle)",
                d.links.len() - reached,
                d.links[root].name
            )));
        }
        Ok(tree)
    }

    fn children_of(&self, link: &str) -> impl Iterator<Item = &'a JointElement> + '_ {
        self.children.get(link).into_iter().flatten().map(|&k| &self.d.joints[k])
    }

    fn parent_of(&self, link: &str) -> Option<&'a JointElement> {
        self.parent.get(link).map(|&k| &self.d.joints[k])
    }

    /// Mass properties of `link` and of every link below it (reached through any joint at its
    /// zero position, except the joint `stop`), in the frame where `link` sits at `frame`; the
    /// warnings of the inertials used go to `warnings`.
    /// The `<collision>` cylinders and spheres of `link` and of everything rigidly attached to it
    /// (up to the joint `stop`), as capsules in the frame where `link` sits at `frame`.
    fn subtree_collisions(
        &self,
        link: &str,
        stop: Option<&str>,
        frame: &Pose,
        joint: usize,
        out: &mut Vec<CollisionShape>,
    ) {
        for c in &self.d.links[self.link[link]].collisions {
            let pose = frame.compose(&c.origin);
            let (radius, length) = c.radius_length;
            let at = |z: f64| pose.rotation * Vector3::new(0.0, 0.0, z) + pose.translation;
            out.push(CollisionShape {
                link: link.to_string(),
                joint,
                a: at(-0.5 * length),
                b: at(0.5 * length),
                radius,
            });
        }
        for j in self.children_of(link).filter(|j| Some(j.name.as_str()) != stop) {
            self.subtree_collisions(&j.child, stop, &frame.compose(&j.origin), joint, out);
        }
    }

    /// The `<visual>` meshes of `link` and of everything rigidly attached to it (up to the joint
    /// `stop`), in the frame where `link` sits at `frame`, carried by `joint`. A visual whose
    /// origin is out of range is dropped (a visual never stops a model from loading).
    fn subtree_visuals(
        &self,
        link: &str,
        stop: Option<&str>,
        frame: &Pose,
        joint: Option<usize>,
        out: &mut Vec<VisualMesh>,
    ) {
        for v in &self.d.links[self.link[link]].visuals {
            if check_origin(&v.origin, 0, "visual").is_ok() {
                out.push(VisualMesh {
                    link: link.to_string(),
                    joint,
                    filename: v.filename.clone(),
                    scale: v.scale,
                    placement: frame.compose(&v.origin),
                });
            }
        }
        for j in self.children_of(link).filter(|j| Some(j.name.as_str()) != stop) {
            self.subtree_visuals(&j.child, stop, &frame.compose(&j.origin), joint, out);
        }
    }

    fn subtree_inertial(
        &self,
        link: &str,
        stop: Option<&str>,
        frame: &Pose,
        warnings: &mut Vec<String>,
    ) -> Option<Inertial> {
        let element = &self.d.links[self.link[link]];
        let own = element.inertial.as_ref().map(|i| {
            warnings.extend(inertia_warning(i, link));
            inertial_in(i, frame)
        });
        let mut total = own;
        for j in self.children_of(link).filter(|j| Some(j.name.as_str()) != stop) {
            let below = self.subtree_inertial(&j.child, stop, &frame.compose(&j.origin), warnings);
            total = merge(total, below);
        }
        total
    }
}

/// Mass properties of an inertial element, moved into the frame `frame_of_link` (pose of the
/// link in the joint frame). A massless inertial keeps its rotational inertia.
fn inertial_in(i: &InertialElement, frame_of_link: &Pose) -> Inertial {
    let origin = frame_of_link.compose(&i.origin);
    let r = origin.rotation.to_rotation_matrix().into_inner();
    Inertial { mass: i.mass, com: origin.translation, inertia: r * inertia_matrix(&i.inertia) * r.transpose() }
}

/// Combines two bodies' mass properties (same frame) into one. Massless bodies contribute
/// their rotational inertia and no parallel-axis term; without any mass the centre stays put.
fn merge(a: Option<Inertial>, b: Option<Inertial>) -> Option<Inertial> {
    match (a, b) {
        (None, x) | (x, None) => x,
        (Some(a), Some(b)) => {
            let mass = a.mass + b.mass;
            // A massless side leaves the other's centre exactly where it is.
            let com = match (a.mass > 0.0, b.mass > 0.0) {
                (true, true) => (a.com * a.mass + b.com * b.mass) / mass,
                (false, true) => b.com,
                _ => a.com,
            };
            let shift = |i: &Inertial| {
                let d = i.com - com;
                i.inertia + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * i.mass
            };
            Some(Inertial { mass, com, inertia: shift(&a) + shift(&b) })
        }
    }
}

/// Where a chain starts in its URDF: the joints from the URDF's root link down to the link
/// `root` are held still (a bimanual robot's torso, shared by its two arms) and folded into the
/// first actuated joint's placement, so that the chain's frame stays the URDF root's (its base
/// pose places that link).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ChainCut {
    /// The link the chain's actuated joints start below (`None`: the URDF's root, no joint held).
    pub root: Option<String>,
    /// Values of joints above `root` (others are held at the URDF's zero), by name.
    pub locked: Vec<(String, f64)>,
}

/// A joint a cut chain holds still, and its value.
#[derive(Clone, Debug, PartialEq)]
pub struct LockedJoint {
    /// The joint's name in the URDF.
    pub name: String,
    /// Its value (rad or m).
    pub value: f64,
}

/// The text of a URDF file of at most [`URDF_SIZE_LIMIT`] bytes.
pub fn read_urdf_file(path: &std::path::Path) -> Result<String, ModelError> {
    use std::io::Read as _;
    let io = |e: std::io::Error| ModelError::Io(format!("{}: {e}", path.display()));
    let mut text = String::new();
    std::fs::File::open(path).map_err(io)?.take(URDF_SIZE_LIMIT + 1).read_to_string(&mut text).map_err(io)?;
    if text.len() as u64 > URDF_SIZE_LIMIT {
        return Err(ModelError::Io(format!(
            "{}: larger than the limit of {URDF_SIZE_LIMIT} bytes for a URDF file",
            path.display()
        )));
    }
    Ok(text)
}

/// The rigid motion of a joint of `kind` about or along `axis` at `value`.
fn joint_motion(kind: JointKind, axis: &Unit<Vector3<f64>>, value: f64) -> Pose {
    match kind {
        JointKind::Revolute => {
            Pose { rotation: nalgebra::UnitQuaternion::from_axis_angle(axis, value), translation: Vector3::zeros() }
        }
        JointKind::Prismatic => {
            Pose { rotation: nalgebra::UnitQuaternion::identity(), translation: axis.into_inner() * value }
        }
    }
}

impl ArmModel {
    /// The chain of `urdf` from its root link to the link `ee_frame`. Fixed joints are folded
    /// into the next joint's placement (or the tip); every link rigidly attached to a joint's
    /// child link (through fixed joints, or through joints off the chain locked at zero, such as
    /// the Panda's fingers) is merged into that joint's body.
    pub fn from_urdf_str(urdf: &str, ee_frame: &str) -> Result<Self, ModelError> {
        let description = urdf_xml::parse(urdf)?;
        Ok(Self::from_description(&description, ee_frame, &ChainCut::default())?.0)
    }

    /// The chain of `urdf` from `cut.root` to `ee_frame`, the joints above `cut.root` held at
    /// `cut.locked`'s values (the URDF's zero otherwise), which are returned in order from the
    /// URDF's root. Refused: a `cut.root` not on the path to `ee_frame`, a locked joint not above
    /// it, a value that is not finite or outside the joint's limits.
    pub fn cut_from_urdf_str(
        urdf: &str,
        ee_frame: &str,
        cut: &ChainCut,
    ) -> Result<(Self, Vec<LockedJoint>), ModelError> {
        let description = urdf_xml::parse(urdf)?;
        Self::from_description(&description, ee_frame, cut)
    }

    /// As [`ArmModel::from_urdf_str`], reading a file of at most [`URDF_SIZE_LIMIT`] bytes.
    pub fn from_urdf_file(path: &std::path::Path, ee_frame: &str) -> Result<Self, ModelError> {
        Self::from_urdf_str(&read_urdf_file(path)?, ee_frame)
    }

    fn from_description(
        d: &Description,
        ee_frame: &str,
        cut: &ChainCut,
    ) -> Result<(Self, Vec<LockedJoint>), ModelError> {
        let tree = Tree::new(d)?;
        if !tree.link.contains_key(ee_frame) {
            return Err(ModelError::UnknownFrame {
                frame: ee_frame.to_string(),
                available: d.links.iter().map(|l| l.name.clone()).collect(),
            });
        }
        // Walk from the end effector to the root (the tree has no cycle).
        let mut path = vec![];
        let mut link = ee_frame;
        while let Some(j) = tree.parent_of(link) {
            path.push(j);
            link = &j.parent;
        }
        path.reverse();
        let root = link.to_string();
        let held = held_prefix(&path, &root, ee_frame, cut)?;
        let mut locked = vec![];

        let mut joints: Vec<Joint> = vec![];
        // Pose of the current link in the current joint frame (or the root frame).
        let mut pending = Pose::identity();
        for j in &path {
            let kind = match j.kind.as_str() {
                "revolute" | "continuous" => Some(JointKind::Revolute),
                "prismatic" => Some(JointKind::Prismatic),
                "fixed" => None,
                other => return Err(ModelError::UnsupportedJoint(format!("{} ({other})", j.name))),
            };
            match kind {
                None => pending = pending.compose(&j.origin),
                Some(kind) if locked.len() < held.len() && held[locked.len()].0 == j.name => {
                    let value = held[locked.len()].1;
                    pending = pending.compose(&j.origin).compose(&joint_motion(kind, &unit_axis(j.axis), value));
                    locked.push(LockedJoint { name: j.name.clone(), value });
                }
                Some(kind) => {
                    let axis = unit_axis(j.axis);
                    let limit = j.limit.unwrap_or(urdf_xml::LimitElement {
                        lower: 0.0,
                        upper: 0.0,
                        effort: 0.0,
                        velocity: 0.0,
                    });
                    let (lower, upper) = match j.kind.as_str() {
                        "continuous" => (f64::NEG_INFINITY, f64::INFINITY),
                        _ => (limit.lower, limit.upper),
                    };
                    joints.push(Joint {
                        name: j.name.clone(),
                        kind,
                        placement: pending.compose(&j.origin),
                        axis,
                        lower,
                        upper,
                        velocity: limit.velocity,
                        effort: limit.effort,
                        inertial: None, // filled below, with everything rigidly attached
                    });
                    pending = Pose::identity();
                }
            }
        }
        // Each joint's body: its child link and everything rigidly attached to it, on the path to
        // the end effector or off it (the Panda's hand and fingers, finger joints locked at 0),
        // up to the next actuated joint of the chain.
        let is_held = |j: &JointElement| held.iter().any(|(name, _)| *name == j.name);
        let actuated: Vec<&JointElement> = path.iter().copied().filter(|j| j.kind != "fixed" && !is_held(j)).collect();
        let mut warnings = vec![];
        for (i, joint) in joints.iter_mut().enumerate() {
            let next = actuated.get(i + 1).map(|j| j.name.as_str());
            joint.inertial = tree.subtree_inertial(&actuated[i].child, next, &Pose::identity(), &mut warnings);
        }
        let mut collisions = vec![];
        for i in 0..joints.len() {
            let next = actuated.get(i + 1).map(|j| j.name.as_str());
            tree.subtree_collisions(&actuated[i].child, next, &Pose::identity(), i, &mut collisions);
        }
        // The base: the root link and what is fixed to it, up to the chain's first moving joint.
        let first_moving = path.iter().find(|j| j.kind != "fixed").map(|j| j.name.as_str());
        let mut visuals = vec![];
        tree.subtree_visuals(&root, first_moving, &Pose::identity(), None, &mut visuals);
        for i in 0..joints.len() {
            let next = actuated.get(i + 1).map(|j| j.name.as_str());
            tree.subtree_visuals(&actuated[i].child, next, &Pose::identity(), Some(i), &mut visuals);
        }
        let model = ArmModel {
            name: d.name.clone(),
            root,
            ee_frame: ee_frame.to_string(),
            joints,
            tip: pending,
            warnings,
            collisions,
            visuals,
        };
        Ok((model, locked))
    }
}

/// The movable joints of `path` above `cut.root`, in order, with the values they are held at.
fn held_prefix(
    path: &[&JointElement],
    urdf_root: &str,
    ee_frame: &str,
    cut: &ChainCut,
) -> Result<Vec<(String, f64)>, ModelError> {
    let end = match cut.root.as_deref() {
        None => 0,
        Some(r) if r == urdf_root => 0,
        Some(r) => match path.iter().position(|j| j.child == r) {
            Some(k) => k + 1,
            None => {
                let on_path: Vec<&str> =
                    std::iter::once(urdf_root).chain(path.iter().map(|j| j.child.as_str())).collect();
                return Err(ModelError::Invalid(format!(
                    "root '{r}' is not on the path from '{urdf_root}' to '{ee_frame}' (its links: {})",
                    on_path.join(", ")
                )));
            }
        },
    };
    let movable: Vec<&JointElement> = path[..end].iter().copied().filter(|j| j.kind != "fixed").collect();
    for (name, _) in &cut.locked {
        if !movable.iter().any(|j| j.name == *name) {
            let names: Vec<&str> = movable.iter().map(|j| j.name.as_str()).collect();
            return Err(ModelError::Invalid(format!(
                "locked joint '{name}' is not a movable joint above the chain's root (those are: {})",
                if names.is_empty() { "none".to_string() } else { names.join(", ") }
            )));
        }
    }
    movable
        .iter()
        .map(|j| {
            let value = cut.locked.iter().find(|(n, _)| *n == j.name).map_or(0.0, |(_, v)| *v);
            let (lower, upper) = j.limit.map_or((f64::NEG_INFINITY, f64::INFINITY), |l| (l.lower, l.upper));
            let bounded = j.kind != "continuous" && lower < upper;
            if !value.is_finite() || (bounded && !(lower..=upper).contains(&value)) {
                return Err(ModelError::Invalid(format!(
                    "locked joint '{}': value {value} is not finite or outside its limits [{lower}, {upper}]",
                    j.name
                )));
            }
            Ok((j.name.clone(), value))
        })
        .collect()
}

/// The built-in Panda with end effector `ee_frame` (`panda_link8`, `panda_hand` or
/// `panda_hand_tcp`, or any other link of the description).
pub fn panda(ee_frame: &str) -> Result<ArmModel, ModelError> {
    ArmModel::from_urdf_str(PANDA_URDF, ee_frame)
}
