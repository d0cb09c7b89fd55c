//! The solve kernels of `cdts compare`: one inverse-kinematics solve and one MPC step.
//!
//! The solvers are `f64` code that knows no algebra, so a solve is timed in `f64`, and its
//! operations are counted by replay: every configuration the solver evaluated is recorded, and
//! the algebra's share of the solve — the kinematics, the CDTS and the task stack at each of those
//! configurations — is run again in the counted scalar. The solver's own linear algebra (the same
//! for every algebra) is not in the counts.

use crate::bench::{median_ns, MpcFixture};
use crate::experiments::balance::{conformal_phases, motor_phases, pose_phases};
use cdts_algebra::counted::{count, Counted, Ops};
use cdts_algebra::{lit, LogConvention, MotorAlgebra};
use cdts_conformal::tasks::CooperativePointReach;
use cdts_conformal::ConformalBackend;
use cdts_conformal::ConformalDualArm;
use cdts_core::kinematics::OwnKinematics;
use cdts_core::space::CdtsBackend;
use cdts_core::space::DualArm;
use cdts_core::tasks::generic::MotorTarget;
use cdts_core::tasks::problem::TaskProblem;
use cdts_core::tasks::{Evaluator, F64Evaluator, MotorSource, Residual, ScalarOf, TaskError, TaskStack};
use cdts_core::workcell::{ready_configuration, two_pandas, DEFAULT_EE_FRAME};
use cdts_solvers::{least_squares, Method, Options};
use nalgebra::{DMatrix, DVector, Vector3};
use std::hint::black_box;
use std::sync::Mutex;
use std::time::Duration;

/// A solve's time, its counted operations and how many evaluations it made.
#[derive(Clone, Copy, Debug)]
pub struct SolveMeasure {
    /// Median nanoseconds per solve (or step).
    pub ns: f64,
    /// The algebra's share of the operations (see the module documentation).
    pub ops: Ops,
    /// Kinematics evaluations the solver asked for.
    pub evaluations: usize,
}

/// An evaluator that records every configuration it is asked for.
struct Recording<'a, E> {
    inner: &'a E,
    visited: Mutex<Vec<Vec<f64>>>,
}

impl<E: F64Evaluator> Evaluator for Recording<'_, E> {
    type State = E::State;
    fn dof(&self) -> usize {
        self.inner.dof()
    }
    fn new_state(&self) -> E::State {
        self.inner.new_state()
    }
    fn evaluate(&self, q: &[f64], state: &mut E::State) -> Result<(), TaskError> {
        if let Ok(mut v) = self.visited.lock() {
            v.push(q.to_vec());
        }
        self.inner.evaluate(q, state)
    }
    fn lower_limits(&self) -> Vec<f64> {
        self.inner.lower_limits()
    }
    fn upper_limits(&self) -> Vec<f64> {
        self.inner.upper_limits()
    }
    fn base_poses(&self) -> [cdts_core::robot::Pose; 2] {
        self.inner.base_poses()
    }
}

/// The counted operations of the kinematics and the task stack at every recorded configuration.
fn replay<E: Evaluator>(evaluator: &E, stack: &TaskStack<E::State>, visited: &[Vec<f64>]) -> Result<Ops, String> {
    let (m, mut state) = (stack.dim(), evaluator.new_state());
    let (mut value, mut jacobian) = (DVector::zeros(m), DMatrix::zeros(m, evaluator.dof()));
    let mut total = Ops::default();
    for q in visited {
        let q: Vec<ScalarOf<E::State>> = q.iter().map(|&x| lit(x)).collect();
        let (result, ops) = count(|| -> Result<(), TaskError> {
            evaluator.evaluate(&q, &mut state)?;
            stack.evaluate(&state, value.as_mut_slice(), jacobian.rows_mut(0, m))
        });
        result.map_err(|e| e.to_string())?;
        total += ops;
    }
    Ok(total)
}

