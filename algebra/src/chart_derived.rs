//! [`MotorChart`]: what every [`RigidMotion`] gets through its chart, written once for all of
//! them — the identity, conversions from and to rotations, translations and homogeneous
//! matrices, powers, the hemisphere and normalization; and [`BladeMatrices`]: the multiplication
//! matrices of an 8-blade [`MotorAlgebra`] and the rate of a twist. None of it is a
//! representation's own operation: each reads or writes the canonical coefficients
//! ([`RigidMotion::to_canonical`]) or composes the representation's own product, exp and log.
//! The blanket implementations below are the only ones, so no representation can replace these
//! with its own.

use crate::canonical;
use crate::error::AlgebraError;
use crate::motor::{Coefficients, MotorAlgebra, RigidMotion};
use crate::scalar::lit;
use crate::LogConvention;
use nalgebra::ComplexField;
use nalgebra::{Matrix3, Matrix4, Quaternion, SMatrix, SVector, Unit, UnitQuaternion, Vector3, Vector4};
use num_traits::{One, Zero};

/// The chart-derived operations of every [`RigidMotion`] (module documentation).
pub trait MotorChart: RigidMotion {
    /// The identity motor.
    #[inline]
    fn identity() -> Self {
        let mut c = SVector::<Self::Scalar, 8>::zeros();
        c[0] = Self::Scalar::one();
        Self::from_canonical(&c)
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

    /// `M` or `-M`, whichever lies in the identity's hemisphere ([`RigidMotion::hemisphere`]):
    /// the same pose, with a rotation angle in `[0, π]` (the shortest path).
    #[inline]
    fn with_positive_scalar(&self) -> Self {
        if self.hemisphere() < Self::Scalar::zero() {
            self.antipode()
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

    /// Transforms a point: `M x M̃` read as a position.
    #[inline]
    fn transform_point(&self, x: &Vector3<Self::Scalar>) -> Vector3<Self::Scalar> {
        let (rot, t) = self.to_rotation_translation();
        rot * x + t
    }
}

impl<A: RigidMotion> MotorChart for A {}

/// The multiplication matrices of an 8-blade [`MotorAlgebra`], from its blade table, and the rate
/// of a twist through its chart (module documentation).
pub trait BladeMatrices: MotorAlgebra {
    /// `H⁺(self)`: `coefficients(self * b) = H⁺ coefficients(b)` (DQ Robotics' `hamiplus8`),
    /// from the algebra's own blade table.
    fn left_matrix(&self) -> SMatrix<Self::Scalar, 8, 8> {
        crate::own::left_matrix(self)
    }

    /// `H⁻(self)`: `coefficients(a * self) = H⁻ coefficients(a)` (DQ Robotics' `haminus8`), from
    /// the algebra's own blade table.
    fn right_matrix(&self) -> SMatrix<Self::Scalar, 8, 8> {
        crate::own::right_matrix(self)
    }

    /// The matrix of the reverse: `coefficients(reverse(a)) = R coefficients(a)`.
    fn reverse_matrix() -> SMatrix<Self::Scalar, 8, 8> {
        SMatrix::from_columns(&core::array::from_fn::<_, 8, _>(|j| {
            Self::from_coefficients(&Coefficients::ith(j, Self::Scalar::one())).reverse().coefficients()
        }))
    }

    /// The inverse of [`RigidMotion::spatial_twist`]: the rate `Ṁ = ½ ξ M` of the motion with
    /// spatial twist `[v; ω]` (`ξ = ω + ε v` in the canonical chart).
    #[inline]
    fn rate_from_spatial_twist(&self, twist: &SVector<Self::Scalar, 6>) -> Self {
        let h = lit::<Self::Scalar>(0.5);
        let (z, t) = (Self::Scalar::zero(), twist);
        let xi = Coefficients::from([z, t[3] * h, t[4] * h, t[5] * h, z, t[0] * h, t[1] * h, t[2] * h]);
        Self::from_canonical(&xi).compose(self)
    }
}

impl<A: MotorAlgebra> BladeMatrices for A {}
