//! `cdts.cga`: conformal geometric algebra G(4,1) over the project's own products (generated
//! from the metric): the general `Multivector`, the `Motor`, and the primitives in outer-product
//! form (`Point`, `PointPair`, `Line`, `Circle`, `Plane`, `Sphere`) with the sandwich `M X M̃`.
//! Coefficient orders are pygafro's (ascending blade bitmask, `e0 e1 e2 e3 ei`).

use super::motor::motor_class;
use super::number;
use crate::convert::{array, value_error};
use cdts_algebra::AlgebraError;
use cdts_cga::{Circle, Line, Motor, Multivector, Plane, Point, PointPair, Primitive, Sphere};
use nalgebra::Vector3;
use pyo3::prelude::*;

fn algebra_error(e: AlgebraError) -> PyErr {
    value_error(e.to_string())
}

/// A Euclidean point: 3 finite numbers, or a `cdts.cga.Point` (its position).
fn point3(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vector3<f64>> {
    if let Ok(p) = obj.cast::<CgaPoint>() {
        return p.get().0.try_position().map_err(algebra_error);
    }
    Ok(Vector3::from(super::finite::<3>(obj, what, &[])?))
}

/// `name` terms `c*blade` joined by `+`, the zero terms left out.
fn terms(c: &[f64], basis: &[&str]) -> String {
    let parts: Vec<String> = c
        .iter()
        .zip(basis)
        .filter(|(x, _)| **x != 0.0)
        .map(|(x, b)| if *b == "1" { format!("{x}") } else { format!("{x}*{b}") })
        .collect();
    if parts.is_empty() {
        "0".into()
    } else {
        parts.join(" + ").replace("+ -", "- ")
    }
}

motor_class!(
    /// A CGA motor `M = T R`, coefficients `[1, e12, e13, e23, e1i, e2i, e3i, e123i]`, acting as
    /// `X ↦ M X M̃`; its generator is the bivector `[e12, e13, e23, e1i, e2i, e3i]`.
    ///
    /// ```python
    /// from cdts.cga import Motor, Point
    /// m = Motor.exp([0.0, 0.0, 0.3, 0.1, 0.2, 0.3])
    /// m.apply(Point([1.0, 0.0, 0.0])).position()
    /// ```
    CgaMotor, Motor<f64>, "cdts.cga", "Motor", {
        /// `M X M̃` of a primitive or a multivector (the same kind back).
        fn apply<'py>(&self, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
            apply(&self.0, x)
        }

        /// As a general multivector.
        fn to_multivector(&self) -> CgaMultivector {
            CgaMultivector(self.0.to_multivector())
        }

        /// The motor part of a multivector (its even blades of a motor; others dropped).
        #[staticmethod]
        fn from_multivector(m: &CgaMultivector) -> Self {
            CgaMotor(Motor::from_multivector(&m.0))
        }
    }
);

/// `M X M̃` of whatever `x` is.
fn apply<'py>(m: &Motor<f64>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let py = x.py();
    macro_rules! each {
        ($($class:ident),*) => {
            $(if let Ok(p) = x.cast::<$class>() {
                return Ok(Bound::new(py, $class::made(p.get().0.transform(m))?)?.into_any());
            })*
        };
    }
    each!(CgaPoint, CgaPointPair, CgaLine, CgaCircle, CgaPlane, CgaSphere);
    if let Ok(v) = x.cast::<CgaMultivector>() {
        return Ok(Bound::new(py, CgaMultivector(v.get().0.sandwich_by(&m.to_multivector())))?.into_any());
    }
    if let Ok(n) = x.cast::<CgaMotor>() {
        let moved = cdts_algebra::RigidMotion::compose(
            &cdts_algebra::RigidMotion::compose(m, &n.get().0),
            &cdts_algebra::RigidMotion::reverse(m),
        );
        return Ok(Bound::new(py, CgaMotor(moved))?.into_any());
    }
    Err(pyo3::exceptions::PyTypeError::new_err("apply: expected a cdts.cga primitive, Multivector or Motor"))
}

