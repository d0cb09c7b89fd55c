//! The exponential and logarithm of PGA motors in PGA's own terms, with their Jacobians.
//!
//! A bivector `B = Bᴱ + Bᴵ` splits into a Euclidean line through the origin
//! `Bᴱ = b12 e12 + b13 e13 + b23 e23` and an ideal line `Bᴵ = b01 e01 + b02 e02 + b03 e03`. With the
//! pseudoscalar `I = e0123` (`I² = 0`, commuting with the even subalgebra), `B² = -u² + w I` with
//! `u = |Bᴱ|` and `w I = 2 Bᴱ ∧ Bᴵ`, `w = 2(b23 b01 - b13 b02 + b12 b03)`: `B` squares to a dual
//! number, and the closed forms of De Keninck and Roelfs ("Normalization, square roots, and the
//! exponential and logarithmic maps in geometric algebras of less than 6D", 2022) follow by
//! evaluating `cos` and `sinc` at the dual angle `√(-B²) = u - (w / 2u) I`:
//!
//! - **screw**: `exp B = cos u + sinc(u) B + ½ w (sinc(u) I - sinc_d1(u) I Bᴱ)`, with
//!   `sinc_d1(u) = sinc'(u)/u` (no division by `u`: exact at zero rotation);
//! - **decoupled**: `exp B = (1 + Bᴵ) R`, `R = cos u + sinc(u) Bᴱ` (translate after rotating);
//! - **logs**: `Bᴱ = atan2(|r|, s)/|r| · r` from the rotor part `s + r`; decoupled
//!   `Bᴵ = ⟨M R̃⟩_{e0k}`; screw `Bᴵ = Q / sinc u + P sinc_d1(u) I Bᴱ / sinc² u` from the ideal
//!   coefficients `Q` and the pseudoscalar coefficient `P` of `M` (the screw exp read backwards).
//!
//! The Jacobians are the derivatives of these closed forms, checked against central differences
//! and the canonical chart (`pga/tests/native_exp_log.rs`).

use crate::generated::{motor_gp_rotor_to_translation, translator_gp_rotor};
use crate::motor::Motor;
use cdts_algebra::rotor::{rotor_part_reverse, translation_times_rotor_reverse, RotorLog};
use cdts_algebra::series::{sinc, sinc_d1, sinc_d2};
use cdts_algebra::{lit, ExpJacobian, Generator, LogConvention, LogJacobian, Scalar};
use nalgebra::{Matrix3, Vector3};

/// `w = 2(b23 b01 - b13 b02 + b12 b03)`: `B² = -u² + w I`.
fn dual_part<T: Scalar>(e: &Vector3<T>, i: &Vector3<T>) -> T {
    (e.z * i.x - e.y * i.y + e.x * i.z) * lit::<T>(2.0)
}

/// `∂w/∂Bᴱ` (as `(b12, b13, b23)`) and `∂w/∂Bᴵ` (as `(b01, b02, b03)`).
fn dual_part_gradients<T: Scalar>(e: &Vector3<T>, i: &Vector3<T>) -> (Vector3<T>, Vector3<T>) {
    let two = lit::<T>(2.0);
    (Vector3::new(i.z, -i.y, i.x) * two, Vector3::new(e.z, -e.y, e.x) * two)
}

/// The ideal coefficients of `I Bᴱ`: `e0123 e23 = -e01`, `e0123 e13 = e02`, `e0123 e12 = -e03`.
fn ideal_dual<T: Scalar>(e: &Vector3<T>) -> Vector3<T> {
    Vector3::new(-e.z, e.y, -e.x)
}

/// `∂(I Bᴱ)/∂(b12, b13, b23)`.
fn ideal_dual_jacobian<T: Scalar>() -> Matrix3<T> {
    let (o, z) = (T::one(), T::zero());
    Matrix3::new(z, z, -o, z, o, z, -o, z, z)
}

fn split<T: Scalar>(g: &Generator<T>) -> (Vector3<T>, Vector3<T>) {
    (Vector3::new(g[0], g[1], g[2]), Vector3::new(g[3], g[4], g[5]))
}

