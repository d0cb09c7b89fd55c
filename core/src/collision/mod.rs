//! Distances between the links of arms and the workcell, with their Jacobians, written once
//! over [`DistanceAlgebra`]: each algebra measures in its own terms (DQ Robotics' formulas,
//! CGA's inner products, PGA's ideal norms and incidence).
//!
//! A primitive fixed on the frame `F_k` of joint k of an arm moves with `X = F_k X₀ F̃_k`; joint
//! `j ≤ k` moves it along its world axis `W_j = (∂M/∂q_j) M̃` (the analytic Jacobian's column
//! times the reverse end-effector motor, paper eq. 5), at the rate `∂X/∂q_j = W_j X - X W_j`
//! ([`DistanceAlgebra::point_rate`]). A distance's Jacobian row is its rate along each joint's
//! axis. Segments, spheres and capsules reduce to the distance between their closest points
//! (chosen by Euclidean geometry, [`closest`]), held fixed on their bodies: by the envelope
//! theorem that is the derivative of the distance between the shapes.
//!
//! | shapes | measure | DQ Robotics |
//! |---|---|---|
//! | point-point, point-line, line-line, point-segment, segment-segment | squared distance `D = d²` | `*_squared_distance`, `*_distance_jacobian` |
//! | point-plane | signed distance | `point_to_plane_distance` |
//! | sphere-sphere, capsule-capsule, a sphere or capsule and a point or segment, sphere-plane, capsule-plane | distance between the surfaces (negative inside) | — |

pub mod closest;
mod shapes;

pub use shapes::{ArmShapes, Body, LinkCapsule, Placed, Shape, PANDA_RADII};

use crate::kinematics::{column_rate, ChainState, KinematicsBackend, OwnKinematics};
use crate::space::{CdtsBackend, CdtsState};
use cdts_algebra::{AlgebraError, CoefficientVector, DistanceAlgebra, MotorChart};
use nalgebra::Vector3;
use std::fmt;

/// An algebra the distances run on.
pub trait Measuring: DistanceAlgebra<Scalar = f64> + OwnKinematics {}
impl<A: DistanceAlgebra<Scalar = f64> + OwnKinematics> Measuring for A {}

/// Why a distance could not be measured.
#[derive(Clone, Debug, PartialEq)]
pub enum CollisionError {
    /// No distance between these two kinds of shape.
    Unsupported {
        /// The first shape's kind.
        first: &'static str,
        /// The second's.
        second: &'static str,
    },
    /// A body names an arm or a joint that is not there.
    UnknownBody(Body),
    /// A shape is degenerate (a zero direction or normal, a negative radius, a non-finite number).
    Degenerate(String),
    /// The Jacobian row has the wrong length.
    RowLength {
        /// Expected (the joints of all arms).
        expected: usize,
        /// Given.
        found: usize,
    },
}

impl fmt::Display for CollisionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CollisionError::Unsupported { first, second } => {
                write!(f, "no distance between a {first} and a {second}")
            }
            CollisionError::UnknownBody(body) => write!(f, "no such body: {body:?}"),
            CollisionError::Degenerate(why) => write!(f, "degenerate shape: {why}"),
            CollisionError::RowLength { expected, found } => {
                write!(f, "the Jacobian row has {found} entries, expected {expected}")
            }
        }
    }
}

impl std::error::Error for CollisionError {}

impl From<AlgebraError> for CollisionError {
    fn from(e: AlgebraError) -> Self {
        CollisionError::Degenerate(e.to_string())
    }
}

/// What a [`Distance`]'s value is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Measure {
    /// The squared distance `D = d²`.
    Squared,
    /// The signed distance from a plane (positive on its normal's side).
    Signed,
    /// The distance between two surfaces (negative when they overlap).
    Surface,
}

/// A measured distance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Distance {
    /// The value, in metres or square metres as [`Self::measure`] says.
    pub value: f64,
    /// What the value is.
    pub measure: Measure,
    /// The closest points (on the two shapes' axes or centres), in the world.
    pub points: (Vector3<f64>, Vector3<f64>),
}

/// The joint frames and joint axes of the arms, from one kinematics pass each: what every
/// distance of a configuration reads (reuse it: updating allocates nothing).
#[derive(Clone, Debug)]
pub struct BodyFrames<A> {
    frames: Vec<Vec<A>>,
    axes: Vec<Vec<A>>,
    offsets: Vec<usize>,
    zero: A,
}

