//! Equality-constrained least squares by Gauss-Newton SQP on the KKT system: each step solves
//!
//! ```text
//! [ JfᵀJf + μI   Jcᵀ ] [ Δ ]   [ -Jfᵀ f ]
//! [ Jc          -δI  ] [ λ ] = [ -c     ]
//! ```
//!
//! by its Schur complement (two Cholesky factorisations: `H = JfᵀJf + μI`, then
//! `S = Jc H⁻¹ Jcᵀ + δI`), with a backtracking line search on the exact penalty
//! `½|f|² + ν|c|₁`. The small `δ` makes redundant constraints (a 10-blade residual of rank 4)
//! harmless: they are then met in the least-squares sense, exactly when they are consistent.
//! Joint bounds by an active set, as in [`crate::least_squares`]. Iterations allocate nothing.

use crate::least_squares::Status;
use crate::linalg::{cholesky_in_place, cholesky_solve, gradient, normal_matrix};
use crate::problem::{Constrained, ProblemError};
use nalgebra::{DMatrix, DVector};

/// Options of the SQP solver.
#[derive(Clone, Debug, PartialEq)]
pub struct SqpOptions {
    /// Iteration budget.
    pub max_iterations: usize,
    /// Feasible when `|c|∞ ≤` this.
    pub constraint_tolerance: f64,
    /// Optimal when `|Jfᵀ f + Jcᵀ λ|∞ ≤` this `· (1 + |Jfᵀ f|∞)`.
    pub optimality_tolerance: f64,
    /// Damping of `JfᵀJf`, relative to its largest diagonal entry.
    pub relative_damping: f64,
    /// Regularisation `δ` of the constraint block, relative to the largest diagonal of `Jc H⁻¹ Jcᵀ`.
    pub relative_regularisation: f64,
    /// Lower bounds.
    pub lower: Option<Vec<f64>>,
    /// Upper bounds.
    pub upper: Option<Vec<f64>>,
    /// Keep every iterate in [`SqpReport::iterates`] (off by default: an iteration then
    /// allocates nothing).
    pub record_iterates: bool,
}

impl Default for SqpOptions {
    fn default() -> Self {
        SqpOptions {
            max_iterations: 100,
            constraint_tolerance: 1e-10,
            optimality_tolerance: 1e-9,
            relative_damping: 1e-8,
            relative_regularisation: 1e-12,
            lower: None,
            upper: None,
            record_iterates: false,
        }
    }
}

/// The result of an SQP solve.
#[derive(Clone, Debug, PartialEq)]
pub struct SqpReport {
    /// How it ended.
    pub status: Status,
    /// The final iterate.
    pub x: Vec<f64>,
    /// Iterations.
    pub iterations: usize,
    /// Final `|f|`.
    pub objective_norm: f64,
    /// Final `|c|∞`.
    pub constraint_norm: f64,
    /// `(|f|, |c|∞)` at the start and after each iteration.
    pub history: Vec<(f64, f64)>,
    /// With [`SqpOptions::record_iterates`]: the iterate at the start and after each iteration
    /// (beside [`SqpReport::history`]).
    pub iterates: Vec<Vec<f64>>,
}

fn inf(v: &DVector<f64>) -> f64 {
    v.iter().fold(0.0_f64, |m, x| if x.is_nan() || m.is_nan() { f64::NAN } else { m.max(x.abs()) })
}

struct Buffers {
    f: DVector<f64>,
    jf: DMatrix<f64>,
    c: DVector<f64>,
    jc: DMatrix<f64>,
    f_t: DVector<f64>,
    jf_t: DMatrix<f64>,
    c_t: DVector<f64>,
    jc_t: DMatrix<f64>,
    h: DMatrix<f64>,
    g: DVector<f64>,
    hinv_g: DVector<f64>,
    hinv_jct: DMatrix<f64>,
    s: DMatrix<f64>,
    lambda: DVector<f64>,
    step: DVector<f64>,
    column: DVector<f64>,
    x: Vec<f64>,
    x_t: Vec<f64>,
    active: Vec<bool>,
}

