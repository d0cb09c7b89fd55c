//! `cdts.dq.DQ`: DQ Robotics' `DQ` (its names, semantics and equality threshold) over the
//! project's own dual quaternion, [`cdts_dq::DualQuaternion`].
//!
//! Where DQ Robotics defines an operation on unit or pure dual quaternions only (`log`,
//! `translation`, `exp`, `Q8`, ...), this one checks the same condition at the same threshold and
//! raises `ValueError` with DQ Robotics' message; where DQ Robotics would divide by zero or carry a
//! NaN, this one raises instead of returning one.

use super::{matrix, number};
use crate::convert::{value_error, vector};
use crate::poses::QuaternionOrder;
use cdts_algebra::{BladeMatrices, Generator, LogConvention, MotorChart, RigidMotion};
use cdts_dq::DualQuaternion;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

/// DQ Robotics' `DQ_threshold`: two dual quaternions are equal when no coefficient differs by
/// more; the same threshold decides `is_unit`, `is_pure`, ...
pub const THRESHOLD: f64 = 1e-12;

/// A dual quaternion `r + ε d`, `vec8 = [1, i, j, k, ε, εi, εj, εk]`, with DQ Robotics' names.
///
/// ```python
/// from cdts.dq import DQ, i_, E_
/// x = DQ([1, 0, 0, 0]) + E_ * 0.5 * DQ([0, 1, 2, 3])   # a translation by (1, 2, 3)
/// x.translation().vec3()                               # array([1., 2., 3.])
/// ```
///
/// Built from nothing (zero), one number, 8 numbers, or a vector of 1, 3, 4, 6 or 8 numbers (3: a
/// pure quaternion, 6: a pure dual quaternion, as DQ Robotics reads them).
#[pyclass(module = "cdts.dq", name = "DQ", frozen)]
#[derive(Clone, Copy, Debug)]
pub struct Dq(pub DualQuaternion<f64>);

impl Dq {
    fn c(&self) -> [f64; 8] {
        self.0.vec8().into()
    }

    /// A dual quaternion from coefficients, refused when one is not finite (an overflow).
    pub fn made(c: [f64; 8], operation: &str) -> PyResult<Self> {
        match c.iter().all(|x| x.is_finite()) {
            true => Ok(Dq(DualQuaternion::from_vec8(c))),
            false => Err(value_error(format!("{operation}: the result is not finite (the operands are too large)"))),
        }
    }

    /// `vec8` of a vector of 1, 3, 4, 6 or 8 numbers, as DQ Robotics reads it.
    fn from_vector(v: &[f64]) -> PyResult<[f64; 8]> {
        let mut c = [0.0; 8];
        match v.len() {
            1 => c[0] = v[0],
            3 => c[1..4].copy_from_slice(v),
            4 => c[..4].copy_from_slice(v),
            6 => {
                c[1..4].copy_from_slice(&v[..3]);
                c[5..8].copy_from_slice(&v[3..]);
            }
            8 => c.copy_from_slice(v),
            n => {
                return Err(value_error(format!(
                    "Trying to initialize a DQ with a size of {n} which is not allowed (1, 3, 4, 6 or 8)"
                )))
            }
        }
        Ok(c)
    }

    /// A DQ or a real number (as `DQ(x)`) from an operand, `None` for anything else.
    pub fn operand(other: &Bound<'_, PyAny>) -> Option<Self> {
        match other.cast::<Dq>() {
            Ok(d) => Some(*d.get()),
            Err(_) => number(other).map(|s| Dq(DualQuaternion::from_vec8([s, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]))),
        }
    }

    fn operand_or_error(other: &Bound<'_, PyAny>, operation: &str) -> PyResult<Self> {
        Self::operand(other).ok_or_else(|| {
            pyo3::exceptions::PyTypeError::new_err(format!("{operation}: expected a DQ or a real number"))
        })
    }

