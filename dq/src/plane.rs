//! Planes `n + ε d` (unit normal n, signed distance d from the origin).

use crate::DualQuaternion;
use cdts_algebra::MotorChart;
use cdts_algebra::{AlgebraError, Scalar};
use nalgebra::Vector3;

/// The plane `{p : n·p = d}` as the dual quaternion `n + ε d` (DQ Robotics' plane).
///
/// ```
/// use cdts_dq::{DualQuaternion, DqPlane};
/// use cdts_algebra::{MotorAlgebra, MotorChart, RigidMotion};
/// use nalgebra::Vector3;
///
/// let floor = DqPlane::<f64>::new(&Vector3::z(), 0.0).unwrap();
/// let up = DualQuaternion::from_translation(&Vector3::new(3.0, 0.0, 2.0));
/// let moved = floor.transform(&up);
/// assert!((moved.distance - 2.0).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DqPlane<T: Scalar> {
    /// Unit normal `n`.
    pub normal: Vector3<T>,
    /// Signed distance `d = n·p` of any point p on the plane.
    pub distance: T,
}

impl<T: Scalar> DqPlane<T> {
    /// The plane with this normal (normalized) and distance; an error for a zero normal.
    pub fn new(normal: &Vector3<T>, distance: T) -> Result<Self, AlgebraError> {
        let n = normal.norm();
        if !(n.is_finite() && n > T::zero() && distance.is_finite()) {
            return Err(AlgebraError::Degenerate { what: "plane: zero or non-finite normal or distance" });
        }
        Ok(DqPlane { normal: normal / n, distance })
    }

    /// The plane through `point` with normal `normal`.
    pub fn through(point: &Vector3<T>, normal: &Vector3<T>) -> Result<Self, AlgebraError> {
        let p = Self::new(normal, T::zero())?;
        Ok(DqPlane { distance: p.normal.dot(point), ..p })
    }

    /// As the dual quaternion `n + ε d`.
    pub fn to_dual_quaternion(&self) -> DualQuaternion<T> {
        let z = T::zero();
        let n = &self.normal;
        DualQuaternion::from_vec8([z, n.x, n.y, n.z, self.distance, z, z, z])
    }

    /// The plane moved by the unit dual quaternion `x = r + ε ½ t r`: `n' = r n r*`,
    /// `d' = d + n'·t`.
    pub fn transform(&self, x: &DualQuaternion<T>) -> Self {
        let (rot, t) = x.to_rotation_translation();
        let normal = rot * self.normal;
        DqPlane { normal, distance: self.distance + normal.dot(&t) }
    }

    /// Signed distance of the point `p` from the plane, `n·p - d`.
    pub fn signed_distance(&self, p: &Vector3<T>) -> T {
        self.normal.dot(p) - self.distance
    }
}
