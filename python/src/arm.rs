//! `cdts.DualArm`: two arms in the cooperative dual-task space, in CGA, DQ or PGA.

use crate::chain::frame_of;
use crate::chain::{read_urdf, Chain as PyChain, Source};
use crate::convert::{rows, value_error, vector, with_vector, Evaluation};
use crate::instances::{for_each_instance, for_each_pair, instance_enum, instance_of, Cga, Dq, Pga};
use crate::kernel::{batch, batch_into, single, Field, Kernel, Outputs};
use crate::kernels::{CdtsKernel, CdtsRatesKernel, ConformalKernel, ConformalRatesKernel};
use crate::options::{parse_algebra, parse_backend, parse_bases, parse_convention, parse_order, Algebra};
use crate::pickling::{reduce_with, source_of, source_state, Reduced, SourceState};
use cdts_algebra::{Backend, LogConvention, MotorAlgebra, RigidMotion};
use cdts_conformal::{ConformalDualArm, ConformalState};
use cdts_core::kinematics::{Chain, TwistFrame};
use cdts_core::robot::{ArmModel, ChainCut, LockedJoint, Pose, PANDA_URDF};
use cdts_core::space::{CdtsBackend, CdtsState, DualArm as Arms};
use numpy::{PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};

instance_enum! {
    /// The arms in their algebra and backend.
    pub enum AnyArms { cga: ConformalKernel, motor: CdtsKernel }
}

instance_enum! {
    // One per arm object, never moved: the variants' sizes do not matter.
    #[allow(clippy::large_enum_variant)]
    enum AnyState { cga: ConformalState, motor: CdtsState }
}

/// A kernel with its own workspace.
pub struct WithState<K: Kernel>(K, K::State);

impl<K: Kernel> WithState<K> {
    fn new(kernel: K) -> Self {
        let state = kernel.new_state();
        WithState(kernel, state)
    }
}

type CdtsRates<A, B> = WithState<CdtsRatesKernel<A, B>>;
type ConformalRates<A, B> = WithState<ConformalRatesKernel<A, B>>;

instance_enum! {
    /// The arms over dual numbers with a workspace: the CDTS and its time derivatives.
    #[allow(clippy::large_enum_variant)]
    enum AnyRates { cga: ConformalRates, motor: CdtsRates }
}

/// The time-derivative kernel of `arms`, of the same instance.
fn rates_of(arms: &AnyArms) -> AnyRates {
    match arms {
        AnyArms::CgaCanonical(k) => AnyRates::CgaCanonical(WithState::new(ConformalRatesKernel::new(&k.0))),
        AnyArms::CgaNative(k) => AnyRates::CgaNative(WithState::new(ConformalRatesKernel::new(&k.0))),
        AnyArms::DqCanonical(k) => AnyRates::DqCanonical(WithState::new(CdtsRatesKernel::new(&k.0))),
        AnyArms::DqNative(k) => AnyRates::DqNative(WithState::new(CdtsRatesKernel::new(&k.0))),
        AnyArms::PgaCanonical(k) => AnyRates::PgaCanonical(WithState::new(CdtsRatesKernel::new(&k.0))),
        AnyArms::PgaNative(k) => AnyRates::PgaNative(WithState::new(CdtsRatesKernel::new(&k.0))),
    }
}

fn arms_of<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    models: &[ArmModel; 2],
    bases: &[Pose; 2],
    c: LogConvention,
) -> Arms<A, B> {
    Arms::new(Chain::new(models[0].clone(), &bases[0]), Chain::new(models[1].clone(), &bases[1]), c)
}

