//! Residuals ("tasks") over the cooperative dual-task space: each a value in its own basis and
//! its Jacobian with respect to all 2n joints, computed from an evaluated state (the kinematics
//! run once per configuration, whatever the number of tasks), composable with weights in a
//! [`TaskStack`], usable as objective or constraint by the solvers (which see only vectors and
//! matrices).
//!
//! - [`generic`]: the DQ-CDTS tasks — motor reaching (eq. 15), end-effector distance, point on
//!   plane, written against [`RigidMotion`] alone (any representation has them); Plücker line
//!   alignment and the absolute axis with lines as pure elements of an 8-blade
//!   [`MotorAlgebra`](cdts_algebra::MotorAlgebra).
//! - [`pose`]: the line tasks for any representation (a line as a point and a direction moved by
//!   the pose).
//! - the tasks on conformal primitives (eq. 16-25) are in `cdts-conformal`, over states that carry
//!   the cooperative point pair; they use this module's [`Residual`] and [`TaskStack`].
//! - [`projective`]: tasks in an algebra's own points and planes (PGA's incidence).
//! - [`joint`]: joint-space residuals (stay near `q0`, joint limits).
//! - [`control`]: task stacks as the state costs of iLQR / MPC over the double integrator.
//! - [`problem`]: task stacks as solver problems (`cdts-solvers` sees only vectors and matrices).

pub mod control;
pub mod generic;
pub mod joint;
pub mod pose;
pub mod problem;
pub mod projective;

use crate::kinematics::{AnalyticJacobian, OwnKinematics};
use crate::space::{CdtsBackend, CdtsError, CdtsState, DualArm};
use cdts_algebra::{lit, AlgebraError, RigidMotion};
use nalgebra::{DMatrix, DMatrixViewMut, DVector, Vector3};
use std::fmt;

/// Below this end-effector distance (metres) the point pair is degenerate: `P_cdts → 0` and its
/// Jacobian loses rank (paper Section III-B). Tasks built on it refuse such a state.
pub const COINCIDENCE_DISTANCE: f64 = 1e-6;

/// The end effectors (nearly) coincide: the cooperative point pair vanishes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoincidentEndEffectors {
    /// Their distance (metres).
    pub distance: f64,
}

impl fmt::Display for CoincidentEndEffectors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the end effectors coincide (distance {:.3e} m < {COINCIDENCE_DISTANCE:e} m): the cooperative point pair vanishes",
            self.distance
        )
    }
}

impl std::error::Error for CoincidentEndEffectors {}

/// Why a residual could not be evaluated.
#[derive(Clone, Debug, PartialEq)]
pub enum TaskError {
    /// The end effectors coincide: the cooperative point pair vanishes.
    Coincident(CoincidentEndEffectors),
    /// A logarithm was refused (a full turn between target and motor).
    Algebra(AlgebraError),
    /// A task's data does not fit the arms (e.g. a joint target of the wrong length).
    Dimension {
        /// The task.
        task: String,
        /// Expected length.
        expected: usize,
        /// Found length.
        found: usize,
    },
    /// The kinematics refused the configuration.
    Kinematics(CdtsError),
    /// A value or Jacobian buffer handed to [`Residual::evaluate`] has the wrong size.
    Buffer {
        /// The task.
        task: String,
        /// `"value"`, `"jacobian rows"` or `"jacobian columns"`.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Found length.
        found: usize,
    },
    /// A task's geometric data is degenerate (a zero direction or axis).
    Degenerate {
        /// The task or constructor.
        task: String,
        /// What is degenerate.
        what: &'static str,
    },
}

impl fmt::Display for TaskError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TaskError::Coincident(e) => write!(f, "{e}"),
            TaskError::Algebra(e) => write!(f, "{e}"),
            TaskError::Dimension { task, expected, found } => {
                write!(f, "task {task}: expected {expected} values, found {found}")
            }
            TaskError::Kinematics(e) => write!(f, "{e}"),
            TaskError::Buffer { task, what, expected, found } => {
                write!(f, "task {task}: {what}: expected {expected}, found {found}")
            }
            TaskError::Degenerate { task, what } => write!(f, "{task}: {what}"),
        }
    }
}

