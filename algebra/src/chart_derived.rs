//! [`MotorChart`]: what every [`MotorAlgebra`] gets through its chart, written once for all of
//! them — the identity, conversions from and to rotations, translations and homogeneous matrices,
//! the multiplication matrices, powers, the hemisphere, normalization and the twists of a motion.
//! None of it is an algebra's own operation: each reads or writes the canonical coefficients
//! (`MotorAlgebra::CHART`) or composes the algebra's own product, exp and log. The blanket
//! implementation below is the only one, so no algebra can replace these with its own.

use crate::canonical;
use crate::error::AlgebraError;
use crate::motor::{Coefficients, MotorAlgebra};
use crate::scalar::lit;
use crate::LogConvention;
use nalgebra::ComplexField;
use nalgebra::{Matrix3, Matrix4, Quaternion, SMatrix, SVector, Unit, UnitQuaternion, Vector3, Vector4};
use num_traits::{One, Zero};

/// The chart-derived operations of every [`MotorAlgebra`] (module documentation).
pub trait MotorChart: MotorAlgebra {
    /// The identity motor.
    #[inline]
    fn identity() -> Self {
        let mut c = SVector::<Self::Scalar, 8>::zeros();
        c[0] = Self::Scalar::one();
        Self::from_canonical(&c)
    }

    /// The element with these canonical (dual-quaternion `vec8`) coefficients.
    #[inline]
    fn from_canonical(c: &Coefficients<Self::Scalar>) -> Self {
        Self::from_coefficients(&Self::CHART.from_canonical(c))
    }

    /// The canonical (dual-quaternion `vec8`) coefficients.
    #[inline]
    fn to_canonical(&self) -> Coefficients<Self::Scalar> {
        Self::CHART.to_canonical(&self.coefficients())
    }

    /// The motor that rotates by `rotation` and then translates by `translation`.
    #[inline]
    fn from_rotation_translation(rotation: &UnitQuaternion<Self::Scalar>, translation: &Vector3<Self::Scalar>) -> Self {
        let r = Vector4::new(rotation.w, rotation.i, rotation.j, rotation.k);
        Self::from_canonical(&canonical::from_rotation_translation(&r, translation))
    }

    /// The motor that rotates by `angle` about `axis` and then translates by `translation`.
    #[inline]
    fn from_axis_angle_translation(
        axis: &Unit<Vector3<Self::Scalar>>,
        angle: Self::Scalar,
        translation: &Vector3<Self::Scalar>,
    ) -> Self {
        Self::from_rotation_translation(&UnitQuaternion::from_axis_angle(axis, angle), translation)
    }

    /// A pure translation.
    #[inline]
    fn from_translation(translation: &Vector3<Self::Scalar>) -> Self {
        Self::from_rotation_translation(&UnitQuaternion::identity(), translation)
    }

    /// The rotation part as a quaternion `w + xi + yj + zk` (unit for a unit motor).
    #[inline]
    fn rotation_quaternion(&self) -> Quaternion<Self::Scalar> {
        let c = self.to_canonical();
        Quaternion::new(c[0], c[1], c[2], c[3])
    }

    /// The translation `t` of the motor `T(t) R`.
    #[inline]
    fn translation(&self) -> Vector3<Self::Scalar> {
        canonical::rotation_translation(&self.to_canonical()).1
    }

    /// Rotation matrix and translation.
    #[inline]
    fn to_rotation_translation(&self) -> (Matrix3<Self::Scalar>, Vector3<Self::Scalar>) {
        let (r, t) = canonical::rotation_translation(&self.to_canonical());
        (canonical::rotation_matrix(&r), t)
    }

    /// The 4x4 homogeneous matrix: the same pose for `M` and `-M`.
    #[inline]
    fn to_homogeneous(&self) -> Matrix4<Self::Scalar> {
        let (rot, t) = self.to_rotation_translation();
        let mut h = Matrix4::identity();
        h.fixed_view_mut::<3, 3>(0, 0).copy_from(&rot);
        h.fixed_view_mut::<3, 1>(0, 3).copy_from(&t);
        h
    }

