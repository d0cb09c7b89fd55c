//! # cdts-solvers: solvers on plain vectors and matrices
//!
//! No algebra, no robot: problems are [`LeastSquares`] or [`Constrained`] traits that write
//! residuals and Jacobians into `nalgebra` buffers.
//!
//! - [`least_squares`]: Gauss-Newton with line search, Levenberg-Marquardt, bounds, warm starts,
//!   a null-space pull toward a reference; exit [`Status`] with iteration counts and norms.
//! - [`constrained`]: equality-constrained least squares by the augmented Lagrangian.
//! - [`sqp`]: equality-constrained least squares by Gauss-Newton SQP on the KKT system.
//! - [`ilqr`]: iterative LQR (Gauss-Newton DDP) with box controls and warm starts; the double
//!   integrator; [`mpc`]: receding-horizon control over it.
//! - [`linalg`]: the allocation-free dense kernels the iterations use.
//!
//! ```
//! use cdts_solvers::{least_squares, FnLeastSquares, Options, Status};
//! // Rosenbrock as least squares: r = [10 (y - x²), 1 - x].
//! let mut p = FnLeastSquares { dimensions: (2, 2), evaluate: |x: &[f64], r: &mut nalgebra::DVector<f64>, j: &mut nalgebra::DMatrix<f64>| {
//!     r[0] = 10.0 * (x[1] - x[0] * x[0]);
//!     r[1] = 1.0 - x[0];
//!     j[(0, 0)] = -20.0 * x[0]; j[(0, 1)] = 10.0;
//!     j[(1, 0)] = -1.0; j[(1, 1)] = 0.0;
//!     Ok(())
//! }};
//! let report = least_squares::solve(&mut p, &[-1.2, 1.0], &Options::default());
//! assert_eq!(report.status, Status::Converged);
//! assert!((report.x[0] - 1.0).abs() < 1e-10 && (report.x[1] - 1.0).abs() < 1e-10);
//! ```

pub mod constrained;
pub mod ilqr;
pub mod least_squares;
pub mod linalg;
pub mod mpc;
pub mod problem;
pub mod qp;
pub mod sqp;

pub use constrained::{solve_constrained, ConstrainedOptions, ConstrainedReport};
pub use ilqr::{DoubleIntegrator, Dynamics, Ilqr, IlqrOptions, IlqrReport, StageResiduals};
pub use least_squares::{Iteration, Method, NullSpacePull, Options, Report, Status, Workspace};
pub use mpc::Mpc;
pub use problem::{Constrained, FnLeastSquares, LeastSquares, ProblemError};
pub use qp::{QpProblem, QpReport, QpSolver, QpStatus};
pub use sqp::{solve_sqp, SqpOptions, SqpReport};
