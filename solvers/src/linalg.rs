//! Small dense kernels that write into preallocated buffers: the solvers' iterations allocate
//! nothing (nalgebra's dynamic products may allocate packing buffers, these loops never do).

use nalgebra::{DMatrix, DVector};

/// Runs `$body` with the size `$n` as the constant `$N` when it is one of the small sizes of a
/// robot's matrices (1 to 16: an arm's joints, two 6-D welds), and returns its value: the same
/// code, its loops' bounds known, unrolled and without bounds checks by the compiler (the results
/// bit for bit the general size's).
macro_rules! small_sizes {
    ($n:expr, $N:ident => $body:expr) => {
        small_sizes!(@arms $n, $N => $body; 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16)
    };
    (@arms $n:expr, $N:ident => $body:expr; $($k:literal)*) => {
        match $n {
            $($k => {
                const $N: usize = $k;
                return $body;
            })*
            _ => {}
        }
    };
}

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

/// `Σ a_i b_i` for the factorisation's long dot products: [`dot`]'s four accumulators (one chain
/// of dependent additions would bound a long chain's factorisation by the adder's latency), and
/// the plain sum for short ones, where the set-up of four costs more than it saves.
#[inline]
fn dot_of_any_length(a: &[f64], b: &[f64]) -> f64 {
    if a.len() < 8 {
        return a.iter().zip(b).map(|(x, y)| x * y).sum();
    }
    dot(a, b)
}

/// Pivots factored together: each column of the trailing matrix then streams from memory once
/// per block rather than once per pivot (a 5000-joint chain's mass matrix is 200 MB).
const CHOLESKY_BLOCK: usize = 32;

/// A Cholesky pivot at or below its threshold, or not finite: the matrix is not positive definite
/// to the precision asked for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NotPositiveDefinite {
    /// The row and column of the pivot.
    pub index: usize,
    /// Its value before the square root.
    pub pivot: f64,
}

/// The one Cholesky factorisation of the workspace, in place: `M = Uᵀ U` from the upper triangle
/// of the symmetric `m`, which becomes `U` (the strict lower triangle is left as it was). A pivot
/// that is NaN, infinite or `≤ threshold` stops it. Every inner loop runs down a column
/// (contiguous in nalgebra's column-major storage), blocked so that long chains stream their
/// matrix a few times rather than once per pivot.
pub fn cholesky_upper(m: &mut DMatrix<f64>, threshold: f64) -> Result<(), NotPositiveDefinite> {
    let n = m.nrows();
    small_sizes!(n, N => factor_blocks(m.as_mut_slice(), N, threshold));
    factor_blocks(m.as_mut_slice(), n, threshold)
}

/// [`cholesky_upper`] of the `n x n` column-major `m`.
#[inline(always)]
fn factor_blocks(m: &mut [f64], n: usize, threshold: f64) -> Result<(), NotPositiveDefinite> {
    // U_ki = (M_ki - Σ_{p<k} U_pk U_pi) / U_kk for k < i, U_ii = sqrt(M_ii - Σ_{p<i} U_pi²): the
    // same dot products in any order of (block, column, pivot) that has U_pk before U_ki.
    for k0 in (0..n).step_by(CHOLESKY_BLOCK) {
        let k1 = (k0 + CHOLESKY_BLOCK).min(n);
        for i in k0..n {
            let (done, rest) = m.split_at_mut(i * n);
            let column_i = &mut rest[..n];
            for (k, column_k) in (k0..k1.min(i)).zip(done.chunks_exact(n).skip(k0)) {
                // The reciprocal does not wait on column i's dot products: its division overlaps
                // them, and the chain of entries waits only on a multiplication.
                let reciprocal = 1.0 / column_k[k];
                column_i[k] = (column_i[k] - dot_of_any_length(&column_k[..k], &column_i[..k])) * reciprocal;
            }
            if i < k1 {
                let pivot = column_i[i] - dot_of_any_length(&column_i[..i], &column_i[..i]);
                if pivot.is_nan() || pivot <= threshold || pivot == f64::INFINITY {
                    return Err(NotPositiveDefinite { index: i, pivot });
                }
                column_i[i] = pivot.sqrt();
            }
        }
    }
    Ok(())
}

/// Solves `Uᵀ U x = b` in place (`b` becomes `x`) with the factor of [`cholesky_upper`].
pub fn cholesky_upper_solve(u: &DMatrix<f64>, b: &mut [f64]) {
    let n = u.nrows();
    small_sizes!(n, N => solve(u.as_slice(), N, b));
    solve(u.as_slice(), n, b)
}

/// [`cholesky_upper_solve`] with the `n x n` factor `u`.
#[inline(always)]
fn solve(u: &[f64], n: usize, b: &mut [f64]) {
    // Uᵀ y = b: y_i = (b_i - Σ_{p<i} U_pi y_p) / U_ii, column i of U.
    for i in 0..n {
        let mut s = b[i];
        for (upi, bp) in u[i * n..i * n + i].iter().zip(&b[..i]) {
            s -= upi * bp;
        }
        b[i] = s / u[i * n + i];
    }
    // U x = y: x_i = (y_i - Σ_{p>i} U_ip x_p) / U_ii, in the order of backward_substitute_many
    // (so that one and many right-hand sides agree bit for bit).
    for i in (0..n).rev() {
        let mut s = b[i];
        for p in i + 1..n {
            s -= u[p * n + i] * b[p];
        }
        b[i] = s / u[i * n + i];
    }
}

