//! The kernels `cdts compare` measures, written once over the algebra and the scalar: the same
//! code runs in `f64` (timed), in the counted scalar (operation counts), in double-double (the
//! reference for the rounding error) and in `f32`.
//!
//! Each task kernel is a task of the catalogue ([`cdts_api::tasks`]) in the algebra's own
//! formulation, as the expressiveness table lists them (CGA's conformal primitives, PGA's points
//! and planes, DQ's Plücker lines and translations); a task an algebra does not express has no
//! instance for it.

use cdts_algebra::MotorChart;
use cdts_algebra::{CoefficientVector, ConformalAlgebra, ConformalPrimitive, LogConvention, Scalar};
use cdts_api::tasks::{TaskBuilder, TaskSpec};
use cdts_conformal::ConformalBackend;
use cdts_conformal::{ConformalDualArm, ConformalState};
use cdts_core::kinematics::Chain;
use cdts_core::kinematics::OwnKinematics;
use cdts_core::robot::{ArmModel, Pose};
use cdts_core::space::{CdtsBackend, CdtsState, DualArm};
use cdts_core::tasks::{CdtsView, Evaluator, MotorSource, Residual, ScalarOf};
use nalgebra::{DMatrix, DVector, UnitQuaternion, Vector3};

/// Every kernel, in report order: the kinematics, the CDTS, the point pair, each task residual
/// with its Jacobian, then the solves (in [`super::solves`]).
pub const KINEMATIC_KERNELS: [&str; 12] = [
    "fk",
    "jacobian",
    "cdts",
    "cdts_screw",
    "pointpair",
    "task_reach_motor",
    "task_distance",
    "task_point_on_plane",
    "task_line_alignment",
    "task_absolute_axis",
    "task_reach_point",
    "task_reach_sphere",
];

/// A kernel prepared for one algebra and scalar: [`Instance::prepare`] does what the kernel
/// reads but does not own (the CDTS state a task reads), [`Instance::run`] is the work measured,
/// [`Instance::outputs`] every number it produced.
pub trait Instance<T> {
    /// Work before the measured part (nothing for the kinematics kernels).
    fn prepare(&mut self, _q: &[T]) -> Result<(), String> {
        Ok(())
    }
    /// The measured work.
    fn run(&mut self, q: &[T]) -> Result<(), String>;
    /// Everything the kernel computed, flattened.
    fn outputs(&self) -> Vec<T>;
}

/// The workcell a kernel runs on: the Panda model, two bases and the log convention.
#[derive(Clone, Debug)]
pub struct Workcell {
    /// The arm model (both arms).
    pub model: ArmModel,
    /// Arm 1's and arm 2's base poses.
    pub bases: [Pose; 2],
}

impl Workcell {
    fn arms<A: OwnKinematics, B: CdtsBackend>(&self, convention: LogConvention) -> DualArm<A, B> {
        let [b1, b2] = &self.bases;
        DualArm::new(Chain::new(self.model.clone(), b1), Chain::new(self.model.clone(), b2), convention)
    }
}

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// Forward kinematics of arm 1: its end-effector motor.
struct Fk<A: OwnKinematics, B: CdtsBackend> {
    arms: DualArm<A, B>,
    ee: A,
}

impl<A: OwnKinematics, B: CdtsBackend> Instance<A::Scalar> for Fk<A, B> {
    fn run(&mut self, q: &[A::Scalar]) -> Result<(), String> {
        self.ee = self.arms.arm1.forward(&q[..self.arms.arm1.dof()]).map_err(err)?;
        Ok(())
    }
    fn outputs(&self) -> Vec<A::Scalar> {
        self.ee.coefficients().as_slice().to_vec()
    }
}

/// Arm 1's kinematics pass: its motor and analytic Jacobian (eq. 4-5).
struct Jacobian<A: OwnKinematics, B: CdtsBackend> {
    arms: DualArm<A, B>,
    state: CdtsState<A, B>,
}

