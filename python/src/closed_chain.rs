//! `cdts.ClosedChain`: two arms welded to one plate, forward dynamics with the weld wrenches
//! (Pinocchio's `constraintDynamics` on two 6-D welds).

use crate::convert::{value_error, vector};
use crate::options::{parse_backend, parse_bases, parse_order, parse_pose_pair};
use cdts_algebra::{Backend, Canonical, Native};
use cdts_api::dynamics::closed_chain::{BaumgarteSpec, PlateSpec};
use cdts_core::dynamics::{ClosedChain as RustClosedChain, ClosedChainState, PlateState};
use cdts_core::robot::{panda, ArmModel, Pose};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::Mutex;

type Algebra = cdts_dq::DualQuaternion<f64>;

/// Two arms of one model on their bases, welded at `grasps` (each hand's frame in the plate's,
/// `(translation, quaternion wxyz)`) to a plate of `plate_mass` (kg) and `plate_size` (a uniform
/// box, m) or `plate_inertia` (3 x 3, kg m², about its centre of mass in its axes); Baumgarte
/// gains `(K_p, K_d)` (default none: the exact constraint).
///
/// ```python
/// cc = cdts.ClosedChain.panda(plate_mass=1.0, plate_size=(0.8, 0.2, 0.02),
///                             grasps=[([-0.3, 0, 0], [1, 0, 0, 0]), ([0.3, 0, 0], [1, 0, 0, 0])])
/// r = cc.forward(q, v, tau)          # plate default: where hand 1 holds it
/// r["ddq"], r["weld_wrench"]         # (14,), (2, 6): [f; n] the plate exerts on each hand
/// ```
#[pyclass(module = "cdts", frozen)]
pub struct ClosedChain {
    chain: AnyClosedChain,
    dof: usize,
}

// One per Python object, never moved: the variants' sizes do not matter.
#[allow(clippy::large_enum_variant)]
enum AnyClosedChain {
    Canonical(RustClosedChain<Algebra, Canonical>, Mutex<ClosedChainState<Algebra, Canonical>>),
    Native(RustClosedChain<Algebra, Native>, Mutex<ClosedChainState<Algebra, Native>>),
}

/// Runs `$body` with `$c` the closed chain and `$s` its locked workspace.
macro_rules! with_chain {
    ($chain:expr, |$c:ident, $s:ident| $body:expr) => {{
        match $chain {
            AnyClosedChain::Canonical($c, state) => {
                let $s = &mut *state.lock().map_err(|_| value_error("a previous evaluation panicked"))?;
                $body
            }
            AnyClosedChain::Native($c, state) => {
                let $s = &mut *state.lock().map_err(|_| value_error("a previous evaluation panicked"))?;
                $body
            }
        }
    }};
}

/// The plate's mass properties from the keyword arguments, checked as `cdts dynamics` checks them.
fn plate_spec(
    mass: f64,
    size: Option<Vec<f64>>,
    inertia: Option<Vec<Vec<f64>>>,
) -> PyResult<cdts_core::dynamics::Plate> {
    let spec = PlateSpec { mass, size, inertia };
    spec.plate().map_err(|e| value_error(e.to_string().replace("invalid request: \"closed_chain\": ", "")))
}

fn vector3(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vector3<f64>> {
    let v = vector(obj, what)?;
    match (v.len(), v.iter().all(|x| x.is_finite())) {
        (3, true) => Ok(Vector3::new(v[0], v[1], v[2])),
        (3, false) => Err(value_error(format!("{what}: not finite"))),
        (n, _) => Err(value_error(format!("{what}: expected 3 values, found {n}"))),
    }
}

/// A plate state from a dict `{translation, quaternion (wxyz), velocity, angular_velocity}`.
fn plate_state(d: &Bound<'_, PyAny>) -> PyResult<PlateState> {
    let get = |key: &str| -> PyResult<Option<Bound<'_, PyAny>>> {
        match d.get_item(key) {
            Ok(v) => Ok(Some(v)),
            Err(e) if e.is_instance_of::<pyo3::exceptions::PyKeyError>(d.py()) => Ok(None),
            Err(_) => {
                Err(value_error("plate: expected a dict with translation, quaternion, velocity, angular_velocity"))
            }
        }
    };
    let required = |key: &str| get(key)?.ok_or_else(|| value_error(format!("plate: missing \"{key}\"")));
    let position = vector3(&required("translation")?, "plate.translation")?;
    let q = vector(&required("quaternion")?, "plate.quaternion")?;
    let norm = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    if q.len() != 4 || !(norm - 1.0).abs().le(&cdts_api::eval::QUATERNION_TOLERANCE) {
        return Err(value_error("plate.quaternion: expected a unit quaternion [w, x, y, z]"));
    }
    let zero_or = |key: &str| get(key)?.map_or(Ok(Vector3::zeros()), |v| vector3(&v, &format!("plate.{key}")));
    if position.amax() > cdts_api::batch::LENGTH_LIMIT {
        return Err(value_error("plate.translation: outside the validity range"));
    }
    Ok(PlateState {
        position,
        rotation: UnitQuaternion::new_normalize(Quaternion::new(q[0], q[1], q[2], q[3])),
        velocity: zero_or("velocity")?,
        angular_velocity: zero_or("angular_velocity")?,
    })
}

