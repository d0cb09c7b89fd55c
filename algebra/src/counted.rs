//! An instrumented scalar: `f64` that counts the arithmetic it does, so that operation counts of
//! any code generic over [`crate::Scalar`] are measured by running it, never written by hand.
//!
//! [`Counted`] behaves exactly as `f64` (same values, bit for bit) and adds one to a thread-local
//! counter per operation: multiplications, additions (and subtractions), divisions, square roots
//! and transcendental calls (trigonometric, inverse trigonometric, exp, log). [`count`] runs a
//! closure and returns what it did.
//!
//! ```
//! use cdts_algebra::counted::{count, Counted};
//! use nalgebra::ComplexField;
//!
//! let (x, ops) = count(|| Counted(2.0) * Counted(3.0) + Counted(1.0).sqrt());
//! assert_eq!(x.0, 7.0);
//! assert_eq!((ops.mul, ops.add, ops.sqrt), (1, 1, 1));
//! ```

use approx::{AbsDiffEq, RelativeEq, UlpsEq};
use num_traits::{FromPrimitive, Num, One, Signed, Zero};
use simba::scalar::{ComplexField, RealField, SubsetOf};
use std::cell::Cell;
use std::fmt;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign};

/// Operation counts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Ops {
    /// Multiplications.
    pub mul: u64,
    /// Additions and subtractions.
    pub add: u64,
    /// Divisions (and reciprocals).
    pub div: u64,
    /// Square roots.
    pub sqrt: u64,
    /// Trigonometric, inverse trigonometric, exponential and logarithmic calls.
    pub trig: u64,
}

impl std::ops::Add for Ops {
    type Output = Ops;
    fn add(self, o: Ops) -> Ops {
        Ops {
            mul: self.mul + o.mul,
            add: self.add + o.add,
            div: self.div + o.div,
            sqrt: self.sqrt + o.sqrt,
            trig: self.trig + o.trig,
        }
    }
}

impl std::ops::AddAssign for Ops {
    fn add_assign(&mut self, o: Ops) {
        *self = *self + o;
    }
}

thread_local! {
    static OPS: Cell<Ops> = const { Cell::new(Ops { mul: 0, add: 0, div: 0, sqrt: 0, trig: 0 }) };
}

fn tally(f: impl FnOnce(&mut Ops)) {
    OPS.with(|c| {
        let mut o = c.get();
        f(&mut o);
        c.set(o);
    });
}

/// Runs `f` and returns its result with the operations it did (on this thread).
pub fn count<R>(f: impl FnOnce() -> R) -> (R, Ops) {
    let before = OPS.with(Cell::get);
    let r = f();
    let after = OPS.with(Cell::get);
    let d = Ops {
        mul: after.mul - before.mul,
        add: after.add - before.add,
        div: after.div - before.div,
        sqrt: after.sqrt - before.sqrt,
        trig: after.trig - before.trig,
    };
    (r, d)
}

/// `f64` with operation counting (see the module documentation).
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd)]
pub struct Counted(pub f64);

impl fmt::Display for Counted {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt(f)
    }
}

macro_rules! binary {
    ($tr:ident, $f:ident, $atr:ident, $af:ident, $op:tt, $field:ident) => {
        // The counter's `+= 1` inside `Sub`, `Mul`, ... is the point, not a slip.
        #[allow(clippy::suspicious_arithmetic_impl, clippy::suspicious_op_assign_impl)]
        impl $tr for Counted {
            type Output = Counted;
            #[inline]
            fn $f(self, rhs: Counted) -> Counted {
                tally(|o| o.$field += 1);
                Counted(self.0 $op rhs.0)
            }
        }
        #[allow(clippy::suspicious_op_assign_impl)]
        impl $atr for Counted {
            #[inline]
            fn $af(&mut self, rhs: Counted) {
                *self = *self $op rhs;
            }
        }
    };
}
binary!(Add, add, AddAssign, add_assign, +, add);
binary!(Sub, sub, SubAssign, sub_assign, -, add);
binary!(Mul, mul, MulAssign, mul_assign, *, mul);
binary!(Div, div, DivAssign, div_assign, /, div);
binary!(Rem, rem, RemAssign, rem_assign, %, div);

impl Neg for Counted {
    type Output = Counted;
    #[inline]
    fn neg(self) -> Counted {
        Counted(-self.0)
    }
}

