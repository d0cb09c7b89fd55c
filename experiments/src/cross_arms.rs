//! `cross-arms`: the two Pandas swap the sides of their hands across the workcell under the QP
//! controller ([`cdts_core::qp_control`]), with and without the vector-field inequalities between
//! their links, in DQ, CGA and PGA from the same code.
//!
//! The hands start in front of their own bases and are sent to the other side, the left one
//! higher than the right one: straight through each other in task space. Without the VFIs the
//! links pass through each other (the minimum distance between capsule surfaces goes below
//! zero); with them the arms keep `d_safe` apart and go round.

use super::chart::{Bound, Chart, Curve, Panel};
use super::view::{frame, panda_view, pandas_at, point, MAX_FRAMES};
use super::{bases, chains, Check, Experiment};
use crate::error::ExperimentError;
use cdts_algebra::{LogConvention, MotorAlgebra, MotorChart};
use cdts_core::collision::{ArmShapes, Measuring};
use cdts_core::qp_control::{ControlStep, QpController, QpSettings, Workcell};
use cdts_core::robot::panda;
use cdts_core::space::{CdtsBackend, CdtsState, DualArm};
use cdts_core::tasks::generic::MotorTarget;
use cdts_core::tasks::Evaluator as _;
use cdts_core::tasks::{MotorSource, TaskStack};
use cdts_core::workcell::{default_bases, ready_configuration, two_pandas, DEFAULT_EE_FRAME};
use cdts_solvers::qp::QpMethod;
use cdts_view::{Shape, View, ViewScene};
use nalgebra::{UnitQuaternion, Vector3};
use serde::Serialize;

/// Control period (s) and duration (s).
pub const DT: f64 = 0.01;
/// Duration of a run (s).
pub const DURATION: f64 = 8.0;
/// `d_safe` (m).
pub const SAFE_DISTANCE: f64 = 0.03;
/// How far below `d_safe` a discrete-time run may dip (m): the VFIs hold in continuous time, a
/// 100 Hz step moves the links up to a few millimetres between two measurements.
pub const SAFE_TOLERANCE: f64 = 0.005;
/// The three algebras' trajectories agree to this (rad, the largest joint difference over a run).
pub const AGREEMENT: f64 = 1e-6;

/// The hands' targets: arm 1 (left) 0.5 m to its right and higher, arm 2 (right) to its left and
/// lower, both pointing down; at the targets the links are clear of each other, on the way there
/// the hands cross.
fn targets() -> [(Vector3<f64>, UnitQuaternion<f64>); 2] {
    let down = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
    [(Vector3::new(0.47, -0.1, 0.5), down), (Vector3::new(0.43, 0.1, 0.25), down)]
}

/// One run of the controller.
#[derive(Clone, Debug, Serialize)]
pub struct Run {
    /// `"dq"`, `"cga"` or `"pga"`.
    pub algebra: String,
    /// Whether the link VFIs were imposed.
    pub vfi: bool,
    /// Time of each step (s).
    pub time: Vec<f64>,
    /// The configuration at each step.
    pub q: Vec<Vec<f64>>,
    /// The smallest distance between the capsule surfaces of the monitored link pairs (m).
    pub min_distance: Vec<f64>,
    /// The pair it is between (`"arm1.hand-arm2.link4"`).
    pub closest_pair: Vec<String>,
    /// The monitored pairs whose VFI is active at each step.
    pub active_constraints: Vec<Vec<String>>,
    /// The task residual's norm.
    pub task_error: Vec<f64>,
    /// The QP's status at each step.
    pub status: Vec<String>,
    /// Wall time of each control step (µs): in `cross-arms.timing.json`, not in the result file.
    #[serde(skip)]
    pub step_time_us: Vec<f64>,
}

fn workcell() -> Result<Workcell, ExperimentError> {
    let model = panda(DEFAULT_EE_FRAME)?;
    let shapes = ArmShapes::panda(&model);
    Ok(Workcell::cross_arm([shapes.clone(), shapes], &Workcell::PANDA_MONITORED))
}

/// The relative and absolute motors of the two target hand poses (the CDTS of the targets).
fn cdts_targets<A: MotorAlgebra<Scalar = f64>>(convention: LogConvention) -> Result<(A, A), ExperimentError> {
    let [(p1, r1), (p2, r2)] = targets();
    let (t1, t2) = (A::from_rotation_translation(&r1, &p1), A::from_rotation_translation(&r2, &p2));
    let relative = t2.reverse().compose(&t1);
    let half = A::exp(&(relative.log(convention)? * 0.5), convention);
    Ok((relative, t2.compose(&half)))
}

