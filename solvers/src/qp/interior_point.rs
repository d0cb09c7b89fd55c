//! The interior-point engine: Clarabel, set up on the first solve with dense sparsity patterns,
//! its data overwritten in place afterwards.

use super::{QpProblem, QpReport, QpStatus};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};

/// Clarabel's state and the data in its layouts.
pub(super) struct InteriorPoint {
    dimensions: (usize, usize, usize),
    /// Whether `x` has bounds (rows appended to the constraints).
    bounded: bool,
    solver: Option<DefaultSolver<f64>>,
    /// The iteration limit Clarabel was set up with.
    max_iterations: u32,
    /// Upper triangle of `H` in column-major order (the CSC values of a dense triangle).
    hessian_values: Vec<f64>,
    /// `[A_eq; A_in; I; -I]` in column-major order.
    constraint_values: Vec<f64>,
    /// `f`.
    gradient: Vec<f64>,
    /// `[b_eq; b_in; u; -l]`.
    bounds: Vec<f64>,
}

impl InteriorPoint {
    pub(super) fn new(dimensions: (usize, usize, usize), bounded: bool) -> Self {
        let (n, me, mi) = dimensions;
        let m = me + mi;
        InteriorPoint {
            dimensions,
            bounded,
            solver: None,
            max_iterations: 0,
            hessian_values: Vec::with_capacity(n * (n + 1) / 2),
            constraint_values: Vec::with_capacity((m + 2) * n),
            gradient: Vec::with_capacity(n),
            bounds: Vec::with_capacity(m + 2 * n),
        }
    }

    /// Loads and solves (the data are valid and of this engine's sizes); the report's `x`,
    /// multipliers and iterations on success.
    pub(super) fn solve(&mut self, problem: &QpProblem, max_iterations: u32, report: &mut QpReport) -> QpStatus {
        self.pack(problem);
        if let Err(why) = self.load(max_iterations) {
            return QpStatus::InvalidInput(why);
        }
        let Some(solver) = self.solver.as_mut() else { return QpStatus::NumericalError };
        solver.solve();
        let status = status_of(solver.solution.status);
        if status.is_success() {
            let (_, me, mi) = self.dimensions;
            report.iterations = solver.solution.iterations;
            report.x.as_mut_slice().copy_from_slice(&solver.solution.x);
            report.inequality_multipliers.as_mut_slice().copy_from_slice(&solver.solution.z[me..me + mi]);
        }
        status
    }

    /// The data in Clarabel's dense CSC layouts; a row without bound (`+∞`) becomes `0 ≤ 1`,
    /// which holds everywhere and keeps the layout.
    fn pack(&mut self, p: &QpProblem) {
        let (n, _, _) = self.dimensions;
        let absent = |r: usize| p.inequality_bound[r] == f64::INFINITY;
        self.hessian_values.clear();
        for j in 0..n {
            self.hessian_values.extend((0..=j).map(|i| p.hessian[(i, j)]));
        }
        self.constraint_values.clear();
        for j in 0..n {
            self.constraint_values.extend(p.equality.column(j).iter());
            let inequality = p.inequality.column(j);
            self.constraint_values.extend(inequality.iter().enumerate().map(|(r, a)| if absent(r) { 0.0 } else { *a }));
            if self.bounded {
                self.constraint_values.extend([1.0, -1.0]);
            }
        }
        self.gradient.clear();
        self.gradient.extend(p.gradient.iter());
        self.bounds.clear();
        self.bounds.extend(p.equality_bound.iter());
        self.bounds.extend(p.inequality_bound.iter().map(|b| if *b == f64::INFINITY { 1.0 } else { *b }));
        if let Some((lower, upper)) = &p.bounds {
            self.bounds.extend(upper.iter().copied().chain(lower.iter().map(|l| -l)));
        }
    }

    /// Sets Clarabel up on the first call (or when the iteration limit changed), overwrites its
    /// data afterwards.
    fn load(&mut self, max_iterations: u32) -> Result<(), String> {
        if let Some(solver) = self.solver.as_mut().filter(|_| self.max_iterations == max_iterations) {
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
            max_iter: max_iterations,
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
        self.max_iterations = max_iterations;
        Ok(())
    }
}

/// Clarabel's status in this crate's terms.
fn status_of(status: SolverStatus) -> QpStatus {
    match status {
        SolverStatus::Solved => QpStatus::Solved,
        SolverStatus::AlmostSolved => QpStatus::AlmostSolved,
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => QpStatus::Infeasible,
        SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => QpStatus::Unbounded,
        SolverStatus::MaxIterations | SolverStatus::MaxTime => QpStatus::IterationLimit,
        _ => QpStatus::NumericalError,
    }
}
