//! Motors, rotors and translators: the compact even elements of CGA that move things.

use crate::generated::{
    motor_gp_motor, motor_gp_rotor_to_translation, rotor_gp_rotor, translator_gp_rotor, MOTOR_BLADES,
};
use crate::multivector::Multivector;
use cdts_algebra::rotor::rotor_part_reverse;
use cdts_algebra::{lit, Chart, Coefficients, MotorAlgebra, RigidMotion, Scalar};
use nalgebra::{SVector, Vector3};
use std::ops::{Add, Mul, Neg, Sub};

/// A motor `M = T R` with coefficients `[1, e12, e13, e23, e1i, e2i, e3i, e123i]` (pygafro's
/// order). It moves any primitive by the sandwich `M X M̃`. The product touches only the 48
/// non-zero terms of the even subalgebra (a kernel generated from the metric).
///
/// The generator of [`RigidMotion::exp`] is the bivector `B = b12 e12 + b13 e13 + b23 e23 +
/// t1 e1i + t2 e2i + t3 e3i` with `M = exp(-½ B)` (gafro's `MotorGenerator`): a rotation by θ
/// about the unit axis n has `(b23, -b13, b12) = θ n`, a translation has `(t1, t2, t3) = t`.
///
/// ```
/// use cdts_algebra::{LogConvention, MotorAlgebra, MotorChart, RigidMotion};
/// use cdts_cga::{Motor, Point};
/// use nalgebra::{UnitQuaternion, Vector3};
///
/// let m = Motor::from_rotation_translation(
///     &UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3),
///     &Vector3::new(1.0, 2.0, 3.0),
/// );
/// let x = Point::new(&Vector3::new(0.5, 0.0, 0.0));
/// // The sandwich moves the point as the homogeneous matrix does.
/// let moved = m.sandwich_point(&x).position();
/// let expected = m.transform_point(&Vector3::new(0.5, 0.0, 0.0));
/// assert!((moved - expected).norm() < 1e-14);
/// // exp and log invert each other under either convention.
/// let g = m.log(LogConvention::Decoupled).unwrap();
/// assert!((Motor::exp(&g, LogConvention::Decoupled).coefficients() - m.coefficients()).norm() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motor<T: Scalar> {
    /// Coefficients `[1, e12, e13, e23, e1i, e2i, e3i, e123i]`.
    pub c: [T; 8],
}

/// A rotor `R = cos(θ/2) - sin(θ/2)(n1 e23 - n2 e13 + n3 e12)`, coefficients `[1, e12, e13, e23]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rotor<T: Scalar> {
    /// Coefficients `[1, e12, e13, e23]`.
    pub c: [T; 4],
}

/// A translator `T = 1 - ½ t ei`, coefficients `[1, e1i, e2i, e3i]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Translator<T: Scalar> {
    /// Coefficients `[1, e1i, e2i, e3i]`.
    pub c: [T; 4],
}

impl<T: Scalar> Rotor<T> {
    /// The rotation by `angle` about the unit `axis`.
    pub fn from_axis_angle(axis: &nalgebra::Unit<Vector3<T>>, angle: T) -> Self {
        let half = angle * lit::<T>(0.5);
        let (s, c) = half.sin_cos();
        Rotor { c: [c, -s * axis.z, s * axis.y, -s * axis.x] }
    }

    /// The rotor product.
    pub fn compose(&self, rhs: &Self) -> Self {
        Rotor { c: rotor_gp_rotor(&self.c, &rhs.c) }
    }

    /// As a motor.
    pub fn to_motor(&self) -> Motor<T> {
        let z = T::zero();
        Motor { c: [self.c[0], self.c[1], self.c[2], self.c[3], z, z, z, z] }
    }
}

impl<T: Scalar> Translator<T> {
    /// The translation by `t`.
    pub fn new(t: &Vector3<T>) -> Self {
        let h = lit::<T>(-0.5);
        Translator { c: [T::one(), h * t.x, h * t.y, h * t.z] }
    }

    /// The translation vector.
    pub fn translation(&self) -> Vector3<T> {
        let m2 = lit::<T>(-2.0);
        Vector3::new(self.c[1] * m2, self.c[2] * m2, self.c[3] * m2)
    }

    /// `T R`: rotate, then translate.
    pub fn then_after(&self, rotor: &Rotor<T>) -> Motor<T> {
        Motor { c: translator_gp_rotor(&self.c, &rotor.c) }
    }

    /// As a motor.
    pub fn to_motor(&self) -> Motor<T> {
        let z = T::zero();
        Motor { c: [self.c[0], z, z, z, self.c[1], self.c[2], self.c[3], z] }
    }
}

impl<T: Scalar> Motor<T> {
    /// The motor with these coefficients.
    pub fn new(c: [T; 8]) -> Self {
        Motor { c }
    }

    /// Rotation part `R` and translator `T` with `M = T R` (for a unit motor).
    pub fn split(&self) -> (Translator<T>, Rotor<T>) {
        let rotor = Rotor { c: [self.c[0], self.c[1], self.c[2], self.c[3]] };
        (Translator::new(&self.translation()), rotor)
    }

