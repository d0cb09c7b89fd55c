//! Plücker lines `l + ε m` (direction l, moment `m = p × l`).

use crate::DualQuaternion;
use cdts_algebra::{AlgebraError, Scalar};
use nalgebra::Vector3;

/// A line as the pure unit dual quaternion `l + ε (p × l)` through the point `p` with unit
/// direction `l` (DQ Robotics' Plücker line).
///
/// ```
/// use cdts_dq::{DualQuaternion, PluckerLine};
/// use cdts_algebra::{MotorAlgebra, MotorChart, RigidMotion};
/// use nalgebra::Vector3;
///
/// let x_axis = PluckerLine::<f64>::new(&Vector3::zeros(), &Vector3::x()).unwrap();
/// let shift = DualQuaternion::from_translation(&Vector3::new(0.0, 1.0, 0.0));
/// let moved = x_axis.transform(&shift);
/// assert!(moved.contains(&Vector3::new(5.0, 1.0, 0.0), 1e-15));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PluckerLine<T: Scalar> {
    /// Unit direction `l`.
    pub direction: Vector3<T>,
    /// Moment `m = p × l`.
    pub moment: Vector3<T>,
}

impl<T: Scalar> PluckerLine<T> {
    /// The line through `point` along `direction` (normalized); an error for a zero or
    /// non-finite direction.
    pub fn new(point: &Vector3<T>, direction: &Vector3<T>) -> Result<Self, AlgebraError> {
        let n = direction.norm();
        if !(n.is_finite() && n > T::zero() && point.iter().all(|x| x.is_finite())) {
            return Err(AlgebraError::Degenerate { what: "Plücker line: zero or non-finite direction or point" });
        }
        let l = direction / n;
        Ok(PluckerLine { direction: l, moment: point.cross(&l) })
    }

    /// As the pure dual quaternion `l + ε m`.
    pub fn to_dual_quaternion(&self) -> DualQuaternion<T> {
        DualQuaternion::pure(&self.direction, &self.moment)
    }

    /// From a pure dual quaternion (its `i, j, k` and `εi, εj, εk` parts).
    pub fn from_dual_quaternion(x: &DualQuaternion<T>) -> Self {
        let (p, d) = (x.primary(), x.dual());
        PluckerLine { direction: Vector3::new(p[1], p[2], p[3]), moment: Vector3::new(d[1], d[2], d[3]) }
    }

    /// The line moved by the unit dual quaternion `x`: `x (l + ε m) x*`.
    pub fn transform(&self, x: &DualQuaternion<T>) -> Self {
        Self::from_dual_quaternion(&(*x * self.to_dual_quaternion() * x.conj()))
    }

    /// The point of the line closest to the origin, `l × m`.
    pub fn closest_point_to_origin(&self) -> Vector3<T> {
        self.direction.cross(&self.moment)
    }

    /// Whether `p` lies on the line: `|p × l - m| ≤ tolerance`.
    pub fn contains(&self, p: &Vector3<T>, tolerance: T) -> bool {
        (p.cross(&self.direction) - self.moment).norm() <= tolerance
    }
}

impl<T: Scalar> DualQuaternion<T> {
    /// Transforms a Plücker line by this unit dual quaternion.
    pub fn transform_line(&self, line: &PluckerLine<T>) -> PluckerLine<T> {
        line.transform(self)
    }
}
