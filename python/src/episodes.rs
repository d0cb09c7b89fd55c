//! `cdts.episodes`: one `balance-plate` episode under given pushes, the Rust experiment's own loop,
//! and one `ik-basin` episode, the experiments' own formulations and solvers
//! (`cdts_experiments::episodes`), for research sweeps (`python -m cdts.sweep`).

use crate::convert::{value_error, vector};
use crate::options::parse_backend;
use cdts_experiments::balance::{Push, PushedBody, DURATION};
use cdts_experiments::episodes::{IkTarget, FORMULATIONS};
use nalgebra::Vector3;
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

/// The pushes of a list of dicts, at most 100.
fn pushes_of(pushes: &Bound<'_, PyAny>) -> PyResult<Vec<Push>> {
    let list: Vec<Bound<'_, PyAny>> = pushes.extract().map_err(|_| value_error("pushes: expected a list of dicts"))?;
    if list.len() > 100 {
        return Err(value_error(format!("pushes: {} pushes, more than the 100 an episode takes", list.len())));
    }
    list.iter().enumerate().map(|(k, p)| push(p, k)).collect()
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
    let pushes = pushes_of(pushes)?;
    let backend = parse_backend(backend)?;
    let algebra = algebra.to_string();
    // Seconds of simulation: let other Python threads run meanwhile.
    let outcome = py
        .detach(|| cdts_experiments::episodes::balance_plate(&algebra, backend, &pushes))
        .map_err(|e| value_error(e.to_string()))?;
    serde_json::to_string(&outcome).map_err(|e| value_error(e.to_string()))
}

/// Every `ik-basin` formulation: `(task, formulation, algebra)`.
#[pyfunction]
pub fn ik_formulations() -> Vec<(&'static str, &'static str, &'static str)> {
    FORMULATIONS.iter().map(|f| (f.task, f.name, f.algebra)).collect()
}

/// A finite 3-vector from `target[name]`.
fn point(target: &Bound<'_, PyDict>, name: &str) -> PyResult<Vector3<f64>> {
    let item = target.get_item(name)?.ok_or_else(|| value_error(format!("target: no \"{name}\"")))?;
    let v: [f64; 3] = item.extract().map_err(|_| value_error(format!("target.{name}: expected 3 numbers")))?;
    if !v.iter().all(|x| x.is_finite() && x.abs() <= 1e3) {
        return Err(value_error(format!("target.{name}: {v:?} is not finite or beyond 1 km")));
    }
    Ok(Vector3::from(v))
}

/// A unit 3-vector from `target[name]`, normalised.
fn direction(target: &Bound<'_, PyDict>, name: &str) -> PyResult<Vector3<f64>> {
    let v = point(target, name)?;
    v.try_normalize(1e-9).ok_or_else(|| value_error(format!("target.{name}: a direction cannot be zero")))
}

/// A finite number from `target[name]`, at least `low`.
fn number(target: &Bound<'_, PyDict>, name: &str, low: f64) -> PyResult<f64> {
    let item = target.get_item(name)?.ok_or_else(|| value_error(format!("target: no \"{name}\"")))?;
    let x: f64 = item.extract().map_err(|_| value_error(format!("target.{name}: expected a number")))?;
    if !(x.is_finite() && x >= low && x <= 1e3) {
        return Err(value_error(format!("target.{name}: {x} is not a finite number in [{low}, 1e3]")));
    }
    Ok(x)
}

/// The target of `task` from its dict (see `cdts.episodes.random_ik_problem`).
fn ik_target(task: &str, target: &Bound<'_, PyDict>) -> PyResult<IkTarget> {
    Ok(match task {
        "reach-point" => IkTarget::ReachPoint { point: point(target, "point")? },
        "reach-circle" => IkTarget::ReachCircle {
            center: point(target, "center")?,
            normal: direction(target, "normal")?,
            radius: number(target, "radius", 1e-3)?,
        },
        "align-axes" => IkTarget::AlignAxes,
        "absolute-axis" => IkTarget::AbsoluteAxis { raise: point(target, "raise")? },
        "reach-plane" => {
            IkTarget::ReachPlane { normal: direction(target, "normal")?, offset: number(target, "offset", -1e3)? }
        }
        other => {
            let tasks: Vec<&str> = FORMULATIONS.iter().map(|f| f.task).collect();
            return Err(value_error(format!("unknown task {other:?}: expected one of {tasks:?}")));
        }
    })
}

