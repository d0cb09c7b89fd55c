//! `balance-plate` (paper Section IV-D, eq. 26): MPC (iLQR, horizon 10, dt = 0.01 s, a fixed
//! iteration budget per step, warm-started) lifts a plate held by both arms 20 cm, then holds
//! it level with the grasp kept while one arm and then the other is pushed. The state cost is
//! built from the CDTS tasks, written once and instantiated for CGA (conformal lines) and DQ
//! (Plücker lines). The plant (simulated at 1 kHz) is by default both arms and the plate welded
//! to both hands, one closed chain ([`crate::welded`]), under a computed-torque controller
//! (`τ = RNEA(q, q̇, q̈_mpc + Kp e + Kd ė) + Jᵀ F_plate`, clamped to the effort limits) with
//! pushes as end-effector forces, and checked over the whole run; or the joint-space double
//! integrator the MPC plans with, with pushes as joint displacements and velocity impulses.
//!
//! Weights were tuned on this machine; stiffer grasp weights (100) make the 0.1 s-horizon MPC
//! oscillate and lose the plate under the rigid-body pushes (measured), softer ones keep it.

use super::chart::{Bound, Chart, Curve, Panel};
use super::{Check, Experiment};
use crate::error::ExperimentError;
use crate::welded::WeldedPlant;
use cdts_algebra::MotorChart;
use cdts_algebra::{lit, to_f64, ConformalAlgebra, LogConvention, MotorAlgebra, RigidMotion};
use cdts_cga::Motor;
use cdts_conformal::tasks as conformal;
use cdts_conformal::ConformalBackend;
use cdts_conformal::ConformalDualArm;
use cdts_core::kinematics::OwnKinematics;
use cdts_core::space::CdtsBackend;
use cdts_core::space::{CdtsState, DualArm};
use cdts_core::tasks::control::TaskCost;
use cdts_core::tasks::generic::{self, line_element};
use cdts_core::tasks::{pose, CdtsView, Evaluator, F64Evaluator, MotorSource, Residual, TaskStack};
use cdts_core::workcell::{ready_configuration, two_pandas, DEFAULT_EE_FRAME};
use cdts_dq::DualQuaternion;
use cdts_solvers::{DoubleIntegrator, Dynamics, IlqrOptions, Mpc};
use nalgebra::{DVector, Vector3};
use serde::Serialize;
use std::time::Instant;

type Cga = Motor<f64>;
type Dq = DualQuaternion<f64>;

/// Control period (s) and horizon of the MPC.
pub const DT: f64 = 0.01;
/// Horizon (steps).
pub const HORIZON: usize = 10;
/// Plant integration step (s).
pub const PLANT_DT: f64 = 0.001;
/// Simulated duration (s), as the MuJoCo run's.
pub const DURATION: f64 = 7.0;
/// End of the lifting phase (s).
pub const LIFT_END: f64 = 1.5;
/// Height of the lift (m).
pub const LIFT: f64 = 0.2;

/// The simulated robots.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum PlantKind {
    /// Both arms' rigid-body dynamics (URDF inertias) and the plate welded to both hands, one
    /// closed chain under gravity ([`crate::welded`]), driven by a computed-torque controller at
    /// 1 kHz that tracks the MPC's accelerations and carries the plate (the default).
    RigidBody,
    /// The joint-space double integrator the MPC plans with.
    DoubleIntegrator,
}

impl PlantKind {
    /// Name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            PlantKind::RigidBody => "rigid-body",
            PlantKind::DoubleIntegrator => "double-integrator",
        }
    }
}

/// Gains of the computed-torque controller: `q̈_ref = q̈_mpc + Kp (q_des - q) + Kd (v_des - v)`.
pub const KP: f64 = 400.0;
/// Derivative gain (critically damped with [`KP`]).
pub const KD: f64 = 40.0;
/// How long a push force lasts (s).
pub const PUSH_DURATION: f64 = 0.1;

/// The body a push acts on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PushedBody {
    /// Link `link` (1 to 7: the body that joint `link` moves) of arm `arm` (0 or 1).
    Link {
        /// 0 = left, 1 = right.
        arm: usize,
        /// 1 to 7.
        link: usize,
    },
    /// The plate.
    Plate,
}

impl PushedBody {
    /// The body's name in the MuJoCo scene (`a2_panda_link4`, `plate`).
    pub fn name(self) -> String {
        match self {
            PushedBody::Link { arm, link } => format!("a{}_panda_link{link}", arm + 1),
            PushedBody::Plate => "plate".into(),
        }
    }
}

