//! `cdts.Dynamics`: rigid-body dynamics of one arm (RNEA, CRBA, gravity, ABA), named as
//! Pinocchio's `rnea`, `crba`, `computeGeneralizedGravity` and `aba`.

use crate::chain::{read_urdf, Source};
use crate::convert::{value_error, vector};
use crate::kernels::copy_rows;
use crate::options::{parse_backend, parse_base, parse_order};
use crate::pickling::{reduce_with, source_of, source_state, Reduced, SourceState};
use cdts_algebra::{Backend, Canonical, Native};
use cdts_core::dynamics::{Dynamics as RustDynamics, DynamicsState};
use cdts_core::robot::{ChainCut, Pose, PANDA_URDF};
use nalgebra::DMatrix;
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use std::sync::Mutex;

type Algebra = cdts_dq::DualQuaternion<f64>;

/// An arm's rigid-body dynamics (gravity along -z, 9.81 m/s²).
///
/// ```python
/// dyn = cdts.Dynamics.panda()
/// tau = dyn.rnea(q, v, a); M = dyn.mass_matrix(q); g = dyn.gravity(q); ddq = dyn.aba(q, v, tau)
/// ```
#[pyclass(module = "cdts", frozen)]
pub struct Dynamics {
    dynamics: AnyDynamics,
    dof: usize,
    /// What it was built from (for pickling): the chain's source and the backend.
    source: Source,
}

/// The dynamics and its workspace, by the backend of the kinematics pass under it.
enum AnyDynamics {
    Canonical(RustDynamics<Algebra, Canonical>, Mutex<DynamicsState<Algebra, Canonical>>),
    Native(RustDynamics<Algebra, Native>, Mutex<DynamicsState<Algebra, Native>>),
}

/// Runs `$body` (a `Result<_, String>`) with `$d` the dynamics and `$s` its locked workspace.
macro_rules! with_state {
    ($dynamics:expr, |$d:ident, $s:ident| $body:expr) => {{
        match $dynamics {
            AnyDynamics::Canonical($d, state) => {
                let $s = &mut *state.lock().map_err(|_| value_error("a previous evaluation panicked"))?;
                $body.map_err(value_error)
            }
            AnyDynamics::Native($d, state) => {
                let $s = &mut *state.lock().map_err(|_| value_error("a previous evaluation panicked"))?;
                $body.map_err(value_error)
            }
        }
    }};
}

impl Dynamics {
    fn build(source: Source, backend: &str) -> PyResult<Self> {
        let (model, base) = (source.model.clone(), &source.base);
        let dof = model.dof();
        let dynamics = match parse_backend(backend)? {
            Backend::Canonical => {
                let d = RustDynamics::<Algebra, Canonical>::new(model, base);
                let s = Mutex::new(d.state());
                AnyDynamics::Canonical(d, s)
            }
            Backend::Native => {
                let d = RustDynamics::<Algebra, Native>::new(model, base);
                let s = Mutex::new(d.state());
                AnyDynamics::Native(d, s)
            }
        };
        Ok(Dynamics { dynamics, dof, source })
    }

    fn backend_name(&self) -> &'static str {
        match self.dynamics {
            AnyDynamics::Canonical(..) => "canonical",
            AnyDynamics::Native(..) => "native",
        }
    }
}

#[pymethods]
impl Dynamics {
    fn __repr__(&self) -> String {
        format!("cdts.Dynamics(dof={}, backend={:?})", self.dof, self.backend_name())
    }