/// Two arms of one model, their bases, the exp/log convention of the absolute motor and the
/// backend, in one algebra: `evaluate(q)` gives the CDTS of `q = [q1; q2]` as numpy arrays.
///
/// ```python
/// import cdts, numpy as np
/// arm = cdts.DualArm.panda(algebra="cga")
/// s = arm.evaluate(np.zeros(14))
/// s.Mr.shape, s.Jr.shape, s.pointpair.shape   # (8,), (8, 14), (10,)
/// ```
#[pyclass(module = "cdts", frozen)]
pub struct DualArm {
    pub arms: AnyArms,
    state: Mutex<AnyState>,
    /// Built at the first `evaluate(q, dq)`.
    rates: Mutex<Option<AnyRates>>,
    algebra: Algebra,
    convention: LogConvention,
    backend: Backend,
    /// Both arms' joint names, arm 1's first.
    joint_names: Vec<String>,
    /// The joints held still (shared by the two arms, or above a chain's root).
    locked: Vec<LockedJoint>,
    /// What each arm was built from (for pickling).
    sources: [Source; 2],
}

impl DualArm {
    fn evaluate_rates(&self, q: &Bound<'_, PyAny>, dq: &Bound<'_, PyAny>) -> PyResult<Outputs> {
        let (mut q, dq) = (vector(q, "q")?, vector(dq, "dq")?);
        let n = self.input_len();
        for (name, x) in [("q", &q), ("dq", &dq)] {
            if x.len() != n {
                return Err(value_error(format!("{name}: expected {n} joint values, found {}", x.len())));
            }
        }
        q.extend_from_slice(&dq);
        let mut guard = self.rates.lock().map_err(|_| value_error("a previous evaluation panicked"))?;
        let rates = guard.get_or_insert_with(|| rates_of(&self.arms));
        for_each_instance!(rates, AnyRates, w => single(&w.0, &mut w.1, &q)).map_err(value_error)
    }

    pub fn build(sources: [Source; 2], algebra: Algebra, c: LogConvention, b: Backend) -> Self {
        let models = [sources[0].model.clone(), sources[1].model.clone()];
        let bases = [sources[0].base, sources[1].base];
        let arms = instance_of!(algebra, b, AnyArms, |A, B|
            cga: ConformalKernel(ConformalDualArm(arms_of::<A, B>(&models, &bases, c))),
            motor: CdtsKernel(arms_of::<A, B>(&models, &bases, c)));
        let state = state_of(&arms);
        let joint_names = models.iter().flat_map(|m| m.joints.iter().map(|j| j.name.clone())).collect();
        let (rates, locked) = (Mutex::new(None), vec![]);
        DualArm {
            arms,
            state: Mutex::new(state),
            rates,
            algebra,
            convention: c,
            backend: b,
            joint_names,
            locked,
            sources,
        }
    }

    /// `"cga"`, `"dq"` or `"pga"`.
    pub(crate) fn algebra_name(&self) -> &'static str {
        self.algebra.name()
    }

    pub(crate) fn input_len(&self) -> usize {
        for_each_instance!(&self.arms, AnyArms, k => k.input_len())
    }
}

/// `Jr_twist` and `Ja_twist` (6 x 2n, rows `[v; ω]`, in `frame`) appended to an evaluation's
/// packed fields, from its `Mr`, `Jr`, `Ma`, `Ja` in algebra `A` (the reference frame of `Mr`
/// is arm 2's end effector, of `Ma` the world).
fn with_twists<A: MotorAlgebra<Scalar = f64>>(mut outputs: Outputs, frame: TwistFrame) -> PyResult<Outputs> {
    let field = |name: &str| -> PyResult<(usize, usize, usize)> {
        let mut start = 0;
        for f in &outputs.fields {
            if f.name == name {
                let shape = f.shape();
                return Ok((start, shape[0], shape.get(1).copied().unwrap_or(1)));
            }
            start += f.len();
        }
        Err(value_error(format!("internal: no field {name}")))
    };
    let data = outputs.buffers.first().ok_or_else(|| value_error("internal: no buffer"))?;
    let mut appended = vec![];
    for (motor, jacobian) in [("Mr", "Jr"), ("Ma", "Ja")] {
        let ((m, _, _), (j, rows, cols)) = (field(motor)?, field(jacobian)?);
        let motor = A::from_coefficients(&cdts_algebra::Coefficients::from_column_slice(&data[m..m + 8]));
        let analytic = nalgebra::DMatrix::from_row_slice(rows, cols, &data[j..j + rows * cols]);
        let twist = cdts_core::kinematics::twist_jacobian(&motor, &analytic, frame);
        appended.extend(twist.transpose().iter().copied());
    }
    let n = outputs.fields.iter().find(|f| f.name == "Jr").map_or(0, |f| f.shape()[1]);
    outputs.buffers[0].extend_from_slice(&appended);
    outputs.fields.push(Field::new("Jr_twist", &[6, n]));
    outputs.fields.push(Field::new("Ja_twist", &[6, n]));
    Ok(outputs)
}