impl<A: Measuring> BodyFrames<A> {
    /// Buffers for arms of these numbers of joints (their joints numbered in this order).
    pub fn new(dofs: &[usize]) -> Self {
        let offsets = dofs.iter().scan(0, |sum, &n| Some(std::mem::replace(sum, *sum + n))).collect();
        let zero = A::from_coefficients(&<A::Coefficients as CoefficientVector<f64>>::zeros());
        BodyFrames {
            frames: dofs.iter().map(|&n| vec![A::identity(); n]).collect(),
            axes: dofs.iter().map(|&n| vec![zero; n]).collect(),
            offsets,
            zero,
        }
    }

    /// For the two arms of a CDTS state.
    pub fn of_cdts<B: CdtsBackend>(state: &CdtsState<A, B>) -> Self {
        let mut frames = Self::new(&[state.arm1.dof(), state.arm2.dof()]);
        frames.update_cdts(state);
        frames
    }

    /// Reads arm `arm`'s joint frames `F_k` and world joint axes `W_j` from its evaluated state.
    pub fn update<B: KinematicsBackend>(&mut self, arm: usize, state: &ChainState<A, B>) {
        let reverse = state.ee.reverse();
        for (k, frame) in self.frames[arm].iter_mut().enumerate() {
            *frame = state.frame(k);
        }
        for (j, axis) in self.axes[arm].iter_mut().enumerate() {
            *axis = column_rate::<A>(&state.jacobian, j).compose(&reverse);
        }
    }

    /// [`Self::update`] for both arms of a CDTS state.
    pub fn update_cdts<B: CdtsBackend>(&mut self, state: &CdtsState<A, B>) {
        self.update(0, &state.arm1);
        self.update(1, &state.arm2);
    }

    /// The number of joints of all arms (the length of a Jacobian row).
    pub fn dof(&self) -> usize {
        self.frames.iter().map(Vec::len).sum()
    }

    fn check(&self, body: Body) -> Result<(), CollisionError> {
        match body {
            Body::World => Ok(()),
            Body::Link { arm, joint } if self.frames.get(arm).is_some_and(|f| joint < f.len()) => Ok(()),
            _ => Err(CollisionError::UnknownBody(body)),
        }
    }

    /// The motor of a body (the identity for the world).
    fn motor(&self, body: Body) -> A {
        match body {
            Body::World => A::identity(),
            Body::Link { arm, joint } => self.frames[arm][joint],
        }
    }

    /// The velocity of `body` when joint column `c` moves (zero if it does not move it).
    fn velocity(&self, body: Body, c: usize) -> &A {
        match body {
            Body::Link { arm, joint } if c >= self.offsets[arm] && c - self.offsets[arm] <= joint => {
                &self.axes[arm][c - self.offsets[arm]]
            }
            _ => &self.zero,
        }
    }

    /// Writes `row[c] = rate(W_x(c), W_y(c))` for every joint column.
    fn fill(&self, x: Body, y: Body, row: &mut [f64], rate: impl Fn(&A, &A) -> f64) {
        for (c, entry) in row.iter_mut().enumerate() {
            let (wx, wy) = (self.velocity(x, c), self.velocity(y, c));
            *entry = if std::ptr::eq(wx, &self.zero) && std::ptr::eq(wy, &self.zero) { 0.0 } else { rate(wx, wy) };
        }
    }
}

fn finite(v: &Vector3<f64>) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn check_shape(shape: &Shape) -> Result<(), CollisionError> {
    let ok = match shape {
        Shape::Point(p) => finite(p),
        Shape::Line { point, direction } => finite(point) && finite(direction),
        Shape::Plane { normal, offset } => finite(normal) && offset.is_finite(),
        Shape::Segment(a, b) => finite(a) && finite(b),
        Shape::Sphere { center, radius } => finite(center) && radius.is_finite() && *radius >= 0.0,
        Shape::Capsule { a, b, radius } => finite(a) && finite(b) && radius.is_finite() && *radius >= 0.0,
    };
    if ok {
        Ok(())
    } else {
        Err(CollisionError::Degenerate(format!("a {} with a non-finite coordinate or a negative radius", shape.kind())))
    }
}

/// A segment's axis (`(a, a)` for a sphere's centre) and radius, for the shapes that are
/// "within a radius of a segment".
fn rounded(shape: &Shape) -> Option<(Vector3<f64>, Vector3<f64>, f64)> {
    match *shape {
        Shape::Point(p) => Some((p, p, 0.0)),
        Shape::Segment(a, b) => Some((a, b, 0.0)),
        Shape::Sphere { center, radius } => Some((center, center, radius)),
        Shape::Capsule { a, b, radius } => Some((a, b, radius)),
        _ => None,
    }
}

