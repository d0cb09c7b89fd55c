//! What every motor class offers Python, written once over [`MotorAlgebra`] and stamped into a
//! class per algebra by [`motor_class!`]: coefficients, compose, reverse, exp and log in both
//! conventions with their Jacobians, poses, and the isomorphism to the other algebras.

use crate::convert::value_error;
use crate::options::parse_convention;
use crate::poses::QuaternionOrder;
use cdts_algebra::{Generator, Isomorphism, MotorAlgebra, MotorChart};
use pyo3::prelude::*;

/// A motor from 8 coefficients in the algebra's order (the identity for `None`).
pub fn from_coefficients<A: MotorAlgebra<Scalar = f64> + MotorChart>(
    coefficients: Option<&Bound<'_, PyAny>>,
) -> PyResult<A> {
    let Some(c) = coefficients.filter(|c| !c.is_none()) else {
        return Ok(A::identity());
    };
    let c = super::finite::<8>(c, "coefficients", A::BASIS)?;
    Ok(A::from_coefficients(&cdts_algebra::Coefficients::from(c)))
}

/// A generator of 6 finite numbers in the algebra's generator order.
pub fn generator<A: MotorAlgebra<Scalar = f64>>(obj: &Bound<'_, PyAny>) -> PyResult<Generator<f64>> {
    Ok(Generator::from(super::finite::<6>(obj, "generator", &A::GENERATOR_BASIS)?))
}

/// `exp(g)` and, when asked, its 8 x 6 Jacobian.
pub fn exp<A: MotorAlgebra<Scalar = f64>>(
    g: &Bound<'_, PyAny>,
    log: &str,
) -> PyResult<(A, cdts_algebra::ExpJacobian<f64>)> {
    let (m, j) = A::exp_with_jacobian(&generator::<A>(g)?, parse_convention(log)?);
    let finite = m.coefficients().as_slice().iter().chain(j.iter()).all(|x| x.is_finite());
    match finite {
        true => Ok((m, j)),
        false => Err(value_error("exp: the generator is too large for double precision (the motor is not finite)")),
    }
}

/// `log m` and its 6 x 8 Jacobian; `ValueError` for a motor off the unit manifold or a full turn.
pub fn log<A: MotorAlgebra<Scalar = f64>>(
    m: &A,
    log: &str,
) -> PyResult<(Generator<f64>, cdts_algebra::LogJacobian<f64>)> {
    m.log_with_jacobian(parse_convention(log)?).map_err(|e| value_error(e.to_string()))
}

/// The motor of a pose (4 x 4, `pinocchio.SE3`, or `(translation, quaternion)`).
pub fn from_pose<A: MotorChart + cdts_algebra::RigidMotion<Scalar = f64>>(
    pose: &Bound<'_, PyAny>,
    quaternion_order: &str,
) -> PyResult<A> {
    let p = crate::poses::pose(pose, "pose", QuaternionOrder::parse(quaternion_order)?)?;
    Ok(A::from_rotation_translation(&p.rotation, &p.translation))
}

/// The same motion in algebra `B` (the isomorphism through the canonical chart).
pub fn mapped<A: MotorAlgebra<Scalar = f64>, B: MotorAlgebra<Scalar = f64>>(m: &A) -> B {
    Isomorphism::<A, B>::map(m)
}

/// Refuses a motor off the unit manifold for an operation defined on poses.
pub fn require_unit<A: MotorAlgebra<Scalar = f64>>(m: &A, operation: &'static str) -> PyResult<()> {
    m.check_loggable(operation).map_err(|e| value_error(e.to_string()))
}