impl std::error::Error for TaskError {}

/// The message, so that `?` works in programs whose errors are messages.
impl From<TaskError> for String {
    fn from(e: TaskError) -> String {
        e.to_string()
    }
}

impl From<CoincidentEndEffectors> for TaskError {
    fn from(e: CoincidentEndEffectors) -> Self {
        TaskError::Coincident(e)
    }
}

impl From<AlgebraError> for TaskError {
    fn from(e: AlgebraError) -> Self {
        TaskError::Algebra(e)
    }
}

impl From<CdtsError> for TaskError {
    fn from(e: CdtsError) -> Self {
        TaskError::Kinematics(e)
    }
}

/// A block of Jacobian rows (dim x 2n) a residual writes into.
pub type JacobianBlock<'a, T = f64> = DMatrixViewMut<'a, T>;

/// The scalar of a state's algebra: what its residuals and Jacobians are made of (`f64` for the
/// solvers; the instrumented or double-double scalar for `cdts compare`).
pub type ScalarOf<S> = <<S as CdtsView>::Algebra as RigidMotion>::Scalar;

/// The Jacobian block a residual over states `S` writes: rows of `∂E/∂q` in the state's scalar.
pub type Rows<'a, S> = JacobianBlock<'a, ScalarOf<S>>;

/// Which motor of the CDTS a task acts on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MotorSource {
    /// Arm 1's end effector `M1` (its Jacobian fills the first n1 columns).
    Arm1,
    /// Arm 2's end effector `M2` (its Jacobian fills the last n2 columns).
    Arm2,
    /// The relative motor `Mr = M̃2 M1`.
    Relative,
    /// The absolute motor `Ma = M2 Mr^½`.
    Absolute,
}

impl MotorSource {
    /// Short name (`"M1"`, `"M2"`, `"Mr"`, `"Ma"`).
    pub fn name(self) -> &'static str {
        match self {
            MotorSource::Arm1 => "M1",
            MotorSource::Arm2 => "M2",
            MotorSource::Relative => "Mr",
            MotorSource::Absolute => "Ma",
        }
    }

    /// The motor, its analytic Jacobian and the first configuration column the Jacobian's
    /// columns belong to.
    pub fn of<A: OwnKinematics, B: CdtsBackend>(
        self,
        s: &CdtsState<A, B>,
    ) -> (&A, &AnalyticJacobian<A::Scalar>, usize) {
        match self {
            MotorSource::Arm1 => (&s.arm1.ee, &s.arm1.jacobian, 0),
            MotorSource::Arm2 => (&s.arm2.ee, &s.arm2.jacobian, s.arm1.jacobian.ncols()),
            MotorSource::Relative => (&s.relative, &s.relative_jacobian, 0),
            MotorSource::Absolute => (&s.absolute, &s.absolute_jacobian, 0),
        }
    }
}

/// Column `k` of an analytic Jacobian as a rate `Ṁ` in the representation's own coefficients.
#[inline]
pub fn rate<A: RigidMotion>(j: &AnalyticJacobian<A::Scalar>, k: usize) -> A {
    crate::kinematics::column_rate(j, k)
}

/// What every task can read: the CDTS quantities of one configuration.
pub trait CdtsView {
    /// The representation of rigid motions.
    type Algebra: OwnKinematics;
    /// The backend that computed the state (tasks take their logarithms from the same one).
    type Backend: CdtsBackend;
    /// The CDTS state.
    fn cdts(&self) -> &CdtsState<Self::Algebra, Self::Backend>;
}

impl<A: OwnKinematics, B: CdtsBackend> CdtsView for CdtsState<A, B> {
    type Algebra = A;
    type Backend = B;
    fn cdts(&self) -> &CdtsState<A, B> {
        self
    }
}