impl Zero for Counted {
    fn zero() -> Self {
        Counted(0.0)
    }
    fn is_zero(&self) -> bool {
        self.0 == 0.0
    }
}

impl One for Counted {
    fn one() -> Self {
        Counted(1.0)
    }
}

impl Num for Counted {
    type FromStrRadixErr = <f64 as Num>::FromStrRadixErr;
    fn from_str_radix(s: &str, radix: u32) -> Result<Self, Self::FromStrRadixErr> {
        f64::from_str_radix(s, radix).map(Counted)
    }
}

impl Signed for Counted {
    fn abs(&self) -> Self {
        Counted(self.0.abs())
    }
    fn abs_sub(&self, other: &Self) -> Self {
        tally(|o| o.add += 1);
        Counted((self.0 - other.0).max(0.0))
    }
    fn signum(&self) -> Self {
        Counted(self.0.signum())
    }
    fn is_positive(&self) -> bool {
        self.0 > 0.0
    }
    fn is_negative(&self) -> bool {
        self.0 < 0.0
    }
}

impl FromPrimitive for Counted {
    fn from_i64(n: i64) -> Option<Self> {
        Some(Counted(n as f64))
    }
    fn from_u64(n: u64) -> Option<Self> {
        Some(Counted(n as f64))
    }
    fn from_f64(n: f64) -> Option<Self> {
        Some(Counted(n))
    }
}

impl AbsDiffEq for Counted {
    type Epsilon = Counted;
    fn default_epsilon() -> Self {
        Counted(f64::EPSILON)
    }
    fn abs_diff_eq(&self, other: &Self, epsilon: Self) -> bool {
        self.0.abs_diff_eq(&other.0, epsilon.0)
    }
}

impl RelativeEq for Counted {
    fn default_max_relative() -> Self {
        Counted(f64::EPSILON)
    }
    fn relative_eq(&self, other: &Self, epsilon: Self, max_relative: Self) -> bool {
        self.0.relative_eq(&other.0, epsilon.0, max_relative.0)
    }
}

impl UlpsEq for Counted {
    fn default_max_ulps() -> u32 {
        4
    }
    fn ulps_eq(&self, other: &Self, epsilon: Self, max_ulps: u32) -> bool {
        self.0.ulps_eq(&other.0, epsilon.0, max_ulps)
    }
}

crate::scalar::single_lane_scalar!(Counted);

impl SubsetOf<Counted> for f64 {
    fn to_superset(&self) -> Counted {
        Counted(*self)
    }
    fn from_superset_unchecked(element: &Counted) -> Self {
        element.0
    }
    fn is_in_subset(_: &Counted) -> bool {
        true
    }
}

impl SubsetOf<Counted> for f32 {
    fn to_superset(&self) -> Counted {
        Counted(*self as f64)
    }
    fn from_superset_unchecked(element: &Counted) -> Self {
        element.0 as f32
    }
    fn is_in_subset(_: &Counted) -> bool {
        true
    }
}

/// A counted unary function of one kind.
macro_rules! unary {
    ($($f:ident => $field:ident),* $(,)?) => {
        $(
            #[inline]
            fn $f(self) -> Self {
                tally(|o| o.$field += 1);
                Counted(self.0.$f())
            }
        )*
    };
}

/// A free unary function (no arithmetic: sign, rounding).
macro_rules! free {
    ($($f:ident),* $(,)?) => {
        $(
            #[inline]
            fn $f(self) -> Self {
                Counted(self.0.$f())
            }
        )*
    };
}

impl ComplexField for Counted {
    type RealField = Counted;

