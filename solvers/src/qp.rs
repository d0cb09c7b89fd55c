//! Dense convex quadratic programs, solved by Clarabel (an interior-point solver, pure Rust):
//!
//! ```text
//! minimise ½ xᵀ H x + fᵀ x   subject to   A_eq x = b_eq,   A_in x ≤ b_in,   l ≤ x ≤ u
//! ```
//!
//! The bounds `l ≤ x ≤ u` are kept apart from `A_in` so that Clarabel sees them as the sparse
//! rows they are (one entry each): a dense row costs fill in every factorisation.
//!
//! A [`QpSolver`] is built once for the problem's dimensions and reused: the first solve sets
//! Clarabel up with dense sparsity patterns, later solves overwrite its data in place (Clarabel's
//! data updating, which allocates no new factorisation structures). Bad data (wrong shapes, NaN,
//! an indefinite `H`) is a [`QpStatus::InvalidInput`]; infeasibility and solver failures are
//! statuses too, never panics.
//!
//! ```
//! use cdts_solvers::qp::{QpProblem, QpSolver, QpStatus};
//! use nalgebra::{DMatrix, DVector};
//! // min ½|x - (2, 2)|² subject to x₁ + x₂ ≤ 2: the projection onto the half plane, (1, 1).
//! let mut p = QpProblem::new(2, 0, 1);
//! p.hessian = DMatrix::identity(2, 2);
//! p.gradient = DVector::from_column_slice(&[-2.0, -2.0]);
//! p.inequality = DMatrix::from_row_slice(1, 2, &[1.0, 1.0]);
//! p.inequality_bound = DVector::from_column_slice(&[2.0]);
//! let mut solver = QpSolver::new(2, 0, 1, false);
//! let report = solver.solve(&p);
//! assert_eq!(report.status, QpStatus::Solved);
//! assert!((&report.x - DVector::from_column_slice(&[1.0, 1.0])).norm() < 1e-7);
//! ```

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use nalgebra::{DMatrix, DVector};
use std::fmt;

/// The data of one QP (dense): `min ½ xᵀ H x + fᵀ x` s.t. `A_eq x = b_eq`, `A_in x ≤ b_in`.
#[derive(Clone, Debug, PartialEq)]
pub struct QpProblem {
    /// `H` (n x n), symmetric positive semidefinite; only its upper triangle is read.
    pub hessian: DMatrix<f64>,
    /// `f` (n).
    pub gradient: DVector<f64>,
    /// `A_eq` (m_eq x n).
    pub equality: DMatrix<f64>,
    /// `b_eq` (m_eq).
    pub equality_bound: DVector<f64>,
    /// `A_in` (m_in x n).
    pub inequality: DMatrix<f64>,
    /// `b_in` (m_in).
    pub inequality_bound: DVector<f64>,
    /// `(l, u)` (n each), the bounds of `x`, or `None` for an unbounded `x`.
    pub bounds: Option<(DVector<f64>, DVector<f64>)>,
}

impl QpProblem {
    /// A problem of `n` unknowns, `equalities` and `inequalities` rows, all zero.
    pub fn new(n: usize, equalities: usize, inequalities: usize) -> Self {
        QpProblem {
            hessian: DMatrix::zeros(n, n),
            gradient: DVector::zeros(n),
            equality: DMatrix::zeros(equalities, n),
            equality_bound: DVector::zeros(equalities),
            inequality: DMatrix::zeros(inequalities, n),
            inequality_bound: DVector::zeros(inequalities),
            bounds: None,
        }
    }

    /// `(n, m_eq, m_in)`.
    pub fn dimensions(&self) -> (usize, usize, usize) {
        (self.gradient.len(), self.equality_bound.len(), self.inequality_bound.len())
    }

    /// The same problem with the bounds `lower ≤ x ≤ upper` (n each).
    pub fn with_bounds(mut self, lower: DVector<f64>, upper: DVector<f64>) -> Self {
        self.bounds = Some((lower, upper));
        self
    }