/// `v / |v|`, refusing a zero, subnormal or non-finite direction (it has no unit direction; a
/// silent NaN or a substituted axis would be worse).
pub fn unit_direction(v: &Vector3<f64>, task: &str) -> Result<Vector3<f64>, TaskError> {
    let n = v.norm();
    if n.is_finite() && n >= f64::MIN_POSITIVE && v.iter().all(|x| x.is_finite()) {
        Ok(v / n)
    } else {
        Err(TaskError::Degenerate { task: task.to_string(), what: "zero or non-finite direction" })
    }
}

/// A residual `E(q)` with its Jacobian `∂E/∂q` (dim x 2n).
pub trait Residual<S: CdtsView> {
    /// A name for reports.
    fn name(&self) -> String;
    /// Number of components.
    fn dim(&self) -> usize;
    /// Names of the components (blades or coordinates), in order.
    fn basis(&self) -> Vec<String>;
    /// Writes the value (length [`Residual::dim`]) and the Jacobian (dim x the configuration's
    /// length; every entry, zeros included) into buffers of those sizes: what a task
    /// implements. Callers use [`Residual::evaluate`], which checks the sizes first.
    fn write(
        &self,
        state: &S,
        value: &mut [ScalarOf<S>],
        jacobian: JacobianBlock<'_, ScalarOf<S>>,
    ) -> Result<(), TaskError>;

    /// [`Residual::write`] after checking the buffers: a value of length [`Residual::dim`], a
    /// Jacobian of `dim` rows and one column per joint of the state's configuration; otherwise
    /// [`TaskError::Buffer`].
    fn evaluate(
        &self,
        state: &S,
        value: &mut [ScalarOf<S>],
        jacobian: JacobianBlock<'_, ScalarOf<S>>,
    ) -> Result<(), TaskError> {
        let (dim, dof) = (self.dim(), state.cdts().configuration.len());
        for (what, expected, found) in [
            ("value", dim, value.len()),
            ("jacobian rows", dim, jacobian.nrows()),
            ("jacobian columns", dof, jacobian.ncols()),
        ] {
            if expected != found {
                return Err(TaskError::Buffer { task: self.name(), what, expected, found });
            }
        }
        self.write(state, value, jacobian)
    }
}

/// Evaluates states from configurations: what a solver needs besides the residuals.
pub trait Evaluator {
    /// The state tasks read.
    type State: CdtsView;
    /// Number of joints (both arms).
    fn dof(&self) -> usize;
    /// A reusable state buffer.
    fn new_state(&self) -> Self::State;
    /// One kinematics pass per arm, and what derives from it.
    fn evaluate(&self, q: &[ScalarOf<Self::State>], state: &mut Self::State) -> Result<(), TaskError>;
    /// Lower joint limits, both arms.
    fn lower_limits(&self) -> Vec<f64>;
    /// Upper joint limits, both arms.
    fn upper_limits(&self) -> Vec<f64>;
    /// The two arms' base poses in the world (where a picture draws them).
    fn base_poses(&self) -> [crate::robot::Pose; 2];
}

/// An [`Evaluator`] whose states are made of `f64`: what the solvers, the optimal control and the
/// experiments take (the generic [`Evaluator`] also runs on the counted and double-double scalars).
pub trait F64Evaluator: Evaluator<State: CdtsView<Algebra: RigidMotion<Scalar = f64>>> {}

impl<E: Evaluator<State: CdtsView<Algebra: RigidMotion<Scalar = f64>>>> F64Evaluator for E {}

fn limits<A: OwnKinematics, B: CdtsBackend>(arms: &DualArm<A, B>, upper: bool) -> Vec<f64> {
    let pick = |m: &crate::robot::ArmModel| if upper { m.upper_limits() } else { m.lower_limits() };
    pick(arms.arm1.model()).into_iter().chain(pick(arms.arm2.model())).collect()
}

