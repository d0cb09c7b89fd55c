//! Poses from Python the ways a Pinocchio user writes them: a 4 x 4 homogeneous matrix, a
//! `pinocchio.SE3` (anything with a `homogeneous` 4 x 4 attribute), or a pair (translation,
//! quaternion) in `wxyz` or `xyzw` order; and back to 4 x 4 matrices.

use crate::convert::{float64_array, value_error, vector};
use cdts_algebra::RigidMotion;
use cdts_api::eval::BaseSpec;
use cdts_core::robot::Pose;
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use numpy::{PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;

/// The order of a quaternion's four numbers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QuaternionOrder {
    /// `[w, x, y, z]` (DQ Robotics, Eigen's constructor, this package's outputs).
    Wxyz,
    /// `[x, y, z, w]` (Pinocchio's `SE3ToXYZQUAT`, ROS, SciPy).
    Xyzw,
}

impl QuaternionOrder {
    /// `"wxyz"` or `"xyzw"` (any case).
    pub fn parse(s: &str) -> PyResult<Self> {
        match s.to_ascii_lowercase().as_str() {
            "wxyz" => Ok(QuaternionOrder::Wxyz),
            "xyzw" => Ok(QuaternionOrder::Xyzw),
            _ => Err(value_error(format!("quaternion_order: expected \"wxyz\" or \"xyzw\", found {s:?}"))),
        }
    }

    fn to_wxyz(self, q: Vec<f64>) -> Vec<f64> {
        match (self, q.len()) {
            (QuaternionOrder::Xyzw, 4) => vec![q[3], q[0], q[1], q[2]],
            _ => q,
        }
    }
}

/// How far a 4 x 4 matrix's rotation block may be from orthonormal (`‖RᵀR − I‖∞`).
pub const ROTATION_TOLERANCE: f64 = 1e-6;

/// A pose from a 4 x 4 matrix, an object with a `homogeneous` attribute, or a pair
/// `(translation (3,), quaternion (4,))` in `order`; `what` names it in messages. The checks are
/// `cdts eval`'s for a base (lengths, the validity range, a unit quaternion), and for a matrix a
/// last row `[0, 0, 0, 1]` and an orthonormal rotation of determinant 1.
pub fn pose(obj: &Bound<'_, PyAny>, what: &str, order: QuaternionOrder) -> PyResult<Pose> {
    if let Ok(h) = obj.getattr("homogeneous") {
        if !h.is_callable() {
            return pose_of_matrix(&h, what);
        }
    }
    if let Ok(array) = float64_array(obj, what) {
        if array.shape() == [4, 4] {
            return pose_of_matrix(obj, what);
        }
        if array.ndim() == 2 {
            return Err(value_error(format!(
                "{what}: expected a 4 x 4 matrix, a pinocchio.SE3 or (translation, quaternion), found shape {:?}",
                array.shape()
            )));
        }
    }
    let (t, q): (Bound<'_, PyAny>, Bound<'_, PyAny>) = obj.extract().map_err(|_| {
        value_error(format!(
            "{what}: expected a 4 x 4 matrix, a pinocchio.SE3 or a pair (translation (3,), quaternion (4,))"
        ))
    })?;
    let spec =
        BaseSpec { translation: vector(&t, "translation")?, quaternion: order.to_wxyz(vector(&q, "quaternion")?) };
    spec.pose(0).map_err(|e| value_error(e.to_string().replacen("bases[0]", what, 1)))
}

/// A pose from a 4 x 4 homogeneous matrix.
fn pose_of_matrix(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Pose> {
    let array = float64_array(obj, what)?;
    if array.shape() != [4, 4] {
        return Err(value_error(format!("{what}: expected a 4 x 4 matrix, found shape {:?}", array.shape())));
    }
    let a = array.cast::<numpy::PyArray2<f64>>().map_err(|e| value_error(format!("{what}: {e}")))?.readonly();
    let m = a.as_array();
    if !m.iter().all(|x| x.is_finite()) {
        return Err(value_error(format!("{what}: the matrix holds a value that is not finite")));
    }
    if [m[(3, 0)], m[(3, 1)], m[(3, 2)], m[(3, 3)]] != [0.0, 0.0, 0.0, 1.0] {
        return Err(value_error(format!("{what}: the last row of a homogeneous matrix is [0, 0, 0, 1]")));
    }
    let r = Matrix3::from_fn(|i, j| m[(i, j)]);
    let off = (r.transpose() * r - Matrix3::identity()).amax();
    if off > ROTATION_TOLERANCE || r.determinant() < 0.0 {
        return Err(value_error(format!(
            "{what}: the rotation block is not a rotation (RᵀR − I off by {off:.1e}, tolerance {ROTATION_TOLERANCE:e}; determinant {:.3})",
            r.determinant()
        )));
    }
    // The translation and quaternion then take `cdts eval`'s checks of a base.
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
    let spec = BaseSpec { translation: vec![m[(0, 3)], m[(1, 3)], m[(2, 3)]], quaternion: vec![q.w, q.i, q.j, q.k] };
    spec.pose(0).map_err(|e| value_error(e.to_string().replacen("bases[0]", what, 1)))
}

/// The 4 x 4 homogeneous matrix of a rigid motion (numpy).
pub fn homogeneous<'py, A: RigidMotion<Scalar = f64>>(py: Python<'py>, motion: &A) -> PyResult<Bound<'py, PyAny>> {
    let t = motion.translation();
    let columns = [Vector3::x(), Vector3::y(), Vector3::z()].map(|e| motion.rotate(&e));
    let mut out = [0.0; 16];
    for i in 0..3 {
        for (j, c) in columns.iter().enumerate() {
            out[4 * i + j] = c[i];
        }
        out[4 * i + 3] = t[i];
    }
    out[15] = 1.0;
    crate::convert::array(py, &out, &[4, 4])
}

/// The `pinocchio.SE3` of a rigid motion (`ImportError` without pinocchio).
pub fn se3<'py, A: RigidMotion<Scalar = f64>>(py: Python<'py>, motion: &A) -> PyResult<Bound<'py, PyAny>> {
    let matrix = homogeneous(py, motion)?;
    py.import("pinocchio")?.getattr("SE3")?.call1((matrix,))
}
