//! The `ik-basin` episode: one of the paper's inverse-kinematics tasks (the experiments'
//! formulations and solvers, [`crate::scenarios`]) solved once from a given start towards a given
//! target, and judged by the task's own geometry at the solution, measured apart from the solver
//! (by DQ forward kinematics), so that a solver that stops early on a wrong answer does not count
//! as converged.

use crate::error::ExperimentError;
use crate::scenarios::{arms, augmented_lagrangian, circle_distance, constrained, gauss_newton};
use crate::{bounded, run_constrained, ConstrainedSolver};
use cdts_algebra::{Backend, LogConvention, MotorAlgebra, MotorChart, RigidMotion};
use cdts_cga::{Circle, Plane};
use cdts_conformal::tasks::{self as conformal, axis_line};
use cdts_conformal::{ConformalBackend, ConformalDualArm};
use cdts_core::space::{CdtsBackend, DualArm};
use cdts_core::tasks::generic::{self, line_element};
use cdts_core::tasks::problem::TaskProblem;
use cdts_core::tasks::{Evaluator, F64Evaluator, MotorSource, TaskStack};
use cdts_solvers::least_squares;
use nalgebra::Vector3;
use serde::Serialize;
use std::time::Instant;

type Cga = cdts_cga::Motor<f64>;
type Dq = cdts_dq::DualQuaternion<f64>;
type Pga = cdts_pga::Motor<f64>;

/// The target of one of the paper's inverse-kinematics tasks.
#[derive(Clone, Debug, PartialEq)]
pub enum IkTarget {
    /// `reach-point` (eq. 22): either end effector at `point`.
    ReachPoint {
        /// The point (m).
        point: Vector3<f64>,
    },
    /// `reach-circle` (eq. 23): both end effectors on the circle, the relative motor kept close
    /// to its start.
    ReachCircle {
        /// The circle's centre (m).
        center: Vector3<f64>,
        /// Its plane's normal (unit).
        normal: Vector3<f64>,
        /// Its radius (m).
        radius: f64,
    },
    /// `align-axes` (eq. 24): the end effectors' x-axes collinear (no parameter).
    AlignAxes,
    /// `absolute-axis` (eq. 25): the absolute frame moved by `raise` from its start, its z-axis
    /// kept vertical.
    AbsoluteAxis {
        /// The absolute frame's displacement (m).
        raise: Vector3<f64>,
    },
    /// `reach-plane` (Section III-B): both end effectors on the plane `normal · p = offset`.
    ReachPlane {
        /// The plane's normal (unit).
        normal: Vector3<f64>,
        /// Its offset along the normal (m).
        offset: f64,
    },
}

impl IkTarget {
    /// The task's experiment name (`"reach-point"`, ...).
    pub fn task(&self) -> &'static str {
        match self {
            IkTarget::ReachPoint { .. } => "reach-point",
            IkTarget::ReachCircle { .. } => "reach-circle",
            IkTarget::AlignAxes => "align-axes",
            IkTarget::AbsoluteAxis { .. } => "absolute-axis",
            IkTarget::ReachPlane { .. } => "reach-plane",
        }
    }
}

/// One formulation of a task in one algebra, as the experiments write it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Formulation {
    /// The task's experiment name.
    pub task: &'static str,
    /// The formulation's name: `"point-pair"` (the cooperative point pair, CGA's own),
    /// `"lines"`, `"axis-constraint"` or `"individual"` (per-arm residuals, stacked).
    pub name: &'static str,
    /// `"cga"`, `"dq"` or `"pga"`.
    pub algebra: &'static str,
}

const fn formulation(task: &'static str, name: &'static str, algebra: &'static str) -> Formulation {
    Formulation { task, name, algebra }
}

