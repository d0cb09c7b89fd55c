//! Constrained control and distances from Python: `cdts.QPController` (the QP differential
//! kinematics with joint limits and vector-field inequalities of `cdts_core::qp_control`),
//! `DualArm.distance` (a distance between two placed primitives with its Jacobian row) and
//! `cdts.solve_qp` (a dense QP by Clarabel) — the code the `cross-arms` experiment runs.

use crate::arm::{AnyArms, DualArm};
use crate::convert::{value_error, vector};
use crate::instances::{for_each_pair, instance_enum};
use crate::tasks::{stack, weighted, TaskBuilder};
use cdts_conformal::{ConformalBackend, ConformalDualArm};
use cdts_core::collision::{distance, ArmShapes, Body, BodyFrames, Measure, Measuring, Placed, Shape};
use cdts_core::qp_control::{ControlStep, Obstacle, QpController, QpSettings, Workcell};
use cdts_core::robot::ArmModel;
use cdts_core::space::{CdtsBackend, DualArm as Arms};
use cdts_core::tasks::{CdtsView, Evaluator};
use cdts_solvers::qp::{QpMethod, QpProblem, QpSolver};
use nalgebra::{DMatrix, DVector, Vector3};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::Mutex;

type ConformalController<A, B> = QpController<ConformalDualArm<A, B>>;
type MotorController<A, B> = QpController<Arms<A, B>>;

instance_enum! {
    #[allow(clippy::large_enum_variant)]
    enum AnyController { cga: ConformalController, motor: MotorController }
}

fn vec3(v: &Bound<'_, PyAny>, what: &str) -> PyResult<Vector3<f64>> {
    let x = vector(v, what)?;
    if x.len() != 3 {
        return Err(value_error(format!("{what}: expected 3 numbers, found {}", x.len())));
    }
    Ok(Vector3::new(x[0], x[1], x[2]))
}

fn number(d: &Bound<'_, PyDict>, key: &str, what: &str) -> PyResult<f64> {
    let v = d.get_item(key)?.ok_or_else(|| value_error(format!("{what}: missing '{key}'")))?;
    v.extract::<f64>().map_err(|_| value_error(format!("{what}: '{key}' must be a number")))
}

fn point(d: &Bound<'_, PyDict>, key: &str, what: &str) -> PyResult<Vector3<f64>> {
    let v = d.get_item(key)?.ok_or_else(|| value_error(format!("{what}: missing '{key}'")))?;
    vec3(&v, &format!("{what}: '{key}'"))
}

/// A placed primitive from `{"body": "world" | (arm, joint), "point": [..]}`, or `"line"`
/// (`{"point", "direction"}`), `"plane"` (`{"normal", "offset"}`), `"segment"` (`[a, b]`),
/// `"sphere"` (`{"center", "radius"}`), `"capsule"` (`{"a", "b", "radius"}`).
fn placed(value: &Bound<'_, PyAny>, what: &str) -> PyResult<Placed> {
    let d = value
        .cast::<PyDict>()
        .map_err(|_| value_error(format!("{what}: expected a dict with 'body' and one shape")))?;
    let body = match d.get_item("body")? {
        None => return Err(value_error(format!("{what}: missing 'body' (\"world\" or (arm, joint))"))),
        Some(b) if b.extract::<String>().is_ok_and(|s| s == "world") => Body::World,
        Some(b) => {
            let (arm, joint): (usize, usize) =
                b.extract().map_err(|_| value_error(format!("{what}: 'body' must be \"world\" or (arm, joint)")))?;
            Body::Link { arm, joint }
        }
    };
    let kinds = ["point", "line", "plane", "segment", "sphere", "capsule"];
    let present: Vec<&str> = kinds.iter().copied().filter(|k| d.contains(*k).unwrap_or(false)).collect();
    let [kind] = present[..] else {
        return Err(value_error(format!("{what}: expected exactly one of {}", kinds.join(", "))));
    };
    let item = d.get_item(kind)?.ok_or_else(|| value_error(format!("{what}: missing '{kind}'")))?;
    let sub = |what: &str| -> PyResult<Bound<'_, PyDict>> {
        item.cast::<PyDict>().cloned().map_err(|_| value_error(format!("{what}: '{kind}' must be a dict")))
    };
    let shape = match kind {
        "point" => Shape::Point(vec3(&item, &format!("{what}: 'point'"))?),
        "line" => {
            let l = sub(what)?;
            Shape::Line { point: point(&l, "point", what)?, direction: point(&l, "direction", what)? }
        }
        "plane" => {
            let p = sub(what)?;
            Shape::Plane { normal: point(&p, "normal", what)?, offset: number(&p, "offset", what)? }
        }
        "segment" => {
            let (a, b): (Bound<'_, PyAny>, Bound<'_, PyAny>) =
                item.extract().map_err(|_| value_error(format!("{what}: 'segment' must be [a, b]")))?;
            Shape::Segment(vec3(&a, what)?, vec3(&b, what)?)
        }
        "sphere" => {
            let s = sub(what)?;
            Shape::Sphere { center: point(&s, "center", what)?, radius: number(&s, "radius", what)? }
        }
        _ => {
            let c = sub(what)?;
            Shape::Capsule { a: point(&c, "a", what)?, b: point(&c, "b", what)?, radius: number(&c, "radius", what)? }
        }
    };
    Ok(Placed { body, shape })
}

