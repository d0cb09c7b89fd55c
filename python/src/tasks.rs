//! `cdts.Task`: a residual described once and built for the arm's algebra when it is used — its
//! own formulation where it has one (CGA's primitives and point pair, PGA's points), DQ-CDTS's
//! otherwise; a task an algebra cannot express is a `ValueError` saying so.

use crate::convert::{value_error, vector};
use cdts_core::robot::LENGTH_LIMIT;
use cdts_core::tasks::{MotorSource, TaskStack};
use nalgebra::Vector3;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

pub use cdts_api::tasks::TaskBuilder;
/// What a task is, in plain data: the catalogue's, built per algebra by its `TaskBuilder`.
pub use cdts_api::tasks::TaskSpec as Spec;

/// A task (residual and Jacobian), built for an arm's algebra when a solver, `Mpc` or
/// `residual` uses it. Construct with the static methods, e.g. `Task.point_pair_in_circle(c, n, r)`.
#[pyclass(module = "cdts", frozen)]
#[derive(Clone, Debug)]
pub struct Task {
    spec: Spec,
}

fn source(name: &str) -> PyResult<MotorSource> {
    match name {
        "M1" => Ok(MotorSource::Arm1),
        "M2" => Ok(MotorSource::Arm2),
        "Mr" => Ok(MotorSource::Relative),
        "Ma" => Ok(MotorSource::Absolute),
        other => Err(value_error(format!("unknown motor {other:?}: expected \"M1\", \"M2\", \"Mr\" or \"Ma\""))),
    }
}