/// A multivector of G(4,1): 32 coefficients on the blades `basis()` (ascending bitmask, `e0`
/// bit 0 to `ei` bit 4). `*` is the geometric product, `^` the outer product, `|` the inner
/// product (the left contraction).
#[pyclass(module = "cdts.cga", name = "Multivector", frozen)]
#[derive(Clone, Copy, Debug)]
pub struct CgaMultivector(pub Multivector<f64>);

impl CgaMultivector {
    /// A multivector, or a primitive or motor as one, or a real number (a scalar).
    fn operand(x: &Bound<'_, PyAny>) -> Option<Multivector<f64>> {
        if let Ok(m) = x.cast::<CgaMultivector>() {
            return Some(m.get().0);
        }
        if let Some(s) = number(x) {
            return Some(Multivector::scalar_value(s));
        }
        multivector_of(x)
    }

    fn binary(
        &self,
        other: &Bound<'_, PyAny>,
        f: impl FnOnce(&Multivector<f64>, &Multivector<f64>) -> Multivector<f64>,
    ) -> PyResult<Py<PyAny>> {
        let py = other.py();
        match Self::operand(other) {
            Some(o) => {
                let out = f(&self.0, &o);
                match out.c.iter().all(|x| x.is_finite()) {
                    true => Ok(Bound::new(py, CgaMultivector(out))?.into_any().unbind()),
                    false => Err(value_error("the product is not finite (the operands are too large)")),
                }
            }
            None => Ok(py.NotImplemented()),
        }
    }
}

/// The multivector of a primitive or a motor.
fn multivector_of(x: &Bound<'_, PyAny>) -> Option<Multivector<f64>> {
    macro_rules! each {
        ($($class:ident),*) => {
            $(if let Ok(p) = x.cast::<$class>() {
                return Some(p.get().0.to_multivector());
            })*
        };
    }
    each!(CgaPoint, CgaPointPair, CgaLine, CgaCircle, CgaPlane, CgaSphere, CgaMotor);
    None
}

#[pymethods]
impl CgaMultivector {
    /// From 32 coefficients in `basis()`'s order, zero without.
    #[new]
    #[pyo3(signature = (coefficients = None))]
    fn new(coefficients: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        match coefficients.filter(|c| !c.is_none()) {
            None => Ok(CgaMultivector(Multivector::zero())),
            Some(c) => Ok(CgaMultivector(Multivector {
                c: super::finite::<32>(c, "coefficients", &Multivector::<f64>::BLADE_NAMES)?,
            })),
        }
    }

    /// The unit blade of a name in `basis()` (`"e12"`, `"e0"`, `"ei"`, `"1"`, ...).
    #[staticmethod]
    fn blade(name: &str) -> PyResult<Self> {
        match Multivector::<f64>::BLADE_NAMES.iter().position(|b| *b == name) {
            Some(mask) => Ok(CgaMultivector(Multivector::blade(mask))),
            None => Err(value_error(format!("blade: {name:?} is not one of {:?}", Multivector::<f64>::BLADE_NAMES))),
        }
    }