/// One `ik-basin` episode: `formulation` of `task` in `algebra` on `backend`, from `q0` (14 joint
/// values) towards `target` (a dict, by task): the outcome as JSON text.
#[pyfunction]
#[pyo3(signature = (task, formulation, algebra, q0, target, backend = "native"))]
pub fn ik_basin_episode(
    py: Python<'_>,
    task: &str,
    formulation: &str,
    algebra: &str,
    q0: &Bound<'_, PyAny>,
    target: &Bound<'_, PyAny>,
    backend: &str,
) -> PyResult<String> {
    let target = target.cast::<PyDict>().map_err(|_| value_error("target: expected a dict"))?;
    let target = ik_target(task, target)?;
    let q0 = vector(q0, "q0")?;
    let backend = parse_backend(backend)?;
    let (formulation, algebra) = (formulation.to_string(), algebra.to_string());
    let outcome = py
        .detach(|| cdts_experiments::episodes::ik_basin(&formulation, &algebra, backend, &target, &q0))
        .map_err(|e| value_error(e.to_string()))?;
    serde_json::to_string(&outcome).map_err(|e| value_error(e.to_string()))
}

/// The workcell's start: both arms in the Panda's ready configuration (14 values).
#[pyfunction]
pub fn ready_configuration() -> Vec<f64> {
    cdts_core::workcell::ready_configuration().to_vec()
}

/// A series of `series` (a dict of lists) by its name: `len` finite-or-NaN numbers.
fn column(series: &Bound<'_, PyDict>, name: &str, len: Option<usize>) -> PyResult<Vec<f64>> {
    let item = series.get_item(name)?.ok_or_else(|| value_error(format!("series: no \"{name}\"")))?;
    let values: Vec<f64> = item.extract().map_err(|_| value_error(format!("series.{name}: expected numbers")))?;
    match len {
        Some(n) if values.len() != n => {
            Err(value_error(format!("series.{name}: {} values, the series has {n} steps", values.len())))
        }
        _ if values.len() > 1_000_000 => Err(value_error(format!("series.{name}: more than 10^6 steps"))),
        _ => Ok(values),
    }
}

/// The outcome of a `balance-plate` run simulated elsewhere (the MuJoCo plant) under `pushes`,
/// judged by the Rust episode's own rule and bounds: `series` holds per control step `time`,
/// `tilt_deg`, `height_m` (above the start), `weld_position_m` and `weld_angle_deg` (the hands'
/// drift from their grasp), `solve_time_us` and `status` (the MPC's). The outcome as JSON text.
#[pyfunction]
pub fn balance_outcome(series: &Bound<'_, PyAny>, pushes: &Bound<'_, PyAny>) -> PyResult<String> {
    let series = series.cast::<PyDict>().map_err(|_| value_error("series: expected a dict"))?;
    let time = column(series, "time", None)?;
    let n = Some(time.len());
    let status: Vec<String> = series
        .get_item("status")?
        .ok_or_else(|| value_error("series: no \"status\""))?
        .extract()
        .map_err(|_| value_error("series.status: expected strings"))?;
    if status.len() != time.len() {
        return Err(value_error(format!(
            "series.status: {} values, the series has {} steps",
            status.len(),
            time.len()
        )));
    }
    let pushes = pushes_of(pushes)?;
    let s = cdts_experiments::balance::TimeSeries {
        tilt_deg: column(series, "tilt_deg", n)?,
        height_m: column(series, "height_m", n)?,
        weld_position_m: column(series, "weld_position_m", n)?,
        weld_angle_deg: column(series, "weld_angle_deg", n)?,
        solve_time_us: column(series, "solve_time_us", n)?,
        status,
        time,
        ..Default::default()
    };
    serde_json::to_string(&cdts_experiments::episodes::outcome(&s, &pushes)).map_err(|e| value_error(e.to_string()))
}

/// The bounds an episode is judged by (`success`): `{name: value}`.
#[pyfunction]
pub fn balance_bounds() -> Vec<(&'static str, f64)> {
    use cdts_experiments::balance as b;
    vec![
        ("tilt_deg", b::TILT_BOUND_DEG),
        ("tilt_recovered_deg", b::TILT_RECOVERED_DEG),
        ("height_loss_m", b::HEIGHT_LOSS_M),
        ("height_recovered_m", b::HEIGHT_RECOVERED_M),
        ("grasp_drift_m", b::WELD_DRIFT_M),
        ("grasp_turn_deg", b::WELD_DRIFT_DEG),
        ("recovery_s", cdts_experiments::episodes::RECOVERY_BOUND_S),
        ("push_duration_s", b::PUSH_DURATION),
    ]
}

/// A push as Python gets it back: `(time, body, force, duration)`.
type PushTuple = (f64, String, [f64; 3], f64);

/// The pushes of a list of dicts as an episode takes them, checked (bodies, times, forces) and
/// with their duration: `[(time, body, force, duration)]`.
#[pyfunction]
pub fn balance_pushes(pushes: &Bound<'_, PyAny>) -> PyResult<Vec<PushTuple>> {
    Ok(pushes_of(pushes)?.into_iter().map(|p| (p.time, p.body, p.force, p.duration)).collect())
}
