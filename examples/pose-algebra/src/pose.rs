//! [`Pose`]: a unit quaternion and a translation, with the group operations, their rates, the
//! chart onto the unit dual quaternion and the twists, each in these terms.

use cdts_algebra::canonical::unit_tolerance;
use cdts_algebra::own::hemisphere_of;
use cdts_algebra::{lit, AlgebraError, Chart, Coefficients, Generator, LogConvention, RigidMotion, Scalar};
use nalgebra::{Quaternion, SVector, Vector3};

/// A rigid motion `x ↦ q x q̃ + t`: the rotation as a unit quaternion `q = w + x i + y j + z k`,
/// then the translation `t`. Coefficients `[w, x, y, z, tx, ty, tz]`. `q` and `-q` are one pose
/// (the double cover); a rate (a column of an analytic Jacobian) is a `Pose` whose quaternion is
/// not unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose<T: Scalar> {
    /// The rotation `q`.
    pub rotation: Quaternion<T>,
    /// The translation `t`.
    pub translation: Vector3<T>,
}

/// `q v q̃` as a vector: the rotation of `v` for a unit `q`, bilinear in `q`.
#[inline]
pub(crate) fn sandwich<T: Scalar>(q: &Quaternion<T>, v: &Vector3<T>) -> Vector3<T> {
    (q * Quaternion::from_imag(*v) * q.conjugate()).imag()
}

/// The rate of `q v q̃` when `q` moves at `dq`: `dq v q̃ + q v dq̃`.
#[inline]
fn sandwich_rate<T: Scalar>(q: &Quaternion<T>, dq: &Quaternion<T>, v: &Vector3<T>) -> Vector3<T> {
    let p = Quaternion::from_imag(*v);
    (dq * p * q.conjugate() + q * p * dq.conjugate()).imag()
}

impl<T: Scalar> Pose<T> {
    /// The pose with these parts.
    pub fn new(rotation: Quaternion<T>, translation: Vector3<T>) -> Self {
        Pose { rotation, translation }
    }

    fn with(rotation: Quaternion<T>, translation: Vector3<T>) -> Self {
        Pose { rotation, translation }
    }
}

