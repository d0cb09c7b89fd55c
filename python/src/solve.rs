//! The solvers from Python: `cdts.solve` (inverse kinematics: Gauss-Newton, Levenberg-Marquardt,
//! and with equality constraints SQP or the augmented Lagrangian), `cdts.residual`, and
//! `cdts.Mpc` (iLQR-based MPC over the joint-space double integrator, paper eq. 26) — the code the
//! Rust experiments run, on task stacks built for the arm's algebra.

use crate::arm::{AnyArms, DualArm};
use crate::convert::{value_error, vector};
use crate::instances::{for_each_instance, for_each_pair, instance_enum};
use crate::pickling::{reduce_with, Reduced};
use crate::tasks::{stack, weighted, Task, TaskBuilder};
use cdts_conformal::ConformalState;
use cdts_core::space::CdtsState;
use cdts_core::tasks::control::TaskCost;
use cdts_core::tasks::problem::TaskProblem;
use cdts_core::tasks::{CdtsView, F64Evaluator, Residual, TaskStack};
use cdts_solvers::{
    least_squares, solve_constrained, solve_sqp, ConstrainedOptions, DoubleIntegrator, IlqrOptions, Method, Options,
    SqpOptions,
};
use nalgebra::{DMatrix, DVector};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::Mutex;

struct Outcome {
    q: Vec<f64>,
    status: String,
    success: bool,
    iterations: usize,
    residual_norm: f64,
    constraint_norm: Option<f64>,
}

#[derive(Clone)]
struct SolveOptions {
    method: String,
    max_iterations: usize,
    tolerance: f64,
    damping: f64,
    joint_limits: bool,
}

fn bounds<E: F64Evaluator>(e: &E, on: bool) -> (Option<Vec<f64>>, Option<Vec<f64>>) {
    if on {
        (Some(e.lower_limits()), Some(e.upper_limits()))
    } else {
        (None, None)
    }
}

fn run<E: F64Evaluator>(
    e: &E,
    objective: &TaskStack<E::State>,
    constraints: Option<&TaskStack<E::State>>,
    q0: &[f64],
    o: &SolveOptions,
) -> Result<Outcome, String> {
    if q0.len() != e.dof() {
        return Err(format!("q0: expected {} joint values, found {}", e.dof(), q0.len()));
    }
    let (lower, upper) = bounds(e, o.joint_limits);
    let base = Options {
        max_iterations: o.max_iterations,
        residual_tolerance: o.tolerance,
        lower,
        upper,
        ..Options::default()
    };
    match (constraints, o.method.as_str()) {
        (None, "gauss_newton" | "levenberg_marquardt") => {
            let method = if o.method == "gauss_newton" {
                Method::GaussNewton { relative_damping: o.damping }
            } else {
                Method::LevenbergMarquardt { initial_damping: o.damping }
            };
            let r = least_squares::solve(&mut TaskProblem::new(e, objective), q0, &Options { method, ..base });
            Ok(Outcome {
                success: r.status.is_success(),
                status: r.status.to_string(),
                q: r.x,
                iterations: r.iterations,
                residual_norm: r.residual_norm,
                constraint_norm: None,
            })
        }
        (Some(c), "sqp") => {
            let (lower, upper) = bounds(e, o.joint_limits);
            let options = SqpOptions {
                max_iterations: o.max_iterations,
                relative_damping: o.damping,
                relative_regularisation: 1e-8,
                lower,
                upper,
                ..SqpOptions::default()
            };
            let r = solve_sqp(&mut TaskProblem::constrained(e, objective, c), q0, &options);
            Ok(Outcome {
                success: r.status.is_success(),
                status: r.status.to_string(),
                q: r.x,
                iterations: r.iterations,
                residual_norm: r.objective_norm,
                constraint_norm: Some(r.constraint_norm),
            })
        }
        (Some(c), "augmented_lagrangian") => {
            // As the reach-circle experiment: Levenberg-Marquardt inside, stationarity ending
            // each inner solve (the objective keeps a non-zero residual).
            let inner = Options {
                max_iterations: 100.min(o.max_iterations),
                gradient_tolerance: 1e-8,
                method: Method::LevenbergMarquardt { initial_damping: 1e-4 },
                ..base
            };
            let options = ConstrainedOptions { inner, ..ConstrainedOptions::default() };
            let r = solve_constrained(&mut TaskProblem::constrained(e, objective, c), q0, &options);
            Ok(Outcome {
                success: r.status.is_success(),
                status: r.status.to_string(),
                q: r.x,
                iterations: r.inner_iterations,
                residual_norm: r.objective_norm,
                constraint_norm: Some(r.constraint_norm),
            })
        }
        (None, m) => Err(format!("method {m:?}: without constraints use \"gauss_newton\" or \"levenberg_marquardt\"")),
        (Some(_), m) => Err(format!("method {m:?}: with constraints use \"sqp\" or \"augmented_lagrangian\"")),
    }
}