    /// The 32 blade names, in the coefficients' order.
    #[staticmethod]
    fn basis() -> Vec<&'static str> {
        Multivector::<f64>::BLADE_NAMES.to_vec()
    }

    /// The coefficients (numpy, 32).
    #[getter]
    fn coefficients<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        array(py, &self.0.c, &[32])
    }

    fn __mul__(&self, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        self.binary(other, |a, b| a.geometric(b))
    }

    fn __rmul__(&self, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        self.binary(other, |a, b| b.geometric(a))
    }

    fn __xor__(&self, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        self.binary(other, |a, b| a.outer(b))
    }

    fn __or__(&self, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        self.binary(other, |a, b| a.left_contraction(b))
    }

    fn __add__(&self, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        self.binary(other, |a, b| *a + *b)
    }

    fn __radd__(&self, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        self.__add__(other)
    }

    fn __sub__(&self, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        self.binary(other, |a, b| *a - *b)
    }

    fn __rsub__(&self, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        self.binary(other, |a, b| *b - *a)
    }

    fn __neg__(&self) -> Self {
        CgaMultivector(-self.0)
    }

    /// The geometric product `self other`.
    fn geometric(&self, other: &Self) -> Self {
        CgaMultivector(self.0.geometric(&other.0))
    }

    /// The outer product `self ∧ other`.
    fn outer(&self, other: &Self) -> Self {
        CgaMultivector(self.0.outer(&other.0))
    }

    /// The inner product, the left contraction `self ⌋ other`.
    fn inner(&self, other: &Self) -> Self {
        CgaMultivector(self.0.left_contraction(&other.0))
    }

    /// The commutator product `½ (self other − other self)`.
    fn commutator(&self, other: &Self) -> Self {
        CgaMultivector(self.0.commutator(&other.0))
    }

    /// The reverse.
    fn reverse(&self) -> Self {
        CgaMultivector(self.0.reverse())
    }

    /// The dual `−X I` (`I = e0123i`).
    fn dual(&self) -> Self {
        CgaMultivector(self.0.dual())
    }

    /// The undual `X I`, the inverse of `dual`.
    fn undual(&self) -> Self {
        CgaMultivector(self.0.undual())
    }

    /// The part of grade `k` (0 to 5).
    fn grade(&self, k: u32) -> PyResult<Self> {
        match k <= 5 {
            true => Ok(CgaMultivector(self.0.grade(k))),
            false => Err(value_error(format!("grade: {k} is not a grade of G(4,1) (0 to 5)"))),
        }
    }

    /// `V X Ṽ` by a versor (a multivector or a motor).
    fn sandwich(&self, versor: &Bound<'_, PyAny>) -> PyResult<Self> {
        let v = Self::operand(versor).ok_or_else(|| value_error("sandwich: expected a Multivector or a Motor"))?;
        Ok(CgaMultivector(self.0.sandwich_by(&v)))
    }

    fn __repr__(&self) -> String {
        format!("cdts.cga.Multivector({})", terms(&self.0.c, &Multivector::<f64>::BLADE_NAMES))
    }

    fn __getnewargs__(&self) -> (Vec<f64>,) {
        (self.0.c.to_vec(),)
    }

    /// numpy defers to the class (`array * x` raises `TypeError`).
    #[classattr]
    fn __array_ufunc__(py: Python<'_>) -> Py<PyAny> {
        py.None()
    }
}

/// A Python class per CGA primitive: coefficients, basis, the multivector, `M X M̃`, then
/// `$extra` (its constructors and what it is made of).
macro_rules! primitive_class {
    ($(#[$doc:meta])* $class:ident, $rust:ident, $name:literal, $n:literal, { $($extra:tt)* }) => {
        $(#[$doc])*
        #[pyclass(module = "cdts.cga", name = $name, frozen)]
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
            /// From its coefficients in `basis()`'s order.
            #[staticmethod]
            fn from_coefficients(coefficients: &Bound<'_, PyAny>) -> PyResult<Self> {
                Ok($class($rust { c: super::finite::<$n>(coefficients, "coefficients", &$rust::<f64>::basis())? }))
            }

            /// The coefficients (numpy).
            #[getter]
            fn coefficients<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                array(py, &self.0.c, &[$n])
            }

            /// The blades of the coefficients.
            #[staticmethod]
            fn basis() -> Vec<&'static str> {
                $rust::<f64>::basis().to_vec()
            }

            /// As a general multivector.
            fn to_multivector(&self) -> CgaMultivector {
                CgaMultivector(self.0.to_multivector())
            }

            /// `M X M̃`.
            fn transform(&self, motor: &CgaMotor) -> PyResult<Self> {
                $class::made(self.0.transform(&motor.0))
            }

            /// `max |X ∧ self|` of a point `X`: zero when the point lies on it.
            fn incidence(&self, point: &Bound<'_, PyAny>) -> PyResult<f64> {
                Ok(self.0.incidence(&Point::new(&point3(point, "point")?)))
            }

            fn __repr__(&self) -> String {
                format!("cdts.cga.{}({})", $name, terms(&self.0.c, &$rust::<f64>::basis()))
            }

            fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Vec<f64>,))> {
                Ok((py.get_type::<$class>().getattr("from_coefficients")?, (self.0.c.to_vec(),)))
            }

            $($extra)*
        }
    };
}