impl<A: OwnKinematics, B: CdtsBackend> Instance<A::Scalar> for Jacobian<A, B> {
    fn run(&mut self, q: &[A::Scalar]) -> Result<(), String> {
        self.arms.arm1.evaluate(&q[..self.arms.arm1.dof()], &mut self.state.arm1).map_err(err)
    }
    fn outputs(&self) -> Vec<A::Scalar> {
        let a = &self.state.arm1;
        a.ee.coefficients().as_slice().iter().chain(a.jacobian.iter()).copied().collect()
    }
}

/// The CDTS: both arms, `Mr`, `Jr`, `Ma`, `Ja` (eq. 6-10).
struct Cdts<A: OwnKinematics, B: CdtsBackend> {
    arms: DualArm<A, B>,
    state: CdtsState<A, B>,
}

impl<A: OwnKinematics, B: CdtsBackend> Instance<A::Scalar> for Cdts<A, B> {
    fn run(&mut self, q: &[A::Scalar]) -> Result<(), String> {
        self.arms.evaluate(q, &mut self.state).map_err(err)
    }
    fn outputs(&self) -> Vec<A::Scalar> {
        let s = &self.state;
        let (relative, absolute) = (s.relative.coefficients(), s.absolute.coefficients());
        let motors = relative.as_slice().iter().chain(absolute.as_slice());
        motors.chain(s.relative_jacobian.iter()).chain(s.absolute_jacobian.iter()).copied().collect()
    }
}

/// The cooperative point pair and its Jacobian (eq. 11-14), after the CDTS it reads.
struct PointPair<A: ConformalAlgebra, B: ConformalBackend> {
    arms: ConformalDualArm<A, B>,
    state: ConformalState<A, B>,
}

impl<A: ConformalAlgebra, B: ConformalBackend> Instance<A::Scalar> for PointPair<A, B> {
    fn prepare(&mut self, q: &[A::Scalar]) -> Result<(), String> {
        self.arms.0.evaluate(q, &mut self.state.cdts).map_err(err)
    }
    fn run(&mut self, _q: &[A::Scalar]) -> Result<(), String> {
        self.state.point_pair.evaluate(&self.state.cdts);
        Ok(())
    }
    fn outputs(&self) -> Vec<A::Scalar> {
        let p = &self.state.point_pair;
        p.value.coefficients().iter().chain(p.jacobian.iter()).copied().collect()
    }
}

/// A task residual and its Jacobian, from a state evaluated beforehand (a solver evaluates the
/// kinematics once for all its tasks).
struct Task<E: Evaluator> {
    evaluator: E,
    task: Box<dyn Residual<E::State>>,
    state: E::State,
    value: DVector<ScalarOf<E::State>>,
    jacobian: DMatrix<ScalarOf<E::State>>,
}

impl<E: Evaluator> Task<E> {
    fn boxed(evaluator: E, task: Box<dyn Residual<E::State>>) -> Box<Self> {
        let (m, n) = (task.dim(), evaluator.dof());
        let state = evaluator.new_state();
        Box::new(Task { evaluator, task, state, value: DVector::zeros(m), jacobian: DMatrix::zeros(m, n) })
    }
}

impl<E: Evaluator> Instance<ScalarOf<E::State>> for Task<E> {
    fn prepare(&mut self, q: &[ScalarOf<E::State>]) -> Result<(), String> {
        self.evaluator.evaluate(q, &mut self.state).map_err(err)
    }
    fn run(&mut self, _q: &[ScalarOf<E::State>]) -> Result<(), String> {
        let m = self.task.dim();
        self.task.evaluate(&self.state, self.value.as_mut_slice(), self.jacobian.rows_mut(0, m)).map_err(err)
    }
    fn outputs(&self) -> Vec<ScalarOf<E::State>> {
        self.value.iter().chain(self.jacobian.iter()).copied().collect()
    }
}