fn plate_dict<'py>(py: Python<'py>, p: &PlateState) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let q = p.rotation.quaternion();
    d.set_item("translation", PyArray1::from_slice(py, p.position.as_slice()))?;
    d.set_item("quaternion", PyArray1::from_vec(py, vec![q.w, q.i, q.j, q.k]))?;
    d.set_item("velocity", PyArray1::from_slice(py, p.velocity.as_slice()))?;
    d.set_item("angular_velocity", PyArray1::from_slice(py, p.angular_velocity.as_slice()))?;
    Ok(d)
}

impl ClosedChain {
    #[allow(clippy::too_many_arguments)]
    fn build(
        model: ArmModel,
        bases: Option<&Bound<'_, PyAny>>,
        grasps: &Bound<'_, PyAny>,
        plate_mass: f64,
        plate_size: Option<Vec<f64>>,
        plate_inertia: Option<Vec<Vec<f64>>>,
        baumgarte: (f64, f64),
        backend: &str,
        quaternion_order: &str,
    ) -> PyResult<Self> {
        let order = parse_order(quaternion_order)?;
        let bases = parse_bases(bases, order)?;
        let grasps = parse_pose_pair(grasps, "grasps", order)?;
        let plate = plate_spec(plate_mass, plate_size, plate_inertia)?;
        let gains = BaumgarteSpec { position: baumgarte.0, velocity: baumgarte.1 }
            .gains()
            .map_err(|e| value_error(e.to_string().replace("invalid request: \"closed_chain\": ", "")))?;
        let arms = [(model.clone(), bases[0]), (model, bases[1])];
        fn with<B: cdts_core::kinematics::KinematicsBackend>(
            arms: [(ArmModel, Pose); 2],
            plate: cdts_core::dynamics::Plate,
            grasps: [Pose; 2],
            gains: cdts_core::dynamics::Baumgarte,
        ) -> (RustClosedChain<Algebra, B>, Mutex<ClosedChainState<Algebra, B>>) {
            let mut c = RustClosedChain::<Algebra, B>::new(arms, plate, grasps);
            c.baumgarte = gains;
            let s = Mutex::new(c.state());
            (c, s)
        }
        let chain = match parse_backend(backend)? {
            Backend::Canonical => {
                let (c, s) = with::<Canonical>(arms, plate, grasps, gains);
                AnyClosedChain::Canonical(c, s)
            }
            Backend::Native => {
                let (c, s) = with::<Native>(arms, plate, grasps, gains);
                AnyClosedChain::Native(c, s)
            }
        };
        let dof = with_chain!(&chain, |c, _s| c.dof());
        Ok(ClosedChain { chain, dof })
    }