    /// `H⁺(self)`: `coefficients(self * b) = H⁺ coefficients(b)` (DQ Robotics' `hamiplus8`).
    fn left_matrix(&self) -> SMatrix<Self::Scalar, 8, 8> {
        SMatrix::from_columns(&core::array::from_fn::<_, 8, _>(|j| {
            self.compose(&Self::from_coefficients(&Coefficients::ith(j, Self::Scalar::one()))).coefficients()
        }))
    }

    /// `H⁻(self)`: `coefficients(a * self) = H⁻ coefficients(a)` (DQ Robotics' `haminus8`).
    fn right_matrix(&self) -> SMatrix<Self::Scalar, 8, 8> {
        SMatrix::from_columns(&core::array::from_fn::<_, 8, _>(|j| {
            Self::from_coefficients(&Coefficients::ith(j, Self::Scalar::one())).compose(self).coefficients()
        }))
    }

    /// The matrix of the reverse: `coefficients(reverse(a)) = R coefficients(a)`.
    fn reverse_matrix() -> SMatrix<Self::Scalar, 8, 8> {
        SMatrix::from_columns(&core::array::from_fn::<_, 8, _>(|j| {
            Self::from_coefficients(&Coefficients::ith(j, Self::Scalar::one())).reverse().coefficients()
        }))
    }

    /// `self^p = exp(p log self)`.
    #[inline]
    fn pow(&self, p: Self::Scalar, convention: LogConvention) -> Result<Self, AlgebraError> {
        Ok(Self::exp(&(self.log(convention)? * p), convention))
    }

    /// `self^½`: under [`LogConvention::Decoupled`] the midpoint of rotation and translation,
    /// under [`LogConvention::Screw`] the exact square root.
    #[inline]
    fn sqrt(&self, convention: LogConvention) -> Result<Self, AlgebraError> {
        self.pow(lit(0.5), convention)
    }

    /// `+1` or `-1`: the sign that puts `M` in the hemisphere of the identity, where the rotation
    /// angle lies in `[0, π]`. `M` and `-M` are one pose; `M · hemisphere(M)` is the same
    /// motor whichever of the two was given. The scalar part decides; on the equator (a half
    /// turn, scalar part `±0`) the first non-zero bivector coefficient of the rotation does, so
    /// that the rule is exactly sign-invariant there too.
    #[inline]
    fn hemisphere(&self) -> Self::Scalar {
        canonical::hemisphere(&self.to_canonical())
    }

    /// `M` or `-M`, whichever lies in the identity's hemisphere ([`MotorChart::hemisphere`]):
    /// the same pose, with a rotation angle in `[0, π]` (the shortest path).
    #[inline]
    fn with_positive_scalar(&self) -> Self {
        if self.hemisphere() < Self::Scalar::zero() {
            Self::from_canonical(&(-self.to_canonical()))
        } else {
            *self
        }
    }

    /// The nearest unit motor (dual-number normalization `x / |x|`, as DQ Robotics' `normalize`).
    fn normalize(&self) -> Result<Self, AlgebraError> {
        let c = self.to_canonical();
        if c.iter().any(|x| !x.is_finite()) {
            return Err(AlgebraError::NonFinite { operation: "normalize" });
        }
        let r = Vector4::new(c[0], c[1], c[2], c[3]);
        let d = Vector4::new(c[4], c[5], c[6], c[7]);
        let n = r.norm();
        if n <= lit::<Self::Scalar>(f64::MIN_POSITIVE) {
            return Err(AlgebraError::Degenerate { what: "normalize: zero rotation part" });
        }
        let rn = r / n;
        let dn = (d - r * (r.dot(&d) / (n * n))) / n;
        Ok(Self::from_canonical(&SVector::from([rn[0], rn[1], rn[2], rn[3], dn[0], dn[1], dn[2], dn[3]])))
    }

    /// Whether `M M̃ = 1` within `tolerance`.
    fn is_unit(&self, tolerance: Self::Scalar) -> bool {
        let c = self.to_canonical();
        let r = Vector4::new(c[0], c[1], c[2], c[3]);
        let d = Vector4::new(c[4], c[5], c[6], c[7]);
        c.iter().all(|x| x.is_finite())
            && (r.norm_squared() - Self::Scalar::one()).abs() <= tolerance
            && r.dot(&d).abs() <= tolerance
    }

