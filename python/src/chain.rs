//! `cdts.Chain`: one serial chain's forward kinematics and Jacobians, in CGA, DQ or PGA.

use crate::convert::{array, rows, value_error, vector, with_vector};
use crate::instances::{for_each_instance, for_each_pair, instance_enum, instance_of, Dq};
use crate::kernel::{batch, single, Failure, Kernel, Outputs};
use crate::kernels::{ChainKernel, ChainOutput};
use crate::options::{parse_algebra, parse_backend, parse_base, parse_order, Algebra};
use crate::pickling::{reduce_with, source_of, source_state, Reduced, SourceState};
use cdts_algebra::MotorChart;
use cdts_algebra::{Backend, Canonical, MotorAlgebra};
use cdts_core::kinematics::{Chain as RustChain, TwistFrame};
use cdts_core::kinematics::{ChainRateState, ChainRates, ChainState, KinematicsBackend, Rates};
use cdts_core::robot::{ArmModel, ChainCut, LockedJoint, Pose, PANDA_URDF};
use nalgebra::Matrix6xX;
use pyo3::prelude::*;
use std::sync::Arc;
use std::sync::Mutex;

instance_enum! {
    enum AnyChain { cga: RustChain, motor: RustChain }
}

/// An arm from its root (at `base`) to an end-effector frame: `fk(q)` the end-effector motor,
/// `jacobian(q)` its analytic Jacobian, `geometric_jacobian(q, frame)` Pinocchio's frame
/// Jacobian, and their batch forms over the rows of an (N, n) array.
///
/// ```python
/// chain = cdts.Chain.panda(algebra="dq")
/// chain.fk(np.zeros(7)).shape, chain.geometric_jacobian(np.zeros(7)).shape   # (8,), (6, 7)
/// ```
#[pyclass(module = "cdts", frozen)]
pub struct Chain {
    chain: AnyChain,
    algebra: Algebra,
    backend: Backend,
    dof: usize,
    /// Where it comes from: the model, its base, its URDF text and cut (for a `DualArm` of two
    /// chains and for pickling).
    pub source: Source,
    /// The workspace of single calls (batches make one per parallel task).
    state: Mutex<AnyChainState>,
    /// The time derivatives' chain and workspace.
    rates: Mutex<AnyChainRates>,
}

/// A chain's state and its twist buffer.
type Workspace<A, B> = (ChainState<A, B>, Matrix6xX<f64>);

instance_enum! {
    enum AnyChainState { cga: Workspace, motor: Workspace }
}

/// The chain over dual numbers, its state and a twist buffer: the time derivatives.
type RatesWorkspace<A, B> = (ChainRates<A, B>, ChainRateState<A, B>, Matrix6xX<f64>);

instance_enum! {
    enum AnyChainRates { cga: RatesWorkspace, motor: RatesWorkspace }
}

/// `J̇` (analytic, `frame = None`) or the geometric Jacobian's derivative in `frame`, row-major,
/// with its shape.
fn derivative<A: MotorAlgebra<Scalar = f64> + Rates, B: KinematicsBackend>(
    (rates, state, twist): &mut RatesWorkspace<A, B>,
    q: &[f64],
    dq: &[f64],
    frame: Option<TwistFrame>,
) -> Result<(Vec<f64>, [usize; 2]), String> {
    rates.evaluate(q, dq, state).map_err(|e| e.to_string())?;
    let row_major = |m: &nalgebra::DMatrix<f64>| m.transpose().as_slice().to_vec();
    let out = match frame {
        None => (row_major(&state.jacobian_dot), [state.jacobian_dot.nrows(), rates.dof()]),
        Some(frame) => {
            state.twist_jacobian_derivative_into(frame, twist);
            let t = nalgebra::DMatrix::from_column_slice(6, twist.ncols(), twist.as_slice());
            (row_major(&t), [6, rates.dof()])
        }
    };
    match out.0.iter().all(|x| x.is_finite()) {
        true => Ok(out),
        false => {
            Err("the time derivative is not finite: the velocities are beyond what double precision can answer".into())
        }
    }
}

/// An optional base pose (default the world origin).
pub fn parse_optional_base(base: Option<&Bound<'_, PyAny>>, quaternion_order: &str) -> PyResult<Pose> {
    let order = parse_order(quaternion_order)?;
    Ok(base.filter(|b| !b.is_none()).map(|b| parse_base(b, 0, order)).transpose()?.unwrap_or_else(Pose::identity))
}

