//! Dual numbers `a + ε b` (`ε² = 0`) as a scalar of every algebra: evaluating any generic
//! computation at `q + ε q̇` gives its value and its time derivative along `q̇` at once, exact to
//! rounding (forward-mode differentiation). The kinematics, the CDTS and the tasks take their
//! Jacobians' time derivatives `J̇ = Σ_k q̇_k ∂J/∂q_k` this way, in each algebra's own operations.
//!
//! ```
//! use cdts_algebra::dual::{along, Dual};
//! use nalgebra::ComplexField;
//! // d/dt sin(q(t)) = cos(q) q̇.
//! let x = along(0.3, 2.0).sin();
//! assert!((x.re - 0.3_f64.sin()).abs() < 1e-16 && (x.eps - 2.0 * 0.3_f64.cos()).abs() < 1e-16);
//! # let _: Dual = x;
//! ```

/// A dual number over `f64` (num-dual's `Dual64`): `re` the value, `eps` the derivative.
pub type Dual = num_dual::Dual64;

/// The dual number `value + ε rate`.
#[inline(always)]
pub fn along(value: f64, rate: f64) -> Dual {
    Dual::new(value, rate)
}

/// The configuration moving at `velocity`: `q + ε q̇`, one entry per joint, into `out`.
pub fn along_into(q: &[f64], velocity: &[f64], out: &mut [Dual]) {
    for ((o, &x), &v) in out.iter_mut().zip(q).zip(velocity) {
        *o = along(x, v);
    }
}

impl crate::Scalar for Dual {
    /// The vectorised `f64` kernel on the values, the chain rule on the rates.
    #[inline(always)]
    fn sin_cos_lanes<const N: usize>(x: &[Dual; N]) -> ([Dual; N], [Dual; N]) {
        let (sin, cos) = crate::trig::sin_cos_lanes(&x.map(|v| v.re));
        let s = core::array::from_fn(|k| Dual::new(sin[k], cos[k] * x[k].eps));
        let c = core::array::from_fn(|k| Dual::new(cos[k], -sin[k] * x[k].eps));
        (s, c)
    }
}

/// The value of a dual number, its derivative discarded.
#[inline(always)]
pub fn value(x: &Dual) -> f64 {
    x.re
}

/// A representation over `f64` that also runs over dual numbers: the same operations in the
/// same coefficients, with [`Dual`] scalars. Everything written over [`crate::RigidMotion`] then
/// has its time derivative along a motion for free: evaluate it at `q + ε q̇` in `Self::Dual`.
pub trait Differentiable: crate::RigidMotion<Scalar = f64> {
    /// The same representation with dual-number coefficients.
    type Dual: crate::RigidMotion<Scalar = Dual>;

    /// The value part of a dual element, as `Self`.
    fn value_of(x: &Self::Dual) -> Self {
        Self::from_rate_part(x, |d| d.re)
    }

    /// The derivative part of a dual element (a rate of `Self`, not a motion).
    fn rate_of(x: &Self::Dual) -> Self {
        Self::from_rate_part(x, |d| d.eps)
    }

    /// The element whose coefficients are `part` of `x`'s.
    fn from_rate_part(x: &Self::Dual, part: impl Fn(&Dual) -> f64) -> Self {
        use crate::{CoefficientVector, RigidMotion};
        let c = x.coefficients();
        let mut out = <Self::Coefficients as CoefficientVector<f64>>::zeros();
        for (o, d) in out.as_mut_slice().iter_mut().zip(c.as_slice()) {
            *o = part(d);
        }
        Self::from_coefficients(&out)
    }

    /// The dual element `value + ε rate`, coefficient by coefficient.
    fn dual_of(value: &Self, rate: &Self) -> Self::Dual {
        use crate::{CoefficientVector, RigidMotion};
        let mut out = <<Self::Dual as RigidMotion>::Coefficients as CoefficientVector<Dual>>::zeros();
        let (v, r) = (value.coefficients(), rate.coefficients());
        for ((o, &a), &b) in out.as_mut_slice().iter_mut().zip(v.as_slice()).zip(r.as_slice()) {
            *o = Dual::new(a, b);
        }
        Self::Dual::from_coefficients(&out)
    }

    /// The absolute-motor chain of eq. 9-10, `δMr ↦ M2 · ½ J_exp J_log · δMr`, and its time
    /// derivative, from `M2 + ε Ṁ2` and the exp and log Jacobians over dual numbers, when `Self`
    /// is an 8-blade motor algebra: the blade-sparse [`ExpLogChain`](crate::sparse::ExpLogChain)
    /// over dual numbers, split. `None` (the default) for any other representation, whose CDTS
    /// rates then run over dual numbers throughout. An 8-blade algebra opts in with
    /// [`blade_rates!`](crate::blade_rates).
    fn exp_log_chain_rate(
        _m2: &Self::Dual,
        _exp_jacobian: &crate::ExpJacobianOf<Self::Dual>,
        _log_jacobian: &crate::LogJacobianOf<Self::Dual>,
    ) -> Option<[crate::sparse::ExpLogChain<f64>; 2]> {
        None
    }
}

/// The [`Differentiable::exp_log_chain_rate`] of an 8-blade motor algebra whose dual instance
/// is one too (inside `impl Differentiable for ...`).
#[macro_export]
macro_rules! blade_rates {
    () => {
        #[inline]
        fn exp_log_chain_rate(
            m2: &Self::Dual,
            exp_jacobian: &$crate::ExpJacobianOf<Self::Dual>,
            log_jacobian: &$crate::LogJacobianOf<Self::Dual>,
        ) -> Option<[$crate::sparse::ExpLogChain<f64>; 2]> {
            let m2 = $crate::RigidMotion::coefficients(m2).into();
            Some($crate::sparse::ExpLogChain::with_rate::<Self>(&m2, exp_jacobian, log_jacobian))
        }
    };
}
