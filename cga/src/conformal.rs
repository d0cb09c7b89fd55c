//! The richer trait of algebras that carry the conformal model.

use crate::motor::Motor;
use crate::primitives::{Point, Primitive};
use cdts_algebra::MotorAlgebra;

/// A [`MotorAlgebra`] whose motors also move the round and flat primitives of CGA (points,
/// point pairs, lines, circles, planes, spheres). Tasks that need the primitives (the
/// cooperative point pair, containment) are written `impl<A: ConformalAlgebra>`, so a dual
/// quaternion instantiation cannot reach them:
///
/// ```compile_fail,E0277
/// fn needs_conformal<A: cdts_cga::ConformalAlgebra>() {}
/// needs_conformal::<cdts_dq::DualQuaternion<f64>>();
/// ```
pub trait ConformalAlgebra: MotorAlgebra {
    /// This motor as a CGA motor.
    fn to_cga(&self) -> Motor<Self::Scalar>;

    /// `M X M̃` for any primitive.
    #[inline]
    fn sandwich<X: Primitive<Self::Scalar>>(&self, x: &X) -> X {
        x.transform(&self.to_cga())
    }

    /// `M e0 M̃`, the point at the motor's position.
    #[inline]
    fn point(&self) -> Point<Self::Scalar> {
        Point::new(&self.translation())
    }
}

impl<T: cdts_algebra::Scalar> ConformalAlgebra for Motor<T> {
    #[inline(always)]
    fn to_cga(&self) -> Motor<T> {
        *self
    }
}
