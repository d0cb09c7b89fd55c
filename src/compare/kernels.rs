//! The kernels `cdts compare` measures, written once over the algebra and the scalar: the same
//! code runs in `f64` (timed), in the counted scalar (operation counts), in double-double (the
//! reference for the rounding error) and in `f32`.
//!
//! Each task kernel is the algebra's own formulation of the task (as `cdts tasks` lists them):
//! CGA's conformal primitives, PGA's planes, DQ's Plücker lines and translations; a task an
//! algebra cannot express has no instance for it.

use cdts_algebra::MotorChart;
use cdts_algebra::{lit, ConformalAlgebra, ConformalPrimitive, LogConvention, MotorAlgebra, ProjectiveAlgebra, Scalar};
use cdts_conformal::tasks::{self as conformal, axis_line, CooperativePointReach, PrimitiveReach};
use cdts_conformal::ConformalBackend;
use cdts_conformal::{ConformalDualArm, ConformalState};
use cdts_core::kinematics::Chain;
use cdts_core::robot::{ArmModel, Pose};
use cdts_core::space::{CdtsBackend, CdtsState, DualArm};
use cdts_core::tasks::generic::{self, line_element};
use cdts_core::tasks::projective::{PlaneIncidence, PointDistance};
use cdts_core::tasks::{Evaluator, MotorSource, Residual, ScalarOf};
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
    fn arms<A: MotorAlgebra, B: CdtsBackend>(&self, convention: LogConvention) -> DualArm<A, B> {
        let [b1, b2] = &self.bases;
        DualArm::new(Chain::new(self.model.clone(), b1), Chain::new(self.model.clone(), b2), convention)
    }
}

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// Forward kinematics of arm 1: its end-effector motor.
struct Fk<A: MotorAlgebra, B: CdtsBackend> {
    arms: DualArm<A, B>,
    ee: A,
}

impl<A: MotorAlgebra, B: CdtsBackend> Instance<A::Scalar> for Fk<A, B> {
    fn run(&mut self, q: &[A::Scalar]) -> Result<(), String> {
        self.ee = self.arms.arm1.forward(&q[..self.arms.arm1.dof()]).map_err(err)?;
        Ok(())
    }
    fn outputs(&self) -> Vec<A::Scalar> {
        self.ee.coefficients().iter().copied().collect()
    }
}

/// Arm 1's kinematics pass: its motor and analytic Jacobian (eq. 4-5).
struct Jacobian<A: MotorAlgebra, B: CdtsBackend> {
    arms: DualArm<A, B>,
    state: CdtsState<A, B>,
}

impl<A: MotorAlgebra, B: CdtsBackend> Instance<A::Scalar> for Jacobian<A, B> {
    fn run(&mut self, q: &[A::Scalar]) -> Result<(), String> {
        self.arms.arm1.evaluate(&q[..self.arms.arm1.dof()], &mut self.state.arm1).map_err(err)
    }
    fn outputs(&self) -> Vec<A::Scalar> {
        let a = &self.state.arm1;
        a.ee.coefficients().iter().chain(a.jacobian.iter()).copied().collect()
    }
}

/// The CDTS: both arms, `Mr`, `Jr`, `Ma`, `Ja` (eq. 6-10).
struct Cdts<A: MotorAlgebra, B: CdtsBackend> {
    arms: DualArm<A, B>,
    state: CdtsState<A, B>,
}

