//! URDF text to a [`Description`]: the elements that kinematics, dynamics, collision avoidance
//! and the 3-D pages need (links with their inertials, their `<collision>` cylinders and spheres
//! and their `<visual>` meshes, joints with origin, axis and limits), each with the line it
//! starts on. Everything else (other visual geometry, materials, textures, transmissions,
//! plug-ins) is skipped unread, and a visual that cannot be read is dropped, so that an unusual
//! visual never stops a model from loading.

use super::model::Pose;
use super::urdf::ModelError;
use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

/// A `<link>`.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkElement {
    /// Its name.
    pub name: String,
    /// The line it starts on.
    pub line: usize,
    /// Its `<inertial>`, if it has one.
    pub inertial: Option<InertialElement>,
    /// Its `<collision>` cylinders and spheres (other geometry is not read).
    pub collisions: Vec<CollisionElement>,
    /// Its `<visual>` meshes (other geometry is not read).
    pub visuals: Vec<VisualElement>,
}

/// A `<visual>` whose geometry is a `<mesh>`.
#[derive(Clone, Debug, PartialEq)]
pub struct VisualElement {
    /// The mesh's frame in the link's.
    pub origin: Pose,
    /// The mesh's `filename`, as written.
    pub filename: String,
    /// The mesh's `scale` (default `1 1 1`).
    pub scale: [f64; 3],
}

/// A `<collision>` whose geometry is a cylinder or a sphere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CollisionElement {
    /// The geometry's frame in the link's.
    pub origin: Pose,
    /// `(radius, length)` of a cylinder along the frame's z axis (length 0: a sphere).
    pub radius_length: (f64, f64),
}

/// An `<inertial>`: mass, and the inertia about the centre of mass in the `origin` frame.
#[derive(Clone, Debug, PartialEq)]
pub struct InertialElement {
    /// The line it starts on.
    pub line: usize,
    /// The inertial frame in the link's.
    pub origin: Pose,
    /// Mass (kg).
    pub mass: f64,
    /// `ixx, ixy, ixz, iyy, iyz, izz` (kg m²).
    pub inertia: [f64; 6],
}

/// A `<limit>`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LimitElement {
    /// Lower position limit.
    pub lower: f64,
    /// Upper position limit.
    pub upper: f64,
    /// Effort limit.
    pub effort: f64,
    /// Velocity limit.
    pub velocity: f64,
}

/// A `<joint>`.
#[derive(Clone, Debug, PartialEq)]
pub struct JointElement {
    /// Its name.
    pub name: String,
    /// The line it starts on.
    pub line: usize,
    /// The `type` attribute as written.
    pub kind: String,
    /// The child link's frame in the parent's.
    pub origin: Pose,
    /// The parent link.
    pub parent: String,
    /// The child link.
    pub child: String,
    /// The axis in the joint frame, as written (default `1 0 0`).
    pub axis: [f64; 3],
    /// Its `<limit>`, if it has one.
    pub limit: Option<LimitElement>,
}

/// A URDF document's link tree: every link with its inertial, every joint with origin, axis and
/// limits (the one URDF reader of the project: the kinematics, the dynamics and Python's MuJoCo
/// scenes all read it).
#[derive(Clone, Debug, PartialEq)]
pub struct Description {
    /// The robot's name.
    pub name: String,
    /// Its links, in document order.
    pub links: Vec<LinkElement>,
    /// Its joints, in document order.
    pub joints: Vec<JointElement>,
}

/// Line numbers from byte offsets, counted incrementally (offsets only grow).
struct Lines<'a> {
    text: &'a [u8],
    offset: usize,
    line: usize,
}

impl Lines<'_> {
    fn at(&mut self, offset: u64) -> usize {
        let offset = (offset as usize).min(self.text.len());
        if offset > self.offset {
            self.line += self.text[self.offset..offset].iter().filter(|&&b| b == b'\n').count();
            self.offset = offset;
        }
        self.line
    }
}

fn malformed(line: usize, message: impl std::fmt::Display) -> ModelError {
    ModelError::Urdf(format!("line {line}: {message}"))
}

