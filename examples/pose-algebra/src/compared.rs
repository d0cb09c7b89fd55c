//! The pose in the library's comparison and task catalogue: its tasks (the pose formulations)
//! and its entry in `compare` ([`PoseCompared`]).

use crate::Pose;
use cdts::compare::kernels::{motor_kernel, Instance, Workcell};
use cdts::compare::solves::{pose_solve, SolveMeasure};
use cdts::compare::Compared;
use cdts_algebra::counted::Counted;
use cdts_algebra::Scalar;
use cdts_api::tasks::{pose_task, MotorTasks, TaskBuildError, TaskKind, TaskSpec};
use cdts_conformal::ConformalBackend;
use cdts_core::space::{CdtsBackend, CdtsState};
use cdts_core::tasks::BoxedResidual;
use std::time::Duration;

/// The pose's formulas: its translation, rotation and logarithm; it has no primitives.
impl<T: Scalar> MotorTasks for Pose<T> {
    fn expression(kind: TaskKind) -> Result<&'static str, &'static str> {
        match kind {
            TaskKind::ReachMotor | TaskKind::ReachPose => Ok("log(x̃t x) in SE(3)"),
            TaskKind::Position => Ok("t - p"),
            TaskKind::Distance => Ok("|t1 - t2|² - d²"),
            TaskKind::PointOnPlane => Ok("n·t - d"),
            TaskKind::LineAlignment => Ok("(R1 u1, p1 × R1 u1) × (R2 u2, p2 × R2 u2)"),
            TaskKind::AbsoluteAxis => Ok("(u, ta × u) × (Ra u, ta × Ra u)"),
            TaskKind::JointTarget => Ok("q - q0"),
            TaskKind::JointLimits => Ok("q - clamp(q)"),
            _ => Err("a pose has no primitives (points, spheres, point pairs) of its own"),
        }
    }

    fn own<B: CdtsBackend>(spec: &TaskSpec) -> Result<Option<BoxedResidual<CdtsState<Self, B>>>, TaskBuildError> {
        pose_task::<Self, CdtsState<Self, B>>(spec)
    }
}

/// The pose beside DQ, CGA and PGA in `compare`: every kernel of a representation of rigid
/// motions (kinematics, the CDTS, the pose tasks, the reach-pose IK and the MPC step).
pub struct PoseCompared;

impl Compared for PoseCompared {
    const NAME: &'static str = "pose";

    fn instance<T: Scalar, B: ConformalBackend>(kernel: &str, cell: &Workcell) -> Option<Box<dyn Instance<T>>> {
        motor_kernel::<Pose<T>, B>(kernel, cell)
    }

    fn solve<B: ConformalBackend>(kernel: &str, budget: Duration) -> Result<Option<SolveMeasure>, String> {
        pose_solve::<Pose<f64>, Pose<Counted>, B>(kernel, budget)
    }
}