/// A frame name, Pinocchio's (`"WORLD"`, `"LOCAL_WORLD_ALIGNED"`, `"LOCAL"`) in any case.
pub fn frame_of(name: &str) -> PyResult<TwistFrame> {
    match name.to_ascii_lowercase().as_str() {
        "world" => Ok(TwistFrame::World),
        "local_world_aligned" => Ok(TwistFrame::LocalWorldAligned),
        "local" => Ok(TwistFrame::Local),
        other => Err(value_error(format!(
            "unknown frame {other:?}: expected \"world\", \"local_world_aligned\" or \"local\""
        ))),
    }
}

/// What a chain was built from.
#[derive(Clone, Debug)]
pub struct Source {
    /// The model (the URDF's chain, cut).
    pub model: ArmModel,
    /// The world pose of the URDF's root.
    pub base: Pose,
    /// The URDF text.
    pub urdf: Arc<str>,
    /// Where the chain starts in it, and the joints held above.
    pub cut: ChainCut,
    /// The joints held, with their values.
    pub locked: Vec<LockedJoint>,
}

impl Source {
    /// The chain of `urdf` to `ee_frame`, cut at `root` with `locked` values (see [`ChainCut`]).
    pub fn new(urdf: Arc<str>, ee_frame: &str, cut: ChainCut, base: Pose) -> PyResult<Self> {
        let (model, locked) =
            ArmModel::cut_from_urdf_str(&urdf, ee_frame, &cut).map_err(|e| value_error(e.to_string()))?;
        Ok(Source { model, base, urdf, cut, locked })
    }

    /// The joints of this chain that `other` actuates too, when both are one robot (the same
    /// URDF text at the same base): a torso two arms share. Empty for two robots.
    pub fn shared_joints(&self, other: &Source) -> Vec<String> {
        if self.urdf != other.urdf || self.base != other.base {
            return vec![];
        }
        let theirs = &other.model.joints;
        self.model.joints.iter().filter(|j| theirs.iter().any(|k| k.name == j.name)).map(|j| j.name.clone()).collect()
    }
}

/// The text of a URDF file (the core's reader and its size limit).
pub fn read_urdf(path: &str) -> PyResult<Arc<str>> {
    cdts_core::robot::read_urdf_file(std::path::Path::new(path)).map(Arc::from).map_err(|e| value_error(e.to_string()))
}

/// `root=` and `locked=` as a cut.
fn cut_of(root: Option<String>, locked: Option<std::collections::BTreeMap<String, f64>>) -> ChainCut {
    ChainCut { root, locked: locked.unwrap_or_default().into_iter().collect() }
}

impl Chain {
    /// The algebra (for a `DualArm` of two chains).
    pub fn algebra_of(&self) -> Algebra {
        self.algebra
    }

    /// The backend.
    pub fn backend_of(&self) -> Backend {
        self.backend
    }

    pub fn build(source: Source, algebra: Algebra, backend: Backend) -> Self {
        let (model, base) = (source.model.clone(), &source.base);
        let dof = model.dof();
        let chain = instance_of!(algebra, backend, AnyChain, |A, B|
            cga: RustChain::<A, B>::new(model, base),
            motor: RustChain::<A, B>::new(model, base));
        fn state<A: MotorAlgebra<Scalar = f64>, B: KinematicsBackend>(c: &RustChain<A, B>) -> Workspace<A, B> {
            (c.state(), Matrix6xX::zeros(c.dof()))
        }
        let s = match &chain {
            AnyChain::CgaCanonical(c) => AnyChainState::CgaCanonical(state(c)),
            AnyChain::CgaNative(c) => AnyChainState::CgaNative(state(c)),
            AnyChain::DqCanonical(c) => AnyChainState::DqCanonical(state(c)),
            AnyChain::DqNative(c) => AnyChainState::DqNative(state(c)),
            AnyChain::PgaCanonical(c) => AnyChainState::PgaCanonical(state(c)),
            AnyChain::PgaNative(c) => AnyChainState::PgaNative(state(c)),
        };
        fn rates_of<A: MotorAlgebra<Scalar = f64> + Rates, B: KinematicsBackend>(
            c: &RustChain<A, B>,
        ) -> RatesWorkspace<A, B> {
            let rates = c.rates();
            let state = rates.state();
            (rates, state, Matrix6xX::zeros(c.dof()))
        }
        let rates = match &chain {
            AnyChain::CgaCanonical(c) => AnyChainRates::CgaCanonical(rates_of(c)),
            AnyChain::CgaNative(c) => AnyChainRates::CgaNative(rates_of(c)),
            AnyChain::DqCanonical(c) => AnyChainRates::DqCanonical(rates_of(c)),
            AnyChain::DqNative(c) => AnyChainRates::DqNative(rates_of(c)),
            AnyChain::PgaCanonical(c) => AnyChainRates::PgaCanonical(rates_of(c)),
            AnyChain::PgaNative(c) => AnyChainRates::PgaNative(rates_of(c)),
        };
        Chain { chain, algebra, backend, dof, source, state: Mutex::new(s), rates: Mutex::new(rates) }
    }

