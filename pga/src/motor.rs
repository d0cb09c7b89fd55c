//! PGA motors: the even elements of G(3,0,1) that move points, lines and planes.

use crate::generated::motor_gp_motor;
use cdts_algebra::{Chart, Coefficients, MotorAlgebra, Scalar};

/// A PGA motor with coefficients `[1, e12, e13, e23, e01, e02, e03, e0123]`: a rotor part
/// `s + e12, e13, e23` and, through the degenerate `e0`, a translation part and the
/// pseudoscalar. The product is the generated kernel of the even subalgebra: 48 multiplications,
/// as many as the dual quaternions' Hamilton product (the terms with `e0²` vanish).
///
/// The generator of [`MotorAlgebra::exp`] is the bivector
/// `B = b12 e12 + b13 e13 + b23 e23 + b01 e01 + b02 e02 + b03 e03` with `M = exp(B)`: a rotation
/// by θ about the unit axis n through the origin has `(-b23, b13, -b12) = ½θ n`, a translation
/// by t has `(b01, b02, b03) = ½ t`.
///
/// ```
/// use cdts_algebra::{MotorAlgebra, MotorChart};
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

impl<T: Scalar> MotorAlgebra for Motor<T> {
    type Scalar = T;
    const NAME: &'static str = "pga";
    const BASIS: [&'static str; 8] = ["1", "e12", "e13", "e23", "e01", "e02", "e03", "e0123"];
    const GENERATOR_BASIS: [&'static str; 6] = ["e12", "e13", "e23", "e01", "e02", "e03"];
    /// `vec8 = [s, -e23, e13, -e12, e0123, e01, e02, e03]`: the quaternion units are the negated
    /// Euclidean bivectors and the dual unit `ε` is the pseudoscalar `e0123`.
    const CHART: Chart<8> =
        Chart { index: [0, 3, 2, 1, 7, 4, 5, 6], factor: [1.0, -1.0, 1.0, -1.0, 1.0, 1.0, 1.0, 1.0] };
    /// `B` maps to the pure dual quaternion `a + ε b` with `a = (-b23, b13, -b12)`, `b = (b01, b02, b03)`.
    const GENERATOR_CHART: Chart<6> = Chart { index: [2, 1, 0, 3, 4, 5], factor: [-1.0, 1.0, -1.0, 1.0, 1.0, 1.0] };
    /// Generated from the metric (`build.rs`).
    const PRODUCTS: cdts_algebra::sparse::BladeProducts = crate::generated::MOTOR_PRODUCTS;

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

    cdts_algebra::own_exp_log!(
        T,
        crate::exp_log::exp,
        crate::exp_log::exp_with_jacobian,
        crate::exp_log::log,
        crate::exp_log::log_with_jacobian
    );
}
