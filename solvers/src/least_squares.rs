//! Gauss-Newton with a backtracking line search, and Levenberg-Marquardt, on `½ |r(x)|²`, with
//! joint bounds, warm starts and an optional pull toward a reference inside the null space of the
//! task (redundancy resolution: the task is solved first, the pull uses what freedom is left).
//!
//! Steps solve the damped normal equations `(JᵀJ + μ I) Δ = -Jᵀ r` by Cholesky. Gauss-Newton's
//! μ is a tiny relative Tikhonov term, so that its step is the minimum-norm one even where `J`
//! is rank deficient (a redundant robot); Levenberg-Marquardt adapts μ by the gain ratio
//! (Nielsen's rule). Buffers are allocated once per solve: iterations allocate nothing.

use crate::linalg::{cholesky_in_place, cholesky_solve, gradient, mat_vec, normal_matrix};
use crate::problem::{LeastSquares, ProblemError};
use nalgebra::{DMatrix, DVector};
use std::fmt;

/// How the solver ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Status {
    /// `|r| ≤ residual_tolerance` (and, with a pull, the pull has settled).
    Converged,
    /// A least-squares minimum with a non-zero residual: `|Jᵀ r|∞ ≤ gradient_tolerance`.
    Stationary,
    /// No step decreases the cost any more (line search exhausted or steps below `step_tolerance`).
    Stalled,
    /// `max_iterations` reached.
    IterationLimit,
    /// The damped normal matrix is not positive definite (NaN or infinite derivatives).
    Singular,
    /// The constraints cannot be met (constrained solver: the penalty grew without `c → 0`).
    Infeasible,
    /// The problem refused a point.
    Failed(ProblemError),
}

impl Status {
    /// Converged or stationary: the result is a solution.
    pub fn is_success(&self) -> bool {
        matches!(self, Status::Converged | Status::Stationary)
    }

    /// Short name.
    pub fn name(&self) -> &'static str {
        match self {
            Status::Converged => "converged",
            Status::Stationary => "stationary",
            Status::Stalled => "stalled",
            Status::IterationLimit => "iteration limit",
            Status::Singular => "singular",
            Status::Infeasible => "infeasible",
            Status::Failed(_) => "failed",
        }
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Status::Failed(e) => write!(f, "failed: {e}"),
            other => f.write_str(other.name()),
        }
    }
}

/// The step rule.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Method {
    /// Gauss-Newton: minimum-norm steps (relative Tikhonov `μ = relative_damping · max diag JᵀJ`)
    /// with an Armijo backtracking line search.
    GaussNewton {
        /// Relative damping (e.g. 1e-12).
        relative_damping: f64,
    },
    /// Levenberg-Marquardt with adaptive damping.
    LevenbergMarquardt {
        /// Initial damping relative to `max diag JᵀJ` (e.g. 1e-3).
        initial_damping: f64,
    },
}

/// A pull of the iterate toward `reference` in the null space of the task's Jacobian:
/// `Δ = Δ_task + gain (I - A⁻¹ JᵀJ)(reference - x)`.
#[derive(Clone, Debug, PartialEq)]
pub struct NullSpacePull {
    /// Where to pull.
    pub reference: Vec<f64>,
    /// Fraction of the remaining distance per iteration, in (0, 1].
    pub gain: f64,
    /// Settled when the task has converged and the pull's step is below this (`|·|∞`), or when
    /// the curvature of the solution set lets it move only a small fraction of its step within
    /// the residual tolerance.
    pub tolerance: f64,
}

/// Solver options.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Step rule.
    pub method: Method,
    /// Iteration budget.
    pub max_iterations: usize,
    /// Converged when `|r| ≤` this.
    pub residual_tolerance: f64,
    /// Stationary when `|Jᵀ r|∞ ≤` this `· (1 + |r| |J|)` (relative).
    pub gradient_tolerance: f64,
    /// Stalled (or converged, with a pull) when `|Δ|∞ ≤ step_tolerance (1 + |x|∞)`.
    pub step_tolerance: f64,
    /// Lower bounds (projected after each step).
    pub lower: Option<Vec<f64>>,
    /// Upper bounds.
    pub upper: Option<Vec<f64>>,
    /// Optional null-space pull.
    pub pull: Option<NullSpacePull>,
    /// Keep every iterate in [`Report::iterates`] (for animations; off by default: a solve then
    /// allocates nothing per iteration).
    pub record_iterates: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            method: Method::GaussNewton { relative_damping: 1e-12 },
            max_iterations: 100,
            residual_tolerance: 1e-12,
            gradient_tolerance: 1e-13,
            step_tolerance: 1e-14,
            lower: None,
            upper: None,
            pull: None,
            record_iterates: false,
        }
    }
}

