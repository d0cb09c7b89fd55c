//! `cdts experiments`: the paper's inverse-kinematics experiments (Section IV-A to IV-C and the
//! plane example of Section III-B) on the built-in two-Panda workcell, each written once over a
//! generic algebra and run for every algebra that expresses its task.
//!
//! Every experiment returns an [`Experiment`]: the solves (status, iterations, timing, norms,
//! initial and final configurations and end-effector poses, per-iteration norms), the checks of
//! its outcome computed from the result, and a figure.

use cdts_algebra::MotorChart;
use cdts_api::registry::Algebra;
use cdts_api::tasks::{expresses, TaskKind};
use cdts_core::space::CdtsBackend;
mod error;
pub use error::ExperimentError;
pub mod balance;
pub mod bar_chart;
pub mod chart;
pub mod cross_arms;
pub mod episodes;
pub mod figure;
pub mod multi;
mod scenarios;
pub mod view;
pub mod welded;

use cdts_algebra::RigidMotion;
use cdts_core::kinematics::OwnKinematics;
use cdts_core::space::CdtsState;
use cdts_core::tasks::problem::TaskProblem;
use cdts_core::tasks::{CdtsView, Evaluator, F64Evaluator, TaskStack};
use cdts_solvers::{least_squares, solve_constrained, solve_sqp, ConstrainedOptions, Options, SqpOptions};
use chart::Drawing as _;
use figure::Scene;
use nalgebra::Vector3;
use serde::Serialize;
use std::time::Instant;

pub use scenarios::{run_experiment, run_experiment_on, NAMES};

/// An end-effector pose in a result file.
#[derive(Clone, Debug, Serialize)]
pub struct PoseRecord {
    /// Position (m).
    pub position: [f64; 3],
    /// Rotation matrix, rows.
    pub rotation: [[f64; 3]; 3],
}

impl PoseRecord {
    fn of<A: OwnKinematics<Scalar = f64>>(m: &A) -> Self {
        let (r, t) = m.to_rotation_translation();
        PoseRecord { position: [t.x, t.y, t.z], rotation: [0, 1, 2].map(|i| [r[(i, 0)], r[(i, 1)], r[(i, 2)]]) }
    }

    /// Position as a vector.
    pub fn position(&self) -> Vector3<f64> {
        Vector3::from(self.position)
    }
}

/// One solve of one variant in one algebra.
#[derive(Clone, Debug, Serialize)]
pub struct Solve {
    /// Which formulation.
    pub variant: String,
    /// `"cga"` or `"dq"`.
    pub algebra: String,
    /// Solver exit status.
    pub status: String,
    /// Iterations (inner iterations, summed, for a constrained solve).
    pub iterations: usize,
    /// Median wall time of one solve (µs), over repeated solves: in `<name>.timing.json`, not in
    /// the result file (which two runs write byte for byte the same).
    #[serde(skip)]
    pub solve_time_us: f64,
    /// Final objective norm.
    pub residual_norm: f64,
    /// Final constraint norm (`|c|∞`), for a constrained solve.
    pub constraint_norm: Option<f64>,
    /// Initial configuration.
    pub q_initial: Vec<f64>,
    /// Final configuration.
    pub q_final: Vec<f64>,
    /// End-effector poses at the start.
    pub ee_initial: [PoseRecord; 2],
    /// End-effector poses at the end.
    pub ee_final: [PoseRecord; 2],
    /// Objective norm after each iteration (constrained: after each outer iteration).
    pub residual_history: Vec<f64>,
    /// Constraint norm after each outer iteration (constrained solves).
    pub constraint_history: Vec<f64>,
    /// Joint positions (base, joints, end effector) of both arms, initial and final, for figures.
    #[serde(skip)]
    pub chains: [[Vec<Vector3<f64>>; 2]; 2],
    /// Both arms' joint positions at the start and after each iteration (outer iterations of a
    /// constrained solve), for the 3-D page.
    #[serde(skip)]
    pub frames: Vec<[Vec<Vector3<f64>>; 2]>,
    /// The configurations `frames` are drawn from (the page's frame `k` is `iterates[k]`).
    pub iterates: Vec<Vec<f64>>,
}