    /// [`derivative`] of this chain at `q` moving at `dq`, as a numpy array.
    fn rate<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'_, PyAny>,
        dq: &Bound<'_, PyAny>,
        frame: Option<TwistFrame>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (q, dq) = (vector(q, "q")?, vector(dq, "dq")?);
        let mut guard = self.rates.lock().map_err(|_| value_error("a previous evaluation panicked"))?;
        let (data, shape) =
            for_each_instance!(&mut *guard, AnyChainRates, w => derivative(w, &q, &dq, frame)).map_err(value_error)?;
        array(py, &data, &shape)
    }

    /// `output` of one configuration, into a numpy array made once (the workspace is reused).
    fn single<'py>(&self, py: Python<'py>, q: &Bound<'_, PyAny>, output: ChainOutput) -> PyResult<Bound<'py, PyAny>> {
        fn go<A: MotorAlgebra<Scalar = f64>, B: KinematicsBackend>(
            chain: &RustChain<A, B>,
            state: &mut Workspace<A, B>,
            output: ChainOutput,
            q: &[f64],
            out: &mut [f64],
        ) -> Result<(), String> {
            let kernel = ChainKernel { chain, output };
            if q.len() != kernel.input_len() {
                return Err(format!("expected {} joint values, found {}", kernel.input_len(), q.len()));
            }
            kernel.write(state, q, &mut [out])
        }
        let field = ChainKernel::<Dq, Canonical>::field(output, self.dof);
        let mut buffer = [0.0; 6 * 64];
        let len = field.len();
        if len > buffer.len() {
            // More than 64 joints: the general path.
            let (mut outputs, _) = self.run(py, q, output, false)?;
            return array(py, &outputs.buffers.remove(0), field.shape());
        }
        let out = &mut buffer[..len];
        let mut guard = self.state.lock().map_err(|_| value_error("a previous evaluation panicked"))?;
        with_vector(q, "q", |q| {
            for_each_pair!(&self.chain, &mut *guard, AnyChain, AnyChainState, (c, s) => go(c, s, output, q, out),
                else Err("internal: state of another algebra".into()))
        })?
        .map_err(value_error)?;
        array(py, out, field.shape())
    }

    /// Runs `output` on one configuration, or on a batch with the GIL released.
    /// The outputs and the batch size (1 for one configuration).
    fn run(&self, py: Python<'_>, q: &Bound<'_, PyAny>, output: ChainOutput, many: bool) -> PyResult<(Outputs, usize)> {
        fn go<A: MotorAlgebra<Scalar = f64>, B: KinematicsBackend>(
            chain: &RustChain<A, B>,
            output: ChainOutput,
            q: &[f64],
            count: Option<usize>,
        ) -> Result<Outputs, Failure> {
            let kernel = ChainKernel { chain, output };
            match count {
                None => Ok(single(&kernel, &mut kernel.new_state(), q)?),
                Some(n) => batch(&kernel, q, n),
            }
        }
        let dispatch = |values: &[f64], count: Option<usize>| for_each_instance!(&self.chain, AnyChain, c => go(c, output, values, count));
        let (result, count) = if many {
            let (values, count) = rows(q, self.dof, "Q")?;
            (py.detach(|| dispatch(&values, Some(count))), count)
        } else {
            (dispatch(&vector(q, "q")?, None), 1)
        };
        Ok((result?, count))
    }

    /// The one field of `output`, as a numpy array (with a leading N axis for a batch).
    fn one<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'_, PyAny>,
        output: ChainOutput,
        many: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        if !many {
            return self.single(py, q, output);
        }
        let (mut outputs, count) = self.run(py, q, output, many)?;
        let field = &outputs.fields[0];
        let mut shape = vec![count];
        shape.extend(field.shape());
        crate::convert::owned_array(py, outputs.buffers.remove(0), shape)
    }
}