/// One iteration's numbers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Iteration {
    /// `|r|` after the step.
    pub residual_norm: f64,
    /// `|Jᵀ r|∞` before the step.
    pub gradient_norm: f64,
    /// `|Δ|` taken.
    pub step_norm: f64,
    /// Line-search factor (Gauss-Newton) or 1.
    pub step_length: f64,
    /// Damping μ used.
    pub damping: f64,
}

/// The result of a solve.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// How it ended.
    pub status: Status,
    /// The final iterate.
    pub x: Vec<f64>,
    /// Iterations taken.
    pub iterations: usize,
    /// Final `|r|`.
    pub residual_norm: f64,
    /// Final `|Jᵀ r|∞`.
    pub gradient_norm: f64,
    /// `|r(x0)|`.
    pub initial_residual_norm: f64,
    /// Per iteration.
    pub history: Vec<Iteration>,
    /// With [`Options::record_iterates`]: the start and the iterate after each iteration.
    pub iterates: Vec<Vec<f64>>,
}

/// Reusable buffers for a problem of size (n, m).
#[derive(Clone, Debug)]
pub struct Workspace {
    r: DVector<f64>,
    j: DMatrix<f64>,
    r_trial: DVector<f64>,
    j_trial: DMatrix<f64>,
    normal: DMatrix<f64>,
    factor: DMatrix<f64>,
    g: DVector<f64>,
    step: DVector<f64>,
    pull: DVector<f64>,
    tmp: DVector<f64>,
    x: Vec<f64>,
    x_trial: Vec<f64>,
    active: Vec<bool>,
}

impl Workspace {
    /// Buffers for `n` unknowns and `m` residuals.
    pub fn new(n: usize, m: usize) -> Self {
        Workspace {
            r: DVector::zeros(m),
            j: DMatrix::zeros(m, n),
            r_trial: DVector::zeros(m),
            j_trial: DMatrix::zeros(m, n),
            normal: DMatrix::zeros(n, n),
            factor: DMatrix::zeros(n, n),
            g: DVector::zeros(n),
            step: DVector::zeros(n),
            pull: DVector::zeros(n),
            tmp: DVector::zeros(n),
            x: vec![0.0; n],
            x_trial: vec![0.0; n],
            active: vec![false; n],
        }
    }

    fn fits(&self, n: usize, m: usize) -> bool {
        self.r.len() == m && self.x.len() == n
    }

    /// Resized for `n` unknowns and `m` residuals (kept if it already fits).
    fn fit(&mut self, n: usize, m: usize) {
        if !self.fits(n, m) {
            *self = Workspace::new(n, m);
        }
    }
}

fn project(x: &mut [f64], options: &Options) {
    if let Some(lower) = &options.lower {
        x.iter_mut().zip(lower).for_each(|(xi, l)| *xi = xi.max(*l));
    }
    if let Some(upper) = &options.upper {
        x.iter_mut().zip(upper).for_each(|(xi, u)| *xi = xi.min(*u));
    }
}

/// `max |v_i|`, NaN if any entry is NaN (`f64::max` alone would hide it).
fn inf_norm(v: &DVector<f64>) -> f64 {
    v.iter().fold(0.0_f64, |m, x| if x.is_nan() || m.is_nan() { f64::NAN } else { m.max(x.abs()) })
}

/// Marks the unknowns held at a bound: at the bound with the descent direction `-g` pointing out.
fn active_set(x: &[f64], g: &DVector<f64>, options: &Options, active: &mut [bool]) {
    for i in 0..x.len() {
        let at_lower = options.lower.as_ref().is_some_and(|l| x[i] <= l[i] && g[i] > 0.0);
        let at_upper = options.upper.as_ref().is_some_and(|u| x[i] >= u[i] && g[i] < 0.0);
        active[i] = at_lower || at_upper;
    }
}

/// Solves from `x0` (a warm start is just a good `x0`) with fresh buffers.
pub fn solve<P: LeastSquares>(problem: &mut P, x0: &[f64], options: &Options) -> Report {
    let (n, m) = problem.dimensions();
    let mut ws = Workspace::new(n, m);
    solve_with(problem, x0, options, &mut ws)
}