/// The distance between two placed primitives (see the module's table), and, with `row`, its
/// Jacobian with respect to all joints (`row.len()` = [`BodyFrames::dof`]): of the squared
/// distance for [`Measure::Squared`], of the distance itself otherwise (zero where the
/// distance between two axes vanishes and has no derivative).
pub fn distance<A: Measuring>(
    frames: &BodyFrames<A>,
    x: &Placed,
    y: &Placed,
    mut row: Option<&mut [f64]>,
) -> Result<Distance, CollisionError> {
    let d = measure_pair(frames, x, y, row.as_deref_mut())?;
    let finite = d.value.is_finite() && row.is_none_or(|r| r.iter().all(|v| v.is_finite()));
    if !finite {
        return Err(CollisionError::Degenerate(
            "the distance or its Jacobian is beyond double precision (coordinates too large)".into(),
        ));
    }
    Ok(d)
}

fn measure_pair<A: Measuring>(
    frames: &BodyFrames<A>,
    x: &Placed,
    y: &Placed,
    row: Option<&mut [f64]>,
) -> Result<Distance, CollisionError> {
    frames.check(x.body)?;
    frames.check(y.body)?;
    check_shape(&x.shape)?;
    check_shape(&y.shape)?;
    if let Some(row) = &row {
        if row.len() != frames.dof() {
            return Err(CollisionError::RowLength { expected: frames.dof(), found: row.len() });
        }
    }
    let unsupported = || CollisionError::Unsupported { first: x.shape.kind(), second: y.shape.kind() };
    let bare = |s: &Shape| matches!(s, Shape::Point(_) | Shape::Segment(..));
    if let (Some(_), Some(_)) = (rounded(&x.shape), rounded(&y.shape)) {
        let measure = if bare(&x.shape) && bare(&y.shape) { Measure::Squared } else { Measure::Surface };
        return rounded_pair(frames, x, y, row, measure);
    }
    match (&x.shape, &y.shape) {
        (Shape::Line { .. }, Shape::Point(_)) | (Shape::Plane { .. }, Shape::Point(_)) => {
            measure_pair(frames, y, x, row)
        }
        (Shape::Point(p), Shape::Line { point, direction }) => {
            point_line(frames, (x.body, p), (y.body, point, direction), row)
        }
        (Shape::Point(p), Shape::Plane { normal, offset }) => {
            point_plane(frames, (x.body, p, 0.0), (y.body, normal, *offset), row, Measure::Signed)
        }
        (Shape::Line { point: p1, direction: u1 }, Shape::Line { point: p2, direction: u2 }) => {
            line_line(frames, (x.body, p1, u1), (y.body, p2, u2), row)
        }
        (Shape::Plane { .. }, Shape::Sphere { .. } | Shape::Capsule { .. }) => measure_pair(frames, y, x, row),
        (Shape::Sphere { .. } | Shape::Capsule { .. }, Shape::Plane { normal, offset }) => {
            let (a, b, r) = rounded(&x.shape).ok_or_else(unsupported)?;
            // The end nearer the plane (a capsule's distance is that of its nearer end).
            let plane = A::moved_plane(&A::plane(normal, *offset)?, &frames.motor(y.body));
            let m = frames.motor(x.body);
            let side = |p: &Vector3<f64>| A::point_plane(&A::moved_point(&A::point(p), &m), &plane);
            let end = if side(&a) <= side(&b) { a } else { b };
            point_plane(frames, (x.body, &end, r), (y.body, normal, *offset), row, Measure::Surface)
        }
        _ => Err(unsupported()),
    }
}