/// The task stack: the relative and absolute motors of the target hands.
pub fn tasks<A: Measuring + MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
) -> Result<TaskStack<CdtsState<A, B>>, ExperimentError> {
    let convention = LogConvention::Decoupled;
    let (relative, absolute) = cdts_targets::<A>(convention)?;
    // The residuals in the same units in every algebra: a generator's coordinates are the dual
    // quaternion's times the chart's factor (CGA's bivector generator is twice the dual
    // quaternion's, `|factor| = ½`), which would otherwise weigh the tasks against the damping
    // and the bounds differently in each algebra.
    let unit = A::GENERATOR_CHART.factor[0].abs();
    Ok(TaskStack::new()
        .with(MotorTarget::new(MotorSource::Relative, &relative, convention), unit)
        .with(MotorTarget::new(MotorSource::Absolute, &absolute, convention), unit))
}

/// The controller of the run, with or without the link VFIs.
pub fn controller<A: Measuring + MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    vfi: bool,
) -> Result<QpController<DualArm<A, B>>, ExperimentError> {
    let arms: DualArm<A, B> = two_pandas::<A>(DEFAULT_EE_FRAME, LogConvention::Decoupled)?.with_backend::<B>();
    let settings = QpSettings { collision_avoidance: vfi, safe_distance: SAFE_DISTANCE, ..QpSettings::default() };
    Ok(QpController::for_dual_arm(arms, workcell()?, settings)?)
}

/// The run with the VFIs solved by OSQP (warm-started) beside the experiment's own, by
/// Clarabel, in algebra `A`.
#[derive(Clone, Debug, PartialEq)]
pub struct MethodComparison {
    /// The largest joint difference between the two runs over all steps (rad).
    pub joint_difference: f64,
    /// OSQP's run: the minimum link distance (m).
    pub min_distance: f64,
    /// OSQP's run: steps not solved.
    pub failed: usize,
    /// OSQP's run: steps solved unpolished (to ADMM's tolerance only).
    pub unpolished: usize,
}

/// [`MethodComparison`] of the whole run with the VFIs.
pub fn compare_methods<A: Measuring + MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
) -> Result<MethodComparison, ExperimentError> {
    let (ours, osqp) = (run::<A, B>(true, QpMethod::InteriorPoint)?, run::<A, B>(true, QpMethod::OperatorSplitting)?);
    let count = |name: &str| osqp.status.iter().filter(|s| s.as_str() == name).count();
    Ok(MethodComparison {
        joint_difference: max_joint_difference(&ours, &osqp),
        min_distance: minimum(&osqp.min_distance),
        failed: osqp.status.len() - count("solved") - count("almost-solved"),
        unpolished: count("almost-solved"),
    })
}

fn run<A: Measuring + MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    vfi: bool,
    method: QpMethod,
) -> Result<Run, ExperimentError> {
    let tasks = tasks::<A, B>()?;
    let mut controller = controller::<A, B>(vfi)?;
    controller.settings.method = method;
    let pairs = controller.workcell().pairs.clone();
    let name = |k: usize| {
        let w = controller.workcell();
        format!("{}-{}", w.name(pairs[k].first), w.name(pairs[k].second))
    };
    let names: Vec<String> = (0..pairs.len()).map(name).collect();
    let mut q = ready_configuration().to_vec();
    let steps = (DURATION / DT).round() as usize;
    let mut out = Run {
        algebra: A::NAME.into(),
        vfi,
        time: Vec::with_capacity(steps + 1),
        q: Vec::with_capacity(steps + 1),
        min_distance: Vec::new(),
        closest_pair: Vec::new(),
        active_constraints: Vec::new(),
        task_error: Vec::new(),
        status: Vec::new(),
        step_time_us: Vec::new(),
    };
    let mut step = ControlStep::default();
    for k in 0..=steps {
        let start = std::time::Instant::now();
        controller.step_into(&q, &tasks, None, &mut step)?;
        out.step_time_us.push(start.elapsed().as_secs_f64() * 1e6);
        let (closest, d) = step.closest(pairs.len()).unwrap_or((0, f64::INFINITY));
        out.time.push(k as f64 * DT);
        out.q.push(q.clone());
        out.min_distance.push(d);
        out.closest_pair.push(names[closest].clone());
        out.active_constraints.push(step.active_constraints.iter().map(|&i| names[i].clone()).collect());
        out.task_error.push(step.task_error);
        out.status.push(step.status.name().into());
        if k < steps {
            q.iter_mut().zip(step.velocity.iter()).for_each(|(x, v)| *x += DT * v);
        }
    }
    Ok(out)
}

