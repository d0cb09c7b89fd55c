//! `cdts.CooperativeArms`'s kernel: N arms (each a `cdts.Chain`) in one cooperative task space,
//! evaluated exactly as `cdts eval` evaluates an `"arms"` request (the mean motor, and in CGA the
//! cooperative primitive and the similarity), answered as that response's JSON.

use crate::chain::Chain;
use crate::convert::{value_error, vector};
use crate::options::parse_convention;
use pyo3::prelude::*;

/// The `cdts eval` result (JSON text) of the arms `chains` at `q` (their joints stacked), under
/// `log`. The chains must share an algebra and a backend, and no joint (cut a bimanual robot's
/// chains below the torso with `root=`).
#[pyfunction]
#[pyo3(signature = (chains, q, log = "decoupled"))]
pub fn cooperative_evaluate(chains: Vec<PyRef<'_, Chain>>, q: &Bound<'_, PyAny>, log: &str) -> PyResult<String> {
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
    serde_json::to_string(&response.results[0]).map_err(|e| value_error(format!("internal: {e}")))
}