/// Minimises `½ Σ |w_i E_i(q)|²` from `q0` (subject to `constraints = 0` if given), on the arm's
/// kinematics, the tasks built for its algebra. Returns a dict: `q`, `status`, `success`,
/// `iterations`, `residual_norm`, `constraint_norm`.
///
/// ```python
/// s0 = arm.evaluate(q0)
/// r = cdts.solve(arm, [cdts.Task.reach_motor("Mr", s0.Mr)], q0,
///                constraints=[cdts.Task.point_pair_in_circle(c, n, 0.3)], method="augmented_lagrangian")
/// ```
#[pyfunction]
#[pyo3(signature = (arm, objective, q0, constraints = None, method = None, max_iterations = 200, tolerance = 1e-12, damping = 1e-6, joint_limits = true))]
#[allow(clippy::too_many_arguments)]
pub fn solve<'py>(
    py: Python<'py>,
    arm: &DualArm,
    objective: &Bound<'py, PyAny>,
    q0: &Bound<'py, PyAny>,
    constraints: Option<&Bound<'py, PyAny>>,
    method: Option<&str>,
    max_iterations: usize,
    tolerance: f64,
    damping: f64,
    joint_limits: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let objective = weighted(objective, "objective")?;
    let constraints = constraints.map(|c| weighted(c, "constraints")).transpose()?;
    let q0 = vector(q0, "q0")?;
    if let Some(i) = q0.iter().position(|x| !x.is_finite()) {
        return Err(value_error(format!("q0: value {i} is {}, not a finite number", q0[i])));
    }
    at_most(max_iterations, MAX_ITERATIONS, "max_iterations")?;
    non_negative(tolerance, "tolerance")?;
    non_negative(damping, "damping")?;
    let default = if constraints.is_some() { "augmented_lagrangian" } else { "gauss_newton" };
    let o = SolveOptions {
        method: method.unwrap_or(default).to_string(),
        max_iterations,
        tolerance,
        damping,
        joint_limits,
    };
    let outcome = for_each_instance!(&arm.arms, AnyArms, k => {
        let f = stack(&objective)?;
        let c = constraints.as_ref().map(|c| stack(c)).transpose()?;
        py.detach(|| run(&k.0, &f, c.as_ref(), &q0, &o))
    })
    .map_err(value_error)?;
    let norms = [Some(outcome.residual_norm), outcome.constraint_norm];
    if !outcome.q.iter().chain(norms.iter().flatten()).all(|x| x.is_finite()) {
        return Err(value_error(format!(
            "the solve ended with non-finite numbers ({}): the tasks are beyond what double precision can answer",
            outcome.status
        )));
    }
    let d = PyDict::new(py);
    d.set_item("q", PyArray1::from_vec(py, outcome.q))?;
    d.set_item("status", outcome.status)?;
    d.set_item("success", outcome.success)?;
    d.set_item("iterations", outcome.iterations)?;
    d.set_item("residual_norm", outcome.residual_norm)?;
    d.set_item("constraint_norm", outcome.constraint_norm)?;
    Ok(d)
}

