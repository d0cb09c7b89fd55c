//! Dense convex quadratic programs, solved by Clarabel (an interior-point solver, pure Rust) or,
//! with the `osqp` feature, by OSQP (operator splitting, warm-started):
//!
//! ```text
//! minimise ½ xᵀ H x + fᵀ x   subject to   A_eq x = b_eq,   A_in x ≤ b_in,   l ≤ x ≤ u
//! ```
//!
//! The bounds `l ≤ x ≤ u` are kept apart from `A_in` so that Clarabel sees them as the sparse
//! rows they are (one entry each): a dense row costs fill in every factorisation.
//!
//! A [`QpSolver`] is built once for the problem's dimensions and [`QpMethod`], and reused: the
//! first solve sets the engine up with dense sparsity patterns, later solves overwrite its data
//! in place (no new factorisation structures are allocated). Clarabel starts every solve cold;
//! OSQP starts from the previous solution, which is what a controller stepping along a
//! trajectory wants. Bad data (wrong shapes, NaN,
//! an indefinite `H`) is a [`QpStatus::InvalidInput`]; infeasibility and solver failures are
//! statuses too, never panics.
//!
//! ```
//! use cdts_solvers::qp::{QpProblem, QpSolver, QpStatus};
//! use nalgebra::{Cholesky, DMatrix, DVector};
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

mod interior_point;
#[cfg(feature = "osqp")]
mod operator_splitting;

use nalgebra::{Cholesky, DMatrix, DVector};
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
    /// `b_in` (m_in); `+∞` leaves its row unconstrained (a row kept in place so that the
    /// problem keeps its shape, and a warm start its meaning).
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
        let parts: [(&str, &[f64]); 7] = [
            ("lower bound", lower.as_slice()),
            ("upper bound", upper.as_slice()),
            ("hessian", self.hessian.as_slice()),
            ("gradient", self.gradient.as_slice()),
            ("equality", self.equality.as_slice()),
            ("equality bound", self.equality_bound.as_slice()),
            ("inequality", self.inequality.as_slice()),
        ];
        if let Some((name, _)) = parts.iter().find(|(_, v)| v.iter().any(|x| !x.is_finite())) {
            return Some(format!("QP: the {name} has a NaN or infinite entry"));
        }
        // `+∞` is an absent row; NaN and `-∞` are errors.
        let unbounded_below = |b: &f64| b.is_nan() || *b == f64::NEG_INFINITY;
        self.inequality_bound
            .iter()
            .any(unbounded_below)
            .then(|| "QP: the inequality bound has a NaN or -∞ entry".into())
    }
}

/// How a QP solve ended.
#[derive(Clone, Debug, PartialEq)]
pub enum QpStatus {
    /// Solved to the solver's tolerances.
    Solved,
    /// Solved to the solver's reduced tolerances: Clarabel's "almost solved"; OSQP's "solved
    /// inaccurate", or solved without a successful polish (to its ADMM tolerances, 1e-5).
    AlmostSolved,
    /// No `x` satisfies the constraints (the solver found a certificate).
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
    /// Interior-point or ADMM iterations.
    pub iterations: u32,
}

/// The algorithm that solves a [`QpSolver`]'s problems.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum QpMethod {
    /// Clarabel's interior-point method (pure Rust, always built): each solve starts cold and
    /// ends at 1e-8 accuracy.
    #[default]
    InteriorPoint,
    /// OSQP's operator splitting (ADMM, in C; the `osqp` feature): each solve is warm-started
    /// from the previous one and polished onto its active set.
    OperatorSplitting,
}

impl QpMethod {
    /// Both methods, built or not.
    pub const ALL: [QpMethod; 2] = [QpMethod::InteriorPoint, QpMethod::OperatorSplitting];

    /// The solver's name: `clarabel` or `osqp`.
    pub fn name(self) -> &'static str {
        match self {
            QpMethod::InteriorPoint => "clarabel",
            QpMethod::OperatorSplitting => "osqp",
        }
    }

    /// The method named `name` (`clarabel`, `osqp`).
    pub fn from_name(name: &str) -> Option<Self> {
        QpMethod::ALL.into_iter().find(|m| m.name() == name)
    }

    /// Whether this build has it (OSQP needs the `osqp` feature).
    pub fn is_available(self) -> bool {
        match self {
            QpMethod::InteriorPoint => true,
            QpMethod::OperatorSplitting => cfg!(feature = "osqp"),
        }
    }
}

