//! `cdts.CooperativeArms`'s kernel: N arms (each a `cdts.Chain`) in one cooperative task space,
//! evaluated exactly as `cdts eval` evaluates an `"arms"` request (the mean motor, and in CGA the
//! cooperative primitive and the similarity), answered as that response's JSON.

use crate::chain::Chain;
use crate::convert::{array, value_error, vector};
use crate::options::parse_convention;
use pyo3::prelude::*;

/// The `cdts eval` result of the arms `chains` at `q` (their joints stacked), under `log`, as
/// a dict: the response's names, its numbers as float64 numpy arrays (a list of rows a matrix). The chains must share an algebra and a backend, and no joint (cut a bimanual robot's
/// chains below the torso with `root=`).
#[pyfunction]
#[pyo3(signature = (chains, q, log = "decoupled"))]
pub fn cooperative_evaluate<'py>(
    py: Python<'py>,
    chains: Vec<PyRef<'_, Chain>>,
    q: &Bound<'_, PyAny>,
    log: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let Some(first) = chains.first() else {
        return Err(value_error("chains: expected 1 to 16 cdts.Chain objects, found none"));
    };
    let (algebra, backend) = (first.algebra_of(), first.backend_of());
    if let Some(other) = chains.iter().find(|c| c.algebra_of() != algebra || c.backend_of() != backend) {
        return Err(value_error(format!(
            "chains: {}/{} and {}/{}: build every chain in the same algebra and backend",
            algebra.name(),
            backend.name(),
            other.algebra_of().name(),
            other.backend_of().name()
        )));
    }
    for (i, a) in chains.iter().enumerate() {
        for b in &chains[i + 1..] {
            let (a, b) = (&a.source, &b.source);
            let same_robot = a.urdf == b.urdf && a.base == b.base;
            if let Some(j) =
                a.model.joints.iter().find(|j| same_robot && b.model.joints.iter().any(|k| k.name == j.name))
            {
                return Err(value_error(format!(
                    "chains: joint '{}' belongs to two chains of one robot; cut them below it with root=",
                    j.name
                )));
            }
        }
    }
    let q = vector(q, "q")?;
    let arms = chains.iter().map(|c| (c.source.model.clone(), c.source.base)).collect();
    let response = cdts_api::eval::evaluate_models(algebra, parse_convention(log)?, backend, arms, &[q])
        .map_err(|e| value_error(e.to_string()))?;
    let value = serde_json::to_value(&response.results[0]).map_err(|e| value_error(format!("internal: {e}")))?;
    python_of(py, &value)
}

/// A JSON value as Python objects, without a text round trip: numbers and arrays of numbers (or
/// of equal rows of numbers) as numpy arrays, objects as dicts, the rest as they are.
fn python_of<'py>(py: Python<'py>, value: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use pyo3::types::{PyDict, PyList};
    use serde_json::Value;
    let numbers = |v: &[Value]| v.iter().map(Value::as_f64).collect::<Option<Vec<f64>>>();
    Ok(match value {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => pyo3::types::PyBool::new(py, *b).to_owned().into_any(),
        Value::Number(n) => n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, v) in map {
                dict.set_item(k, python_of(py, v)?)?;
            }
            dict.into_any()
        }
        Value::Array(items) => {
            if let Some(row) = numbers(items) {
                return array(py, &row, &[row.len()]);
            }
            let rows: Option<Vec<Vec<f64>>> = items.iter().map(|r| r.as_array().and_then(|r| numbers(r))).collect();
            match rows {
                Some(rows) if !rows.is_empty() && rows.iter().all(|r| r.len() == rows[0].len()) => {
                    let flat: Vec<f64> = rows.concat();
                    array(py, &flat, &[rows.len(), rows[0].len()])?
                }
                _ => PyList::new(py, items.iter().map(|v| python_of(py, v)).collect::<PyResult<Vec<_>>>()?)?.into_any(),
            }
        }
    })
}
