//! Small dense kernels that write into preallocated buffers: the solvers' iterations allocate
//! nothing (nalgebra's dynamic products may allocate packing buffers, these loops never do).

use nalgebra::{DMatrix, DVector};

/// `aᵀ b` with four partial sums: the additions of one long chain wait on each other, four
/// independent chains keep the adder busy (and map onto packed instructions).
#[inline]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for k in 0..4 {
            acc[k] += x[k] * y[k];
        }
    }
    let tail: f64 = ra.iter().zip(rb).map(|(x, y)| x * y).sum();
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// Column j of a column-major matrix, rows `rows`.
#[inline(always)]
pub fn column(m: &DMatrix<f64>, j: usize, rows: core::ops::Range<usize>) -> &[f64] {
    let n = m.nrows();
    &m.as_slice()[j * n + rows.start..j * n + rows.end]
}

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

/// Row i of a row-major block `x` (rows of `width`) minus `coefficient` times row p.
#[inline(always)]
fn subtract_row(x: &mut [f64], width: usize, i: usize, p: usize, coefficient: f64) {
    let (xi, xp) = if p < i {
        let (head, tail) = x.split_at_mut(i * width);
        (&mut tail[..width], &head[p * width..(p + 1) * width])
    } else {
        let (head, tail) = x.split_at_mut(p * width);
        (&mut head[i * width..(i + 1) * width], &tail[..width])
    };
    for (a, b) in xi.iter_mut().zip(xp.iter()) {
        *a -= coefficient * b;
    }
}

fn divide_row(x: &mut [f64], width: usize, i: usize, d: f64) {
    x[i * width..(i + 1) * width].iter_mut().for_each(|v| *v /= d);
}

/// `X ← L⁻¹ X` for `width` right-hand sides stored row-major in `x` (row i holds the i-th entry
/// of every system), with the factor of [`cholesky_in_place`]. The innermost loop runs across
/// the independent systems, so it has no chain of dependent additions; every entry goes through
/// the same operations in the same order as in [`cholesky_solve`].
pub fn forward_substitute_many(l: &DMatrix<f64>, x: &mut [f64], width: usize) {
    for i in 0..l.nrows() {
        for p in 0..i {
            subtract_row(x, width, i, p, l[(i, p)]);
        }
        divide_row(x, width, i, l[(i, i)]);
    }
}

/// `X ← L⁻ᵀ X`, as [`forward_substitute_many`].
pub fn backward_substitute_many(l: &DMatrix<f64>, x: &mut [f64], width: usize) {
    let n = l.nrows();
    for i in (0..n).rev() {
        for p in i + 1..n {
            subtract_row(x, width, i, p, l[(p, i)]);
        }
        divide_row(x, width, i, l[(i, i)]);
    }
}

/// [`cholesky_solve`] for `width` right-hand sides at once (layout of [`forward_substitute_many`]),
/// bit for bit.
pub fn cholesky_solve_many(l: &DMatrix<f64>, x: &mut [f64], width: usize) {
    forward_substitute_many(l, x, width);
    backward_substitute_many(l, x, width);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cholesky_solves_like_nalgebra() {
        for n in [1, 2, 3, 5, 8, 14] {
            let j = DMatrix::from_fn(n + 3, n, |i, k| {
                ((i * 7 + k * 3) as f64 * 0.37).sin() + if i == k { 1.5 } else { 0.0 }
            });
            let mut a = DMatrix::zeros(n, n);
            normal_matrix(&j, &mut a);
            assert!((&a - j.transpose() * &j).amax() < 1e-14);
            let b = DVector::from_fn(n, |i, _| (i as f64 * 1.3).cos());
            let exact = a.clone().cholesky().unwrap().solve(&b);
            let mut x = b.clone();
            cholesky_in_place(&mut a);
            cholesky_solve(&a, &mut x);
            assert!((&x - &exact).amax() < 1e-12 * (1.0 + exact.amax()), "n = {n}: {x} vs {exact}");
            assert!((dot(&[1.0, 2.0, 3.0, 4.0, 5.0], &[1.0, 1.0, 1.0, 1.0, 2.0]) - 20.0).abs() == 0.0);
            // Three right-hand sides at once: bit for bit the single solves.
            let rhs: Vec<DVector<f64>> =
                (0..3).map(|c| DVector::from_fn(n, |i, _| ((i + 5 * c) as f64).sin())).collect();
            let mut many: Vec<f64> = (0..n * 3).map(|k| rhs[k % 3][k / 3]).collect();
            cholesky_solve_many(&a, &mut many, 3);
            for (c, b) in rhs.iter().enumerate() {
                let mut single = b.clone();
                cholesky_solve(&a, &mut single);
                assert!((0..n).all(|i| single[i].to_bits() == many[i * 3 + c].to_bits()), "n = {n}, system {c}");
            }
        }
    }
}