fn ik_options() -> Options {
    Options { method: Method::GaussNewton { relative_damping: 1e-6 }, residual_tolerance: 1e-12, ..Options::default() }
}

/// An evaluator and the task stack it solves.
type Problem<E> = (E, TaskStack<<E as Evaluator>::State>);

/// The absolute motor at a configuration away from the ready pose: the IK target.
fn reach_pose_problem<A: OwnKinematics, B: CdtsBackend>() -> Result<Problem<DualArm<A, B>>, String> {
    let arms =
        two_pandas::<A>(DEFAULT_EE_FRAME, LogConvention::Decoupled).map_err(|e| e.to_string())?.with_backend::<B>();
    let mut q = ready_configuration();
    for (k, qk) in q.iter_mut().enumerate() {
        *qk += 0.15 * (k as f64 + 0.5).sin();
    }
    let q: Vec<A::Scalar> = q.iter().map(|&x| lit(x)).collect();
    let mut s = arms.state();
    arms.evaluate(&q, &mut s).map_err(|e| e.to_string())?;
    let stack =
        TaskStack::new().with(MotorTarget::new(MotorSource::Absolute, &s.absolute, LogConvention::Decoupled), 1.0);
    Ok((arms, stack))
}

/// Times a Gauss-Newton solve from the ready pose and counts its evaluations by replay.
fn ik<E: F64Evaluator, C: Evaluator>(
    budget: Duration,
    (arms, stack): (&E, &TaskStack<E::State>),
    (counted_arms, counted_stack): (&C, &TaskStack<C::State>),
) -> Result<SolveMeasure, String> {
    let (q0, options) = (ready_configuration(), ik_options());
    let ns = median_ns(budget, || {
        let mut p = TaskProblem::new(arms, stack);
        black_box(least_squares::solve(&mut p, black_box(&q0), &options));
    });
    let recording = Recording { inner: arms, visited: Mutex::new(Vec::new()) };
    let report = least_squares::solve(&mut TaskProblem::new(&recording, stack), &q0, &options);
    if !report.status.is_success() {
        return Err(format!("the IK solve did not converge: {:?}", report.status));
    }
    let visited = recording.visited.into_inner().map_err(|e| e.to_string())?;
    let ops = replay(counted_arms, counted_stack, &visited)?;
    Ok(SolveMeasure { ns, ops, evaluations: visited.len() })
}

/// `ik_reach_pose`: the absolute motor to a target motor (every algebra).
pub fn ik_reach_pose<A: OwnKinematics<Scalar = f64>, C: OwnKinematics<Scalar = Counted>, B: CdtsBackend>(
    budget: Duration,
) -> Result<SolveMeasure, String> {
    let (arms, stack) = reach_pose_problem::<A, B>()?;
    let (counted_arms, counted_stack) = reach_pose_problem::<C, B>()?;
    ik(budget, (&arms, &stack), (&counted_arms, &counted_stack))
}

/// The solves every motor algebra expresses: [`pose_solve`]'s, with `mpc_step` in its motor
/// formulation (lines as elements); `Ok(None)` for another.
pub fn motor_solve<A: MotorAlgebra<Scalar = f64>, C: MotorAlgebra<Scalar = Counted>, B: CdtsBackend>(
    kernel: &str,
    budget: Duration,
) -> Result<Option<SolveMeasure>, String> {
    match kernel {
        "mpc_step" => mpc_step_motor::<A, C, B>(budget).map(Some),
        other => pose_solve::<A, C, B>(other, budget),
    }
}

