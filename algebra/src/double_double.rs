//! A double-double scalar: an unevaluated sum `hi + lo` of two `f64` with about 106 bits of
//! significand (relative precision near 1e-32), for measuring the rounding error of `f64` code by
//! running the same generic code in higher precision.
//!
//! The arithmetic is the classic error-free transformations (Dekker 1971; Knuth's two-sum; the
//! fused multiply-add for the product's error) as in Hida, Li and Bailey's QD library ("Algorithms
//! for quad-double precision floating point arithmetic", 2001). `sqrt` is one Newton step from the
//! `f64` root, `sin`/`cos` Taylor series after reduction by `π/2` in double-double, `atan2` one
//! Newton step on `sin`/`cos` from the `f64` angle, `exp` a reduced Taylor series, `ln` a Newton
//! step on `exp`. The functions the motor algebras call (`+ - * /`, `sqrt`, `sin`, `cos`,
//! `atan2`) are all carried in double-double (errors near 1e-31); `exp` and what derives from it
//! lose a few bits to the squarings (near 1e-29), still thirteen orders below `f64`.
//!
//! ```
//! use cdts_algebra::double_double::DoubleDouble;
//! use nalgebra::ComplexField;
//!
//! let third = DoubleDouble::from(1.0) / DoubleDouble::from(3.0);
//! let back = third * DoubleDouble::from(3.0) - DoubleDouble::from(1.0);
//! assert!(back.hi.abs() < 1e-31);
//! let s = DoubleDouble::from(2.0).sqrt();
//! assert!((s * s - DoubleDouble::from(2.0)).hi.abs() < 1e-31);
//! ```

use approx::{AbsDiffEq, RelativeEq, UlpsEq};
use num_traits::{FromPrimitive, Num, One, Signed, Zero};
use simba::scalar::{ComplexField, RealField, SubsetOf};
use std::cmp::Ordering;
use std::fmt;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign};

/// `hi + lo` with `|lo| ≤ ½ ulp(hi)`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DoubleDouble {
    /// The leading double (the value rounded to `f64`).
    pub hi: f64,
    /// The trailing error term.
    pub lo: f64,
}

const PI: DoubleDouble = DoubleDouble { hi: std::f64::consts::PI, lo: 1.224_646_799_147_353_2e-16 };
const LN_2: DoubleDouble = DoubleDouble { hi: std::f64::consts::LN_2, lo: 2.319_046_813_846_299_6e-17 };
const E: DoubleDouble = DoubleDouble { hi: std::f64::consts::E, lo: 1.445_646_891_729_250_2e-16 };

#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

#[inline]
fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

#[inline]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

impl DoubleDouble {
    /// `hi + lo`, renormalised.
    pub fn new(hi: f64, lo: f64) -> Self {
        let (hi, lo) = quick_two_sum(hi, lo);
        DoubleDouble { hi, lo }
    }

    /// The value rounded to `f64`.
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    fn scaled(self, s: f64) -> Self {
        // Exact for powers of two.
        DoubleDouble { hi: self.hi * s, lo: self.lo * s }
    }

    /// The series `t_0 + t_1 + …` with `t_0 = first` and `t_k = t_{k-1} · step / denominator(k)`,
    /// summed until a term is below `1e-34` of the sum: the shared loop of `sin`, `cos` and `exp`.
    fn series(first: Self, step: Self, denominator: impl Fn(u32) -> f64) -> Self {
        let (mut term, mut sum) = (first, first);
        for k in 1..60 {
            term = term * step / DoubleDouble::from(denominator(k));
            sum += term;
            if term.hi.abs() <= 1e-34 * sum.hi.abs().max(f64::MIN_POSITIVE) {
                break;
            }
        }
        sum
    }

    /// `(sin r, cos r)` for `|r| ≤ π/4`.
    fn sin_cos_reduced(r: Self) -> (Self, Self) {
        let r2 = -(r * r);
        let sin = Self::series(r, r2, |k| f64::from((2 * k) * (2 * k + 1)));
        let cos = Self::series(Self::one(), r2, |k| f64::from((2 * k - 1) * (2 * k)));
        (sin, cos)
    }

    fn exp_dd(self) -> Self {
        if self.hi > 709.0 {
            return DoubleDouble::from(f64::INFINITY);
        }
        if self.hi < -745.0 {
            return Self::zero();
        }
        // x = k ln 2 + r, r / 2⁸ into the series, then squared back eight times.
        let k = (self.hi / LN_2.hi).round();
        let r = (self - LN_2 * DoubleDouble::from(k)).scaled(1.0 / 256.0);
        let mut e = Self::series(Self::one(), r, f64::from);
        for _ in 0..8 {
            e = e * e;
        }
        e.scaled(2f64.powi(k as i32))
    }
}