    /// `==` (`equal`) or `!=` at the threshold; `NotImplemented` for an operand of another kind.
    fn compare(&self, other: &Bound<'_, PyAny>, equal: bool) -> Py<PyAny> {
        let py = other.py();
        match Self::operand(other) {
            Some(o) => {
                let same = self.c().iter().zip(o.c()).all(|(a, b)| (a - b).abs() <= THRESHOLD);
                pyo3::types::PyBool::new(py, same == equal).to_owned().into_any().unbind()
            }
            None => py.NotImplemented(),
        }
    }

    fn primary_norm(&self) -> f64 {
        self.0.primary().norm()
    }

    /// DQ Robotics' `is_unit`: `norm(x) == 1` at the threshold.
    pub fn unit(&self) -> bool {
        let n = Dq(self.0.norm()).c();
        self.primary_norm() > 0.0 && (n[0] - 1.0).abs() <= THRESHOLD && n[4].abs() <= THRESHOLD
    }

    fn require_unit(&self, operation: &str) -> PyResult<()> {
        match self.unit() {
            true => Ok(()),
            false => Err(value_error(format!("Bad {operation}() call: Not a unit dual quaternion"))),
        }
    }

    /// Both real parts zero at the threshold.
    fn pure(&self) -> bool {
        let c = self.c();
        c[0].abs() <= THRESHOLD && c[4].abs() <= THRESHOLD
    }

    fn quaternion(&self) -> bool {
        self.c()[4..].iter().all(|x| x.abs() <= THRESHOLD)
    }

    /// `vec6` of the log as the generator `[i, j, k, εi, εj, εk]` (DQ Robotics' `log` is the
    /// decoupled one, `½θ n + ε ½ t`, its angle in [0, 2π], not wrapped).
    fn log_generator(&self) -> PyResult<Generator<f64>> {
        self.require_unit("log")?;
        RigidMotion::log(&self.0, LogConvention::Decoupled).map_err(|e| value_error(e.to_string()))
    }
}

impl From<DualQuaternion<f64>> for Dq {
    fn from(x: DualQuaternion<f64>) -> Self {
        Dq(x)
    }
}

/// `x` printed as DQ Robotics prints it: `1 + 2i + 3j + 4k + E*(5 + 6i + 7j + 8k)`.
fn quaternion_text(q: &[f64]) -> String {
    let mut out = String::new();
    for (x, unit) in q.iter().zip(["", "i", "j", "k"]) {
        if *x == 0.0 {
            continue;
        }
        let sign = if x.is_sign_negative() { " - " } else { " + " };
        if out.is_empty() {
            out.push_str(if x.is_sign_negative() { "-" } else { "" });
        } else {
            out.push_str(sign);
        }
        out.push_str(&format!("{}{unit}", x.abs()));
    }
    out
}