/// The task of each task kernel, in the catalogue's terms (the same data for every algebra; each
/// algebra builds its own formulation of it, as `cdts tasks` lists them).
fn task_spec(kernel: &str) -> Option<TaskSpec> {
    let (x, z) = (Vector3::x(), Vector3::z());
    Some(match kernel {
        "task_reach_motor" => {
            let (rotation, translation) =
                (UnitQuaternion::from_scaled_axis(Vector3::new(0.3, -1.2, 0.4)), Vector3::new(0.4, 0.1, 0.5));
            TaskSpec::ReachPose { source: MotorSource::Absolute, rotation, translation }
        }
        "task_distance" => TaskSpec::Distance(0.3),
        "task_point_on_plane" => {
            TaskSpec::PointOnPlane { source: MotorSource::Arm1, normal: Vector3::new(0.2, -0.3, 1.0), offset: 0.4 }
        }
        // The second grasp line in arm 2's end-effector frame.
        "task_line_alignment" => TaskSpec::LineAlignment {
            lines: [(Vector3::zeros(), x), (Vector3::new(0.1, 0.0, -0.03), Vector3::new(0.2, 1.0, -0.1).normalize())],
        },
        "task_absolute_axis" => TaskSpec::AbsoluteAxis(z),
        "task_reach_point" => TaskSpec::CooperativePoint(Vector3::new(0.45, 0.32, 0.32)),
        "task_reach_sphere" => {
            TaskSpec::PointOnSphere { source: MotorSource::Arm1, center: Vector3::new(0.4, 0.1, 0.45), radius: 0.25 }
        }
        _ => return None,
    })
}

/// A kernel for the states `S` of an algebra and backend on `evaluator`: the kinematics, the
/// CDTS, or a task of the catalogue in the algebra's own formulation (`None` where the algebra
/// does not express it).
fn kernel<A, B, E>(name: &str, cell: &Workcell, evaluator: impl Fn() -> E) -> Option<Box<dyn Instance<A::Scalar>>>
where
    A: OwnKinematics,
    B: CdtsBackend,
    E: Evaluator<State: TaskBuilder + CdtsView<Algebra = A>> + 'static,
{
    let arms = |c| cell.arms::<A, B>(c);
    Some(match name {
        "fk" => Box::new(Fk { arms: arms(LogConvention::Decoupled), ee: A::identity() }),
        "jacobian" => {
            let a = arms(LogConvention::Decoupled);
            Box::new(Jacobian { state: a.state(), arms: a })
        }
        "cdts" | "cdts_screw" => {
            let a = arms(if name == "cdts" { LogConvention::Decoupled } else { LogConvention::Screw });
            Box::new(Cdts { state: a.state(), arms: a })
        }
        task => Task::boxed(evaluator(), E::State::task(&task_spec(task)?).ok()?),
    })
}

/// CGA's kernels: the point pair, and its own formulation of each task.
pub fn conformal_kernel<T: Scalar, B: ConformalBackend>(name: &str, cell: &Workcell) -> Option<Box<dyn Instance<T>>> {
    type A<T> = cdts_cga::Motor<T>;
    let arms = || ConformalDualArm(cell.arms::<A<T>, B>(LogConvention::Decoupled));
    if name == "pointpair" {
        let arms = arms();
        return Some(Box::new(PointPair { state: arms.new_state(), arms }));
    }
    kernel::<A<T>, B, _>(name, cell, arms)
}

/// The kernels of any representation whose CDTS states build their tasks
/// ([`cdts_api::tasks::MotorTasks`]): the dual quaternions, PGA, and a representation from
/// another crate.
pub fn motor_kernel<A: OwnKinematics, B: CdtsBackend>(
    name: &str,
    cell: &Workcell,
) -> Option<Box<dyn Instance<A::Scalar>>>
where
    CdtsState<A, B>: TaskBuilder + CdtsView<Algebra = A>,
{
    kernel::<A, B, _>(name, cell, || cell.arms::<A, B>(LogConvention::Decoupled))
}

/// DQ's kernels: DQ-CDTS's motor-algebra formulation of each task.
pub fn dual_quaternion_kernel<T: Scalar, B: CdtsBackend>(name: &str, cell: &Workcell) -> Option<Box<dyn Instance<T>>> {
    motor_kernel::<cdts_dq::DualQuaternion<T>, B>(name, cell)
}

/// PGA's kernels: its own points and planes where it has them, DQ-CDTS's formulation otherwise.
pub fn projective_kernel<T: Scalar, B: CdtsBackend>(name: &str, cell: &Workcell) -> Option<Box<dyn Instance<T>>> {
    motor_kernel::<cdts_pga::Motor<T>, B>(name, cell)
}