/// A push: from `time`, for [`PUSH_DURATION`], a force on one body at its centre of mass (the
/// rigid-body plant; the MuJoCo run's `xfrc_applied`), or on the double integrator, which has no
/// bodies, a joint displacement and velocity impulse of both arms.
#[derive(Clone, Debug, Serialize)]
pub struct Push {
    /// When (s).
    pub time: f64,
    /// How long the force acts (s).
    pub duration: f64,
    /// The pushed body, named as in the MuJoCo scene.
    pub body: String,
    /// The body, typed.
    #[serde(skip)]
    pub target: PushedBody,
    /// The force (N, world axes).
    pub force: [f64; 3],
    /// The double integrator's stand-in: a displacement of `[q1; q2]` (rad).
    pub joint_displacement: [f64; 14],
    /// And a velocity impulse (rad/s).
    pub joint_impulse: [f64; 14],
}

impl Push {
    /// A push of `force` (N, world axes) on `target` from `time` for [`PUSH_DURATION`], on the
    /// rigid-body plant (no double-integrator stand-in).
    pub fn force(time: f64, target: PushedBody, force: [f64; 3]) -> Push {
        push(time, target, force, [0.0; 14], [0.0; 14])
    }
}

fn push(time: f64, target: PushedBody, force: [f64; 3], displacement: [f64; 14], impulse: [f64; 14]) -> Push {
    let body = target.name();
    Push {
        time,
        duration: PUSH_DURATION,
        body,
        target,
        force,
        joint_displacement: displacement,
        joint_impulse: impulse,
    }
}

/// `[a; b]` of two arms' joint vectors.
fn both(a: [f64; 7], b: [f64; 7]) -> [f64; 14] {
    std::array::from_fn(|i| if i < 7 { a[i] } else { b[i - 7] })
}

/// The pushes of the experiment, the MuJoCo run's (`python/examples/balance_plate_mujoco.py`):
/// at 2 s on the right arm's link 4, at 3.5 s on the left arm's link 5, at 5 s on the plate.
pub fn pushes() -> Vec<Push> {
    let z = [0.0; 7];
    vec![
        push(
            2.0,
            PushedBody::Link { arm: 1, link: 4 },
            [0.0, 30.0, 0.0],
            both(z, [0.06, -0.05, 0.04, 0.05, 0.0, 0.03, 0.0]),
            both(z, [0.5, -0.4, 0.0, 0.3, 0.0, 0.2, 0.0]),
        ),
        push(
            3.5,
            PushedBody::Link { arm: 0, link: 5 },
            [10.0, -20.0, 10.0],
            both([-0.05, 0.04, 0.0, -0.04, 0.05, 0.0, 0.0], z),
            both([-0.4, 0.3, 0.2, 0.0, -0.3, 0.0, 0.0], z),
        ),
        push(
            5.0,
            PushedBody::Plate,
            [8.0, 0.0, -10.0],
            both([0.04, 0.05, 0.0, 0.04, 0.0, -0.03, 0.0], [-0.04, -0.03, 0.03, 0.0, 0.04, 0.0, 0.0]),
            both([0.3, 0.3, 0.0, 0.2, 0.0, -0.2, 0.0], [-0.3, -0.2, 0.2, 0.0, 0.3, 0.0, 0.0]),
        ),
    ]
}

/// The time series of one run.
#[derive(Clone, Debug, Default, Serialize)]
pub struct TimeSeries {
    /// `"cga"` or `"dq"`.
    pub algebra: String,
    /// The simulated plant.
    pub plant: String,
    /// Time of each control step (s).
    pub time: Vec<f64>,
    /// Plate tilt: angle between the absolute frame's z-axis and the vertical (degrees).
    pub tilt_deg: Vec<f64>,
    /// Relative-grasp error (m): distance of each end effector from the other's grasp line plus
    /// the change of their distance.
    pub grasp_error_m: Vec<f64>,
    /// Height of the absolute frame above its start (m).
    pub height_m: Vec<f64>,
    /// Norm of the task residuals at the current state.
    pub residual_norm: Vec<f64>,
    /// MPC solve time per step (µs): in `<name>.timing.json`, not in the result file.
    #[serde(skip)]
    pub solve_time_us: Vec<f64>,
    /// Largest commanded joint torque over the period relative to its effort limit (rigid-body
    /// plant; 0 for the double integrator).
    pub torque_ratio: Vec<f64>,
    /// iLQR status per step.
    pub status: Vec<String>,
    /// iLQR iterations per step.
    pub iterations: Vec<usize>,
    /// The configuration at each step.
    pub q: Vec<Vec<f64>>,
    /// The plate's centre of mass at each step (m, world; the welded plant only).
    pub plate_position: Vec<[f64; 3]>,
    /// The plate's orientation at each step (wxyz; the welded plant only).
    pub plate_quaternion: Vec<[f64; 4]>,
    /// The largest force each weld carried over the period (N, per hand; the welded plant only).
    pub weld_force_n: Vec<[f64; 2]>,
    /// The largest distance of a hand from its grasp on the plate over the period (m).
    pub weld_position_m: Vec<f64>,
    /// The largest angle of a hand from its grasp on the plate over the period (degrees).
    pub weld_angle_deg: Vec<f64>,
}