impl<T: Scalar> RigidMotion for Pose<T> {
    type Scalar = T;
    type Coefficients = SVector<T, 7>;
    const NAME: &'static str = "pose";
    const BASIS: &'static [&'static str] = &["w", "x", "y", "z", "tx", "ty", "tz"];
    const GENERATOR_BASIS: [&'static str; 6] = ["φx", "φy", "φz", "ρx", "ρy", "ρz"];
    /// The generator `[φ; ρ]` (rotation vector; translation, or the screw's `ρ` with
    /// `t = V(φ) ρ`) is twice the canonical `[a; b]`.
    const GENERATOR_CHART: Chart<6> = Chart { index: [0, 1, 2, 3, 4, 5], factor: [0.5; 6] };

    #[inline]
    fn from_coefficients(c: &SVector<T, 7>) -> Self {
        Pose::with(Quaternion::new(c[0], c[1], c[2], c[3]), Vector3::new(c[4], c[5], c[6]))
    }

    #[inline]
    fn coefficients(&self) -> SVector<T, 7> {
        let (q, t) = (&self.rotation, &self.translation);
        SVector::<T, 7>::from([q.w, q.i, q.j, q.k, t.x, t.y, t.z])
    }

    /// `(q1 q2, t1 + q1 t2 q̃1)`.
    #[inline]
    fn compose(&self, rhs: &Self) -> Self {
        Pose::with(self.rotation * rhs.rotation, self.translation + sandwich(&self.rotation, &rhs.translation))
    }

    /// `(q̃, -q̃ t q)`.
    #[inline]
    fn reverse(&self) -> Self {
        let r = self.rotation.conjugate();
        Pose::with(r, -sandwich(&r, &self.translation))
    }

    /// `q + ε ½ t q`.
    fn to_canonical(&self) -> Coefficients<T> {
        let d = Quaternion::from_imag(self.translation) * self.rotation * lit::<T>(0.5);
        let q = &self.rotation;
        Coefficients::from([q.w, q.i, q.j, q.k, d.w, d.i, d.j, d.k])
    }

    /// `q = r`, `t = 2 d r̃`.
    fn from_canonical(c: &Coefficients<T>) -> Self {
        let (r, d) = (Quaternion::new(c[0], c[1], c[2], c[3]), Quaternion::new(c[4], c[5], c[6], c[7]));
        Pose::with(r, (d * r.conjugate()).imag() * lit::<T>(2.0))
    }

    /// `ṙ = q̇`, `ḋ = ½ (ṫ q + t q̇)`.
    fn canonical_rate(&self, rate: &Self) -> Coefficients<T> {
        let half = lit::<T>(0.5);
        let d = (Quaternion::from_imag(rate.translation) * self.rotation
            + Quaternion::from_imag(self.translation) * rate.rotation)
            * half;
        let q = &rate.rotation;
        Coefficients::from([q.w, q.i, q.j, q.k, d.w, d.i, d.j, d.k])
    }

    /// `q̇ = ṙ`, `ṫ = 2 (ḋ r̃ + d ṙ̃)` at this pose's `r = q`, `d = ½ t q`.
    fn own_rate(&self, c: &Coefficients<T>) -> Self {
        let (dr, dd) = (Quaternion::new(c[0], c[1], c[2], c[3]), Quaternion::new(c[4], c[5], c[6], c[7]));
        let d = Quaternion::from_imag(self.translation) * self.rotation * lit::<T>(0.5);
        Pose::with(dr, (dd * self.rotation.conjugate() + d * dr.conjugate()).imag() * lit::<T>(2.0))
    }

    /// `(q̇1 q2, ṫ1 + q̇1 t2 q̃1 + q1 t2 q̇̃1)`.
    fn compose_moving_left(&self, rate: &Self, rhs: &Self) -> Self {
        let t = rate.translation + sandwich_rate(&self.rotation, &rate.rotation, &rhs.translation);
        Pose::with(rate.rotation * rhs.rotation, t)
    }

    /// `(q1 q̇2, q1 ṫ2 q̃1)`.
    fn compose_moving_right(&self, _rhs: &Self, rate: &Self) -> Self {
        Pose::with(self.rotation * rate.rotation, sandwich(&self.rotation, &rate.translation))
    }

    /// `(q̇̃, -(q̇̃ t q + q̃ ṫ q + q̃ t q̇))`.
    fn reverse_rate(&self, rate: &Self) -> Self {
        let (r, dr) = (self.rotation.conjugate(), rate.rotation.conjugate());
        Pose::with(dr, -(sandwich_rate(&r, &dr, &self.translation) + sandwich(&r, &rate.translation)))
    }

    /// `(-q, t)`: the other quaternion of the same pose.
    fn antipode(&self) -> Self {
        Pose::with(-self.rotation, self.translation)
    }

    /// `(-q̇, ṫ)`.
    fn antipode_rate(&self, rate: &Self) -> Self {
        Pose::with(-rate.rotation, rate.translation)
    }

    fn translation(&self) -> Vector3<T> {
        self.translation
    }

    fn translation_rate(&self, rate: &Self) -> Vector3<T> {
        rate.translation
    }

    fn rotate(&self, v: &Vector3<T>) -> Vector3<T> {
        sandwich(&self.rotation, v)
    }

    fn hemisphere(&self) -> T {
        let q = &self.rotation;
        hemisphere_of(q.w, q.i, q.j, q.k)
    }

    /// Finite, `| |q|² - 1 |` within the unit tolerance, and not a full turn (`q = -1`, where the
    /// rotation vector is not unique).
    fn check_loggable(&self, operation: &'static str) -> Result<(), AlgebraError> {
        if self.coefficients().iter().any(|x| !x.is_finite()) {
            return Err(AlgebraError::NonFinite { operation });
        }
        let (deviation, tolerance) = ((self.rotation.norm_squared() - T::one()).abs(), unit_tolerance::<T>());
        if deviation > lit::<T>(tolerance) {
            let deviation = cdts_algebra::to_f64(deviation);
            return Err(AlgebraError::NotUnit { operation, deviation, tolerance });
        }
        let q = &self.rotation;
        if q.w < T::zero() && q.imag().norm() <= lit::<T>(1e-12) * (-q.w) {
            return Err(AlgebraError::FullTurn { operation });
        }
        Ok(())
    }

    fn is_unit(&self, tolerance: T) -> bool {
        self.coefficients().iter().all(|x| x.is_finite())
            && (self.rotation.norm_squared() - T::one()).abs() <= tolerance
    }

    /// `ω = 2 q̇ q̃`, `v = ṫ - ω × t`.
    fn spatial_twist(&self, rate: &Self) -> SVector<T, 6> {
        let w = (rate.rotation * self.rotation.conjugate()).imag() * lit::<T>(2.0);
        let v = rate.translation - w.cross(&self.translation);
        SVector::<T, 6>::from([v.x, v.y, v.z, w.x, w.y, w.z])
    }

    /// `ω = 2 q̃ q̇`, `v = q̃ ṫ q`.
    fn body_twist(&self, rate: &Self) -> SVector<T, 6> {
        let w = (self.rotation.conjugate() * rate.rotation).imag() * lit::<T>(2.0);
        let v = sandwich(&self.rotation.conjugate(), &rate.translation);
        SVector::<T, 6>::from([v.x, v.y, v.z, w.x, w.y, w.z])
    }

    fn exp(g: &Generator<T>, convention: LogConvention) -> Self {
        crate::exp_log::exp(g, convention)
    }

    fn exp_with_jacobian(g: &Generator<T>, convention: LogConvention) -> (Self, nalgebra::SMatrix<T, 7, 6>) {
        crate::exp_log::exp_with_jacobian(g, convention)
    }

    fn log(&self, convention: LogConvention) -> Result<Generator<T>, AlgebraError> {
        self.check_loggable("log")?;
        Ok(crate::exp_log::log(self, convention))
    }

    fn log_with_jacobian_unchecked(&self, convention: LogConvention) -> (Generator<T>, nalgebra::SMatrix<T, 6, 7>) {
        crate::exp_log::log_with_jacobian(self, convention)
    }
}

/// The kinematics pass composed from the pose's own product, exp and their rates.
impl<T: Scalar> cdts_core::kinematics::OwnKinematics for Pose<T> {
    type Arm = cdts_core::kinematics::ComposedArm<Self>;
}