/// Solves from `x0`.
pub fn solve_sqp<P: Constrained>(problem: &mut P, x0: &[f64], options: &SqpOptions) -> SqpReport {
    let (n, mf, mc) = problem.dimensions();
    let mut b = Buffers::new(n, mf, mc, x0);
    // Reserved for the usual budgets; a larger one grows (a huge budget is no allocation).
    let mut history = Vec::with_capacity(options.max_iterations.min(HISTORY_RESERVED) + 1);
    let mut iterates: Vec<Vec<f64>> = Vec::new();
    let report = |status, b: &Buffers, iterations, history, iterates| SqpReport {
        status,
        x: b.x.clone(),
        iterations,
        objective_norm: b.f.norm(),
        constraint_norm: inf(&b.c),
        history,
        iterates,
    };
    if x0.len() != n || x0.iter().any(|v| !v.is_finite()) {
        let e = ProblemError::new(format!("initial point: expected {n} finite values, found {}", x0.len()));
        return report(Status::Failed(e), &b, 0, history, iterates);
    }
    let project = |x: &mut [f64]| project_onto(x, options);
    project(&mut b.x);
    if let Err(e) = problem.evaluate(&b.x, &mut b.f, &mut b.jf, &mut b.c, &mut b.jc) {
        return report(Status::Failed(e), &b, 0, history, iterates);
    }
    history.push((b.f.norm(), inf(&b.c)));
    if options.record_iterates {
        iterates.push(b.x.clone());
    }
    let mut penalty = 1.0_f64;
    let mut status = Status::IterationLimit;
    let mut iterations = 0;
    while iterations < options.max_iterations {
        normal_matrix(&b.jf, &mut b.h);
        gradient(&b.jf, &b.f, &mut b.g);
        hold_bounds(&mut b, options);
        if !kkt_step(&mut b, options) {
            status = Status::Singular;
            break;
        }
        let c_norm = inf(&b.c);
        let kkt = stationarity(&b);
        if !kkt.is_finite() || !c_norm.is_finite() {
            status = Status::Singular;
            break;
        }
        let (step_norm, x_scale) = (inf(&b.step), 1.0 + b.x.iter().fold(0.0_f64, |m, v| m.max(v.abs())));
        if converged(&b, options, (c_norm, kkt), step_norm <= 1e-14 * x_scale) {
            status = Status::Converged;
            break;
        }
        penalty = penalty.max(1.1 * inf(&b.lambda));
        let c1 = b.c.iter().map(|v| v.abs()).sum::<f64>();
        let merit = 0.5 * b.f.norm_squared() + penalty * c1;
        let slope = b.g.dot(&b.step) - penalty * c1;
        // Short steps are taken whole: their decrease is below the merit's rounding, and
        // Gauss-Newton is locally convergent.
        let short = step_norm <= 1e-6 * x_scale;
        let accepted = match merit_search(problem, &mut b, &project, penalty, (merit, slope), short) {
            Ok(accepted) => accepted,
            Err(e) => return report(Status::Failed(e), &b, iterations, history, iterates),
        };
        iterations += 1;
        if !accepted {
            status = if c_norm <= options.constraint_tolerance { Status::Converged } else { Status::Infeasible };
            break;
        }
        b.take_trial();
        history.push((b.f.norm(), inf(&b.c)));
        if options.record_iterates {
            iterates.push(b.x.clone());
        }
    }
    report(status, &b, iterations, history, iterates)
}

/// `x` clamped to the bounds of `options`.
fn project_onto(x: &mut [f64], options: &SqpOptions) {
    if let Some(l) = &options.lower {
        x.iter_mut().zip(l).for_each(|(xi, li)| *xi = xi.max(*li));
    }
    if let Some(u) = &options.upper {
        x.iter_mut().zip(u).for_each(|(xi, ui)| *xi = xi.min(*ui));
    }
}

/// Feasible, and stationary (or no longer moving).
fn converged(b: &Buffers, options: &SqpOptions, (c_norm, kkt): (f64, f64), not_moving: bool) -> bool {
    c_norm <= options.constraint_tolerance && (kkt <= options.optimality_tolerance * (1.0 + inf(&b.g)) || not_moving)
}

impl Buffers {
    /// The accepted trial point becomes the current one.
    fn take_trial(&mut self) {
        std::mem::swap(&mut self.x, &mut self.x_t);
        std::mem::swap(&mut self.f, &mut self.f_t);
        std::mem::swap(&mut self.jf, &mut self.jf_t);
        std::mem::swap(&mut self.c, &mut self.c_t);
        std::mem::swap(&mut self.jc, &mut self.jc_t);
    }

    /// The buffers of `n` unknowns, `mf` objective and `mc` constraint rows, from `x0`.
    fn new(n: usize, mf: usize, mc: usize, x0: &[f64]) -> Self {
        Buffers {
            f: DVector::zeros(mf),
            jf: DMatrix::zeros(mf, n),
            c: DVector::zeros(mc),
            jc: DMatrix::zeros(mc, n),
            f_t: DVector::zeros(mf),
            jf_t: DMatrix::zeros(mf, n),
            c_t: DVector::zeros(mc),
            jc_t: DMatrix::zeros(mc, n),
            h: DMatrix::zeros(n, n),
            g: DVector::zeros(n),
            hinv_g: DVector::zeros(n),
            hinv_jct: DMatrix::zeros(n, mc),
            s: DMatrix::zeros(mc, mc),
            lambda: DVector::zeros(mc),
            step: DVector::zeros(n),
            column: DVector::zeros(n),
            x: x0.to_vec(),
            x_t: vec![0.0; n],
            active: vec![false; n],
        }
    }
}

