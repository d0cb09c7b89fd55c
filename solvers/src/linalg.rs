//! Small dense kernels that write into preallocated buffers: the solvers' iterations allocate
//! nothing (nalgebra's dynamic products may allocate packing buffers, these loops never do).

use nalgebra::{DMatrix, DVector};

/// `out = Jᵀ J` (n x n) for `J` (m x n).
pub fn normal_matrix(j: &DMatrix<f64>, out: &mut DMatrix<f64>) {
    let n = j.ncols();
    for a in 0..n {
        let ca = j.column(a);
        for b in a..n {
            let v = ca.dot(&j.column(b));
            out[(a, b)] = v;
            out[(b, a)] = v;
        }
    }
}

/// `out = Jᵀ r`.
pub fn gradient(j: &DMatrix<f64>, r: &DVector<f64>, out: &mut DVector<f64>) {
    for a in 0..j.ncols() {
        out[a] = j.column(a).dot(r);
    }
}

/// `out = A x` for a square `A`.
pub fn mat_vec(a: &DMatrix<f64>, x: &DVector<f64>, out: &mut DVector<f64>) {
    out.fill(0.0);
    for k in 0..a.ncols() {
        let xk = x[k];
        for i in 0..a.nrows() {
            out[i] += a[(i, k)] * xk;
        }
    }
}

/// In-place Cholesky factorisation `A = L Lᵀ` (lower triangle of `a` becomes `L`); false if `A` is
/// not (numerically) positive definite or not finite.
pub fn cholesky_in_place(a: &mut DMatrix<f64>) -> bool {
    let n = a.nrows();
    for k in 0..n {
        let mut d = a[(k, k)];
        for p in 0..k {
            d -= a[(k, p)] * a[(k, p)];
        }
        if !(d.is_finite() && d > 0.0) {
            return false;
        }
        let d = d.sqrt();
        a[(k, k)] = d;
        for i in k + 1..n {
            let mut s = a[(i, k)];
            for p in 0..k {
                s -= a[(i, p)] * a[(k, p)];
            }
            a[(i, k)] = s / d;
        }
    }
    true
}

/// Solves `L Lᵀ x = b` in place (`b` becomes `x`) with the factor of [`cholesky_in_place`].
pub fn cholesky_solve(l: &DMatrix<f64>, b: &mut DVector<f64>) {
    let n = l.nrows();
    for i in 0..n {
        let mut s = b[i];
        for p in 0..i {
            s -= l[(i, p)] * b[p];
        }
        b[i] = s / l[(i, i)];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for p in i + 1..n {
            s -= l[(p, i)] * b[p];
        }
        b[i] = s / l[(i, i)];
    }
}