fn measure_name(m: Measure) -> &'static str {
    match m {
        Measure::Squared => "squared",
        Measure::Signed => "signed",
        Measure::Surface => "surface",
    }
}

/// `(value, measure, row)` of a distance at `q` for the arms `e`.
fn distance_of<E: Evaluator>(
    e: &E,
    dofs: [usize; 2],
    q: &[f64],
    x: &Placed,
    y: &Placed,
) -> Result<(f64, &'static str, Vec<f64>), String>
where
    <E::State as CdtsView>::Algebra: Measuring,
{
    let mut state = e.new_state();
    e.evaluate(q, &mut state).map_err(|e| e.to_string())?;
    let mut frames = BodyFrames::new(&dofs);
    frames.update_cdts(state.cdts());
    let mut row = vec![0.0; dofs[0] + dofs[1]];
    let d = distance(&frames, x, y, Some(&mut row)).map_err(|e| e.to_string())?;
    Ok((d.value, measure_name(d.measure), row))
}

fn models(arms: &AnyArms) -> [ArmModel; 2] {
    fn of<A: cdts_core::kinematics::OwnKinematics, B: CdtsBackend>(a: &Arms<A, B>) -> [ArmModel; 2] {
        [a.arm1.model().clone(), a.arm2.model().clone()]
    }
    match arms {
        AnyArms::CgaCanonical(k) => of(&k.0 .0),
        AnyArms::CgaNative(k) => of(&k.0 .0),
        AnyArms::DqCanonical(k) => of(&k.0),
        AnyArms::DqNative(k) => of(&k.0),
        AnyArms::PgaCanonical(k) => of(&k.0),
        AnyArms::PgaNative(k) => of(&k.0),
    }
}

/// `DualArm.distance(q, a, b)`: see the module's docs.
pub fn dual_arm_distance(
    arm: &DualArm,
    q: &Bound<'_, PyAny>,
    a: &Bound<'_, PyAny>,
    b: &Bound<'_, PyAny>,
) -> PyResult<(f64, String, Vec<f64>)> {
    let q = vector(q, "q")?;
    let (x, y) = (placed(a, "a")?, placed(b, "b")?);
    let m = models(&arm.arms);
    let dofs = [m[0].dof(), m[1].dof()];
    let out = match &arm.arms {
        AnyArms::CgaCanonical(k) => distance_of(&k.0, dofs, &q, &x, &y),
        AnyArms::CgaNative(k) => distance_of(&k.0, dofs, &q, &x, &y),
        AnyArms::DqCanonical(k) => distance_of(&k.0, dofs, &q, &x, &y),
        AnyArms::DqNative(k) => distance_of(&k.0, dofs, &q, &x, &y),
        AnyArms::PgaCanonical(k) => distance_of(&k.0, dofs, &q, &x, &y),
        AnyArms::PgaNative(k) => distance_of(&k.0, dofs, &q, &x, &y),
    };
    let (value, measure, row) = out.map_err(value_error)?;
    Ok((value, measure.into(), row))
}

/// The URDF's `<collision>` cylinders and spheres; without them the Panda's table, or capsules
/// between the joint origins of `radius` (0.05 m); with `radius`, always the latter.
fn shapes_of(model: &ArmModel, radius: Option<f64>) -> ArmShapes {
    if let (None, Some(own)) = (radius, ArmShapes::from_collisions(model)) {
        return own;
    }
    match radius {
        None if model.joints.len() == 7 && model.name.to_lowercase().contains("panda") => ArmShapes::panda(model),
        r => ArmShapes::between_joints(model, &vec![r.unwrap_or(0.05); model.joints.len()]),
    }
}

fn conformal<A, B>(a: &ConformalDualArm<A, B>, w: Workcell, s: QpSettings) -> Result<ConformalController<A, B>, String>
where
    A: cdts_algebra::ConformalAlgebra<Scalar = f64> + Measuring,
    B: ConformalBackend,
{
    let arms = &a.0;
    let dofs = [arms.arm1.dof(), arms.arm2.dof()];
    let limits = arms.arm1.model().joints.iter().chain(&arms.arm2.model().joints).map(|j| j.velocity).collect();
    QpController::new(a.clone(), dofs, w, limits, s).map_err(|e| e.to_string())
}

fn motor<A: Measuring + cdts_algebra::MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    a: &Arms<A, B>,
    w: Workcell,
    s: QpSettings,
) -> Result<MotorController<A, B>, String> {
    QpController::for_dual_arm(a.clone(), w, s).map_err(|e| e.to_string())
}