/// The attributes of an element, unescaped.
fn attributes(e: &BytesStart<'_>, reader: &Reader<&[u8]>, line: usize) -> Result<Vec<(String, String)>, ModelError> {
    let tag = String::from_utf8_lossy(e.name().as_ref()).into_owned();
    e.attributes()
        .map(|a| {
            let a = a.map_err(|err| malformed(line, format!("<{tag}>: {err}")))?;
            let value = a
                .decode_and_unescape_value(reader.decoder())
                .map_err(|err| malformed(line, format!("<{tag}>: {err}")))?;
            Ok((String::from_utf8_lossy(a.key.as_ref()).into_owned(), value.into_owned()))
        })
        .collect()
}

/// One element's attributes, with typed look-ups whose errors name the element and its line.
struct Element {
    tag: String,
    line: usize,
    attributes: Vec<(String, String)>,
}

impl Element {
    fn get(&self, key: &str) -> Option<&str> {
        self.attributes.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
    }

    fn error(&self, message: impl std::fmt::Display) -> ModelError {
        malformed(self.line, format!("<{}>: {message}", self.tag))
    }

    fn required(&self, key: &str) -> Result<&str, ModelError> {
        self.get(key).ok_or_else(|| self.error(format_args!("missing attribute '{key}'")))
    }

    fn numbers<const N: usize>(&self, key: &str, default: [f64; N]) -> Result<[f64; N], ModelError> {
        let Some(text) = self.get(key) else { return Ok(default) };
        let values: Vec<f64> = text
            .split_whitespace()
            .map(|x| x.parse::<f64>().map_err(|_| self.error(format_args!("{key}=\"{text}\": '{x}' is not a number"))))
            .collect::<Result<_, _>>()?;
        <[f64; N]>::try_from(values.as_slice())
            .map_err(|_| self.error(format_args!("{key}=\"{text}\": expected {N} numbers, got {}", values.len())))
    }

    fn number(&self, key: &str, default: Option<f64>) -> Result<f64, ModelError> {
        match (self.get(key), default) {
            (None, Some(d)) => Ok(d),
            (None, None) => Err(self.error(format_args!("missing attribute '{key}'"))),
            (Some(_), _) => Ok(self.numbers::<1>(key, [0.0])?[0]),
        }
    }

    /// An `<origin>`: `xyz`, and `rpy` or (URDF 1.1) `quat_xyzw`.
    fn pose(&self) -> Result<Pose, ModelError> {
        let xyz = self.numbers::<3>("xyz", [0.0; 3])?;
        match (self.get("rpy"), self.get("quat_xyzw")) {
            (Some(_), Some(_)) => Err(self.error("both 'rpy' and 'quat_xyzw' given")),
            (_, Some(_)) => {
                let [x, y, z, w] = self.numbers::<4>("quat_xyzw", [0.0, 0.0, 0.0, 1.0])?;
                let q = nalgebra::Quaternion::new(w, x, y, z);
                let rotation = nalgebra::UnitQuaternion::try_new(q, 1e-12)
                    .ok_or_else(|| self.error("quat_xyzw: zero or non-finite quaternion"))?;
                Ok(Pose { rotation, translation: xyz.into() })
            }
            _ => Ok(Pose::from_xyz_rpy(xyz, self.numbers::<3>("rpy", [0.0; 3])?)),
        }
    }
}

/// What is being read: the element under construction.
enum Open {
    Link(LinkElement),
    Inertial {
        link: LinkElement,
        inertial: InertialElement,
        mass: Option<f64>,
        inertia: Option<[f64; 6]>,
    },
    Joint {
        joint: JointElement,
        parent: Option<String>,
        child: Option<String>,
    },
    Collision {
        link: LinkElement,
        origin: Pose,
        geometry: Option<(f64, f64)>,
    },
    /// A visual; `origin` is `None` once something of it could not be read (it is dropped).
    Visual {
        link: LinkElement,
        origin: Option<Pose>,
        mesh: Option<(String, [f64; 3])>,
    },
}