impl From<f64> for DoubleDouble {
    fn from(x: f64) -> Self {
        DoubleDouble { hi: x, lo: 0.0 }
    }
}

impl fmt::Display for DoubleDouble {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:e} + {:e}", self.hi, self.lo)
    }
}

impl PartialOrd for DoubleDouble {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        match self.hi.partial_cmp(&other.hi) {
            Some(Ordering::Equal) => self.lo.partial_cmp(&other.lo),
            o => o,
        }
    }
}

impl Add for DoubleDouble {
    type Output = Self;
    #[inline]
    fn add(self, b: Self) -> Self {
        let (s, e) = two_sum(self.hi, b.hi);
        let (t, f) = two_sum(self.lo, b.lo);
        let (s, e) = quick_two_sum(s, e + t);
        let (hi, lo) = quick_two_sum(s, e + f);
        DoubleDouble { hi, lo }
    }
}

impl Neg for DoubleDouble {
    type Output = Self;
    fn neg(self) -> Self {
        DoubleDouble { hi: -self.hi, lo: -self.lo }
    }
}

impl Sub for DoubleDouble {
    type Output = Self;
    // Subtraction is the addition of the negation.
    #[allow(clippy::suspicious_arithmetic_impl)]
    fn sub(self, b: Self) -> Self {
        self + -b
    }
}

impl Mul for DoubleDouble {
    type Output = Self;
    #[inline]
    fn mul(self, b: Self) -> Self {
        let (p, e) = two_prod(self.hi, b.hi);
        let (hi, lo) = quick_two_sum(p, e + (self.hi * b.lo + self.lo * b.hi));
        DoubleDouble { hi, lo }
    }
}

impl Div for DoubleDouble {
    type Output = Self;
    // Long division: three f64 quotients, each correcting the remainder of the last.
    #[allow(clippy::suspicious_arithmetic_impl)]
    fn div(self, b: Self) -> Self {
        let q1 = self.hi / b.hi;
        if !q1.is_finite() {
            return DoubleDouble::from(q1);
        }
        let r = self - b * DoubleDouble::from(q1);
        let q2 = r.hi / b.hi;
        let r = r - b * DoubleDouble::from(q2);
        let q3 = r.hi / b.hi;
        DoubleDouble::new(q1, q2) + DoubleDouble::from(q3)
    }
}

impl Rem for DoubleDouble {
    type Output = Self;
    fn rem(self, b: Self) -> Self {
        self - b * (self / b).trunc()
    }
}

macro_rules! assign {
    ($($tr:ident $f:ident $op:tt),*) => {
        $(impl $tr for DoubleDouble {
            fn $f(&mut self, b: Self) {
                *self = *self $op b;
            }
        })*
    };
}
assign!(AddAssign add_assign +, SubAssign sub_assign -, MulAssign mul_assign *, DivAssign div_assign /, RemAssign rem_assign %);

impl Zero for DoubleDouble {
    fn zero() -> Self {
        DoubleDouble::from(0.0)
    }
    fn is_zero(&self) -> bool {
        self.hi == 0.0
    }
}

impl One for DoubleDouble {
    fn one() -> Self {
        DoubleDouble::from(1.0)
    }
}

impl Num for DoubleDouble {
    type FromStrRadixErr = <f64 as Num>::FromStrRadixErr;
    fn from_str_radix(s: &str, radix: u32) -> Result<Self, Self::FromStrRadixErr> {
        f64::from_str_radix(s, radix).map(DoubleDouble::from)
    }
}

impl Signed for DoubleDouble {
    fn abs(&self) -> Self {
        if self.hi < 0.0 {
            -*self
        } else {
            *self
        }
    }
    fn abs_sub(&self, other: &Self) -> Self {
        if *self > *other {
            *self - *other
        } else {
            Self::zero()
        }
    }
    fn signum(&self) -> Self {
        DoubleDouble::from(self.hi.signum())
    }
    fn is_positive(&self) -> bool {
        self.hi > 0.0
    }
    fn is_negative(&self) -> bool {
        self.hi < 0.0
    }
}