impl<A: OwnKinematics, B: CdtsBackend> Evaluator for DualArm<A, B> {
    type State = CdtsState<A, B>;
    fn dof(&self) -> usize {
        DualArm::dof(self)
    }
    fn new_state(&self) -> CdtsState<A, B> {
        self.state()
    }
    fn evaluate(&self, q: &[A::Scalar], state: &mut CdtsState<A, B>) -> Result<(), TaskError> {
        DualArm::evaluate(self, q, state).map_err(TaskError::Kinematics)
    }
    fn lower_limits(&self) -> Vec<f64> {
        limits(self, false)
    }
    fn upper_limits(&self) -> Vec<f64> {
        limits(self, true)
    }
    fn base_poses(&self) -> [crate::robot::Pose; 2] {
        [*self.arm1.base_pose(), *self.arm2.base_pose()]
    }
}

/// A boxed residual over states `S`.
pub type BoxedResidual<S> = Box<dyn Residual<S> + Send + Sync>;

/// Weighted residuals stacked into one vector `[w1 E1; w2 E2; ...]` with one Jacobian; itself a
/// [`Residual`], so stacks compose.
pub struct TaskStack<S: CdtsView> {
    tasks: Vec<(BoxedResidual<S>, f64)>,
}

impl<S: CdtsView> Default for TaskStack<S> {
    fn default() -> Self {
        TaskStack { tasks: Vec::new() }
    }
}

impl<S: CdtsView> TaskStack<S> {
    /// An empty stack.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a task with a weight (builder style).
    pub fn with(mut self, task: impl Residual<S> + Send + Sync + 'static, weight: f64) -> Self {
        self.tasks.push((Box::new(task), weight));
        self
    }

    /// Adds a task with a weight.
    pub fn push(&mut self, task: BoxedResidual<S>, weight: f64) {
        self.tasks.push((task, weight));
    }

    /// Number of tasks.
    pub fn len(&self) -> usize {
        self.tasks.len()
    }

    /// No tasks.
    pub fn is_empty(&self) -> bool {
        self.tasks.is_empty()
    }

    /// The tasks and weights.
    pub fn tasks(&self) -> impl Iterator<Item = (&BoxedResidual<S>, f64)> {
        self.tasks.iter().map(|(t, w)| (t, *w))
    }

    /// Row ranges of each task in the stacked vector.
    pub fn blocks(&self) -> Vec<std::ops::Range<usize>> {
        let mut start = 0;
        self.tasks
            .iter()
            .map(|(t, _)| {
                let r = start..start + t.dim();
                start = r.end;
                r
            })
            .collect()
    }

    /// Evaluates into owned buffers (resized if their shapes differ).
    pub fn evaluate_into(
        &self,
        state: &S,
        value: &mut DVector<ScalarOf<S>>,
        jacobian: &mut DMatrix<ScalarOf<S>>,
        dof: usize,
    ) -> Result<(), TaskError> {
        let m = Residual::<S>::dim(self);
        if value.len() != m {
            *value = DVector::zeros(m);
        }
        if jacobian.shape() != (m, dof) {
            *jacobian = DMatrix::zeros(m, dof);
        }
        self.evaluate(state, value.as_mut_slice(), jacobian.rows_mut(0, m))
    }
}

impl<S: CdtsView> Residual<S> for TaskStack<S> {
    fn name(&self) -> String {
        let names: Vec<String> = self.tasks.iter().map(|(t, w)| format!("{w}·{}", t.name())).collect();
        names.join(" + ")
    }
    fn dim(&self) -> usize {
        self.tasks.iter().map(|(t, _)| t.dim()).sum()
    }
    fn basis(&self) -> Vec<String> {
        self.tasks.iter().flat_map(|(t, _)| t.basis().into_iter().map(move |b| format!("{}:{b}", t.name()))).collect()
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let mut start = 0;
        for (task, weight) in &self.tasks {
            let d = task.dim();
            let (v, mut j) = (&mut value[start..start + d], jacobian.rows_mut(start, d));
            task.evaluate(state, v, j.rows_mut(0, d))?;
            if *weight != 1.0 {
                let weight = lit::<ScalarOf<S>>(*weight);
                v.iter_mut().for_each(|x| *x *= weight);
                j *= weight;
            }
            start += d;
        }
        Ok(())
    }
}
