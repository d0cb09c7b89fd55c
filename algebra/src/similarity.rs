//! Similarity transformations `V = T R D` — a motor `M = T R` followed by a dilator
//! `D(s) = cosh(½ ln s) + sinh(½ ln s) e0∞` — the richer trait of conformal algebras that can
//! scale, and [`Similarity`], the value type written once over it.
//!
//! Dilations are not rigid motions: dual quaternions and PGA motors cannot express them, so
//! [`SimilarityAlgebra`] extends [`ConformalAlgebra`], not [`crate::MotorAlgebra`]. The cooperative
//! similarity of more than two arms (Löw, Bilaloglu, Calinon, "Cooperative Task Spaces for
//! Multi-Arm Manipulation Control based on Similarity Transformations") is built on it in
//! `cdts-conformal`.
//!
//! A similarity is held factored, as the motor `M` and the half log-scale `μ = ½ ln s` of its
//! dilator (`V = M D(μ)`, `D(μ) = cosh μ + sinh μ e0∞`): products and inverses then stay inside
//! that factored form through one algebra operation, the conjugation `D(μ) M D(-μ)`
//! ([`SimilarityAlgebra::conjugate_by_dilator`]). The full versor is available as a multivector
//! ([`Similarity::versor`]) and back ([`Similarity::from_versor`]).
//!
//! Its logarithm has seven coordinates: the motor's six under a [`LogConvention`] (half the
//! rotation vector and half the translation under the decoupled one) and `μ`, so that every
//! coordinate is the half-size generator the motors already use.

use crate::canonical::LogConvention;
use crate::conformal::{ConformalAlgebra, ConformalPrimitive};
use crate::error::AlgebraError;
use crate::motor::Generator;
use crate::MotorChart;
use nalgebra::{ComplexField, SVector};

/// The seven logarithm coordinates of a similarity: the motor's generator (six) and `μ = ½ ln s`.
pub type SimilarityLog<T> = SVector<T, 7>;

/// A [`ConformalAlgebra`] with dilators: the operations a similarity needs, in the algebra's own
/// terms (its product and its basis).
pub trait SimilarityAlgebra: ConformalAlgebra {
    /// The dilator `D(μ) = cosh μ + sinh μ e0∞`, which scales every position by `s = e^{2μ}`
    /// about the origin.
    fn dilator(half_log_scale: Self::Scalar) -> Self::Multivector;
    /// `D(μ) M D(-μ)`: the motor with its translation scaled by `e^{2μ}` (the rotation commutes
    /// with the dilator). Linear in `M`: it also maps motor rates.
    fn conjugate_by_dilator(m: &Self, half_log_scale: Self::Scalar) -> Self;
    /// The versor `M D(μ)` as a multivector.
    fn versor(m: &Self, half_log_scale: Self::Scalar) -> Self::Multivector;
    /// The factors `(M, μ)` of a versor `V = M D(μ)`: `μ` from `V e∞ Ṽ = e^{2μ} e∞`, then
    /// `M = V D(-μ)`. A typed error for a versor that is not a finite similarity.
    fn factor_versor(v: &Self::Multivector) -> Result<(Self, Self::Scalar), AlgebraError>;
}

/// A similarity `V = M D(μ)`: rotation and translation by the motor `M` after a scaling by
/// `e^{2μ}` about the origin. It maps a point `x` to `R (s x) + t`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Similarity<A: SimilarityAlgebra> {
    /// `M = T R`.
    pub motor: A,
    /// `μ = ½ ln s`.
    pub half_log_scale: A::Scalar,
}

impl<A: SimilarityAlgebra> Similarity<A> {
    /// The identity.
    pub fn identity() -> Self {
        Similarity { motor: A::identity(), half_log_scale: nalgebra::zero() }
    }

    /// `M D(μ)` from the motor and the scale `s` (positive).
    pub fn new(motor: A, scale: A::Scalar) -> Result<Self, AlgebraError> {
        if scale.partial_cmp(&nalgebra::zero()) != Some(std::cmp::Ordering::Greater) || !scale.is_finite() {
            return Err(AlgebraError::Degenerate { what: "similarity: the scale must be positive and finite" });
        }
        Ok(Similarity { motor, half_log_scale: scale.ln() * crate::lit(0.5) })
    }

    /// `s = e^{2μ}`.
    pub fn scale(&self) -> A::Scalar {
        (self.half_log_scale * crate::lit(2.0)).exp()
    }

    /// `V1 V2 = M1 (D1 M2 D̃1) D1 D2`: first `rhs`, then `self`.
    pub fn compose(&self, rhs: &Self) -> Self {
        let moved = A::conjugate_by_dilator(&rhs.motor, self.half_log_scale);
        Similarity { motor: self.motor.compose(&moved), half_log_scale: self.half_log_scale + rhs.half_log_scale }
    }

    /// `Ṽ = D(-μ) M̃ = (D(-μ) M̃ D(μ)) D(-μ)`, the inverse (`V Ṽ = 1`).
    pub fn inverse(&self) -> Self {
        let mu = -self.half_log_scale;
        Similarity { motor: A::conjugate_by_dilator(&self.motor.reverse(), mu), half_log_scale: mu }
    }

    /// `V X Ṽ = M (D X D̃) M̃`.
    pub fn apply<X: ConformalPrimitive<A>>(&self, x: &X) -> X {
        x.dilated(self.half_log_scale).transform(&self.motor)
    }

    /// The versor `M D(μ)` as a multivector of the algebra.
    pub fn versor(&self) -> A::Multivector {
        A::versor(&self.motor, self.half_log_scale)
    }

    /// The similarity of a versor (its factors by [`SimilarityAlgebra::factor_versor`]).
    pub fn from_versor(v: &A::Multivector) -> Result<Self, AlgebraError> {
        let (motor, half_log_scale) = A::factor_versor(v)?;
        Ok(Similarity { motor, half_log_scale })
    }

    /// `log V = (log M, μ)` under `convention` (the motor's own logarithm).
    pub fn log(&self, convention: LogConvention) -> Result<SimilarityLog<A::Scalar>, AlgebraError> {
        let g = self.motor.log(convention)?;
        Ok(SimilarityLog::from_iterator(g.iter().copied().chain(std::iter::once(self.half_log_scale))))
    }

    /// The inverse of [`Similarity::log`]: `exp(g) D(μ)`.
    pub fn exp(g: &SimilarityLog<A::Scalar>, convention: LogConvention) -> Self {
        let motor = A::exp(&Generator::from_iterator(g.iter().take(6).copied()), convention);
        Similarity { motor, half_log_scale: g[6] }
    }
}
