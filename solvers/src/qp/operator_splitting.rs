//! The operator-splitting engine: OSQP (Stellato et al., Math. Prog. Comp. 2020), set up on the
//! first solve with dense sparsity patterns; later solves overwrite its data, start from the
//! previous solution (ADMM converges in a few iterations when the problem moved a little, as a
//! controller's does between steps) and polish onto the active set (the solution to the
//! accuracy of a direct solve, when polishing succeeds).
//!
//! OSQP's form is `min ½ xᵀ P x + qᵀ x` s.t. `l ≤ A x ≤ u`: here `A = [A_eq; A_in; I]`,
//! `l = [b_eq; -∞; lower]`, `u = [b_eq; b_in; upper]`.

use super::{QpProblem, QpReport, QpStatus};
use osqp::{CscMatrix, PolishStatus, Problem, Settings, Status};
use std::borrow::Cow;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// OSQP's infinity: bounds beyond it are absent.
const OSQP_INFINITY: f64 = 1e30;

/// OSQP's state and the data in its layouts.
pub(super) struct OperatorSplitting {
    dimensions: (usize, usize, usize),
    bounded: bool,
    problem: Option<Problem>,
    max_iterations: u32,
    hessian: Csc,
    constraints: Csc,
    gradient: Vec<f64>,
    lower: Vec<f64>,
    upper: Vec<f64>,
}

/// A dense pattern in CSC layout.
struct Csc {
    rows: usize,
    columns: Vec<usize>,
    indices: Vec<usize>,
    values: Vec<f64>,
}

impl Csc {
    fn view(&self) -> CscMatrix<'_> {
        CscMatrix {
            nrows: self.rows,
            ncols: self.columns.len() - 1,
            indptr: Cow::Borrowed(&self.columns),
            indices: Cow::Borrowed(&self.indices),
            data: Cow::Borrowed(&self.values),
        }
    }
}

impl OperatorSplitting {
    pub(super) fn new(dimensions: (usize, usize, usize), bounded: bool) -> Self {
        let (n, me, mi) = dimensions;
        let (m, b) = (me + mi, usize::from(bounded));
        // P: the upper triangle, column by column; A: the dense rows, then row m + j of I.
        let hessian = Csc {
            rows: n,
            columns: (0..=n).map(|j| j * (j + 1) / 2).collect(),
            indices: (0..n).flat_map(|j| 0..=j).collect(),
            values: vec![0.0; n * (n + 1) / 2],
        };
        let constraints = Csc {
            rows: m + b * n,
            columns: (0..=n).map(|j| j * (m + b)).collect(),
            indices: (0..n).flat_map(|j| (0..m).chain((m + j..).take(b))).collect(),
            values: vec![0.0; n * (m + b)],
        };
        OperatorSplitting {
            dimensions,
            bounded,
            problem: None,
            max_iterations: 0,
            hessian,
            constraints,
            gradient: vec![0.0; n],
            lower: vec![0.0; m + b * n],
            upper: vec![0.0; m + b * n],
        }
    }

    /// Loads and solves (the data are valid and of this engine's sizes); the report's `x`,
    /// multipliers and iterations on success.
    pub(super) fn solve(&mut self, problem: &QpProblem, max_iterations: u32, report: &mut QpReport) -> QpStatus {
        self.pack(problem);
        // The crate asserts what OSQP reports as errors; the data were checked, so an assertion
        // here is OSQP's own failure: a status, and a fresh set-up next time.
        match catch_unwind(AssertUnwindSafe(|| self.run(max_iterations, report))) {
            Ok(status) => status,
            Err(_) => {
                self.problem = None;
                QpStatus::NumericalError
            }
        }
    }

