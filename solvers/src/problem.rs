//! What a solver sees of a problem: vectors and matrices, nothing else.

use nalgebra::{DMatrix, DVector};
use std::error::Error;
use std::fmt;
use std::sync::Arc;

/// A problem could not be evaluated at a point: why, and the typed error behind it when there
/// is one, so that a caller can still match it after a solve
/// (`status.error().downcast_ref::<TaskError>()`).
#[derive(Clone, Debug)]
pub struct ProblemError {
    message: String,
    source: Option<Arc<dyn Error + Send + Sync>>,
}

impl ProblemError {
    /// An error with a message only.
    pub fn new(message: impl Into<String>) -> Self {
        ProblemError { message: message.into(), source: None }
    }

    /// An error that keeps `source`, typed, with its message.
    pub fn from_source<E: Error + Send + Sync + 'static>(source: E) -> Self {
        ProblemError { message: source.to_string(), source: Some(Arc::new(source)) }
    }

    /// The message.
    pub fn message(&self) -> &str {
        &self.message
    }

    /// The source error as a `T`, if it is one.
    pub fn downcast_ref<T: Error + 'static>(&self) -> Option<&T> {
        self.source.as_deref().and_then(|e| (e as &(dyn Error + 'static)).downcast_ref::<T>())
    }
}

/// Equal messages (a source error need not be comparable).
impl PartialEq for ProblemError {
    fn eq(&self, other: &Self) -> bool {
        self.message == other.message
    }
}

impl fmt::Display for ProblemError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl Error for ProblemError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        self.source.as_deref().map(|e| e as &(dyn Error + 'static))
    }
}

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