impl fmt::Display for QpMethod {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The engine behind a [`QpSolver`].
enum Engine {
    InteriorPoint(Box<interior_point::InteriorPoint>),
    #[cfg(feature = "osqp")]
    OperatorSplitting(Box<operator_splitting::OperatorSplitting>),
    /// A method this build does not have.
    #[cfg(not(feature = "osqp"))]
    Unavailable,
}

/// A QP solver set up once for a problem size and reused (see the module's docs).
pub struct QpSolver {
    dimensions: (usize, usize, usize),
    /// Whether `x` has bounds.
    bounded: bool,
    method: QpMethod,
    engine: Engine,
    /// `H + εI`, factorised to refuse an indefinite `H` (Clarabel would return a stationary
    /// point as solved, OSQP fail inside an update).
    convexity: DMatrix<f64>,
    /// Iteration limit of each solve (interior-point or ADMM iterations).
    pub max_iterations: u32,
}

impl fmt::Debug for QpSolver {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("QpSolver").field("dimensions", &self.dimensions).field("method", &self.method).finish()
    }
}

impl Clone for QpSolver {
    /// A solver of the same size and method, not yet set up (the engines' states are not
    /// cloneable).
    fn clone(&self) -> Self {
        let (n, me, mi) = self.dimensions;
        QpSolver { max_iterations: self.max_iterations, ..QpSolver::with_method(self.method, n, me, mi, self.bounded) }
    }
}

impl QpSolver {
    /// A Clarabel solver for `n` unknowns, `equalities` and `inequalities` rows, and bounds on
    /// `x` if `bounded`.
    pub fn new(n: usize, equalities: usize, inequalities: usize, bounded: bool) -> Self {
        QpSolver::with_method(QpMethod::InteriorPoint, n, equalities, inequalities, bounded)
    }

    /// [`Self::new`] by `method`. A method this build lacks answers every solve with
    /// [`QpStatus::InvalidInput`].
    pub fn with_method(method: QpMethod, n: usize, equalities: usize, inequalities: usize, bounded: bool) -> Self {
        let dimensions = (n, equalities, inequalities);
        let (engine, max_iterations) = match method {
            QpMethod::InteriorPoint => {
                (Engine::InteriorPoint(Box::new(interior_point::InteriorPoint::new(dimensions, bounded))), 50)
            }
            #[cfg(feature = "osqp")]
            QpMethod::OperatorSplitting => (
                Engine::OperatorSplitting(Box::new(operator_splitting::OperatorSplitting::new(dimensions, bounded))),
                4000,
            ),
            #[cfg(not(feature = "osqp"))]
            QpMethod::OperatorSplitting => (Engine::Unavailable, 0),
        };
        QpSolver { dimensions, bounded, method, engine, max_iterations, convexity: DMatrix::zeros(n, n) }
    }

    /// The `(n, m_eq, m_in)` it was built for.
    pub fn dimensions(&self) -> (usize, usize, usize) {
        self.dimensions
    }

