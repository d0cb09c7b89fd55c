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

    /// The warm start the next step begins from: the last solve's controls (`None` before the
    /// first step or after [`Mpc::reset`]).
    pub fn warm_start(&self) -> Option<&[DVector<f64>]> {
        self.warm.then(|| self.solver.controls())
    }

    /// Takes `controls` (one per step of the horizon, each of the controls' size) as the warm
    /// start, as if the last solve had ended with them: how a controller carried elsewhere
    /// resumes. `false` (and nothing changed) if their number or sizes do not fit.
    pub fn set_warm_start(&mut self, controls: &[DVector<f64>]) -> bool {
        let own = self.solver.controls();
        if controls.len() != own.len() || controls.iter().zip(own).any(|(a, b)| a.len() != b.len()) {
            return false;
        }
        self.solver.set_controls(controls);
        self.warm = true;
        true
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
