//! The task catalogue: every task the program knows as plain data ([`TaskSpec`]), the one
//! expressiveness table (which algebra expresses which task, and by which formula: [`TABLE`]),
//! and the builder of each algebra's own formulation ([`TaskBuilder`]: CGA's primitives and point
//! pair, PGA's points and planes, DQ-CDTS's motor-algebra formulations otherwise).
//!
//! `cdts tasks`, `cdts compare`, `cdts experiments` and Python's `cdts.Task` all read this table
//! and build through this trait; a task an algebra does not express is a typed error saying so.
//!
//! ```
//! use cdts_api::registry::Algebra;
//! use cdts_api::tasks::{expresses, TaskBuilder, TaskKind, TaskSpec};
//! use cdts_conformal::ConformalState;
//! use cdts_core::space::CdtsState;
//! use nalgebra::Vector3;
//!
//! let reach = TaskSpec::CooperativePoint(Vector3::new(0.4, 0.3, 0.3));
//! assert!(expresses(Algebra::Cga, TaskKind::CooperativePoint) && !expresses(Algebra::Dq, TaskKind::CooperativePoint));
//! assert!(ConformalState::<cdts_cga::Motor<f64>>::task(&reach).is_ok());
//! assert!(CdtsState::<cdts_dq::DualQuaternion<f64>>::task(&reach).is_err());
//! ```

use crate::registry::Algebra;
use cdts_algebra::{lit, CoefficientVector, LogConvention, MotorAlgebra, MotorChart, RigidMotion, Scalar};
use cdts_conformal::tasks::{self as conformal, axis_line, Containment, CooperativePointReach, PrimitiveReach};
use cdts_conformal::{ConformalBackend, ConformalState};
use cdts_core::kinematics::OwnKinematics;
use cdts_core::space::{CdtsBackend, CdtsState};
use cdts_core::tasks::generic::{self, line_element};
use cdts_core::tasks::joint::{JointLimits, JointTarget};
use cdts_core::tasks::projective::{PlaneIncidence, PointDistance};
use cdts_core::tasks::{pose, BoxedResidual, CdtsView, MotorSource};
use nalgebra::{UnitQuaternion, Vector3};
use std::fmt;

/// A task in plain data, built into a residual per algebra by [`TaskBuilder::task`].
#[derive(Clone, Debug)]
pub enum TaskSpec {
    /// `log(M̃t M)` (eq. 15) to a motor given by its 8 coefficients in the arm's algebra.
    ReachMotor { source: MotorSource, motor: Vec<f64> },
    /// `log(M̃t M)` (eq. 15) to a pose.
    ReachPose { source: MotorSource, rotation: UnitQuaternion<f64>, translation: Vector3<f64> },
    /// The origin of `source` at a point.
    Position { source: MotorSource, target: Vector3<f64> },
    /// The distance between the end effectors (eq. 21).
    Distance(f64),
    /// The origin of `source` on the plane `n·x = offset` (eq. 16).
    PointOnPlane { source: MotorSource, normal: Vector3<f64>, offset: f64 },
    /// The origin of `source` on a sphere (eq. 16).
    PointOnSphere { source: MotorSource, center: Vector3<f64>, radius: f64 },
    /// Two end-effector lines (point, direction in each end effector's frame) collinear (eq. 24).
    LineAlignment { lines: [(Vector3<f64>, Vector3<f64>); 2] },
    /// The absolute frame's z-axis along a world axis (eq. 25).
    AbsoluteAxis(Vector3<f64>),
    /// The cooperative point pair through a point (eq. 17, 22).
    CooperativePoint(Vector3<f64>),
    /// Both end effectors on a circle (eq. 19, 23).
    PointPairInCircle { center: Vector3<f64>, normal: Vector3<f64>, radius: f64 },
    /// Both end effectors on a sphere (eq. 19).
    PointPairInSphere { center: Vector3<f64>, radius: f64 },
    /// Both end effectors on a plane (eq. 19).
    PointPairInPlane { normal: Vector3<f64>, offset: f64 },
    /// `q - q0`.
    JointTarget(Vec<f64>),
    /// `q - clamp(q, lower, upper)`.
    JointLimits { lower: Vec<f64>, upper: Vec<f64> },
}

