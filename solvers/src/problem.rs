//! What a solver sees of a problem: vectors and matrices, nothing else.

use nalgebra::{DMatrix, DVector};
use std::fmt;

/// A problem could not be evaluated at a point (it says why).
#[derive(Clone, Debug, PartialEq)]
pub struct ProblemError(pub String);

impl fmt::Display for ProblemError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ProblemError {}

/// A nonlinear least-squares problem: minimise `½ |r(x)|²`.
pub trait LeastSquares {
    /// `(dim x, dim r)`.
    fn dimensions(&self) -> (usize, usize);
    /// Writes `r(x)` and `J = ∂r/∂x` (every entry).
    fn evaluate(&mut self, x: &[f64], r: &mut DVector<f64>, jacobian: &mut DMatrix<f64>) -> Result<(), ProblemError>;
}

/// An equality-constrained least-squares problem: minimise `½ |f(x)|²` subject to `c(x) = 0`.
pub trait Constrained {
    /// `(dim x, dim f, dim c)`.
    fn dimensions(&self) -> (usize, usize, usize);
    /// Writes `f`, `∂f/∂x`, `c`, `∂c/∂x`.
    fn evaluate(
        &mut self,
        x: &[f64],
        f: &mut DVector<f64>,
        f_jacobian: &mut DMatrix<f64>,
        c: &mut DVector<f64>,
        c_jacobian: &mut DMatrix<f64>,
    ) -> Result<(), ProblemError>;
}

/// A closure pair as a least-squares problem (for tests and small uses).
pub struct FnLeastSquares<F> {
    /// `(dim x, dim r)`.
    pub dimensions: (usize, usize),
    /// `(x, r, J)`.
    pub evaluate: F,
}

impl<F> LeastSquares for FnLeastSquares<F>
where
    F: FnMut(&[f64], &mut DVector<f64>, &mut DMatrix<f64>) -> Result<(), ProblemError>,
{
    fn dimensions(&self) -> (usize, usize) {
        self.dimensions
    }
    fn evaluate(&mut self, x: &[f64], r: &mut DVector<f64>, jacobian: &mut DMatrix<f64>) -> Result<(), ProblemError> {
        (self.evaluate)(x, r, jacobian)
    }
}
