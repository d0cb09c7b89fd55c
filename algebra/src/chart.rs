//! Signed, scaled permutations: how an algebra's coefficients map onto the canonical chart.

use crate::scalar::{lit, Scalar};
use nalgebra::{SMatrix, SVector};

/// A linear map `canonical[i] = factor[i] * own[index[i]]` between an algebra's own
/// coefficients and the canonical ones. Every motor algebra in use (dual quaternions, CGA and
/// PGA motors) differs from the others by such a map, so applying it costs a handful of moves
/// and sign flips, not a matrix product.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Chart<const N: usize> {
    /// `index[i]`: which own coefficient lands in canonical slot `i`.
    pub index: [usize; N],
    /// `factor[i]`: its scale (±1 for coefficients, ±½ or ±2 for generators).
    pub factor: [f64; N],
}

/// `factor · x`: a sign change for the ±1 factors of motor charts (no arithmetic, as the
/// compiler makes of a multiplication by a constant ±1), a multiplication otherwise.
#[inline(always)]
pub fn scale<T: Scalar>(factor: f64, x: T) -> T {
    if factor == 1.0 {
        x
    } else if factor == -1.0 {
        -x
    } else {
        x * lit::<T>(factor)
    }
}

impl<const N: usize> Chart<N> {
    /// The identity chart (the algebra *is* canonical).
    pub const fn identity() -> Self {
        let mut index = [0; N];
        let mut i = 0;
        while i < N {
            index[i] = i;
            i += 1;
        }
        Chart { index, factor: [1.0; N] }
    }

    /// Own coefficients to canonical ones.
    #[inline(always)]
    pub fn to_canonical<T: Scalar>(&self, own: &SVector<T, N>) -> SVector<T, N> {
        crate::own::count_conversion();
        SVector::from_fn(|i, _| own[self.index[i]] * lit::<T>(self.factor[i]))
    }

    /// Canonical coefficients to own ones.
    #[inline(always)]
    pub fn from_canonical<T: Scalar>(&self, canonical: &SVector<T, N>) -> SVector<T, N> {
        crate::own::count_conversion();
        // Factors are powers of two (±1, ±½, ±2), so the reciprocal is exact.
        let mut own = SVector::<T, N>::zeros();
        for i in 0..N {
            own[self.index[i]] = canonical[i] * lit::<T>(1.0 / self.factor[i]);
        }
        own
    }

    /// Own coefficients to canonical ones with the ±1 factors as sign changes
    /// ([`scale`]): how a rate (a Jacobian column) crosses the chart in the kinematics passes.
    #[inline(always)]
    pub fn rate_to_canonical<T: Scalar>(&self, own: &SVector<T, N>) -> SVector<T, N> {
        let mut canonical = SVector::<T, N>::zeros();
        for i in 0..N {
            canonical[i] = scale(self.factor[i], own[self.index[i]]);
        }
        canonical
    }

    /// Canonical coefficients to own ones with the ±1 factors as sign changes ([`scale`]).
    #[inline(always)]
    pub fn rate_from_canonical<T: Scalar>(&self, canonical: &SVector<T, N>) -> SVector<T, N> {
        let mut own = SVector::<T, N>::zeros();
        for i in 0..N {
            own[self.index[i]] = scale(1.0 / self.factor[i], canonical[i]);
        }
        own
    }

    /// The map as a matrix `C` with `canonical = C own`.
    pub fn matrix<T: Scalar>(&self) -> SMatrix<T, N, N> {
        let mut m = SMatrix::<T, N, N>::zeros();
        for i in 0..N {
            m[(i, self.index[i])] = lit(self.factor[i]);
        }
        m
    }

    /// Whether `index` is a permutation and no factor is zero or non-finite (a valid chart).
    pub fn is_valid(&self) -> bool {
        let mut seen = [false; N];
        for i in 0..N {
            if self.index[i] >= N || seen[self.index[i]] || !self.factor[i].is_finite() || self.factor[i] == 0.0 {
                return false;
            }
            seen[self.index[i]] = true;
        }
        true
    }
}

/// Re-expresses a Jacobian `∂canonical_out/∂canonical_in` (R x C) in own coordinates
/// `∂own_out/∂own_in`, given the charts (own → canonical) of the output and of the input:
/// `own[(out.index[i], input.index[j])] = canonical[(i, j)] · input.factor[j] / out.factor[i]`.
#[inline]
pub fn jacobian_to_own<T: Scalar, const R: usize, const C: usize>(
    canonical: &SMatrix<T, R, C>,
    out: &Chart<R>,
    input: &Chart<C>,
) -> SMatrix<T, R, C> {
    crate::own::count_conversion();
    let mut own = SMatrix::<T, R, C>::zeros();
    for i in 0..R {
        let row_scale = lit::<T>(1.0 / out.factor[i]);
        for j in 0..C {
            own[(out.index[i], input.index[j])] = canonical[(i, j)] * row_scale * lit::<T>(input.factor[j]);
        }
    }
    own
}
