//! `cdts.pga`: projective geometric algebra G(3,0,1) over the project's own products: the
//! `Motor` and the primitives `Point` (a trivector), `Line` (a bivector), `Plane` (a vector),
//! each moved by `M X M̃`.

use super::motor::motor_class;
use crate::convert::{array, value_error};
use cdts_algebra::AlgebraError;
use cdts_pga::{Line, Motor, Plane, Point};
use nalgebra::Vector3;
use pyo3::prelude::*;

fn algebra_error(e: AlgebraError) -> PyErr {
    value_error(e.to_string())
}

fn vector3(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vector3<f64>> {
    Ok(Vector3::from(super::finite::<3>(obj, what, &[])?))
}

motor_class!(
    /// A PGA motor, coefficients `[1, e12, e13, e23, e01, e02, e03, e0123]`, `M = exp(B)` of the
    /// bivector `B = [e12, e13, e23, e01, e02, e03]`, acting as `X ↦ M X M̃`.
    PgaMotor, Motor<f64>, "cdts.pga", "Motor", {
        /// `M X M̃` of a `Point`, `Line` or `Plane` (the same kind back).
        fn apply<'py>(&self, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
            let py = x.py();
            if let Ok(p) = x.cast::<PgaPoint>() {
                return Ok(Bound::new(py, PgaPoint::made(p.get().0.transform(&self.0))?)?.into_any());
            }
            if let Ok(l) = x.cast::<PgaLine>() {
                return Ok(Bound::new(py, PgaLine::made(l.get().0.transform(&self.0))?)?.into_any());
            }
            if let Ok(p) = x.cast::<PgaPlane>() {
                return Ok(Bound::new(py, PgaPlane::made(p.get().0.transform(&self.0))?)?.into_any());
            }
            Err(pyo3::exceptions::PyTypeError::new_err("apply: expected a cdts.pga Point, Line or Plane"))
        }
    }
);

/// The coefficient methods of a PGA primitive.
macro_rules! pga_primitive {
    ($(#[$doc:meta])* $class:ident, $rust:ident, $name:literal, $n:literal, $basis:expr, { $($extra:tt)* }) => {
        $(#[$doc])*
        #[pyclass(module = "cdts.pga", name = $name, frozen)]
        #[derive(Clone, Copy, Debug)]
        pub struct $class(pub $rust<f64>);

        impl $class {
            /// The primitive, refused when a coefficient is not finite
            /// ([`super::finite_primitive`]).
            fn made(x: $rust<f64>) -> PyResult<Self> {
                super::finite_primitive(&x.c, $name).map(|()| $class(x))
            }
        }

        #[pymethods]
        impl $class {
            /// The coefficients (numpy) on `basis()`.
            #[getter]
            fn coefficients<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                array(py, &self.0.c, &[$n])
            }

            /// The blades of the coefficients.
            #[staticmethod]
            fn basis() -> Vec<&'static str> {
                $basis.to_vec()
            }

            /// From coefficients on `basis()`.
            #[staticmethod]
            fn from_coefficients(coefficients: &Bound<'_, PyAny>) -> PyResult<Self> {
                Ok($class($rust { c: super::finite::<$n>(coefficients, "coefficients", &$basis)? }))
            }

            /// `M X M̃`.
            fn transform(&self, motor: &PgaMotor) -> PyResult<Self> {
                $class::made(self.0.transform(&motor.0))
            }

            fn __repr__(&self) -> String {
                format!("cdts.pga.{}({:?})", $name, self.0.c)
            }

            fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Vec<f64>,))> {
                Ok((py.get_type::<$class>().getattr("from_coefficients")?, (self.0.c.to_vec(),)))
            }

            $($extra)*
        }
    };
}

pga_primitive!(
    /// A point `x e023 + y e031 + z e012 + e123` (coefficients `[e012, e013, e023, e123]`).
    PgaPoint, Point, "Point", 4, ["e012", "e013", "e023", "e123"], {
        #[new]
        fn new(x: &Bound<'_, PyAny>) -> PyResult<Self> {
            PgaPoint::made(Point::new(&vector3(x, "x")?))
        }

        /// The Euclidean position (numpy, 3); `ValueError` for an ideal point.
        fn position<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
            array(py, self.0.position().map_err(algebra_error)?.as_slice(), &[3])
        }
    }
);

pga_primitive!(
    /// A line, a bivector (coefficients `[e01, e02, e12, e03, e13, e23]`).
    PgaLine, Line, "Line", 6, ["e01", "e02", "e12", "e03", "e13", "e23"], {
        /// The line through `point` along `direction`.
        #[new]
        fn new(point: &Bound<'_, PyAny>, direction: &Bound<'_, PyAny>) -> PyResult<Self> {
            let (p, d) = (vector3(point, "point")?, vector3(direction, "direction")?);
            PgaLine::made(Line::from_point_direction(&p, &d).map_err(algebra_error)?)
        }

        /// The Plücker coordinates `(u, p × u)` (numpy, 3 each).
        fn plucker<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
            let (u, m) = self.0.plucker();
            Ok((array(py, u.as_slice(), &[3])?, array(py, m.as_slice(), &[3])?))
        }
    }
);

pga_primitive!(
    /// A plane `n·x = d`, the vector `n1 e1 + n2 e2 + n3 e3 + d e0` (coefficients `[e0, e1, e2, e3]`).
    PgaPlane, Plane, "Plane", 4, ["e0", "e1", "e2", "e3"], {
        #[new]
        fn new(normal: &Bound<'_, PyAny>, distance: f64) -> PyResult<Self> {
            PgaPlane::made(Plane::from_normal_distance(&vector3(normal, "normal")?, distance).map_err(algebra_error)?)
        }

        /// `p ∧ X` of a point: zero iff the point lies on the plane.
        fn incidence(&self, point: &PgaPoint) -> f64 {
            self.0.incidence(&point.0)
        }
    }
);

/// Registers the classes as `pga_<Name>` (`cdts.pga` imports them under their own names).
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("pga_Motor", py.get_type::<PgaMotor>())?;
    m.add("pga_Point", py.get_type::<PgaPoint>())?;
    m.add("pga_Line", py.get_type::<PgaLine>())?;
    m.add("pga_Plane", py.get_type::<PgaPlane>())
}