/// `M = exp(B)` under `convention`.
pub fn exp<T: Scalar>(g: &Generator<T>, convention: LogConvention) -> Motor<T> {
    let (e, i) = split(g);
    let u = cdts_algebra::scalar::norm(&e);
    let (s, s1) = (sinc(u), sinc_d1(u));
    match convention {
        LogConvention::Decoupled => {
            let rotor = [u.cos(), s * e.x, s * e.y, s * e.z];
            Motor { c: translator_gp_rotor(&[T::one(), i.x, i.y, i.z], &rotor) }
        }
        LogConvention::Screw => {
            let half_w = dual_part(&e, &i) * lit::<T>(0.5);
            let q = i * s - ideal_dual(&e) * (half_w * s1);
            Motor { c: [u.cos(), s * e.x, s * e.y, s * e.z, q.x, q.y, q.z, half_w * s] }
        }
    }
}

/// `M = exp(B)` and `∂M/∂B` (8 x 6).
pub fn exp_with_jacobian<T: Scalar>(g: &Generator<T>, convention: LogConvention) -> (Motor<T>, ExpJacobian<T>) {
    let (e, i) = split(g);
    let u = cdts_algebra::scalar::norm(&e);
    let (s, s1) = (sinc(u), sinc_d1(u));
    let mut jac = ExpJacobian::<T>::zeros();
    // The rotor part: ∂cos u/∂Bᴱ = -sinc Bᴱ, ∂(sinc Bᴱ)/∂Bᴱ = sinc I + sinc_d1 Bᴱ Bᴱᵀ.
    let d_rot = Matrix3::identity() * s + e * e.transpose() * s1;
    let rotor = [u.cos(), s * e.x, s * e.y, s * e.z];
    match convention {
        LogConvention::Decoupled => {
            let translator = [T::one(), i.x, i.y, i.z];
            for j in 0..3 {
                let mut dr = [-s * e[j], T::zero(), T::zero(), T::zero()];
                for k in 0..3 {
                    dr[1 + k] = d_rot[(k, j)];
                }
                let column = translator_gp_rotor(&translator, &dr);
                jac.fixed_view_mut::<8, 1>(0, j).copy_from_slice(&column);
                let mut dt = [T::zero(); 4];
                dt[1 + j] = T::one();
                let column = translator_gp_rotor(&dt, &rotor);
                jac.fixed_view_mut::<8, 1>(0, 3 + j).copy_from_slice(&column);
            }
            (Motor { c: translator_gp_rotor(&translator, &rotor) }, jac)
        }
        LogConvention::Screw => {
            let s2 = sinc_d2(u);
            let half = lit::<T>(0.5);
            let half_w = dual_part(&e, &i) * half;
            let (dw_de, dw_di) = dual_part_gradients(&e, &i);
            let (id, id_jac) = (ideal_dual(&e), ideal_dual_jacobian::<T>());
            for j in 0..3 {
                jac[(0, j)] = -s * e[j];
                for k in 0..3 {
                    jac[(1 + k, j)] = d_rot[(k, j)];
                }
                // Q = sinc Bᴵ - ½w sinc_d1 I Bᴱ.
                let dq_de = i * (s1 * e[j])
                    - id * (half * dw_de[j] * s1 + half_w * s2 * e[j])
                    - id_jac.column(j) * (half_w * s1);
                let dq_di = -id * (half * dw_di[j] * s1);
                for k in 0..3 {
                    jac[(4 + k, j)] = dq_de[k];
                    jac[(4 + k, 3 + j)] = dq_di[k] + if k == j { s } else { T::zero() };
                }
                // P = ½w sinc.
                jac[(7, j)] = half * dw_de[j] * s + half_w * s1 * e[j];
                jac[(7, 3 + j)] = half * dw_di[j] * s;
            }
            let q = i * s - id * (half_w * s1);
            (Motor { c: [rotor[0], rotor[1], rotor[2], rotor[3], q.x, q.y, q.z, half_w * s] }, jac)
        }
    }
}

