//! The pieces of an exp/log that every motor algebra with a rotor part shares, in that part's own
//! coefficients: the logarithm of the rotor part `s + r` (a unit quaternion in disguise: CGA's and
//! PGA's `1, e12, e13, e23`, DQ's `1, i, j, k`), and the translation part of the product `M R̃` by
//! the reverse of the rotor part, with its Jacobian (the decoupled logs' translator).

use crate::scalar::Scalar;
use crate::series::atan_terms;
use nalgebra::{Matrix3, SMatrix, Vector3};

/// `log(s + r) = p r` with `p = atan2(|r|, s)/|r|` ([`atan_terms`]: `atan2` and series, exact for
/// small angles), and what its Jacobian and the callers' own formulas reuse.
#[derive(Clone, Copy, Debug)]
pub struct RotorLog<T: Scalar> {
    /// The scalar coefficient `s`.
    pub s: T,
    /// The bivector (or vector) coefficients `r`.
    pub r: Vector3<T>,
    /// `p = atan2(|r|, s)/|r|`.
    pub p: T,
    /// `q = (∂p/∂|r|)/|r|`.
    pub q: T,
    /// `s² + |r|²` (1 on unit rotors).
    pub norm2: T,
    /// `atan2(|r|, s)`: half the rotation angle.
    pub half_angle: T,
}

impl<T: Scalar> RotorLog<T> {
    /// The log of the rotor part `s + r`.
    #[inline]
    pub fn of(s: T, r: Vector3<T>) -> Self {
        let n = crate::scalar::norm(&r);
        let (p, q) = atan_terms(s, n);
        RotorLog { s, r, p, q, norm2: s * s + n * n, half_angle: p * n }
    }

    /// `p r`.
    #[inline]
    pub fn value(&self) -> Vector3<T> {
        self.r * self.p
    }

    /// `∂(p r)/∂(s, r)` (3 x 4): `[-r/(s² + |r|²), p I + q r rᵀ]`.
    pub fn jacobian(&self) -> SMatrix<T, 3, 4> {
        let mut j = SMatrix::<T, 3, 4>::zeros();
        j.fixed_view_mut::<3, 1>(0, 0).copy_from(&(-self.r / self.norm2));
        j.fixed_view_mut::<3, 3>(0, 1)
            .copy_from(&(Matrix3::identity() * self.p + self.r * self.r.transpose() * self.q));
        j
    }

    /// `u ∂u/∂s` and `u ∂u/∂r` for the half angle `u`: smooth where `∂u/∂r` alone is not
    /// (a caller's function of `u` with derivative `u F(u)` contributes `F` times these).
    pub fn half_angle_rates(&self) -> (T, Vector3<T>) {
        (-self.p * self.r.norm_squared() / self.norm2, self.r * (self.p * self.s / self.norm2))
    }
}

/// The reverse `s - r` of the rotor part alone, `[s, -r]`.
#[inline]
pub fn rotor_part_reverse<T: Scalar>(c: &[T; 8]) -> [T; 4] {
    [c[0], -c[1], -c[2], -c[3]]
}

/// The translation part of `M R̃` by a kernel `part(M, R̃)` that computes only those three
/// coefficients (the decoupled logs' translator), and its 3 x 8 Jacobian with respect to `M`:
/// `∂⟨M R̃⟩/∂M_j = ⟨E_j R̃⟩ + ⟨M Ẽ_j⟩` for the rotor part's coefficients (`j < 4`), `⟨E_j R̃⟩` for the
/// others.
pub fn translation_times_rotor_reverse<T: Scalar>(
    c: &[T; 8],
    part: impl Fn(&[T; 8], &[T; 4]) -> [T; 3],
) -> ([T; 3], SMatrix<T, 3, 8>) {
    let rev = rotor_part_reverse(c);
    let mut jac = SMatrix::<T, 3, 8>::zeros();
    for j in 0..8 {
        let mut e = [T::zero(); 8];
        e[j] = T::one();
        let mut column = part(&e, &rev);
        if j < 4 {
            let other = part(c, &rotor_part_reverse(&e));
            column.iter_mut().zip(other).for_each(|(a, b)| *a += b);
        }
        jac.fixed_view_mut::<3, 1>(0, j).copy_from_slice(&column);
    }
    (part(c, &rev), jac)
}
