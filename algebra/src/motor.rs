//! The two traits of rigid motions: [`RigidMotion`], what every representation of a rigid motion
//! offers (any number of coefficients), and [`MotorAlgebra`], a Clifford algebra's 8-blade motor
//! (its blade table, its lines as elements).

use crate::canonical::LogConvention;
use crate::chart::Chart;
use crate::error::AlgebraError;
use crate::scalar::Scalar;
use nalgebra::{SMatrix, SVector, Vector3};
use std::fmt::Debug;
use std::ops::{Add, AddAssign, Index, IndexMut, Mul, Neg, Sub, SubAssign};

/// The 8 coefficients of a motor-shaped element, in the algebra's own order ([`RigidMotion::BASIS`]).
pub type Coefficients<T> = SVector<T, 8>;
/// The 6 coefficients of a generator (logarithm), in the algebra's own order
/// ([`RigidMotion::GENERATOR_BASIS`]): 6 for every representation of a rigid motion.
pub type Generator<T> = SVector<T, 6>;
/// The 8x6 Jacobian of exp of an 8-coefficient algebra: `∂ coefficients / ∂ generator`.
pub type ExpJacobian<T> = SMatrix<T, 8, 6>;
/// The 6x8 Jacobian of log of an 8-coefficient algebra: `∂ generator / ∂ coefficients`.
pub type LogJacobian<T> = SMatrix<T, 6, 8>;
/// A logarithm with its Jacobian (8 coefficients).
pub type LogWithJacobian<T> = (Generator<T>, LogJacobian<T>);

/// The Jacobian of exp of any representation `A` (`A`'s coefficient count x 6).
pub type ExpJacobianOf<A> = <CoefficientsOf<A> as CoefficientVector<ScalarOf<A>>>::ExpJacobian;
/// The Jacobian of log of any representation `A` (6 x `A`'s coefficient count).
pub type LogJacobianOf<A> = <CoefficientsOf<A> as CoefficientVector<ScalarOf<A>>>::LogJacobian;
/// A logarithm with its Jacobian, in `A`'s own coefficients.
pub type LogWithJacobianOf<A> = (Generator<ScalarOf<A>>, LogJacobianOf<A>);
/// The coefficient array of a representation.
pub type CoefficientsOf<A> = <A as RigidMotion>::Coefficients;
/// The scalar of a representation.
pub type ScalarOf<A> = <A as RigidMotion>::Scalar;

/// The coefficient array of a representation of rigid motions: `SVector<T, N>` for any `N`
/// (8 for the motor algebras, 7 for a unit quaternion and a translation, 12 for a matrix's
/// rotation and translation), with the shapes of its exp and log Jacobians. Implemented for
/// every `SVector<T, N>`; code written once reads coefficients through it.
pub trait CoefficientVector<T: Scalar>:
    Copy
    + Debug
    + PartialEq
    + Send
    + Sync
    + 'static
    + Index<usize, Output = T>
    + IndexMut<usize>
    + Add<Output = Self>
    + Sub<Output = Self>
    + Neg<Output = Self>
    + Mul<T, Output = Self>
    + AddAssign
    + SubAssign
{
    /// The number of coefficients.
    const LEN: usize;
    /// The exp Jacobian, `LEN x 6`.
    type ExpJacobian: Copy + Debug + PartialEq + Send + Sync + 'static;
    /// The log Jacobian, `6 x LEN`.
    type LogJacobian: Copy + Debug + PartialEq + Send + Sync + 'static;

    /// All zero.
    fn zeros() -> Self;
    /// The coefficients in order.
    fn as_slice(&self) -> &[T];
    /// The coefficients in order, writable.
    fn as_mut_slice(&mut self) -> &mut [T];
    /// The array with these `LEN` coefficients; `None` for a slice of another length.
    fn from_slice(values: &[T]) -> Option<Self>;
    /// Column `k` of an exp Jacobian: `∂ coefficients / ∂ g_k`.
    fn exp_column(jacobian: &Self::ExpJacobian, k: usize) -> Self;
    /// The exp Jacobian with these six columns.
    fn exp_jacobian(columns: [Self; 6]) -> Self::ExpJacobian;
    /// `J δc`: a log Jacobian applied to a coefficient direction.
    fn log_apply(jacobian: &Self::LogJacobian, direction: &Self) -> Generator<T>;
    /// The log Jacobian whose column `i` is `column(i)` (`∂ g / ∂ c_i`), for `i < LEN`.
    fn log_jacobian(column: impl FnMut(usize) -> Generator<T>) -> Self::LogJacobian;
}