    /// Why these data cannot be solved (shapes, non-finite numbers), or `None`.
    pub fn invalid(&self) -> Option<String> {
        let (n, me, mi) = self.dimensions();
        let shapes = [
            ("hessian", self.hessian.shape(), (n, n)),
            ("equality", self.equality.shape(), (me, n)),
            ("inequality", self.inequality.shape(), (mi, n)),
        ];
        if let Some((name, found, expected)) = shapes.iter().find(|(_, f, e)| f != e) {
            return Some(format!("QP: {name} is {found:?}, expected {expected:?}"));
        }
        let none = DVector::zeros(0);
        let (lower, upper) = self.bounds.as_ref().map_or((&none, &none), |(l, u)| (l, u));
        if self.bounds.is_some() && (lower.len() != n || upper.len() != n) {
            return Some(format!("QP: the bounds have {} and {} entries, expected {n}", lower.len(), upper.len()));
        }
        if lower.iter().zip(upper.iter()).any(|(l, u)| l > u) {
            return Some("QP: a lower bound is above its upper bound".into());
        }
        let parts: [(&str, &[f64]); 8] = [
            ("lower bound", lower.as_slice()),
            ("upper bound", upper.as_slice()),
            ("hessian", self.hessian.as_slice()),
            ("gradient", self.gradient.as_slice()),
            ("equality", self.equality.as_slice()),
            ("equality bound", self.equality_bound.as_slice()),
            ("inequality", self.inequality.as_slice()),
            ("inequality bound", self.inequality_bound.as_slice()),
        ];
        parts
            .iter()
            .find(|(_, v)| v.iter().any(|x| !x.is_finite()))
            .map(|(name, _)| format!("QP: the {name} has a NaN or infinite entry"))
    }
}

/// How a QP solve ended.
#[derive(Clone, Debug, PartialEq)]
pub enum QpStatus {
    /// Solved to Clarabel's default tolerances.
    Solved,
    /// Solved to Clarabel's reduced tolerances.
    AlmostSolved,
    /// No `x` satisfies the constraints (Clarabel found a certificate).
    Infeasible,
    /// The objective is unbounded below on the feasible set.
    Unbounded,
    /// The iteration limit was reached.
    IterationLimit,
    /// The solver stopped on a numerical error or without progress.
    NumericalError,
    /// The data were refused before solving (shapes, NaN or infinite entries, settings).
    InvalidInput(String),
}

impl QpStatus {
    /// A solution was found (to full or reduced accuracy).
    pub fn is_success(&self) -> bool {
        matches!(self, QpStatus::Solved | QpStatus::AlmostSolved)
    }

    /// Short name.
    pub fn name(&self) -> &'static str {
        match self {
            QpStatus::Solved => "solved",
            QpStatus::AlmostSolved => "almost-solved",
            QpStatus::Infeasible => "infeasible",
            QpStatus::Unbounded => "unbounded",
            QpStatus::IterationLimit => "iteration-limit",
            QpStatus::NumericalError => "numerical-error",
            QpStatus::InvalidInput(_) => "invalid-input",
        }
    }

    fn of(status: SolverStatus) -> Self {
        match status {
            SolverStatus::Solved => QpStatus::Solved,
            SolverStatus::AlmostSolved => QpStatus::AlmostSolved,
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => QpStatus::Infeasible,
            SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => QpStatus::Unbounded,
            SolverStatus::MaxIterations | SolverStatus::MaxTime => QpStatus::IterationLimit,
            _ => QpStatus::NumericalError,
        }
    }
}

impl fmt::Display for QpStatus {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            QpStatus::InvalidInput(why) => write!(f, "invalid-input: {why}"),
            other => f.write_str(other.name()),
        }
    }
}

/// The outcome of [`QpSolver::solve`].
#[derive(Clone, Debug, PartialEq)]
pub struct QpReport {
    /// How the solve ended.
    pub status: QpStatus,
    /// The solution (zeros unless the status is a success).
    pub x: DVector<f64>,
    /// The multipliers of the inequalities (`≥ 0`; zeros unless solved).
    pub inequality_multipliers: DVector<f64>,
    /// Interior-point iterations.
    pub iterations: u32,
}

/// Clarabel, set up once for a problem size and reused (see the module's docs).
pub struct QpSolver {
    dimensions: (usize, usize, usize),
    /// Whether `x` has bounds (rows appended to the constraints).
    bounded: bool,
    solver: Option<DefaultSolver<f64>>,
    /// Upper triangle of `H` in column-major order (the CSC values of a dense triangle).
    hessian_values: Vec<f64>,
    /// `[A_eq; A_in]` in column-major order.
    constraint_values: Vec<f64>,
    /// `f`.
    gradient: Vec<f64>,
    /// `[b_eq; b_in]`.
    bounds: Vec<f64>,
    /// Iteration limit of each solve.
    pub max_iterations: u32,
}