    /// Transforms a point: `M x M̃` read as a position.
    #[inline]
    fn transform_point(&self, x: &Vector3<Self::Scalar>) -> Vector3<Self::Scalar> {
        let (rot, t) = self.to_rotation_translation();
        rot * x + t
    }

    /// The spatial twist `[v; ω]` of a motion whose motor is `self` and whose derivative is
    /// `rate` (`Ṁ`): `ξ = 2 Ṁ M̃`, read in the canonical chart as `ω + ε v`. `ω` is the angular
    /// velocity and `v = ṫ - ω × t` the velocity of the point at the reference frame's origin,
    /// both in the reference frame's axes (Pinocchio's WORLD convention).
    #[inline]
    fn spatial_twist(&self, rate: &Self) -> SVector<Self::Scalar, 6> {
        let xi = rate.compose(&self.reverse()).to_canonical();
        let two = lit::<Self::Scalar>(2.0);
        SVector::<Self::Scalar, 6>::from([xi[5], xi[6], xi[7], xi[1], xi[2], xi[3]]) * two
    }

    /// The inverse of [`MotorChart::spatial_twist`]: the rate `Ṁ = ½ ξ M` of the motion with
    /// spatial twist `[v; ω]` (`ξ = ω + ε v` in the canonical chart).
    #[inline]
    fn rate_from_spatial_twist(&self, twist: &SVector<Self::Scalar, 6>) -> Self {
        let h = lit::<Self::Scalar>(0.5);
        let (z, t) = (Self::Scalar::zero(), twist);
        let xi = Coefficients::from([z, t[3] * h, t[4] * h, t[5] * h, z, t[0] * h, t[1] * h, t[2] * h]);
        Self::from_canonical(&xi).compose(self)
    }

    /// The velocity `ṫ` of the translation of a unit motor with derivative `rate`: with
    /// `x = r + ε d` in the canonical chart, `t = 2 d r̄`, so `ṫ = 2 (ḋ r̄ + d ṙ̄)`. No product with
    /// the reverse and no translation are needed (tasks call it once per Jacobian column).
    #[inline]
    fn translation_rate(&self, rate: &Self) -> Vector3<Self::Scalar> {
        let (x, dx) = (self.to_canonical(), rate.to_canonical());
        let q = |c: &Coefficients<Self::Scalar>, i: usize| Vector4::new(c[i], c[i + 1], c[i + 2], c[i + 3]);
        let conj = |v: Vector4<Self::Scalar>| Vector4::new(v[0], -v[1], -v[2], -v[3]);
        let (r, d, dr, dd) = (q(&x, 0), q(&x, 4), q(&dx, 0), q(&dx, 4));
        let v = (canonical::quat_mul(&dd, &conj(r)) + canonical::quat_mul(&d, &conj(dr))) * lit::<Self::Scalar>(2.0);
        Vector3::new(v[1], v[2], v[3])
    }

    /// The twist `[ṫ; ω]` of the moving frame's origin, in the reference frame's axes
    /// (Pinocchio's LOCAL_WORLD_ALIGNED convention): [`MotorChart::translation_rate`] and the
    /// angular velocity of [`MotorChart::spatial_twist`].
    #[inline]
    fn aligned_twist(&self, rate: &Self) -> SVector<Self::Scalar, 6> {
        let mut xi = self.spatial_twist(rate);
        xi.fixed_rows_mut::<3>(0).copy_from(&self.translation_rate(rate));
        xi
    }

    /// The body twist `[v; ω]` in the moving frame's own axes (Pinocchio's LOCAL convention):
    /// `ξ_b = 2 M̃ Ṁ`.
    #[inline]
    fn body_twist(&self, rate: &Self) -> SVector<Self::Scalar, 6> {
        let xi = self.reverse().compose(rate).to_canonical();
        let two = lit::<Self::Scalar>(2.0);
        SVector::<Self::Scalar, 6>::from([xi[5], xi[6], xi[7], xi[1], xi[2], xi[3]]) * two
    }
}

impl<A: MotorAlgebra> MotorChart for A {}
