//! Constrained differential kinematics, written once over the task stack and the distances:
//! DQ Robotics' `DQ_ClassicQPController` with vector-field inequalities (Marinho, Adorno et al.,
//! IEEE T-RO 2019). Each step solves
//!
//! ```text
//! q̇ = argmin ½ |J q̇ + η e|² + λ |q̇|²
//!     subject to  J_eq q̇ = -η e_eq                        (equality tasks)
//!                 -J_d q̇ ≤ η_d (d - d_safe)              (a VFI per monitored pair of links, per obstacle)
//!                 max(-v̄, η_q (q_min - q)) ≤ q̇ ≤ min(v̄, η_q (q_max - q))  (joint velocity limits, position limits as VFIs)
//! ```
//!
//! with one kinematics pass per arm: the tasks, the link frames and the joint axes all read the
//! same evaluated state. The QP goes to Clarabel or OSQP ([`cdts_solvers::qp`], [`QpSettings::method`]); its status reaches the
//! caller in [`ControlStep::status`] (a failed solve commands zero velocity). A VFI enters the QP
//! when its pair is within the influence distance, so far pairs cost no rows; the distances of
//! all monitored pairs are measured every step.

use crate::collision::{distance, ArmShapes, Body, BodyFrames, CollisionError, Measuring, Placed, Shape};
use crate::space::{CdtsBackend, DualArm};
use crate::tasks::{CdtsView, Evaluator, TaskError, TaskStack};
use cdts_solvers::qp::{QpMethod, QpProblem, QpReport, QpSolver, QpStatus};
use nalgebra::{DMatrix, DVector, Vector3};
use std::fmt;
use std::time::Instant;

/// The gains and bounds of [`QpController`].
#[derive(Clone, Debug, PartialEq)]
pub struct QpSettings {
    /// `η`: the task gain (1/s).
    pub gain: f64,
    /// `λ`: the damping of `|q̇|²`.
    pub damping: f64,
    /// `η_d`: the gain of the vector-field inequalities (1/s).
    pub vfi_gain: f64,
    /// `d_safe`: the distance the VFIs keep between the surfaces (metres).
    pub safe_distance: f64,
    /// A pair's VFI enters the QP when its distance is below this (metres).
    pub influence_distance: f64,
    /// `η_q`: the gain of the joint position limits as VFIs (1/s).
    pub joint_limit_gain: f64,
    /// Whether the link and obstacle VFIs are imposed (the distances are measured either way).
    pub collision_avoidance: bool,
    /// The QP solver. Clarabel's interior point solves only the rows within the influence
    /// distance, cold; OSQP keeps every monitored pair's row (those out of influence without
    /// bound) so that each step starts from the previous one.
    pub method: QpMethod,
}

impl Default for QpSettings {
    fn default() -> Self {
        QpSettings {
            gain: 5.0,
            damping: 1e-3,
            vfi_gain: 2.0,
            safe_distance: 0.02,
            influence_distance: 0.25,
            joint_limit_gain: 2.0,
            collision_avoidance: true,
            method: QpMethod::InteriorPoint,
        }
    }
}

/// A monitored pair: `(arm, capsule)` of each side, capsules of the arms' [`ArmShapes`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LinkPair {
    /// The first capsule.
    pub first: (usize, usize),
    /// The second.
    pub second: (usize, usize),
}

/// A fixed obstacle of the workcell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Obstacle {
    /// The half space behind the plane `normal·x = offset` (the arms stay on the normal's side).
    Plane {
        /// Its normal.
        normal: Vector3<f64>,
        /// `normal·x` on the plane.
        offset: f64,
    },
    /// A ball.
    Sphere {
        /// Its centre.
        center: Vector3<f64>,
        /// Its radius.
        radius: f64,
    },
}

impl Obstacle {
    fn shape(&self) -> Shape {
        match *self {
            Obstacle::Plane { normal, offset } => Shape::Plane { normal, offset },
            Obstacle::Sphere { center, radius } => Shape::Sphere { center, radius },
        }
    }
}