impl fmt::Debug for QpSolver {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("QpSolver")
            .field("dimensions", &self.dimensions)
            .field("set_up", &self.solver.is_some())
            .finish()
    }
}

impl Clone for QpSolver {
    /// A solver of the same size, not yet set up (Clarabel's state is not cloneable).
    fn clone(&self) -> Self {
        let (n, me, mi) = self.dimensions;
        QpSolver { max_iterations: self.max_iterations, ..QpSolver::new(n, me, mi, self.bounded) }
    }
}

impl QpSolver {
    /// A solver for `n` unknowns, `equalities` and `inequalities` rows, and bounds on `x` if
    /// `bounded`.
    pub fn new(n: usize, equalities: usize, inequalities: usize, bounded: bool) -> Self {
        let m = equalities + inequalities;
        QpSolver {
            dimensions: (n, equalities, inequalities),
            bounded,
            solver: None,
            hessian_values: Vec::with_capacity(n * (n + 1) / 2),
            constraint_values: Vec::with_capacity((m + 2) * n),
            gradient: Vec::with_capacity(n),
            bounds: Vec::with_capacity(m + 2 * n),
            max_iterations: 50,
        }
    }

    /// The `(n, m_eq, m_in)` it was built for.
    pub fn dimensions(&self) -> (usize, usize, usize) {
        self.dimensions
    }

    /// Solves `problem` (its dimensions must be this solver's).
    pub fn solve(&mut self, problem: &QpProblem) -> QpReport {
        let (n, _, mi) = self.dimensions;
        let mut report = QpReport {
            status: QpStatus::NumericalError,
            x: DVector::zeros(n),
            inequality_multipliers: DVector::zeros(mi),
            iterations: 0,
        };
        self.solve_into(problem, &mut report);
        report
    }

    /// [`Self::solve`] into a report of this solver's sizes (reused: nothing is allocated once
    /// Clarabel is set up).
    pub fn solve_into(&mut self, problem: &QpProblem, report: &mut QpReport) {
        let (n, _, mi) = self.dimensions;
        report.iterations = 0;
        if report.x.len() != n || report.inequality_multipliers.len() != mi {
            report.x = DVector::zeros(n);
            report.inequality_multipliers = DVector::zeros(mi);
        }
        report.x.fill(0.0);
        report.inequality_multipliers.fill(0.0);
        report.status = self.run(problem);
        let Some(solver) = self.solver.as_ref().filter(|_| report.status.is_success()) else { return };
        report.iterations = solver.solution.iterations;
        report.x.as_mut_slice().copy_from_slice(&solver.solution.x);
        let me = self.dimensions.1;
        report.inequality_multipliers.as_mut_slice().copy_from_slice(&solver.solution.z[me..me + mi]);
    }

    /// Checks, loads and solves; the status (a success only with a finite solution).
    fn run(&mut self, problem: &QpProblem) -> QpStatus {
        if problem.dimensions() != self.dimensions || problem.bounds.is_some() != self.bounded {
            return QpStatus::InvalidInput(format!(
                "QP: dimensions {:?} (bounded: {}), the solver's are {:?} (bounded: {})",
                problem.dimensions(),
                problem.bounds.is_some(),
                self.dimensions,
                self.bounded
            ));
        }
        if let Some(why) = problem.invalid() {
            return QpStatus::InvalidInput(why);
        }
        // Clarabel's factorisation indexes past an empty system (a panic, measured).
        if self.dimensions.0 == 0 {
            return QpStatus::InvalidInput("QP: no unknowns".into());
        }
        self.pack(problem);
        if let Err(why) = self.load() {
            return QpStatus::InvalidInput(why);
        }
        let Some(solver) = self.solver.as_mut() else { return QpStatus::NumericalError };
        solver.solve();
        match QpStatus::of(solver.solution.status) {
            s if s.is_success() && solver.solution.x.iter().any(|x| !x.is_finite()) => QpStatus::NumericalError,
            s => s,
        }
    }

    /// The data in Clarabel's dense CSC layouts.
    fn pack(&mut self, p: &QpProblem) {
        let (n, _, _) = self.dimensions;
        self.hessian_values.clear();
        for j in 0..n {
            self.hessian_values.extend((0..=j).map(|i| p.hessian[(i, j)]));
        }
        self.constraint_values.clear();
        for j in 0..n {
            self.constraint_values.extend(p.equality.column(j).iter().chain(p.inequality.column(j).iter()));
            if self.bounded {
                self.constraint_values.extend([1.0, -1.0]);
            }
        }
        self.gradient.clear();
        self.gradient.extend(p.gradient.iter());
        self.bounds.clear();
        self.bounds.extend(p.equality_bound.iter().chain(p.inequality_bound.iter()));
        if let Some((lower, upper)) = &p.bounds {
            self.bounds.extend(upper.iter().copied().chain(lower.iter().map(|l| -l)));
        }
    }