impl<T: Scalar, const N: usize> CoefficientVector<T> for SVector<T, N> {
    const LEN: usize = N;
    type ExpJacobian = SMatrix<T, N, 6>;
    type LogJacobian = SMatrix<T, 6, N>;

    #[inline(always)]
    fn zeros() -> Self {
        SVector::zeros()
    }
    #[inline(always)]
    fn as_slice(&self) -> &[T] {
        nalgebra::Matrix::as_slice(self)
    }
    #[inline(always)]
    fn as_mut_slice(&mut self) -> &mut [T] {
        nalgebra::Matrix::as_mut_slice(self)
    }
    #[inline]
    fn from_slice(values: &[T]) -> Option<Self> {
        (values.len() == N).then(|| SVector::from_column_slice(values))
    }
    #[inline(always)]
    fn exp_column(jacobian: &Self::ExpJacobian, k: usize) -> Self {
        jacobian.column(k).into_owned()
    }
    #[inline]
    fn exp_jacobian(columns: [Self; 6]) -> Self::ExpJacobian {
        SMatrix::from_columns(&columns)
    }
    #[inline(always)]
    fn log_apply(jacobian: &Self::LogJacobian, direction: &Self) -> Generator<T> {
        jacobian * direction
    }
    #[inline]
    fn log_jacobian(mut column: impl FnMut(usize) -> Generator<T>) -> Self::LogJacobian {
        let mut j = SMatrix::<T, 6, N>::zeros();
        for i in 0..N {
            j.set_column(i, &column(i));
        }
        j
    }
}