/// The kinds of tasks: the rows of [`TABLE`] (the multi-arm ones have no two-arm [`TaskSpec`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TaskKind {
    ReachMotor,
    ReachPose,
    Position,
    Distance,
    PointOnPlane,
    PointOnSphere,
    LineAlignment,
    AbsoluteAxis,
    CooperativePoint,
    PointPairInCircle,
    PointPairInSphere,
    PointPairInPlane,
    JointTarget,
    JointLimits,
    /// N arms: the mean motor `exp((1/N) Σ log M_i)` to a pose.
    MeanMotor,
    /// N arms: the cooperative circle `X1 ∧ X2 ∧ X3` or its similarity to a target.
    CooperativeCircle,
    /// N arms: the cooperative sphere `X1 ∧ … ∧ X4` or its similarity to a target.
    CooperativeSphere,
}

/// One row of the expressiveness table: a task and each algebra's formula for it (`None`: the
/// algebra does not express it, with the reason).
#[derive(Clone, Copy, Debug)]
pub struct Expression {
    /// The task kind.
    pub kind: TaskKind,
    /// Its name in reports.
    pub name: &'static str,
    /// The paper's equation.
    pub equation: &'static str,
    /// CGA-CDTS's formula.
    pub cga: Result<&'static str, &'static str>,
    /// DQ-CDTS's formula.
    pub dq: Result<&'static str, &'static str>,
    /// PGA-CDTS's formula.
    pub pga: Result<&'static str, &'static str>,
}

const NO_POINT_PAIR: &str = "no point pair";
const NO_ROUND: &str = "no sphere or circle primitive";
/// DQ-CDTS's motor-algebra formulation, in PGA's products.
const IN_PGA: &str = "DQ's, in PGA's products";

/// The one expressiveness table: which algebra expresses which task, and by which formula.
pub const TABLE: &[Expression] = &[
    row(
        TaskKind::ReachPose,
        "reach a motor (relative, absolute or an arm's)",
        "15",
        Ok("log(M̃t M) in CGA"),
        Ok("log(M̃t M) in DQ"),
        Ok("log(M̃t M) in PGA"),
    ),
    row(
        TaskKind::ReachMotor,
        "reach a motor given by its coefficients",
        "15",
        Ok("log(M̃t M) in CGA"),
        Ok("log(M̃t M) in DQ"),
        Ok("log(M̃t M) in PGA"),
    ),
    row(TaskKind::Position, "end effector at a point", "—", Ok("t - t_target"), Ok("t - t_target"), Ok(IN_PGA)),
    row(
        TaskKind::PointOnPlane,
        "end effector on a plane (per arm)",
        "16",
        Ok("Π ∧ (M1 e0 M̃1)"),
        Ok("n·t1 - d"),
        Ok("p ∧ (M1 e123 M̃1)"),
    ),
    row(
        TaskKind::PointOnSphere,
        "end effector on a sphere (per arm)",
        "16",
        Ok("S ∧ (M1 e0 M̃1)"),
        Err(NO_ROUND),
        Err(NO_ROUND),
    ),
    row(
        TaskKind::CooperativePoint,
        "cooperatively reach a point",
        "17",
        Ok("P_t ∧ P_cdts"),
        Err(NO_POINT_PAIR),
        Err(NO_POINT_PAIR),
    ),
    row(TaskKind::PointPairInCircle, "point pair in a circle", "19", Ok("C × P_cdts"), Err(NO_ROUND), Err(NO_ROUND)),
    row(TaskKind::PointPairInSphere, "point pair in a sphere", "19", Ok("S × P_cdts"), Err(NO_ROUND), Err(NO_ROUND)),
    row(
        TaskKind::PointPairInPlane,
        "point pair in a plane",
        "19",
        Ok("Π × P_cdts"),
        Err("per arm only, stacked (different solutions)"),
        Err(NO_POINT_PAIR),
    ),
    row(
        TaskKind::Distance,
        "end-effector distance",
        "21",
        Ok("-2 X1·X2 - d²"),
        Ok("‖t1 - t2‖² - d²"),
        Ok("‖X1 - X2‖∞² - d²"),
    ),
    row(
        TaskKind::LineAlignment,
        "collinear end-effector lines",
        "24",
        Ok("(M1 L1 M̃1) × (M2 L2 M̃2)"),
        Ok("Plücker (x1 l1 x1*) × (x2 l2 x2*)"),
        Ok(IN_PGA),
    ),
    row(
        TaskKind::AbsoluteAxis,
        "absolute axis",
        "25",
        Ok("(Ta L T̃a) × (Ma L M̃a)"),
        Ok("Plücker (ta l ta*) × (xa l xa*)"),
        Ok(IN_PGA),
    ),
    row(TaskKind::JointTarget, "joint target", "—", Ok("q - q0"), Ok("q - q0"), Ok("q - q0")),
    row(TaskKind::JointLimits, "joint limits", "—", Ok("q - clamp(q)"), Ok("q - clamp(q)"), Ok("q - clamp(q)")),
    row(
        TaskKind::MeanMotor,
        "N arms: mean motor to a pose",
        "—",
        Ok("log(M̃t M̄) in CGA"),
        Ok("log(M̃t M̄) in DQ"),
        Ok("log(M̃t M̄) in PGA"),
    ),
    row(
        TaskKind::CooperativeCircle,
        "N arms: cooperative circle to a circle",
        "—",
        Ok("X1 ∧ X2 ∧ X3, V = T R D"),
        Err(NO_ROUND),
        Err(NO_ROUND),
    ),
    row(
        TaskKind::CooperativeSphere,
        "N arms: cooperative sphere to a sphere",
        "—",
        Ok("X1 ∧ … ∧ X4, V = T D"),
        Err(NO_ROUND),
        Err(NO_ROUND),
    ),
];