/// Every formulation an `ik-basin` episode solves: the experiments' own.
pub const FORMULATIONS: [Formulation; 12] = [
    formulation("reach-point", "point-pair", "cga"),
    formulation("reach-circle", "point-pair", "cga"),
    formulation("align-axes", "lines", "cga"),
    formulation("align-axes", "lines", "dq"),
    formulation("align-axes", "lines", "pga"),
    formulation("absolute-axis", "axis-constraint", "cga"),
    formulation("absolute-axis", "axis-constraint", "dq"),
    formulation("absolute-axis", "axis-constraint", "pga"),
    formulation("reach-plane", "individual", "cga"),
    formulation("reach-plane", "individual", "dq"),
    formulation("reach-plane", "individual", "pga"),
    formulation("reach-plane", "point-pair", "cga"),
];

/// The task error (m or, for directions, the sine of the angle) under which an episode converged.
pub const CONVERGED: f64 = 1e-6;

/// The outcome of one `ik-basin` episode.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct IkOutcome {
    /// The task error at the solution is at most [`CONVERGED`].
    pub converged: bool,
    /// The solver's exit status.
    pub status: String,
    /// Iterations (inner iterations, summed, for a constrained solve).
    pub iterations: usize,
    /// The objective's final norm.
    pub residual_norm: f64,
    /// The constraints' final norm (`|c|∞`), for a constrained formulation.
    pub constraint_norm: Option<f64>,
    /// The task's own error at the solution (see [`task_error`]); infinite if not finite.
    pub task_error: f64,
    /// Wall time of the solve (µs): a timing field, not reproducible.
    pub solve_us: f64,
}

/// A solve's raw result.
struct Solved {
    q: Vec<f64>,
    status: String,
    iterations: usize,
    residual_norm: f64,
    constraint_norm: Option<f64>,
    solve_us: f64,
}

/// One episode: `formulation` (one of [`FORMULATIONS`] for `target`'s task, by name and algebra)
/// on `backend`, from `q0` (14 joint values) towards `target`.
pub fn ik_basin(
    name: &str,
    algebra: &str,
    backend: Backend,
    target: &IkTarget,
    q0: &[f64],
) -> Result<IkOutcome, ExperimentError> {
    let Some(f) = FORMULATIONS.iter().find(|f| f.task == target.task() && f.name == name && f.algebra == algebra)
    else {
        let known: Vec<String> = FORMULATIONS
            .iter()
            .filter(|f| f.task == target.task())
            .map(|f| format!("{} in {}", f.name, f.algebra))
            .collect();
        return Err(ExperimentError::Failed(format!(
            "{}: no formulation {name:?} in {algebra:?}; there are: {}",
            target.task(),
            known.join(", ")
        )));
    };
    if q0.len() != 14 || !q0.iter().all(|q| q.is_finite()) {
        return Err(ExperimentError::Failed(format!("q0: expected 14 finite joint values, found {}", q0.len())));
    }
    // One DQ workcell measures the absolute frame's goal and the solution's error.
    let dq = arms::<Dq, cdts_algebra::Native>()?;
    let goal = absolute_goal(&dq, target, q0)?;
    let solved = cdts_api::with_backend!(backend, B => solve::<B>(f, target, goal, q0))?;
    let task_error = error_at(&dq, target, goal, &solved.q)?;
    Ok(IkOutcome {
        converged: task_error <= CONVERGED,
        status: solved.status,
        iterations: solved.iterations,
        residual_norm: solved.residual_norm,
        constraint_norm: solved.constraint_norm,
        task_error,
        solve_us: solved.solve_us,
    })
}

/// Gauss-Newton within the joint limits, as the experiments solve.
fn least_squares_once<E: F64Evaluator>(e: &E, objective: &TaskStack<E::State>, q0: &[f64]) -> Solved {
    let start = Instant::now();
    let r = least_squares::solve(&mut TaskProblem::new(e, objective), q0, &bounded(e, gauss_newton()));
    Solved {
        solve_us: start.elapsed().as_secs_f64() * 1e6,
        q: r.x,
        status: r.status.to_string(),
        iterations: r.iterations,
        residual_norm: r.residual_norm,
        constraint_norm: None,
    }
}

