//! The scalar field every algebra is generic over.

use nalgebra::RealField;

/// A real scalar: `f64` first, `f32` works, and any other `RealField + Copy` type
/// (dual numbers for forward-mode differentiation, for instance) can be plugged in.
pub trait Scalar: RealField + Copy {}

impl<T: RealField + Copy> Scalar for T {}

/// A literal converted into the scalar type, e.g. `lit::<T>(0.5)`.
#[inline(always)]
pub fn lit<T: Scalar>(x: f64) -> T {
    nalgebra::convert(x)
}
