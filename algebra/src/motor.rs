//! The [`MotorAlgebra`] trait: what every algebra of rigid motions offers.

use crate::canonical::{self, LogConvention};
use crate::chart::Chart;
use crate::error::AlgebraError;
use crate::scalar::Scalar;
use nalgebra::{SMatrix, SVector};
use std::fmt::Debug;

/// The 8 coefficients of a motor-shaped element, in the algebra's own order ([`MotorAlgebra::BASIS`]).
pub type Coefficients<T> = SVector<T, 8>;
/// The 6 coefficients of a generator (logarithm), in the algebra's own order
/// ([`MotorAlgebra::GENERATOR_BASIS`]).
pub type Generator<T> = SVector<T, 6>;
/// The 8x6 Jacobian of exp: `∂ coefficients / ∂ generator`.
pub type ExpJacobian<T> = SMatrix<T, 8, 6>;
/// The 6x8 Jacobian of log: `∂ generator / ∂ coefficients`.
pub type LogJacobian<T> = SMatrix<T, 6, 8>;
/// A logarithm with its Jacobian.
pub type LogWithJacobian<T> = (Generator<T>, LogJacobian<T>);

/// An algebra of rigid motions with 8 coefficients (unit dual quaternions, CGA motors, PGA
/// motors, ...).
///
/// The trait holds what is the algebra's own: its coefficient names, its product and reverse, its
/// exp and log with their Jacobians, and two constant [`Chart`]s saying how its coefficients and
/// generators map onto the canonical chart of [`crate::canonical`] (the unit dual quaternion). An
/// implementation must bring the product, the reverse and the charts; exp and log have defaults
/// through the chart, which an algebra overrides with its own ([`crate::own_exp_log`]: DQ, CGA
/// and PGA all do). What is derived through the chart for every algebra alike (rotation and
/// translation, homogeneous matrices, multiplication matrices, normalization, powers, twists) is
/// in the extension trait [`MotorChart`](crate::MotorChart), implemented for every `MotorAlgebra` and not
/// overridable, so that a reader, and a test, can tell the two apart. The property tests of the equivalence suite prove that each algebra's
/// product agrees with its chart, which makes the charts isomorphisms.
///
/// Elements need not be unit: the columns of an analytic Jacobian are motor-shaped elements,
/// and [`MotorAlgebra::compose`] multiplies them like any other.
///
/// Implementations: `cdts_dq::DualQuaternion` and `cdts_cga::Motor` (see their examples).
pub trait MotorAlgebra: Copy + Debug + PartialEq + Send + Sync + 'static {
    /// The scalar field.
    type Scalar: Scalar;
    /// Short name (`"dq"`, `"cga"`), as used on the command line.
    const NAME: &'static str;
    /// Names of the 8 coefficients, in order.
    const BASIS: [&'static str; 8];
    /// Names of the 6 generator coefficients, in order.
    const GENERATOR_BASIS: [&'static str; 6];
    /// Own coefficients → canonical unit-dual-quaternion coefficients.
    const CHART: Chart<8>;
    /// Own generator coefficients → canonical generator `[a; b]`.
    const GENERATOR_CHART: Chart<6>;
    /// The product of the basis blades, `PRODUCTS[i][j] = (k, sign)`: `BASIS[i] BASIS[j] =
    /// sign · BASIS[k]` (`sign` 0 for zero). The sparse kernels of the native backend
    /// ([`crate::sparse`]) read it; [`crate::conformance::blade_products_disagreement`] holds it
    /// equal to [`MotorAlgebra::compose`].
    const PRODUCTS: crate::sparse::BladeProducts;

    /// The element with these coefficients.
    fn from_coefficients(c: &Coefficients<Self::Scalar>) -> Self;
    /// The coefficients.
    fn coefficients(&self) -> Coefficients<Self::Scalar>;
    /// The algebra's product `self * rhs` (apply `rhs` first, then `self`).
    fn compose(&self, rhs: &Self) -> Self;
    /// The reverse (the conjugate of a dual quaternion), the inverse of a unit motor.
    fn reverse(&self) -> Self;

    /// `exp(g)` under `convention`.
    #[inline]
    fn exp(g: &Generator<Self::Scalar>, convention: LogConvention) -> Self {
        crate::backend::chart_exp(g, convention)
    }

    /// `exp(g)` and its 8x6 Jacobian with respect to `g` (own coordinates on both sides).
    #[inline]
    fn exp_with_jacobian(g: &Generator<Self::Scalar>, convention: LogConvention) -> (Self, ExpJacobian<Self::Scalar>) {
        crate::backend::chart_exp_with_jacobian(g, convention)
    }

    /// `log(self)` under `convention`: finite unit motors only (typed error otherwise). The
    /// rotation angle is not wrapped: `log(-M) ≠ log(M)` (see [`MotorChart::with_positive_scalar`](crate::MotorChart::with_positive_scalar)).
    #[inline]
    fn log(&self, convention: LogConvention) -> Result<Generator<Self::Scalar>, AlgebraError> {
        crate::backend::chart_log(self, convention)
    }

    /// `log(self)` and its 6x8 Jacobian with respect to the coefficients.
    #[inline]
    fn log_with_jacobian(&self, convention: LogConvention) -> Result<LogWithJacobian<Self::Scalar>, AlgebraError> {
        let c = Self::CHART.to_canonical(&self.coefficients());
        canonical::check_loggable(&c, "log")?;
        Ok(self.log_with_jacobian_unchecked(convention))
    }

    /// [`MotorAlgebra::log_with_jacobian`] without the unit check, for elements known to be unit
    /// motors (as in a kinematics pass); off the manifold it differentiates the formula's extension.
    #[inline]
    fn log_with_jacobian_unchecked(&self, convention: LogConvention) -> LogWithJacobian<Self::Scalar> {
        crate::backend::chart_log_with_jacobian_unchecked(self, convention)
    }
}

/// The inverse chart: own = inverse(canonical).
pub const fn inverse_of<const N: usize>(chart: &Chart<N>) -> Chart<N> {
    let mut index = [0; N];
    let mut factor = [1.0; N];
    let mut i = 0;
    while i < N {
        index[chart.index[i]] = i;
        factor[chart.index[i]] = 1.0 / chart.factor[i];
        i += 1;
    }
    Chart { index, factor }
}

/// The four [`MotorAlgebra`] overrides of an algebra that brings its own exp and log, as functions
/// `exp(g, c) -> Self`, `exp_with_jacobian(g, c) -> (Self, ExpJacobian)`, `log(&m, c) -> Generator`
/// (unchecked) and `log_with_jacobian(&m, c) -> LogWithJacobian`; `log` adds the unit check. Used
/// inside `impl MotorAlgebra for ...` (see `cdts-cga`, `cdts-dq`, `cdts-pga`).
#[macro_export]
macro_rules! own_exp_log {
    ($scalar:ty, $exp:path, $exp_with_jacobian:path, $log:path, $log_with_jacobian:path) => {
        /// The algebra's own exponential, not through the chart.
        #[inline]
        fn exp(g: &$crate::Generator<$scalar>, convention: $crate::LogConvention) -> Self {
            $exp(g, convention)
        }

        /// The algebra's own exponential and its Jacobian, not through the chart.
        #[inline]
        fn exp_with_jacobian(
            g: &$crate::Generator<$scalar>,
            convention: $crate::LogConvention,
        ) -> (Self, $crate::ExpJacobian<$scalar>) {
            $exp_with_jacobian(g, convention)
        }

        /// The algebra's own logarithm, not through the chart: finite unit motors only.
        #[inline]
        fn log(&self, convention: $crate::LogConvention) -> Result<$crate::Generator<$scalar>, $crate::AlgebraError> {
            $crate::canonical::check_loggable(&$crate::MotorChart::to_canonical(self), "log")?;
            Ok($log(self, convention))
        }

        /// The algebra's own logarithm and its Jacobian, without the unit check.
        #[inline]
        fn log_with_jacobian_unchecked(&self, convention: $crate::LogConvention) -> $crate::LogWithJacobian<$scalar> {
            $log_with_jacobian(self, convention)
        }
    };
}