fn controller_of(arms: &AnyArms, w: Workcell, s: QpSettings) -> Result<AnyController, String> {
    Ok(match arms {
        AnyArms::CgaCanonical(k) => AnyController::CgaCanonical(conformal(&k.0, w, s)?),
        AnyArms::CgaNative(k) => AnyController::CgaNative(conformal(&k.0, w, s)?),
        AnyArms::DqCanonical(k) => AnyController::DqCanonical(motor(&k.0, w, s)?),
        AnyArms::DqNative(k) => AnyController::DqNative(motor(&k.0, w, s)?),
        AnyArms::PgaCanonical(k) => AnyController::PgaCanonical(motor(&k.0, w, s)?),
        AnyArms::PgaNative(k) => AnyController::PgaNative(motor(&k.0, w, s)?),
    })
}

/// The QP controller of two arms: each `step(q, tasks)` returns the joint velocity that reduces
/// the tasks subject to joint position and velocity limits and, with `collision_avoidance`,
/// vector-field inequalities keeping the monitored links (`monitored`, capsule names of each
/// arm; the Panda's links 3-7 and hand by default: 36 pairs) and the `obstacles` at least
/// `safe_distance` apart. A QP that fails is a status in the step's result, with zero velocity.
#[pyclass(module = "cdts", frozen)]
pub struct QPController {
    arm: Py<DualArm>,
    pairs: Vec<(String, String)>,
    controller: Mutex<(AnyController, ControlStep)>,
}

/// An obstacle and the `(arm, capsule)`s kept from it.
type Guarded = (Obstacle, Vec<(usize, usize)>);