primitive_class!(
    /// A point `X = e0 + x + ½|x|² ei` (coefficients `[e0, e1, e2, e3, ei]`).
    CgaPoint, Point, "Point", 5, {
        #[new]
        fn new(x: &Bound<'_, PyAny>) -> PyResult<Self> {
            CgaPoint::made(Point::new(&point3(x, "x")?))
        }

        /// The Euclidean position (numpy, 3); `ValueError` for a point at infinity.
        fn position<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
            let x = self.0.try_position().map_err(algebra_error)?;
            array(py, x.as_slice(), &[3])
        }

        /// `X · Y = −½ |x − y|²` (unit weights).
        fn inner(&self, other: &CgaPoint) -> f64 {
            self.0.inner(&other.0)
        }

        /// The point pair `self ∧ other`.
        fn wedge(&self, other: &CgaPoint) -> PyResult<CgaPointPair> {
            CgaPointPair::made(self.0.wedge(&other.0))
        }
    }
);

primitive_class!(
    /// A point pair `X1 ∧ X2` (coefficients `[e01, e02, e12, e03, e13, e23, e0i, e1i, e2i, e3i]`).
    CgaPointPair, PointPair, "PointPair", 10, {
        #[new]
        fn new(x1: &Bound<'_, PyAny>, x2: &Bound<'_, PyAny>) -> PyResult<Self> {
            CgaPointPair::made(PointPair::from_points(&point3(x1, "x1")?, &point3(x2, "x2")?))
        }

        /// The two points (numpy, 2 x 3); `ValueError` for an imaginary or degenerate pair.
        fn points<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
            let (a, b) = self.0.points().map_err(algebra_error)?;
            array(py, &[a.x, a.y, a.z, b.x, b.y, b.z], &[2, 3])
        }
    }
);

primitive_class!(
    /// A line `X1 ∧ X2 ∧ ei` through two points.
    CgaLine, Line, "Line", 10, {
        #[new]
        fn new(x1: &Bound<'_, PyAny>, x2: &Bound<'_, PyAny>) -> PyResult<Self> {
            CgaLine::made(Line::through(&point3(x1, "x1")?, &point3(x2, "x2")?).map_err(algebra_error)?)
        }

        /// The line through `point` along `direction`.
        #[staticmethod]
        fn from_point_direction(point: &Bound<'_, PyAny>, direction: &Bound<'_, PyAny>) -> PyResult<Self> {
            let (p, d) = (point3(point, "point")?, point3(direction, "direction")?);
            CgaLine::made(Line::from_point_direction(&p, &d).map_err(algebra_error)?)
        }

        /// The direction (numpy, 3; its length the weight).
        fn direction<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
            array(py, self.0.direction().as_slice(), &[3])
        }

        /// The moment `p × u` (numpy, 3).
        fn moment<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
            array(py, self.0.moment().as_slice(), &[3])
        }
    }
);

primitive_class!(
    /// A circle `X1 ∧ X2 ∧ X3` through three points.
    CgaCircle, Circle, "Circle", 10, {
        #[new]
        fn new(x1: &Bound<'_, PyAny>, x2: &Bound<'_, PyAny>, x3: &Bound<'_, PyAny>) -> PyResult<Self> {
            let (a, b, c) = (point3(x1, "x1")?, point3(x2, "x2")?, point3(x3, "x3")?);
            CgaCircle::made(Circle::through(&a, &b, &c).map_err(algebra_error)?)
        }

        /// The circle of a center, radius and normal.
        #[staticmethod]
        fn from_center_radius_normal(center: &Bound<'_, PyAny>, radius: f64, normal: &Bound<'_, PyAny>) -> PyResult<Self> {
            let (c, n) = (point3(center, "center")?, point3(normal, "normal")?);
            CgaCircle::made(Circle::from_center_radius_normal(&c, radius, &n).map_err(algebra_error)?)
        }

        /// The center (numpy, 3).
        fn center<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
            array(py, self.0.center().map_err(algebra_error)?.as_slice(), &[3])
        }

        /// The unit normal (numpy, 3).
        fn normal<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
            array(py, self.0.normal().map_err(algebra_error)?.as_slice(), &[3])
        }

        /// The radius.
        fn radius(&self) -> PyResult<f64> {
            self.0.radius().map_err(algebra_error)
        }
    }
);