#[pymethods]
impl Dq {
    #[new]
    #[pyo3(signature = (*args))]
    fn new(args: &Bound<'_, PyTuple>) -> PyResult<Self> {
        let c = match args.len() {
            0 => [0.0; 8],
            1 => {
                let a = args.get_item(0)?;
                if let Ok(d) = a.cast::<Dq>() {
                    return Ok(*d.get());
                }
                match number(&a) {
                    Some(s) => [s, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    None => Self::from_vector(&vector(&a, "DQ")?)?,
                }
            }
            8 => {
                let mut c = [0.0; 8];
                for (k, x) in args.iter().enumerate() {
                    c[k] =
                        number(&x).ok_or_else(|| value_error(format!("DQ: coefficient {k} is not a real number")))?;
                }
                c
            }
            n => {
                return Err(value_error(format!(
                    "DQ takes nothing, one number or vector, or 8 numbers, not {n} arguments"
                )))
            }
        };
        Dq::made(c, "DQ").map_err(|_| value_error("DQ: a coefficient is not finite"))
    }

    /// The coefficients `vec8` as a list (``DQ(x.q)`` is ``x``).
    #[getter]
    fn q(&self) -> Vec<f64> {
        self.c().to_vec()
    }

    fn __repr__(&self) -> String {
        format!("DQ({:?})", self.c())
    }

    /// numpy defers to the class (`array * x` raises `TypeError` rather than making an array
    /// of objects): a dual quaternion is not an array element.
    #[classattr]
    fn __array_ufunc__(py: Python<'_>) -> Py<PyAny> {
        py.None()
    }

    fn __str__(&self) -> String {
        let c = self.c();
        let (p, d) = (quaternion_text(&c[..4]), quaternion_text(&c[4..]));
        match (p.is_empty(), d.is_empty()) {
            (true, true) => "0".into(),
            (false, true) => p,
            (true, false) => format!("E*({d})"),
            (false, false) => format!("{p} + E*({d})"),
        }
    }

    fn __add__(&self, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(other, |o| Dq::made(sum(self, &o, 1.0), "+"))
    }

    fn __radd__(&self, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        self.__add__(other)
    }

    fn __sub__(&self, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(other, |o| Dq::made(sum(self, &o, -1.0), "-"))
    }

    fn __rsub__(&self, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(other, |o| Dq::made(sum(&o, self, -1.0), "-"))
    }

    fn __mul__(&self, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(other, |o| Dq::made((self.0 * o.0).vec8().into(), "*"))
    }

    fn __rmul__(&self, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(other, |o| Dq::made((o.0 * self.0).vec8().into(), "*"))
    }

    fn __neg__(&self) -> Dq {
        Dq(-self.0)
    }

    fn __pos__(&self) -> Dq {
        *self
    }

    /// Equal at DQ Robotics' threshold, coefficient by coefficient (a DQ or a real number).
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> Py<PyAny> {
        self.compare(other, true)
    }

    fn __ne__(&self, other: &Bound<'_, PyAny>) -> Py<PyAny> {
        self.compare(other, false)
    }

    /// The primary part `P(x) = r`.
    #[allow(non_snake_case)]
    fn P(&self) -> Dq {
        let c = self.c();
        Dq(DualQuaternion::from_vec8([c[0], c[1], c[2], c[3], 0.0, 0.0, 0.0, 0.0]))
    }

    /// The dual part `D(x) = d`.
    #[allow(non_snake_case)]
    fn D(&self) -> Dq {
        let c = self.c();
        Dq(DualQuaternion::from_vec8([c[4], c[5], c[6], c[7], 0.0, 0.0, 0.0, 0.0]))
    }

    /// The real parts `Re(x) = r_w + ε d_w`.
    #[allow(non_snake_case)]
    fn Re(&self) -> Dq {
        let c = self.c();
        Dq(DualQuaternion::from_vec8([c[0], 0.0, 0.0, 0.0, c[4], 0.0, 0.0, 0.0]))
    }

    /// The imaginary parts `Im(x) = x - Re(x)`.
    #[allow(non_snake_case)]
    fn Im(&self) -> Dq {
        let c = self.c();
        Dq(DualQuaternion::from_vec8([0.0, c[1], c[2], c[3], 0.0, c[5], c[6], c[7]]))
    }

    /// The conjugate `x* = r* + ε d*`.
    fn conj(&self) -> Dq {
        Dq(self.0.conj())
    }

    /// `x♯ = r - ε d`.
    fn sharp(&self) -> Dq {
        Dq(self.0.sharp())
    }

    /// The norm `sqrt(x* x) = |r| + ε (r·d)/|r|`, a dual number (zero for a zero primary part
    /// and a zero dual part; `ValueError` for a pure dual `ε d`, whose norm has no dual part).
    fn norm(&self) -> PyResult<Dq> {
        if self.primary_norm() > 0.0 {
            return Dq::made(self.0.norm().vec8().into(), "norm");
        }
        match self.c()[4..].iter().all(|x| *x == 0.0) {
            true => Ok(Dq(DualQuaternion::from_vec8([0.0; 8]))),
            false => Err(value_error("Bad norm() call: the primary part is zero (ε d has no norm)")),
        }
    }

    /// The inverse `x* (x x*)⁻¹`; `ValueError` when the primary part is zero.
    fn inv(&self) -> PyResult<Dq> {
        let inverse = self.0.inv().map_err(|e| value_error(format!("Bad inv() call: {e}")))?;
        Dq::made(inverse.vec8().into(), "inv")
    }

    /// `x norm(x)⁻¹`, a unit dual quaternion; `ValueError` when the primary part is zero.
    fn normalize(&self) -> PyResult<Dq> {
        let n = self.norm()?.inv().map_err(|_| value_error("Bad normalize() call: the primary part is zero"))?;
        Dq::made((self.0 * n.0).vec8().into(), "normalize")
    }

    /// The translation `2 d r*` of a unit dual quaternion, a pure quaternion.
    fn translation(&self) -> PyResult<Dq> {
        self.require_unit("translation")?;
        let t = self.D().0 * self.P().0.conj();
        Dq::made(t.vec8().map(|x| 2.0 * x).into(), "translation")
    }

    /// The rotation `r` of a unit dual quaternion.
    fn rotation(&self) -> PyResult<Dq> {
        self.require_unit("rotation")?;
        Ok(self.P())
    }

    /// The rotation axis of a unit dual quaternion, a pure unit quaternion (`k` for no rotation,
    /// as DQ Robotics).
    fn rotation_axis(&self) -> PyResult<Dq> {
        self.require_unit("rotation_axis")?;
        let c = self.c();
        let v = nalgebra::Vector3::new(c[1], c[2], c[3]);
        let n = v.norm();
        let axis = if n > 0.0 { v / n } else { nalgebra::Vector3::z() };
        Ok(Dq(DualQuaternion::from_vec8([0.0, axis.x, axis.y, axis.z, 0.0, 0.0, 0.0, 0.0])))
    }

    /// The rotation angle `θ = 2 atan2(|r_v|, r_w)` of a unit dual quaternion, in [0, 2π].
    fn rotation_angle(&self) -> PyResult<f64> {
        self.require_unit("rotation_angle")?;
        Ok(self.0.rotation_angle())
    }

    /// The log of a unit dual quaternion, `½θ n + ε ½ t`, a pure dual quaternion (DQ Robotics'
    /// decoupled log, the angle not wrapped).
    fn log(&self) -> PyResult<Dq> {
        let g = self.log_generator()?;
        Dq::made([0.0, g[0], g[1], g[2], 0.0, g[3], g[4], g[5]], "log")
    }

    /// The exp of a pure dual quaternion `a + ε b`: `exp(a) + ε b exp(a)`.
    fn exp(&self) -> PyResult<Dq> {
        if !self.pure() {
            return Err(value_error("Bad exp() call: Exponential operation is defined only for pure dual quaterions."));
        }
        let c = self.c();
        let g = Generator::from([c[1], c[2], c[3], c[5], c[6], c[7]]);
        Dq::made(<DualQuaternion<f64> as RigidMotion>::exp(&g, LogConvention::Decoupled).vec8().into(), "exp")
    }

    /// `exp(a log(x))` of a unit dual quaternion.
    fn pow(&self, a: f64) -> PyResult<Dq> {
        if !a.is_finite() {
            return Err(value_error("Bad pow() call: the exponent is not finite"));
        }
        let g = self.log_generator()?;
        Dq::made(<DualQuaternion<f64> as RigidMotion>::exp(&(g * a), LogConvention::Decoupled).vec8().into(), "pow")
    }

    /// `T(x) = x P(x)*`, the translation part `1 + ε ½ t` of a unit dual quaternion.
    fn tplus(&self) -> PyResult<Dq> {
        self.require_unit("tplus")?;
        Dq::made((self.0 * self.P().0.conj()).vec8().into(), "tplus")
    }

    /// `x y x*`: a line or a point `y` moved by the unit dual quaternion `x`.
    #[allow(non_snake_case)]
    fn Ad(&self, y: &Bound<'_, PyAny>) -> PyResult<Dq> {
        let y = Self::operand_or_error(y, "Ad")?;
        Dq::made((self.0 * y.0 * self.0.conj()).vec8().into(), "Ad")
    }

    /// `x♯ y x*`: a plane `y` moved by the unit dual quaternion `x`.
    #[allow(non_snake_case)]
    fn Adsharp(&self, y: &Bound<'_, PyAny>) -> PyResult<Dq> {
        let y = Self::operand_or_error(y, "Adsharp")?;
        Dq::made((self.0.sharp() * y.0 * self.0.conj()).vec8().into(), "Adsharp")
    }

    /// `[i, j, k]` of the primary part (numpy, 3).
    fn vec3<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        crate::convert::array(py, &self.c()[1..4], &[3])
    }