    /// Sets Clarabel up on the first call, overwrites its data afterwards.
    fn load(&mut self) -> Result<(), String> {
        if let Some(solver) = self.solver.as_mut() {
            return solver
                .update_data(&self.hessian_values, &self.gradient, &self.constraint_values, &self.bounds)
                .map_err(|e| format!("QP: Clarabel refused the data update: {e}"));
        }
        let (n, me, mi) = self.dimensions;
        let m = me + mi;
        let b = if self.bounded { 2 } else { 0 };
        // Column j: the dense rows, then its upper-bound row m + j and lower-bound row m + n + j.
        let hessian = CscMatrix::new(
            n,
            n,
            (0..=n).map(|j| j * (j + 1) / 2).collect(),
            (0..n).flat_map(|j| 0..=j).collect(),
            self.hessian_values.clone(),
        );
        let constraints = CscMatrix::new(
            m + b * n,
            n,
            (0..=n).map(|j| j * (m + b)).collect(),
            (0..n).flat_map(|j| (0..m).chain([m + j, m + n + j].into_iter().take(b))).collect(),
            self.constraint_values.clone(),
        );
        let cones = [(me, SupportedConeT::ZeroConeT(me)), (mi + b * n, SupportedConeT::NonnegativeConeT(mi + b * n))];
        let cones: Vec<_> = cones.into_iter().filter(|(rows, _)| *rows > 0).map(|(_, c)| c).collect();
        let settings = DefaultSettings {
            verbose: false,
            presolve_enable: false,
            input_sparse_dropzeros: false,
            max_iter: self.max_iterations,
            // Small, well-scaled problems (velocities and Jacobians of order one): equilibration
            // and iterative refinement cost a third of a solve here and change no digit a
            // controller uses (the tests hold the solutions to 1e-7).
            iterative_refinement_enable: false,
            equilibrate_enable: false,
            ..DefaultSettings::default()
        };
        let solver = DefaultSolver::new(&hessian, &self.gradient, &constraints, &self.bounds, &cones, settings)
            .map_err(|e| format!("QP: Clarabel refused the problem: {e}"))?;
        self.solver = Some(solver);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn box_problem(target: f64) -> QpProblem {
        // min ½ (x - target)² s.t. -1 ≤ x ≤ 1.
        let mut p = QpProblem::new(1, 0, 2);
        p.hessian[(0, 0)] = 1.0;
        p.gradient[0] = -target;
        p.inequality = DMatrix::from_row_slice(2, 1, &[1.0, -1.0]);
        p.inequality_bound = DVector::from_column_slice(&[1.0, 1.0]);
        p
    }

    #[test]
    fn reuse_follows_new_data() {
        let mut solver = QpSolver::new(1, 0, 2, false);
        for (target, expected) in [(0.5, 0.5), (3.0, 1.0), (-4.0, -1.0), (0.0, 0.0)] {
            let r = solver.solve(&box_problem(target));
            assert_eq!(r.status, QpStatus::Solved);
            assert!((r.x[0] - expected).abs() < 1e-7, "{target}: {}", r.x[0]);
        }
    }

    #[test]
    fn equality_and_active_multiplier() {
        // min ½|x|² s.t. x₁ + x₂ = 1, x₁ ≤ 0.2: x = (0.2, 0.8), the bound active.
        let mut p = QpProblem::new(2, 1, 1);
        p.hessian = DMatrix::identity(2, 2);
        p.equality = DMatrix::from_row_slice(1, 2, &[1.0, 1.0]);
        p.equality_bound = DVector::from_column_slice(&[1.0]);
        p.inequality = DMatrix::from_row_slice(1, 2, &[1.0, 0.0]);
        p.inequality_bound = DVector::from_column_slice(&[0.2]);
        let r = QpSolver::new(2, 1, 1, false).solve(&p);
        assert_eq!(r.status, QpStatus::Solved);
        assert!((&r.x - DVector::from_column_slice(&[0.2, 0.8])).norm() < 1e-7);
        assert!((r.inequality_multipliers[0] - 0.6).abs() < 1e-6, "{}", r.inequality_multipliers[0]);
    }

    #[test]
    fn bounds_are_sparse_rows() {
        // min ½|x - (3, -3, 0)|² with -1 ≤ x ≤ 1 and x₁ + x₂ + x₃ ≤ 0.5.
        let mut p = QpProblem::new(3, 0, 1).with_bounds(DVector::from_element(3, -1.0), DVector::from_element(3, 1.0));
        p.hessian = DMatrix::identity(3, 3);
        p.gradient = DVector::from_column_slice(&[-3.0, 3.0, 0.0]);
        p.inequality = DMatrix::from_row_slice(1, 3, &[1.0, 1.0, 1.0]);
        p.inequality_bound[0] = 0.5;
        let r = QpSolver::new(3, 0, 1, true).solve(&p);
        assert_eq!(r.status, QpStatus::Solved);
        // x₁ = 1, x₂ = -1 at their bounds; x₃ = 0 leaves the sum at 0 < 0.5.
        assert!((&r.x - DVector::from_column_slice(&[1.0, -1.0, 0.0])).norm() < 1e-7, "{}", r.x);
        let mut crossed = p.clone();
        crossed.bounds = Some((DVector::from_element(3, 1.0), DVector::from_element(3, -1.0)));
        assert!(matches!(QpSolver::new(3, 0, 1, true).solve(&crossed).status, QpStatus::InvalidInput(_)));
        assert!(matches!(QpSolver::new(3, 0, 1, false).solve(&p).status, QpStatus::InvalidInput(_)));
    }

    #[test]
    fn infeasible_and_bad_data_are_statuses() {
        let mut p = box_problem(0.0);
        p.inequality_bound = DVector::from_column_slice(&[-1.0, -1.0]); // x ≤ -1 and x ≥ 1
        assert_eq!(QpSolver::new(1, 0, 2, false).solve(&p).status, QpStatus::Infeasible);
        let mut p = box_problem(0.0);
        p.gradient[0] = f64::NAN;
        assert!(matches!(QpSolver::new(1, 0, 2, false).solve(&p).status, QpStatus::InvalidInput(_)));
        let r = QpSolver::new(2, 0, 2, false).solve(&box_problem(0.0));
        assert!(matches!(r.status, QpStatus::InvalidInput(ref m) if m.contains("dimensions")), "{:?}", r.status);
        // Unbounded: min -x with no upper bound.
        let mut p = QpProblem::new(1, 0, 1);
        p.gradient[0] = -1.0;
        p.inequality = DMatrix::from_row_slice(1, 1, &[-1.0]);
        assert_eq!(QpSolver::new(1, 0, 1, false).solve(&p).status, QpStatus::Unbounded);
        // No unknowns (Clarabel would panic).
        let r = QpSolver::new(0, 0, 0, false).solve(&QpProblem::new(0, 0, 0));
        assert!(matches!(r.status, QpStatus::InvalidInput(ref m) if m.contains("no unknowns")), "{:?}", r.status);
    }
}

#[cfg(test)]
mod update_tests {
    use super::*;