/// Geometry of the grasp at the start: the line through both end effectors, in each frame.
struct Grasp {
    direction1: Vector3<f64>,
    direction2: Vector3<f64>,
    distance: f64,
}

fn grasp_at<B: CdtsBackend>(s: &CdtsState<Dq, B>) -> Grasp {
    let (r1, p1) = s.arm1.ee.to_rotation_translation();
    let (r2, p2) = s.arm2.ee.to_rotation_translation();
    let d = p2 - p1;
    Grasp {
        direction1: r1.transpose() * d.normalize(),
        direction2: r2.transpose() * (-d).normalize(),
        distance: d.norm(),
    }
}

/// Tilt (degrees), grasp error (m) and absolute height, by dual-quaternion kinematics.
fn metrics<B: CdtsBackend>(s: &CdtsState<Dq, B>, grasp: &Grasp, z0: f64) -> (f64, f64, f64) {
    let (r1, p1) = s.arm1.ee.to_rotation_translation();
    let (r2, p2) = s.arm2.ee.to_rotation_translation();
    let (ra, ta) = s.absolute.to_rotation_translation();
    let tilt = (ra * Vector3::z()).dot(&Vector3::z()).abs().min(1.0).acos().to_degrees();
    let off_line = |p: Vector3<f64>, origin: Vector3<f64>, u: Vector3<f64>| (p - origin).cross(&u).norm();
    let error = off_line(p2, p1, r1 * grasp.direction1)
        + off_line(p1, p2, r2 * grasp.direction2)
        + ((p2 - p1).norm() - grasp.distance).abs();
    (tilt, error, ta.z - z0)
}

/// Weights of the state cost.
struct Weights {
    lift: f64,
    grasp: f64,
    axis: f64,
    distance: f64,
    velocity: f64,
    terminal_velocity: f64,
    /// The pull of the plate toward its lifted position while holding: as strong as the grasp
    /// terms (2 let the welded plate sink 20 cm under the pushes, measured).
    hold: f64,
}

const WEIGHTS: Weights =
    Weights { lift: 60.0, grasp: 30.0, axis: 30.0, distance: 30.0, velocity: 0.1, terminal_velocity: 0.3, hold: 30.0 };

/// The two phases' task stacks for one algebra.
pub struct Phases<S: CdtsView> {
    /// Lift: the absolute motor to its target, with the grasp kept.
    pub lift: TaskStack<S>,
    /// Hold: grasp lines, absolute z-axis, end-effector distance (eq. 26).
    pub hold: TaskStack<S>,
}

impl<S: cdts_core::tasks::CdtsView> Phases<S> {
    /// Residual rows of the larger phase plus the velocity rows.
    pub fn rows(&self, dof: usize) -> usize {
        self.lift.dim().max(self.hold.dim()) + dof
    }
}

/// The MPC of the experiment: iLQR options (2 iterations per step, accelerations within
/// ±15 rad/s²) for `dof` joints and `rows` residual rows.
pub fn controller(dof: usize, rows: usize) -> Mpc {
    let options = IlqrOptions {
        max_iterations: 2,
        control_weight: vec![1e-3; dof],
        lower: Some(vec![-15.0; dof]),
        upper: Some(vec![15.0; dof]),
        ..IlqrOptions::default()
    };
    Mpc::new(2 * dof, dof, HORIZON, rows, options)
}

/// The stage cost of the experiment over `stack` (velocity damping included).
pub fn stage_cost<'a, E: F64Evaluator>(evaluator: &'a E, stack: &'a TaskStack<E::State>) -> TaskCost<'a, E> {
    let mut cost = TaskCost::new(evaluator, stack, stack, HORIZON);
    cost.velocity_weight = WEIGHTS.velocity;
    cost.terminal_velocity_weight = WEIGHTS.terminal_velocity;
    cost
}

impl TimeSeries {
    /// An empty series of `steps` samples.
    fn with_capacity(algebra: &str, kind: PlantKind, steps: usize) -> Self {
        TimeSeries {
            algebra: algebra.into(),
            plant: kind.name().into(),
            time: Vec::with_capacity(steps),
            tilt_deg: Vec::with_capacity(steps),
            grasp_error_m: Vec::with_capacity(steps),
            height_m: Vec::with_capacity(steps),
            residual_norm: Vec::with_capacity(steps),
            solve_time_us: Vec::with_capacity(steps),
            torque_ratio: Vec::with_capacity(steps),
            status: Vec::with_capacity(steps),
            iterations: Vec::with_capacity(steps),
            q: Vec::with_capacity(steps),
            plate_position: Vec::with_capacity(steps),
            plate_quaternion: Vec::with_capacity(steps),
            weld_force_n: Vec::with_capacity(steps),
            weld_position_m: Vec::with_capacity(steps),
            weld_angle_deg: Vec::with_capacity(steps),
        }
    }
}