    /// As a general multivector.
    pub fn to_multivector(&self) -> Multivector<T> {
        Multivector::from_blades(&MOTOR_BLADES, &self.c)
    }

    /// The even part of `m` on the motor blades (other blades are dropped).
    pub fn from_multivector(m: &Multivector<T>) -> Self {
        Motor { c: m.to_blades(&MOTOR_BLADES) }
    }
}

const CGA_BASIS: [&str; 8] = ["1", "e12", "e13", "e23", "e1i", "e2i", "e3i", "e123i"];

impl<T: Scalar> RigidMotion for Motor<T> {
    type Scalar = T;
    type Coefficients = Coefficients<T>;
    const NAME: &'static str = "cga";
    const BASIS: &'static [&'static str] = &CGA_BASIS;
    const GENERATOR_BASIS: [&'static str; 6] = ["e12", "e13", "e23", "e1i", "e2i", "e3i"];
    /// `-½ B` maps to the pure dual quaternion `a + ε b`: `a = ½(b23, -b13, b12)`, `b = ½ t`.
    const GENERATOR_CHART: Chart<6> = Chart { index: [2, 1, 0, 3, 4, 5], factor: [0.5, -0.5, 0.5, 0.5, 0.5, 0.5] };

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

    /// `t = -2 ⟨M R̃⟩_{e∞}`: the translator `T = M R̃ = 1 - ½ t e∞` (gafro's `Motor::getTranslator`).
    #[inline]
    fn translation(&self) -> Vector3<T> {
        crate::log::decoupled_translation(&self.c)
    }

    /// `ṫ = -2 (⟨Ṁ R̃⟩ + ⟨M Ṙ̃⟩)_{e∞}`, the derivative of [`RigidMotion::translation`].
    #[inline]
    fn translation_rate(&self, rate: &Self) -> Vector3<T> {
        let moving = motor_gp_rotor_to_translation(&rate.c, &rotor_part_reverse(&self.c));
        let turning = motor_gp_rotor_to_translation(&self.c, &rotor_part_reverse(&rate.c));
        Vector3::new(moving[0] + turning[0], moving[1] + turning[1], moving[2] + turning[2]) * lit::<T>(-2.0)
    }

    /// The rotor `cos ½θ - sin ½θ (n1 e23 - n2 e13 + n3 e12)` rotates about `n`: the quaternion
    /// components of the rule are `(s, -e23, e13, -e12)`.
    #[inline]
    fn hemisphere(&self) -> T {
        cdts_algebra::own::hemisphere_of(self.c[0], -self.c[3], self.c[2], -self.c[1])
    }

    cdts_algebra::own_exp_log!(
        T,
        crate::exp::exp,
        crate::exp::exp_with_jacobian,
        crate::log::log,
        crate::log::log_with_jacobian
    );

    cdts_algebra::blade_motion!(T);
}

impl<T: Scalar> MotorAlgebra for Motor<T> {
    /// `vec8 = [s, -e23, e13, -e12, -e123i, -e1i, -e2i, -e3i]` (CONVENTIONS.md).
    const CHART: Chart<8> =
        Chart { index: [0, 3, 2, 1, 7, 4, 5, 6], factor: [1.0, -1.0, 1.0, -1.0, -1.0, -1.0, -1.0, -1.0] };
    /// Generated from the metric (`build.rs`).
    const PRODUCTS: cdts_algebra::sparse::BladeProducts = crate::generated::MOTOR_PRODUCTS;

    /// With `M = exp(-½ B)`, `Ṁ M̃ = -½ (Φ̇ + v e∞)`: `ω = (b23, -b13, b12)` of `-2 Ṁ M̃`'s rotation
    /// bivector and `v` of its `e1∞, e2∞, e3∞` part.
    #[inline]
    fn twist_of(line: &Self) -> SVector<T, 6> {
        let (x, m2) = (&line.c, lit::<T>(-2.0));
        SVector::<T, 6>::from([m2 * x[4], m2 * x[5], m2 * x[6], m2 * x[3], -(m2 * x[2]), m2 * x[1]])
    }
}

impl<T: Scalar> Mul for Motor<T> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, rhs: Self) -> Self {
        self.compose(&rhs)
    }
}

impl<T: Scalar> Mul<T> for Motor<T> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, s: T) -> Self {
        Motor { c: self.c.map(|x| x * s) }
    }
}

impl<T: Scalar> Add for Motor<T> {
    type Output = Self;
    #[inline(always)]
    fn add(self, rhs: Self) -> Self {
        Motor { c: core::array::from_fn(|i| self.c[i] + rhs.c[i]) }
    }
}

impl<T: Scalar> Sub for Motor<T> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, rhs: Self) -> Self {
        Motor { c: core::array::from_fn(|i| self.c[i] - rhs.c[i]) }
    }
}

impl<T: Scalar> Neg for Motor<T> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Motor { c: self.c.map(|x| -x) }
    }
}

/// Time derivatives by dual numbers: the same motor over `a + ε b` scalars.
impl cdts_algebra::Differentiable for Motor<f64> {
    type Dual = Motor<cdts_algebra::Dual>;
    cdts_algebra::blade_rates!();
}