    #[test]
    fn an_active_row_with_bounds_after_an_update() {
        // min ½|x - c|² s.t. x₁ + 2 x₂ ≤ 1, -5 ≤ x ≤ 5, for two c; the reused solver and fresh ones agree.
        let problem = |c: [f64; 2]| {
            let mut p =
                QpProblem::new(2, 0, 1).with_bounds(DVector::from_element(2, -5.0), DVector::from_element(2, 5.0));
            p.hessian = DMatrix::identity(2, 2);
            p.gradient = DVector::from_column_slice(&[-c[0], -c[1]]);
            p.inequality = DMatrix::from_row_slice(1, 2, &[1.0, 2.0]);
            p.inequality_bound[0] = 1.0;
            p
        };
        let mut reused = QpSolver::new(2, 0, 1, true);
        for c in [[0.0, 0.0], [3.0, 3.0], [1.0, 4.0]] {
            let (a, b) = (reused.solve(&problem(c)), QpSolver::new(2, 0, 1, true).solve(&problem(c)));
            assert!((&a.x - &b.x).norm() < 1e-8, "{c:?}: {} vs {}", a.x, b.x);
            assert!(a.x[0] + 2.0 * a.x[1] <= 1.0 + 1e-8, "{c:?}: {}", a.x);
        }
    }
}
