//! Task stacks as solver problems: one kinematics pass per evaluation feeds the objective and
//! the constraint stacks alike.

use super::{CdtsView, Evaluator, F64Evaluator, Residual, TaskStack};
use cdts_solvers::{Constrained, LeastSquares, ProblemError};
use nalgebra::{DMatrix, DVector};

/// `min ½|objective(q)|²` (optionally subject to `constraint(q) = 0`) over the joints of an
/// [`Evaluator`].
pub struct TaskProblem<'a, E: Evaluator> {
    evaluator: &'a E,
    objective: &'a TaskStack<E::State>,
    constraint: Option<&'a TaskStack<E::State>>,
    state: E::State,
    /// Number of evaluations (kinematics passes) so far.
    pub evaluations: usize,
}

impl<'a, E: F64Evaluator> TaskProblem<'a, E> {
    /// An unconstrained problem.
    pub fn new(evaluator: &'a E, objective: &'a TaskStack<E::State>) -> Self {
        TaskProblem { evaluator, objective, constraint: None, state: evaluator.new_state(), evaluations: 0 }
    }

    /// A constrained problem.
    pub fn constrained(
        evaluator: &'a E,
        objective: &'a TaskStack<E::State>,
        constraint: &'a TaskStack<E::State>,
    ) -> Self {
        TaskProblem { evaluator, objective, constraint: Some(constraint), state: evaluator.new_state(), evaluations: 0 }
    }

    /// The state of the last evaluation.
    pub fn state(&self) -> &E::State {
        &self.state
    }

    fn kinematics(&mut self, q: &[f64]) -> Result<(), ProblemError> {
        self.evaluations += 1;
        self.evaluator.evaluate(q, &mut self.state).map_err(ProblemError::from_source)
    }
}

fn stack_into<S: CdtsView<Algebra: cdts_algebra::RigidMotion<Scalar = f64>>>(
    stack: &TaskStack<S>,
    state: &S,
    r: &mut DVector<f64>,
    j: &mut DMatrix<f64>,
) -> Result<(), ProblemError> {
    let m = stack.dim();
    stack.evaluate(state, &mut r.as_mut_slice()[..m], j.rows_mut(0, m)).map_err(ProblemError::from_source)
}

impl<E: F64Evaluator> LeastSquares for TaskProblem<'_, E> {
    fn dimensions(&self) -> (usize, usize) {
        (self.evaluator.dof(), self.objective.dim())
    }
    fn evaluate(&mut self, q: &[f64], r: &mut DVector<f64>, j: &mut DMatrix<f64>) -> Result<(), ProblemError> {
        self.kinematics(q)?;
        stack_into(self.objective, &self.state, r, j)
    }
}

impl<E: F64Evaluator> Constrained for TaskProblem<'_, E> {
    fn dimensions(&self) -> (usize, usize, usize) {
        (self.evaluator.dof(), self.objective.dim(), self.constraint.map_or(0, |c| c.dim()))
    }
    fn evaluate(
        &mut self,
        q: &[f64],
        f: &mut DVector<f64>,
        f_jacobian: &mut DMatrix<f64>,
        c: &mut DVector<f64>,
        c_jacobian: &mut DMatrix<f64>,
    ) -> Result<(), ProblemError> {
        self.kinematics(q)?;
        stack_into(self.objective, &self.state, f, f_jacobian)?;
        match self.constraint {
            Some(constraint) => stack_into(constraint, &self.state, c, c_jacobian),
            None => Ok(()),
        }
    }
}