/// A representation of rigid motions: the group of poses in some coordinates, with `N`
/// coefficients of its own ([`RigidMotion::Coefficients`]) and the 6-coefficient generator every
/// rigid motion has.
///
/// This is what kinematics, the cooperative dual-task space (eq. 4-10), the pose tasks, the
/// solvers, the MPC and the comparisons are written against. It holds the representation's own
/// product and reverse, exp and log with their Jacobians in its own coefficients, the derivatives
/// of its product and reverse (a Jacobian's columns are rates `Ṁ` in the representation's own
/// coefficients), its readings of translation and twists, and its chart: a smooth map onto the
/// unit dual quaternion of [`crate::canonical`], with its differential. Every reading and every
/// Jacobian has a default through the chart, correct for any representation; an implementation
/// overrides them with its own formulas (the equivalence suite, `cdts-conformance`, holds both
/// to the dual-quaternion reference and to finite differences).
///
/// A Clifford algebra's motor of 8 blades (dual quaternions, CGA and PGA motors) is also a
/// [`MotorAlgebra`]: its product is bilinear, so its rates compose like motors, and its blade
/// table gives it sparse kernels and lines as elements. A unit quaternion with a translation, or
/// a homogeneous matrix, is a `RigidMotion` only.
pub trait RigidMotion: Copy + Debug + PartialEq + Send + Sync + 'static {
    /// The scalar field.
    type Scalar: Scalar;
    /// The coefficient array (`SVector<Scalar, N>`).
    type Coefficients: CoefficientVector<Self::Scalar>;
    /// Short name (`"dq"`, `"cga"`), as used on the command line.
    const NAME: &'static str;
    /// Names of the coefficients, in order.
    const BASIS: &'static [&'static str];
    /// Names of the 6 generator coefficients, in order.
    const GENERATOR_BASIS: [&'static str; 6];
    /// Own generator coefficients → canonical generator `[a; b]` (`a` half the rotation vector,
    /// `b` half the translation under the decoupled convention).
    const GENERATOR_CHART: Chart<6>;

    /// The element with these coefficients.
    fn from_coefficients(c: &Self::Coefficients) -> Self;
    /// The coefficients.
    fn coefficients(&self) -> Self::Coefficients;
    /// The composition `self * rhs` (apply `rhs` first, then `self`).
    fn compose(&self, rhs: &Self) -> Self;
    /// The inverse of a unit element (the reverse of a motor, the conjugate of a dual quaternion).
    fn reverse(&self) -> Self;

    /// The canonical (dual-quaternion `vec8`) coefficients of the same pose.
    fn to_canonical(&self) -> Coefficients<Self::Scalar>;
    /// The element with these canonical coefficients.
    fn from_canonical(c: &Coefficients<Self::Scalar>) -> Self;
    /// The chart's differential at `self`: the canonical rate `Ẋ` of a motion whose own rate is
    /// `rate`.
    fn canonical_rate(&self, rate: &Self) -> Coefficients<Self::Scalar>;
    /// The inverse chart's differential at `self`: the own rate of a motion whose canonical rate
    /// is `rate` (tangent to the unit dual quaternions).
    fn own_rate(&self, rate: &Coefficients<Self::Scalar>) -> Self;

    /// A canonical exp Jacobian (at the generator whose exp is `self`) in own coefficients:
    /// column by column through [`RigidMotion::own_rate`].
    #[inline]
    fn exp_jacobian_to_own(&self, canonical: &ExpJacobian<Self::Scalar>) -> ExpJacobianOf<Self> {
        crate::own::chart_exp_jacobian_to_own(self, canonical)
    }

    /// A canonical log Jacobian (at `self`) in own coefficients: through
    /// [`RigidMotion::canonical_rate`] of each own coefficient direction.
    #[inline]
    fn log_jacobian_to_own(&self, canonical: &LogJacobian<Self::Scalar>) -> LogJacobianOf<Self> {
        crate::own::chart_log_jacobian_to_own(self, canonical)
    }

    /// The rate of `self · rhs` when `self` moves at `rate` (`rhs` fixed). Default: through the
    /// chart.
    #[inline]
    fn compose_moving_left(&self, rate: &Self, rhs: &Self) -> Self {
        crate::own::chart_compose_rate(&self.compose(rhs), &self.canonical_rate(rate), &rhs.to_canonical())
    }

    /// The rate of `self · rhs` when `rhs` moves at `rate` (`self` fixed). Default: through the
    /// chart.
    #[inline]
    fn compose_moving_right(&self, rhs: &Self, rate: &Self) -> Self {
        crate::own::chart_compose_rate(&self.compose(rhs), &self.to_canonical(), &rhs.canonical_rate(rate))
    }

    /// `J_log · D(self · X)` at `X = rhs`: the Jacobian of `log(self · X)` with respect to `X`'s
    /// coefficients, from the log's Jacobian at the product (the motor target of eq. 15). Default:
    /// column by column, the log Jacobian applied to [`RigidMotion::compose_moving_right`] of
    /// each coefficient direction.
    #[inline]
    fn log_jacobian_of_product(&self, rhs: &Self, log_jacobian: &LogJacobianOf<Self>) -> LogJacobianOf<Self> {
        <Self::Coefficients as CoefficientVector<Self::Scalar>>::log_jacobian(|i| {
            let mut e = <Self::Coefficients as CoefficientVector<Self::Scalar>>::zeros();
            e[i] = num_traits::One::one();
            let moved = self.compose_moving_right(rhs, &Self::from_coefficients(&e));
            <Self::Coefficients as CoefficientVector<Self::Scalar>>::log_apply(log_jacobian, &moved.coefficients())
        })
    }

    /// The rate of `self⁻¹` when `self` moves at `rate`. Default: through the chart.
    #[inline]
    fn reverse_rate(&self, rate: &Self) -> Self {
        crate::own::chart_reverse_rate(self, rate)
    }

    /// The same pose on the other sheet of the double cover: `-M` for a motor, `(-q, t)` for a
    /// quaternion and a translation (default: through the chart, `-X`).
    #[inline]
    fn antipode(&self) -> Self {
        Self::from_canonical(&-self.to_canonical())
    }

    /// The rate of [`RigidMotion::antipode`] of a motion at `self` with rate `rate` (default:
    /// through the chart).
    #[inline]
    fn antipode_rate(&self, rate: &Self) -> Self {
        self.antipode().own_rate(&-self.canonical_rate(rate))
    }

    /// The translation `t` of the pose (default: through the chart, counted as a conversion
    /// where the chart counts).
    #[inline]
    fn translation(&self) -> Vector3<Self::Scalar> {
        crate::own::chart_translation(self)
    }

    /// The rotation of the pose applied to `v` (default: the chart's rotation matrix).
    #[inline]
    fn rotate(&self, v: &Vector3<Self::Scalar>) -> Vector3<Self::Scalar> {
        let (r, _) = crate::canonical::rotation_translation(&self.to_canonical());
        crate::canonical::rotation_matrix(&r) * v
    }

    /// The velocity `ṫ` of the translation of a motion whose rate is `rate` (default: through
    /// the chart).
    #[inline]
    fn translation_rate(&self, rate: &Self) -> Vector3<Self::Scalar> {
        crate::own::chart_translation_rate(self, rate)
    }

    /// `+1` or `-1`: the sign that puts the element in the hemisphere of the identity, where the
    /// rotation angle lies in `[0, π]` ([`crate::own::hemisphere_of`] on the rotation's
    /// quaternion as the representation reads it; default: through the chart). A representation
    /// with no double cover returns `+1`.
    #[inline]
    fn hemisphere(&self) -> Self::Scalar {
        crate::own::chart_hemisphere(self)
    }

    /// Checks that `self` is finite, unit within the unit tolerance and not a full turn, before a
    /// logarithm (default: the canonical check through the chart).
    #[inline]
    fn check_loggable(&self, operation: &'static str) -> Result<(), AlgebraError> {
        crate::own::chart_check_loggable(self, operation)
    }

    /// Whether the element is a unit one within `tolerance` (and finite); default through the
    /// chart.
    #[inline]
    fn is_unit(&self, tolerance: Self::Scalar) -> bool {
        crate::own::chart_is_unit(self, tolerance)
    }

    /// The spatial twist `[v; ω]` of a motion at `self` with rate `rate`: `ω` the angular
    /// velocity and `v = ṫ - ω × t` the velocity of the point at the reference frame's origin,
    /// both in the reference frame's axes (Pinocchio's WORLD convention). Default: through the
    /// chart, `2 Ẋ X̃`.
    #[inline]
    fn spatial_twist(&self, rate: &Self) -> SVector<Self::Scalar, 6> {
        crate::own::chart_twist(self, rate, true)
    }

    /// The body twist `[v; ω]` in the moving frame's own axes (Pinocchio's LOCAL convention).
    /// Default: through the chart, `2 X̃ Ẋ`.
    #[inline]
    fn body_twist(&self, rate: &Self) -> SVector<Self::Scalar, 6> {
        crate::own::chart_twist(self, rate, false)
    }

    /// The twist `[ṫ; ω]` of the moving frame's origin, in the reference frame's axes
    /// (Pinocchio's LOCAL_WORLD_ALIGNED convention): [`RigidMotion::translation_rate`] and the
    /// angular velocity of [`RigidMotion::spatial_twist`].
    #[inline]
    fn aligned_twist(&self, rate: &Self) -> SVector<Self::Scalar, 6> {
        let mut xi = self.spatial_twist(rate);
        xi.fixed_rows_mut::<3>(0).copy_from(&self.translation_rate(rate));
        xi
    }

    /// `exp(g)` under `convention` (default: through the chart).
    #[inline]
    fn exp(g: &Generator<Self::Scalar>, convention: LogConvention) -> Self {
        crate::backend::chart_exp(g, convention)
    }

    /// `exp(g)` and its Jacobian with respect to `g` (own coordinates on both sides).
    #[inline]
    fn exp_with_jacobian(g: &Generator<Self::Scalar>, convention: LogConvention) -> (Self, ExpJacobianOf<Self>) {
        crate::backend::chart_exp_with_jacobian(g, convention)
    }

    /// `log(self)` under `convention`: finite unit elements only (typed error otherwise). The
    /// rotation angle is not wrapped: for a double cover, `log(-M) ≠ log(M)`.
    #[inline]
    fn log(&self, convention: LogConvention) -> Result<Generator<Self::Scalar>, AlgebraError> {
        crate::backend::chart_log(self, convention)
    }

    /// `log(self)` and its Jacobian with respect to the coefficients.
    #[inline]
    fn log_with_jacobian(&self, convention: LogConvention) -> Result<LogWithJacobianOf<Self>, AlgebraError> {
        self.check_loggable("log")?;
        Ok(self.log_with_jacobian_unchecked(convention))
    }

    /// [`RigidMotion::log_with_jacobian`] without the unit check, for elements known to be unit
    /// (as in a kinematics pass); off the manifold it differentiates the formula's extension.
    #[inline]
    fn log_with_jacobian_unchecked(&self, convention: LogConvention) -> LogWithJacobianOf<Self> {
        crate::backend::chart_log_with_jacobian_unchecked(self, convention)
    }
}