    /// Pickling: the arm's source (the URDF's text, not its path) and the backend.
    fn __reduce__<'py>(&self, py: Python<'py>) -> Reduced<'py, (SourceState, &'static str)> {
        reduce_with(py, "Dynamics", "_unpickle", (source_state(&self.source), self.backend_name()))
    }

    /// The dynamics a pickle carried ([`Dynamics::__reduce__`]).
    #[staticmethod]
    fn _unpickle(source: SourceState, backend: &str) -> PyResult<Self> {
        Dynamics::build(source_of(source)?, backend)
    }

    /// The built-in Panda (its root at `base`, default the world origin).
    #[staticmethod]
    #[pyo3(signature = (ee_frame = "panda_hand_tcp", backend = "native", base = None, quaternion_order = "wxyz"))]
    fn panda(ee_frame: &str, backend: &str, base: Option<&Bound<'_, PyAny>>, quaternion_order: &str) -> PyResult<Self> {
        let order = parse_order(quaternion_order)?;
        let base = base.map(|b| parse_base(b, 0, order)).transpose()?.unwrap_or_else(Pose::identity);
        Dynamics::build(Source::new(PANDA_URDF.into(), ee_frame, ChainCut::default(), base)?, backend)
    }

    /// The arm of a URDF file from its root to `ee_frame`, with the file's inertias.
    #[staticmethod]
    #[pyo3(signature = (path, ee_frame, backend = "native", base = None, quaternion_order = "wxyz"))]
    fn from_urdf(
        path: &str,
        ee_frame: &str,
        backend: &str,
        base: Option<&Bound<'_, PyAny>>,
        quaternion_order: &str,
    ) -> PyResult<Self> {
        let order = parse_order(quaternion_order)?;
        let base = base.map(|b| parse_base(b, 0, order)).transpose()?.unwrap_or_else(Pose::identity);
        Dynamics::build(Source::new(read_urdf(path)?, ee_frame, ChainCut::default(), base)?, backend)
    }

    /// Number of joints.
    #[getter]
    fn dof(&self) -> usize {
        self.dof
    }

    /// Inverse dynamics: the torques `τ = M(q) a + C(q, v) v + g(q)` (n,).
    fn rnea<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'_, PyAny>,
        v: &Bound<'_, PyAny>,
        a: &Bound<'_, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (q, v, a) = (vector(q, "q")?, vector(v, "v")?, vector(a, "a")?);
        let mut out = vec![0.0; self.dof];
        with_state!(&self.dynamics, |d, s| d.rnea(&q, &v, &a, s, &mut out).map_err(|e| e.to_string()))?;
        Ok(PyArray1::from_vec(py, out))
    }

    /// The joint-space mass matrix `M(q)` (n, n), by the composite rigid-body algorithm.
    fn mass_matrix<'py>(&self, py: Python<'py>, q: &Bound<'_, PyAny>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let q = vector(q, "q")?;
        let n = self.dof;
        let mut m = DMatrix::zeros(n, n);
        with_state!(&self.dynamics, |d, s| d.mass_matrix(&q, s, &mut m).map_err(|e| e.to_string()))?;
        let mut out = vec![0.0; n * n];
        copy_rows(&m, &mut out);
        PyArray1::from_vec(py, out).reshape([n, n])
    }

    /// The gravity torques `g(q)` (n,).
    fn gravity<'py>(&self, py: Python<'py>, q: &Bound<'_, PyAny>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let q = vector(q, "q")?;
        let mut out = vec![0.0; self.dof];
        with_state!(&self.dynamics, |d, s| d.gravity_torque(&q, s, &mut out).map_err(|e| e.to_string()))?;
        Ok(PyArray1::from_vec(py, out))
    }

    /// Forward dynamics: the accelerations under the torques `tau` (n,), by the articulated-body
    /// algorithm.
    fn aba<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'_, PyAny>,
        v: &Bound<'_, PyAny>,
        tau: &Bound<'_, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (q, v, tau) = (vector(q, "q")?, vector(v, "v")?, vector(tau, "tau")?);
        let mut out = vec![0.0; self.dof];
        with_state!(&self.dynamics, |d, s| d.forward(&q, &v, &tau, s, &mut out).map_err(|e| e.to_string()))?;
        Ok(PyArray1::from_vec(py, out))
    }
}
