//! `balance-plate` (paper Section IV-D, eq. 26): MPC (iLQR, horizon 10, dt = 0.01 s, a fixed
//! iteration budget per step, warm-started) lifts a plate held by both arms 20 cm, then holds
//! it level with the grasp kept while one arm and then the other is pushed. The state cost is
//! built from the CDTS tasks, written once and instantiated for CGA (conformal lines) and DQ
//! (Plücker lines); the plant is the joint-space double integrator, simulated at 1 kHz.

use super::figure::{plot, Curve, Panel};
use super::{Check, Experiment};
use cdts_algebra::{LogConvention, MotorAlgebra};
use cdts_cga::{Line, Motor};
use cdts_core::space::{CdtsState, DualArm};
use cdts_core::tasks::control::TaskCost;
use cdts_core::tasks::generic::{self, line_element};
use cdts_core::tasks::{
    conformal, CdtsView, ConformalDualArm, ConformalState, Evaluator, MotorSource, Residual, TaskStack,
};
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
/// Simulated duration (s).
pub const DURATION: f64 = 5.0;
/// End of the lifting phase (s).
pub const LIFT_END: f64 = 1.5;
/// Height of the lift (m).
pub const LIFT: f64 = 0.2;

/// A push: at `time`, one arm's joints are displaced and given a velocity impulse.
#[derive(Clone, Debug, Serialize)]
pub struct Push {
    /// When (s).
    pub time: f64,
    /// Which arm (0 = left, 1 = right).
    pub arm: usize,
    /// Joint displacement (rad).
    pub displacement: [f64; 7],
    /// Joint velocity impulse (rad/s).
    pub impulse: [f64; 7],
}

/// The pushes of the experiment.
pub fn pushes() -> Vec<Push> {
    vec![
        Push {
            time: 2.0,
            arm: 1,
            displacement: [0.06, -0.05, 0.04, 0.05, 0.0, 0.03, 0.0],
            impulse: [0.5, -0.4, 0.0, 0.3, 0.0, 0.2, 0.0],
        },
        Push {
            time: 3.5,
            arm: 0,
            displacement: [-0.05, 0.04, 0.0, -0.04, 0.05, 0.0, 0.0],
            impulse: [-0.4, 0.3, 0.2, 0.0, -0.3, 0.0, 0.0],
        },
    ]
}

/// The time series of one run.
#[derive(Clone, Debug, Serialize)]
pub struct TimeSeries {
    /// `"cga"` or `"dq"`.
    pub algebra: String,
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
    /// MPC solve time per step (µs).
    pub solve_time_us: Vec<f64>,
    /// iLQR status per step.
    pub status: Vec<String>,
    /// iLQR iterations per step.
    pub iterations: Vec<usize>,
    /// The configuration at each step.
    pub q: Vec<Vec<f64>>,
}

/// Geometry of the grasp at the start: the line through both end effectors, in each frame.
struct Grasp {
    direction1: Vector3<f64>,
    direction2: Vector3<f64>,
    distance: f64,
}