/// A Clifford algebra's motor with 8 coefficients, its blades (unit dual quaternions, CGA
/// motors, PGA motors, ...).
///
/// Beyond [`RigidMotion`], it has what the blades give: a constant signed-permutation [`Chart`]
/// onto the unit dual quaternion, the blade table ([`MotorAlgebra::PRODUCTS`]) that the sparse
/// kernels of the native backend read, and lines as elements ([`MotorAlgebra::twist_of`]). Its
/// product is bilinear, so a Jacobian's columns are motor-shaped elements that
/// [`RigidMotion::compose`] multiplies like any other. An implementation brings the product,
/// the reverse and the charts, and implements the [`RigidMotion`] items the blades determine
/// with [`crate::blade_motion!`]; exp and log it brings with [`crate::own_exp_log!`]. What is
/// derived through the chart for every algebra alike is in the extension traits
/// [`MotorChart`](crate::MotorChart) and [`BladeMatrices`](crate::BladeMatrices), not
/// overridable, so that a reader, and a test, can tell the two apart.
///
/// Implementations: `cdts_dq::DualQuaternion`, `cdts_cga::Motor`, `cdts_pga::Motor`.
pub trait MotorAlgebra: RigidMotion<Coefficients = Coefficients<<Self as RigidMotion>::Scalar>> {
    /// Own coefficients → canonical unit-dual-quaternion coefficients.
    const CHART: Chart<8>;
    /// The product of the basis blades, `PRODUCTS[i][j] = (k, sign)`: `BASIS[i] BASIS[j] =
    /// sign · BASIS[k]` (`sign` 0 for zero). The sparse kernels of the native backend
    /// ([`crate::sparse`]) read it; [`crate::conformance::blade_products_disagreement`] holds it
    /// equal to [`RigidMotion::compose`].
    const PRODUCTS: crate::sparse::BladeProducts;