/// A check of an experiment's outcome, computed from its result.
#[derive(Clone, Debug, Serialize)]
pub struct Check {
    /// What is checked.
    pub name: String,
    /// The measured value.
    pub value: f64,
    /// The bound.
    pub limit: f64,
    /// `value ≤ limit` (or `≥` for a lower bound).
    pub passed: bool,
    /// `"at most"` or `"at least"`.
    pub kind: String,
}

impl Check {
    /// `value ≤ limit`.
    pub fn at_most(name: impl Into<String>, value: f64, limit: f64) -> Self {
        Check { name: name.into(), value, limit, passed: value <= limit, kind: "at most".into() }
    }
    /// `value ≥ limit`.
    pub fn at_least(name: impl Into<String>, value: f64, limit: f64) -> Self {
        Check { name: name.into(), value, limit, passed: value >= limit, kind: "at least".into() }
    }
}

/// One experiment's result.
#[derive(Clone, Debug, Serialize)]
pub struct Experiment {
    /// Name on the command line.
    pub name: String,
    /// What it does (and the paper's section).
    pub description: String,
    /// The backend of the kinematics, the CDTS and the tasks (`"native"` or `"canonical"`).
    pub backend: String,
    /// Every solve (inverse-kinematics experiments).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub solves: Vec<Solve>,
    /// Time series (control experiments).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub series: Vec<balance::TimeSeries>,
    /// The outcome checks.
    pub checks: Vec<Check>,
    /// The figure (SVG, written next to the JSON) and its targets.
    #[serde(skip)]
    pub figure: figure::Figure,
    /// What the 3-D page shows (`<name>.html`, and `cdts view` of the JSON).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub view: Option<cdts_view::View>,
    /// Further fields of an experiment's JSON (the multi-arm experiments' `workcell`, `target`
    /// and solves).
    #[serde(flatten)]
    pub extra: serde_json::Map<String, serde_json::Value>,
    /// The wall times of runs in `extra` (cross-arms' control steps), and the figure of the time
    /// series' step times: what depends on the machine, written apart (`<name>.timing.json`,
    /// `<name>.timing.svg`).
    #[serde(skip)]
    pub timing: Timing,
}

/// What an experiment measured of the machine rather than of the robots.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Timing {
    /// Per-step wall times of runs kept in the experiment's `extra` (label, times in µs).
    pub runs: Vec<RunTiming>,
    /// The chart of the step times, for experiments that step in time.
    #[serde(skip)]
    pub figure: Option<chart::Chart>,
}

/// One run's wall time per step.
#[derive(Clone, Debug, Serialize)]
pub struct RunTiming {
    /// Which run (its algebra and variant).
    pub label: String,
    /// The step's time in the run (s).
    pub time: Vec<f64>,
    /// The step's wall time (µs).
    pub step_time_us: Vec<f64>,
}

impl Experiment {
    /// `<name>.timing.json`: each solve's median time, each time series' and run's step times.
    pub fn timing_json(&self) -> serde_json::Value {
        let solves: Vec<_> = self
            .solves
            .iter()
            .map(|s| serde_json::json!({"variant": s.variant, "algebra": s.algebra, "solve_time_us": s.solve_time_us}))
            .collect();
        let mut runs: Vec<RunTiming> = self
            .series
            .iter()
            .map(|s| RunTiming {
                label: format!("{} plant ({})", s.plant, s.algebra),
                time: s.time.clone(),
                step_time_us: s.solve_time_us.clone(),
            })
            .collect();
        runs.extend(self.timing.runs.iter().cloned());
        serde_json::json!({"name": self.name, "solves": solves, "runs": runs})
    }

