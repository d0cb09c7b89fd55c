//! The exponential and logarithm of dual quaternions in their own terms, with Jacobians.
//!
//! A generator is the pure dual quaternion `ĝ = a + ε b` (DQ Robotics' `log` form).
//!
//! - **decoupled** (DQ Robotics' `exp` and `log`, Adorno's thesis): `exp ĝ = P + ε b P` with the
//!   quaternion exponential `P = exp(a) = cos|a| + sinc|a| a`, and back `a = log P`,
//!   `b = D(x) P(x)*` (half the translation). Jacobians from the Hamilton matrices `H⁺4`, `H⁻4`.
//! - **screw**: the dual extension of the quaternion functions. Since `ε² = 0`, any analytic
//!   `f` has `f(r + ε d) = f(r) + ε Df(r)[d]`; the dual angle and dual axis of the screw
//!   (`exp ĝ = cos|ĝ| + sinc|ĝ| ĝ` with the dual norm `|ĝ| = |a| + ε a·b/|a|`) are this rule
//!   applied to the quaternion exponential, so `exp ĝ = exp a + ε Dexp(a)[b]` and
//!   `log x = log r + ε Dlog(r)[d]`. The Jacobian of a dual extension is the dual extension of
//!   the Jacobian: `[Df, 0; D²f[d], Df]`, which needs the second derivatives of the quaternion
//!   exp and log ([`cdts_algebra::series::sinc_d2`], [`cdts_algebra::series::atan_terms_d1`]).
//!
//! The log uses `atan2` and series (DQ Robotics' `acos` loses rotations below about 1e-8 rad).
//! The canonical chart of [`cdts_algebra::canonical`] writes the screw log as the inverse left
//! Jacobian of SE(3) instead; the equivalence suite compares the two.

use crate::dual_quaternion::DualQuaternion;
use cdts_algebra::rotor::RotorLog;
use cdts_algebra::series::{atan_terms_d1, sinc, sinc_d1, sinc_d2};
use cdts_algebra::{lit, ExpJacobian, Generator, LogConvention, LogJacobian, Scalar};
use nalgebra::{Matrix3, Matrix4, Matrix4x3, SMatrix, Vector3, Vector4};

/// `H⁺4(p)`: `p q = H⁺4(p) q` (DQ Robotics' `hamiplus4`).
fn hamiplus4<T: Scalar>(p: &Vector4<T>) -> Matrix4<T> {
    let (w, x, y, z) = (p[0], p[1], p[2], p[3]);
    Matrix4::new(w, -x, -y, -z, x, w, -z, y, y, z, w, -x, z, -y, x, w)
}

/// `H⁻4(q)`: `p q = H⁻4(q) p` (DQ Robotics' `haminus4`).
fn haminus4<T: Scalar>(q: &Vector4<T>) -> Matrix4<T> {
    let (w, x, y, z) = (q[0], q[1], q[2], q[3]);
    Matrix4::new(w, -x, -y, -z, x, w, z, -y, y, -z, w, x, z, y, -x, w)
}

fn pure<T: Scalar>(v: &Vector3<T>) -> Vector4<T> {
    Vector4::new(T::zero(), v.x, v.y, v.z)
}

fn vector<T: Scalar>(q: &Vector4<T>) -> Vector3<T> {
    Vector3::new(q[1], q[2], q[3])
}

fn conj<T: Scalar>(q: &Vector4<T>) -> Vector4<T> {
    Vector4::new(q[0], -q[1], -q[2], -q[3])
}

/// The quaternion exponential of the pure `a`, its scalar functions, and `Dexp(a)` (4 x 3).
struct QuaternionExp<T: Scalar> {
    value: Vector4<T>,
    sinc: T,
    sinc_d1: T,
    alpha: T,
}

impl<T: Scalar> QuaternionExp<T> {
    fn of(a: &Vector3<T>) -> Self {
        let alpha = cdts_algebra::scalar::norm(a);
        let s = sinc(alpha);
        QuaternionExp {
            value: Vector4::new(alpha.cos(), s * a.x, s * a.y, s * a.z),
            sinc: s,
            sinc_d1: sinc_d1(alpha),
            alpha,
        }
    }

