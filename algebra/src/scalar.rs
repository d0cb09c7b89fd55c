//! The scalar field every algebra is generic over.

use nalgebra::RealField;

/// A real scalar: `f64` first; `f32`, the instrumented [`crate::counted::Counted`] and the
/// double-double [`crate::double_double::DoubleDouble`] work too, and any other `RealField + Copy`
/// type (dual numbers for forward-mode differentiation, for instance) plugs in with one line,
/// `impl Scalar for MyType {}`.
pub trait Scalar: RealField + Copy {
    /// `(sin x, cos x)` of every lane: the kinematics pass takes all its joints' half angles in
    /// one call. The default is the type's own `sin_cos`, lane by lane; `f64` overrides it with
    /// the vectorised kernel of [`crate::trig`].
    #[inline(always)]
    fn sin_cos_lanes<const N: usize>(x: &[Self; N]) -> ([Self; N], [Self; N]) {
        let (mut sin, mut cos) = ([Self::zero(); N], [Self::zero(); N]);
        for k in 0..N {
            (sin[k], cos[k]) = x[k].sin_cos();
        }
        (sin, cos)
    }
}

impl Scalar for f64 {
    #[inline(always)]
    fn sin_cos_lanes<const N: usize>(x: &[f64; N]) -> ([f64; N], [f64; N]) {
        crate::trig::sin_cos_lanes(x)
    }
}

impl Scalar for f32 {}

/// A literal converted into the scalar type, e.g. `lit::<T>(0.5)`.
#[inline(always)]
pub fn lit<T: Scalar>(x: f64) -> T {
    nalgebra::convert(x)
}

/// The scalar's value as an `f64` (rounded if it carries more precision).
#[inline(always)]
pub fn to_f64<T: Scalar>(x: T) -> f64 {
    simba::scalar::SupersetOf::<f64>::to_subset(&x).unwrap_or(f64::NAN)
}

/// The single-lane `SimdValue`, the `Field` marker and the identity `SubsetOf` that nalgebra asks
/// of a scalar type wrapping `f64` (the counted and the double-double scalars).
macro_rules! single_lane_scalar {
    ($t:ty) => {
        impl simba::simd::SimdValue for $t {
            const LANES: usize = 1;
            type Element = $t;
            type SimdBool = bool;
            fn splat(val: Self::Element) -> Self {
                val
            }
            fn extract(&self, _: usize) -> Self::Element {
                *self
            }
            unsafe fn extract_unchecked(&self, _: usize) -> Self::Element {
                *self
            }
            fn replace(&mut self, _: usize, val: Self::Element) {
                *self = val;
            }
            unsafe fn replace_unchecked(&mut self, _: usize, val: Self::Element) {
                *self = val;
            }
            fn select(self, cond: Self::SimdBool, other: Self) -> Self {
                if cond {
                    self
                } else {
                    other
                }
            }
        }

        impl simba::scalar::Field for $t {}

        impl simba::scalar::SubsetOf<$t> for $t {
            fn to_superset(&self) -> $t {
                *self
            }
            fn from_superset_unchecked(element: &$t) -> Self {
                *element
            }
            fn is_in_subset(_: &$t) -> bool {
                true
            }
        }
    };
}
pub(crate) use single_lane_scalar;

/// `|v|`, with `|0| = 0` taken without a square root: the same value, and over dual numbers
/// ([`crate::dual`]) a zero rate where `√` has an infinite slope (`0 · ∞` would be NaN). The
/// exp and log formulas take their angles with it, so that a motor at the identity (every
/// model constant without a rotation) has a finite time derivative.
#[inline(always)]
pub fn norm<T: Scalar, const N: usize>(v: &nalgebra::SVector<T, N>) -> T {
    let squared = v.norm_squared();
    if squared == T::zero() {
        T::zero()
    } else {
        squared.sqrt()
    }
}

/// `√x` for `x ≥ 0`, with `√0 = 0` taken without a square root (as [`norm`]).
#[inline(always)]
pub fn sqrt_or_zero<T: Scalar>(x: T) -> T {
    if x == T::zero() {
        T::zero()
    } else {
        x.sqrt()
    }
}