fn failed(status: Status, x: &[f64], iterations: usize, r0: f64, history: Vec<Iteration>) -> Report {
    Report {
        status,
        x: x.to_vec(),
        iterations,
        residual_norm: f64::NAN,
        gradient_norm: f64::NAN,
        initial_residual_norm: r0,
        history,
        iterates: Vec::new(),
    }
}

/// What one iteration sees before its step: the gradient's and residual's norms, whether the
/// task is met, and the normal matrix's largest diagonal entry (the damping's scale).
struct Progress {
    g_norm: f64,
    converged_task: bool,
    scale: f64,
}

/// The checks before a step: `Err` with the status that ends the solve, or the progress.
fn before_step(ws: &Workspace, options: &Options) -> Result<Progress, Status> {
    let n = ws.x.len();
    let g_norm = inf_norm(&ws.g);
    let r_norm = ws.r.norm();
    let converged_task = r_norm <= options.residual_tolerance;
    if !r_norm.is_finite() || !g_norm.is_finite() {
        return Err(Status::Singular);
    }
    if options.pull.is_none() && converged_task {
        return Err(Status::Converged);
    }
    let scale = (0..n).fold(1e-300_f64, |s, i| s.max(ws.normal[(i, i)]));
    // Relative stationarity: |Jᵀr| small against |J| |r|.
    if !converged_task && g_norm <= options.gradient_tolerance * (1.0 + r_norm * scale.sqrt()) {
        return Err(Status::Stationary);
    }
    Ok(Progress { g_norm, converged_task, scale })
}

/// The checks after the step is computed: the pull met, or a step below the tolerance.
fn after_step(ws: &Workspace, options: &Options, converged_task: bool) -> Option<Status> {
    let n = ws.x.len();
    if let Some(pull) = &options.pull {
        if converged_task && inf_norm(&ws.pull) <= pull.tolerance {
            return Some(Status::Converged);
        }
    }
    let x_scale = 1.0 + ws.x.iter().fold(0.0_f64, |s, x| s.max(x.abs()));
    let full_norm = (0..n).fold(0.0_f64, |s, i| s.max((ws.step[i] + ws.pull[i]).abs()));
    (full_norm <= options.step_tolerance * x_scale).then_some(if converged_task {
        Status::Converged
    } else {
        Status::Stalled
    })
}

/// Moves to the accepted trial point and records the iteration.
fn accept(ws: &mut Workspace, history: &mut Vec<Iteration>, g_norm: f64, step_length: f64, damping: f64) {
    let n = ws.x.len();
    let step_norm = (0..n).map(|i| (ws.x_trial[i] - ws.x[i]).powi(2)).sum::<f64>().sqrt();
    std::mem::swap(&mut ws.x, &mut ws.x_trial);
    std::mem::swap(&mut ws.r, &mut ws.r_trial);
    std::mem::swap(&mut ws.j, &mut ws.j_trial);
    history.push(Iteration { residual_norm: ws.r.norm(), gradient_norm: g_norm, step_norm, step_length, damping });
}

/// The damping of this iteration: Gauss-Newton's relative one, or Levenberg-Marquardt's current.
fn damping(method: Method, mu_lm: Option<f64>, scale: f64) -> f64 {
    match (method, mu_lm) {
        (Method::GaussNewton { relative_damping }, _) => relative_damping * scale,
        (_, Some(mu)) => mu * scale,
        _ => 0.0,
    }
}

/// The report at the end of a solve, from the last accepted point.
fn finished(
    ws: &mut Workspace,
    status: Status,
    iterations: usize,
    r0: f64,
    history: Vec<Iteration>,
    iterates: Vec<Vec<f64>>,
) -> Report {
    gradient(&ws.j, &ws.r, &mut ws.g);
    Report {
        status,
        x: ws.x.clone(),
        iterations,
        residual_norm: ws.r.norm(),
        gradient_norm: inf_norm(&ws.g),
        initial_residual_norm: r0,
        history,
        iterates,
    }
}

/// The initial point into `ws.x`, projected onto the bounds, and the problem evaluated there.
fn start<P: LeastSquares>(
    problem: &mut P,
    x0: &[f64],
    options: &Options,
    ws: &mut Workspace,
) -> Result<(), ProblemError> {
    let n = ws.x.len();
    if x0.len() != n || x0.iter().any(|x| !x.is_finite()) {
        return Err(ProblemError::new(format!("initial point: expected {n} finite values, found {}", x0.len())));
    }
    ws.x.copy_from_slice(x0);
    project(&mut ws.x, options);
    problem.evaluate(&ws.x, &mut ws.r, &mut ws.j)
}