const fn row(
    kind: TaskKind,
    name: &'static str,
    equation: &'static str,
    cga: Result<&'static str, &'static str>,
    dq: Result<&'static str, &'static str>,
    pga: Result<&'static str, &'static str>,
) -> Expression {
    Expression { kind, name, equation, cga, dq, pga }
}

/// The table's row of `kind`.
pub fn expression(kind: TaskKind) -> &'static Expression {
    // Cannot fire: TABLE has one row per kind, held by the test `every_kind_has_one_row` (which
    // names every variant in an exhaustive match).
    TABLE.iter().find(|e| e.kind == kind).expect("every task kind has a row")
}

impl Expression {
    /// The algebra's formula for this task, or why it has none.
    pub fn of(&self, algebra: Algebra) -> Result<&'static str, &'static str> {
        match algebra {
            Algebra::Cga => self.cga,
            Algebra::Dq => self.dq,
            Algebra::Pga => self.pga,
        }
    }
}

/// Whether `algebra` expresses tasks of `kind`.
pub fn expresses(algebra: Algebra, kind: TaskKind) -> bool {
    expression(kind).of(algebra).is_ok()
}

impl TaskSpec {
    /// The kind of this task.
    pub fn kind(&self) -> TaskKind {
        match self {
            TaskSpec::ReachMotor { .. } => TaskKind::ReachMotor,
            TaskSpec::ReachPose { .. } => TaskKind::ReachPose,
            TaskSpec::Position { .. } => TaskKind::Position,
            TaskSpec::Distance(_) => TaskKind::Distance,
            TaskSpec::PointOnPlane { .. } => TaskKind::PointOnPlane,
            TaskSpec::PointOnSphere { .. } => TaskKind::PointOnSphere,
            TaskSpec::LineAlignment { .. } => TaskKind::LineAlignment,
            TaskSpec::AbsoluteAxis(_) => TaskKind::AbsoluteAxis,
            TaskSpec::CooperativePoint(_) => TaskKind::CooperativePoint,
            TaskSpec::PointPairInCircle { .. } => TaskKind::PointPairInCircle,
            TaskSpec::PointPairInSphere { .. } => TaskKind::PointPairInSphere,
            TaskSpec::PointPairInPlane { .. } => TaskKind::PointPairInPlane,
            TaskSpec::JointTarget(_) => TaskKind::JointTarget,
            TaskSpec::JointLimits { .. } => TaskKind::JointLimits,
        }
    }
}

