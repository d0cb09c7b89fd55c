//! The algebras as Python objects (`cdts.dq`, `cdts.cga`, `cdts.pga`), each over the project's
//! own implementation of its products, exp and log.

// A Python method takes `&self`: the `to_*` conversions of these `Copy` classes too.
#![allow(clippy::wrong_self_convention)]

pub mod cga;
pub mod dq;
pub mod motor;
pub mod pga;

use nalgebra::{Dim, Matrix, RawStorage};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyFloat, PyInt};

pub use crate::poses::homogeneous;

/// A real number: a Python `int` or `float`, or a numpy integer or floating scalar (`None` for
/// a bool, a sequence, or anything else).
pub fn number(obj: &Bound<'_, PyAny>) -> Option<f64> {
    if obj.is_instance_of::<PyBool>() {
        return None;
    }
    if obj.is_instance_of::<PyFloat>() || obj.is_instance_of::<PyInt>() {
        return obj.extract().ok();
    }
    // numpy's scalars (np.float32, np.int64, ...): zero-dimensional, of a real kind.
    let kind: Option<String> = obj.getattr("dtype").and_then(|d| d.getattr("kind")).and_then(|k| k.extract()).ok();
    let scalar = obj.getattr("ndim").and_then(|n| n.extract::<usize>()).ok() == Some(0);
    match (kind.as_deref(), scalar) {
        (Some("f" | "i" | "u"), true) => obj.call_method0("__float__").and_then(|f| f.extract()).ok(),
        _ => None,
    }
}

/// `N` finite numbers from a vector (the package's dtype rule), or `ValueError` naming `what`
/// and, where given, the order of `basis`.
pub fn finite<const N: usize>(obj: &Bound<'_, PyAny>, what: &str, basis: &[&str]) -> PyResult<[f64; N]> {
    let v = crate::convert::vector(obj, what)?;
    if v.len() == N && v.iter().all(|x| x.is_finite()) {
        return Ok(core::array::from_fn(|k| v[k]));
    }
    let order = if basis.is_empty() { String::new() } else { format!(" in the order {basis:?}") };
    Err(crate::convert::value_error(format!("{what}: expected {N} finite numbers{order}")))
}

/// A primitive's coefficients, refused when one is not finite: an overflow, the coordinates too
/// large for double precision (`½|x|²` of a point at 1e154), named by the primitive's class.
pub fn finite_primitive(coefficients: &[f64], class: &str) -> PyResult<()> {
    match coefficients.iter().all(|c| c.is_finite()) {
        true => Ok(()),
        false => Err(crate::convert::value_error(format!(
            "{class}: a coefficient is not finite (the coordinates are too large for double precision)"
        ))),
    }
}

/// A matrix as a numpy array of its shape (row-major).
pub fn matrix<'py, R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
    py: Python<'py>,
    m: &Matrix<f64, R, C, S>,
) -> PyResult<Bound<'py, PyAny>> {
    let (rows, cols) = m.shape();
    let data: Vec<f64> = (0..rows).flat_map(|i| (0..cols).map(move |j| m[(i, j)])).collect();
    crate::convert::array(py, &data, &[rows, cols])
}