impl Iteration {
    /// A rejected Levenberg-Marquardt step at `cost`: the point stays, the damping grows.
    fn rejected(cost: f64, gradient_norm: f64, damping: f64) -> Self {
        Iteration {
            residual_norm: cost.sqrt() * std::f64::consts::SQRT_2,
            gradient_norm,
            step_norm: 0.0,
            step_length: 0.0,
            damping,
        }
    }
}

/// Solves from `x0` on reusable buffers.
pub fn solve_with<P: LeastSquares>(problem: &mut P, x0: &[f64], options: &Options, ws: &mut Workspace) -> Report {
    let (n, m) = problem.dimensions();
    ws.fit(n, m);
    // Reserved for the usual budgets; a larger one grows (a huge budget is no allocation).
    let mut history = Vec::with_capacity(options.max_iterations.min(HISTORY_RESERVED) + 1);
    if x0.len() != n || x0.iter().any(|x| !x.is_finite()) {
        let e = ProblemError::new(format!("initial point: expected {n} finite values, found {}", x0.len()));
        return failed(Status::Failed(e), x0, 0, f64::NAN, history);
    }
    if let Err(e) = start(problem, x0, options, ws) {
        return failed(Status::Failed(e), &ws.x, 0, f64::NAN, history);
    }
    let mut iterates = Vec::new();
    if options.record_iterates {
        iterates.push(ws.x.to_vec());
    }
    let r0 = ws.r.norm();
    let mut cost = 0.5 * ws.r.norm_squared();
    let mut mu_lm = match options.method {
        Method::LevenbergMarquardt { initial_damping } => Some(initial_damping),
        Method::GaussNewton { .. } => None,
    };
    let mut nu = 2.0;
    let mut status = Status::IterationLimit;
    let mut iterations = 0;
    while iterations < options.max_iterations {
        normal_matrix(&ws.j, &mut ws.normal);
        gradient(&ws.j, &ws.r, &mut ws.g);
        hold_active(ws, options);
        let Progress { g_norm, converged_task, scale } = match before_step(ws, options) {
            Ok(p) => p,
            Err(end) => {
                status = end;
                break;
            }
        };
        let mu = damping(options.method, mu_lm, scale);
        if !damped_step(ws, mu) {
            status = Status::Singular;
            break;
        }
        null_space_pull(ws, options);
        if let Some(end) = after_step(ws, options, converged_task) {
            status = end;
            break;
        }
        let slope = ws.g.dot(&ws.step);
        let trial = match line_search(problem, ws, options, mu_lm.is_some(), cost, slope) {
            Ok(t) => t,
            Err(e) => return failed(Status::Failed(e), &ws.x, iterations, r0, history),
        };
        let Trial { alpha, accepted, with_pull, cost: new_cost } = trial;
        iterations += 1;
        if let (Some(mu_rel), Method::LevenbergMarquardt { .. }) = (mu_lm, options.method) {
            match nielsen_update(ws, mu_rel, &mut nu, accepted, slope, cost, new_cost) {
                Some(next) => mu_lm = Some(next),
                None => {
                    status = Status::Stalled;
                    break;
                }
            }
        }
        if !accepted {
            if mu_lm.is_some() {
                history.push(Iteration::rejected(cost, g_norm, mu));
                continue;
            }
            status = if converged_task { Status::Converged } else { Status::Stalled };
            break;
        }
        accept(ws, &mut history, g_norm, alpha, mu);
        cost = new_cost;
        if options.record_iterates {
            iterates.push(ws.x.to_vec());
        }
        if converged_task && with_pull && alpha < 1.0 / 64.0 {
            // The pull is blocked by the curvature of the solution set at this tolerance.
            status = Status::Converged;
            break;
        }
    }
    finished(ws, status, iterations, r0, history, iterates)
}

/// Unknowns held at a bound leave the system: their gradient entries and their rows and columns
/// of the normal matrix are zeroed (projected gradient, reduced normal matrix).
fn hold_active(ws: &mut Workspace, options: &Options) {
    let n = ws.x.len();
    active_set(&ws.x, &ws.g, options, &mut ws.active);
    for i in 0..n {
        if ws.active[i] {
            ws.g[i] = 0.0;
            for k in 0..n {
                ws.normal[(i, k)] = 0.0;
                ws.normal[(k, i)] = 0.0;
            }
        }
    }
}