impl FromPrimitive for DoubleDouble {
    fn from_i64(n: i64) -> Option<Self> {
        let hi = n as f64;
        Some(DoubleDouble::new(hi, (n - hi as i64) as f64))
    }
    fn from_u64(n: u64) -> Option<Self> {
        let hi = n as f64;
        Some(DoubleDouble::new(hi, (n as i128 - hi as i128) as f64))
    }
    fn from_f64(n: f64) -> Option<Self> {
        Some(DoubleDouble::from(n))
    }
}

impl AbsDiffEq for DoubleDouble {
    type Epsilon = DoubleDouble;
    fn default_epsilon() -> Self {
        DoubleDouble::from(1e-32)
    }
    fn abs_diff_eq(&self, other: &Self, epsilon: Self) -> bool {
        Signed::abs(&(*self - *other)) <= epsilon
    }
}

impl RelativeEq for DoubleDouble {
    fn default_max_relative() -> Self {
        DoubleDouble::from(1e-32)
    }
    fn relative_eq(&self, other: &Self, epsilon: Self, max_relative: Self) -> bool {
        let d = Signed::abs(&(*self - *other));
        let largest = RealField::max(Signed::abs(self), Signed::abs(other));
        d <= epsilon || d <= largest * max_relative
    }
}

impl UlpsEq for DoubleDouble {
    fn default_max_ulps() -> u32 {
        4
    }
    fn ulps_eq(&self, other: &Self, epsilon: Self, _: u32) -> bool {
        self.relative_eq(other, epsilon, Self::default_max_relative())
    }
}

crate::scalar::single_lane_scalar!(DoubleDouble);

impl SubsetOf<DoubleDouble> for f64 {
    fn to_superset(&self) -> DoubleDouble {
        DoubleDouble::from(*self)
    }
    fn from_superset_unchecked(element: &DoubleDouble) -> Self {
        element.to_f64()
    }
    fn is_in_subset(_: &DoubleDouble) -> bool {
        true
    }
}

impl SubsetOf<DoubleDouble> for f32 {
    fn to_superset(&self) -> DoubleDouble {
        DoubleDouble::from(f64::from(*self))
    }
    fn from_superset_unchecked(element: &DoubleDouble) -> Self {
        element.to_f64() as f32
    }
    fn is_in_subset(_: &DoubleDouble) -> bool {
        true
    }
}

/// A function of the rounded value (sign and rounding: no precision to keep beyond `hi`'s).
macro_rules! rounded {
    ($($f:ident),*) => {
        $(fn $f(self) -> Self {
            let hi = self.hi.$f();
            if hi == self.hi {
                // `hi` is already integral: round the tail.
                DoubleDouble::new(hi, self.lo.$f())
            } else {
                DoubleDouble::from(hi)
            }
        })*
    };
}

impl ComplexField for DoubleDouble {
    type RealField = DoubleDouble;