/// A state buffer for `arms`, of the same instance.
fn state_of(arms: &AnyArms) -> AnyState {
    match arms {
        AnyArms::CgaCanonical(k) => AnyState::CgaCanonical(k.new_state()),
        AnyArms::CgaNative(k) => AnyState::CgaNative(k.new_state()),
        AnyArms::DqCanonical(k) => AnyState::DqCanonical(k.new_state()),
        AnyArms::DqNative(k) => AnyState::DqNative(k.new_state()),
        AnyArms::PgaCanonical(k) => AnyState::PgaCanonical(k.new_state()),
        AnyArms::PgaNative(k) => AnyState::PgaNative(k.new_state()),
    }
}

/// Two arms as a pickle carries them: both sources, the joints held, and the algebra, the log
/// convention and the backend by name.
type ArmsState = ([SourceState; 2], BTreeMap<String, f64>, [&'static str; 3]);

/// Two copies of the chain of `urdf` to `ee_frame` at `bases`.
fn new_arm(
    (urdf, ee_frame): (Arc<str>, &str),
    bases: Option<&Bound<'_, PyAny>>,
    algebra: &str,
    log: &str,
    backend: &str,
    quaternion_order: &str,
) -> PyResult<DualArm> {
    let algebra = parse_algebra(algebra)?;
    let (c, b) = (parse_convention(log)?, parse_backend(backend)?);
    let [b1, b2] = parse_bases(bases, parse_order(quaternion_order)?)?;
    let one = Source::new(urdf, ee_frame, ChainCut::default(), b1)?;
    let other = Source { base: b2, ..one.clone() };
    Ok(DualArm::build([one, other], algebra, c, b))
}

/// The two chains' sources, with the joints both actuate (a torso: the same URDF text, base and
/// leading joints) held at `locked`'s values (the URDF's zero otherwise) in both: each re-cut
/// below the last shared joint.
fn without_shared_joints(
    a: &Source,
    b: &Source,
    locked: &BTreeMap<String, f64>,
) -> PyResult<(Source, Source, Vec<LockedJoint>)> {
    let names = |s: &Source| s.model.joints.iter().map(|j| j.name.clone()).collect::<Vec<_>>();
    let (na, nb) = (names(a), names(b));
    let shared_names = a.shared_joints(b);
    let shared: Vec<&String> = shared_names.iter().collect();
    if shared.is_empty() {
        if let Some(name) = locked.keys().next() {
            return Err(value_error(format!("locked: joint '{name}' is not shared by the two chains")));
        }
        let held = a.locked.iter().chain(&b.locked).cloned().collect();
        return Ok((a.clone(), b.clone(), held));
    }
    let k = shared.len();
    if k == na.len() || k == nb.len() {
        return Err(value_error(
            "the two chains are one arm (one URDF, one base, every joint of one in the other): place them at different bases",
        ));
    }
    if na[..k].iter().collect::<Vec<_>>() != shared || nb[..k].iter().collect::<Vec<_>>() != shared {
        return Err(value_error(format!(
            "the chains share the joints {shared:?} but not as the leading joints of both (a torso); cut them with root="
        )));
    }
    if let Some(name) = locked.keys().find(|n| !shared.contains(n)) {
        return Err(value_error(format!("locked: joint '{name}' is not one of the shared joints {shared:?}")));
    }
    let tree = cdts_core::robot::urdf_xml::parse(&a.urdf).map_err(|e| value_error(e.to_string()))?;
    let last = tree.joints.iter().find(|j| j.name == *shared[k - 1]).map(|j| j.child.clone());
    let recut = |s: &Source| -> PyResult<Source> {
        let mut cut = ChainCut { root: last.clone(), locked: s.cut.locked.clone() };
        cut.locked.extend(shared.iter().map(|n| ((*n).clone(), locked.get(*n).copied().unwrap_or(0.0))));
        Source::new(s.urdf.clone(), &s.model.ee_frame, cut, s.base)
    };
    let (a, b) = (recut(a)?, recut(b)?);
    let held = a.locked.clone();
    Ok((a, b, held))
}

#[pymethods]
impl DualArm {
    /// Two arms from two `cdts.Chain` objects of the same algebra and backend, each with its
    /// own URDF, end effector and base (a Panda and a UR5, or two chains of one bimanual URDF).
    /// Joints both chains actuate (a torso: one URDF, one base, the same leading joints) are held
    /// at `locked`'s values (the URDF's zero otherwise), since the CDTS stacks `[q1; q2]`; they
    /// are reported by `locked_joints`.
    #[new]
    #[pyo3(signature = (chain1, chain2, log = "decoupled", locked = None))]
    fn new(chain1: &PyChain, chain2: &PyChain, log: &str, locked: Option<BTreeMap<String, f64>>) -> PyResult<Self> {
        if chain1.algebra_of() != chain2.algebra_of() || chain1.backend_of() != chain2.backend_of() {
            return Err(value_error(format!(
                "the chains are in {}/{} and {}/{}: build both in the same algebra and backend",
                chain1.algebra_of().name(),
                chain1.backend_of().name(),
                chain2.algebra_of().name(),
                chain2.backend_of().name()
            )));
        }
        let (a, b, held) = without_shared_joints(&chain1.source, &chain2.source, &locked.unwrap_or_default())?;
        let mut arm = DualArm::build([a, b], chain1.algebra_of(), parse_convention(log)?, chain1.backend_of());
        arm.locked = held;
        Ok(arm)
    }

    /// Pickling: both arms' sources (the URDF's text, not its path), the joints held, the
    /// algebra, the log convention and the backend.
    fn __reduce__<'py>(&self, py: Python<'py>) -> Reduced<'py, ArmsState> {
        let sources = [source_state(&self.sources[0]), source_state(&self.sources[1])];
        let names = [self.algebra.name(), self.convention.name(), self.backend.name()];
        reduce_with(py, "DualArm", "_unpickle", (sources, self.locked_joints(), names))
    }

    /// The arms a pickle carried ([`DualArm::__reduce__`]).
    #[staticmethod]
    fn _unpickle(sources: [SourceState; 2], locked: BTreeMap<String, f64>, names: [String; 3]) -> PyResult<Self> {
        let [a, b] = sources;
        let sources = [source_of(a)?, source_of(b)?];
        let (algebra, convention, backend) =
            (parse_algebra(&names[0])?, parse_convention(&names[1])?, parse_backend(&names[2])?);
        let mut arm = DualArm::build(sources, algebra, convention, backend);
        arm.locked = locked.into_iter().map(|(name, value)| LockedJoint { name, value }).collect();
        Ok(arm)
    }

    /// Both arms' joint names (the order of `q`).
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.joint_names.clone()
    }

    /// The joints held still, by name, with their values (shared by the chains, or above a
    /// chain's root).
    #[getter]
    fn locked_joints(&self) -> BTreeMap<String, f64> {
        self.locked.iter().map(|j| (j.name.clone(), j.value)).collect()
    }

    /// Two built-in Pandas (the default workcell: bases at y = ±0.4 m, facing +x) or at `bases`,
    /// a list of two `(translation (3,), quaternion wxyz (4,))`.
    #[staticmethod]
    #[pyo3(signature = (algebra = "cga", log = "decoupled", backend = "native", ee_frame = "panda_hand_tcp", bases = None, quaternion_order = "wxyz"))]
    fn panda(
        algebra: &str,
        log: &str,
        backend: &str,
        ee_frame: &str,
        bases: Option<&Bound<'_, PyAny>>,
        quaternion_order: &str,
    ) -> PyResult<Self> {
        new_arm((PANDA_URDF.into(), ee_frame), bases, algebra, log, backend, quaternion_order)
    }

    /// Two copies of the arm of a URDF file, from its root to `ee_frame`, at `bases`.
    #[staticmethod]
    #[pyo3(signature = (path, ee_frame, bases, algebra = "cga", log = "decoupled", backend = "native", quaternion_order = "wxyz"))]
    fn from_urdf(
        path: &str,
        ee_frame: &str,
        bases: &Bound<'_, PyAny>,
        algebra: &str,
        log: &str,
        backend: &str,
        quaternion_order: &str,
    ) -> PyResult<Self> {
        new_arm((read_urdf(path)?, ee_frame), Some(bases), algebra, log, backend, quaternion_order)
    }

    /// `"cga"`, `"dq"` or `"pga"`.
    #[getter]
    fn algebra(&self) -> &'static str {
        self.algebra.name()
    }

    /// `"decoupled"` or `"screw"`.
    #[getter]
    fn log(&self) -> &'static str {
        self.convention.name()
    }

    /// `"canonical"` or `"native"`.
    #[getter]
    fn backend(&self) -> &'static str {
        self.backend.name()
    }

    /// Joints of both arms (the length of `q`).
    #[getter]
    fn dof(&self) -> usize {
        self.input_len()
    }

    /// The names of the 8 motor coefficients, in order.
    #[getter]
    fn motor_basis(&self) -> Vec<&'static str> {
        self.algebra.motor_basis().to_vec()
    }

    /// The algebra's generator over DQ Robotics' log (CGA's `B` of `exp(-½B)` is twice it: 0.5;
    /// DQ and PGA: 1): a motor-target weight times this is the same residual in every algebra.
    #[getter]
    fn generator_scale(&self) -> f64 {
        match self.algebra {
            Algebra::Cga => Cga::GENERATOR_CHART.factor[0].abs(),
            Algebra::Dq => Dq::GENERATOR_CHART.factor[0].abs(),
            Algebra::Pga => Pga::GENERATOR_CHART.factor[0].abs(),
        }
    }

    /// The distance between two placed primitives at `q` and its Jacobian row over all joints:
    /// `(value, measure, row)`, `measure` `"squared"` (point-point, point-line, line-line,
    /// point-segment, segment-segment: DQ Robotics' squared distances), `"signed"` (point-plane)
    /// or `"surface"` (spheres and capsules: between their surfaces). `a` and `b` are dicts:
    /// `{"body": "world" | (arm, joint), "point": [x, y, z]}`, or `"line": {"point", "direction"}`,
    /// `"plane": {"normal", "offset"}`, `"segment": [p, q]`, `"sphere": {"center", "radius"}`,
    /// `"capsule": {"a", "b", "radius"}`, coordinates in the body's frame (joint `joint` of arm
    /// `arm`, 0-based, after its motion).
    fn distance<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        a: &Bound<'py, PyAny>,
        b: &Bound<'py, PyAny>,
    ) -> PyResult<(f64, String, Bound<'py, numpy::PyArray1<f64>>)> {
        let (value, measure, row) = crate::qp_control::dual_arm_distance(self, q, a, b)?;
        Ok((value, measure, numpy::PyArray1::from_vec(py, row)))
    }

    /// The CDTS at `q = [q1; q2]`: `M1 M2 Mr Ma` (8,), `J1 J2` (8, n), `Jr Ja` (8, 2n),
    /// `T1 T2 Tr Ta` (4, 4), and for CGA `pointpair` (10,) and `pointpair_jacobian` (10, 2n).
    /// With the joint velocities `dq`, also the Jacobians' time derivatives along them, `J1_dot
    /// J2_dot Jr_dot Ja_dot` (and for CGA `pointpair_jacobian_dot`): the same pass over dual
    /// numbers, exact to rounding. With a `frame` (Pinocchio's names, any case), also
    /// `Jr_twist` and `Ja_twist` (6, 2n): the twist Jacobians of `Mr` (in arm 2's end-effector
    /// frame) and of `Ma` (in the world), rows `[v; ω]`.
    #[pyo3(signature = (q, dq = None, frame = None))]
    fn evaluate(
        &self,
        q: &Bound<'_, PyAny>,
        dq: Option<&Bound<'_, PyAny>>,
        frame: Option<&str>,
    ) -> PyResult<Evaluation> {
        let frame = frame.map(frame_of).transpose()?;
        let outputs = match dq {
            Some(dq) => self.evaluate_rates(q, dq)?,
            None => {
                let mut guard = self.state.lock().map_err(|_| value_error("a previous evaluation panicked"))?;
                with_vector(q, "q", |q| {
                    for_each_pair!(&self.arms, &mut *guard, AnyArms, AnyState, (k, s) => single(k, s, q),
                        else Err("internal: state of another algebra".into()))
                })?
                .map_err(value_error)?
            }
        };
        let outputs = match (frame, self.algebra) {
            (None, _) => outputs,
            (Some(f), Algebra::Cga) => with_twists::<Cga>(outputs, f)?,
            (Some(f), Algebra::Dq) => with_twists::<Dq>(outputs, f)?,
            (Some(f), Algebra::Pga) => with_twists::<Pga>(outputs, f)?,
        };
        Ok(Evaluation::new(outputs, None))
    }

    /// [`evaluate`] of every row of `Q` (N, 2n) on all cores, with the GIL released: the same
    /// names with a leading N axis, bit for bit the single evaluations. With `out`, a result of
    /// an earlier batch of the same arm and size, its arrays are overwritten and it is returned
    /// (a loop of batches then touches no fresh memory).
    #[pyo3(signature = (configurations, out = None))]
    fn evaluate_batch<'py>(
        &self,
        py: Python<'py>,
        configurations: &Bound<'py, PyAny>,
        out: Option<Bound<'py, Evaluation>>,
    ) -> PyResult<Bound<'py, Evaluation>> {
        let (q, count) = rows(configurations, self.input_len(), "Q")?;
        let Some(out) = out else {
            let outputs =
                py.detach(|| for_each_instance!(&self.arms, AnyArms, k => batch(k, &q, count))).map_err(PyErr::from)?;
            return Bound::new(py, Evaluation::new(outputs, Some(count)));
        };
        let fields = for_each_instance!(&self.arms, AnyArms, k => k.fields());
        {
            let result = out.get();
            let (size, existing) = result.layout();
            let same = size == Some(count)
                && existing.len() == fields.len()
                && existing.iter().zip(&fields).all(|(a, b)| a.name == b.name && a.shape() == b.shape());
            if !same {
                return Err(value_error(format!(
                    "out: expected the result of a batch of {count} configurations of this arm"
                )));
            }
            let arrays = result.all(py)?;
            let mut views = Vec::with_capacity(arrays.len());
            for a in &arrays {
                let a = a.cast::<numpy::PyArrayDyn<f64>>()?;
                let writeable: bool = a.getattr("flags")?.getattr("writeable")?.extract()?;
                if !a.is_c_contiguous() || !writeable {
                    return Err(value_error("out: its arrays must be C-contiguous and writeable"));
                }
                views.push(a.clone());
            }
            // SAFETY: the arrays are distinct numpy arrays of this result, of the checked sizes;
            // while the GIL is released only this call writes them (as numpy's own functions do).
            let mut slices: Vec<&mut [f64]> = Vec::with_capacity(views.len());
            for a in &views {
                slices.push(unsafe { a.as_slice_mut() }.map_err(|e| value_error(format!("out: {e}")))?);
            }
            py.detach(|| for_each_instance!(&self.arms, AnyArms, k => batch_into(k, &q, count, &fields, &mut slices)))
                .map_err(value_error)?;
        }
        Ok(out)
    }

    fn __repr__(&self) -> String {
        format!(
            "cdts.DualArm(algebra={:?}, log={:?}, backend={:?}, dof={})",
            self.algebra.name(),
            self.convention.name(),
            self.backend.name(),
            self.input_len()
        )
    }
}
