//! Central finite differences, the final judge of every derivative in the test suites.

use nalgebra::{DMatrix, DVector};

/// The central-difference Jacobian of `f` at `x` with step `h`: column j is
/// `(f(x + h e_j) - f(x - h e_j)) / 2h`.
pub fn central_jacobian(f: impl Fn(&DVector<f64>) -> DVector<f64>, x: &DVector<f64>, h: f64) -> DMatrix<f64> {
    let m = f(x).len();
    let mut jac = DMatrix::zeros(m, x.len());
    let mut xp = x.clone();
    for j in 0..x.len() {
        let xj = x[j];
        xp[j] = xj + h;
        let fp = f(&xp);
        xp[j] = xj - h;
        let fm = f(&xp);
        xp[j] = xj;
        jac.set_column(j, &((fp - fm) / (2.0 * h)));
    }
    jac
}

/// `max |a - b| / max(1, max |b|)`: the relative error used by the Jacobian tests.
pub fn relative_error(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).amax() / b.amax().max(1.0)
}