/// What the controller keeps off what: the arms' capsules, the monitored pairs between them,
/// the obstacles and the capsules each obstacle is kept from.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Workcell {
    /// The capsules of arm 1 and arm 2.
    pub shapes: [ArmShapes; 2],
    /// The monitored pairs of capsules.
    pub pairs: Vec<LinkPair>,
    /// The obstacles, each with the `(arm, capsule)`s it is kept from.
    pub obstacles: Vec<(Obstacle, Vec<(usize, usize)>)>,
}

impl Workcell {
    /// Every capsule named in `names` on one arm against every one on the other (the Panda's
    /// default, links 3-7 and the hand: 36 pairs).
    pub fn cross_arm(shapes: [ArmShapes; 2], names: &[&str]) -> Self {
        let pick = |arm: usize| -> Vec<(usize, usize)> {
            names.iter().filter_map(|n| shapes[arm].index(n).map(|i| (arm, i))).collect()
        };
        let (left, right) = (pick(0), pick(1));
        let pairs = left.iter().flat_map(|&a| right.iter().map(move |&b| LinkPair { first: a, second: b })).collect();
        Workcell { shapes, pairs, obstacles: Vec::new() }
    }

    /// The names of the Panda's monitored links.
    pub const PANDA_MONITORED: [&'static str; 6] = ["link3", "link4", "link5", "link6", "link7", "hand"];

    fn placed(&self, (arm, index): (usize, usize)) -> Option<Placed> {
        let c = self.shapes.get(arm)?.capsules.get(index)?;
        Some(Placed { body: Body::Link { arm, joint: c.joint }, shape: Shape::of(c) })
    }

    /// The name of a capsule (`"arm1.link4"`).
    pub fn name(&self, (arm, index): (usize, usize)) -> String {
        let name = self.shapes.get(arm).and_then(|s| s.capsules.get(index)).map_or("?", |c| c.name.as_str());
        format!("arm{}.{name}", arm + 1)
    }

    /// Every constrained pair as two placed shapes: the link pairs, then each obstacle's.
    fn constrained(&self) -> Result<Vec<(Placed, Placed)>, ControlError> {
        let missing = |p: (usize, usize)| ControlError::Workcell(format!("no capsule {} on arm {}", p.1, p.0 + 1));
        let mut out = Vec::new();
        for pair in &self.pairs {
            let first = self.placed(pair.first).ok_or_else(|| missing(pair.first))?;
            out.push((first, self.placed(pair.second).ok_or_else(|| missing(pair.second))?));
        }
        for (obstacle, capsules) in &self.obstacles {
            let world = Placed { body: Body::World, shape: obstacle.shape() };
            for &c in capsules {
                let link = self.placed(c).ok_or_else(|| missing(c))?;
                match (obstacle, link.shape) {
                    // A capsule's distance from a plane is its nearer end's: a VFI on that end alone
                    // lets the other swing through (the nearer end alternates, measured). One VFI
                    // per end, as a ball of the capsule's radius.
                    (Obstacle::Plane { .. }, Shape::Capsule { a, b, radius }) => {
                        for center in [a, b] {
                            out.push((Placed { shape: Shape::Sphere { center, radius }, ..link }, world));
                        }
                    }
                    _ => out.push((link, world)),
                }
            }
        }
        Ok(out)
    }
}

/// Why a step could not be taken (a QP that fails to solve is a status, not an error).
#[derive(Clone, Debug, PartialEq)]
pub enum ControlError {
    /// A task could not be evaluated (the configuration, a degenerate target).
    Task(TaskError),
    /// A distance could not be measured.
    Collision(CollisionError),
    /// The workcell names a capsule that is not there, or the limits do not match the joints.
    Workcell(String),
    /// A quantity of the step is NaN or infinite.
    NonFinite(&'static str),
}

impl fmt::Display for ControlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ControlError::Task(e) => write!(f, "{e}"),
            ControlError::Collision(e) => write!(f, "{e}"),
            ControlError::Workcell(why) => write!(f, "workcell: {why}"),
            ControlError::NonFinite(what) => write!(f, "not finite: {what}"),
        }
    }
}

impl std::error::Error for ControlError {}

impl From<TaskError> for ControlError {
    fn from(e: TaskError) -> Self {
        ControlError::Task(e)
    }
}

impl From<CollisionError> for ControlError {
    fn from(e: CollisionError) -> Self {
        ControlError::Collision(e)
    }
}