/// Every `RECORD_EVERY`-th step goes into the JSON, the figure and the page (25 Hz; the checks
/// read every step).
pub const RECORD_EVERY: usize = 4;

impl Run {
    /// Every `every`-th step (and the last).
    fn thinned(&self, every: usize) -> Run {
        let n = self.time.len();
        let keep = |k: &usize| k.is_multiple_of(every) || *k + 1 == n;
        fn pick<T: Clone>(v: &[T], keep: &dyn Fn(&usize) -> bool) -> Vec<T> {
            v.iter().enumerate().filter(|(k, _)| keep(k)).map(|(_, x)| x.clone()).collect()
        }
        Run {
            algebra: self.algebra.clone(),
            vfi: self.vfi,
            time: pick(&self.time, &keep),
            q: pick(&self.q, &keep),
            min_distance: pick(&self.min_distance, &keep),
            closest_pair: pick(&self.closest_pair, &keep),
            active_constraints: pick(&self.active_constraints, &keep),
            task_error: pick(&self.task_error, &keep),
            status: pick(&self.status, &keep),
            step_time_us: pick(&self.step_time_us, &keep),
        }
    }
}

/// The largest joint difference between two runs over all steps.
fn max_joint_difference(a: &Run, b: &Run) -> f64 {
    a.q.iter().zip(&b.q).flat_map(|(x, y)| x.iter().zip(y).map(|(u, v)| (u - v).abs())).fold(0.0, f64::max)
}

fn minimum(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::INFINITY, f64::min)
}

fn checks(runs: &[Run]) -> Result<Vec<Check>, ExperimentError> {
    let model = panda(DEFAULT_EE_FRAME)?;
    let (lower, upper) = (model.lower_limits(), model.upper_limits());
    let mut checks = Vec::new();
    for r in runs {
        let label = format!("{} {} VFIs", r.algebra, if r.vfi { "with" } else { "without" });
        let d = minimum(&r.min_distance);
        checks.push(if r.vfi {
            Check::at_least(
                format!("{label}: minimum link distance over the run (m)"),
                d,
                SAFE_DISTANCE - SAFE_TOLERANCE,
            )
        } else {
            Check::at_most(format!("{label}: minimum link distance over the run (m, < 0: interpenetration)"), d, 0.0)
        });
        let beyond =
            r.q.iter()
                .flat_map(|q| q.iter().enumerate().map(|(i, x)| (lower[i % 7] - x).max(x - upper[i % 7])))
                .fold(f64::NEG_INFINITY, f64::max);
        checks.push(Check::at_most(format!("{label}: joint limits kept (largest excess, rad)"), beyond, 0.0));
        let failed = r.status.iter().filter(|s| s.as_str() != "solved" && s.as_str() != "almost-solved").count();
        checks.push(Check::at_most(format!("{label}: QP steps not solved"), failed as f64, 0.0));
        let last = r.task_error.last().copied().unwrap_or(f64::INFINITY);
        checks.push(Check::at_most(format!("{label}: final task error |e|"), last, 1e-3));
    }
    for vfi in [false, true] {
        let of = |name: &str| runs.iter().find(|r| r.algebra == name && r.vfi == vfi);
        if let (Some(dq), Some(cga), Some(pga)) = (of("dq"), of("cga"), of("pga")) {
            let d = max_joint_difference(dq, cga).max(max_joint_difference(dq, pga));
            let what = if vfi { "with" } else { "without" };
            checks.push(Check::at_most(format!("DQ, CGA and PGA trajectories {what} VFIs agree (rad)"), d, AGREEMENT));
        }
    }
    Ok(checks)
}