/// Why a task could not be built.
#[derive(Clone, Debug, PartialEq)]
pub enum TaskBuildError {
    /// The algebra does not express the task ([`TABLE`] says why).
    NotExpressed {
        /// The task, as given.
        task: String,
        /// The algebra.
        algebra: &'static str,
        /// Why.
        reason: &'static str,
    },
    /// The task's data is degenerate (a zero direction, a flat circle, ...).
    Invalid(String),
}

impl fmt::Display for TaskBuildError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TaskBuildError::NotExpressed { task, algebra, reason } => {
                write!(f, "{task} is not expressible in {algebra}: {reason}")
            }
            TaskBuildError::Invalid(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for TaskBuildError {}

fn invalid(e: impl fmt::Display) -> TaskBuildError {
    TaskBuildError::Invalid(e.to_string())
}

/// The states of an algebra build its own formulation of each task it expresses.
pub trait TaskBuilder: CdtsView + Sized + 'static {
    /// The algebra's name, for messages.
    const NAME: &'static str;

    /// The algebra's formula for a task kind, or why it has none: for the workspace's algebras,
    /// their column of [`TABLE`]; an algebra from another crate says its own (the motor
    /// formulations every motor algebra has: [`motor_expression`]).
    fn expression(kind: TaskKind) -> Result<&'static str, &'static str>;

    /// `spec` in this state's algebra: a [`TaskBuildError::NotExpressed`] where
    /// [`TaskBuilder::expression`] says the algebra has no formula for it.
    fn task(spec: &TaskSpec) -> Result<BoxedResidual<Self>, TaskBuildError> {
        if let Err(reason) = Self::expression(spec.kind()) {
            return Err(TaskBuildError::NotExpressed { task: format!("{spec:?}"), algebra: Self::NAME, reason });
        }
        Self::own(spec)?.ok_or_else(|| invalid(format!("internal: {:?} has no builder in {}", spec.kind(), Self::NAME)))
    }

    /// The algebra's own formulation of a task it expresses (`None` if there is none, which a
    /// test rules out for the workspace's algebras).
    fn own(spec: &TaskSpec) -> Result<Option<BoxedResidual<Self>>, TaskBuildError>;
}

/// What every motor algebra expresses with the formulations written against `MotorAlgebra` alone
/// ([`motor_task`]): the dual quaternions' column of [`TABLE`].
pub fn motor_expression(kind: TaskKind) -> Result<&'static str, &'static str> {
    expression(kind).of(Algebra::Dq)
}

fn vector<T: Scalar>(v: &Vector3<f64>) -> Vector3<T> {
    v.map(lit)
}

fn motor_of<A: RigidMotion>(r: &UnitQuaternion<f64>, t: &Vector3<f64>) -> A {
    let q = r.quaternion();
    let r = UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(lit(q.w), lit(q.i), lit(q.j), lit(q.k)));
    A::from_rotation_translation(&r, &vector(t))
}