    /// All checks passed and every solve ended with success.
    pub fn passed(&self) -> bool {
        self.checks.iter().all(|c| c.passed)
    }
}

/// Joint positions of both arms: base, every joint frame, end effector.
pub fn chains<A: OwnKinematics<Scalar = f64>, B: CdtsBackend>(
    s: &CdtsState<A, B>,
    bases: [Vector3<f64>; 2],
) -> [Vec<Vector3<f64>>; 2] {
    let chain = |arm: &cdts_core::kinematics::ChainState<A, B>, base: Vector3<f64>| {
        let mut points = vec![base];
        points.extend((0..arm.dof()).map(|i| arm.frame_rotation_translation(i).1));
        points.push(arm.ee.translation());
        points
    };
    [chain(&s.arm1, bases[0]), chain(&s.arm2, bases[1])]
}

/// Where the arms' bases are: the first point of each drawn chain.
fn bases<E: Evaluator>(evaluator: &E) -> [Vector3<f64>; 2] {
    evaluator.base_poses().map(|p| p.translation)
}

/// Median of repeated runs of `f` (at least 5, at most 200, about 30 ms in total).
fn median_time_us(mut f: impl FnMut()) -> f64 {
    let mut times = Vec::new();
    let start = Instant::now();
    while times.len() < 5 || (times.len() < 200 && start.elapsed().as_secs_f64() < 0.03) {
        let t = Instant::now();
        f();
        times.push(t.elapsed().as_secs_f64() * 1e6);
    }
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

/// The algebra's name from its state type.
fn algebra_of<S: CdtsView>() -> &'static str {
    <S::Algebra as RigidMotion>::NAME
}

/// Initial and final end-effector poses, and both arms' chains at both ends.
type Recorded = ([PoseRecord; 2], [PoseRecord; 2], [[Vec<Vector3<f64>>; 2]; 2]);

fn record<E: F64Evaluator>(evaluator: &E, q0: &[f64], q: &[f64]) -> Result<Recorded, ExperimentError>
where
    E::State: CdtsView,
{
    let mut s = evaluator.new_state();
    evaluator.evaluate(q0, &mut s)?;
    let c = s.cdts();
    let b = bases(evaluator);
    let initial = [PoseRecord::of(&c.arm1.ee), PoseRecord::of(&c.arm2.ee)];
    let chains_initial = chains(c, b);
    evaluator.evaluate(q, &mut s)?;
    let c = s.cdts();
    Ok((initial, [PoseRecord::of(&c.arm1.ee), PoseRecord::of(&c.arm2.ee)], [chains_initial, chains(c, b)]))
}

/// Joint limits of the evaluator as solver bounds.
pub fn bounded<E: F64Evaluator>(evaluator: &E, options: Options) -> Options {
    Options { lower: Some(evaluator.lower_limits()), upper: Some(evaluator.upper_limits()), ..options }
}

/// Minimises `½|objective|²` from `q0`.
pub fn solve_least_squares<E: F64Evaluator>(
    variant: &str,
    evaluator: &E,
    objective: &TaskStack<E::State>,
    q0: &[f64],
    options: &Options,
) -> Result<Solve, ExperimentError>
where
    E::State: CdtsView,
{
    let mut problem = TaskProblem::new(evaluator, objective);
    let report = least_squares::solve(&mut problem, q0, &Options { record_iterates: true, ..options.clone() });
    let time = median_time_us(|| {
        let mut p = TaskProblem::new(evaluator, objective);
        std::hint::black_box(least_squares::solve(&mut p, q0, options));
    });
    let (ee_initial, ee_final, chains) = record(evaluator, q0, &report.x)?;
    Ok(Solve {
        variant: variant.into(),
        algebra: algebra_of::<E::State>().into(),
        status: report.status.to_string(),
        iterations: report.iterations,
        solve_time_us: time,
        residual_norm: report.residual_norm,
        constraint_norm: None,
        q_initial: q0.to_vec(),
        q_final: report.x.clone(),
        ee_initial,
        ee_final,
        residual_history: std::iter::once(report.initial_residual_norm)
            .chain(report.history.iter().map(|h| h.residual_norm))
            .collect(),
        constraint_history: Vec::new(),
        chains,
        frames: frames_of(evaluator, &report.iterates)?,
        iterates: report.iterates,
    })
}