/// The double integrator's pushes at `t`: each a displacement and a velocity impulse.
fn apply_impulses(x: &mut DVector<f64>, pushes: &[Push], t: f64, n: usize) {
    for p in pushes.iter().filter(|p| (p.time - t).abs() < 0.5 * DT) {
        for j in 0..n.min(14) {
            x[j] += p.joint_displacement[j];
            x[n + j] += p.joint_impulse[j];
        }
    }
}

/// The pushes acting over the control period starting at `t`: each body with its force.
pub fn active_pushes(pushes: &[Push], t: f64) -> Vec<(PushedBody, Vector3<f64>)> {
    let mid = t + 0.5 * DT;
    let on = |p: &&Push| mid >= p.time && mid < p.time + p.duration;
    pushes.iter().filter(on).map(|p| (p.target, Vector3::from(p.force))).collect()
}

pub(crate) fn run<E: F64Evaluator>(
    evaluator: &E,
    phases: &Phases<E::State>,
    q0: &[f64],
    (kind, pushes): (PlantKind, &[Push]),
) -> Result<TimeSeries, ExperimentError>
where
    E::State: CdtsView,
{
    let dq = two_pandas::<Dq>(DEFAULT_EE_FRAME, LogConvention::Decoupled)?;
    let mut dq_state = dq.state();
    dq.evaluate(q0, &mut dq_state)?;
    let grasp = grasp_at(&dq_state);
    let z0 = dq_state.absolute.translation().z;
    let n = evaluator.dof();
    let mut cost = stage_cost(evaluator, &phases.lift);
    let mut mpc = controller(n, phases.rows(n));
    let plant = DoubleIntegrator { dof: n, dt: PLANT_DT };
    let model = DoubleIntegrator { dof: n, dt: DT };
    let mut x = DVector::zeros(2 * n);
    x.rows_mut(0, n).copy_from_slice(q0);
    let (mut u, mut next) = (DVector::zeros(n), DVector::zeros(2 * n));
    let steps = (DURATION / DT).round() as usize;
    let substeps = (DT / PLANT_DT).round() as usize;
    let mut series = TimeSeries::with_capacity(<E::State as CdtsView>::Algebra::NAME, kind, steps);
    let mut rigid = match kind {
        PlantKind::RigidBody => Some(WeldedPlant::new(q0)?),
        PlantKind::DoubleIntegrator => None,
    };
    let plate_z0 = rigid.as_ref().map_or(0.0, |p| p.plate.position.z);
    let mut stack_value = DVector::zeros(phases.lift.dim().max(phases.hold.dim()));
    let mut state = evaluator.new_state();
    // Resized by evaluate_into at the phase change only.
    let mut stack_jacobian = nalgebra::DMatrix::zeros(0, n);
    for step in 0..steps {
        let t = step as f64 * DT;
        if rigid.is_none() {
            apply_impulses(&mut x, pushes, t, n);
        }
        if t >= LIFT_END {
            cost.set_tasks(&phases.hold, &phases.hold);
        }
        let start = Instant::now();
        let report = mpc.step(&model, &mut cost, &x, &mut u);
        let elapsed = start.elapsed().as_secs_f64() * 1e6;
        let q: Vec<f64> = x.rows(0, n).iter().copied().collect();
        dq.evaluate(&q, &mut dq_state).map_err(|e| format!("t = {t:.2} s: {e}"))?;
        let (mut tilt, error, mut height) = metrics(&dq_state, &grasp, z0);
        if let Some(plant) = rigid.as_ref() {
            // The welded plant: the plate itself.
            let plate = plant.plate_pose();
            tilt = crate::welded::tilt_deg(&plate.rotation);
            height = plate.translation.z - plate_z0;
            let r = plate.rotation.quaternion();
            series.plate_position.push(plate.translation.into());
            series.plate_quaternion.push([r.w, r.i, r.j, r.k]);
        }
        let active = if t >= LIFT_END { &phases.hold } else { &phases.lift };
        evaluator.evaluate(&q, &mut state)?;
        let m = active.dim();
        active.evaluate_into(&state, &mut stack_value, &mut stack_jacobian, n)?;
        series.time.push(t);
        series.tilt_deg.push(tilt);
        series.grasp_error_m.push(error);
        series.height_m.push(height);
        series.residual_norm.push(stack_value.rows(0, m).norm());
        series.solve_time_us.push(elapsed);
        series.status.push(report.status.to_string());
        series.iterations.push(report.iterations);
        series.q.push(q);
        if !u.iter().all(|v| v.is_finite()) {
            return Err(ExperimentError::Failed(format!("t = {t:.2} s: non-finite control ({})", report.status)));
        }
        let torque_ratio = match rigid.as_mut() {
            Some(plant) => {
                let report = plant.period(&mut x, &u, &active_pushes(pushes, t))?;
                series.weld_force_n.push(report.weld_force);
                series.weld_position_m.push(report.weld_position);
                series.weld_angle_deg.push(report.weld_angle_deg);
                report.torque_ratio
            }
            None => {
                for _ in 0..substeps {
                    plant.step(&x, &u, &mut next);
                    x.copy_from(&next);
                }
                0.0
            }
        };
        series.torque_ratio.push(torque_ratio);
        if !x.iter().all(|v| v.is_finite()) {
            return Err(ExperimentError::Failed(format!("t = {t:.2} s: the simulation diverged")));
        }
    }
    Ok(series)
}