/// Where a step's time went (seconds).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepTimes {
    /// The kinematics pass and the tasks.
    pub kinematics: f64,
    /// The distances of every constrained pair with their Jacobians.
    pub distances: f64,
    /// Building and solving the QP.
    pub qp: f64,
}

/// One control step.
#[derive(Clone, Debug, PartialEq)]
pub struct ControlStep {
    /// The commanded joint velocity (zero unless the QP was solved).
    pub velocity: DVector<f64>,
    /// How the QP ended.
    pub status: QpStatus,
    /// `|e|`, the task residual's norm at this configuration.
    pub task_error: f64,
    /// The distance between the surfaces of every constrained pair: the link pairs, then each
    /// obstacle's capsules in order (two entries, one per end, for a capsule against a plane).
    pub distances: Vec<f64>,
    /// The constrained pairs whose VFI is active (its multiplier positive).
    pub active_constraints: Vec<usize>,
    /// The rows the VFIs added to the QP (pairs within the influence distance).
    pub vfi_rows: usize,
    /// Interior-point iterations.
    pub iterations: u32,
    /// Where the time went.
    pub times: StepTimes,
}

impl Default for ControlStep {
    fn default() -> Self {
        ControlStep {
            velocity: DVector::zeros(0),
            status: QpStatus::NumericalError,
            task_error: 0.0,
            distances: Vec::new(),
            active_constraints: Vec::new(),
            vfi_rows: 0,
            iterations: 0,
            times: StepTimes::default(),
        }
    }
}

impl ControlStep {
    /// The smallest link-pair distance and its pair index (among the first `pairs` entries of
    /// [`Self::distances`]), or `None` without pairs.
    pub fn closest(&self, pairs: usize) -> Option<(usize, f64)> {
        self.distances.iter().take(pairs).copied().enumerate().min_by(|a, b| a.1.total_cmp(&b.1))
    }
}

/// A QP set up for one shape of problem (equality rows, VFI rows).
struct Prepared {
    rows: (usize, usize),
    problem: QpProblem,
    solver: QpSolver,
    report: QpReport,
}

/// The controller: an evaluator (two arms, or a richer state's), a workcell, settings and the
/// reusable buffers of a step.
pub struct QpController<E: Evaluator> {
    evaluator: E,
    workcell: Workcell,
    constrained: Vec<(Placed, Placed)>,
    velocity_limits: Vec<f64>,
    position_limits: (Vec<f64>, Vec<f64>),
    /// Gains and bounds.
    pub settings: QpSettings,
    state: E::State,
    frames: BodyFrames<<E::State as CdtsView>::Algebra>,
    task: (DVector<f64>, DMatrix<f64>),
    equality: (DVector<f64>, DMatrix<f64>),
    rows: DMatrix<f64>,
    distances: Vec<f64>,
    selected: Vec<usize>,
    prepared: Vec<Prepared>,
}

impl<E: Evaluator> fmt::Debug for QpController<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("QpController").field("workcell", &self.workcell).field("settings", &self.settings).finish()
    }
}