/// The figure of the runs, and the figure of their step times.
fn figures(runs: &[Run]) -> (Chart, Chart) {
    let colors = [("dq", "#e08a1e"), ("cga", "#3a6fd8"), ("pga", "#2ca02c")];
    let curves = |f: &dyn Fn(&Run) -> &Vec<f64>, scale: f64| -> Vec<Curve> {
        runs.iter()
            .map(|r| Curve {
                label: format!("{} {} VFIs", r.algebra.to_uppercase(), if r.vfi { "with" } else { "without" }),
                color: colors.iter().find(|c| c.0 == r.algebra).map_or("#000", |c| c.1).into(),
                dashed: !r.vfi,
                points: r.time.iter().zip(f(r)).map(|(t, v)| (*t, v * scale)).collect(),
            })
            .collect()
    };
    let panels = [
        Panel {
            label: "minimum link distance (mm)".into(),
            curves: curves(&|r| &r.min_distance, 1e3),
            bound: Some(Bound { value: SAFE_DISTANCE * 1e3, label: format!("d_safe = {} mm", SAFE_DISTANCE * 1e3) }),
            log: false,
        },
        Panel { label: "task error |e| (log)".into(), curves: curves(&|r| &r.task_error, 1.0), bound: None, log: true },
    ];
    let timing = Panel {
        label: "control step (µs, log)".into(),
        curves: curves(&|r| &r.step_time_us, 1.0),
        bound: None,
        log: true,
    };
    (
        Chart {
            title: "cross-arms: the hands swap sides, with and without link VFIs".into(),
            panels: panels.to_vec(),
            markers: Vec::new(),
        },
        Chart {
            title: "cross-arms: QP control step times (this machine)".into(),
            panels: vec![timing],
            markers: Vec::new(),
        },
    )
}

fn view(runs: &[Run]) -> Result<View, ExperimentError> {
    let arms = two_pandas::<cdts_dq::DualQuaternion<f64>>(DEFAULT_EE_FRAME, LogConvention::Decoupled)?;
    let mut state = arms.state();
    let [(p1, _), (p2, _)] = targets();
    let mark = |p: &Vector3<f64>| Shape::point(point(p), "#d62728").labelled("hands' targets");
    let marks = vec![mark(&p1), mark(&p2)];
    let mut scenes = Vec::new();
    for r in runs.iter().filter(|r| r.algebra == "dq" || r.algebra == "cga") {
        let mut frames = Vec::with_capacity(r.q.len());
        for (t, q) in r.time.iter().zip(&r.q) {
            arms.evaluate(q, &mut state)?;
            frames.push(frame(*t, &chains(&state, bases(&arms)), q, Vec::new()));
        }
        let name = format!("{} {} VFIs", r.algebra, if r.vfi { "with" } else { "without" });
        let placed = pandas_at(&arms.base_poses());
        let scene =
            ViewScene { name, axis: "time".into(), frames, shapes: marks.clone(), markers: vec![], arms: placed };
        scenes.push(scene.thinned(MAX_FRAMES));
    }
    panda_view("cross-arms: the hands swap sides under the QP controller".into(), scenes)
}

/// The experiment: six runs (three algebras, with and without VFIs), their checks, figure and
/// 3-D page.
pub fn cross_arms<B: CdtsBackend>() -> Result<Experiment, ExperimentError> {
    let mut runs = Vec::new();
    for vfi in [false, true] {
        runs.push(run::<cdts_dq::DualQuaternion<f64>, B>(vfi, QpMethod::InteriorPoint)?);
        runs.push(run::<cdts_cga::Motor<f64>, B>(vfi, QpMethod::InteriorPoint)?);
        runs.push(run::<cdts_pga::Motor<f64>, B>(vfi, QpMethod::InteriorPoint)?);
    }
    let checks = checks(&runs)?;
    let runs: Vec<Run> = runs.iter().map(|r| r.thinned(RECORD_EVERY)).collect();
    let mut extra = serde_json::Map::new();
    extra.insert("workcell".into(), serde_json::to_value(crate::multi::workcell(&default_bases())).unwrap_or_default());
    extra.insert("d_safe".into(), SAFE_DISTANCE.into());
    extra.insert("recorded_every_steps".into(), RECORD_EVERY.into());
    extra.insert("runs".into(), serde_json::to_value(&runs).unwrap_or_default());
    let (figure, timing_figure) = figures(&runs);
    let timing = crate::Timing {
        runs: runs
            .iter()
            .map(|r| crate::RunTiming {
                label: format!("{} {} VFIs", r.algebra, if r.vfi { "with" } else { "without" }),
                time: r.time.clone(),
                step_time_us: r.step_time_us.clone(),
            })
            .collect(),
        figure: Some(timing_figure),
    };
    Ok(Experiment {
        name: "cross-arms".into(),
        description: format!(
            "QP differential kinematics (Clarabel) at {} Hz for {DURATION} s: the hands swap sides (relative and \
             absolute motor tasks), with and without vector-field inequalities between links 3-7 and the hands of \
             the two arms (36 capsule pairs, d_safe {SAFE_DISTANCE} m); joint position and velocity limits always; \
             DQ, CGA and PGA from the same code",
            1.0 / DT
        ),
        backend: B::NAME.name().into(),
        solves: Vec::new(),
        series: Vec::new(),
        checks,
        figure: figure.into(),
        view: Some(view(&runs)?),
        extra,
        timing,
    })
}