/// The tasks every representation of rigid motions has, written against its poses alone (the
/// motor target of eq. 15, positions, distances, points on planes, lines as a point and a
/// direction, joint terms); `Ok(None)` for a task that needs more (primitives, the point pair). What a representation from another crate builds
/// its tasks with ([`MotorTasks::own`]).
pub fn pose_task<A: OwnKinematics, S: CdtsView<Algebra = A> + 'static>(
    spec: &TaskSpec,
) -> Result<Option<BoxedResidual<S>>, TaskBuildError> {
    let d = LogConvention::Decoupled;
    Ok(Some(match spec {
        TaskSpec::ReachMotor { source, motor } => {
            let values: Vec<A::Scalar> = motor.iter().map(|&x| lit(x)).collect();
            let c = <A::Coefficients as CoefficientVector<A::Scalar>>::from_slice(&values).ok_or_else(|| {
                invalid(format!("a {} motor has {} coefficients, not {}", A::NAME, A::BASIS.len(), motor.len()))
            })?;
            Box::new(generic::MotorTarget::new(*source, &A::from_coefficients(&c), d))
        }
        TaskSpec::ReachPose { source, rotation, translation } => {
            Box::new(generic::MotorTarget::new(*source, &motor_of::<A>(rotation, translation), d))
        }
        TaskSpec::Position { source, target } => Box::new(generic::Position { source: *source, target: *target }),
        TaskSpec::Distance(distance) => Box::new(generic::Distance { distance: *distance }),
        TaskSpec::PointOnPlane { source, normal, offset } => {
            Box::new(generic::PointOnPlane::new(*source, normal, *offset).map_err(invalid)?)
        }
        TaskSpec::LineAlignment { lines: [(p1, u1), (p2, u2)] } => {
            Box::new(pose::LineAlignment::new((p1, u1), (p2, u2)).map_err(invalid)?)
        }
        TaskSpec::AbsoluteAxis(axis) => Box::new(pose::AbsoluteAxis::new(axis).map_err(invalid)?),
        TaskSpec::JointTarget(q0) => Box::new(JointTarget { reference: q0.clone() }),
        TaskSpec::JointLimits { lower, upper } => Box::new(JointLimits { lower: lower.clone(), upper: upper.clone() }),
        _ => return Ok(None),
    }))
}

/// The formulations every 8-blade motor algebra has (DQ-CDTS's, written against `MotorAlgebra`
/// alone): [`pose_task`] and the tasks of lines as elements (line alignment, the absolute axis).
pub fn motor_task<A: MotorAlgebra, S: CdtsView<Algebra = A> + 'static>(
    spec: &TaskSpec,
) -> Result<Option<BoxedResidual<S>>, TaskBuildError> {
    Ok(Some(match spec {
        TaskSpec::LineAlignment { lines: [(p1, u1), (p2, u2)] } => Box::new(generic::LineAlignment {
            line1: line_element::<A>(p1, u1).map_err(invalid)?,
            line2: line_element::<A>(p2, u2).map_err(invalid)?,
        }),
        TaskSpec::AbsoluteAxis(axis) => {
            Box::new(generic::AbsoluteAxis { line: line_element::<A>(&Vector3::zeros(), axis).map_err(invalid)? })
        }
        other => return pose_task::<A, S>(other),
    }))
}

/// CGA: its conformal primitives and point pair wherever it has them.
impl<T: Scalar, B: ConformalBackend> TaskBuilder for ConformalState<cdts_cga::Motor<T>, B> {
    const NAME: &'static str = <cdts_cga::Motor<T> as RigidMotion>::NAME;

    fn expression(kind: TaskKind) -> Result<&'static str, &'static str> {
        expression(kind).of(Algebra::Cga)
    }

