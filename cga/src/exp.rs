//! The exponential of the motor generator in CGA's own terms, and its Jacobian.
//!
//! The generator is the bivector `B = Φ + t e∞` with the rotation part
//! `Φ = b12 e12 + b13 e13 + b23 e23` (`Φ² = -φ²`) and the translation part
//! `t e∞ = t1 e1∞ + t2 e2∞ + t3 e3∞`, and `M = exp(-½ B)` (gafro's `MotorGenerator`). With
//! `h = φ/2`:
//!
//! - the rotor `R = exp(-½ Φ) = cos h - ½ sinc(h) Φ`;
//! - **decoupled**: `M = T R`, the translator `T = 1 - ½ t e∞` after the rotor;
//! - **screw**: the group exponential. `X = -½ t e∞` squares to zero and so does any product of
//!   two such terms, hence `exp(A + X) = exp(A) + ∫₀¹ exp(sA) X exp((1-s)A) ds` with `A = -½ Φ`.
//!   The part `X∥` of `X` along the rotation axis commutes with `Φ` and gives `X∥ R`; the part
//!   `X⊥` in the rotation plane anticommutes and gives `sinc(h) X⊥`. So
//!   `M = T R + X⊥ (sinc h - R)`, which in blades is `T R + C e∞` with
//!   `C = ⅛ sinc_d1(h) (φ² t - (t·ω) ω) - ¼ sinc(h) t⌋Φ`, where `ω = (b23, -b13, b12)` is the
//!   rotation axis scaled by φ (`t⌋Φ = ω × t`) and `sinc_d1(h) = (cos h - sinc h)/h²`. Every term is
//!   smooth at `φ = 0`, and the series of [`cdts_algebra::series`] keep it exact there.
//!
//! The paper's Appendix A (the Jacobian of exp) is not in its text; the Jacobians below are the
//! derivatives of these closed forms, checked against central differences and against the
//! canonical chart's formulas (`cga/tests/native_exp.rs`).

use crate::generated::translator_gp_rotor;
use crate::motor::Motor;
use cdts_algebra::series::{sinc, sinc_d1, sinc_d2};
use cdts_algebra::{lit, ExpJacobian, Generator, LogConvention, Scalar};
use nalgebra::Vector3;

/// The parts of a generator and the scalar functions of its rotation angle.
struct Parts<T: Scalar> {
    /// `(b12, b13, b23)`.
    b: [T; 3],
    /// `(t1, t2, t3)`.
    t: Vector3<T>,
    /// The rotation axis scaled by φ: `(b23, -b13, b12)`.
    omega: Vector3<T>,
    phi2: T,
    sinc: T,
    sinc_d1: T,
    /// `[1, e12, e13, e23]`.
    rotor: [T; 4],
    /// `[1, e1∞, e2∞, e3∞]`.
    translator: [T; 4],
}

impl<T: Scalar> Parts<T> {
    fn of(g: &Generator<T>) -> Self {
        let b = [g[0], g[1], g[2]];
        let t = Vector3::new(g[3], g[4], g[5]);
        let phi2 = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
        let h = cdts_algebra::scalar::sqrt_or_zero(phi2) * lit(0.5);
        let (s, s1) = (sinc(h), sinc_d1(h));
        let half = lit::<T>(-0.5) * s;
        let m_half = lit::<T>(-0.5);
        Parts {
            b,
            t,
            omega: Vector3::new(b[2], -b[1], b[0]),
            phi2,
            sinc: s,
            sinc_d1: s1,
            rotor: [h.cos(), half * b[0], half * b[1], half * b[2]],
            translator: [T::one(), m_half * t.x, m_half * t.y, m_half * t.z],
        }
    }

    /// The screw correction `C` (the `e∞` part added to `T R`).
    fn screw_correction(&self) -> Vector3<T> {
        let (t, w) = (&self.t, &self.omega);
        (t * self.phi2 - w * t.dot(w)) * (self.sinc_d1 * lit(0.125)) - w.cross(t) * (self.sinc * lit(0.25))
    }
}

