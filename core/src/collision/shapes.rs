//! The bodies' shapes: capsules on the links of an arm, and the primitives a distance is measured
//! between.

use crate::robot::ArmModel;
use nalgebra::Vector3;

/// A capsule on a link: the points within `radius` of the segment `a`-`b`, both ends in the
/// frame of joint `joint` (after its motion: the frame that moves the link).
#[derive(Clone, Debug, PartialEq)]
pub struct LinkCapsule {
    /// The link's name (`link4`, `hand`).
    pub name: String,
    /// The joint whose frame carries it (0-based).
    pub joint: usize,
    /// One end of the axis, in the joint's frame (metres).
    pub a: Vector3<f64>,
    /// The other end.
    pub b: Vector3<f64>,
    /// The radius (metres).
    pub radius: f64,
}

/// The capsules of one arm.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct ArmShapes {
    /// The capsules, in the order pairs refer to them.
    pub capsules: Vec<LinkCapsule>,
}

/// The Panda's capsule radii, one per joint frame (links 1-7), and the hand's (metres): each
/// link's housing, measured on franka_description's meshes (the links are about 0.13 m across,
/// the wrist 0.11 m; the hand 0.2 m wide along its fingers' motion, 0.06 m deep).
pub const PANDA_RADII: [f64; 8] = [0.08, 0.08, 0.07, 0.07, 0.07, 0.07, 0.06, 0.045];

impl ArmShapes {
    /// One capsule per joint frame, from the joint's origin to the next joint's (the last one's
    /// to the end-effector frame), with these radii (one per joint).
    pub fn between_joints(model: &ArmModel, radii: &[f64]) -> Self {
        let n = model.joints.len();
        let next = |k: usize| if k + 1 < n { model.joints[k + 1].placement.translation } else { model.tip.translation };
        let capsules = (0..n)
            .map(|k| LinkCapsule {
                name: format!("link{}", k + 1),
                joint: k,
                a: Vector3::zeros(),
                b: next(k),
                radius: radii.get(k).copied().unwrap_or(0.0),
            })
            .collect();
        ArmShapes { capsules }
    }

    /// The Panda's shapes (a 7-joint model whose end-effector frame is its tool centre point,
    /// as [`crate::robot::panda`] reads it): [`Self::between_joints`] with [`PANDA_RADII`], except
    /// that link 1 reaches down to the base housing (0.19 m below joint 1), link 7 ends at the
    /// flange (0.107 m), and the hand is a capsule across it (along the fingers' motion, 0.16 m
    /// long, 0.07 m behind the tool centre point). Link 4's capsule covers the forearm (joint 4
    /// to the wrist); link 5's, whose joint origins coincide, is the wrist.
    pub fn panda(model: &ArmModel) -> Self {
        let mut shapes = Self::between_joints(model, &PANDA_RADII);
        let last = model.joints.len().saturating_sub(1);
        if let Some(link1) = shapes.capsules.first_mut() {
            link1.a = Vector3::new(0.0, 0.0, -0.19);
        }
        if let Some(link7) = shapes.capsules.last_mut() {
            link7.b = Vector3::new(0.0, 0.0, 0.107);
        }
        let tip = model.tip;
        let across = |y: f64| tip.rotation * Vector3::new(0.0, y, -0.07) + tip.translation;
        shapes.capsules.push(LinkCapsule {
            name: "hand".into(),
            joint: last,
            a: across(-0.08),
            b: across(0.08),
            radius: PANDA_RADII[7],
        });
        shapes
    }

    /// The URDF's own `<collision>` cylinders and spheres as capsules (named by their links, with
    /// `#2`, `#3` for a link's further ones), or `None` when the model has none.
    pub fn from_collisions(model: &ArmModel) -> Option<Self> {
        if model.collisions.is_empty() {
            return None;
        }
        let mut capsules: Vec<LinkCapsule> = Vec::new();
        for c in &model.collisions {
            let seen =
                capsules.iter().filter(|k| k.name == c.link || k.name.starts_with(&format!("{}#", c.link))).count();
            let name = if seen == 0 { c.link.clone() } else { format!("{}#{}", c.link, seen + 1) };
            capsules.push(LinkCapsule { name, joint: c.joint, a: c.a, b: c.b, radius: c.radius });
        }
        Some(ArmShapes { capsules })
    }

    /// The index of the capsule named `name`.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.capsules.iter().position(|c| c.name == name)
    }
}

/// A primitive, in the frame of the body that carries it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// A point.
    Point(Vector3<f64>),
    /// The line through `point` along `direction`.
    Line {
        /// A point of the line.
        point: Vector3<f64>,
        /// Its direction (any length but zero).
        direction: Vector3<f64>,
    },
    /// The plane `normal·x = offset`.
    Plane {
        /// Its normal (any length but zero).
        normal: Vector3<f64>,
        /// `normal·x` on the plane, for the normalized normal.
        offset: f64,
    },
    /// The segment between two points.
    Segment(Vector3<f64>, Vector3<f64>),
    /// A ball.
    Sphere {
        /// Its centre.
        center: Vector3<f64>,
        /// Its radius.
        radius: f64,
    },
    /// The points within `radius` of the segment `a`-`b`.
    Capsule {
        /// One end of the axis.
        a: Vector3<f64>,
        /// The other end.
        b: Vector3<f64>,
        /// The radius.
        radius: f64,
    },
}

impl Shape {
    /// Its name in messages.
    pub fn kind(&self) -> &'static str {
        match self {
            Shape::Point(_) => "point",
            Shape::Line { .. } => "line",
            Shape::Plane { .. } => "plane",
            Shape::Segment(..) => "segment",
            Shape::Sphere { .. } => "sphere",
            Shape::Capsule { .. } => "capsule",
        }
    }

    /// The capsule of a link.
    pub fn of(capsule: &LinkCapsule) -> Self {
        Shape::Capsule { a: capsule.a, b: capsule.b, radius: capsule.radius }
    }
}

/// What carries a primitive: the world, or the frame of joint `joint` of arm `arm`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Body {
    /// Fixed in the world.
    World,
    /// Moved by a joint's frame.
    Link {
        /// The arm (0 or 1: the order of the configuration).
        arm: usize,
        /// Its joint (0-based).
        joint: usize,
    },
}

/// A primitive on a body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placed {
    /// What carries it.
    pub body: Body,
    /// The primitive, in the body's frame.
    pub shape: Shape,
}