/// Parses the URDF `text` into its links and joints.
pub fn parse(text: &str) -> Result<Description, ModelError> {
    let mut reader = Reader::from_str(text);
    let mut lines = Lines { text: text.as_bytes(), offset: 0, line: 1 };
    let mut robot: Option<String> = None;
    let mut description = Description { name: String::new(), links: vec![], joints: vec![] };
    // Depth of the element stack; `open` is what a link or joint element at depth 2 builds.
    let mut depth = 0usize;
    let mut open: Option<Open> = None;
    // Elements inside something skipped (a <visual>) are not read: depth where skipping began.
    let mut skipping: Option<usize> = None;
    loop {
        let start = reader.buffer_position();
        let event = reader.read_event().map_err(|e| malformed(lines.at(reader.error_position()), e))?;
        // Whitespace between elements is an event of its own: `start` is the element's `<`.
        let line = lines.at(start);
        let (e, empty) = match &event {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                if skipping == Some(depth) {
                    skipping = None;
                }
                if skipping.is_none() {
                    close(depth, &mut open, &mut description)?;
                }
                depth = depth.saturating_sub(1);
                continue;
            }
            Event::Eof if depth > 0 => {
                return Err(malformed(line, "unexpected end of file: an element is not closed (a truncated file?)"));
            }
            Event::Eof => break,
            _ => continue,
        };
        depth += 1;
        if skipping.is_some() {
            if empty {
                depth -= 1;
            }
            continue;
        }
        let element = Element {
            tag: String::from_utf8_lossy(e.name().as_ref()).into_owned(),
            line,
            attributes: attributes(e, &reader, line)?,
        };
        if !open_element(depth, &element, &mut open, &mut robot)? {
            skipping = Some(depth);
        }
        if empty {
            if skipping == Some(depth) {
                skipping = None;
            } else {
                close(depth, &mut open, &mut description)?;
            }
            depth -= 1;
        }
    }
    description.name = robot.ok_or_else(|| ModelError::Urdf("no <robot> element".into()))?;
    Ok(description)
}

/// Starts the element `element` at `depth`: a link, an inertial, a joint or one of their parts
/// (into `open`), the robot (its name into `robot`); `false` for an element that is not read,
/// with everything inside it.
fn open_element(
    depth: usize,
    element: &Element,
    open: &mut Option<Open>,
    robot: &mut Option<String>,
) -> Result<bool, ModelError> {
    let line = element.line;
    match (depth, element.tag.as_str(), &mut *open) {
        (1, "robot", _) => {
            *robot = Some(element.get("name").unwrap_or_default().to_string());
        }
        (1, other, _) => return Err(element.error(format_args!("the root element is <{other}>, not <robot>"))),
        (2, "link", None) => {
            let name = element.required("name")?.into();
            *open = Some(Open::Link(LinkElement { name, line, inertial: None, collisions: vec![], visuals: vec![] }));
        }
        (2, "joint", None) => {
            let joint = JointElement {
                name: element.required("name")?.into(),
                line,
                kind: element.required("type")?.into(),
                origin: Pose::identity(),
                parent: String::new(),
                child: String::new(),
                axis: [1.0, 0.0, 0.0],
                limit: None,
            };
            *open = Some(Open::Joint { joint, parent: None, child: None });
        }
        (3, "inertial", Some(Open::Link(link))) => {
            if link.inertial.is_some() {
                return Err(element.error(format_args!("link '{}' has a second <inertial>", link.name)));
            }
            let link = link.clone();
            let inertial = InertialElement { line, origin: Pose::identity(), mass: 0.0, inertia: [0.0; 6] };
            *open = Some(Open::Inertial { link, inertial, mass: None, inertia: None });
        }
        (4, "origin", Some(Open::Inertial { inertial, .. })) => inertial.origin = element.pose()?,
        (4, "mass", Some(Open::Inertial { mass, .. })) => *mass = Some(element.number("value", None)?),
        (4, "inertia", Some(Open::Inertial { inertia, .. })) => {
            let mut six = [0.0; 6];
            for (k, key) in ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"].iter().enumerate() {
                six[k] = element.number(key, None)?;
            }
            *inertia = Some(six);
        }
        (3, "collision", Some(Open::Link(link))) => {
            *open = Some(Open::Collision { link: link.clone(), origin: Pose::identity(), geometry: None });
        }
        (4, "origin", Some(Open::Collision { origin, .. })) => *origin = element.pose()?,
        (4, "geometry", Some(Open::Collision { .. })) => {}
        (5, "cylinder", Some(Open::Collision { geometry, .. })) => {
            *geometry = Some((positive(element, "radius")?, positive(element, "length")?));
        }
        (5, "sphere", Some(Open::Collision { geometry, .. })) => *geometry = Some((positive(element, "radius")?, 0.0)),
        (3, "visual", Some(Open::Link(link))) => {
            *open = Some(Open::Visual { link: link.clone(), origin: Some(Pose::identity()), mesh: None });
        }
        (4, "origin", Some(Open::Visual { origin, .. })) => *origin = origin.and(element.pose().ok()),
        (4, "geometry", Some(Open::Visual { .. })) => {}
        (5, "mesh", Some(Open::Visual { origin, mesh, .. })) => {
            match (element.get("filename"), element.numbers::<3>("scale", [1.0; 3])) {
                (Some(name), Ok(scale)) if scale.iter().all(|s| s.is_finite() && *s > 0.0) => {
                    *mesh = Some((name.into(), scale))
                }
                _ => *origin = None,
            }
        }
        (3, "origin", Some(Open::Joint { joint, .. })) => joint.origin = element.pose()?,
        (3, "parent", Some(Open::Joint { parent, .. })) => *parent = Some(element.required("link")?.into()),
        (3, "child", Some(Open::Joint { child, .. })) => *child = Some(element.required("link")?.into()),
        (3, "axis", Some(Open::Joint { joint, .. })) => joint.axis = element.numbers::<3>("xyz", [1.0, 0.0, 0.0])?,
        (3, "limit", Some(Open::Joint { joint, .. })) => {
            joint.limit = Some(LimitElement {
                lower: element.number("lower", Some(0.0))?,
                upper: element.number("upper", Some(0.0))?,
                effort: element.number("effort", Some(0.0))?,
                velocity: element.number("velocity", Some(0.0))?,
            });
        }
        // Anything else is not read, with everything inside it.
        _ => return Ok(false),
    }
    Ok(true)
}