    fn from_real(re: Self) -> Self {
        re
    }
    fn real(self) -> Self {
        self
    }
    fn imaginary(self) -> Self {
        Self::zero()
    }
    fn modulus(self) -> Self {
        Signed::abs(&self)
    }
    fn modulus_squared(self) -> Self {
        self * self
    }
    fn argument(self) -> Self {
        if self.hi >= 0.0 {
            Self::zero()
        } else {
            PI
        }
    }
    fn norm1(self) -> Self {
        Signed::abs(&self)
    }
    fn scale(self, factor: Self) -> Self {
        self * factor
    }
    fn unscale(self, factor: Self) -> Self {
        self / factor
    }
    fn mul_add(self, a: Self, b: Self) -> Self {
        self * a + b
    }
    fn abs(self) -> Self {
        Signed::abs(&self)
    }
    fn hypot(self, other: Self) -> Self {
        (self * self + other * other).sqrt()
    }
    fn recip(self) -> Self {
        Self::one() / self
    }
    fn conjugate(self) -> Self {
        self
    }
    fn sqrt(self) -> Self {
        if self.hi <= 0.0 || !self.hi.is_finite() {
            return DoubleDouble::from(self.hi.sqrt());
        }
        // One Newton step from the f64 root (Karp's trick): y + (a - y²) / 2y.
        let x = 1.0 / self.hi.sqrt();
        let y = DoubleDouble::from(self.hi * x);
        y + DoubleDouble::from((self - y * y).hi * x * 0.5)
    }
    fn try_sqrt(self) -> Option<Self> {
        (self.hi >= 0.0).then(|| self.sqrt())
    }
    fn sin_cos(self) -> (Self, Self) {
        if !self.hi.is_finite() {
            return (DoubleDouble::from(f64::NAN), DoubleDouble::from(f64::NAN));
        }
        // x = k π/2 + r, |r| ≤ π/4, in double-double (exact enough for |x| far below 2⁵⁰).
        let half_pi = PI.scaled(0.5);
        let k = (self.hi / half_pi.hi).round();
        let r = self - half_pi * DoubleDouble::from(k);
        let (s, c) = Self::sin_cos_reduced(r);
        match (k as i64).rem_euclid(4) {
            0 => (s, c),
            1 => (c, -s),
            2 => (-s, -c),
            _ => (-c, s),
        }
    }
    fn sin(self) -> Self {
        self.sin_cos().0
    }
    fn cos(self) -> Self {
        self.sin_cos().1
    }
    fn tan(self) -> Self {
        let (s, c) = self.sin_cos();
        s / c
    }
    fn asin(self) -> Self {
        self.atan2((Self::one() - self * self).sqrt())
    }
    fn acos(self) -> Self {
        (Self::one() - self * self).sqrt().atan2(self)
    }
    fn atan(self) -> Self {
        self.atan2(Self::one())
    }
    fn exp(self) -> Self {
        self.exp_dd()
    }
    fn exp2(self) -> Self {
        (self * LN_2).exp_dd()
    }
    fn exp_m1(self) -> Self {
        self.exp_dd() - Self::one()
    }
    fn ln(self) -> Self {
        if self.hi <= 0.0 || !self.hi.is_finite() {
            return DoubleDouble::from(self.hi.ln());
        }
        // Newton on exp: y + x e^{-y} - 1 from the f64 logarithm.
        let y = DoubleDouble::from(self.hi.ln());
        y + self * (-y).exp_dd() - Self::one()
    }
    fn ln_1p(self) -> Self {
        (self + Self::one()).ln()
    }
    fn log(self, base: Self) -> Self {
        self.ln() / base.ln()
    }
    fn log2(self) -> Self {
        self.ln() / LN_2
    }
    fn log10(self) -> Self {
        self.ln() / DoubleDouble::from(10.0).ln()
    }
    fn cbrt(self) -> Self {
        if self.hi == 0.0 {
            return self;
        }
        let y = DoubleDouble::from(self.hi.cbrt());
        // One Newton step on y³ = x.
        y - (y * y * y - self) / (DoubleDouble::from(3.0) * y * y)
    }
    fn sinh(self) -> Self {
        let e = self.exp_dd();
        (e - e.recip()).scaled(0.5)
    }
    fn cosh(self) -> Self {
        let e = self.exp_dd();
        (e + e.recip()).scaled(0.5)
    }
    fn tanh(self) -> Self {
        self.sinh() / self.cosh()
    }
    fn asinh(self) -> Self {
        (self + (self * self + Self::one()).sqrt()).ln()
    }
    fn acosh(self) -> Self {
        (self + (self * self - Self::one()).sqrt()).ln()
    }
    fn atanh(self) -> Self {
        ((Self::one() + self) / (Self::one() - self)).ln().scaled(0.5)
    }
    fn powi(self, n: i32) -> Self {
        let mut out = Self::one();
        for _ in 0..n.unsigned_abs() {
            out *= self;
        }
        if n < 0 {
            out.recip()
        } else {
            out
        }
    }
    fn powf(self, n: Self) -> Self {
        (self.ln() * n).exp_dd()
    }
    fn powc(self, n: Self) -> Self {
        self.powf(n)
    }
    fn is_finite(&self) -> bool {
        self.hi.is_finite() && self.lo.is_finite()
    }
    rounded!(floor, ceil, round, trunc);
    fn fract(self) -> Self {
        self - self.trunc()
    }
}

