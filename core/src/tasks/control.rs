//! Task stacks as the state costs of an optimal-control problem over the joint-space double
//! integrator `x = [q; v]` (paper eq. 26): `r_k(x) = [tasks(q); w_v v]`, evaluated with one
//! kinematics pass per stage.

use super::{Evaluator, F64Evaluator, Residual, TaskStack};
use cdts_solvers::{ProblemError, StageResiduals};
use nalgebra::{DMatrix, DVector};

/// The stage and terminal residuals of an MPC problem built from task stacks.
pub struct TaskCost<'a, E: Evaluator> {
    evaluator: &'a E,
    stage: &'a TaskStack<E::State>,
    terminal: &'a TaskStack<E::State>,
    /// Weight of the velocity residual `w_v v` at every stage (damping).
    pub velocity_weight: f64,
    /// Weight of the velocity residual at the terminal state.
    pub terminal_velocity_weight: f64,
    horizon: usize,
    state: E::State,
    /// Kinematics passes so far.
    pub evaluations: usize,
}

impl<'a, E: Evaluator> TaskCost<'a, E> {
    /// Stage tasks for `k < horizon`, terminal tasks for `k = horizon`.
    pub fn new(
        evaluator: &'a E,
        stage: &'a TaskStack<E::State>,
        terminal: &'a TaskStack<E::State>,
        horizon: usize,
    ) -> Self {
        TaskCost {
            evaluator,
            stage,
            terminal,
            velocity_weight: 0.0,
            terminal_velocity_weight: 0.0,
            horizon,
            state: evaluator.new_state(),
            evaluations: 0,
        }
    }

    /// Switches the tasks (a new phase of a motion).
    pub fn set_tasks(&mut self, stage: &'a TaskStack<E::State>, terminal: &'a TaskStack<E::State>) {
        self.stage = stage;
        self.terminal = terminal;
    }

    /// The most rows any stage has.
    pub fn max_dim(&self) -> usize {
        self.stage.dim().max(self.terminal.dim()) + self.evaluator.dof()
    }

    fn stack(&self, k: usize) -> &'a TaskStack<E::State> {
        if k >= self.horizon {
            self.terminal
        } else {
            self.stage
        }
    }
}

impl<E: F64Evaluator> StageResiduals for TaskCost<'_, E> {
    fn dim(&self, k: usize) -> usize {
        self.stack(k).dim() + self.evaluator.dof()
    }
    fn evaluate(
        &mut self,
        k: usize,
        x: &DVector<f64>,
        r: &mut DVector<f64>,
        rx: &mut DMatrix<f64>,
    ) -> Result<(), ProblemError> {
        let n = self.evaluator.dof();
        let stack = self.stack(k);
        let m = stack.dim();
        if r.len() < m + n || rx.nrows() < m + n || rx.ncols() != 2 * n || x.len() != 2 * n {
            return Err(ProblemError::new(format!(
                "stage {k}: buffers of {} rows x {} columns for {} residuals of a {}-joint state",
                rx.nrows(),
                rx.ncols(),
                m + n,
                n
            )));
        }
        self.evaluations += 1;
        self.evaluator.evaluate(&x.as_slice()[..n], &mut self.state).map_err(ProblemError::from_source)?;
        stack
            .evaluate(&self.state, &mut r.as_mut_slice()[..m], rx.view_mut((0, 0), (m, n)))
            .map_err(ProblemError::from_source)?;
        let w = if k >= self.horizon { self.terminal_velocity_weight } else { self.velocity_weight };
        rx.view_mut((0, n), (m + n, n)).fill(0.0);
        rx.view_mut((m, 0), (n, n)).fill(0.0);
        for i in 0..n {
            r[m + i] = w * x[n + i];
            rx[(m + i, n + i)] = w;
        }
        Ok(())
    }
}