/// A finite, non-negative number attribute.
fn positive(element: &Element, key: &str) -> Result<f64, ModelError> {
    let v = element.number(key, None)?;
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(element.error(format_args!("<{}> {key}=\"{v}\" must be finite and non-negative", element.tag)))
    }
}

/// Finishes the element at `depth` when it is a link, an inertial, a collision, a visual or a
/// joint.
fn close(depth: usize, open: &mut Option<Open>, description: &mut Description) -> Result<(), ModelError> {
    match (depth, open.take()) {
        (2, Some(Open::Link(link))) => description.links.push(link),
        (3, Some(Open::Inertial { mut link, mut inertial, mass, inertia })) => {
            let what = |w: &str| malformed(inertial.line, format!("<inertial> of link '{}': no {w}", link.name));
            inertial.mass = mass.ok_or_else(|| what("<mass>"))?;
            inertial.inertia = inertia.ok_or_else(|| what("<inertia>"))?;
            link.inertial = Some(inertial);
            *open = Some(Open::Link(link));
        }
        (3, Some(Open::Collision { mut link, origin, geometry })) => {
            if let Some(radius_length) = geometry {
                link.collisions.push(CollisionElement { origin, radius_length });
            }
            *open = Some(Open::Link(link));
        }
        (3, Some(Open::Visual { mut link, origin, mesh })) => {
            if let (Some(origin), Some((filename, scale))) = (origin, mesh) {
                link.visuals.push(VisualElement { origin, filename, scale });
            }
            *open = Some(Open::Link(link));
        }
        (2, Some(Open::Joint { mut joint, parent, child })) => {
            let what = |w: &str| malformed(joint.line, format!("joint '{}': no {w}", joint.name));
            joint.parent = parent.ok_or_else(|| what("<parent>"))?;
            joint.child = child.ok_or_else(|| what("<child>"))?;
            description.joints.push(joint);
        }
        (_, other) => *open = other,
    }
    Ok(())
}