impl RealField for DoubleDouble {
    fn is_sign_positive(&self) -> bool {
        self.hi.is_sign_positive()
    }
    fn is_sign_negative(&self) -> bool {
        self.hi.is_sign_negative()
    }
    fn copysign(self, sign: Self) -> Self {
        if self.hi.is_sign_negative() == sign.hi.is_sign_negative() {
            self
        } else {
            -self
        }
    }
    fn max(self, other: Self) -> Self {
        if self >= other {
            self
        } else {
            other
        }
    }
    fn min(self, other: Self) -> Self {
        if self <= other {
            self
        } else {
            other
        }
    }
    fn clamp(self, min: Self, max: Self) -> Self {
        RealField::min(RealField::max(self, min), max)
    }
    fn atan2(self, x: Self) -> Self {
        let y = self;
        let z = DoubleDouble::from(y.hi.atan2(x.hi));
        if !z.hi.is_finite() || (y.hi == 0.0 && x.hi == 0.0) {
            return z;
        }
        // One Newton step on the angle of (x, y): z + (y cos z - x sin z) / (x cos z + y sin z).
        let (s, c) = z.sin_cos();
        z + (y * c - x * s) / (x * c + y * s)
    }
    fn min_value() -> Option<Self> {
        Some(DoubleDouble::from(f64::MIN))
    }
    fn max_value() -> Option<Self> {
        Some(DoubleDouble::from(f64::MAX))
    }
    fn pi() -> Self {
        PI
    }
    fn two_pi() -> Self {
        PI.scaled(2.0)
    }
    fn frac_pi_2() -> Self {
        PI.scaled(0.5)
    }
    fn frac_pi_3() -> Self {
        PI / DoubleDouble::from(3.0)
    }
    fn frac_pi_4() -> Self {
        PI.scaled(0.25)
    }
    fn frac_pi_6() -> Self {
        PI / DoubleDouble::from(6.0)
    }
    fn frac_pi_8() -> Self {
        PI.scaled(0.125)
    }
    fn frac_1_pi() -> Self {
        PI.recip()
    }
    fn frac_2_pi() -> Self {
        PI.scaled(0.5).recip()
    }
    fn frac_2_sqrt_pi() -> Self {
        DoubleDouble::from(2.0) / PI.sqrt()
    }
    fn e() -> Self {
        E
    }
    fn log2_e() -> Self {
        LN_2.recip()
    }
    fn log10_e() -> Self {
        DoubleDouble::from(10.0).ln().recip()
    }
    fn ln_2() -> Self {
        LN_2
    }
    fn ln_10() -> Self {
        DoubleDouble::from(10.0).ln()
    }
}

impl crate::Scalar for DoubleDouble {}

#[cfg(test)]
mod tests {
    use super::*;

    fn dd(x: f64) -> DoubleDouble {
        DoubleDouble::from(x)
    }

    #[test]
    fn trig_identities_hold_to_double_double_precision() {
        for x in [1e-9, 0.3, 0.785, 1.2, 2.9, 3.1, -5.0, 9.7] {
            let (s, c) = dd(x).sin_cos();
            assert!((s * s + c * c - dd(1.0)).hi.abs() < 1e-30, "{x}");
            // The leading part is the correctly rounded f64 (to within an ulp).
            assert!((s.hi - x.sin()).abs() <= 2.0 * f64::EPSILON * x.sin().abs().max(1e-300), "{x}");
            let back = s.atan2(c);
            let wrapped = (dd(x) - back) / (PI.scaled(2.0));
            assert!((wrapped - wrapped.round()).hi.abs() < 1e-30, "{x}");
        }
    }

    #[test]
    fn sin_of_pi_is_the_tail_of_pi() {
        // sin(fl(π)) = π - fl(π) to first order: double-double sees the tail that f64 rounds off.
        let s = dd(std::f64::consts::PI).sin();
        assert!((s.hi - 1.224_646_799_147_353_2e-16).abs() < 1e-31);
    }

    #[test]
    fn exp_and_ln_are_inverse() {
        for x in [-3.0, -1e-6, 0.0, 0.5, 2.0, 20.0] {
            let back = dd(x).exp().ln();
            // The eight squarings of the reduced exp cost a few bits: 1e-28, still 1e12 below f64.
            assert!((back - dd(x)).hi.abs() < 1e-28 * x.abs().max(1.0), "{x}");
        }
        assert!((dd(1.0).exp() - E).hi.abs() < 1e-28);
    }

    #[test]
    fn division_and_sqrt_round_trip() {
        for x in [1e-8, 0.1, 2.0, 7.0, 1e8] {
            let r = dd(x).sqrt();
            assert!(((r * r - dd(x)) / dd(x)).hi.abs() < 1e-31, "{x}");
            let q = dd(1.0) / dd(x);
            assert!((q * dd(x) - dd(1.0)).hi.abs() < 1e-31, "{x}");
        }
    }
}

#[cfg(test)]
mod tolerance {
    use crate::canonical::unit_tolerance;
    use crate::double_double::DoubleDouble;

    #[test]
    fn the_unit_check_scales_with_the_scalar_only_where_it_is_coarser() {
        assert_eq!(unit_tolerance::<f64>(), 1e-6);
        assert_eq!(unit_tolerance::<DoubleDouble>(), 1e-6);
        let f32_tolerance = unit_tolerance::<f32>();
        assert!(f32_tolerance > 1e-4 && f32_tolerance < 2e-4, "{f32_tolerance}");
    }
}