impl<E> QpController<E>
where
    E: Evaluator,
    <E::State as CdtsView>::Algebra: Measuring,
{
    /// A controller for `evaluator`'s arms (two, with `dofs` joints each) in `workcell`, the
    /// joints' velocity limits `velocity_limits` (rad/s, one per joint of both arms).
    pub fn new(
        evaluator: E,
        dofs: [usize; 2],
        workcell: Workcell,
        velocity_limits: Vec<f64>,
        settings: QpSettings,
    ) -> Result<Self, ControlError> {
        let n = evaluator.dof();
        if dofs[0] + dofs[1] != n || velocity_limits.len() != n {
            return Err(ControlError::Workcell(format!(
                "{} velocity limits and arms of {dofs:?} joints for {n} joints",
                velocity_limits.len()
            )));
        }
        if velocity_limits.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
            return Err(ControlError::Workcell("a velocity limit is not positive and finite".into()));
        }
        let constrained = workcell.constrained()?;
        let m = constrained.len();
        Ok(QpController {
            state: evaluator.new_state(),
            position_limits: (evaluator.lower_limits(), evaluator.upper_limits()),
            frames: BodyFrames::new(&dofs),
            task: (DVector::zeros(0), DMatrix::zeros(0, n)),
            equality: (DVector::zeros(0), DMatrix::zeros(0, n)),
            rows: DMatrix::zeros(m, n),
            distances: vec![0.0; m],
            selected: Vec::with_capacity(m),
            prepared: Vec::new(),
            evaluator,
            workcell,
            constrained,
            velocity_limits,
            settings,
        })
    }

    /// The workcell.
    pub fn workcell(&self) -> &Workcell {
        &self.workcell
    }

    /// The evaluator.
    pub fn evaluator(&self) -> &E {
        &self.evaluator
    }

    /// The evaluated state of the last step.
    pub fn state(&self) -> &E::State {
        &self.state
    }

    /// One step at `q`: the velocity that reduces `tasks` subject to `equalities` (if any), the
    /// VFIs and the joint limits.
    pub fn step(
        &mut self,
        q: &[f64],
        tasks: &TaskStack<E::State>,
        equalities: Option<&TaskStack<E::State>>,
    ) -> Result<ControlStep, ControlError> {
        let mut out = ControlStep::default();
        self.step_into(q, tasks, equalities, &mut out)?;
        Ok(out)
    }

    /// [`Self::step`] into a reused step (nothing is allocated once every shape of QP the run
    /// meets has been set up).
    pub fn step_into(
        &mut self,
        q: &[f64],
        tasks: &TaskStack<E::State>,
        equalities: Option<&TaskStack<E::State>>,
        out: &mut ControlStep,
    ) -> Result<(), ControlError> {
        let start = Instant::now();
        let n = self.evaluator.dof();
        self.evaluator.evaluate(q, &mut self.state)?;
        tasks.evaluate_into(&self.state, &mut self.task.0, &mut self.task.1, n)?;
        match equalities {
            Some(stack) => stack.evaluate_into(&self.state, &mut self.equality.0, &mut self.equality.1, n)?,
            None if !self.equality.0.is_empty() => self.equality = (DVector::zeros(0), DMatrix::zeros(0, n)),
            None => {}
        }
        // The norms, not only the entries: the QP squares them (`JᵀJ`, `|e|`).
        let finite = |v: &DVector<f64>, j: &DMatrix<f64>| v.norm().is_finite() && j.norm().is_finite();
        if !(finite(&self.task.0, &self.task.1) && finite(&self.equality.0, &self.equality.1)) {
            return Err(ControlError::NonFinite("the task residuals or their Jacobians (a weight too large?)"));
        }
        let kinematics = start.elapsed().as_secs_f64();

        let start = Instant::now();
        self.measure()?;
        let distances = start.elapsed().as_secs_f64();

        let start = Instant::now();
        let index = self.solve(q);
        let report = &self.prepared[index].report;
        out.times = StepTimes { kinematics, distances, qp: start.elapsed().as_secs_f64() };
        out.velocity.clone_from(&report.x);
        out.status.clone_from(&report.status);
        out.iterations = report.iterations;
        out.task_error = self.task.0.norm();
        out.distances.clone_from(&self.distances);
        out.vfi_rows = self.prepared[index].problem.inequality_bound.iter().filter(|b| b.is_finite()).count();
        out.active_constraints.clear();
        let multipliers = report.inequality_multipliers.iter();
        out.active_constraints
            .extend(self.selected.iter().zip(multipliers).filter(|(_, m)| **m > 1e-6).map(|(k, _)| *k));
        Ok(())
    }

    /// Every constrained pair's distance and Jacobian row, from the evaluated state.
    fn measure(&mut self) -> Result<(), ControlError> {
        let n = self.evaluator.dof();
        self.frames.update_cdts(self.state.cdts());
        let mut buffer = [0.0; 64];
        let entries = buffer.get_mut(..n).ok_or_else(|| ControlError::Workcell(format!("{n} joints (at most 64)")))?;
        for (k, (x, y)) in self.constrained.iter().enumerate() {
            self.distances[k] = distance(&self.frames, x, y, Some(entries))?.value;
            self.rows.row_mut(k).iter_mut().zip(entries.iter()).for_each(|(r, e)| *r = *e);
        }
        Ok(())
    }

    /// Builds and solves the QP of the pairs within the influence distance; the index of the
    /// prepared problem that holds the report.
    fn solve(&mut self, q: &[f64]) -> usize {
        let n = q.len();
        let (avoid, influence) = (self.settings.collision_avoidance, self.settings.influence_distance);
        let within = move |d: f64| avoid && d < influence;
        self.selected.clear();
        match self.settings.method {
            // Every row, in place: a warm start needs the same problem shape every step.
            QpMethod::OperatorSplitting => self.selected.extend(0..self.distances.len()),
            QpMethod::InteriorPoint => {
                self.selected.extend(self.distances.iter().enumerate().filter_map(|(k, d)| within(*d).then_some(k)))
            }
        }
        let index = self.prepared_for((self.equality.0.len(), self.selected.len()), n);
        let (e, j) = (&self.task.0, &self.task.1);
        let s = &self.settings;
        let p = &mut self.prepared[index];
        let problem = &mut p.problem;
        // H = JᵀJ + 2λ I, f = η Jᵀ e (the gradient of ½|J q̇ + η e|² + λ|q̇|²).
        j.tr_mul_to(j, &mut problem.hessian);
        for i in 0..n {
            problem.hessian[(i, i)] += 2.0 * s.damping;
        }
        j.tr_mul_to(e, &mut problem.gradient);
        problem.gradient *= s.gain;
        problem.equality.copy_from(&self.equality.1);
        problem.equality_bound.copy_from(&self.equality.0);
        problem.equality_bound *= -s.gain;
        for (r, &k) in self.selected.iter().enumerate() {
            for c in 0..n {
                problem.inequality[(r, c)] = -self.rows[(k, c)];
            }
            let d = self.distances[k];
            problem.inequality_bound[r] = if within(d) { s.vfi_gain * (d - s.safe_distance) } else { f64::INFINITY };
        }
        if let Some((lower, upper)) = problem.bounds.as_mut() {
            let limits = (self.position_limits.0.as_slice(), self.position_limits.1.as_slice());
            joint_bounds(q, limits, &self.velocity_limits, s.joint_limit_gain, (lower, upper));
        }
        p.solver.solve_into(problem, &mut p.report);
        index
    }

    /// The index of the QP set up for `shape` (equality rows, VFI rows) by the settings' method,
    /// set up now if the run has not met that shape yet.
    fn prepared_for(&mut self, shape: (usize, usize), n: usize) -> usize {
        let method = self.settings.method;
        if let Some(index) = self.prepared.iter().position(|p| p.rows == shape && p.solver.method() == method) {
            return index;
        }
        let problem = QpProblem::new(n, shape.0, shape.1).with_bounds(DVector::zeros(n), DVector::zeros(n));
        let solver = QpSolver::with_method(method, n, shape.0, shape.1, true);
        let report = solver_report(n, shape.1);
        self.prepared.push(Prepared { rows: shape, problem, solver, report });
        self.prepared.len() - 1
    }
}