/// `T R` plus `C e∞` as motor coefficients `[1, e12, e13, e23, e1∞, e2∞, e3∞, e123∞]`.
fn with_infinity_part<T: Scalar>(mut m: [T; 8], c: &Vector3<T>) -> [T; 8] {
    m[4] += c.x;
    m[5] += c.y;
    m[6] += c.z;
    m
}

/// `M = exp(-½ B)` under `convention`.
pub fn exp<T: Scalar>(g: &Generator<T>, convention: LogConvention) -> Motor<T> {
    let p = Parts::of(g);
    let tr = translator_gp_rotor(&p.translator, &p.rotor);
    match convention {
        LogConvention::Decoupled => Motor { c: tr },
        LogConvention::Screw => Motor { c: with_infinity_part(tr, &p.screw_correction()) },
    }
}

/// `M = exp(-½ B)` and `∂M/∂B` (8 x 6, motor coefficients by generator coefficients).
pub fn exp_with_jacobian<T: Scalar>(g: &Generator<T>, convention: LogConvention) -> (Motor<T>, ExpJacobian<T>) {
    let p = Parts::of(g);
    let tr = translator_gp_rotor(&p.translator, &p.rotor);
    let mut jac = ExpJacobian::<T>::zeros();
    let (quarter, eighth) = (lit::<T>(0.25), lit::<T>(0.125));
    // ∂R/∂b_j = -¼ sinc(h) b_j - ⅛ sinc_d1(h) b_j Φ - ½ sinc(h) E_j (∂h/∂b_j = b_j / 4h), and
    // ∂(T R)/∂b_j = T ∂R/∂b_j.
    for j in 0..3 {
        let mut dr = [-quarter * p.sinc * p.b[j], T::zero(), T::zero(), T::zero()];
        for k in 0..3 {
            dr[1 + k] = -eighth * p.sinc_d1 * p.b[j] * p.b[k];
        }
        dr[1 + j] -= lit::<T>(0.5) * p.sinc;
        let column = translator_gp_rotor(&p.translator, &dr);
        for (i, x) in column.iter().enumerate() {
            jac[(i, j)] = *x;
        }
    }
    // ∂(T R)/∂t_k = (-½ e_k e∞) R.
    for k in 0..3 {
        let mut dt = [T::zero(); 4];
        dt[1 + k] = lit(-0.5);
        let column = translator_gp_rotor(&dt, &p.rotor);
        for (i, x) in column.iter().enumerate() {
            jac[(i, 3 + k)] = *x;
        }
    }
    if convention == LogConvention::Decoupled {
        return (Motor { c: tr }, jac);
    }
    // The screw correction C(b, t), linear in t.
    let (t, w) = (&p.t, &p.omega);
    let tw = t.dot(w);
    let h = cdts_algebra::scalar::sqrt_or_zero(p.phi2) * lit(0.5);
    let s2 = sinc_d2(h);
    // ∂ω/∂(b12, b13, b23): the columns of ω = (b23, -b13, b12).
    let dw = [Vector3::z(), -Vector3::y(), Vector3::x()];
    for j in 0..3 {
        let bj = p.b[j];
        let dc = (t * p.phi2 - w * tw) * (eighth * quarter * s2 * bj)
            + (t * (lit::<T>(2.0) * bj) - w * t.dot(&dw[j]) - dw[j] * tw) * (eighth * p.sinc_d1)
            - w.cross(t) * (quarter * quarter * p.sinc_d1 * bj)
            - dw[j].cross(t) * (quarter * p.sinc);
        for i in 0..3 {
            jac[(4 + i, j)] += dc[i];
        }
    }
    for k in 0..3 {
        let mut e = Vector3::zeros();
        e[k] = T::one();
        let dc = (e * p.phi2 - w * w[k]) * (eighth * p.sinc_d1) - w.cross(&e) * (quarter * p.sinc);
        for i in 0..3 {
            jac[(4 + i, 3 + k)] += dc[i];
        }
    }
    (Motor { c: with_infinity_part(tr, &p.screw_correction()) }, jac)
}