/// Active bounds: unknowns at a bound whose descent direction points out stay put (their
/// gradient, Hessian rows and columns and constraint columns zeroed, a unit diagonal); the others
/// get the relative damping on the diagonal of `H = JfᵀJf`.
fn hold_bounds(b: &mut Buffers, options: &SqpOptions) {
    let (n, mc) = (b.x.len(), b.c.len());
    for i in 0..n {
        let at_l = options.lower.as_ref().is_some_and(|l| b.x[i] <= l[i] && b.g[i] > 0.0);
        let at_u = options.upper.as_ref().is_some_and(|u| b.x[i] >= u[i] && b.g[i] < 0.0);
        b.active[i] = at_l || at_u;
    }
    let scale = (0..n).fold(1e-300_f64, |s, i| s.max(b.h[(i, i)]));
    for i in 0..n {
        if b.active[i] {
            b.g[i] = 0.0;
            for k in 0..n {
                b.h[(i, k)] = 0.0;
                b.h[(k, i)] = 0.0;
            }
            b.h[(i, i)] = 1.0;
            for r in 0..mc {
                b.jc[(r, i)] = 0.0;
            }
        } else {
            b.h[(i, i)] += options.relative_damping * scale + 1e-300;
        }
    }
}

/// The KKT step by the Schur complement: `λ = S⁻¹ (c - Jc H⁻¹ g)` with `S = Jc H⁻¹ Jcᵀ + δ I`,
/// then `Δ = -H⁻¹ (g + Jcᵀ λ)` into `b.step`; false where a factorisation fails.
fn kkt_step(b: &mut Buffers, options: &SqpOptions) -> bool {
    let (n, mc) = (b.x.len(), b.c.len());
    if !cholesky_in_place(&mut b.h) {
        return false;
    }
    b.hinv_g.copy_from(&b.g);
    cholesky_solve(&b.h, &mut b.hinv_g);
    for r in 0..mc {
        for k in 0..n {
            b.column[k] = b.jc[(r, k)];
        }
        cholesky_solve(&b.h, &mut b.column);
        b.hinv_jct.set_column(r, &b.column);
    }
    let mut s_scale = 1e-300_f64;
    for r in 0..mc {
        for q in 0..mc {
            b.s[(r, q)] = (0..n).map(|k| b.jc[(r, k)] * b.hinv_jct[(k, q)]).sum();
        }
        s_scale = s_scale.max(b.s[(r, r)]);
        b.lambda[r] = b.c[r] - (0..n).map(|k| b.jc[(r, k)] * b.hinv_g[k]).sum::<f64>();
    }
    for r in 0..mc {
        b.s[(r, r)] += options.relative_regularisation * s_scale + 1e-300;
    }
    if !cholesky_in_place(&mut b.s) {
        return false;
    }
    cholesky_solve(&b.s, &mut b.lambda);
    for k in 0..n {
        let mut v = b.hinv_g[k];
        for r in 0..mc {
            v += b.hinv_jct[(k, r)] * b.lambda[r];
        }
        b.step[k] = if b.active[k] { 0.0 } else { -v };
    }
    true
}

/// Optimality: `|g + Jcᵀ λ|∞`.
fn stationarity(b: &Buffers) -> f64 {
    let (n, mc) = (b.x.len(), b.c.len());
    let mut kkt = 0.0_f64;
    for k in 0..n {
        let mut v = b.g[k];
        for r in 0..mc {
            v += b.jc[(r, k)] * b.lambda[r];
        }
        kkt = kkt.max(v.abs());
    }
    kkt
}

/// Backtracking on the ℓ1 merit `½|f|² + penalty |c|₁` from the full step (`merit` its value
/// and `slope` its directional derivative at `b.x`); a `short` step is taken whole when its
/// constraints are finite. The trial point and its residuals are left in `b.*_t`.
fn merit_search<P: Constrained>(
    problem: &mut P,
    b: &mut Buffers,
    project: &impl Fn(&mut [f64]),
    penalty: f64,
    (merit, slope): (f64, f64),
    short: bool,
) -> Result<bool, ProblemError> {
    let n = b.x.len();
    let mut alpha = 1.0;
    while alpha >= 1e-10 {
        for k in 0..n {
            b.x_t[k] = b.x[k] + alpha * b.step[k];
        }
        project(&mut b.x_t);
        problem.evaluate(&b.x_t, &mut b.f_t, &mut b.jf_t, &mut b.c_t, &mut b.jc_t)?;
        let trial = 0.5 * b.f_t.norm_squared() + penalty * b.c_t.iter().map(|v| v.abs()).sum::<f64>();
        let local = short && b.c_t.iter().all(|v| v.is_finite());
        if trial.is_finite() && (local || trial <= merit + 1e-4 * alpha * slope.min(0.0)) {
            return Ok(true);
        }
        alpha *= 0.5;
    }
    Ok(false)
}

/// The iterations whose history is reserved up front.
const HISTORY_RESERVED: usize = 4096;