/// The most iterations a solve (and iLQR iterations an MPC step) may be given: beyond, a call
/// would run for hours with the interpreter waiting.
const MAX_ITERATIONS: usize = 100_000;
/// The longest MPC horizon and the most residual rows per stage.
const MAX_HORIZON: usize = 1_000_000;
const MAX_ROWS: usize = 100_000;
/// The most memory an `Mpc` may ask for its workspace (bytes): 4 GiB.
const MAX_WORKSPACE: usize = 4 << 30;
/// The longest MPC time step (s).
const MAX_DT: f64 = 10.0;

fn at_most(x: usize, bound: usize, what: &str) -> PyResult<usize> {
    if x <= bound {
        Ok(x)
    } else {
        Err(value_error(format!("{what}: {x} is more than the bound of {bound}")))
    }
}

fn non_negative(x: f64, what: &str) -> PyResult<f64> {
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(value_error(format!("{what}: expected a finite number >= 0, found {x}")))
    }
}

fn stacked<E: F64Evaluator>(e: &E, s: &TaskStack<E::State>, q: &[f64]) -> Result<(Vec<f64>, DMatrix<f64>), String> {
    let mut state = e.new_state();
    e.evaluate(q, &mut state).map_err(|x| x.to_string())?;
    let (mut v, mut j) = (DVector::zeros(0), DMatrix::zeros(0, 0));
    s.evaluate_into(&state, &mut v, &mut j, e.dof()).map_err(|x| x.to_string())?;
    Ok((v.iter().copied().collect(), j))
}

/// The stacked value `[w_i E_i(q)]` and Jacobian `∂/∂q` of weighted tasks at `q`.
#[pyfunction]
pub fn residual<'py>(
    py: Python<'py>,
    arm: &DualArm,
    tasks: &Bound<'py, PyAny>,
    q: &Bound<'py, PyAny>,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    let tasks = weighted(tasks, "tasks")?;
    let q = vector(q, "q")?;
    let (v, j) = for_each_instance!(&arm.arms, AnyArms, k => {
        let s = stack(&tasks)?;
        stacked(&k.0, &s, &q)
    })
    .map_err(value_error)?;
    if !v.iter().chain(j.iter()).all(|x| x.is_finite()) {
        return Err(value_error("the residual is not finite: the tasks are beyond what double precision can answer"));
    }
    let mut rows = vec![0.0; j.len()];
    crate::kernels::copy_rows(&j, &mut rows);
    let jac = crate::convert::array(py, &rows, &[j.nrows(), j.ncols()])?;
    Ok((PyArray1::from_vec(py, v).into_any(), jac))
}

/// The stage and terminal stacks of an `Mpc`, in its arm's instance.
struct Stacks<S: CdtsView> {
    stage: TaskStack<S>,
    terminal: TaskStack<S>,
}

type ConformalStacks<A, B> = Stacks<ConformalState<A, B>>;
type CdtsStacks<A, B> = Stacks<CdtsState<A, B>>;

instance_enum! {
    enum AnyStacks { cga: ConformalStacks, motor: CdtsStacks }
}

struct Control {
    mpc: cdts_solvers::Mpc,
    stacks: AnyStacks,
    /// The stage and terminal tasks the stacks were built from (for pickling).
    tasks: (Weighted, Weighted),
    report: Option<(String, usize, f64)>,
}

/// Tasks with their weights.
type Weighted = Vec<(Task, f64)>;

/// An `Mpc`'s warm start as its pickle carries it: one control per step of the horizon.
type WarmStart = Option<Vec<Vec<f64>>>;

/// The settings an `Mpc` was made with, as its pickle carries them: `(horizon, dt,
/// velocity_weight, terminal_velocity_weight, control_weight, bound, iterations, max_rows)`.
type MpcSettings = (usize, f64, f64, f64, f64, f64, usize, Option<usize>);