fn constrained_once<E: F64Evaluator>(
    e: &E,
    objective: &TaskStack<E::State>,
    constraint: &TaskStack<E::State>,
    q0: &[f64],
    solver: &ConstrainedSolver,
) -> Solved {
    let start = Instant::now();
    let (status, q, iterations, residual_norm, constraint_norm, _, _) =
        run_constrained(&mut TaskProblem::constrained(e, objective, constraint), q0, solver);
    let solve_us = start.elapsed().as_secs_f64() * 1e6;
    Solved { q, status, iterations, residual_norm, constraint_norm: Some(constraint_norm), solve_us }
}

/// `goal`: where `absolute-axis` moves the absolute frame ([`absolute_goal`]).
fn solve<B: ConformalBackend>(
    f: &Formulation,
    target: &IkTarget,
    goal: Vector3<f64>,
    q0: &[f64],
) -> Result<Solved, ExperimentError> {
    match (target, f.algebra) {
        (IkTarget::ReachPoint { point }, _) => {
            let e = ConformalDualArm(arms::<Cga, B>()?);
            Ok(least_squares_once(&e, &TaskStack::new().with(conformal::CooperativePointReach::new(point), 1.0), q0))
        }
        (IkTarget::ReachCircle { center, normal, radius }, _) => reach_circle::<B>(center, normal, *radius, q0),
        (IkTarget::AlignAxes, "cga") => {
            let e = ConformalDualArm(arms::<Cga, B>()?);
            let x = axis_line::<Cga>(&Vector3::x())?;
            Ok(least_squares_once(&e, &TaskStack::new().with(conformal::LineAlignment { line1: x, line2: x }, 1.0), q0))
        }
        (IkTarget::AlignAxes, "dq") => motor_lines::<Dq, B>(q0),
        (IkTarget::AlignAxes, _) => motor_lines::<Pga, B>(q0),
        (IkTarget::AbsoluteAxis { .. }, algebra) => absolute_axis::<B>(algebra, &goal, q0),
        (IkTarget::ReachPlane { normal, offset }, algebra) => reach_plane::<B>(f.name, algebra, normal, *offset, q0),
    }
}

fn reach_circle<B: ConformalBackend>(
    center: &Vector3<f64>,
    normal: &Vector3<f64>,
    radius: f64,
    q0: &[f64],
) -> Result<Solved, ExperimentError> {
    let e = ConformalDualArm(arms::<Cga, B>()?);
    let circle = Circle::from_center_radius_normal(center, radius, normal)?;
    let mut s = e.new_state();
    e.evaluate(q0, &mut s)?;
    let keep = generic::MotorTarget::new(MotorSource::Relative, &s.cdts.relative, LogConvention::Decoupled);
    let (objective, constraint) =
        (TaskStack::new().with(keep, 1.0), TaskStack::new().with(conformal::Containment { target: circle }, 1.0));
    Ok(constrained_once(&e, &objective, &constraint, q0, &augmented_lagrangian(&e)))
}

fn motor_lines<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(q0: &[f64]) -> Result<Solved, ExperimentError> {
    let x = line_element::<A>(&Vector3::zeros(), &Vector3::x())?;
    let e = arms::<A, B>()?;
    Ok(least_squares_once(&e, &TaskStack::new().with(generic::LineAlignment { line1: x, line2: x }, 1.0), q0))
}

/// Where `absolute-axis` moves the absolute frame: its start moved by `raise` (the origin for
/// the other tasks, which have no such goal).
fn absolute_goal(dq: &DualArm<Dq>, target: &IkTarget, q0: &[f64]) -> Result<Vector3<f64>, ExperimentError> {
    let IkTarget::AbsoluteAxis { raise } = target else { return Ok(Vector3::zeros()) };
    let mut s = dq.state();
    dq.evaluate(q0, &mut s)?;
    Ok(s.absolute.translation() + raise)
}