/// The solves every representation of rigid motions expresses (`ik_reach_pose`, `mpc_step` in
/// the pose formulation of [`cdts_core::tasks::pose`]), by name; `Ok(None)` for another.
pub fn pose_solve<A: OwnKinematics<Scalar = f64>, C: OwnKinematics<Scalar = Counted>, B: CdtsBackend>(
    kernel: &str,
    budget: Duration,
) -> Result<Option<SolveMeasure>, String> {
    match kernel {
        "ik_reach_pose" => ik_reach_pose::<A, C, B>(budget).map(Some),
        "mpc_step" => {
            let q0 = ready_configuration();
            let (arms, phases) = pose_phases::<A, B>(&q0)?;
            let (counted_arms, counted) = pose_phases::<C, B>(&q0)?;
            mpc(budget, (&arms, &phases.hold, phases.rows(14)), (&counted_arms, &counted.hold)).map(Some)
        }
        _ => Ok(None),
    }
}

/// `ik_reach_point`: the cooperative point pair through a point (CGA; as `cdts bench`).
pub fn ik_reach_point<B: ConformalBackend>(budget: Duration) -> Result<SolveMeasure, String> {
    fn problem<A: cdts_algebra::ConformalAlgebra, B: ConformalBackend>(
    ) -> Result<Problem<ConformalDualArm<A, B>>, String> {
        let arms = two_pandas::<A>(DEFAULT_EE_FRAME, LogConvention::Decoupled).map_err(|e| e.to_string())?;
        let target = Vector3::new(0.45, 0.32, 0.32).map(lit);
        Ok((
            ConformalDualArm(arms.with_backend::<B>()),
            TaskStack::new().with(CooperativePointReach::new(&target), 1.0),
        ))
    }
    let (arms, stack) = problem::<cdts_cga::Motor<f64>, B>()?;
    let (counted_arms, counted_stack) = problem::<cdts_cga::Motor<Counted>, B>()?;
    ik(budget, (&arms, &stack), (&counted_arms, &counted_stack))
}

/// One warm-started step of balance-plate's hold phase (as `cdts bench`): timed, and the
/// evaluations of one step after a first one replayed.
fn mpc<E: F64Evaluator, C: Evaluator>(
    budget: Duration,
    (arms, stack, rows): (&E, &TaskStack<E::State>, usize),
    (counted_arms, counted_stack): (&C, &TaskStack<C::State>),
) -> Result<SolveMeasure, String> {
    let mut fixture = MpcFixture::new(arms, stack, rows);
    let ns = median_ns(budget, || drop(black_box(fixture.step())));
    let recording = Recording { inner: arms, visited: Mutex::new(Vec::new()) };
    let mut fixture = MpcFixture::new(&recording, stack, rows);
    fixture.step();
    recording.visited.lock().map_err(|e| e.to_string())?.clear();
    fixture.step();
    drop(fixture);
    let visited = recording.visited.into_inner().map_err(|e| e.to_string())?;
    let ops = replay(counted_arms, counted_stack, &visited)?;
    Ok(SolveMeasure { ns, ops, evaluations: visited.len() })
}

/// `mpc_step` with the motor-algebra formulation (DQ, PGA).
pub fn mpc_step_motor<A: MotorAlgebra<Scalar = f64>, C: MotorAlgebra<Scalar = Counted>, B: CdtsBackend>(
    budget: Duration,
) -> Result<SolveMeasure, String> {
    let q0 = ready_configuration();
    let (arms, phases) = motor_phases::<A, B>(&q0)?;
    let (counted_arms, counted) = motor_phases::<C, B>(&q0)?;
    mpc(budget, (&arms, &phases.hold, phases.rows(14)), (&counted_arms, &counted.hold))
}

/// `mpc_step` with CGA's conformal formulation.
pub fn mpc_step_conformal<B: ConformalBackend>(budget: Duration) -> Result<SolveMeasure, String> {
    let q0 = ready_configuration();
    let (arms, phases) = conformal_phases::<cdts_cga::Motor<f64>, B>(&q0)?;
    let (counted_arms, counted) = conformal_phases::<cdts_cga::Motor<Counted>, B>(&q0)?;
    mpc(budget, (&arms, &phases.hold, phases.rows(14)), (&counted_arms, &counted.hold))
}