    /// `Dexp(a) = [-sinc aᵀ; sinc I + sinc_d1 a aᵀ]`, evaluated with the given scalar functions
    /// and direction so that its dual extension reuses it.
    fn derivative(a: &Vector3<T>, sinc: T, sinc_d1: T) -> Matrix4x3<T> {
        let mut m = Matrix4x3::zeros();
        m.fixed_view_mut::<1, 3>(0, 0).copy_from(&(a.transpose() * -sinc));
        m.fixed_view_mut::<3, 3>(1, 0).copy_from(&(Matrix3::identity() * sinc + a * a.transpose() * sinc_d1));
        m
    }

    /// `D²exp(a)[b]`: the dual part of `Dexp(a + ε b)`, with `sinc(|â|) = sinc + ε sinc_d1 a·b`
    /// and `sinc_d1(|â|) = sinc_d1 + ε sinc_d2 a·b`.
    fn second_derivative(&self, a: &Vector3<T>, b: &Vector3<T>) -> Matrix4x3<T> {
        let ab = a.dot(b);
        let mut m = Self::derivative(a, self.sinc_d1 * ab, sinc_d2(self.alpha) * ab);
        let mut first = m.fixed_view_mut::<1, 3>(0, 0);
        first -= b.transpose() * self.sinc;
        let mut rest = m.fixed_view_mut::<3, 3>(1, 0);
        rest += (b * a.transpose() + a * b.transpose()) * self.sinc_d1;
        m
    }
}

/// The quaternion logarithm `a = P v` of `r = (w, v)` ([`RotorLog`], shared with CGA and PGA),
/// its derivative `Dlog(r)` (3 x 4) and second derivative.
struct QuaternionLog<T: Scalar> {
    rotor: RotorLog<T>,
    value: Vector3<T>,
}

impl<T: Scalar> QuaternionLog<T> {
    fn of(r: &Vector4<T>) -> Self {
        let rotor = RotorLog::of(r[0], vector(r));
        QuaternionLog { value: rotor.value(), rotor }
    }

    /// `Dlog(r) = [-v/|r|², P I + Q v vᵀ]`.
    fn derivative(&self) -> SMatrix<T, 3, 4> {
        self.rotor.jacobian()
    }

    /// `D²log(r)[d]` (3 x 4): the derivative of `Dlog(r) d` with respect to `r`, from
    /// `∂P/∂w = -1/|r|²`, `∂P/∂v = Q v`, `∂Q/∂w = 2/|r|⁴`, `∂Q/∂v = R v`.
    fn second_derivative(&self, r: &Vector4<T>, d: &Vector4<T>) -> SMatrix<T, 3, 4> {
        let (w, v, dw, dv) = (r[0], vector(r), d[0], vector(d));
        let (s, two, q) = (self.rotor.norm2, lit::<T>(2.0), self.rotor.q);
        let vdv = v.dot(&dv);
        let r3 = atan_terms_d1(w, cdts_algebra::scalar::norm(&v));
        let mut m = SMatrix::<T, 3, 4>::zeros();
        let d_w = v * (two * w * dw / (s * s)) - dv / s + v * (two * vdv / (s * s));
        let d_v = (Matrix3::identity() / s - v * v.transpose() * (two / (s * s))) * -dw
            + dv * v.transpose() * q
            + v * v.transpose() * (r3 * vdv)
            + Matrix3::identity() * (q * vdv)
            + v * dv.transpose() * q;
        m.fixed_view_mut::<3, 1>(0, 0).copy_from(&d_w);
        m.fixed_view_mut::<3, 3>(0, 1).copy_from(&d_v);
        m
    }
}

fn split<T: Scalar>(g: &Generator<T>) -> (Vector3<T>, Vector3<T>) {
    (Vector3::new(g[0], g[1], g[2]), Vector3::new(g[3], g[4], g[5]))
}