/// Model-predictive control over the joint-space double integrator `x = [q; v]`, `u` the joint
/// accelerations (paper eq. 26): each `step(x)` runs warm-started iLQR over `horizon` steps of
/// `dt` on the stage tasks (and the terminal ones at the end) with velocity damping, and returns
/// the first control. The same solver and cost as the `balance-plate` experiment.
#[pyclass(module = "cdts", frozen)]
pub struct Mpc {
    arm: Py<DualArm>,
    horizon: usize,
    dt: f64,
    velocity_weight: f64,
    terminal_velocity_weight: f64,
    rows: usize,
    /// `(control_weight, bound, iterations)` as given (for pickling).
    given: (f64, f64, usize),
    control: Mutex<Control>,
}

fn stacks(arm: &DualArm, stage: &[(Task, f64)], terminal: &[(Task, f64)]) -> PyResult<(AnyStacks, usize)> {
    fn of<S: TaskBuilder>(stage: &[(Task, f64)], terminal: &[(Task, f64)]) -> PyResult<(Stacks<S>, usize)> {
        let (stage, terminal) = (stack(stage)?, stack(terminal)?);
        let m = stage.dim().max(terminal.dim());
        Ok((Stacks { stage, terminal }, m))
    }
    Ok(match &arm.arms {
        AnyArms::CgaCanonical(_) => of(stage, terminal).map(|(s, m)| (AnyStacks::CgaCanonical(s), m))?,
        AnyArms::CgaNative(_) => of(stage, terminal).map(|(s, m)| (AnyStacks::CgaNative(s), m))?,
        AnyArms::DqCanonical(_) => of(stage, terminal).map(|(s, m)| (AnyStacks::DqCanonical(s), m))?,
        AnyArms::DqNative(_) => of(stage, terminal).map(|(s, m)| (AnyStacks::DqNative(s), m))?,
        AnyArms::PgaCanonical(_) => of(stage, terminal).map(|(s, m)| (AnyStacks::PgaCanonical(s), m))?,
        AnyArms::PgaNative(_) => of(stage, terminal).map(|(s, m)| (AnyStacks::PgaNative(s), m))?,
    })
}

fn step_with<E: F64Evaluator>(
    e: &E,
    (stage, terminal): (&TaskStack<E::State>, &TaskStack<E::State>),
    mpc: &mut cdts_solvers::Mpc,
    settings: (usize, f64, f64, f64),
    x: &DVector<f64>,
    u: &mut DVector<f64>,
) -> (String, usize, f64)
where
    E::State: CdtsView,
{
    let (horizon, dt, vw, tvw) = settings;
    let mut cost = TaskCost::new(e, stage, terminal, horizon);
    cost.velocity_weight = vw;
    cost.terminal_velocity_weight = tvw;
    let report = mpc.step(&DoubleIntegrator { dof: e.dof(), dt }, &mut cost, x, u);
    (report.status.to_string(), report.iterations, report.cost)
}

#[pymethods]
impl Mpc {
    fn __repr__(&self, py: Python<'_>) -> String {
        let arm = self.arm.bind(py).get();
        format!(
            "cdts.Mpc(algebra={:?}, dof={}, horizon={}, dt={}, rows={})",
            arm.algebra_name(),
            arm.input_len(),
            self.horizon,
            self.dt,
            self.rows
        )
    }