/// A point (or direction) of 3 coordinates inside the validity range of lengths (±1e6 m, as
/// every length the package takes: `cdts_core::robot::LENGTH_LIMIT`).
fn point(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vector3<f64>> {
    let v = vector(obj, what)?;
    match v[..] {
        [x, y, z] if v.iter().all(|c| c.abs() <= LENGTH_LIMIT) => Ok(Vector3::new(x, y, z)),
        _ => Err(value_error(format!("{what}: expected 3 numbers within ±{LENGTH_LIMIT:e} m, found {v:?}"))),
    }
}

/// A positive length inside the validity range.
fn positive(x: f64, what: &str) -> PyResult<f64> {
    if x > 0.0 && x <= LENGTH_LIMIT {
        Ok(x)
    } else {
        Err(value_error(format!("{what}: expected a positive length up to {LENGTH_LIMIT:e} m, found {x}")))
    }
}

/// A signed length inside the validity range.
fn length(x: f64, what: &str) -> PyResult<f64> {
    if x.abs() <= LENGTH_LIMIT {
        Ok(x)
    } else {
        Err(value_error(format!("{what}: expected a length within ±{LENGTH_LIMIT:e} m, found {x}")))
    }
}

#[pymethods]
impl Task {
    /// `log(M̃_target M)` (eq. 15) for `source` one of `"M1" "M2" "Mr" "Ma"`, the target given as
    /// the 8 coefficients of a motor of the arm's algebra (e.g. `arm.evaluate(q0).Mr`).
    #[staticmethod]
    fn reach_motor(source_name: &str, motor: &Bound<'_, PyAny>) -> PyResult<Self> {
        let motor = vector(motor, "motor")?;
        if motor.len() != 8 || !motor.iter().all(|c| c.is_finite()) {
            return Err(value_error("motor: expected 8 finite coefficients"));
        }
        Ok(Task { spec: Spec::ReachMotor { source: source(source_name)?, motor } })
    }

    /// `log(M̃_target M)` (eq. 15) with the target a pose: a 4 x 4 homogeneous matrix, a
    /// `pinocchio.SE3`, or `(translation, quaternion)` in `quaternion_order`.
    #[staticmethod]
    #[pyo3(signature = (source_name, pose, quaternion_order = "wxyz"))]
    fn reach_pose(source_name: &str, pose: &Bound<'_, PyAny>, quaternion_order: &str) -> PyResult<Self> {
        let order = crate::poses::QuaternionOrder::parse(quaternion_order)?;
        let p = crate::poses::pose(pose, "pose", order)?;
        Ok(Task {
            spec: Spec::ReachPose { source: source(source_name)?, rotation: p.rotation, translation: p.translation },
        })
    }

    /// The origin of `source` at `target` (3 coordinates).
    #[staticmethod]
    fn position(source_name: &str, target: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(Task { spec: Spec::Position { source: source(source_name)?, target: point(target, "target")? } })
    }

    /// The end effectors `distance` apart (eq. 21: CGA `-2 X1·X2 - d²`, PGA's points, DQ's
    /// translations).
    #[staticmethod]
    fn distance(distance: f64) -> PyResult<Self> {
        Ok(Task { spec: Spec::Distance(positive(distance, "distance")?) })
    }

    /// The origin of `source` on the plane `normal · x = offset` (eq. 16 in CGA, PGA's incidence).
    #[staticmethod]
    fn point_on_plane(source_name: &str, normal: &Bound<'_, PyAny>, offset: f64) -> PyResult<Self> {
        let normal = point(normal, "normal")?;
        let offset = length(offset, "offset")?;
        Ok(Task { spec: Spec::PointOnPlane { source: source(source_name)?, normal, offset } })
    }

    /// The two end-effector lines (each `(point, direction)` in its end-effector frame) collinear
    /// (eq. 24).
    #[staticmethod]
    fn line_alignment(line1: &Bound<'_, PyAny>, line2: &Bound<'_, PyAny>) -> PyResult<Self> {
        let line = |l: &Bound<'_, PyAny>, what: &str| -> PyResult<(Vector3<f64>, Vector3<f64>)> {
            let (p, d): (Bound<'_, PyAny>, Bound<'_, PyAny>) =
                l.extract().map_err(|_| value_error(format!("{what}: expected (point, direction)")))?;
            Ok((point(&p, what)?, point(&d, what)?))
        };
        Ok(Task { spec: Spec::LineAlignment { lines: [line(line1, "line1")?, line(line2, "line2")?] } })
    }

    /// The absolute motor's `axis` parallel to itself in the world (eq. 25): e.g. z kept vertical.
    #[staticmethod]
    fn absolute_axis(axis: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(Task { spec: Spec::AbsoluteAxis(point(axis, "axis")?) })
    }

    /// CGA: the cooperative point pair through `point` (eq. 17, 22).
    #[staticmethod]
    fn cooperative_point(point_xyz: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(Task { spec: Spec::CooperativePoint(point(point_xyz, "point")?) })
    }

    /// CGA: both end effectors on the circle (eq. 19, 23: `C × P_cdts`).
    #[staticmethod]
    fn point_pair_in_circle(center: &Bound<'_, PyAny>, normal: &Bound<'_, PyAny>, radius: f64) -> PyResult<Self> {
        let (center, normal, radius) =
            (point(center, "center")?, point(normal, "normal")?, positive(radius, "radius")?);
        Ok(Task { spec: Spec::PointPairInCircle { center, normal, radius } })
    }

    /// CGA: both end effectors on the sphere (eq. 19).
    #[staticmethod]
    fn point_pair_in_sphere(center: &Bound<'_, PyAny>, radius: f64) -> PyResult<Self> {
        Ok(Task {
            spec: Spec::PointPairInSphere { center: point(center, "center")?, radius: positive(radius, "radius")? },
        })
    }

    /// CGA: the origin of `source` on the sphere (eq. 16).
    #[staticmethod]
    fn point_on_sphere(source_name: &str, center: &Bound<'_, PyAny>, radius: f64) -> PyResult<Self> {
        let (center, radius) = (point(center, "center")?, positive(radius, "radius")?);
        Ok(Task { spec: Spec::PointOnSphere { source: source(source_name)?, center, radius } })
    }

    /// `q - q0` for both arms.
    #[staticmethod]
    fn joint_target(q0: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(Task { spec: Spec::JointTarget(vector(q0, "q0")?) })
    }

    /// `q - clamp(q, lower, upper)`: zero inside the limits.
    #[staticmethod]
    fn joint_limits(lower: &Bound<'_, PyAny>, upper: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(Task { spec: Spec::JointLimits { lower: vector(lower, "lower")?, upper: vector(upper, "upper")? } })
    }

    fn __repr__(&self) -> String {
        format!("cdts.Task({:?})", self.spec)
    }

    /// Pickles as the constructor call that made it, with the numbers it kept (so that an
    /// unpickled task passed the same checks).
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let v = |x: &Vector3<f64>| [x.x, x.y, x.z];
        let (name, args) = match &self.spec {
            Spec::ReachMotor { source, motor } => ("reach_motor", (source.name(), motor.clone()).into_pyobject(py)?),
            Spec::ReachPose { source, rotation: r, translation: t } => {
                let pose = (v(t), [r.w, r.i, r.j, r.k]);
                ("reach_pose", (source.name(), pose, "wxyz").into_pyobject(py)?)
            }
            Spec::Position { source, target } => ("position", (source.name(), v(target)).into_pyobject(py)?),
            Spec::Distance(d) => ("distance", (*d,).into_pyobject(py)?),
            Spec::PointOnPlane { source, normal, offset } => {
                ("point_on_plane", (source.name(), v(normal), *offset).into_pyobject(py)?)
            }
            Spec::PointOnSphere { source, center, radius } => {
                ("point_on_sphere", (source.name(), v(center), *radius).into_pyobject(py)?)
            }
            Spec::LineAlignment { lines: [(p1, d1), (p2, d2)] } => {
                ("line_alignment", ((v(p1), v(d1)), (v(p2), v(d2))).into_pyobject(py)?)
            }
            Spec::AbsoluteAxis(axis) => ("absolute_axis", (v(axis),).into_pyobject(py)?),
            Spec::CooperativePoint(p) => ("cooperative_point", (v(p),).into_pyobject(py)?),
            Spec::PointPairInCircle { center, normal, radius } => {
                ("point_pair_in_circle", (v(center), v(normal), *radius).into_pyobject(py)?)
            }
            Spec::PointPairInSphere { center, radius } => {
                ("point_pair_in_sphere", (v(center), *radius).into_pyobject(py)?)
            }
            Spec::PointPairInPlane { .. } => {
                return Err(value_error("a point-pair-in-plane task has no Python constructor to pickle by"))
            }
            Spec::JointTarget(q0) => ("joint_target", (q0.clone(),).into_pyobject(py)?),
            Spec::JointLimits { lower, upper } => ("joint_limits", (lower.clone(), upper.clone()).into_pyobject(py)?),
        };
        crate::pickling::reduce_with(py, "Task", name, args)
    }
}

/// `(task, weight)` pairs from Python, a list of tasks or of `(task, weight)`.
pub fn weighted(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<(Task, f64)>> {
    let items: Vec<Bound<'_, PyAny>> =
        obj.extract().map_err(|_| value_error(format!("{what}: expected a list of tasks")))?;
    items
        .iter()
        .map(|item| {
            if let Ok(t) = item.cast::<Task>() {
                return Ok((t.get().clone(), 1.0));
            }
            let bad = || value_error(format!("{what}: expected a Task or a (Task, weight) pair"));
            let (t, w): (Bound<'_, PyAny>, f64) = item.extract().map_err(|_| bad())?;
            let t = t.cast::<Task>().map_err(|_| bad())?.get().clone();
            if !w.is_finite() {
                return Err(value_error(format!("{what}: weight {w} is not finite")));
            }
            Ok((t, w))
        })
        .collect()
}

/// A stack from weighted tasks, each in the states' algebra.
pub fn stack<S: TaskBuilder>(tasks: &[(Task, f64)]) -> PyResult<TaskStack<S>> {
    let mut out = TaskStack::new();
    for (task, w) in tasks {
        out.push(S::task(&task.spec).map_err(|e| value_error(e.to_string()))?, *w);
    }
    Ok(out)
}