    fn from_real(re: Self) -> Self {
        re
    }
    fn real(self) -> Self {
        self
    }
    fn imaginary(self) -> Self {
        Counted(0.0)
    }
    fn modulus(self) -> Self {
        Counted(self.0.abs())
    }
    fn modulus_squared(self) -> Self {
        self * self
    }
    fn argument(self) -> Self {
        Counted(if self.0 >= 0.0 { 0.0 } else { std::f64::consts::PI })
    }
    fn norm1(self) -> Self {
        Counted(self.0.abs())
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
        Counted(self.0.abs())
    }
    fn hypot(self, other: Self) -> Self {
        tally(|o| {
            o.mul += 2;
            o.add += 1;
            o.sqrt += 1;
        });
        Counted(self.0.hypot(other.0))
    }
    fn recip(self) -> Self {
        tally(|o| o.div += 1);
        Counted(1.0 / self.0)
    }
    fn conjugate(self) -> Self {
        self
    }
    fn sin_cos(self) -> (Self, Self) {
        tally(|o| o.trig += 1);
        let (s, c) = self.0.sin_cos();
        (Counted(s), Counted(c))
    }
    fn log(self, base: Self) -> Self {
        tally(|o| o.trig += 1);
        Counted(self.0.log(base.0))
    }
    fn powi(self, n: i32) -> Self {
        tally(|o| o.mul += n.unsigned_abs().saturating_sub(1) as u64);
        Counted(self.0.powi(n))
    }
    fn powf(self, n: Self) -> Self {
        tally(|o| o.trig += 1);
        Counted(self.0.powf(n.0))
    }
    fn powc(self, n: Self) -> Self {
        self.powf(n)
    }
    fn is_finite(&self) -> bool {
        self.0.is_finite()
    }
    fn try_sqrt(self) -> Option<Self> {
        (self.0 >= 0.0).then(|| ComplexField::sqrt(self))
    }
    unary!(
        sin => trig, cos => trig, tan => trig, asin => trig, acos => trig, atan => trig,
        sinh => trig, cosh => trig, tanh => trig, asinh => trig, acosh => trig, atanh => trig,
        log2 => trig, log10 => trig, ln => trig, ln_1p => trig, exp => trig, exp2 => trig,
        exp_m1 => trig, cbrt => trig, sqrt => sqrt,
    );
    free!(floor, ceil, round, trunc, fract);
}

impl RealField for Counted {
    fn is_sign_positive(&self) -> bool {
        self.0.is_sign_positive()
    }
    fn is_sign_negative(&self) -> bool {
        self.0.is_sign_negative()
    }
    fn copysign(self, sign: Self) -> Self {
        Counted(self.0.copysign(sign.0))
    }
    fn max(self, other: Self) -> Self {
        Counted(self.0.max(other.0))
    }
    fn min(self, other: Self) -> Self {
        Counted(self.0.min(other.0))
    }
    fn clamp(self, min: Self, max: Self) -> Self {
        Counted(self.0.clamp(min.0, max.0))
    }
    fn atan2(self, other: Self) -> Self {
        tally(|o| o.trig += 1);
        Counted(self.0.atan2(other.0))
    }
    fn min_value() -> Option<Self> {
        Some(Counted(f64::MIN))
    }
    fn max_value() -> Option<Self> {
        Some(Counted(f64::MAX))
    }
    fn pi() -> Self {
        Counted(std::f64::consts::PI)
    }
    fn two_pi() -> Self {
        Counted(std::f64::consts::TAU)
    }
    fn frac_pi_2() -> Self {
        Counted(std::f64::consts::FRAC_PI_2)
    }
    fn frac_pi_3() -> Self {
        Counted(std::f64::consts::FRAC_PI_3)
    }
    fn frac_pi_4() -> Self {
        Counted(std::f64::consts::FRAC_PI_4)
    }
    fn frac_pi_6() -> Self {
        Counted(std::f64::consts::FRAC_PI_6)
    }
    fn frac_pi_8() -> Self {
        Counted(std::f64::consts::FRAC_PI_8)
    }
    fn frac_1_pi() -> Self {
        Counted(std::f64::consts::FRAC_1_PI)
    }
    fn frac_2_pi() -> Self {
        Counted(std::f64::consts::FRAC_2_PI)
    }
    fn frac_2_sqrt_pi() -> Self {
        Counted(std::f64::consts::FRAC_2_SQRT_PI)
    }
    fn e() -> Self {
        Counted(std::f64::consts::E)
    }
    fn log2_e() -> Self {
        Counted(std::f64::consts::LOG2_E)
    }
    fn log10_e() -> Self {
        Counted(std::f64::consts::LOG10_E)
    }
    fn ln_2() -> Self {
        Counted(std::f64::consts::LN_2)
    }
    fn ln_10() -> Self {
        Counted(std::f64::consts::LN_10)
    }
}

/// Counted lane by lane: one trigonometric call per `sin_cos`, as the `f64` kernel computes it.
impl crate::Scalar for Counted {}