    /// The method it solves by.
    pub fn method(&self) -> QpMethod {
        self.method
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
    /// the engine is set up).
    pub fn solve_into(&mut self, problem: &QpProblem, report: &mut QpReport) {
        let (n, _, mi) = self.dimensions;
        report.iterations = 0;
        if report.x.len() != n || report.inequality_multipliers.len() != mi {
            report.x = DVector::zeros(n);
            report.inequality_multipliers = DVector::zeros(mi);
        }
        report.x.fill(0.0);
        report.inequality_multipliers.fill(0.0);
        report.status = match self.refusal(problem) {
            Some(why) => QpStatus::InvalidInput(why),
            None if !self.is_convex(problem) => {
                QpStatus::InvalidInput("QP: the hessian is not positive semidefinite".into())
            }
            None => self.run(problem, report),
        };
        let solved = report.status.is_success() && report.x.iter().all(|x| x.is_finite());
        if !solved {
            report.x.fill(0.0);
            report.inequality_multipliers.fill(0.0);
            if report.status.is_success() {
                report.status = QpStatus::NumericalError;
            }
        }
    }

    /// Why `problem` cannot be given to this solver, or `None`.
    fn refusal(&self, problem: &QpProblem) -> Option<String> {
        if problem.dimensions() != self.dimensions || problem.bounds.is_some() != self.bounded {
            return Some(format!(
                "QP: dimensions {:?} (bounded: {}), the solver's are {:?} (bounded: {})",
                problem.dimensions(),
                problem.bounds.is_some(),
                self.dimensions,
                self.bounded
            ));
        }
        if let Some(why) = problem.invalid() {
            return Some(why);
        }
        // Clarabel's factorisation indexes past an empty system (a panic, measured).
        (self.dimensions.0 == 0).then(|| "QP: no unknowns".into())
    }

    /// Whether `H` (its upper triangle) is positive semidefinite, to a tolerance relative to its
    /// diagonal: a Cholesky factorisation of `H + εI` in the reused buffer.
    fn is_convex(&mut self, p: &QpProblem) -> bool {
        let n = self.dimensions.0;
        let scale = (0..n).map(|i| p.hessian[(i, i)].abs()).fold(1.0, f64::max);
        let mut m = std::mem::replace(&mut self.convexity, DMatrix::zeros(0, 0));
        if m.shape() != (n, n) {
            m = DMatrix::zeros(n, n);
        }
        for j in 0..n {
            for i in 0..=j {
                (m[(i, j)], m[(j, i)]) = (p.hessian[(i, j)], p.hessian[(i, j)]);
            }
            m[(j, j)] += 1e-9 * scale;
        }
        match Cholesky::new(m) {
            Some(factor) => {
                self.convexity = factor.unpack();
                true
            }
            None => false,
        }
    }

    fn run(&mut self, problem: &QpProblem, report: &mut QpReport) -> QpStatus {
        let limit = self.max_iterations;
        match &mut self.engine {
            Engine::InteriorPoint(engine) => engine.solve(problem, limit, report),
            #[cfg(feature = "osqp")]
            Engine::OperatorSplitting(engine) => engine.solve(problem, limit, report),
            #[cfg(not(feature = "osqp"))]
            Engine::Unavailable => QpStatus::InvalidInput(format!(
                "QP: the {} solver is not in this build (built without the `osqp` feature)",
                self.method
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The methods this build has.
    pub(super) fn methods() -> Vec<QpMethod> {
        QpMethod::ALL.into_iter().filter(|m| m.is_available()).collect()
    }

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
        for method in methods() {
            let mut solver = QpSolver::with_method(method, 1, 0, 2, false);
            for (target, expected) in [(0.5, 0.5), (3.0, 1.0), (-4.0, -1.0), (0.0, 0.0)] {
                let r = solver.solve(&box_problem(target));
                assert_eq!(r.status, QpStatus::Solved);
                assert!((r.x[0] - expected).abs() < 1e-7, "{target}: {}", r.x[0]);
            }
        }
    }

    #[test]
    fn equality_and_active_multiplier() {
        for method in methods() {
            // min ½|x|² s.t. x₁ + x₂ = 1, x₁ ≤ 0.2: x = (0.2, 0.8), the bound active.
            let mut p = QpProblem::new(2, 1, 1);
            p.hessian = DMatrix::identity(2, 2);
            p.equality = DMatrix::from_row_slice(1, 2, &[1.0, 1.0]);
            p.equality_bound = DVector::from_column_slice(&[1.0]);
            p.inequality = DMatrix::from_row_slice(1, 2, &[1.0, 0.0]);
            p.inequality_bound = DVector::from_column_slice(&[0.2]);
            let r = QpSolver::with_method(method, 2, 1, 1, false).solve(&p);
            assert_eq!(r.status, QpStatus::Solved);
            assert!((&r.x - DVector::from_column_slice(&[0.2, 0.8])).norm() < 1e-7);
            assert!((r.inequality_multipliers[0] - 0.6).abs() < 1e-6, "{}", r.inequality_multipliers[0]);
        }
    }

    #[test]
    fn bounds_are_sparse_rows() {
        for method in methods() {
            // min ½|x - (3, -3, 0)|² with -1 ≤ x ≤ 1 and x₁ + x₂ + x₃ ≤ 0.5.
            let mut p =
                QpProblem::new(3, 0, 1).with_bounds(DVector::from_element(3, -1.0), DVector::from_element(3, 1.0));
            p.hessian = DMatrix::identity(3, 3);
            p.gradient = DVector::from_column_slice(&[-3.0, 3.0, 0.0]);
            p.inequality = DMatrix::from_row_slice(1, 3, &[1.0, 1.0, 1.0]);
            p.inequality_bound[0] = 0.5;
            let r = QpSolver::with_method(method, 3, 0, 1, true).solve(&p);
            assert_eq!(r.status, QpStatus::Solved);
            // x₁ = 1, x₂ = -1 at their bounds; x₃ = 0 leaves the sum at 0 < 0.5.
            assert!((&r.x - DVector::from_column_slice(&[1.0, -1.0, 0.0])).norm() < 1e-7, "{}", r.x);
            let mut crossed = p.clone();
            crossed.bounds = Some((DVector::from_element(3, 1.0), DVector::from_element(3, -1.0)));
            assert!(matches!(
                QpSolver::with_method(method, 3, 0, 1, true).solve(&crossed).status,
                QpStatus::InvalidInput(_)
            ));
            assert!(matches!(
                QpSolver::with_method(method, 3, 0, 1, false).solve(&p).status,
                QpStatus::InvalidInput(_)
            ));
        }
    }

    #[test]
    fn infeasible_and_bad_data_are_statuses() {
        for method in methods() {
            let mut p = box_problem(0.0);
            p.inequality_bound = DVector::from_column_slice(&[-1.0, -1.0]); // x ≤ -1 and x ≥ 1
            assert_eq!(QpSolver::with_method(method, 1, 0, 2, false).solve(&p).status, QpStatus::Infeasible);
            let mut p = box_problem(0.0);
            p.gradient[0] = f64::NAN;
            assert!(matches!(
                QpSolver::with_method(method, 1, 0, 2, false).solve(&p).status,
                QpStatus::InvalidInput(_)
            ));
            let r = QpSolver::with_method(method, 2, 0, 2, false).solve(&box_problem(0.0));
            assert!(matches!(r.status, QpStatus::InvalidInput(ref m) if m.contains("dimensions")), "{:?}", r.status);
            // Unbounded: min -x with no upper bound.
            let mut p = QpProblem::new(1, 0, 1);
            p.gradient[0] = -1.0;
            p.inequality = DMatrix::from_row_slice(1, 1, &[-1.0]);
            assert_eq!(QpSolver::with_method(method, 1, 0, 1, false).solve(&p).status, QpStatus::Unbounded);
            // No unknowns (Clarabel would panic).
            let r = QpSolver::with_method(method, 0, 0, 0, false).solve(&QpProblem::new(0, 0, 0));
            assert!(matches!(r.status, QpStatus::InvalidInput(ref m) if m.contains("no unknowns")), "{:?}", r.status);
        }
    }
}

#[cfg(test)]
mod update_tests {
    use super::tests::methods;
    use super::*;

    #[test]
    fn an_active_row_with_bounds_after_an_update() {
        for method in methods() {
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
            let mut reused = QpSolver::with_method(method, 2, 0, 1, true);
            for c in [[0.0, 0.0], [3.0, 3.0], [1.0, 4.0]] {
                let (a, b) =
                    (reused.solve(&problem(c)), QpSolver::with_method(method, 2, 0, 1, true).solve(&problem(c)));
                assert!((&a.x - &b.x).norm() < 1e-8, "{c:?}: {} vs {}", a.x, b.x);
                assert!(a.x[0] + 2.0 * a.x[1] <= 1.0 + 1e-8, "{c:?}: {}", a.x);
            }
        }
    }
}

#[cfg(test)]
mod method_tests {
    use super::tests::methods;
    use super::*;

    /// A controller-like QP: `n` unknowns, `H = JᵀJ + 0.002 I`, `rows` dense inequalities of which
    /// some bind, bounds of ±0.5; the data are a deterministic sequence (no random crate needed).
    fn controller_like(n: usize, rows: usize, phase: f64) -> QpProblem {
        // A hash of (i, j) into [-1, 1) (full rank, unlike a smooth function of i and j).
        let entry = |i: usize, j: usize| ((i as f64 * 12.9898 + j as f64 * 78.233).sin() * 43758.5453).fract() + phase;
        let jacobian = DMatrix::from_fn(12, n, entry);
        let mut p =
            QpProblem::new(n, 0, rows).with_bounds(DVector::from_element(n, -0.5), DVector::from_element(n, 0.5));
        p.hessian = jacobian.tr_mul(&jacobian) + DMatrix::identity(n, n) * 0.002;
        p.gradient = jacobian.tr_mul(&DVector::from_fn(12, |i, _| 3.0 * entry(i, 99)));
        p.inequality = DMatrix::from_fn(rows, n, |i, j| entry(i + 50, j));
        p.inequality_bound = DVector::from_fn(rows, |i, _| 0.05 + 0.1 * (i % 3) as f64);
        p
    }

    #[test]
    fn the_methods_agree_and_keep_the_constraints() {
        let reference = QpSolver::new(14, 0, 30, true).solve(&controller_like(14, 30, 0.0));
        assert_eq!(reference.status, QpStatus::Solved);
        assert!(reference.inequality_multipliers.iter().filter(|m| **m > 1e-6).count() >= 2, "no row binds");
        for method in methods() {
            let p = controller_like(14, 30, 0.0);
            let r = QpSolver::with_method(method, 14, 0, 30, true).solve(&p);
            assert!(r.status.is_success(), "{method}: {:?}", r.status);
            assert!((&r.x - &reference.x).norm() < 1e-6, "{method}: {} vs {}", r.x, reference.x);
            let slack = &p.inequality_bound - &p.inequality * &r.x;
            assert!(slack.min() > -1e-7, "{method}: a row is violated by {}", -slack.min());
        }
    }

    #[test]
    fn an_absent_row_is_unconstrained() {
        for method in methods() {
            // min ½|x - (3, 3)|² s.t. x₁ ≤ 1 and (absent) x₂ ≤ 0: x = (1, 3).
            let mut p = QpProblem::new(2, 0, 2);
            p.hessian = DMatrix::identity(2, 2);
            p.gradient = DVector::from_column_slice(&[-3.0, -3.0]);
            p.inequality = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 1.0]);
            p.inequality_bound = DVector::from_column_slice(&[1.0, f64::INFINITY]);
            let r = QpSolver::with_method(method, 2, 0, 2, false).solve(&p);
            assert_eq!(r.status, QpStatus::Solved, "{method}");
            assert!((&r.x - DVector::from_column_slice(&[1.0, 3.0])).norm() < 1e-6, "{method}: {}", r.x);
            p.inequality_bound[1] = f64::NEG_INFINITY;
            let refused = QpSolver::with_method(method, 2, 0, 2, false).solve(&p).status;
            assert!(matches!(refused, QpStatus::InvalidInput(ref m) if m.contains("-∞")), "{method}: {refused:?}");
        }
    }

    #[test]
    fn an_indefinite_hessian_is_refused() {
        for method in methods() {
            // min ½ (x₁² - x₂²) with |x| ≤ 1: not convex.
            let mut p =
                QpProblem::new(2, 0, 0).with_bounds(DVector::from_element(2, -1.0), DVector::from_element(2, 1.0));
            p.hessian = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, -1.0]);
            let status = QpSolver::with_method(method, 2, 0, 0, true).solve(&p).status;
            assert!(
                matches!(status, QpStatus::InvalidInput(ref m) if m.contains("semidefinite")),
                "{method}: {status:?}"
            );
            // Semidefinite is convex: a linear program in a box.
            p.hessian[(1, 1)] = 0.0;
            p.gradient[1] = 1.0;
            let r = QpSolver::with_method(method, 2, 0, 0, true).solve(&p);
            assert!(r.status.is_success() && (r.x[1] + 1.0).abs() < 1e-6, "{method}: {:?} {}", r.status, r.x);
        }
    }