    fn own(spec: &TaskSpec) -> Result<Option<BoxedResidual<Self>>, TaskBuildError> {
        use cdts_cga::{Circle, Line, Plane, Point, Sphere};
        type A<T> = cdts_cga::Motor<T>;
        Ok(Some(match spec {
            TaskSpec::Distance(distance) => Box::new(conformal::ConformalDistance { distance: *distance }),
            TaskSpec::PointOnPlane { source, normal, offset } => {
                let plane = Plane::from_normal_distance(&vector(normal), lit(*offset)).map_err(invalid)?;
                Box::new(PrimitiveReach::<A<T>, Point<T>>::point(*source, &plane).ok_or_else(|| invalid("grade"))?)
            }
            TaskSpec::PointOnSphere { source, center, radius } => {
                let sphere = Sphere::from_center_radius(&vector(center), lit(*radius)).map_err(invalid)?;
                Box::new(PrimitiveReach::<A<T>, Point<T>>::point(*source, &sphere).ok_or_else(|| invalid("grade"))?)
            }
            TaskSpec::LineAlignment { lines: [(p1, u1), (p2, u2)] } => Box::new(conformal::LineAlignment::<A<T>> {
                line1: Line::from_point_direction(&vector(p1), &vector(u1)).map_err(invalid)?,
                line2: Line::from_point_direction(&vector(p2), &vector(u2)).map_err(invalid)?,
            }),
            TaskSpec::AbsoluteAxis(axis) => {
                Box::new(conformal::AbsoluteAxis::<A<T>> { line: axis_line::<A<T>>(axis).map_err(invalid)? })
            }
            TaskSpec::CooperativePoint(p) => Box::new(CooperativePointReach::<A<T>>::new(&vector(p))),
            TaskSpec::PointPairInCircle { center, normal, radius } => {
                let circle = Circle::from_center_radius_normal(&vector(center), lit(*radius), &vector(normal));
                Box::new(Containment { target: circle.map_err(invalid)? })
            }
            TaskSpec::PointPairInSphere { center, radius } => {
                let sphere = Sphere::from_center_radius(&vector(center), lit(*radius)).map_err(invalid)?;
                Box::new(Containment { target: sphere })
            }
            TaskSpec::PointPairInPlane { normal, offset } => {
                let plane = Plane::from_normal_distance(&vector(normal), lit(*offset)).map_err(invalid)?;
                Box::new(Containment { target: plane })
            }
            other => return motor_task::<A<T>, Self>(other),
        }))
    }
}

/// The tasks of a representation's CDTS states, by the representation: the dual quaternions,
/// PGA, and any representation from another crate (which implements this for its own type; the
/// states' builder [`TaskBuilder`] follows for every backend).
pub trait MotorTasks: OwnKinematics {
    /// The representation's formula for a task kind, or why it has none ([`motor_expression`]
    /// for the formulations every motor algebra has).
    fn expression(kind: TaskKind) -> Result<&'static str, &'static str>;
    /// The representation's own formulation of a task it expresses ([`motor_task`] or
    /// [`pose_task`] for the generic ones).
    fn own<B: CdtsBackend>(spec: &TaskSpec) -> Result<Option<BoxedResidual<CdtsState<Self, B>>>, TaskBuildError>;
}

impl<A: MotorTasks, B: CdtsBackend> TaskBuilder for CdtsState<A, B> {
    const NAME: &'static str = A::NAME;

    fn expression(kind: TaskKind) -> Result<&'static str, &'static str> {
        A::expression(kind)
    }

    fn own(spec: &TaskSpec) -> Result<Option<BoxedResidual<Self>>, TaskBuildError> {
        A::own::<B>(spec)
    }
}

/// DQ: DQ-CDTS's formulations throughout.
impl<T: Scalar> MotorTasks for cdts_dq::DualQuaternion<T> {
    fn expression(kind: TaskKind) -> Result<&'static str, &'static str> {
        expression(kind).of(Algebra::Dq)
    }

    fn own<B: CdtsBackend>(spec: &TaskSpec) -> Result<Option<BoxedResidual<CdtsState<Self, B>>>, TaskBuildError> {
        motor_task::<Self, CdtsState<Self, B>>(spec)
    }
}

/// PGA: its own points and planes where it has them, DQ-CDTS's otherwise.
impl<T: Scalar> MotorTasks for cdts_pga::Motor<T> {
    fn expression(kind: TaskKind) -> Result<&'static str, &'static str> {
        expression(kind).of(Algebra::Pga)
    }

