//! `import cdts`: the cooperative dual-task space in DQ, CGA and PGA from Python, with numpy
//! arrays (see python/README.md). The classes are thin: each call parses its arguments as
//! `cdts eval` does, runs the Rust kernel, and hands its buffers to numpy without a copy.

mod algebras;
mod arm;
mod chain;
mod closed_chain;
mod convert;
mod cooperative;
mod dynamics;
mod episodes;
mod instances;
mod kernel;
mod kernels;
mod options;
mod pickling;
mod poses;
mod qp_control;
mod solve;
mod tasks;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// The self-contained 3-D page (HTML) of a result file's JSON text: its ``"view"`` (as ``cdts
/// experiments`` writes it), the same page as ``cdts view``. ``ValueError`` when the text has no
/// view or a malformed one.
#[pyfunction]
fn view_page(result_json: &str) -> PyResult<String> {
    cdts_view::page_of_result(result_json, &cdts_view::built_in_meshes).map_err(PyValueError::new_err)
}

/// The built-in Panda's shape for a 3-D page's ``"robots"`` (JSON text): its moving joints and
/// its meshes on its bodies, as ``cdts experiments`` writes it. A scene's ``"arms"`` place it
/// (``{"robot": 0, "base": [x, y, z, w, i, j, k]}``) and its frames' ``"q"`` move it.
#[pyfunction]
fn panda_view_robot() -> PyResult<String> {
    let model = cdts_core::robot::panda(cdts_core::workcell::DEFAULT_EE_FRAME)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    serde_json::to_string(&cdts_view::robot_shape("Panda", &model)).map_err(|e| PyValueError::new_err(e.to_string()))
}

/// The JSON Schema (draft 2020-12) of a batch interface, ``"eval"`` or ``"dynamics"``, as JSON
/// text ``{"request": ..., "response": ...}`` (the same as ``cdts schema NAME``).
#[pyfunction]
fn schema(name: &str) -> PyResult<String> {
    let schema = cdts_api::schema::of(name).map_err(PyValueError::new_err)?;
    serde_json::to_string(&schema).map_err(|e| PyValueError::new_err(e.to_string()))
}

/// A pose as ``(xyz, quaternion wxyz)`` lists.
fn pose_lists(p: &cdts_core::robot::Pose) -> (Vec<f64>, Vec<f64>) {
    let q = p.rotation.quaternion();
    (p.translation.iter().copied().collect(), vec![q.w, q.i, q.j, q.k])
}

/// The link tree of a URDF text, as the Rust reader reads it (the project's one URDF reader):
/// ``{"name", "links": [{"name", "inertial": {"mass", "xyz", "quaternion", "inertia"} or None}],
/// "joints": [{"name", "type", "parent", "child", "xyz", "quaternion", "axis", "limit": {"lower",
/// "upper", "effort", "velocity"} or None}]}`` (quaternions w, x, y, z; inertia ixx, ixy, ixz,
/// iyy, iyz, izz). ``ValueError`` for a text that is not such a URDF.
#[pyfunction]
fn urdf_tree<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    use pyo3::types::PyDict;
    if text.len() as u64 > cdts_core::robot::URDF_SIZE_LIMIT {
        return Err(PyValueError::new_err("the URDF text is larger than the 64 MiB a URDF may be"));
    }
    let tree = cdts_core::robot::urdf_xml::parse(text).map_err(|e| PyValueError::new_err(e.to_string()))?;
    let out = PyDict::new(py);
    out.set_item("name", &tree.name)?;
    let mut links = Vec::new();
    for link in &tree.links {
        let d = PyDict::new(py);
        d.set_item("name", &link.name)?;
        let inertial = match &link.inertial {
            None => None,
            Some(i) => {
                let e = PyDict::new(py);
                let (xyz, quaternion) = pose_lists(&i.origin);
                e.set_item("mass", i.mass)?;
                e.set_item("xyz", xyz)?;
                e.set_item("quaternion", quaternion)?;
                e.set_item("inertia", i.inertia.to_vec())?;
                Some(e)
            }
        };
        d.set_item("inertial", inertial)?;
        links.push(d);
    }
    out.set_item("links", links)?;
    let mut joints = Vec::new();
    for joint in &tree.joints {
        let d = PyDict::new(py);
        let (xyz, quaternion) = pose_lists(&joint.origin);
        for (key, value) in
            [("name", &joint.name), ("type", &joint.kind), ("parent", &joint.parent), ("child", &joint.child)]
        {
            d.set_item(key, value)?;
        }
        d.set_item("xyz", xyz)?;
        d.set_item("quaternion", quaternion)?;
        d.set_item("axis", joint.axis.to_vec())?;
        let limit = match &joint.limit {
            None => None,
            Some(l) => {
                let e = PyDict::new(py);
                e.set_item("lower", l.lower)?;
                e.set_item("upper", l.upper)?;
                e.set_item("effort", l.effort)?;
                e.set_item("velocity", l.velocity)?;
                Some(e)
            }
        };
        d.set_item("limit", limit)?;
        joints.push(d);
    }
    out.set_item("joints", joints)?;
    Ok(out)
}

#[pymodule]
fn _cdts(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<arm::DualArm>()?;
    m.add_class::<chain::Chain>()?;
    m.add_class::<dynamics::Dynamics>()?;
    m.add_class::<closed_chain::ClosedChain>()?;
    m.add_class::<convert::Evaluation>()?;
    m.add_class::<tasks::Task>()?;
    m.add_class::<solve::Mpc>()?;
    m.add_class::<qp_control::QPController>()?;
    m.add_function(wrap_pyfunction!(qp_control::solve_qp, m)?)?;
    m.add_function(wrap_pyfunction!(solve::solve, m)?)?;
    m.add_function(wrap_pyfunction!(solve::residual, m)?)?;
    m.add_function(wrap_pyfunction!(view_page, m)?)?;
    m.add_function(wrap_pyfunction!(panda_view_robot, m)?)?;
    m.add_function(wrap_pyfunction!(episodes::balance_plate_episode, m)?)?;
    m.add_function(wrap_pyfunction!(episodes::ik_basin_episode, m)?)?;
    m.add_function(wrap_pyfunction!(episodes::ik_formulations, m)?)?;
    m.add_function(wrap_pyfunction!(episodes::ready_configuration, m)?)?;
    m.add_function(wrap_pyfunction!(episodes::balance_outcome, m)?)?;
    m.add_function(wrap_pyfunction!(episodes::balance_bounds, m)?)?;
    m.add_function(wrap_pyfunction!(episodes::balance_pushes, m)?)?;
    m.add_function(wrap_pyfunction!(schema, m)?)?;
    m.add_function(wrap_pyfunction!(urdf_tree, m)?)?;
    m.add_function(wrap_pyfunction!(cooperative::cooperative_evaluate, m)?)?;
    m.add_class::<algebras::dq::Dq>()?;
    for f in [
        wrap_pyfunction!(algebras::dq::cross, m)?,
        wrap_pyfunction!(algebras::dq::dot, m)?,
        wrap_pyfunction!(algebras::dq::is_unit, m)?,
        wrap_pyfunction!(algebras::dq::is_pure, m)?,
        wrap_pyfunction!(algebras::dq::is_quaternion, m)?,
    ] {
        m.add_function(f)?;
    }
    algebras::cga::register(m)?;
    algebras::pga::register(m)?;
    m.add("DQ_threshold", algebras::dq::THRESHOLD)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    // The built-in Panda's URDF, for scenes built around the same model (the MuJoCo example).
    m.add("PANDA_URDF", cdts_core::robot::PANDA_URDF)?;
    Ok(())
}