    fn joints(&self, x: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<f64>> {
        let x = vector(x, what)?;
        match x.len() == self.dof {
            true => Ok(x),
            false => Err(value_error(format!("{what}: expected {} joint values, found {}", self.dof, x.len()))),
        }
    }
}

#[pymethods]
impl ClosedChain {
    /// Two built-in Pandas (default: the workcell's bases) welded to one plate.
    #[staticmethod]
    #[pyo3(signature = (grasps, plate_mass, plate_size = None, plate_inertia = None, bases = None,
                        baumgarte = (0.0, 0.0), ee_frame = "panda_hand_tcp", backend = "native", quaternion_order = "wxyz"),
           text_signature = "(grasps, plate_mass, plate_size=None, plate_inertia=None, bases=None, baumgarte=(0.0, 0.0), ee_frame=\"panda_hand_tcp\", backend=\"native\", quaternion_order=\"wxyz\")")]
    #[allow(clippy::too_many_arguments)]
    fn panda(
        grasps: &Bound<'_, PyAny>,
        plate_mass: f64,
        plate_size: Option<Vec<f64>>,
        plate_inertia: Option<Vec<Vec<f64>>>,
        bases: Option<&Bound<'_, PyAny>>,
        baumgarte: (f64, f64),
        ee_frame: &str,
        backend: &str,
        quaternion_order: &str,
    ) -> PyResult<Self> {
        let model = panda(ee_frame).map_err(|e| value_error(e.to_string()))?;
        ClosedChain::build(
            model,
            bases,
            grasps,
            plate_mass,
            plate_size,
            plate_inertia,
            baumgarte,
            backend,
            quaternion_order,
        )
    }

    /// Two copies of a URDF file's arm (from its root to `ee_frame`) at `bases`, welded to one
    /// plate.
    #[staticmethod]
    #[pyo3(signature = (path, ee_frame, bases, grasps, plate_mass, plate_size = None, plate_inertia = None,
                        baumgarte = (0.0, 0.0), backend = "native", quaternion_order = "wxyz"),
           text_signature = "(path, ee_frame, bases, grasps, plate_mass, plate_size=None, plate_inertia=None, baumgarte=(0.0, 0.0), backend=\"native\", quaternion_order=\"wxyz\")")]
    #[allow(clippy::too_many_arguments)]
    fn from_urdf(
        path: &str,
        ee_frame: &str,
        bases: &Bound<'_, PyAny>,
        grasps: &Bound<'_, PyAny>,
        plate_mass: f64,
        plate_size: Option<Vec<f64>>,
        plate_inertia: Option<Vec<Vec<f64>>>,
        baumgarte: (f64, f64),
        backend: &str,
        quaternion_order: &str,
    ) -> PyResult<Self> {
        let model =
            ArmModel::from_urdf_file(std::path::Path::new(path), ee_frame).map_err(|e| value_error(e.to_string()))?;
        ClosedChain::build(
            model,
            Some(bases),
            grasps,
            plate_mass,
            plate_size,
            plate_inertia,
            baumgarte,
            backend,
            quaternion_order,
        )
    }

    /// Joints of both arms (the length of `q`).
    #[getter]
    fn dof(&self) -> usize {
        self.dof
    }

    /// The plate that hand `arm` (0 or 1) holds at `q = [q1; q2]`, moving with it at `v`: a dict
    /// `translation, quaternion (wxyz), velocity, angular_velocity` (world).
    #[pyo3(signature = (q, v, arm = 0))]
    fn plate_state<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'_, PyAny>,
        v: &Bound<'_, PyAny>,
        arm: usize,
    ) -> PyResult<Bound<'py, PyDict>> {
        if arm > 1 {
            return Err(value_error(format!("arm: expected 0 or 1, found {arm}")));
        }
        let (q, v) = (self.joints(q, "q")?, self.joints(v, "v")?);
        let p = with_chain!(&self.chain, |c, _s| {
            let r = (c.arms()[0].dof() * arm)..(c.arms()[0].dof() * arm + c.arms()[arm].dof());
            c.plate_state(arm, &q[r.clone()], &v[r]).map_err(|e| value_error(e.to_string()))
        })?;
        plate_dict(py, &p)
    }

    /// Forward dynamics of the closed chain at `q`, `v`, `tau` (both arms) and the plate's state
    /// (default: where hand 1 holds it, moving with it): a dict of `ddq` (2n,),
    /// `plate_acceleration` (3,), `plate_angular_acceleration` (3,), `weld_wrench` (2, 6: the
    /// `[f; n]` the plate exerts on each hand at its weld point, world axes) and `weld_error`
    /// (2, 6).
    #[pyo3(signature = (q, v, tau, plate = None))]
    fn forward<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'_, PyAny>,
        v: &Bound<'_, PyAny>,
        tau: &Bound<'_, PyAny>,
        plate: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let (q, v, tau) = (self.joints(q, "q")?, self.joints(v, "v")?, self.joints(tau, "tau")?);
        let plate = plate.filter(|p| !p.is_none()).map(plate_state).transpose()?;
        let d = PyDict::new(py);
        with_chain!(&self.chain, |c, s| {
            let n1 = c.arms()[0].dof();
            let plate = match plate {
                Some(p) => p,
                None => c.plate_state(0, &q[..n1], &v[..n1]).map_err(|e| value_error(format!("plate: {e}")))?,
            };
            c.forward(&q, &v, &tau, &plate, s).map_err(|e| value_error(e.to_string()))?;
            let pairs = |x: &[nalgebra::Vector6<f64>; 2]| -> PyResult<Bound<'py, PyAny>> {
                let flat: Vec<f64> = x.iter().flat_map(|w| w.iter().copied()).collect();
                Ok(PyArray1::from_vec(py, flat).reshape([2, 6])?.into_any())
            };
            d.set_item("ddq", PyArray1::from_slice(py, &s.ddq))?;
            d.set_item("plate_acceleration", PyArray1::from_slice(py, s.plate_acceleration.as_slice()))?;
            d.set_item(
                "plate_angular_acceleration",
                PyArray1::from_slice(py, s.plate_angular_acceleration.as_slice()),
            )?;
            d.set_item("weld_wrench", pairs(&s.weld_wrench)?)?;
            d.set_item("weld_error", pairs(&s.weld_error)?)?;
            Ok::<(), PyErr>(())
        })?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!("cdts.ClosedChain(dof={})", self.dof)
    }
}