/// A Python motor class over `$rust` (module `$module`, name `$name`): the methods every motor
/// has, then `$extra` (the algebra's own).
macro_rules! motor_class {
    ($(#[$doc:meta])* $class:ident, $rust:ty, $module:literal, $name:literal, { $($extra:tt)* }) => {
        $(#[$doc])*
        #[pyclass(module = $module, name = $name, frozen)]
        #[derive(Clone, Copy, Debug)]
        pub struct $class(pub $rust);

        #[pymethods]
        impl $class {
            /// From 8 coefficients in `basis()`'s order; the identity without.
            #[new]
            #[pyo3(signature = (coefficients = None))]
            fn new(coefficients: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
                Ok($class($crate::algebras::motor::from_coefficients(coefficients)?))
            }

            /// The coefficients (numpy, 8) in `basis()`'s order.
            #[getter]
            fn coefficients<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                let c: [f64; 8] = cdts_algebra::RigidMotion::coefficients(&self.0).into();
                $crate::convert::array(py, &c, &[8])
            }

            /// The blades of the 8 coefficients.
            #[staticmethod]
            fn basis() -> Vec<&'static str> {
                <$rust as cdts_algebra::RigidMotion>::BASIS.to_vec()
            }

            /// The blades of a generator's 6 coordinates (the order of `log` and `exp`).
            #[staticmethod]
            fn generator_basis() -> Vec<&'static str> {
                <$rust as cdts_algebra::RigidMotion>::GENERATOR_BASIS.to_vec()
            }

            /// `exp(g)` of a generator (6,), under `log="decoupled"` or `"screw"`.
            #[staticmethod]
            #[pyo3(signature = (generator, log = "decoupled"))]
            fn exp(generator: &Bound<'_, PyAny>, log: &str) -> PyResult<Self> {
                Ok($class($crate::algebras::motor::exp::<$rust>(generator, log)?.0))
            }

            /// `(exp(g), ∂ coefficients / ∂ g)` (the Jacobian numpy, 8 x 6).
            #[staticmethod]
            #[pyo3(signature = (generator, log = "decoupled"))]
            fn exp_with_jacobian<'py>(
                py: Python<'py>,
                generator: &Bound<'_, PyAny>,
                log: &str,
            ) -> PyResult<(Self, Bound<'py, PyAny>)> {
                let (m, j) = $crate::algebras::motor::exp::<$rust>(generator, log)?;
                Ok(($class(m), $crate::algebras::matrix(py, &j)?))
            }

            /// The generator (numpy, 6) of a unit motor, under `log="decoupled"` or `"screw"`.
            #[pyo3(signature = (log = "decoupled"))]
            fn log<'py>(&self, py: Python<'py>, log: &str) -> PyResult<Bound<'py, PyAny>> {
                let (g, _) = $crate::algebras::motor::log(&self.0, log)?;
                $crate::convert::array(py, g.as_slice(), &[6])
            }

            /// `(log m, ∂ log / ∂ coefficients)` (numpy, 6 and 6 x 8).
            #[pyo3(signature = (log = "decoupled"))]
            fn log_with_jacobian<'py>(
                &self,
                py: Python<'py>,
                log: &str,
            ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
                let (g, j) = $crate::algebras::motor::log(&self.0, log)?;
                Ok(($crate::convert::array(py, g.as_slice(), &[6])?, $crate::algebras::matrix(py, &j)?))
            }

            /// The product `self * other` (the motion `other` first, then `self`).
            fn compose(&self, other: &Self) -> Self {
                $class(cdts_algebra::RigidMotion::compose(&self.0, &other.0))
            }

            fn __mul__(&self, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
                let py = other.py();
                match other.cast::<$class>() {
                    Ok(o) => Ok(Bound::new(py, self.compose(o.get()))?.into_any().unbind()),
                    Err(_) => Ok(py.NotImplemented()),
                }
            }

            /// The reverse `M̃` (the inverse of a unit motor).
            fn reverse(&self) -> Self {
                $class(cdts_algebra::RigidMotion::reverse(&self.0))
            }

            /// The translation (numpy, 3) of a unit motor.
            fn translation<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                $crate::algebras::motor::require_unit(&self.0, "translation")?;
                let t = cdts_algebra::RigidMotion::translation(&self.0);
                $crate::convert::array(py, t.as_slice(), &[3])
            }

            /// The motor of a pose: a 4 x 4 matrix, a `pinocchio.SE3`, or `(translation,
            /// quaternion)` in `quaternion_order` (`"wxyz"` or `"xyzw"`).
            #[staticmethod]
            #[pyo3(signature = (pose, quaternion_order = "wxyz"))]
            fn from_pose(pose: &Bound<'_, PyAny>, quaternion_order: &str) -> PyResult<Self> {
                Ok($class($crate::algebras::motor::from_pose(pose, quaternion_order)?))
            }

            /// The 4 x 4 homogeneous matrix of a unit motor (numpy).
            fn to_matrix<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                $crate::algebras::motor::require_unit(&self.0, "to_matrix")?;
                $crate::poses::homogeneous(py, &self.0)
            }

            /// The `pinocchio.SE3` of a unit motor (needs pinocchio).
            fn to_se3<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                $crate::algebras::motor::require_unit(&self.0, "to_se3")?;
                $crate::poses::se3(py, &self.0)
            }

            /// The same motion as a dual quaternion (`cdts.dq.DQ`, the isomorphism).
            fn to_dq(&self) -> $crate::algebras::dq::Dq {
                $crate::algebras::dq::Dq($crate::algebras::motor::mapped(&self.0))
            }

            /// The same motion as a CGA motor (`cdts.cga.Motor`).
            fn to_cga(&self) -> $crate::algebras::cga::CgaMotor {
                $crate::algebras::cga::CgaMotor($crate::algebras::motor::mapped(&self.0))
            }

            /// The same motion as a PGA motor (`cdts.pga.Motor`).
            fn to_pga(&self) -> $crate::algebras::pga::PgaMotor {
                $crate::algebras::pga::PgaMotor($crate::algebras::motor::mapped(&self.0))
            }

            /// The motor of a dual quaternion (`cdts.dq.DQ`, the isomorphism).
            #[staticmethod]
            fn from_dq(x: &$crate::algebras::dq::Dq) -> Self {
                $class($crate::algebras::motor::mapped(&x.0))
            }

            fn __repr__(&self) -> String {
                let c: [f64; 8] = cdts_algebra::RigidMotion::coefficients(&self.0).into();
                format!("{}.{}({:?})", $module, $name, c)
            }

            /// numpy defers to the class (`array * m` raises `TypeError`).
            #[classattr]
            fn __array_ufunc__(py: Python<'_>) -> Py<PyAny> {
                py.None()
            }

            fn __getnewargs__(&self) -> (Vec<f64>,) {
                let c: [f64; 8] = cdts_algebra::RigidMotion::coefficients(&self.0).into();
                (c.to_vec(),)
            }

            $($extra)*
        }
    };
}
pub(crate) use motor_class;