primitive_class!(
    /// A plane `X1 ∧ X2 ∧ X3 ∧ ei` through three points (coefficients `[e0123, e012i, e013i,
    /// e023i, e123i]`).
    CgaPlane, Plane, "Plane", 5, {
        #[new]
        fn new(x1: &Bound<'_, PyAny>, x2: &Bound<'_, PyAny>, x3: &Bound<'_, PyAny>) -> PyResult<Self> {
            let (a, b, c) = (point3(x1, "x1")?, point3(x2, "x2")?, point3(x3, "x3")?);
            CgaPlane::made(Plane::through(&a, &b, &c).map_err(algebra_error)?)
        }

        /// The plane `n · x = d`.
        #[staticmethod]
        fn from_normal_distance(normal: &Bound<'_, PyAny>, distance: f64) -> PyResult<Self> {
            CgaPlane::made(Plane::from_normal_distance(&point3(normal, "normal")?, distance).map_err(algebra_error)?)
        }

        /// `(n, d)` with `n · x = d`, `n` a unit vector (numpy, 3; float).
        fn normal_distance<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, f64)> {
            let (n, d) = self.0.normal_distance().map_err(algebra_error)?;
            Ok((array(py, n.as_slice(), &[3])?, d))
        }
    }
);

primitive_class!(
    /// A sphere `X1 ∧ X2 ∧ X3 ∧ X4` (coefficients `[e0123, e012i, e013i, e023i, e123i]`).
    CgaSphere, Sphere, "Sphere", 5, {
        /// Through four points.
        #[new]
        fn new(x1: &Bound<'_, PyAny>, x2: &Bound<'_, PyAny>, x3: &Bound<'_, PyAny>, x4: &Bound<'_, PyAny>) -> PyResult<Self> {
            let (a, b, c, d) = (point3(x1, "x1")?, point3(x2, "x2")?, point3(x3, "x3")?, point3(x4, "x4")?);
            CgaSphere::made(Sphere::through(&a, &b, &c, &d).map_err(algebra_error)?)
        }

        /// The sphere of a center and a radius.
        #[staticmethod]
        fn from_center_radius(center: &Bound<'_, PyAny>, radius: f64) -> PyResult<Self> {
            CgaSphere::made(Sphere::from_center_radius(&point3(center, "center")?, radius).map_err(algebra_error)?)
        }

        /// `(center (numpy, 3), radius)`.
        fn center_radius<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, f64)> {
            let (c, r) = self.0.center_radius().map_err(algebra_error)?;
            Ok((array(py, c.as_slice(), &[3])?, r))
        }
    }
);

/// Registers the classes in the extension module, as `cga_<Name>` (the PGA classes share
/// names; `cdts.cga` imports them under their own).
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("cga_Motor", py.get_type::<CgaMotor>())?;
    m.add("cga_Multivector", py.get_type::<CgaMultivector>())?;
    m.add("cga_Point", py.get_type::<CgaPoint>())?;
    m.add("cga_PointPair", py.get_type::<CgaPointPair>())?;
    m.add("cga_Line", py.get_type::<CgaLine>())?;
    m.add("cga_Circle", py.get_type::<CgaCircle>())?;
    m.add("cga_Plane", py.get_type::<CgaPlane>())?;
    m.add("cga_Sphere", py.get_type::<CgaSphere>())
}