    /// The primary part `[1, i, j, k]` (numpy, 4).
    fn vec4<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        crate::convert::array(py, &self.c()[..4], &[4])
    }

    /// `[i, j, k, εi, εj, εk]` (numpy, 6).
    fn vec6<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let c = self.c();
        crate::convert::array(py, &[c[1], c[2], c[3], c[5], c[6], c[7]], &[6])
    }

    /// `[1, i, j, k, ε, εi, εj, εk]` (numpy, 8).
    fn vec8<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        crate::convert::array(py, &self.c(), &[8])
    }

    /// `H⁺4(r)`: `vec4(r s) = H⁺4(r) vec4(s)` for the primary parts (numpy, 4 x 4).
    fn hamiplus4<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        matrix(py, &self.P().0.hamiplus8().fixed_view::<4, 4>(0, 0).into_owned())
    }

    /// `H⁻4(r)`: `vec4(s r) = H⁻4(r) vec4(s)` for the primary parts (numpy, 4 x 4).
    fn haminus4<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        matrix(py, &self.P().0.haminus8().fixed_view::<4, 4>(0, 0).into_owned())
    }

    /// `H⁺8(x)`: `vec8(x y) = H⁺8(x) vec8(y)` (numpy, 8 x 8).
    fn hamiplus8<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        matrix(py, &self.0.left_matrix())
    }

    /// `H⁻8(x)`: `vec8(y x) = H⁻8(x) vec8(y)` (numpy, 8 x 8).
    fn haminus8<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        matrix(py, &self.0.right_matrix())
    }

    /// `∂ vec4(r) / ∂ vec3(log r)` of a unit quaternion `r` (numpy, 4 x 3).
    #[allow(non_snake_case)]
    fn Q4<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        if !(self.quaternion() && self.unit()) {
            return Err(value_error("Bad Q4() call: Not a unit quaternion"));
        }
        let (_, jacobian) =
            <DualQuaternion<f64> as RigidMotion>::exp_with_jacobian(&self.log_generator()?, LogConvention::Decoupled);
        matrix(py, &jacobian.fixed_view::<4, 3>(0, 0).into_owned())
    }

    /// `∂ vec8(x) / ∂ vec6(log x)` of a unit dual quaternion `x` (numpy, 8 x 6).
    #[allow(non_snake_case)]
    fn Q8<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.require_unit("Q8")?;
        let (_, jacobian) =
            <DualQuaternion<f64> as RigidMotion>::exp_with_jacobian(&self.log_generator()?, LogConvention::Decoupled);
        matrix(py, &jacobian)
    }

    /// The unit dual quaternion of a pose: a 4 x 4 homogeneous matrix, a `pinocchio.SE3`, or
    /// `(translation, quaternion)` in `quaternion_order` (`"wxyz"` or `"xyzw"`).
    #[staticmethod]
    #[pyo3(signature = (pose, quaternion_order = "wxyz"))]
    fn from_pose(pose: &Bound<'_, PyAny>, quaternion_order: &str) -> PyResult<Dq> {
        let p = crate::poses::pose(pose, "pose", QuaternionOrder::parse(quaternion_order)?)?;
        Ok(Dq(DualQuaternion::from_rotation_translation(&p.rotation, &p.translation)))
    }

    /// The 4 x 4 homogeneous matrix of a unit dual quaternion (numpy).
    fn to_matrix<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.require_unit("to_matrix")?;
        super::homogeneous(py, &self.0)
    }

    /// The `pinocchio.SE3` of a unit dual quaternion (needs pinocchio).
    fn to_se3<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.require_unit("to_se3")?;
        crate::poses::se3(py, &self.0)
    }

    /// The same element as a CGA motor (`cdts.cga.Motor`, the isomorphism).
    fn to_cga(&self) -> super::cga::CgaMotor {
        super::cga::CgaMotor(super::motor::mapped(&self.0))
    }

    /// The same element as a PGA motor (`cdts.pga.Motor`, the isomorphism).
    fn to_pga(&self) -> super::pga::PgaMotor {
        super::pga::PgaMotor(super::motor::mapped(&self.0))
    }

    fn __getnewargs__(&self) -> (Vec<f64>,) {
        (self.c().to_vec(),)
    }
}