#[pymethods]
impl Chain {
    /// The built-in Panda from its root at `base` (a 4 x 4 matrix, a `pinocchio.SE3` or
    /// `(translation, quaternion)` in `quaternion_order`; default the world origin) to `ee_frame`.
    #[staticmethod]
    #[pyo3(signature = (ee_frame = "panda_hand_tcp", algebra = "cga", backend = "native", base = None, quaternion_order = "wxyz"))]
    fn panda(
        ee_frame: &str,
        algebra: &str,
        backend: &str,
        base: Option<&Bound<'_, PyAny>>,
        quaternion_order: &str,
    ) -> PyResult<Self> {
        let base = parse_optional_base(base, quaternion_order)?;
        let source = Source::new(PANDA_URDF.into(), ee_frame, ChainCut::default(), base)?;
        Ok(Chain::build(source, parse_algebra(algebra)?, parse_backend(backend)?))
    }

    /// The chain of a URDF file from `root` (default: the URDF's root link) to `ee_frame`, the
    /// URDF's root placed at `base`. The joints above `root` (a bimanual robot's torso) are held
    /// at `locked`'s values (a dict by joint name; the URDF's zero otherwise) and reported by
    /// `locked_joints`; so two chains can be cut from one bimanual URDF.
    #[staticmethod]
    #[pyo3(signature = (path, ee_frame, algebra = "cga", backend = "native", base = None, root = None, locked = None, quaternion_order = "wxyz"))]
    #[allow(clippy::too_many_arguments)]
    fn from_urdf(
        path: &str,
        ee_frame: &str,
        algebra: &str,
        backend: &str,
        base: Option<&Bound<'_, PyAny>>,
        root: Option<String>,
        locked: Option<std::collections::BTreeMap<String, f64>>,
        quaternion_order: &str,
    ) -> PyResult<Self> {
        let base = parse_optional_base(base, quaternion_order)?;
        let source = Source::new(read_urdf(path)?, ee_frame, cut_of(root, locked), base)?;
        Ok(Chain::build(source, parse_algebra(algebra)?, parse_backend(backend)?))
    }