/// `exp(a + ε b)` under `convention`.
pub fn exp<T: Scalar>(g: &Generator<T>, convention: LogConvention) -> DualQuaternion<T> {
    let (a, b) = split(g);
    let e = QuaternionExp::of(&a);
    let dual = match convention {
        LogConvention::Decoupled => hamiplus4(&pure(&b)) * e.value,
        LogConvention::Screw => QuaternionExp::derivative(&a, e.sinc, e.sinc_d1) * b,
    };
    DualQuaternion::from_parts(&e.value, &dual)
}

/// `exp(a + ε b)` and its 8 x 6 Jacobian.
pub fn exp_with_jacobian<T: Scalar>(
    g: &Generator<T>,
    convention: LogConvention,
) -> (DualQuaternion<T>, ExpJacobian<T>) {
    let (a, b) = split(g);
    let e = QuaternionExp::of(&a);
    let de = QuaternionExp::derivative(&a, e.sinc, e.sinc_d1);
    let mut jac = ExpJacobian::<T>::zeros();
    jac.fixed_view_mut::<4, 3>(0, 0).copy_from(&de);
    let dual = match convention {
        LogConvention::Decoupled => {
            // d = b P: ∂d/∂a = H⁺4(b) Dexp(a), ∂d/∂b = the vector columns of H⁻4(P).
            let hb = hamiplus4(&pure(&b));
            jac.fixed_view_mut::<4, 3>(4, 0).copy_from(&(hb * de));
            jac.fixed_view_mut::<4, 3>(4, 3).copy_from(&haminus4(&e.value).fixed_view::<4, 3>(0, 1));
            hb * e.value
        }
        LogConvention::Screw => {
            jac.fixed_view_mut::<4, 3>(4, 0).copy_from(&e.second_derivative(&a, &b));
            jac.fixed_view_mut::<4, 3>(4, 3).copy_from(&de);
            de * b
        }
    };
    (DualQuaternion::from_parts(&e.value, &dual), jac)
}

/// `log x` as `[a; b]`, without checks (a finite dual quaternion that is not a full turn; off
/// the unit manifold, the formulas' extension).
pub fn log<T: Scalar>(x: &DualQuaternion<T>, convention: LogConvention) -> Generator<T> {
    let (r, d) = (x.primary(), x.dual());
    let l = QuaternionLog::of(&r);
    let b = match convention {
        LogConvention::Decoupled => vector(&(hamiplus4(&d) * conj(&r))),
        LogConvention::Screw => l.derivative() * d,
    };
    Generator::from([l.value.x, l.value.y, l.value.z, b.x, b.y, b.z])
}

/// `log x` and its 6 x 8 Jacobian, without checks (see [`log`]).
pub fn log_with_jacobian<T: Scalar>(
    x: &DualQuaternion<T>,
    convention: LogConvention,
) -> (Generator<T>, LogJacobian<T>) {
    let (r, d) = (x.primary(), x.dual());
    let l = QuaternionLog::of(&r);
    let dl = l.derivative();
    let mut jac = LogJacobian::<T>::zeros();
    jac.fixed_view_mut::<3, 4>(0, 0).copy_from(&dl);
    let b = match convention {
        LogConvention::Decoupled => {
            // b = vec(d r*): ∂/∂r = vec rows of H⁺4(d) C, ∂/∂d = vec rows of H⁻4(r*).
            let mut hd = hamiplus4(&d);
            for i in 0..4 {
                for j in 1..4 {
                    hd[(i, j)] = -hd[(i, j)];
                }
            }
            jac.fixed_view_mut::<3, 4>(3, 0).copy_from(&hd.fixed_view::<3, 4>(1, 0));
            jac.fixed_view_mut::<3, 4>(3, 4).copy_from(&haminus4(&conj(&r)).fixed_view::<3, 4>(1, 0));
            vector(&(hamiplus4(&d) * conj(&r)))
        }
        LogConvention::Screw => {
            jac.fixed_view_mut::<3, 4>(3, 0).copy_from(&l.second_derivative(&r, &d));
            jac.fixed_view_mut::<3, 4>(3, 4).copy_from(&dl);
            dl * d
        }
    };
    (Generator::from([l.value.x, l.value.y, l.value.z, b.x, b.y, b.z]), jac)
}