fn ideal<T: Scalar>(c: &[T; 8]) -> Vector3<T> {
    Vector3::new(c[4], c[5], c[6])
}

/// The screw log's ideal part `Bᴵ = Q f + P g I Bᴱ` with `f = 1/sinc u`, `g = sinc_d1 u / sinc² u`.
fn screw_ideal<T: Scalar>(c: &[T; 8], e: &Vector3<T>, f: T, g: T) -> Vector3<T> {
    ideal(c) * f + ideal_dual(e) * (c[7] * g)
}

/// The rotor part's log: `Bᴱ`, from the first four coefficients.
fn rotor_log<T: Scalar>(c: &[T; 8]) -> RotorLog<T> {
    RotorLog::of(c[0], Vector3::new(c[1], c[2], c[3]))
}

/// `log M` as `[b12, b13, b23, b01, b02, b03]`, without checks (a finite motor that is not a full
/// turn; off the unit manifold, the formulas' extension).
pub fn log<T: Scalar>(m: &Motor<T>, convention: LogConvention) -> Generator<T> {
    let r = rotor_log(&m.c);
    let e = r.value();
    let i = match convention {
        LogConvention::Decoupled => Vector3::from(motor_gp_rotor_to_translation(&m.c, &rotor_part_reverse(&m.c))),
        LogConvention::Screw => {
            let (s, s1) = (sinc(r.half_angle), sinc_d1(r.half_angle));
            screw_ideal(&m.c, &e, T::one() / s, s1 / (s * s))
        }
    };
    Generator::from([e.x, e.y, e.z, i.x, i.y, i.z])
}

/// `log M` and its 6 x 8 Jacobian, without checks (see [`log`]).
pub fn log_with_jacobian<T: Scalar>(m: &Motor<T>, convention: LogConvention) -> (Generator<T>, LogJacobian<T>) {
    let c = &m.c;
    let r = rotor_log(c);
    let (e, de) = (r.value(), r.jacobian());
    let mut jac = LogJacobian::<T>::zeros();
    jac.fixed_view_mut::<3, 4>(0, 0).copy_from(&de);
    let i = match convention {
        LogConvention::Decoupled => {
            let (t, dt) = translation_times_rotor_reverse(c, motor_gp_rotor_to_translation);
            jac.fixed_view_mut::<3, 8>(3, 0).copy_from(&dt);
            Vector3::from(t)
        }
        LogConvention::Screw => {
            let u = r.half_angle;
            let (s, s1, s2) = (sinc(u), sinc_d1(u), sinc_d2(u));
            let (q, p) = (ideal(c), c[7]);
            let id = ideal_dual(&e);
            // Bᴵ = Q f + P g I Bᴱ with f = 1/sinc u, g = sinc_d1 u / sinc² u; f' = u F, g' = u G.
            let (f, g) = (T::one() / s, s1 / (s * s));
            let big_f = -s1 / (s * s);
            let big_g = (s2 * s - lit::<T>(2.0) * s1 * s1) / (s * s * s);
            jac.fixed_view_mut::<3, 3>(3, 4).copy_from(&(Matrix3::identity() * f));
            jac.fixed_view_mut::<3, 1>(3, 7).copy_from(&(id * g));
            // Through Bᴱ (in I Bᴱ) and through u: u ∂u/∂s = -p|r|²/(s²+|r|²), u ∂u/∂r = p s r/(s²+|r|²).
            let through_e = ideal_dual_jacobian::<T>() * de * (p * g);
            let k = q * big_f + id * (p * big_g);
            let (udu_ds, udu_dr) = r.half_angle_rates();
            for row in 0..3 {
                jac[(3 + row, 0)] = through_e[(row, 0)] + k[row] * udu_ds;
                for col in 0..3 {
                    jac[(3 + row, 1 + col)] = through_e[(row, 1 + col)] + k[row] * udu_dr[col];
                }
            }
            screw_ideal(c, &e, f, g)
        }
    };
    (Generator::from([e.x, e.y, e.z, i.x, i.y, i.z]), jac)
}
