//! PGA motors: the even elements of G(3,0,1) that move points, lines and planes.

use crate::generated::{motor_gp_motor, motor_gp_rotor_to_translation};
use cdts_algebra::rotor::rotor_part_reverse;
use cdts_algebra::{lit, Chart, Coefficients, MotorAlgebra, RigidMotion, Scalar};
use nalgebra::{SVector, Vector3};

/// A PGA motor with coefficients `[1, e12, e13, e23, e01, e02, e03, e0123]`: a rotor part
/// `s + e12, e13, e23` and, through the degenerate `e0`, a translation part and the
/// pseudoscalar. The product is the generated kernel of the even subalgebra: 48 multiplications,
/// as many as the dual quaternions' Hamilton product (the terms with `e0²` vanish).
///
/// The generator of [`RigidMotion::exp`] is the bivector
/// `B = b12 e12 + b13 e13 + b23 e23 + b01 e01 + b02 e02 + b03 e03` with `M = exp(B)`: a rotation
/// by θ about the unit axis n through the origin has `(-b23, b13, -b12) = ½θ n`, a translation
/// by t has `(b01, b02, b03) = ½ t`.
///
/// ```
/// use cdts_algebra::{MotorAlgebra, MotorChart, RigidMotion};
/// use cdts_pga::Motor;
/// use nalgebra::{UnitQuaternion, Vector3};
///
/// let m = Motor::from_rotation_translation(&UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3), &Vector3::new(1.0, 2.0, 3.0));
/// // M M̃ = 1, and the pose comes back out.
/// assert!((m.compose(&m.reverse()).coefficients() - Motor::identity().coefficients()).amax() < 1e-15);
/// assert!((m.translation() - Vector3::new(1.0, 2.0, 3.0)).amax() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motor<T: Scalar> {
    /// Coefficients `[1, e12, e13, e23, e01, e02, e03, e0123]`.
    pub c: [T; 8],
}

impl<T: Scalar> Motor<T> {
    /// The motor with these coefficients.
    pub fn new(c: [T; 8]) -> Self {
        Motor { c }
    }
}

impl<T: Scalar> RigidMotion for Motor<T> {
    type Scalar = T;
    type Coefficients = Coefficients<T>;
    const NAME: &'static str = "pga";
    const BASIS: &'static [&'static str] = &["1", "e12", "e13", "e23", "e01", "e02", "e03", "e0123"];
    const GENERATOR_BASIS: [&'static str; 6] = ["e12", "e13", "e23", "e01", "e02", "e03"];
    /// `B` maps to the pure dual quaternion `a + ε b` with `a = (-b23, b13, -b12)`, `b = (b01, b02, b03)`.
    const GENERATOR_CHART: Chart<6> = Chart { index: [2, 1, 0, 3, 4, 5], factor: [-1.0, 1.0, -1.0, 1.0, 1.0, 1.0] };

    #[inline(always)]
    fn from_coefficients(c: &Coefficients<T>) -> Self {
        Motor { c: [c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]] }
    }

    #[inline(always)]
    fn coefficients(&self) -> Coefficients<T> {
        Coefficients::from(self.c)
    }

    #[inline(always)]
    fn compose(&self, rhs: &Self) -> Self {
        Motor { c: motor_gp_motor(&self.c, &rhs.c) }
    }

    /// Grade 2 changes sign, grades 0 and 4 do not.
    #[inline(always)]
    fn reverse(&self) -> Self {
        let c = &self.c;
        Motor { c: [c[0], -c[1], -c[2], -c[3], -c[4], -c[5], -c[6], c[7]] }
    }

    /// `t = 2 ⟨M R̃⟩_{e0i}`: the translator `T = M R̃ = 1 + ½ t e0i` (`e0i = e01, e02, e03`).
    #[inline]
    fn translation(&self) -> Vector3<T> {
        Vector3::from(motor_gp_rotor_to_translation(&self.c, &rotor_part_reverse(&self.c))) * lit::<T>(2.0)
    }

    /// `ṫ = 2 (⟨Ṁ R̃⟩ + ⟨M Ṙ̃⟩)_{e0i}`, the derivative of [`RigidMotion::translation`].
    #[inline]
    fn translation_rate(&self, rate: &Self) -> Vector3<T> {
        let moving = motor_gp_rotor_to_translation(&rate.c, &rotor_part_reverse(&self.c));
        let turning = motor_gp_rotor_to_translation(&self.c, &rotor_part_reverse(&rate.c));
        Vector3::new(moving[0] + turning[0], moving[1] + turning[1], moving[2] + turning[2]) * lit::<T>(2.0)
    }

    /// A rotation about `n` has `(-b23, b13, -b12) = ½ θ n`: the quaternion components of the
    /// rule are `(s, -e23, e13, -e12)`.
    #[inline]
    fn hemisphere(&self) -> T {
        cdts_algebra::own::hemisphere_of(self.c[0], -self.c[3], self.c[2], -self.c[1])
    }

    cdts_algebra::own_exp_log!(
        T,
        crate::exp_log::exp,
        crate::exp_log::exp_with_jacobian,
        crate::exp_log::log,
        crate::exp_log::log_with_jacobian
    );

    cdts_algebra::blade_motion!(T);
}

impl<T: Scalar> MotorAlgebra for Motor<T> {
    /// `vec8 = [s, -e23, e13, -e12, e0123, e01, e02, e03]`: the quaternion units are the negated
    /// Euclidean bivectors and the dual unit `ε` is the pseudoscalar `e0123`.
    const CHART: Chart<8> =
        Chart { index: [0, 3, 2, 1, 7, 4, 5, 6], factor: [1.0, -1.0, 1.0, -1.0, 1.0, 1.0, 1.0, 1.0] };
    /// Generated from the metric (`build.rs`).
    const PRODUCTS: cdts_algebra::sparse::BladeProducts = crate::generated::MOTOR_PRODUCTS;

    /// With `M = exp(B)`, `Ṁ M̃ = Ḃ`: `ω = 2 (-b23, b13, -b12)` and `v = 2 (b01, b02, b03)`.
    #[inline]
    fn twist_of(line: &Self) -> SVector<T, 6> {
        let (x, two) = (&line.c, lit::<T>(2.0));
        SVector::<T, 6>::from([two * x[4], two * x[5], two * x[6], -(two * x[3]), two * x[2], -(two * x[1])])
    }
}

/// Time derivatives by dual numbers: the same motor over `a + ε b` scalars.
impl cdts_algebra::Differentiable for Motor<f64> {
    type Dual = Motor<cdts_algebra::Dual>;
    cdts_algebra::blade_rates!();
}