fn absolute_axis<B: ConformalBackend>(
    algebra: &str,
    target: &Vector3<f64>,
    q0: &[f64],
) -> Result<Solved, ExperimentError> {
    let raise = TaskStack::new().with(generic::Position { source: MotorSource::Absolute, target: *target }, 1.0);
    match algebra {
        "cga" => {
            let e = ConformalDualArm(arms::<Cga, B>()?);
            let axis = conformal::AbsoluteAxis { line: axis_line::<Cga>(&Vector3::z())? };
            Ok(constrained_once(&e, &raise, &TaskStack::new().with(axis, 1.0), q0, &constrained(&e)))
        }
        "dq" => motor_axis::<Dq, B>(target, q0),
        _ => motor_axis::<Pga, B>(target, q0),
    }
}

fn motor_axis<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    target: &Vector3<f64>,
    q0: &[f64],
) -> Result<Solved, ExperimentError> {
    let e = arms::<A, B>()?;
    let axis = generic::AbsoluteAxis { line: line_element::<A>(&Vector3::zeros(), &Vector3::z())? };
    let raise = TaskStack::new().with(generic::Position { source: MotorSource::Absolute, target: *target }, 1.0);
    Ok(constrained_once(&e, &raise, &TaskStack::new().with(axis, 1.0), q0, &constrained(&e)))
}

fn reach_plane<B: ConformalBackend>(
    name: &str,
    algebra: &str,
    normal: &Vector3<f64>,
    offset: f64,
    q0: &[f64],
) -> Result<Solved, ExperimentError> {
    match (name, algebra) {
        ("point-pair", _) | ("individual", "cga") => {
            let e = ConformalDualArm(arms::<Cga, B>()?);
            let plane = Plane::from_normal_distance(normal, offset)?;
            let stack = if name == "point-pair" {
                TaskStack::new().with(conformal::Containment { target: plane }, 1.0)
            } else {
                let point_on = |source| conformal::PrimitiveReach::<Cga, cdts_cga::Point<f64>>::point(source, &plane);
                let (Some(p1), Some(p2)) = (point_on(MotorSource::Arm1), point_on(MotorSource::Arm2)) else {
                    return Err(ExperimentError::Failed("reach-plane: invalid grades".into()));
                };
                TaskStack::new().with(p1, 1.0).with(p2, 1.0)
            };
            Ok(least_squares_once(&e, &stack, q0))
        }
        (_, "dq") => per_arm_plane::<Dq, B>(normal, offset, q0),
        _ => per_arm_plane::<Pga, B>(normal, offset, q0),
    }
}

/// `reach-plane` per arm in a motor algebra `A`: `[n·t1 - d; n·t2 - d]`.
fn per_arm_plane<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    normal: &Vector3<f64>,
    offset: f64,
    q0: &[f64],
) -> Result<Solved, ExperimentError> {
    let per_arm = |source| generic::PointOnPlane::new(source, normal, offset);
    let stack = TaskStack::new().with(per_arm(MotorSource::Arm1)?, 1.0).with(per_arm(MotorSource::Arm2)?, 1.0);
    Ok(least_squares_once(&arms::<A, B>()?, &stack, q0))
}

/// The task's error at `q`, from DQ forward kinematics: `reach-point`, the nearer end effector's
/// distance to the point; `reach-circle`, the farther one's distance to the circle;
/// `align-axes`, the larger of `|u1 × u2|` and `|(p2 - p1) × u1|`; `absolute-axis`, the larger
/// of `|z × e3|` and the absolute frame's distance to its target; `reach-plane`, the farther end
/// effector's distance to the plane. Infinite if `q` or the error is not finite.
pub fn task_error(target: &IkTarget, q0: &[f64], q: &[f64]) -> Result<f64, ExperimentError> {
    let dq = arms::<Dq, cdts_algebra::Native>()?;
    error_at(&dq, target, absolute_goal(&dq, target, q0)?, q)
}