fn grasp_at(s: &CdtsState<Dq>) -> Grasp {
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
fn metrics(s: &CdtsState<Dq>, grasp: &Grasp, z0: f64) -> (f64, f64, f64) {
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
}

const WEIGHTS: Weights =
    Weights { lift: 60.0, grasp: 30.0, axis: 30.0, distance: 30.0, velocity: 0.1, terminal_velocity: 0.3 };

/// The two phases' task stacks for one algebra.
pub struct Phases<S> {
    /// Lift: the absolute motor to its target, with the grasp kept.
    pub lift: TaskStack<S>,
    /// Hold: grasp lines, absolute z-axis, end-effector distance (eq. 26).
    pub hold: TaskStack<S>,
}

impl<S> Phases<S> {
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
pub fn stage_cost<'a, E: Evaluator>(evaluator: &'a E, stack: &'a TaskStack<E::State>) -> TaskCost<'a, E> {
    let mut cost = TaskCost::new(evaluator, stack, stack, HORIZON);
    cost.velocity_weight = WEIGHTS.velocity;
    cost.terminal_velocity_weight = WEIGHTS.terminal_velocity;
    cost
}

fn run<E: Evaluator>(evaluator: &E, phases: &Phases<E::State>, q0: &[f64]) -> Result<TimeSeries, String>
where
    E::State: CdtsView,
{
    let dq = two_pandas::<Dq>(DEFAULT_EE_FRAME, LogConvention::Decoupled).map_err(|e| e.to_string())?;
    let mut dq_state = dq.state();
    dq.evaluate(q0, &mut dq_state).map_err(|e| e.to_string())?;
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
    let mut series = TimeSeries {
        algebra: <E::State as CdtsView>::Algebra::NAME.into(),
        time: Vec::with_capacity(steps),
        tilt_deg: Vec::with_capacity(steps),
        grasp_error_m: Vec::with_capacity(steps),
        height_m: Vec::with_capacity(steps),
        residual_norm: Vec::with_capacity(steps),
        solve_time_us: Vec::with_capacity(steps),
        status: Vec::with_capacity(steps),
        iterations: Vec::with_capacity(steps),
        q: Vec::with_capacity(steps),
    };
    let pushes = pushes();
    let mut stack_value = DVector::zeros(phases.lift.dim().max(phases.hold.dim()));
    let mut state = evaluator.new_state();
    for step in 0..steps {
        let t = step as f64 * DT;
        for p in pushes.iter().filter(|p| (p.time - t).abs() < 0.5 * DT) {
            for j in 0..7 {
                x[p.arm * 7 + j] += p.displacement[j];
                x[n + p.arm * 7 + j] += p.impulse[j];
            }
        }
        if t >= LIFT_END {
            cost.set_tasks(&phases.hold, &phases.hold);
        }
        let start = Instant::now();
        let report = mpc.step(&model, &mut cost, &x, &mut u);
        let elapsed = start.elapsed().as_secs_f64() * 1e6;
        let q: Vec<f64> = x.rows(0, n).iter().copied().collect();
        dq.evaluate(&q, &mut dq_state).map_err(|e| format!("t = {t:.2} s: {e}"))?;
        let (tilt, error, height) = metrics(&dq_state, &grasp, z0);
        let active = if t >= LIFT_END { &phases.hold } else { &phases.lift };
        evaluator.evaluate(&q, &mut state).map_err(|e| e.to_string())?;
        let m = active.dim();
        let mut j = nalgebra::DMatrix::zeros(m, n);
        active.evaluate_into(&state, &mut stack_value, &mut j, n).map_err(|e| e.to_string())?;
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
            return Err(format!("t = {t:.2} s: non-finite control ({})", report.status));
        }
        for _ in 0..substeps {
            plant.step(&x, &u, &mut next);
            x.copy_from(&next);
        }
    }
    Ok(series)
}

fn lift_target<A: MotorAlgebra<Scalar = f64>>(arms: &DualArm<A>, q0: &[f64]) -> Result<A, String> {
    let mut s = arms.state();
    arms.evaluate(q0, &mut s).map_err(|e| e.to_string())?;
    Ok(A::from_translation(&Vector3::new(0.0, 0.0, LIFT)).compose(&s.absolute))
}

/// The weight that makes an algebra's motor-target residual the canonical (DQ Robotics) log:
/// gafro's CGA generator is twice it.
fn generator_scale<A: MotorAlgebra>() -> f64 {
    A::GENERATOR_CHART.factor[0].abs()
}

fn grasp_of_workcell(q0: &[f64]) -> Result<Grasp, String> {
    let arms = two_pandas::<Dq>(DEFAULT_EE_FRAME, LogConvention::Decoupled).map_err(|e| e.to_string())?;
    let mut s = arms.state();
    arms.evaluate(q0, &mut s).map_err(|e| e.to_string())?;
    Ok(grasp_at(&s))
}

/// The CGA-CDTS formulation (conformal lines and axis) on the built-in workcell, from `q0`.
pub fn cga_phases(q0: &[f64]) -> Result<(ConformalDualArm<Cga>, Phases<ConformalState<Cga>>), String> {
    let grasp = grasp_of_workcell(q0)?;
    let w = &WEIGHTS;
    let arms = two_pandas::<Cga>(DEFAULT_EE_FRAME, LogConvention::Decoupled).map_err(|e| e.to_string())?;
    let target = lift_target(&arms, q0)?;
    let line = |u: &Vector3<f64>| Line::from_point_direction(&Vector3::zeros(), u).map_err(|e| e.to_string());
    let lines = conformal::LineAlignment { line1: line(&grasp.direction1)?, line2: line(&grasp.direction2)? };
    let axis = conformal::AbsoluteAxis { line: conformal::axis_line(&Vector3::z()) };
    let distance = conformal::ConformalDistance { distance: grasp.distance };
    let lift = generic::MotorTarget::new(MotorSource::Absolute, &target, LogConvention::Decoupled);
    let phases = Phases {
        lift: TaskStack::new()
            .with(lift, w.lift * generator_scale::<Cga>())
            .with(lines, w.grasp)
            .with(distance, w.distance),
        hold: TaskStack::new().with(lines, w.grasp).with(axis, w.axis).with(distance, w.distance),
    };
    Ok((ConformalDualArm(arms), phases))
}

/// The DQ-CDTS formulation (Plücker lines and axis) on the built-in workcell, from `q0`.
pub fn dq_phases(q0: &[f64]) -> Result<(DualArm<Dq>, Phases<CdtsState<Dq>>), String> {
    let grasp = grasp_of_workcell(q0)?;
    let w = &WEIGHTS;
    let arms = two_pandas::<Dq>(DEFAULT_EE_FRAME, LogConvention::Decoupled).map_err(|e| e.to_string())?;
    let target = lift_target(&arms, q0)?;
    let lines = generic::LineAlignment {
        line1: line_element::<Dq>(&Vector3::zeros(), &grasp.direction1),
        line2: line_element::<Dq>(&Vector3::zeros(), &grasp.direction2),
    };
    let axis = generic::AbsoluteAxis { line: line_element::<Dq>(&Vector3::zeros(), &Vector3::z()) };
    let distance = generic::Distance { distance: grasp.distance };
    let lift = generic::MotorTarget::new(MotorSource::Absolute, &target, LogConvention::Decoupled);
    let phases = Phases {
        lift: TaskStack::new()
            .with(lift, w.lift * generator_scale::<Dq>())
            .with(lines, w.grasp)
            .with(distance, w.distance),
        hold: TaskStack::new().with(lines, w.grasp).with(axis, w.axis).with(distance, w.distance),
    };
    Ok((arms, phases))
}

/// Runs the experiment for both algebras.
pub fn balance_plate() -> Result<Experiment, String> {
    let q0 = ready_configuration();
    let (cga_arms, cga) = cga_phases(&q0)?;
    let (dq_arms, dq) = dq_phases(&q0)?;
    let cga = run(&cga_arms, &cga, &q0)?;
    let dq = run(&dq_arms, &dq, &q0)?;
    let checks = outcome_checks(&cga, &dq);
    let figure = plate_figure(&cga, &dq);
    Ok(Experiment {
        name: "balance-plate".into(),
        description: format!(
            "Paper IV-D, eq. 26: MPC (iLQR, horizon {HORIZON}, dt {DT} s, 2 iterations per step, warm-started) lifts the \
             plate {LIFT} m, then holds it level (collinear grasp lines + absolute z-axis + end-effector distance) \
             through pushes; joint-space double-integrator plant at 1 kHz; CGA and DQ from the same code"
        ),
        solves: Vec::new(),
        series: vec![cga, dq],
        checks,
        figure,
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

fn window_max(series: &[f64], time: &[f64], from: f64, to: f64) -> f64 {
    time.iter().zip(series).filter(|(t, _)| **t >= from && **t < to).fold(0.0_f64, |m, (_, v)| {
        if v.is_nan() {
            f64::NAN
        } else {
            m.max(*v)
        }
    })
}

fn outcome_checks(cga: &TimeSeries, dq: &TimeSeries) -> Vec<Check> {
    let mut checks = Vec::new();
    for s in [cga, dq] {
        let a = &s.algebra;
        let lift_index = s.time.iter().position(|t| *t >= LIFT_END).unwrap_or(0);
        checks.push(Check::at_most(
            format!("{a}: lifted {LIFT} m at {LIFT_END} s, height error (m)"),
            (s.height_m[lift_index] - LIFT).abs(),
            5e-3,
        ));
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
        let finite = s.q.iter().flatten().all(|v| v.is_finite()) && s.tilt_deg.iter().all(|v| v.is_finite());
        checks.push(Check::at_least(format!("{a}: no NaN (1 = none)"), if finite { 1.0 } else { 0.0 }, 1.0));
        let failed = s.status.iter().filter(|st| st.starts_with("failed") || st.as_str() == "singular").count();
        checks.push(Check::at_most(
            format!("{a}: MPC steps with a failed solve ({} reported)", s.status.len()),
            failed as f64,
            0.0,
        ));
    }
    let diff =
        cga.q.iter().zip(&dq.q).flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs())).fold(0.0_f64, f64::max);
    checks.push(Check::at_most("DQ and CGA trajectories agree (rad)", diff, 1e-6));
    checks
}

fn plate_figure(cga: &TimeSeries, dq: &TimeSeries) -> String {
    let curves = |f: &dyn Fn(&TimeSeries) -> Vec<f64>, scale: f64| {
        [(cga, "#3a6fd8", false), (dq, "#e08a1e", true)]
            .iter()
            .map(|(s, color, dashed)| Curve {
                label: format!("{}-CDTS", s.algebra.to_uppercase()),
                color: (*color).into(),
                dashed: *dashed,
                points: s.time.iter().zip(f(s)).map(|(t, v)| (*t, v * scale)).collect(),
            })
            .collect::<Vec<_>>()
    };
    let panels = [
        Panel {
            label: "plate tilt (deg)".into(),
            curves: curves(&|s| s.tilt_deg.clone(), 1.0),
            limit: Some(1.0),
            log: false,
        },
        Panel {
            label: "grasp error (mm, log)".into(),
            curves: curves(&|s| s.grasp_error_m.clone(), 1e3),
            limit: Some(1.0),
            log: true,
        },
        Panel {
            label: "plate height (m)".into(),
            curves: curves(&|s| s.height_m.clone(), 1.0),
            limit: Some(LIFT),
            log: false,
        },
        Panel {
            label: "MPC step (µs, log; line: 1 ms)".into(),
            curves: curves(&|s| s.solve_time_us.clone(), 1.0),
            limit: Some(1000.0),
            log: true,
        },
    ];
    let mut markers = vec![(LIFT_END, "hold".to_string())];
    markers.extend(pushes().iter().map(|p| (p.time, format!("push arm {}", p.arm + 1))));
    plot("balance-plate: MPC holding a plate level through pushes (eq. 26)", &panels, &markers)
}
