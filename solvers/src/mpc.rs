//! Receding-horizon control: at every control period, iLQR from the measured state, warm-started
//! from the previous solution shifted by one step, with a fixed iteration budget; the first
//! control is applied.

use crate::ilqr::{Dynamics, Ilqr, IlqrOptions, IlqrReport, StageResiduals};
use nalgebra::DVector;

/// A model-predictive controller over an [`Ilqr`] solver.
#[derive(Clone, Debug)]
pub struct Mpc {
    solver: Ilqr,
    /// The iLQR options (`max_iterations` is the per-step budget).
    pub options: IlqrOptions,
    warm: bool,
}

impl Mpc {
    /// A controller for `nx` states, `nu` controls, `horizon` steps, at most `m` residual rows.
    pub fn new(nx: usize, nu: usize, horizon: usize, m: usize, options: IlqrOptions) -> Self {
        Mpc { solver: Ilqr::new(nx, nu, horizon, m), options, warm: false }
    }

    /// The underlying solver (its last trajectory).
    pub fn solver(&self) -> &Ilqr {
        &self.solver
    }

    /// Forgets the warm start (the next step starts from zero controls).
    pub fn reset(&mut self) {
        self.warm = false;
        let zeros: Vec<DVector<f64>> = self.solver.controls().iter().map(|u| DVector::zeros(u.len())).collect();
        self.solver.set_controls(&zeros);
    }

    /// One control period: solves from `x` and writes the first control into `u`.
    pub fn step<D: Dynamics, C: StageResiduals>(
        &mut self,
        dynamics: &D,
        cost: &mut C,
        x: &DVector<f64>,
        u: &mut DVector<f64>,
    ) -> IlqrReport {
        if self.warm {
            self.solver.shift();
        }
        let report = self.solver.solve(dynamics, cost, x, &self.options);
        self.warm = true;
        u.copy_from(&self.solver.controls()[0]);
        report
    }
}