/// The squared distance (or, for [`Measure::Surface`], the distance between the surfaces) of two
/// shapes within a radius of a segment: the closest points of the axes, measured by the algebra.
fn rounded_pair<A: Measuring>(
    frames: &BodyFrames<A>,
    x: &Placed,
    y: &Placed,
    row: Option<&mut [f64]>,
    measure: Measure,
) -> Result<Distance, CollisionError> {
    let unsupported = || CollisionError::Unsupported { first: x.shape.kind(), second: y.shape.kind() };
    let ((a1, b1, r1), (a2, b2, r2)) =
        (rounded(&x.shape).ok_or_else(unsupported)?, rounded(&y.shape).ok_or_else(unsupported)?);
    let (m1, m2) = (frames.motor(x.body), frames.motor(y.body));
    let world = |p: &Vector3<f64>, m: &A| A::position(&A::moved_point(&A::point(p), m));
    let (w1, v1, w2, v2) = (world(&a1, &m1), world(&b1, &m1), world(&a2, &m2), world(&b2, &m2));
    let (s, t) = closest::segment_segment(&w1, &v1, &w2, &v2);
    let (p1, p2) = (w1 + (v1 - w1) * s, w2 + (v2 - w2) * t);
    // The closest points as points of the algebra (at their world positions: equal to the moved
    // local points), whose rates are those of the material points of their bodies.
    let (x1, x2) = (A::point(&p1), A::point(&p2));
    let squared = A::point_point(&x1, &x2);
    let (value, scale) = match measure {
        Measure::Squared => (squared, 1.0),
        _ => {
            let d = squared.max(0.0).sqrt();
            (d - r1 - r2, if d > 0.0 { 0.5 / d } else { 0.0 })
        }
    };
    if let Some(row) = row {
        frames.fill(x.body, y.body, row, |wx, wy| {
            scale * A::point_point_rate(&x1, &A::point_rate(&x1, wx), &x2, &A::point_rate(&x2, wy))
        });
    }
    Ok(Distance { value, measure, points: (p1, p2) })
}

fn point_line<A: Measuring>(
    frames: &BodyFrames<A>,
    (xb, p): (Body, &Vector3<f64>),
    (lb, point, direction): (Body, &Vector3<f64>, &Vector3<f64>),
    row: Option<&mut [f64]>,
) -> Result<Distance, CollisionError> {
    let x = A::moved_point(&A::point(p), &frames.motor(xb));
    let l = A::moved_line(&A::line(point, direction)?, &frames.motor(lb));
    if let Some(row) = row {
        frames.fill(xb, lb, row, |wx, wl| A::point_line_rate(&x, &A::point_rate(&x, wx), &l, &A::line_rate(&l, wl)));
    }
    let (px, m) = (A::position(&x), frames.motor(lb));
    let (q, u) = (m.transform_point(point), m.rotate(&direction.normalize()));
    Ok(Distance { value: A::point_line(&x, &l), measure: Measure::Squared, points: (px, q + u * (px - q).dot(&u)) })
}

fn point_plane<A: Measuring>(
    frames: &BodyFrames<A>,
    (xb, p, radius): (Body, &Vector3<f64>, f64),
    (pb, normal, offset): (Body, &Vector3<f64>, f64),
    row: Option<&mut [f64]>,
    measure: Measure,
) -> Result<Distance, CollisionError> {
    let x = A::moved_point(&A::point(p), &frames.motor(xb));
    let plane = A::moved_plane(&A::plane(normal, offset)?, &frames.motor(pb));
    if let Some(row) = row {
        frames.fill(xb, pb, row, |wx, wp| {
            A::point_plane_rate(&x, &A::point_rate(&x, wx), &plane, &A::plane_rate(&plane, wp))
        });
    }
    let d = A::point_plane(&x, &plane);
    let px = A::position(&x);
    let n = frames.motor(pb).rotate(&normal.normalize());
    Ok(Distance { value: d - radius, measure, points: (px, px - n * d) })
}

fn line_line<A: Measuring>(
    frames: &BodyFrames<A>,
    (b1, p1, u1): (Body, &Vector3<f64>, &Vector3<f64>),
    (b2, p2, u2): (Body, &Vector3<f64>, &Vector3<f64>),
    row: Option<&mut [f64]>,
) -> Result<Distance, CollisionError> {
    let (m1, m2) = (frames.motor(b1), frames.motor(b2));
    let (l1, l2) = (A::moved_line(&A::line(p1, u1)?, &m1), A::moved_line(&A::line(p2, u2)?, &m2));
    if let Some(row) = row {
        frames.fill(b1, b2, row, |w1, w2| A::line_line_rate(&l1, &A::line_rate(&l1, w1), &l2, &A::line_rate(&l2, w2)));
    }
    // The closest points of the two lines (long segments' closest points, for the record).
    let far = 1e6;
    let (q1, v1, q2, v2) =
        (m1.transform_point(p1), m1.rotate(&u1.normalize()), m2.transform_point(p2), m2.rotate(&u2.normalize()));
    let (s, t) = closest::segment_segment(&(q1 - v1 * far), &(q1 + v1 * far), &(q2 - v2 * far), &(q2 + v2 * far));
    let points = (q1 + v1 * (far * (2.0 * s - 1.0)), q2 + v2 * (far * (2.0 * t - 1.0)));
    Ok(Distance { value: A::line_line(&l1, &l2), measure: Measure::Squared, points })
}