fn solver_report(n: usize, inequalities: usize) -> QpReport {
    QpReport {
        status: QpStatus::NumericalError,
        x: DVector::zeros(n),
        inequality_multipliers: DVector::zeros(inequalities),
        iterations: 0,
    }
}

/// `max(-v̄, η (q_min - q)) ≤ q̇ ≤ min(v̄, η (q_max - q))`; beyond a limit, the way back at up to
/// `v̄` (the box stays non-empty).
fn joint_bounds(
    q: &[f64],
    (q_min, q_max): (&[f64], &[f64]),
    v: &[f64],
    gain: f64,
    (lower, upper): (&mut DVector<f64>, &mut DVector<f64>),
) {
    for i in 0..q.len() {
        let (lo, hi) = ((gain * (q_min[i] - q[i])).max(-v[i]), (gain * (q_max[i] - q[i])).min(v[i]));
        lower[i] = lo.min(v[i]);
        upper[i] = hi.max(lower[i]);
    }
}

impl<A: Measuring, B: CdtsBackend> QpController<DualArm<A, B>> {
    /// The controller of two arms with their models' velocity limits.
    pub fn for_dual_arm(arms: DualArm<A, B>, workcell: Workcell, settings: QpSettings) -> Result<Self, ControlError> {
        let dofs = [arms.arm1.dof(), arms.arm2.dof()];
        let limits = arms.arm1.model().joints.iter().chain(&arms.arm2.model().joints).map(|j| j.velocity).collect();
        QpController::new(arms, dofs, workcell, limits, settings)
    }
}