/// Both arms' joint positions at each configuration of `iterates`.
fn frames_of<E: F64Evaluator>(evaluator: &E, iterates: &[Vec<f64>]) -> Result<Vec<[Vec<Vector3<f64>>; 2]>, String>
where
    E::State: CdtsView,
{
    let mut s = evaluator.new_state();
    let mut out = Vec::with_capacity(iterates.len());
    let b = bases(evaluator);
    for q in iterates {
        evaluator.evaluate(q, &mut s)?;
        out.push(chains(s.cdts(), b));
    }
    Ok(out)
}

/// Which equality-constrained solver.
#[derive(Clone, Debug)]
pub enum ConstrainedSolver {
    /// Gauss-Newton SQP on the KKT system.
    Sqp(SqpOptions),
    /// The augmented Lagrangian.
    AugmentedLagrangian(ConstrainedOptions),
}

/// `(status, x, iterations, |f|, |c|, history, iterates)` of either constrained solver.
type ConstrainedOutcome = (String, Vec<f64>, usize, f64, f64, Vec<(f64, f64)>, Vec<Vec<f64>>);

pub(crate) fn run_constrained<P: cdts_solvers::Constrained>(
    problem: &mut P,
    q0: &[f64],
    solver: &ConstrainedSolver,
) -> ConstrainedOutcome {
    match solver {
        ConstrainedSolver::Sqp(o) => {
            let r = solve_sqp(problem, q0, &SqpOptions { record_iterates: true, ..o.clone() });
            (r.status.to_string(), r.x, r.iterations, r.objective_norm, r.constraint_norm, r.history, r.iterates)
        }
        ConstrainedSolver::AugmentedLagrangian(o) => {
            let r = solve_constrained(problem, q0, o);
            (r.status.to_string(), r.x, r.inner_iterations, r.objective_norm, r.constraint_norm, r.history, r.iterates)
        }
    }
}

/// Minimises `½|objective|²` subject to `constraint = 0` from `q0`.
pub fn solve_constrained_ls<E: F64Evaluator>(
    variant: &str,
    evaluator: &E,
    objective: &TaskStack<E::State>,
    constraint: &TaskStack<E::State>,
    q0: &[f64],
    solver: &ConstrainedSolver,
) -> Result<Solve, ExperimentError>
where
    E::State: CdtsView,
{
    let mut problem = TaskProblem::constrained(evaluator, objective, constraint);
    let (status, x, iterations, objective_norm, constraint_norm, history, iterates) =
        run_constrained(&mut problem, q0, solver);
    let time = median_time_us(|| {
        let mut p = TaskProblem::constrained(evaluator, objective, constraint);
        std::hint::black_box(run_constrained(&mut p, q0, solver));
    });
    let (ee_initial, ee_final, chains) = record(evaluator, q0, &x)?;
    Ok(Solve {
        variant: variant.into(),
        algebra: algebra_of::<E::State>().into(),
        status,
        iterations,
        solve_time_us: time,
        residual_norm: objective_norm,
        constraint_norm: Some(constraint_norm),
        q_initial: q0.to_vec(),
        q_final: x,
        ee_initial,
        ee_final,
        residual_history: history.iter().map(|h| h.0).collect(),
        constraint_history: history.iter().map(|h| h.1).collect(),
        chains,
        frames: frames_of(evaluator, &iterates)?,
        iterates,
    })
}