    /// Pickling: the chain's source (the URDF's text, not its path), algebra and backend.
    fn __reduce__<'py>(&self, py: Python<'py>) -> Reduced<'py, (SourceState, &'static str, &'static str)> {
        let args = (source_state(&self.source), self.algebra.name(), self.backend.name());
        reduce_with(py, "Chain", "_unpickle", args)
    }

    /// The chain a pickle carried ([`Chain::__reduce__`]).
    #[staticmethod]
    fn _unpickle(source: SourceState, algebra: &str, backend: &str) -> PyResult<Self> {
        Ok(Chain::build(source_of(source)?, parse_algebra(algebra)?, parse_backend(backend)?))
    }

    /// The names of the actuated joints, root first.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.source.model.joints.iter().map(|j| j.name.clone()).collect()
    }

    /// Lower position limits (numpy, n; `-inf` for a continuous joint).
    #[getter]
    fn lower<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        array(py, &self.source.model.lower_limits(), &[self.dof])
    }

    /// Upper position limits (numpy, n; `inf` for a continuous joint).
    #[getter]
    fn upper<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        array(py, &self.source.model.upper_limits(), &[self.dof])
    }

    /// Velocity limits (numpy, n), as the URDF states them.
    #[getter]
    fn velocity_limit<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let v: Vec<f64> = self.source.model.joints.iter().map(|j| j.velocity).collect();
        array(py, &v, &[self.dof])
    }

    /// Effort limits (numpy, n), as the URDF states them.
    #[getter]
    fn effort_limit<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let v: Vec<f64> = self.source.model.joints.iter().map(|j| j.effort).collect();
        array(py, &v, &[self.dof])
    }

    /// The joints held still above the chain's root, by name, with their values.
    #[getter]
    fn locked_joints(&self) -> std::collections::BTreeMap<String, f64> {
        self.source.locked.iter().map(|j| (j.name.clone(), j.value)).collect()
    }

    /// The end-effector frame (a link of the URDF).
    #[getter]
    fn ee_frame(&self) -> &str {
        &self.source.model.ee_frame
    }

    /// `"canonical"` or `"native"`.
    #[getter]
    fn backend(&self) -> &'static str {
        self.backend.name()
    }

    /// The world pose of the URDF's root (numpy, 4 x 4).
    #[getter]
    fn base<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let p = &self.source.base;
        crate::poses::homogeneous(py, &cdts_dq::DualQuaternion::from_rotation_translation(&p.rotation, &p.translation))
    }

    /// Number of joints.
    #[getter]
    fn dof(&self) -> usize {
        self.dof
    }

    /// `"cga"`, `"dq"` or `"pga"`.
    #[getter]
    fn algebra(&self) -> &'static str {
        self.algebra.name()
    }

    /// The names of the 8 motor coefficients, in order.
    #[getter]
    fn motor_basis(&self) -> Vec<&'static str> {
        self.algebra.motor_basis().to_vec()
    }

    /// The end-effector motor (8,).
    fn fk<'py>(&self, py: Python<'py>, q: &Bound<'_, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.one(py, q, ChainOutput::Motor, false)
    }

    /// The end-effector pose as a homogeneous matrix (4, 4).
    fn fk_matrix<'py>(&self, py: Python<'py>, q: &Bound<'_, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.one(py, q, ChainOutput::Homogeneous, false)
    }

    /// The analytic Jacobian `∂M/∂q` (8, n).
    fn jacobian<'py>(&self, py: Python<'py>, q: &Bound<'_, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.one(py, q, ChainOutput::Jacobian, false)
    }

    /// The geometric Jacobian (6, n), rows `[v; ω]`, in Pinocchio's `frame`: `"world"`,
    /// `"local_world_aligned"` or `"local"`.
    #[pyo3(signature = (q, frame = "local_world_aligned"))]
    fn geometric_jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'_, PyAny>,
        frame: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.one(py, q, ChainOutput::Geometric(frame_of(frame)?), false)
    }

    /// The time derivative of the analytic Jacobian along the joint velocities `dq`,
    /// `J̇ = Σ_k dq_k ∂J/∂q_k` (8, n): the same pass over dual numbers, exact to rounding.
    fn jacobian_derivative<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'_, PyAny>,
        dq: &Bound<'_, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.rate(py, q, dq, None)
    }

    /// The time derivative of the geometric Jacobian in `frame` along `dq` (6, n): Pinocchio's
    /// `getFrameJacobianTimeVariation`.
    #[pyo3(signature = (q, dq, frame = "local_world_aligned"))]
    fn geometric_jacobian_derivative<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'_, PyAny>,
        dq: &Bound<'_, PyAny>,
        frame: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.rate(py, q, dq, Some(frame_of(frame)?))
    }

    /// [`fk`] of every row of `Q` (N, n): (N, 8).
    fn fk_batch<'py>(&self, py: Python<'py>, configurations: &Bound<'_, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.one(py, configurations, ChainOutput::Motor, true)
    }

    /// [`fk_matrix`] of every row: (N, 4, 4).
    fn fk_matrix_batch<'py>(&self, py: Python<'py>, configurations: &Bound<'_, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.one(py, configurations, ChainOutput::Homogeneous, true)
    }

    /// [`jacobian`] of every row: (N, 8, n).
    fn jacobian_batch<'py>(&self, py: Python<'py>, configurations: &Bound<'_, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.one(py, configurations, ChainOutput::Jacobian, true)
    }

    /// [`geometric_jacobian`] of every row: (N, 6, n).
    #[pyo3(signature = (configurations, frame = "local_world_aligned"))]
    fn geometric_jacobian_batch<'py>(
        &self,
        py: Python<'py>,
        configurations: &Bound<'_, PyAny>,
        frame: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.one(py, configurations, ChainOutput::Geometric(frame_of(frame)?), true)
    }

    fn __repr__(&self) -> String {
        format!(
            "cdts.Chain(robot={:?}, ee_frame={:?}, dof={}, algebra={:?}, backend={:?})",
            self.source.model.name,
            self.source.model.ee_frame,
            self.dof,
            self.algebra.name(),
            self.backend.name()
        )
    }
}