fn lift_target<A: OwnKinematics, B: CdtsBackend>(arms: &DualArm<A, B>, q0: &[f64]) -> Result<A, ExperimentError> {
    let mut s = arms.state();
    let q0: Vec<A::Scalar> = q0.iter().map(|&q| lit(q)).collect();
    arms.evaluate(&q0, &mut s)?;
    Ok(A::from_translation(&Vector3::new(0.0, 0.0, LIFT).map(lit)).compose(&s.absolute))
}

/// The weight that makes an algebra's motor-target residual the canonical (DQ Robotics) log:
/// gafro's CGA generator is twice it.
fn generator_scale<A: RigidMotion>() -> f64 {
    A::GENERATOR_CHART.factor[0].abs()
}

fn grasp_of_workcell(q0: &[f64]) -> Result<Grasp, ExperimentError> {
    let arms = two_pandas::<Dq>(DEFAULT_EE_FRAME, LogConvention::Decoupled)?;
    let mut s = arms.state();
    arms.evaluate(q0, &mut s)?;
    Ok(grasp_at(&s))
}

/// The two phases from one algebra's grasp-lines, absolute-axis and distance tasks (eq. 26),
/// written once for both formulations.
fn phases<A, S, L, X, D>(target: &A, lines: L, axis: X, distance: D) -> Phases<S>
where
    A: OwnKinematics,
    S: CdtsView<Algebra = A> + 'static,
    L: Residual<S> + Copy + Send + Sync + 'static,
    X: Residual<S> + Send + Sync + 'static,
    D: Residual<S> + Copy + Send + Sync + 'static,
{
    let w = &WEIGHTS;
    let lift = generic::MotorTarget::new(MotorSource::Absolute, target, LogConvention::Decoupled);
    let hold_at = generic::Position { source: MotorSource::Absolute, target: target.translation().map(to_f64) };
    Phases {
        lift: TaskStack::new()
            .with(lift, w.lift * generator_scale::<A>())
            .with(lines, w.grasp)
            .with(distance, w.distance),
        hold: TaskStack::new().with(lines, w.grasp).with(axis, w.axis).with(distance, w.distance).with(hold_at, w.hold),
    }
}

/// An evaluator and its phases' task stacks.
pub type Formulation<E> = (E, Phases<<E as Evaluator>::State>);

/// The CGA-CDTS formulation (conformal lines and axis) on the built-in workcell, from `q0`.
pub fn cga_phases<B: ConformalBackend>(q0: &[f64]) -> Result<Formulation<ConformalDualArm<Cga, B>>, ExperimentError> {
    conformal_phases::<Cga, B>(q0)
}

/// [`cga_phases`] for any conformal algebra (and scalar: `cdts compare` counts its operations).
pub fn conformal_phases<A: ConformalAlgebra, B: ConformalBackend>(
    q0: &[f64],
) -> Result<Formulation<ConformalDualArm<A, B>>, ExperimentError> {
    let grasp = grasp_of_workcell(q0)?;
    let arms = two_pandas::<A>(DEFAULT_EE_FRAME, LogConvention::Decoupled)?.with_backend::<B>();
    let target = lift_target(&arms, q0)?;
    let line = |u: &Vector3<f64>| A::line(&Vector3::zeros(), &u.map(lit)).map_err(|e| e.to_string());
    let lines = conformal::LineAlignment { line1: line(&grasp.direction1)?, line2: line(&grasp.direction2)? };
    let axis = conformal::AbsoluteAxis { line: conformal::axis_line::<A>(&Vector3::z())? };
    let distance = conformal::ConformalDistance { distance: grasp.distance };
    Ok((ConformalDualArm(arms), phases(&target, lines, axis, distance)))
}

/// The DQ-CDTS formulation (Plücker lines and axis) on the built-in workcell, from `q0`.
pub fn dq_phases<B: ConformalBackend>(q0: &[f64]) -> Result<Formulation<DualArm<Dq, B>>, ExperimentError> {
    motor_phases::<Dq, B>(q0)
}