/// `f(other)` for a DQ or real `other`, Python's `NotImplemented` for anything else (so that
/// Python tries the other operand, then raises `TypeError`).
fn binary(other: &Bound<'_, PyAny>, f: impl FnOnce(Dq) -> PyResult<Dq>) -> PyResult<Py<PyAny>> {
    let py = other.py();
    match Dq::operand(other) {
        Some(o) => Ok(Bound::new(py, f(o)?)?.into_any().unbind()),
        None => Ok(py.NotImplemented()),
    }
}

/// `a + s b`, coefficient by coefficient.
fn sum(a: &Dq, b: &Dq, s: f64) -> [f64; 8] {
    let (a, b) = (a.c(), b.c());
    core::array::from_fn(|k| a[k] + s * b[k])
}

/// `a × b = ½ (a b − b a)`.
#[pyfunction]
#[pyo3(name = "dq_cross")]
pub fn cross(a: &Bound<'_, PyAny>, b: &Bound<'_, PyAny>) -> PyResult<Dq> {
    let (a, b) = (Dq::operand_or_error(a, "cross")?, Dq::operand_or_error(b, "cross")?);
    let (ab, ba): ([f64; 8], [f64; 8]) = ((a.0 * b.0).vec8().into(), (b.0 * a.0).vec8().into());
    Dq::made(core::array::from_fn(|k| 0.5 * (ab[k] - ba[k])), "cross")
}