fn obstacles(list: Option<&Bound<'_, PyAny>>, shapes: &[ArmShapes; 2]) -> PyResult<Vec<Guarded>> {
    let Some(list) = list else { return Ok(Vec::new()) };
    let mut out = Vec::new();
    for (i, item) in list.try_iter()?.enumerate() {
        let what = format!("obstacles[{i}]");
        let item = item?;
        let d = item.cast::<PyDict>().map_err(|_| value_error(format!("{what}: expected a dict")))?;
        let obstacle = if let Some(p) = d.get_item("plane")? {
            let p = p.cast::<PyDict>().map_err(|_| value_error(format!("{what}: 'plane' must be a dict")))?.clone();
            Obstacle::Plane { normal: point(&p, "normal", &what)?, offset: number(&p, "offset", &what)? }
        } else if let Some(s) = d.get_item("sphere")? {
            let s = s.cast::<PyDict>().map_err(|_| value_error(format!("{what}: 'sphere' must be a dict")))?.clone();
            Obstacle::Sphere { center: point(&s, "center", &what)?, radius: number(&s, "radius", &what)? }
        } else {
            return Err(value_error(format!("{what}: expected 'plane' or 'sphere'")));
        };
        let links: Vec<(usize, String)> = match d.get_item("links")? {
            Some(l) => l.extract().map_err(|_| value_error(format!("{what}: 'links' must be [(arm, name), ...]")))?,
            None => return Err(value_error(format!("{what}: missing 'links'"))),
        };
        let mut capsules = Vec::new();
        for (arm, name) in links {
            let index = shapes.get(arm).and_then(|s| s.index(&name));
            capsules.push((arm, index.ok_or_else(|| value_error(format!("{what}: no link '{name}' on arm {arm}")))?));
        }
        out.push((obstacle, capsules));
    }
    Ok(out)
}

fn step_with<E: Evaluator>(
    c: &mut QpController<E>,
    q: &[f64],
    tasks: &[(crate::tasks::Task, f64)],
    equalities: Option<&[(crate::tasks::Task, f64)]>,
    out: &mut ControlStep,
) -> Result<(), String>
where
    E::State: TaskBuilder,
    <E::State as CdtsView>::Algebra: Measuring,
{
    let tasks = stack::<E::State>(tasks).map_err(|e| e.to_string())?;
    let equalities = equalities.map(stack::<E::State>).transpose().map_err(|e| e.to_string())?;
    c.step_into(q, &tasks, equalities.as_ref(), out).map_err(|e| e.to_string())
}