/// The motor-algebra formulation (lines and axis as motor-shaped elements: DQ's Plücker lines,
/// PGA's bivectors) for any algebra, on the built-in workcell, from `q0`.
pub fn motor_phases<A: MotorAlgebra, B: CdtsBackend>(
    q0: &[f64],
) -> Result<Formulation<DualArm<A, B>>, ExperimentError> {
    let grasp = grasp_of_workcell(q0)?;
    let arms = two_pandas::<A>(DEFAULT_EE_FRAME, LogConvention::Decoupled)?.with_backend::<B>();
    let target = lift_target(&arms, q0)?;
    let lines = generic::LineAlignment {
        line1: line_element::<A>(&Vector3::zeros(), &grasp.direction1)?,
        line2: line_element::<A>(&Vector3::zeros(), &grasp.direction2)?,
    };
    let axis = generic::AbsoluteAxis { line: line_element::<A>(&Vector3::zeros(), &Vector3::z())? };
    let distance = generic::Distance { distance: grasp.distance };
    Ok((arms, phases(&target, lines, axis, distance)))
}

/// The pose formulation (lines as a point and a direction, moved by the rotation and
/// translation: [`cdts_core::tasks::pose`]), for any representation of rigid motions (a unit
/// quaternion and a translation, from another crate).
pub fn pose_phases<A: OwnKinematics, B: CdtsBackend>(
    q0: &[f64],
) -> Result<Formulation<DualArm<A, B>>, ExperimentError> {
    let grasp = grasp_of_workcell(q0)?;
    let arms = two_pandas::<A>(DEFAULT_EE_FRAME, LogConvention::Decoupled)?.with_backend::<B>();
    let target = lift_target(&arms, q0)?;
    let origin = Vector3::zeros();
    let lines = pose::LineAlignment::new((&origin, &grasp.direction1), (&origin, &grasp.direction2))?;
    let axis = pose::AbsoluteAxis::new(&Vector3::z())?;
    let distance = generic::Distance { distance: grasp.distance };
    Ok((arms, phases(&target, lines, axis, distance)))
}

/// A state near the ready pose with some velocity: the MPC benchmarks' fixture.
pub fn perturbed_state(dof: usize) -> DVector<f64> {
    let mut x = DVector::zeros(2 * dof);
    for (i, q) in ready_configuration().iter().enumerate().take(dof) {
        x[i] = q + 0.02 * (i as f64).sin();
        x[dof + i] = 0.1 * (i as f64).cos();
    }
    x
}

/// Runs the experiment for both algebras on the given plant.
pub fn balance_plate<B: ConformalBackend>(kind: PlantKind) -> Result<Experiment, ExperimentError> {
    let q0 = ready_configuration();
    let (cga_arms, cga) = cga_phases::<B>(&q0)?;
    let (dq_arms, dq) = dq_phases::<B>(&q0)?;
    let (pga_arms, pga) = motor_phases::<cdts_pga::Motor<f64>, B>(&q0)?;
    let pushes = pushes();
    let cga = run(&cga_arms, &cga, &q0, (kind, &pushes))?;
    let dq = run(&dq_arms, &dq, &q0, (kind, &pushes))?;
    let pga = run(&pga_arms, &pga, &q0, (kind, &pushes))?;
    let checks = outcome_checks(&[&cga, &dq, &pga], kind);
    let (figure, timing_figure) = plate_figures(&[&cga, &dq, &pga], kind);
    let mut extra = serde_json::Map::new();
    let bases = cdts_core::workcell::default_bases();
    extra.insert("pushes".into(), serde_json::to_value(&pushes).unwrap_or_default());
    extra.insert("workcell".into(), serde_json::to_value(crate::multi::workcell(&bases)).unwrap_or_default());
    Ok(Experiment {
        extra,
        backend: B::NAME.name().into(),
        name: "balance-plate".into(),
        description: format!(
            "Paper IV-D, eq. 26: MPC (iLQR, horizon {HORIZON}, dt {DT} s, 2 iterations per step, warm-started) lifts the \
             plate {LIFT} m, then holds it level (collinear grasp lines + absolute z-axis + end-effector distance) \
             through pushes; plant: {} at 1 kHz; CGA, DQ and PGA from the same code",
            kind.name()
        ),
        solves: Vec::new(),
        series: vec![cga, dq, pga],
        checks,
        figure: figure.into(),
        view: None,
        timing: crate::Timing { runs: Vec::new(), figure: Some(timing_figure) },
    })
}

/// Steady windows: after the lift settles and from 1 s after each push to the next push.
pub fn windows() -> Vec<(f64, f64, String)> {
    let p = pushes();
    let mut out = vec![(LIFT_END + 0.3, p[0].time, "before the first push".to_string())];
    for (i, push) in p.iter().enumerate() {
        let end = p.get(i + 1).map_or(DURATION, |n| n.time);
        out.push((push.time + 1.0, end, format!("1 s after the push at {} s", push.time)));
    }
    out
}

/// The largest value in `[from, to)`; NaN if any value there is NaN (a NaN must fail a check,
/// and `f64::max` would drop it).
fn window_max(series: &[f64], time: &[f64], from: f64, to: f64) -> f64 {
    time.iter().zip(series).filter(|(t, _)| **t >= from && **t < to).fold(0.0_f64, |m, (_, v)| {
        if m.is_nan() || v.is_nan() {
            f64::NAN
        } else {
            m.max(*v)
        }
    })
}