    /// `stage` and `terminal` (default: the stage tasks) are lists of tasks or `(task, weight)`;
    /// `control_weight` the diagonal of `R`, `bound` the control bound (rad/s²), `iterations` the
    /// iLQR iterations per step.
    #[new]
    #[pyo3(signature = (arm, stage, terminal = None, horizon = 10, dt = 0.01, velocity_weight = 0.1, terminal_velocity_weight = 0.3, control_weight = 1e-3, bound = 15.0, iterations = 2, max_rows = None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        arm: Bound<'_, DualArm>,
        stage: &Bound<'_, PyAny>,
        terminal: Option<&Bound<'_, PyAny>>,
        horizon: usize,
        dt: f64,
        velocity_weight: f64,
        terminal_velocity_weight: f64,
        control_weight: f64,
        bound: f64,
        iterations: usize,
        max_rows: Option<usize>,
    ) -> PyResult<Self> {
        if horizon == 0 || !(dt.is_finite() && dt > 0.0 && dt <= MAX_DT) || !(bound.is_finite() && bound > 0.0) {
            return Err(value_error(format!(
                "horizon must be at least 1, dt in (0, {MAX_DT}] s, bound positive and finite"
            )));
        }
        at_most(horizon, MAX_HORIZON, "horizon")?;
        at_most(iterations, MAX_ITERATIONS, "iterations")?;
        if let Some(r) = max_rows {
            at_most(r, MAX_ROWS, "max_rows")?;
        }
        non_negative(velocity_weight, "velocity_weight")?;
        non_negative(terminal_velocity_weight, "terminal_velocity_weight")?;
        non_negative(control_weight, "control_weight")?;
        let stage = weighted(stage, "stage")?;
        let terminal = terminal.map(|t| weighted(t, "terminal")).transpose()?.unwrap_or_else(|| stage.clone());
        let a = arm.get();
        let (stacks, m) = stacks(a, &stage, &terminal)?;
        let tasks = (stage, terminal);
        let n = a.input_len();
        let rows = max_rows.unwrap_or(m).max(m) + n;
        let bytes = cdts_solvers::Ilqr::workspace_bytes(2 * n, n, horizon, rows);
        if bytes.is_none_or(|b| b > MAX_WORKSPACE) {
            return Err(crate::convert::memory_error(format!(
                "an Mpc of horizon {horizon} with {rows} rows per stage needs {}, more than the bound of {} GiB",
                bytes.map_or("more memory than can be counted".into(), |b| format!(
                    "{:.1} GiB",
                    b as f64 / 1073741824.0
                )),
                MAX_WORKSPACE >> 30
            )));
        }
        let options = IlqrOptions {
            max_iterations: iterations.max(1),
            control_weight: vec![control_weight; n],
            lower: Some(vec![-bound; n]),
            upper: Some(vec![bound; n]),
            ..IlqrOptions::default()
        };
        let mpc = cdts_solvers::Mpc::new(2 * n, n, horizon, rows, options);
        Ok(Mpc {
            arm: arm.unbind(),
            horizon,
            dt,
            velocity_weight,
            terminal_velocity_weight,
            rows,
            given: (control_weight, bound, iterations),
            control: Mutex::new(Control { mpc, stacks, tasks, report: None }),
        })
    }

    /// Pickles as what it was made from, its current tasks, and its warm start: an unpickled
    /// `Mpc` steps on bit for bit as the original would.
    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> Reduced<'py, (Py<DualArm>, Weighted, Weighted, MpcSettings, WarmStart)> {
        let guard = self.control.lock().map_err(|_| value_error("a previous step panicked"))?;
        let (control_weight, bound, iterations) = self.given;
        // The rows it was made for, not those of its current tasks (a phase may have fewer).
        let max_rows = Some(self.rows - self.arm.bind(py).get().input_len());
        let settings = (self.horizon, self.dt, self.velocity_weight, self.terminal_velocity_weight);
        let settings = (settings.0, settings.1, settings.2, settings.3, control_weight, bound, iterations, max_rows);
        let warm = guard.mpc.warm_start().map(|us| us.iter().map(|u| u.iter().copied().collect()).collect());
        let (stage, terminal) = guard.tasks.clone();
        reduce_with(py, "Mpc", "_unpickle", (self.arm.clone_ref(py), stage, terminal, settings, warm))
    }

    /// The controller a pickle carried ([`Mpc::__reduce__`]).
    #[staticmethod]
    fn _unpickle(
        arm: Bound<'_, DualArm>,
        stage: &Bound<'_, PyAny>,
        terminal: &Bound<'_, PyAny>,
        settings: MpcSettings,
        warm: WarmStart,
    ) -> PyResult<Self> {
        let (horizon, dt, vw, tvw, cw, bound, iterations, max_rows) = settings;
        let mpc = Mpc::new(arm, stage, Some(terminal), horizon, dt, vw, tvw, cw, bound, iterations, max_rows)?;
        if let Some(warm) = warm {
            let controls: Vec<DVector<f64>> = warm.into_iter().map(DVector::from_vec).collect();
            let mut guard = mpc.control.lock().map_err(|_| value_error("a previous step panicked"))?;
            if !controls.iter().all(|u| u.iter().all(|v| v.is_finite())) || !guard.mpc.set_warm_start(&controls) {
                return Err(value_error(format!("warm start: expected {horizon} finite controls of the arm's size")));
            }
        }
        Ok(mpc)
    }

    /// Replaces the tasks (a phase change); their rows must fit `max_rows` given at construction.
    #[pyo3(signature = (stage, terminal = None))]
    fn set_tasks(&self, py: Python<'_>, stage: &Bound<'_, PyAny>, terminal: Option<&Bound<'_, PyAny>>) -> PyResult<()> {
        let stage = weighted(stage, "stage")?;
        let terminal = terminal.map(|t| weighted(t, "terminal")).transpose()?.unwrap_or_else(|| stage.clone());
        let arm = self.arm.bind(py).get();
        let (stacks, m) = stacks(arm, &stage, &terminal)?;
        if m + arm.input_len() > self.rows {
            return Err(value_error(format!(
                "the tasks have {m} rows, more than the {} this Mpc was made for (pass max_rows)",
                self.rows - arm.input_len()
            )));
        }
        let mut guard = self.control.lock().map_err(|_| value_error("a previous step panicked"))?;
        (guard.stacks, guard.tasks) = (stacks, (stage, terminal));
        Ok(())
    }

    /// One MPC step from the state `x = [q; v]` (2n,): the control `u` (n,) to apply now. The
    /// solve's status, iterations and cost are in `report` afterwards.
    fn step<'py>(&self, py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let x = DVector::from_vec(vector(x, "x")?);
        let arm = self.arm.bind(py).get();
        let n = arm.input_len();
        if x.len() != 2 * n || !x.iter().all(|v| v.is_finite()) {
            return Err(value_error(format!("x: expected {} finite values [q; v]", 2 * n)));
        }
        let settings = (self.horizon, self.dt, self.velocity_weight, self.terminal_velocity_weight);
        let mut u = DVector::zeros(n);
        // The lock is taken and released with the interpreter released: a second thread's step
        // waits for the first here, never while holding the interpreter the first needs back.
        let report = py.detach(|| {
            let mut guard = self.control.lock().map_err(|_| "a previous step panicked")?;
            let control = &mut *guard;
            let mpc = &mut control.mpc;
            let report = for_each_pair!(&arm.arms, &control.stacks, AnyArms, AnyStacks,
                (k, s) => step_with(&k.0, (&s.stage, &s.terminal), mpc, settings, &x, &mut u),
                else return Err("internal: tasks of another algebra"));
            control.report = Some(report.clone());
            Ok(report)
        });
        report.map_err(value_error)?;
        if !u.iter().all(|v| v.is_finite()) {
            return Err(value_error("the MPC step produced a non-finite control"));
        }
        Ok(PyArray1::from_vec(py, u.iter().copied().collect()))
    }

    /// The last step's `{"status", "iterations", "cost"}` (None before the first).
    #[getter]
    fn report<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let guard = self.control.lock().map_err(|_| value_error("a previous step panicked"))?;
        guard
            .report
            .as_ref()
            .map(|(status, iterations, cost)| {
                let d = PyDict::new(py);
                d.set_item("status", status)?;
                d.set_item("iterations", iterations)?;
                d.set_item("cost", cost)?;
                Ok(d)
            })
            .transpose()
    }
}