#[pymethods]
impl QPController {
    #[new]
    #[pyo3(signature = (arm, gain = 5.0, damping = 1e-3, vfi_gain = 2.0, safe_distance = 0.02, influence_distance = 0.25, joint_limit_gain = 2.0, collision_avoidance = true, monitored = None, obstacles = None, radius = None, method = "clarabel"))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        arm: Bound<'_, DualArm>,
        gain: f64,
        damping: f64,
        vfi_gain: f64,
        safe_distance: f64,
        influence_distance: f64,
        joint_limit_gain: f64,
        collision_avoidance: bool,
        monitored: Option<Vec<String>>,
        obstacles: Option<&Bound<'_, PyAny>>,
        radius: Option<f64>,
        method: &str,
    ) -> PyResult<Self> {
        let method = qp_method(method)?;
        for (name, v) in
            [("gain", gain), ("damping", damping), ("vfi_gain", vfi_gain), ("joint_limit_gain", joint_limit_gain)]
        {
            if !(v.is_finite() && v >= 0.0) {
                return Err(value_error(format!("{name} must be finite and non-negative, found {v}")));
            }
        }
        for (name, v) in [("safe_distance", safe_distance), ("influence_distance", influence_distance)] {
            if !v.is_finite() {
                return Err(value_error(format!("{name} must be finite, found {v}")));
            }
        }
        if radius.is_some_and(|r| !(r.is_finite() && r >= 0.0)) {
            return Err(value_error("radius must be finite and non-negative"));
        }
        let a = arm.get();
        let m = models(&a.arms);
        let shapes = [shapes_of(&m[0], radius), shapes_of(&m[1], radius)];
        let names: Vec<String> =
            monitored.unwrap_or_else(|| Workcell::PANDA_MONITORED.iter().map(|s| s.to_string()).collect());
        for name in &names {
            if shapes.iter().any(|s| s.index(name).is_none()) {
                let known: Vec<&str> = shapes[0].capsules.iter().map(|c| c.name.as_str()).collect();
                return Err(value_error(format!(
                    "monitored: no link '{name}' on both arms (links: {})",
                    known.join(", ")
                )));
            }
        }
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        let mut workcell = Workcell::cross_arm(shapes, &refs);
        workcell.obstacles = self::obstacles(obstacles, &workcell.shapes)?;
        let pairs = workcell.pairs.iter().map(|p| (workcell.name(p.first), workcell.name(p.second))).collect();
        let settings = QpSettings {
            gain,
            damping,
            vfi_gain,
            safe_distance,
            influence_distance,
            joint_limit_gain,
            collision_avoidance,
            method,
        };
        let controller = controller_of(&a.arms, workcell, settings).map_err(value_error)?;
        Ok(QPController { arm: arm.unbind(), pairs, controller: Mutex::new((controller, ControlStep::default())) })
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!("cdts.QPController(algebra={:?}, pairs={})", self.arm.bind(py).get().algebra_name(), self.pairs.len())
    }

    /// The monitored pairs, `("arm1.link4", "arm2.hand")`, in the order of `distances`.
    #[getter]
    fn pairs(&self) -> Vec<(String, String)> {
        self.pairs.clone()
    }

    /// One step at `q`: `{"velocity", "status", "task_error", "distances", "active_constraints",
    /// "vfi_rows", "iterations", "times"}`. `tasks` and `equalities` are lists of tasks or
    /// `(task, weight)`.
    #[pyo3(signature = (q, tasks, equalities = None))]
    fn step<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        tasks: &Bound<'py, PyAny>,
        equalities: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let q = vector(q, "q")?;
        let tasks = weighted(tasks, "tasks")?;
        let equalities = equalities.map(|e| weighted(e, "equalities")).transpose()?;
        let arm = self.arm.bind(py).get();
        let step = py
            .detach(|| {
                let mut guard = self.controller.lock().map_err(|_| "a previous step panicked".to_string())?;
                let (controller, out) = &mut *guard;
                for_each_pair!(&arm.arms, controller, AnyArms, AnyController,
                (_k, c) => step_with(c, &q, &tasks, equalities.as_deref(), out),
                else Err("internal: a controller of another algebra".to_string()))?;
                Ok::<ControlStep, String>(out.clone())
            })
            .map_err(value_error)?;
        let d = PyDict::new(py);
        d.set_item("velocity", PyArray1::from_vec(py, step.velocity.iter().copied().collect()))?;
        d.set_item("status", step.status.name())?;
        d.set_item("task_error", step.task_error)?;
        d.set_item("distances", PyArray1::from_vec(py, step.distances.clone()))?;
        let names: Vec<String> = step
            .active_constraints
            .iter()
            .map(|&k| match self.pairs.get(k) {
                Some((a, b)) => format!("{a}-{b}"),
                None => format!("obstacle row {}", k - self.pairs.len()),
            })
            .collect();
        d.set_item("active_constraints", names)?;
        d.set_item("vfi_rows", step.vfi_rows)?;
        d.set_item("iterations", step.iterations)?;
        let t = PyDict::new(py);
        t.set_item("kinematics", step.times.kinematics)?;
        t.set_item("distances", step.times.distances)?;
        t.set_item("qp", step.times.qp)?;
        d.set_item("times", t)?;
        Ok(d)
    }
}

fn matrix(value: Option<&Bound<'_, PyAny>>, rows: Option<usize>, n: usize, what: &str) -> PyResult<DMatrix<f64>> {
    let Some(value) = value else { return Ok(DMatrix::zeros(0, n)) };
    let v: Vec<Vec<f64>> = value.extract().map_err(|_| value_error(format!("{what}: expected a matrix of numbers")))?;
    if v.iter().any(|r| r.len() != n) || rows.is_some_and(|m| m != v.len()) {
        return Err(value_error(format!(
            "{what}: expected {} rows of {n} numbers",
            rows.map_or("its".into(), |m| m.to_string())
        )));
    }
    Ok(DMatrix::from_fn(v.len(), n, |i, j| v[i][j]))
}