/// The welded plant's bounds: the closure's drift, the tilt and the height loss over the whole
/// run, the recovery 1 s after each push, and the welds' force.
pub const WELD_DRIFT_M: f64 = 1e-3;
/// The welds' angular drift bound (degrees).
pub const WELD_DRIFT_DEG: f64 = 0.1;
/// Largest tilt at any step (degrees).
pub const TILT_BOUND_DEG: f64 = 3.0;
/// Tilt 1 s after a push (degrees).
pub const TILT_RECOVERED_DEG: f64 = 0.1;
/// Largest height loss below the lifted height after the lift (m).
pub const HEIGHT_LOSS_M: f64 = 0.03;
/// Height error 1 s after a push (m).
pub const HEIGHT_RECOVERED_M: f64 = 2e-3;
/// The largest push force (N).
pub const LARGEST_PUSH_N: f64 = 30.0;
/// Largest force a weld may carry (N): the plate's weight plus the largest push, twice (the
/// MuJoCo run's bound).
pub const WELD_FORCE_BOUND_N: f64 = 2.0 * (crate::welded::PLATE_MASS * 9.81 + LARGEST_PUSH_N);

/// The largest value over every sample at or after `from` (NaN if any is NaN).
fn max_from(series: &[f64], time: &[f64], from: f64) -> f64 {
    window_max(series, time, from, f64::INFINITY)
}

fn welded_checks(s: &TimeSeries) -> Vec<Check> {
    let a = &s.algebra;
    let all = -1.0;
    let mut checks = vec![
        Check::at_most(
            format!("{a}: hands' distance from their grasp, every step (m)"),
            max_from(&s.weld_position_m, &s.time, all),
            WELD_DRIFT_M,
        ),
        Check::at_most(
            format!("{a}: hands' angle from their grasp, every step (deg)"),
            max_from(&s.weld_angle_deg, &s.time, all),
            WELD_DRIFT_DEG,
        ),
        Check::at_most(
            format!("{a}: plate tilt, every step (deg)"),
            max_from(&s.tilt_deg, &s.time, all),
            TILT_BOUND_DEG,
        ),
    ];
    let loss: Vec<f64> = s.height_m.iter().map(|h| LIFT - h).collect();
    checks.push(Check::at_most(
        format!("{a}: plate below its lifted height after {LIFT_END} s, every step (m)"),
        max_from(&loss, &s.time, LIFT_END),
        HEIGHT_LOSS_M,
    ));
    let forces: Vec<f64> = s.weld_force_n.iter().map(|f| f[0].max(f[1])).collect();
    checks.push(Check::at_most(
        format!("{a}: weld force, every step (N)"),
        max_from(&forces, &s.time, all),
        WELD_FORCE_BOUND_N,
    ));
    let p = pushes();
    for (i, push) in p.iter().enumerate() {
        let end = p.get(i + 1).map_or(DURATION, |n| n.time);
        let what = format!("from 1 s after the push at {} s to {end} s", push.time);
        let error: Vec<f64> = s.height_m.iter().map(|h| (h - LIFT).abs()).collect();
        checks.push(Check::at_most(
            format!("{a}: tilt {what} (deg)"),
            window_max(&s.tilt_deg, &s.time, push.time + 1.0, end),
            TILT_RECOVERED_DEG,
        ));
        checks.push(Check::at_most(
            format!("{a}: height error {what} (m)"),
            window_max(&error, &s.time, push.time + 1.0, end),
            HEIGHT_RECOVERED_M,
        ));
    }
    checks
}

fn outcome_checks(series: &[&TimeSeries], kind: PlantKind) -> Vec<Check> {
    let mut checks = Vec::new();
    for &s in series {
        let a = &s.algebra;
        let lift_index = s.time.iter().position(|t| *t >= LIFT_END).unwrap_or(0);
        checks.push(Check::at_most(
            format!("{a}: lifted {LIFT} m at {LIFT_END} s, height error (m)"),
            (s.height_m[lift_index] - LIFT).abs(),
            5e-3,
        ));
        match kind {
            PlantKind::RigidBody => checks.extend(welded_checks(s)),
            PlantKind::DoubleIntegrator => {
                for (from, to, what) in windows() {
                    checks.push(Check::at_most(
                        format!("{a}: tilt {what} (deg)"),
                        window_max(&s.tilt_deg, &s.time, from, to),
                        1.0,
                    ));
                    checks.push(Check::at_most(
                        format!("{a}: grasp error {what} (m)"),
                        window_max(&s.grasp_error_m, &s.time, from, to),
                        1e-3,
                    ));
                }
            }
        }
        let finite = s.q.iter().flatten().all(|v| v.is_finite()) && s.tilt_deg.iter().all(|v| v.is_finite());
        checks.push(Check::at_least(format!("{a}: no NaN (1 = none)"), if finite { 1.0 } else { 0.0 }, 1.0));
        let failed = s.status.iter().filter(|st| st.starts_with("failed") || st.as_str() == "singular").count();
        checks.push(Check::at_most(
            format!("{a}: MPC steps with a failed solve ({} reported)", s.status.len()),
            failed as f64,
            0.0,
        ));
        if kind == PlantKind::RigidBody {
            let worst = s.torque_ratio.iter().fold(0.0_f64, |m, v| m.max(*v));
            checks.push(Check::at_most(format!("{a}: commanded torque / effort limit (87, 12 N·m)"), worst, 1.0));
        }
    }
    // Every algebra's trajectory against the first's (CGA's).
    for other in &series[1..] {
        let diff = series[0]
            .q
            .iter()
            .zip(&other.q)
            .flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs()))
            .fold(0.0_f64, f64::max);
        let name = format!(
            "{} and {} trajectories agree (rad)",
            other.algebra.to_uppercase(),
            series[0].algebra.to_uppercase()
        );
        checks.push(Check::at_most(name, diff, 1e-6));
    }
    checks
}