    /// The twist `[v; ω]` of a motion whose `Ṁ M̃` is `line` (a bivector: only the line slots are
    /// read): `ω` the angular velocity and `v` the velocity of the point at the origin, in the
    /// algebra's own reading of its line (default: through the chart, `Ṁ M̃ = ½(ω + ε v)`).
    #[inline]
    fn twist_of(line: &Self) -> SVector<Self::Scalar, 6> {
        crate::own::chart_twist_of(line)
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

/// The four [`RigidMotion`] overrides of a representation that brings its own exp and log, as
/// functions `exp(g, c) -> Self`, `exp_with_jacobian(g, c) -> (Self, ExpJacobian)`, `log(&m, c) ->
/// Generator` (unchecked) and `log_with_jacobian(&m, c) -> LogWithJacobian`; `log` adds the unit
/// check. Used inside `impl RigidMotion for ...` (see `cdts-cga`, `cdts-dq`, `cdts-pga`).
#[macro_export]
macro_rules! own_exp_log {
    ($scalar:ty, $exp:path, $exp_with_jacobian:path, $log:path, $log_with_jacobian:path) => {
        /// The representation's own exponential, not through the chart.
        #[inline]
        fn exp(g: &$crate::Generator<$scalar>, convention: $crate::LogConvention) -> Self {
            $exp(g, convention)
        }

        /// The representation's own exponential and its Jacobian, not through the chart.
        #[inline]
        fn exp_with_jacobian(
            g: &$crate::Generator<$scalar>,
            convention: $crate::LogConvention,
        ) -> (Self, $crate::ExpJacobianOf<Self>) {
            $exp_with_jacobian(g, convention)
        }

        /// The representation's own logarithm, not through the chart: finite unit elements only.
        #[inline]
        fn log(&self, convention: $crate::LogConvention) -> Result<$crate::Generator<$scalar>, $crate::AlgebraError> {
            $crate::RigidMotion::check_loggable(self, "log")?;
            Ok($log(self, convention))
        }

        /// The representation's own logarithm and its Jacobian, without the unit check.
        #[inline]
        fn log_with_jacobian_unchecked(&self, convention: $crate::LogConvention) -> $crate::LogWithJacobianOf<Self> {
            $log_with_jacobian(self, convention)
        }
    };
}

/// The [`RigidMotion`] items that an 8-blade [`MotorAlgebra`] has from its blades: the chart
/// through the constant [`MotorAlgebra::CHART`] (a signed permutation, the same map at every
/// point), the rates of its bilinear product (`Ȧ B` and `A Ḃ`: a rate composes like a motor),
/// the unit check in its own product, and the twists as its own reading of the line `Ṁ M̃`
/// (the product restricted to the line slots). Used inside `impl RigidMotion for ...`.
#[macro_export]
macro_rules! blade_motion {
    ($scalar:ty) => {
        #[inline(always)]
        fn to_canonical(&self) -> $crate::Coefficients<$scalar> {
            <Self as $crate::MotorAlgebra>::CHART.to_canonical(&$crate::RigidMotion::coefficients(self))
        }

        #[inline(always)]
        fn from_canonical(c: &$crate::Coefficients<$scalar>) -> Self {
            $crate::RigidMotion::from_coefficients(&<Self as $crate::MotorAlgebra>::CHART.from_canonical(c))
        }

        /// The chart is linear: its differential is itself (sign changes, no multiplications).
        #[inline(always)]
        fn canonical_rate(&self, rate: &Self) -> $crate::Coefficients<$scalar> {
            <Self as $crate::MotorAlgebra>::CHART.rate_to_canonical(&$crate::RigidMotion::coefficients(rate))
        }

        /// The chart is linear: its inverse's differential is the inverse chart.
        #[inline(always)]
        fn own_rate(&self, rate: &$crate::Coefficients<$scalar>) -> Self {
            $crate::RigidMotion::from_coefficients(&<Self as $crate::MotorAlgebra>::CHART.rate_from_canonical(rate))
        }

        #[inline]
        fn exp_jacobian_to_own(&self, canonical: &$crate::ExpJacobian<$scalar>) -> $crate::ExpJacobian<$scalar> {
            $crate::chart::jacobian_to_own(
                canonical,
                &<Self as $crate::MotorAlgebra>::CHART,
                &<Self as $crate::RigidMotion>::GENERATOR_CHART,
            )
        }

        #[inline]
        fn log_jacobian_to_own(&self, canonical: &$crate::LogJacobian<$scalar>) -> $crate::LogJacobian<$scalar> {
            $crate::chart::jacobian_to_own(
                canonical,
                &<Self as $crate::RigidMotion>::GENERATOR_CHART,
                &<Self as $crate::MotorAlgebra>::CHART,
            )
        }

        /// The product is bilinear: `(A B)˙ = Ȧ B`.
        #[inline(always)]
        fn compose_moving_left(&self, rate: &Self, rhs: &Self) -> Self {
            $crate::RigidMotion::compose(rate, rhs)
        }

        /// The product is bilinear: `(A B)˙ = A Ḃ`.
        #[inline(always)]
        fn compose_moving_right(&self, _rhs: &Self, rate: &Self) -> Self {
            $crate::RigidMotion::compose(self, rate)
        }

        /// `J_log H⁺(self)`: the left product's matrix from the blade table.
        #[inline]
        fn log_jacobian_of_product(
            &self,
            _rhs: &Self,
            log_jacobian: &$crate::LogJacobian<$scalar>,
        ) -> $crate::LogJacobian<$scalar> {
            log_jacobian * $crate::BladeMatrices::left_matrix(self)
        }

        /// The reverse is linear.
        #[inline(always)]
        fn reverse_rate(&self, rate: &Self) -> Self {
            $crate::RigidMotion::reverse(rate)
        }

        /// `-M`: the chart is linear.
        #[inline(always)]
        fn antipode(&self) -> Self {
            $crate::RigidMotion::from_coefficients(&-$crate::RigidMotion::coefficients(self))
        }

        /// `-Ṁ`: the antipode is linear.
        #[inline(always)]
        fn antipode_rate(&self, rate: &Self) -> Self {
            $crate::RigidMotion::antipode(rate)
        }

        #[inline]
        fn check_loggable(&self, operation: &'static str) -> Result<(), $crate::AlgebraError> {
            $crate::own::check_loggable(self, operation)
        }

        #[inline]
        fn is_unit(&self, tolerance: $scalar) -> bool {
            $crate::own::is_unit(self, tolerance)
        }

        /// [`MotorAlgebra::twist_of`] `Ṁ M̃`, the product on the line slots only.
        #[inline]
        fn spatial_twist(&self, rate: &Self) -> nalgebra::SVector<$scalar, 6> {
            $crate::own::line_twist(rate, &$crate::RigidMotion::reverse(self))
        }

        /// [`MotorAlgebra::twist_of`] `M̃ Ṁ`, the product on the line slots only.
        #[inline]
        fn body_twist(&self, rate: &Self) -> nalgebra::SVector<$scalar, 6> {
            $crate::own::line_twist(&$crate::RigidMotion::reverse(self), rate)
        }
    };
}