/// The QP method named `name` (`clarabel`, or `osqp` in a build with the `osqp` feature).
fn qp_method(name: &str) -> PyResult<QpMethod> {
    let names: Vec<&str> = QpMethod::ALL.iter().map(|m| m.name()).collect();
    match QpMethod::from_name(name) {
        Some(m) if m.is_available() => Ok(m),
        Some(m) => Err(value_error(format!("method: {m} is not in this build (built without the `osqp` feature)"))),
        None => Err(value_error(format!("method: '{name}' is none of {}", names.join(", ")))),
    }
}

/// `solve_qp(H, f, A=None, b=None, Aeq=None, beq=None, lower=None, upper=None, method="clarabel")`:
/// minimises `½ xᵀ H x + fᵀ x` subject to `A x ≤ b`, `Aeq x = beq` and `lower ≤ x ≤ upper`
/// (Clarabel, or OSQP); returns `(x, status)`, `x` zeros unless the status is `"solved"` or
/// `"almost-solved"`.
#[pyfunction]
#[pyo3(signature = (H, f, A = None, b = None, Aeq = None, beq = None, lower = None, upper = None, method = "clarabel"))]
#[allow(non_snake_case, clippy::too_many_arguments)]
pub fn solve_qp<'py>(
    py: Python<'py>,
    H: &Bound<'py, PyAny>,
    f: &Bound<'py, PyAny>,
    A: Option<&Bound<'py, PyAny>>,
    b: Option<&Bound<'py, PyAny>>,
    Aeq: Option<&Bound<'py, PyAny>>,
    beq: Option<&Bound<'py, PyAny>>,
    lower: Option<&Bound<'py, PyAny>>,
    upper: Option<&Bound<'py, PyAny>>,
    method: &str,
) -> PyResult<(Bound<'py, PyArray1<f64>>, String)> {
    let method = qp_method(method)?;
    let f = vector(f, "f")?;
    let n = f.len();
    let h = matrix(Some(H), Some(n), n, "H")?;
    let a = matrix(A, None, n, "A")?;
    let aeq = matrix(Aeq, None, n, "Aeq")?;
    let bound = |v: Option<&Bound<'py, PyAny>>, len: usize, what: &str| -> PyResult<DVector<f64>> {
        let v = v.map(|v| vector(v, what)).transpose()?.unwrap_or_default();
        if v.len() != len {
            return Err(value_error(format!("{what}: expected {len} numbers, found {}", v.len())));
        }
        Ok(DVector::from_vec(v))
    };
    let mut p = QpProblem::new(n, aeq.nrows(), a.nrows());
    p.hessian = h;
    p.gradient = DVector::from_vec(f);
    p.inequality_bound = bound(b, a.nrows(), "b")?;
    p.equality_bound = bound(beq, aeq.nrows(), "beq")?;
    p.inequality = a;
    p.equality = aeq;
    if lower.is_some() || upper.is_some() {
        let side = |v: Option<&Bound<'py, PyAny>>, fill: f64, what: &str| -> PyResult<DVector<f64>> {
            match v {
                Some(v) => bound(Some(v), n, what),
                None => Ok(DVector::from_element(n, fill)),
            }
        };
        p.bounds = Some((side(lower, -1e9, "lower")?, side(upper, 1e9, "upper")?));
    }
    let (me, mi, bounded) = (p.equality.nrows(), p.inequality.nrows(), p.bounds.is_some());
    let report = py.detach(|| QpSolver::with_method(method, n, me, mi, bounded).solve(&p));
    Ok((PyArray1::from_vec(py, report.x.iter().copied().collect()), report.status.to_string()))
}