    #[cfg(feature = "osqp")]
    #[test]
    fn operator_splitting_starts_from_the_previous_solution() {
        let mut solver = QpSolver::with_method(QpMethod::OperatorSplitting, 14, 0, 30, true);
        let cold = solver.solve(&controller_like(14, 30, 0.0));
        let moved = controller_like(14, 30, 1e-4);
        let warm = solver.solve(&moved);
        let reference = QpSolver::new(14, 0, 30, true).solve(&moved);
        assert!(warm.status.is_success(), "{:?}", warm.status);
        // Polished, to the accuracy of a direct solve; unpolished, to ADMM's 1e-5.
        let bound = if warm.status == QpStatus::Solved { 1e-6 } else { 1e-3 };
        assert!((&warm.x - &reference.x).norm() < bound, "{:?}: {} vs {}", warm.status, warm.x, reference.x);
        assert!(warm.iterations < cold.iterations, "warm {} cold {}", warm.iterations, cold.iterations);
    }

    #[cfg(not(feature = "osqp"))]
    #[test]
    fn a_method_not_built_is_an_invalid_input() {
        assert!(!QpMethod::OperatorSplitting.is_available());
        let r = QpSolver::with_method(QpMethod::OperatorSplitting, 1, 0, 0, false).solve(&QpProblem::new(1, 0, 0));
        assert!(matches!(r.status, QpStatus::InvalidInput(ref m) if m.contains("osqp")), "{:?}", r.status);
    }

    #[test]
    fn methods_by_name() {
        for method in QpMethod::ALL {
            assert_eq!(QpMethod::from_name(method.name()), Some(method));
        }
        assert_eq!(QpMethod::from_name("quadprog"), None);
    }
}