/// The damped step `(JᵀJ + μ)⁻¹ (-Jᵀr)` into `ws.step`, its factor kept in `ws.factor` (held
/// unknowns get a unit diagonal); false where the factorisation fails.
fn damped_step(ws: &mut Workspace, mu: f64) -> bool {
    let n = ws.x.len();
    ws.factor.copy_from(&ws.normal);
    for i in 0..n {
        ws.factor[(i, i)] += if ws.active[i] { 1.0 } else { mu.max(1e-300) };
    }
    if !cholesky_in_place(&mut ws.factor) {
        return false;
    }
    for i in 0..n {
        ws.step[i] = -ws.g[i];
    }
    cholesky_solve(&ws.factor, &mut ws.step);
    true
}

/// The null-space pull `z - A⁻¹ JᵀJ z`, `z = gain (reference - x)`, into `ws.pull` (zero
/// without a pull).
fn null_space_pull(ws: &mut Workspace, options: &Options) {
    let n = ws.x.len();
    ws.pull.fill(0.0);
    if let Some(pull) = &options.pull {
        for i in 0..n {
            ws.pull[i] = if ws.active[i] { 0.0 } else { pull.gain * (pull.reference[i] - ws.x[i]) };
        }
        mat_vec(&ws.normal, &ws.pull, &mut ws.tmp);
        cholesky_solve(&ws.factor, &mut ws.tmp);
        for i in 0..n {
            ws.pull[i] -= ws.tmp[i];
        }
    }
}

/// The outcome of a line search: the step length, whether the trial point in `ws.x_trial` was
/// accepted, whether it kept the pull, and its cost.
struct Trial {
    alpha: f64,
    accepted: bool,
    with_pull: bool,
    cost: f64,
}

/// Backtracking from the full step (Armijo for Gauss-Newton; one trial for Levenberg-Marquardt,
/// whose damping globalises): the trial point, its residual and Jacobian in `ws.*_trial`. With a
/// pull the search first keeps it, then drops it.
fn line_search<P: LeastSquares>(
    problem: &mut P,
    ws: &mut Workspace,
    options: &Options,
    levenberg_marquardt: bool,
    cost: f64,
    slope: f64,
) -> Result<Trial, ProblemError> {
    let n = ws.x.len();
    let mut alpha = 1.0;
    let mut with_pull = options.pull.is_some();
    loop {
        for i in 0..n {
            let p = if with_pull { ws.pull[i] } else { 0.0 };
            ws.x_trial[i] = ws.x[i] + alpha * ws.step[i] + p * alpha;
        }
        project(&mut ws.x_trial, options);
        problem.evaluate(&ws.x_trial, &mut ws.r_trial, &mut ws.j_trial)?;
        let new_cost = 0.5 * ws.r_trial.norm_squared();
        // With a pull, a step may raise the residual a little (the null space is curved) as
        // long as it stays within half the tolerance: the next task step takes it back.
        let within_tolerance = with_pull && new_cost <= 0.125 * options.residual_tolerance.powi(2);
        let decrease_ok = new_cost.is_finite()
            && (within_tolerance
                || match levenberg_marquardt {
                    // LM: accept any decrease (the damping does the globalisation).
                    true => new_cost < cost,
                    false => new_cost <= cost + 1e-4 * alpha * slope,
                });
        let trial = move |accepted| Ok(Trial { alpha, accepted, with_pull, cost: new_cost });
        if decrease_ok {
            return trial(true);
        }
        if levenberg_marquardt {
            return trial(false);
        }
        alpha *= 0.5;
        if alpha < 1e-10 {
            if with_pull {
                with_pull = false;
                alpha = 1.0;
                continue;
            }
            return trial(false);
        }
    }
}

/// Nielsen's damping update from the gain ratio (predicted decrease of the task step): the next
/// relative damping, or None where it has grown past 1e16 (stalled).
fn nielsen_update(
    ws: &mut Workspace,
    mu_rel: f64,
    nu: &mut f64,
    accepted: bool,
    slope: f64,
    cost: f64,
    new_cost: f64,
) -> Option<f64> {
    mat_vec(&ws.normal, &ws.step, &mut ws.tmp);
    let predicted = -slope - 0.5 * ws.step.dot(&ws.tmp);
    let rho = if predicted > 0.0 { (cost - new_cost) / predicted } else { -1.0 };
    if accepted && rho > 0.0 {
        *nu = 2.0;
        return Some(mu_rel * (1.0_f64 / 3.0).max(1.0 - (2.0 * rho - 1.0).powi(3)));
    }
    let next = mu_rel * *nu;
    *nu *= 2.0;
    (mu_rel * *nu <= 1e16).then_some(next)
}

/// The iterations whose history is reserved up front.
const HISTORY_RESERVED: usize = 4096;
