//! `cdts.episodes`: one `balance-plate` episode under given pushes, the Rust experiment's own loop
//! (`cdts_experiments::episodes`), for research sweeps (`python -m cdts.sweep`).

use crate::convert::value_error;
use crate::options::parse_backend;
use cdts_experiments::balance::{Push, PushedBody, DURATION};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The largest push force taken (N): beyond it no plant holds anything.
const MAX_FORCE: f64 = 1e4;

/// A body by its MuJoCo name: `"plate"`, or `"a1_panda_link1"` to `"a2_panda_link7"`.
fn body(name: &str) -> PyResult<PushedBody> {
    if name == "plate" {
        return Ok(PushedBody::Plate);
    }
    let link =
        |arm: usize| name.strip_prefix(&format!("a{}_panda_link", arm + 1)).and_then(|k| k.parse::<usize>().ok());
    match (link(0), link(1)) {
        (Some(link @ 1..=7), _) => Ok(PushedBody::Link { arm: 0, link }),
        (_, Some(link @ 1..=7)) => Ok(PushedBody::Link { arm: 1, link }),
        _ => Err(value_error(format!(
            "push body {name:?}: expected \"plate\" or \"a1_panda_link1\" .. \"a2_panda_link7\""
        ))),
    }
}

/// One push from its dict `{"time": s, "body": name, "force": [fx, fy, fz]}`.
fn push(item: &Bound<'_, PyAny>, k: usize) -> PyResult<Push> {
    let d = item.cast::<PyDict>().map_err(|_| value_error(format!("pushes[{k}]: expected a dict")))?;
    let field = |name: &str| d.get_item(name)?.ok_or_else(|| value_error(format!("pushes[{k}]: no \"{name}\"")));
    let time: f64 =
        field("time")?.extract().map_err(|_| value_error(format!("pushes[{k}].time: expected a number")))?;
    let name: String =
        field("body")?.extract().map_err(|_| value_error(format!("pushes[{k}].body: expected a name")))?;
    let force: [f64; 3] =
        field("force")?.extract().map_err(|_| value_error(format!("pushes[{k}].force: expected 3 numbers")))?;
    if !(0.0..DURATION).contains(&time) {
        return Err(value_error(format!("pushes[{k}].time: {time} s is not within the run's [0, {DURATION}) s")));
    }
    if !force.iter().all(|f| f.is_finite()) || force.iter().map(|f| f * f).sum::<f64>().sqrt() > MAX_FORCE {
        return Err(value_error(format!("pushes[{k}].force: {force:?} is not finite or above {MAX_FORCE:e} N")));
    }
    Ok(Push::force(time, body(&name)?, force))
}

/// One `balance-plate` episode on the welded plant under `pushes` (a list of
/// `{"time", "body", "force"}`), for `algebra` on `backend`: the outcome as JSON text.
#[pyfunction]
#[pyo3(signature = (pushes, algebra = "cga", backend = "native"))]
pub fn balance_plate_episode(
    py: Python<'_>,
    pushes: &Bound<'_, PyAny>,
    algebra: &str,
    backend: &str,
) -> PyResult<String> {
    let list: Vec<Bound<'_, PyAny>> = pushes.extract().map_err(|_| value_error("pushes: expected a list of dicts"))?;
    if list.len() > 100 {
        return Err(value_error(format!("pushes: {} pushes, more than the 100 an episode takes", list.len())));
    }
    let pushes = list.iter().enumerate().map(|(k, p)| push(p, k)).collect::<PyResult<Vec<_>>>()?;
    let backend = parse_backend(backend)?;
    let algebra = algebra.to_string();
    // Seconds of simulation: let other Python threads run meanwhile.
    let outcome = py
        .detach(|| cdts_experiments::episodes::balance_plate(&algebra, backend, &pushes))
        .map_err(|e| value_error(e.to_string()))?;
    serde_json::to_string(&outcome).map_err(|e| value_error(e.to_string()))
}