/// [`cholesky_upper_solve`] for every column of `b` (n x k) at once: each column's result is
/// the single solve's bit for bit (the same operations in the same order), the columns
/// interleaved so that their divisions overlap instead of waiting on each other.
pub fn cholesky_upper_solve_columns(u: &DMatrix<f64>, b: &mut DMatrix<f64>) {
    let (n, k) = (u.nrows(), b.ncols());
    debug_assert_eq!(b.nrows(), n);
    small_sizes!(n, N => solve_columns(u.as_slice(), N, k, b.as_mut_slice()));
    solve_columns(u.as_slice(), n, k, b.as_mut_slice())
}

/// [`cholesky_upper_solve_columns`] with the `n x n` factor `u` and `k` columns in `b`.
#[inline(always)]
fn solve_columns(u: &[f64], n: usize, k: usize, b: &mut [f64]) {
    let (u, b) = (&u[..n * n], &mut b[..n * k]);
    for i in 0..n {
        let column = &u[i * n..i * n + i];
        for x in b.chunks_exact_mut(n) {
            let mut s = x[i];
            for (upi, bp) in column.iter().zip(&x[..i]) {
                s -= upi * bp;
            }
            x[i] = s / u[i * n + i];
        }
    }
    for i in (0..n).rev() {
        for x in b.chunks_exact_mut(n) {
            let mut s = x[i];
            for p in i + 1..n {
                s -= u[p * n + i] * x[p];
            }
            x[i] = s / u[i * n + i];
        }
    }
}

/// [`cholesky_upper`] with a zero threshold: false if `A` is not (numerically) positive definite
/// or not finite. The factor is `U = Lᵀ` in the upper triangle.
pub fn cholesky_in_place(a: &mut DMatrix<f64>) -> bool {
    cholesky_upper(a, 0.0).is_ok()
}

/// Solves `Uᵀ U x = b` in place with the factor of [`cholesky_in_place`].
pub fn cholesky_solve(u: &DMatrix<f64>, b: &mut DVector<f64>) {
    cholesky_upper_solve(u, b.as_mut_slice());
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

/// `X ← U⁻ᵀ X` (`L⁻¹ X` with `L = Uᵀ`) for `width` right-hand sides stored row-major in `x` (row i
/// holds the i-th entry of every system), with the factor of [`cholesky_in_place`]. The innermost
/// loop runs across the independent systems, so it has no chain of dependent additions.
pub fn forward_substitute_many(u: &DMatrix<f64>, x: &mut [f64], width: usize) {
    for i in 0..u.nrows() {
        for p in 0..i {
            subtract_row(x, width, i, p, u[(p, i)]);
        }
        divide_row(x, width, i, u[(i, i)]);
    }
}

/// `X ← U⁻¹ X` (`L⁻ᵀ X`), as [`forward_substitute_many`].
pub fn backward_substitute_many(u: &DMatrix<f64>, x: &mut [f64], width: usize) {
    let n = u.nrows();
    for i in (0..n).rev() {
        for p in i + 1..n {
            subtract_row(x, width, i, p, u[(i, p)]);
        }
        divide_row(x, width, i, u[(i, i)]);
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

    /// The small sizes' unrolled code (1 to 16) computes what the general code does, bit for bit:
    /// the factor, one solve and a solve of several columns.
    #[test]
    fn small_sizes_are_the_general_code() {
        for n in 1..=18 {
            let j = DMatrix::from_fn(n + 2, n, |i, k| ((i * 5 + k * 11) as f64 * 0.29).cos() + (i == k) as u8 as f64);
            let mut a = DMatrix::zeros(n, n);
            normal_matrix(&j, &mut a);
            let mut general = a.clone();
            factor_blocks(general.as_mut_slice(), std::hint::black_box(n), 0.0).unwrap();
            cholesky_upper(&mut a, 0.0).unwrap();
            let bits = |m: &[f64]| m.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(a.as_slice()), bits(general.as_slice()), "factor, n = {n}");
            let b: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin()).collect();
            let (mut x, mut y) = (b.clone(), b.clone());
            cholesky_upper_solve(&a, &mut x);
            solve(a.as_slice(), std::hint::black_box(n), &mut y);
            assert_eq!(bits(&x), bits(&y), "solve, n = {n}");
            let columns = DMatrix::from_fn(n, 4, |i, c| ((i + 3 * c) as f64).cos());
            let mut many = columns.clone();
            let mut reference = columns.clone();
            cholesky_upper_solve_columns(&a, &mut many);
            solve_columns(a.as_slice(), std::hint::black_box(n), 4, reference.as_mut_slice());
            assert_eq!(bits(many.as_slice()), bits(reference.as_slice()), "columns, n = {n}");
        }
    }
}