    fn own<B: CdtsBackend>(spec: &TaskSpec) -> Result<Option<BoxedResidual<CdtsState<Self, B>>>, TaskBuildError> {
        Ok(Some(match spec {
            TaskSpec::Distance(distance) => Box::new(PointDistance { distance: *distance }),
            TaskSpec::PointOnPlane { source, normal, offset } => {
                Box::new(PlaneIncidence::<Self>::new(*source, &vector(normal), lit(*offset)).map_err(invalid)?)
            }
            other => return motor_task::<Self, CdtsState<Self, B>>(other),
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cdts_algebra::Canonical;

    type Cga = ConformalState<cdts_cga::Motor<f64>, Canonical>;
    type Dq = CdtsState<cdts_dq::DualQuaternion<f64>, Canonical>;
    type Pga = CdtsState<cdts_pga::Motor<f64>, Canonical>;

    /// One task of every two-arm kind.
    fn every_spec() -> Vec<TaskSpec> {
        let (x, z) = (Vector3::x(), Vector3::z());
        let p = Vector3::new(0.4, 0.1, 0.3);
        vec![
            TaskSpec::ReachMotor { source: MotorSource::Relative, motor: vec![1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0] },
            TaskSpec::ReachPose { source: MotorSource::Absolute, rotation: UnitQuaternion::identity(), translation: p },
            TaskSpec::Position { source: MotorSource::Arm1, target: p },
            TaskSpec::Distance(0.3),
            TaskSpec::PointOnPlane { source: MotorSource::Arm1, normal: z, offset: 0.4 },
            TaskSpec::PointOnSphere { source: MotorSource::Arm1, center: p, radius: 0.2 },
            TaskSpec::LineAlignment { lines: [(Vector3::zeros(), x), (Vector3::zeros(), x)] },
            TaskSpec::AbsoluteAxis(z),
            TaskSpec::CooperativePoint(p),
            TaskSpec::PointPairInCircle { center: p, normal: z, radius: 0.2 },
            TaskSpec::PointPairInSphere { center: p, radius: 0.2 },
            TaskSpec::PointPairInPlane { normal: z, offset: 0.4 },
            TaskSpec::JointTarget(vec![0.0; 14]),
            TaskSpec::JointLimits { lower: vec![-1.0; 14], upper: vec![1.0; 14] },
        ]
    }

    #[test]
    fn every_algebra_has_a_formulation_exactly_where_the_table_says_it_expresses_the_task() {
        for spec in every_spec() {
            let own = [
                Cga::own(&spec).map(|t| t.is_some()),
                Dq::own(&spec).map(|t| t.is_some()),
                Pga::own(&spec).map(|t| t.is_some()),
            ];
            for (algebra, own) in Algebra::ALL.into_iter().zip(own) {
                let expressed = expresses(algebra, spec.kind());
                assert_eq!(own, Ok(expressed), "{spec:?} in {}: the builder and the table disagree", algebra.name());
                let built = match algebra {
                    Algebra::Cga => Cga::task(&spec).err(),
                    Algebra::Dq => Dq::task(&spec).err(),
                    Algebra::Pga => Pga::task(&spec).err(),
                };
                assert_eq!(built.is_none(), expressed, "{spec:?} in {}: {built:?}", algebra.name());
            }
        }
    }

    #[test]
    fn every_kind_has_one_row() {
        use TaskKind::*;
        let every = [
            ReachMotor,
            ReachPose,
            Position,
            Distance,
            PointOnPlane,
            PointOnSphere,
            LineAlignment,
            AbsoluteAxis,
            CooperativePoint,
            PointPairInCircle,
            PointPairInSphere,
            PointPairInPlane,
            JointTarget,
            JointLimits,
            MeanMotor,
            CooperativeCircle,
            CooperativeSphere,
        ];
        // A new kind fails to compile in this match: the reminder to list it above as well.
        for kind in every {
            match kind {
                ReachMotor | ReachPose | Position | Distance | PointOnPlane | PointOnSphere | LineAlignment
                | AbsoluteAxis | CooperativePoint | PointPairInCircle | PointPairInSphere | PointPairInPlane
                | JointTarget | JointLimits | MeanMotor | CooperativeCircle | CooperativeSphere => {}
            }
            assert_eq!(TABLE.iter().filter(|e| e.kind == kind).count(), 1, "{kind:?}");
        }
        assert_eq!(TABLE.len(), every.len());
        for e in TABLE {
            assert_eq!(TABLE.iter().filter(|f| f.kind == e.kind).count(), 1, "{:?}", e.kind);
        }
        assert_eq!(every_spec().len(), TABLE.len() - 3, "a spec of every two-arm kind");
    }
}
