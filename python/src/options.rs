//! The options every constructor takes, parsed as `cdts eval` parses them (same messages).

use crate::convert::value_error;
use crate::poses::pose;
pub use crate::poses::QuaternionOrder;
use cdts_algebra::{Backend, LogConvention};
use cdts_api::eval;
use cdts_core::robot::Pose;
use cdts_core::workcell::default_bases;
use pyo3::prelude::*;

/// The algebra of a Python object: the program's one list of algebras.
pub use cdts_api::registry::Algebra;

/// Parses `algebra=` as `cdts eval` parses a request's `"algebra"` (same message).
pub fn parse_algebra(s: &str) -> PyResult<Algebra> {
    Algebra::parse(s).map_err(value_error)
}

pub fn parse_convention(s: &str) -> PyResult<LogConvention> {
    eval::parse_convention(s).map_err(|e| value_error(e.to_string()))
}

pub fn parse_backend(s: &str) -> PyResult<Backend> {
    eval::parse_backend(s).map_err(|e| value_error(e.to_string()))
}

/// One base: a 4 x 4 matrix, a `pinocchio.SE3`, or `(translation (3,), quaternion (4,))` in
/// `order`, checked as `cdts eval` checks a base (messages name `bases[arm]`).
pub fn parse_base(obj: &Bound<'_, PyAny>, arm: usize, order: QuaternionOrder) -> PyResult<Pose> {
    pose(obj, &format!("bases[{arm}]"), order)
}

/// Two bases, or the default workcell's.
pub fn parse_bases(bases: Option<&Bound<'_, PyAny>>, order: QuaternionOrder) -> PyResult<[Pose; 2]> {
    match bases.filter(|b| !b.is_none()) {
        None => Ok(default_bases()),
        Some(bases) => parse_pose_pair(bases, "bases", order),
    }
}

/// Two poses (each as [`parse_base`] reads one), named `name` in messages.
pub fn parse_pose_pair(poses: &Bound<'_, PyAny>, name: &str, order: QuaternionOrder) -> PyResult<[Pose; 2]> {
    let list: Vec<Bound<'_, PyAny>> = poses.extract().map_err(|_| {
        value_error(format!("{name}: expected a list of two poses (4 x 4, SE3 or (translation, quaternion))"))
    })?;
    if list.len() != 2 {
        return Err(value_error(format!("{name}: expected 2 {name}, found {}", list.len())));
    }
    Ok([pose(&list[0], &format!("{name}[0]"), order)?, pose(&list[1], &format!("{name}[1]"), order)?])
}

/// `quaternion_order=`.
pub fn parse_order(s: &str) -> PyResult<QuaternionOrder> {
    QuaternionOrder::parse(s)
}