/// `⟨a, b⟩ = −½ (a b + b a)`.
#[pyfunction]
#[pyo3(name = "dq_dot")]
pub fn dot(a: &Bound<'_, PyAny>, b: &Bound<'_, PyAny>) -> PyResult<Dq> {
    let (a, b) = (Dq::operand_or_error(a, "dot")?, Dq::operand_or_error(b, "dot")?);
    let (ab, ba): ([f64; 8], [f64; 8]) = ((a.0 * b.0).vec8().into(), (b.0 * a.0).vec8().into());
    Dq::made(core::array::from_fn(|k| -0.5 * (ab[k] + ba[k])), "dot")
}

/// DQ Robotics' `is_unit`: `norm(x) == 1` at `DQ_threshold`.
#[pyfunction]
#[pyo3(name = "dq_is_unit")]
pub fn is_unit(x: &Bound<'_, PyAny>) -> PyResult<bool> {
    Ok(Dq::operand_or_error(x, "is_unit")?.unit())
}

/// Both real parts zero at `DQ_threshold`.
#[pyfunction]
#[pyo3(name = "dq_is_pure")]
pub fn is_pure(x: &Bound<'_, PyAny>) -> PyResult<bool> {
    Ok(Dq::operand_or_error(x, "is_pure")?.pure())
}

/// The dual part zero at `DQ_threshold`.
#[pyfunction]
#[pyo3(name = "dq_is_quaternion")]
pub fn is_quaternion(x: &Bound<'_, PyAny>) -> PyResult<bool> {
    Ok(Dq::operand_or_error(x, "is_quaternion")?.quaternion())
}