/// Adds a solve's initial (grey, once) and final arms to a scene.
pub fn draw_solve(scene: &mut Scene, solve: &Solve, color: &str, dashed: bool, with_initial: bool) {
    if with_initial {
        for arm in &solve.chains[0] {
            scene.arm(arm.clone(), "#b0b0b0", false);
        }
    }
    for arm in &solve.chains[1] {
        scene.arm(arm.clone(), color, dashed);
    }
}

/// `max_i |a_i - b_i|`.
pub fn max_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()))
}

/// The summary table (markdown) of some experiments.
pub fn summary(experiments: &[Experiment]) -> String {
    use std::fmt::Write as _;
    let mut out = String::new();
    let _ =
        writeln!(out, "| experiment | variant | algebra | status | iterations | time (µs) | residual | constraint |");
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|");
    for e in experiments {
        for s in &e.solves {
            let c = s.constraint_norm.map_or("—".to_string(), |c| format!("{c:.1e}"));
            let _ = writeln!(
                out,
                "| {} | {} | {} | {} | {} | {:.0} | {:.1e} | {c} |",
                e.name, s.variant, s.algebra, s.status, s.iterations, s.solve_time_us, s.residual_norm
            );
        }
    }
    let series: Vec<_> = experiments.iter().flat_map(|e| e.series.iter().map(move |s| (e, s))).collect();
    if !series.is_empty() {
        let _ = writeln!(out);
        let _ = writeln!(
            out,
            "| experiment | plant | algebra | MPC steps | median step (µs) | max step (µs) | max tilt after lift (deg) | max torque / limit | iLQR statuses |"
        );
        let _ = writeln!(out, "|---|---|---|---|---|---|---|---|---|");
        for (e, s) in series {
            let mut times = s.solve_time_us.clone();
            times.sort_by(f64::total_cmp);
            let after: Vec<f64> =
                s.time.iter().zip(&s.tilt_deg).filter(|(t, _)| **t >= balance::LIFT_END).map(|(_, v)| *v).collect();
            let mut statuses: Vec<(String, usize)> = Vec::new();
            for st in &s.status {
                match statuses.iter_mut().find(|(name, _)| name == st) {
                    Some((_, n)) => *n += 1,
                    None => statuses.push((st.clone(), 1)),
                }
            }
            let statuses: Vec<String> = statuses.iter().map(|(n, c)| format!("{c} {n}")).collect();
            let _ = writeln!(
                out,
                "| {} | {} | {} | {} | {:.0} | {:.0} | {:.2} | {:.2} | {} |",
                e.name,
                s.plant,
                s.algebra,
                s.time.len(),
                times.get(times.len() / 2).copied().unwrap_or(f64::NAN),
                times.last().copied().unwrap_or(f64::NAN),
                after.iter().fold(0.0_f64, |m, v| m.max(*v)),
                s.torque_ratio.iter().fold(0.0_f64, |m, v| m.max(*v)),
                statuses.join(", ")
            );
        }
    }
    let _ = writeln!(out);
    let _ = writeln!(out, "| experiment | check | measured | bound | |");
    let _ = writeln!(out, "|---|---|---|---|---|");
    for e in experiments {
        for c in &e.checks {
            let _ = writeln!(
                out,
                "| {} | {} | {:.2e} | {} {:.0e} | {} |",
                e.name,
                c.name,
                c.value,
                if c.kind == "at most" { "≤" } else { "≥" },
                c.limit,
                if c.passed { "pass" } else { "FAIL" }
            );
        }
    }
    out
}

/// The tasks an experiment solves, as kinds of the task catalogue.
pub fn tasks_of(name: &str) -> &'static [TaskKind] {
    use TaskKind::*;
    match name {
        "reach-point" => &[CooperativePoint],
        "reach-circle" => &[PointPairInCircle, ReachPose],
        "align-axes" => &[LineAlignment],
        "absolute-axis" => &[AbsoluteAxis],
        "reach-plane" => &[PointOnPlane],
        "balance-plate" => &[ReachPose, LineAlignment, AbsoluteAxis, Distance, Position],
        "three-arm-circle" => &[CooperativeCircle],
        "four-arm-sphere" => &[CooperativeSphere],
        "three-arm-mean" => &[MeanMotor],
        "cross-arms" => &[ReachMotor],
        _ => &[],
    }
}

