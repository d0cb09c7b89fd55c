//! The options every constructor takes, parsed as `cdts eval` parses them (same messages).

use crate::convert::{value_error, vector};
use cdts_algebra::{Backend, LogConvention};
use cdts_api::eval::{self, BaseSpec};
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

/// One base `(translation (3,), quaternion wxyz (4,))`, checked as `cdts eval` checks a base.
pub fn parse_base(obj: &Bound<'_, PyAny>, arm: usize) -> PyResult<Pose> {
    let (t, q): (Bound<'_, PyAny>, Bound<'_, PyAny>) = obj
        .extract()
        .map_err(|_| value_error(format!("bases[{arm}]: expected a pair (translation (3,), quaternion wxyz (4,))")))?;
    let spec = BaseSpec { translation: vector(&t, "translation")?, quaternion: vector(&q, "quaternion")? };
    spec.pose(arm).map_err(|e| value_error(e.to_string()))
}

/// Two bases, or the default workcell's.
pub fn parse_bases(bases: Option<&Bound<'_, PyAny>>) -> PyResult<[Pose; 2]> {
    match bases.filter(|b| !b.is_none()) {
        None => Ok(default_bases()),
        Some(bases) => parse_pose_pair(bases, "bases"),
    }
}

/// Two poses `(translation (3,), quaternion wxyz (4,))`, named `name` in messages.
pub fn parse_pose_pair(poses: &Bound<'_, PyAny>, name: &str) -> PyResult<[Pose; 2]> {
    let list: Vec<Bound<'_, PyAny>> = poses
        .extract()
        .map_err(|_| value_error(format!("{name}: expected a list of two (translation, quaternion) pairs")))?;
    if list.len() != 2 {
        return Err(value_error(format!("{name}: expected 2 {name}, found {}", list.len())));
    }
    let renamed = |e: PyErr| match name {
        "bases" => e,
        _ => value_error(e.to_string().replace("ValueError: ", "").replace("bases[", &format!("{name}["))),
    };
    Ok([parse_base(&list[0], 0).map_err(renamed)?, parse_base(&list[1], 1).map_err(renamed)?])
}