    /// The data in OSQP's layouts.
    fn pack(&mut self, p: &QpProblem) {
        let (n, me, mi) = self.dimensions;
        let m = me + mi;
        let mut k = 0;
        for j in 0..n {
            for i in 0..=j {
                self.hessian.values[k] = p.hessian[(i, j)];
                k += 1;
            }
        }
        let mut k = 0;
        for j in 0..n {
            for a in p.equality.column(j).iter().chain(p.inequality.column(j).iter()) {
                self.constraints.values[k] = *a;
                k += 1;
            }
            if self.bounded {
                self.constraints.values[k] = 1.0;
                k += 1;
            }
        }
        self.gradient.copy_from_slice(p.gradient.as_slice());
        for (r, b) in p.equality_bound.iter().enumerate() {
            (self.lower[r], self.upper[r]) = (*b, *b);
        }
        for (r, b) in p.inequality_bound.iter().enumerate() {
            (self.lower[me + r], self.upper[me + r]) = (-OSQP_INFINITY, b.min(OSQP_INFINITY));
        }
        if let Some((lower, upper)) = &p.bounds {
            self.lower[m..].copy_from_slice(lower.as_slice());
            self.upper[m..].copy_from_slice(upper.as_slice());
        }
    }

    /// Sets OSQP up (first call, or a new iteration limit) or updates it, and solves.
    fn run(&mut self, max_iterations: u32, report: &mut QpReport) -> QpStatus {
        match self.problem.as_mut() {
            Some(problem) => {
                problem.update_P_A(self.hessian.view(), self.constraints.view());
                problem.update_lin_cost(&self.gradient);
                problem.update_bounds(&self.lower, &self.upper);
                if self.max_iterations != max_iterations {
                    problem.update_max_iter(max_iterations);
                    self.max_iterations = max_iterations;
                }
            }
            None => {
                // Measured on cross-arms' steps (cdts bench, qp_step_qp_osqp): Ruiz scaling
                // costs three quarters of an update and these problems are scaled by
                // construction (velocities, Jacobians of order one), as for Clarabel's
                // equilibration; polishing makes 1e-5 ADMM tolerances exact on the active set,
                // and a check every other iteration stops a warm start early.
                let settings = Settings::default()
                    .verbose(false)
                    .warm_start(true)
                    .scaling(None)
                    .polish(true)
                    .check_termination(Some(2))
                    .eps_abs(1e-5)
                    .eps_rel(1e-5)
                    .max_iter(max_iterations);
                let problem = Problem::new(
                    self.hessian.view(),
                    &self.gradient,
                    self.constraints.view(),
                    &self.lower,
                    &self.upper,
                    &settings,
                );
                match problem {
                    Ok(problem) => self.problem = Some(problem),
                    Err(e) => return QpStatus::InvalidInput(format!("QP: OSQP refused the problem: {e}")),
                }
                self.max_iterations = max_iterations;
            }
        }
        let Some(problem) = self.problem.as_mut() else { return QpStatus::NumericalError };
        let (_, me, mi) = self.dimensions;
        let status = problem.solve();
        let (solution, outcome) = match &status {
            // Unpolished, the solution holds to the ADMM tolerances only (1e-5).
            Status::Solved(s) if s.polish_status() != PolishStatus::Successful => (Some(s), QpStatus::AlmostSolved),
            Status::Solved(s) => (Some(s), QpStatus::Solved),
            Status::SolvedInaccurate(s) => (Some(s), QpStatus::AlmostSolved),
            Status::MaxIterationsReached(_) | Status::TimeLimitReached(_) => (None, QpStatus::IterationLimit),
            Status::PrimalInfeasible(_) | Status::PrimalInfeasibleInaccurate(_) => (None, QpStatus::Infeasible),
            Status::DualInfeasible(_) | Status::DualInfeasibleInaccurate(_) => (None, QpStatus::Unbounded),
            _ => (None, QpStatus::NumericalError),
        };
        if let Some(s) = solution {
            report.iterations = status.iter();
            report.x.as_mut_slice().copy_from_slice(s.x());
            // OSQP's y is positive where an upper bound binds: the multipliers of `A_in x ≤ b_in`.
            let y = &s.y()[me..me + mi];
            report.inequality_multipliers.iter_mut().zip(y).for_each(|(z, y)| *z = y.max(0.0));
        }
        outcome
    }
}