/// The algebras in which an experiment is solved: those that express all its tasks (the
/// catalogue's expressiveness table).
pub fn algebras_of(name: &str) -> Vec<&'static str> {
    let expresses_all = |a: &Algebra| tasks_of(name).iter().all(|&k| expresses(*a, k));
    Algebra::ALL.iter().filter(|a| expresses_all(a)).map(|a| a.name()).collect()
}

/// Runs the named experiments (all when `names` is empty; with `algebra`, those it expresses), writes `<dir>/<name>.json`,
/// `<dir>/<name>.svg`, the page `<dir>/<name>.html`, the wall times `<dir>/<name>.timing.json` (and `.timing.svg`), with
/// `png` each figure as `<dir>/<name>.chart.png`, reports progress through `progress`, and returns the results.
pub fn run(
    names: &[String],
    dir: &std::path::Path,
    plant: balance::PlantKind,
    backend: cdts_algebra::Backend,
    algebra: Option<&str>,
    png: bool,
    mut progress: impl FnMut(&str),
) -> Result<Vec<Experiment>, ExperimentError> {
    let expresses = |n: &str| algebra.is_none_or(|a| algebras_of(n).contains(&a));
    let names: Vec<&str> = if names.is_empty() {
        NAMES.iter().copied().filter(|n| expresses(n)).collect()
    } else {
        names.iter().map(|s| s.as_str()).collect()
    };
    for n in &names {
        if !NAMES.contains(n) {
            return Err(ExperimentError::Unknown { name: n.to_string() });
        }
        if !expresses(n) {
            let (algebra, experiment) = (algebra.unwrap_or_default().to_string(), n.to_string());
            return Err(ExperimentError::NotExpressed { algebra, experiment, solved_in: algebras_of(n) });
        }
    }
    cdts_api::batch::check_output_dir(dir)
        .map_err(|message| ExperimentError::Output { path: dir.display().to_string(), message })?;
    let mut out = Vec::new();
    for name in names {
        let start = Instant::now();
        let e = run_experiment_on(name, plant, backend)?;
        let json = serde_json::to_string_pretty(&e).map_err(|e| ExperimentError::Failed(e.to_string()))?;
        let write = |ext: &str, text: &str| {
            let path = dir.join(format!("{name}.{ext}"));
            std::fs::write(&path, text).map_err(|e| ExperimentError::Output {
                path: path.display().to_string(),
                message: format!("cannot write: {e}"),
            })
        };
        write("json", &json)?;
        write("svg", &e.figure.svg)?;
        let timing =
            serde_json::to_string_pretty(&e.timing_json()).map_err(|e| ExperimentError::Failed(e.to_string()))?;
        write("timing.json", &timing)?;
        if let Some(chart) = &e.timing.figure {
            write("timing.svg", &chart.svg())?;
        }
        let chart_png = dir.join(format!("{name}.chart.png"));
        if let Some(Err(message)) = png.then(|| e.figure.png(&chart_png)).flatten() {
            return Err(ExperimentError::Output { path: chart_png.display().to_string(), message });
        }
        if let Some(v) = &e.view {
            write("html", &cdts_view::page(&v.clone().with_meshes(&cdts_view::built_in_meshes)))?;
        }
        let passed = e.checks.iter().filter(|c| c.passed).count();
        progress(&format!(
            "{name}: {} solves, {} time series, {passed}/{} checks passed, {:.1} s -> {}/{name}.{{json,svg,html}}",
            e.solves.len(),
            e.series.len(),
            e.checks.len(),
            start.elapsed().as_secs_f64(),
            dir.display()
        ));
        out.push(e);
    }
    Ok(out)
}
