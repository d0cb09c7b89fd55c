//! `import cdts`: the cooperative dual-task space in DQ, CGA and PGA from Python, with numpy
//! arrays (see python/README.md). The classes are thin: each call parses its arguments as
//! `cdts eval` does, runs the Rust kernel, and hands its buffers to numpy without a copy.

mod arm;
mod chain;
mod convert;
mod dynamics;
mod instances;
mod kernel;
mod kernels;
mod options;
mod solve;
mod tasks;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// The self-contained 3-D page (HTML) of a result file's JSON text: its ``"view"`` (as ``cdts
/// experiments`` writes it), the same page as ``cdts view``. ``ValueError`` when the text has no
/// view or a malformed one.
#[pyfunction]
fn view_page(result_json: &str) -> PyResult<String> {
    cdts_view::page_of_result(result_json).map_err(PyValueError::new_err)
}

/// The JSON Schema (draft 2020-12) of a batch interface, ``"eval"`` or ``"dynamics"``, as JSON
/// text ``{"request": ..., "response": ...}`` (the same as ``cdts schema NAME``).
#[pyfunction]
fn schema(name: &str) -> PyResult<String> {
    let schema = cdts_api::schema::of(name).map_err(PyValueError::new_err)?;
    serde_json::to_string(&schema).map_err(|e| PyValueError::new_err(e.to_string()))
}

#[pymodule]
fn _cdts(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<arm::DualArm>()?;
    m.add_class::<chain::Chain>()?;
    m.add_class::<dynamics::Dynamics>()?;
    m.add_class::<convert::Evaluation>()?;
    m.add_class::<tasks::Task>()?;
    m.add_class::<solve::Mpc>()?;
    m.add_function(wrap_pyfunction!(solve::solve, m)?)?;
    m.add_function(wrap_pyfunction!(solve::residual, m)?)?;
    m.add_function(wrap_pyfunction!(view_page, m)?)?;
    m.add_function(wrap_pyfunction!(schema, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    // The built-in Panda's URDF, for scenes built around the same model (the MuJoCo example).
    m.add("PANDA_URDF", cdts_core::robot::PANDA_URDF)?;
    Ok(())
}