/// [`task_error`] by the DQ workcell `dq`, the absolute frame's goal known.
fn error_at(dq: &DualArm<Dq>, target: &IkTarget, goal: Vector3<f64>, q: &[f64]) -> Result<f64, ExperimentError> {
    if !q.iter().all(|x| x.is_finite()) {
        return Ok(f64::INFINITY);
    }
    let mut s = dq.state();
    dq.evaluate(q, &mut s)?;
    let [(r1, p1), (r2, p2)] = [&s.arm1.ee, &s.arm2.ee].map(|m| m.to_rotation_translation());
    let error = match target {
        IkTarget::ReachPoint { point } => (p1 - point).norm().min((p2 - point).norm()),
        IkTarget::ReachCircle { center, normal, radius } => {
            circle_distance(&p1, center, normal, *radius).max(circle_distance(&p2, center, normal, *radius))
        }
        IkTarget::AlignAxes => {
            let (u1, u2) = (r1 * Vector3::x(), r2 * Vector3::x());
            u1.cross(&u2).norm().max((p2 - p1).cross(&u1).norm())
        }
        IkTarget::AbsoluteAxis { .. } => {
            let (r, t) = s.absolute.to_rotation_translation();
            (r * Vector3::z()).cross(&Vector3::z()).norm().max((t - goal).norm())
        }
        IkTarget::ReachPlane { normal, offset } => {
            (normal.dot(&p1) - offset).abs().max((normal.dot(&p2) - offset).abs())
        }
    };
    Ok(if error.is_finite() { error } else { f64::INFINITY })
}

#[cfg(test)]
mod tests {
    use super::*;
    use cdts_core::workcell::ready_configuration;

    fn targets() -> [IkTarget; 5] {
        [
            IkTarget::ReachPoint { point: Vector3::new(0.45, 0.32, 0.32) },
            IkTarget::ReachCircle { center: Vector3::new(0.45, 0.0, 0.42), normal: Vector3::x(), radius: 0.3 },
            IkTarget::AlignAxes,
            IkTarget::AbsoluteAxis { raise: Vector3::new(0.0, 0.0, 0.15) },
            IkTarget::ReachPlane { normal: Vector3::new(-0.35, 0.0, 1.0).normalize(), offset: 0.14 },
        ]
    }

    #[test]
    fn every_formulation_converges_on_the_experiments_targets_and_repeats_bit_for_bit() {
        let mut q0 = ready_configuration();
        // The experiments' tilted start, which absolute-axis needs to have work to do.
        (q0[5], q0[3], q0[12]) = (q0[5] + 0.35, q0[3] + 0.2, q0[12] - 0.25);
        for target in targets() {
            for f in FORMULATIONS.iter().filter(|f| f.task == target.task()) {
                for backend in [Backend::Native, Backend::Canonical] {
                    let a = ik_basin(f.name, f.algebra, backend, &target, &q0).unwrap();
                    assert!(a.converged && a.task_error <= CONVERGED, "{f:?} {backend:?}: {a:?}");
                    let b = ik_basin(f.name, f.algebra, backend, &target, &q0).unwrap();
                    assert_eq!(IkOutcome { solve_us: 0.0, ..a }, IkOutcome { solve_us: 0.0, ..b });
                }
            }
        }
    }

    #[test]
    fn the_task_error_is_the_geometry_not_the_solver() {
        // At the start, nothing is reached: the errors are the start's distances, well above 1e-6.
        let q0 = ready_configuration();
        for target in targets() {
            let e = task_error(&target, &q0, &q0).unwrap();
            assert!(e > 1e-3, "{}: {e}", target.task());
        }
        assert_eq!(task_error(&targets()[0], &q0, &[f64::NAN; 14]).unwrap(), f64::INFINITY);
    }

    #[test]
    fn unknown_formulations_and_bad_starts_are_errors() {
        let q0 = ready_configuration();
        let e = ik_basin("lines", "dq", Backend::Native, &targets()[0], &q0).unwrap_err().to_string();
        assert!(e.contains("reach-point") && e.contains("point-pair in cga"), "{e}");
        let e = ik_basin("lines", "dq", Backend::Native, &IkTarget::AlignAxes, &q0[..7]).unwrap_err();
        assert!(e.to_string().contains("14 finite"), "{e}");
    }
}
