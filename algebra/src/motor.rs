//! The [`MotorAlgebra`] trait: what every algebra of rigid motions offers.

use crate::canonical::LogConvention;
use crate::chart::Chart;
use crate::error::AlgebraError;
use crate::scalar::Scalar;
use nalgebra::{SMatrix, SVector, Vector3};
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

    /// The translation `t` of the unit motor `T(t) R`, in the algebra's own terms (the default
    /// reads it through the chart, and is counted as a chart conversion).
    #[inline]
    fn translation(&self) -> Vector3<Self::Scalar> {
        crate::own::chart_translation(self)
    }

    /// The velocity `ṫ` of the translation of a unit motor whose derivative is `rate` (`Ṁ`), in
    /// the algebra's own terms (default: through the chart).
    #[inline]
    fn translation_rate(&self, rate: &Self) -> Vector3<Self::Scalar> {
        crate::own::chart_translation_rate(self, rate)
    }

    /// The twist `[v; ω]` of a motion whose `Ṁ M̃` is `line` (a bivector: only the line slots are
    /// read): `ω` the angular velocity and `v` the velocity of the point at the origin, in the
    /// algebra's own reading of its line (default: through the chart, `Ṁ M̃ = ½(ω + ε v)`).
    #[inline]
    fn twist_of(line: &Self) -> SVector<Self::Scalar, 6> {
        crate::own::chart_twist_of(line)
    }

    /// `+1` or `-1`: the sign that puts `M` in the hemisphere of the identity, where the rotation
    /// angle lies in `[0, π]` ([`crate::own::hemisphere_of`] on the algebra's own reading of its
    /// rotation; default: through the chart). `M` and `-M` are one pose; `M · hemisphere(M)` is
    /// the same motor whichever of the two was given.
    #[inline]
    fn hemisphere(&self) -> Self::Scalar {
        crate::own::chart_hemisphere(self)
    }

    /// Checks that `self` is finite, unit (`M M̃ = 1` within the unit tolerance) and not a full
    /// turn, before a logarithm: in the algebra's own product ([`crate::own::check_loggable`]).
    #[inline]
    fn check_loggable(&self, operation: &'static str) -> Result<(), AlgebraError> {
        crate::own::check_loggable(self, operation)
    }

    /// Whether `M M̃ = 1` within `tolerance` (and finite), in the algebra's own product.
    #[inline]
    fn is_unit(&self, tolerance: Self::Scalar) -> bool {
        self.coefficients().iter().all(nalgebra::ComplexField::is_finite)
            && crate::own::unit_deviation(self) <= tolerance
    }

    /// The spatial twist `[v; ω]` of a motion whose motor is `self` and whose derivative is
    /// `rate`: [`MotorAlgebra::twist_of`] `Ṁ M̃`. `ω` is the angular velocity and `v = ṫ - ω × t`
    /// the velocity of the point at the reference frame's origin, both in the reference frame's
    /// axes (Pinocchio's WORLD convention).
    #[inline]
    fn spatial_twist(&self, rate: &Self) -> SVector<Self::Scalar, 6> {
        Self::twist_of(&rate.compose(&self.reverse()))
    }

    /// The body twist `[v; ω]` in the moving frame's own axes (Pinocchio's LOCAL convention):
    /// [`MotorAlgebra::twist_of`] `M̃ Ṁ`.
    #[inline]
    fn body_twist(&self, rate: &Self) -> SVector<Self::Scalar, 6> {
        Self::twist_of(&self.reverse().compose(rate))
    }

    /// The twist `[ṫ; ω]` of the moving frame's origin, in the reference frame's axes
    /// (Pinocchio's LOCAL_WORLD_ALIGNED convention): [`MotorAlgebra::translation_rate`] and the
    /// angular velocity of [`MotorAlgebra::spatial_twist`].
    #[inline]
    fn aligned_twist(&self, rate: &Self) -> SVector<Self::Scalar, 6> {
        let mut xi = self.spatial_twist(rate);
        xi.fixed_rows_mut::<3>(0).copy_from(&self.translation_rate(rate));
        xi
    }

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
        self.check_loggable("log")?;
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
            $crate::MotorAlgebra::check_loggable(self, "log")?;
            Ok($log(self, convention))
        }

        /// The algebra's own logarithm and its Jacobian, without the unit check.
        #[inline]
        fn log_with_jacobian_unchecked(&self, convention: $crate::LogConvention) -> $crate::LogWithJacobian<$scalar> {
            $log_with_jacobian(self, convention)
        }
    };
}