impl<A: MotorAlgebra, B: CdtsBackend> Instance<A::Scalar> for Cdts<A, B> {
    fn run(&mut self, q: &[A::Scalar]) -> Result<(), String> {
        self.arms.evaluate(q, &mut self.state).map_err(err)
    }
    fn outputs(&self) -> Vec<A::Scalar> {
        let s = &self.state;
        let (relative, absolute) = (s.relative.coefficients(), s.absolute.coefficients());
        let motors = relative.iter().chain(absolute.iter());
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

/// The task data, shared by every algebra (the geometry of `cdts tasks`).
fn target_pose() -> (UnitQuaternion<f64>, Vector3<f64>) {
    (UnitQuaternion::from_scaled_axis(Vector3::new(0.3, -1.2, 0.4)), Vector3::new(0.4, 0.1, 0.5))
}
const PLANE_NORMAL: [f64; 3] = [0.2, -0.3, 1.0];
const PLANE_OFFSET: f64 = 0.4;
const DISTANCE: f64 = 0.3;
const REACH_POINT: [f64; 3] = [0.45, 0.32, 0.32];

fn motor_in<A: MotorAlgebra>(r: &UnitQuaternion<f64>, t: &Vector3<f64>) -> A {
    let q = r.quaternion();
    let r = UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(lit(q.w), lit(q.i), lit(q.j), lit(q.k)));
    A::from_rotation_translation(&r, &t.map(lit))
}

fn vector<T: Scalar>(v: [f64; 3]) -> Vector3<T> {
    Vector3::new(lit(v[0]), lit(v[1]), lit(v[2]))
}

/// The second grasp line of the line-alignment task, in arm 2's end-effector frame.
fn second_line() -> (Vector3<f64>, Vector3<f64>) {
    (Vector3::new(0.1, 0.0, -0.03), Vector3::new(0.2, 1.0, -0.1).normalize())
}

/// The kernels every motor algebra expresses, in its motor-algebra (DQ-CDTS) formulation.
fn motor_kernel<A: MotorAlgebra, B: CdtsBackend>(name: &str, cell: &Workcell) -> Option<Box<dyn Instance<A::Scalar>>> {
    let arms = |c| cell.arms::<A, B>(c);
    let decoupled = LogConvention::Decoupled;
    let task =
        |t: Box<dyn Residual<CdtsState<A, B>>>| -> Box<dyn Instance<A::Scalar>> { Task::boxed(arms(decoupled), t) };
    Some(match name {
        "fk" => Box::new(Fk { arms: arms(decoupled), ee: A::identity() }),
        "jacobian" => {
            let a = arms(decoupled);
            Box::new(Jacobian { state: a.state(), arms: a })
        }
        "cdts" | "cdts_screw" => {
            let a = arms(if name == "cdts" { decoupled } else { LogConvention::Screw });
            Box::new(Cdts { state: a.state(), arms: a })
        }
        "task_reach_motor" => {
            let (r, t) = target_pose();
            task(Box::new(generic::MotorTarget::new(MotorSource::Absolute, &motor_in::<A>(&r, &t), decoupled)))
        }
        "task_distance" => task(Box::new(generic::Distance { distance: DISTANCE })),
        "task_point_on_plane" => task(Box::new(
            generic::PointOnPlane::new(MotorSource::Arm1, &Vector3::from(PLANE_NORMAL), PLANE_OFFSET).ok()?,
        )),
        "task_line_alignment" => {
            let (p2, u2) = second_line();
            task(Box::new(generic::LineAlignment {
                line1: line_element::<A>(&Vector3::zeros(), &Vector3::x()).ok()?,
                line2: line_element::<A>(&p2, &u2).ok()?,
            }))
        }
        "task_absolute_axis" => {
            task(Box::new(generic::AbsoluteAxis { line: line_element::<A>(&Vector3::zeros(), &Vector3::z()).ok()? }))
        }
        _ => return None,
    })
}

/// CGA's formulations: its primitives replace the motor-algebra ones wherever it has them.
pub fn conformal_kernel<T: Scalar, B: ConformalBackend>(name: &str, cell: &Workcell) -> Option<Box<dyn Instance<T>>> {
    type A<T> = cdts_cga::Motor<T>;
    let arms = || ConformalDualArm(cell.arms::<A<T>, B>(LogConvention::Decoupled));
    let task = |t: Box<dyn Residual<ConformalState<A<T>, B>>>| -> Box<dyn Instance<T>> { Task::boxed(arms(), t) };
    let (a, b, c, d) = ([0.5, 0.1, 0.3], [0.4, -0.3, 0.5], [0.6, 0.2, 0.7], [0.2, 0.0, 0.4]);
    Some(match name {
        "pointpair" => {
            let arms = arms();
            Box::new(PointPair { state: arms.new_state(), arms })
        }
        "task_distance" => task(Box::new(conformal::ConformalDistance { distance: DISTANCE })),
        "task_point_on_plane" => {
            let plane = cdts_cga::Plane::from_normal_distance(&vector(PLANE_NORMAL), lit(PLANE_OFFSET)).ok()?;
            task(Box::new(PrimitiveReach::<A<T>, cdts_cga::Point<T>>::point(MotorSource::Arm1, &plane)?))
        }
        "task_line_alignment" => {
            let (p2, u2) = second_line();
            let line1 = A::<T>::line(&Vector3::zeros(), &Vector3::x()).ok()?;
            let line2 = A::<T>::line(&p2.map(lit), &u2.map(lit)).ok()?;
            task(Box::new(conformal::LineAlignment { line1, line2 }))
        }
        "task_absolute_axis" => {
            task(Box::new(conformal::AbsoluteAxis { line: axis_line::<A<T>>(&Vector3::z()).ok()? }))
        }
        "task_reach_point" => task(Box::new(CooperativePointReach::<A<T>>::new(&vector(REACH_POINT)))),
        "task_reach_sphere" => {
            let sphere = cdts_cga::Sphere::through(&vector(a), &vector(b), &vector(c), &vector(d)).ok()?;
            task(Box::new(PrimitiveReach::<A<T>, cdts_cga::Point<T>>::point(MotorSource::Arm1, &sphere)?))
        }
        _ => return motor_kernel::<A<T>, B>(name, cell),
    })
}

/// PGA's formulations: its own plane incidence for the point on a plane, its own points for the
/// distance.
pub fn projective_kernel<A: ProjectiveAlgebra, B: CdtsBackend>(
    name: &str,
    cell: &Workcell,
) -> Option<Box<dyn Instance<A::Scalar>>> {
    match name {
        "task_point_on_plane" => {
            let incidence =
                PlaneIncidence::<A>::new(MotorSource::Arm1, &vector(PLANE_NORMAL), lit(PLANE_OFFSET)).ok()?;
            let t: Box<dyn Residual<CdtsState<A, B>>> = Box::new(incidence);
            Some(Task::boxed(cell.arms::<A, B>(LogConvention::Decoupled), t))
        }
        "task_distance" => {
            let t: Box<dyn Residual<CdtsState<A, B>>> = Box::new(PointDistance { distance: DISTANCE });
            Some(Task::boxed(cell.arms::<A, B>(LogConvention::Decoupled), t))
        }
        _ => motor_kernel::<A, B>(name, cell),
    }
}

/// The dual quaternions' formulations: the motor-algebra ones throughout.
pub fn dual_quaternion_kernel<A: MotorAlgebra, B: CdtsBackend>(
    name: &str,
    cell: &Workcell,
) -> Option<Box<dyn Instance<A::Scalar>>> {
    motor_kernel::<A, B>(name, cell)
}