/// The figure of every algebra's run (CGA, DQ, PGA), and the figure of their MPC step times.
fn plate_figures(series: &[&TimeSeries], kind: PlantKind) -> (Chart, Chart) {
    let style = |algebra: &str| match algebra {
        "cga" => ("#3a6fd8", false),
        "dq" => ("#e08a1e", true),
        _ => ("#2ca02c", true),
    };
    let curves = |f: &dyn Fn(&TimeSeries) -> Vec<f64>, scale: f64| {
        series
            .iter()
            .map(|s| Curve {
                label: format!("{}-CDTS", s.algebra.to_uppercase()),
                color: style(&s.algebra).0.into(),
                dashed: style(&s.algebra).1,
                points: s.time.iter().zip(f(s)).map(|(t, v)| (*t, v * scale)).collect(),
            })
            .collect::<Vec<_>>()
    };
    let panels = [
        Panel {
            label: "plate tilt (deg)".into(),
            curves: curves(&|s| s.tilt_deg.clone(), 1.0),
            bound: Some(Bound { value: TILT_BOUND_DEG, label: format!("check: ≤ {TILT_BOUND_DEG} deg") }),
            log: false,
        },
        Panel {
            label: "grasp error (mm, log)".into(),
            curves: curves(&|s| s.grasp_error_m.clone(), 1e3),
            bound: Some(Bound { value: WELD_DRIFT_M * 1e3, label: format!("check: ≤ {} mm", WELD_DRIFT_M * 1e3) }),
            log: true,
        },
        Panel {
            label: "plate height (m)".into(),
            curves: curves(&|s| s.height_m.clone(), 1.0),
            bound: Some(Bound {
                value: LIFT - HEIGHT_LOSS_M,
                label: format!("check: ≥ {:.2} m after {LIFT_END} s", LIFT - HEIGHT_LOSS_M),
            }),
            log: false,
        },
    ];
    let mut panels = panels.to_vec();
    if kind == PlantKind::RigidBody {
        panels.insert(
            3,
            Panel {
                label: "torque / effort limit".into(),
                curves: curves(&|s| s.torque_ratio.clone(), 1.0),
                bound: Some(Bound { value: 1.0, label: "effort limit".into() }),
                log: false,
            },
        );
    }
    let mut markers = vec![(LIFT_END, "hold".to_string())];
    markers.extend(pushes().iter().map(|p| (p.time, format!("push on {}", p.body))));
    let timing = Panel {
        label: "MPC step (µs, log)".into(),
        curves: curves(&|s| s.solve_time_us.clone(), 1.0),
        bound: Some(Bound { value: 1000.0, label: "1 ms".into() }),
        log: true,
    };
    let title = format!("balance-plate: MPC holding a plate level through pushes (eq. 26), {} plant", kind.name());
    let timing_title = format!("balance-plate: MPC step times, {} plant (this machine)", kind.name());
    (Chart { title, panels, markers: markers.clone() }, Chart { title: timing_title, panels: vec![timing], markers })
}

#[cfg(test)]
mod window_tests {
    use super::window_max;

    #[test]
    fn a_nan_anywhere_in_the_window_is_the_maximum() {
        let time = [0.0, 1.0, 2.0, 3.0];
        assert_eq!(window_max(&[1.0, 3.0, 2.0, 9.0], &time, 0.0, 3.0), 3.0);
        for k in 0..3 {
            let mut series = [1.0, 3.0, 2.0, 9.0];
            series[k] = f64::NAN;
            assert!(window_max(&series, &time, 0.0, 3.0).is_nan(), "NaN at {k} lost");
        }
        // Outside the window it does not count.
        assert_eq!(window_max(&[1.0, 3.0, 2.0, f64::NAN], &time, 0.0, 3.0), 3.0);
    }
}
