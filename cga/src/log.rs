//! The logarithm of a CGA motor in its own terms, and its Jacobian: the inverse of
//! [`crate::exp`], read off the blades.
//!
//! A unit motor `M = [s, β, m, m₁₂₃]` (coefficients on `1`; `e12, e13, e23`; `e1∞, e2∞, e3∞`;
//! `e123∞`) has the rotor `R = s + β` as its even Euclidean part, `R = exp(-½ Φ)`. With
//! `h = atan2(|β|, s)` (half the rotation angle) the rotation generator is `Φ = -2 (h/|β|) β`
//! (as gafro's `Rotor::log`, with `atan2` instead of `acos` so that small angles keep their
//! digits). The translation part of the generator `B = Φ + t e∞`:
//!
//! - **decoupled** (`M = T R`): the translator is `T = M R̃ = 1 - ½ t e∞`, so `t = -2 ⟨M R̃⟩_{e∞}`
//!   (gafro's `Motor::log`);
//! - **screw**: [`crate::exp`] gives `M = R + X∥ R + sinc(h) X⊥` with `X = -½ t e∞` split along
//!   and across the rotation axis `n`. Along the axis, `X∥ R` has the vector part
//!   `-½ cos(h) (t·n) n e∞` and the trivector part `∓½ sin(h) (t·n) e123∞`; across it,
//!   `sinc(h) X⊥` is a vector. Reading both back, with `ω = (b23, -b13, b12) = φ n`,
//!   `t = -2 [m / sinc h + ¼ G(h) ω (ω·m) - ½ sinc(h) m₁₂₃ ω]`, `G(h) = (cos h - h/sin h)/h²`
//!   ([`cdts_algebra::series::secant_term`]): the along-axis part comes from `m` where `cos h`
//!   is large and from `m₁₂₃` where `sin h` is, so it stays exact up to the half turn.
//!
//! The Jacobians are the derivatives of these closed forms (checked against central differences
//! and against the canonical chart's formulas in `cga/tests/native_log.rs`).

use crate::generated::motor_gp_rotor_to_translation;
use crate::motor::Motor;
use cdts_algebra::rotor::{rotor_part_reverse, translation_times_rotor_reverse, RotorLog};
use cdts_algebra::series::{secant_term, secant_term_d1, sinc, sinc_d1};
use cdts_algebra::{lit, Generator, LogConvention, LogJacobian, Scalar};
use nalgebra::{Matrix3, SMatrix, Vector3};

/// The rotation part of the logarithm: `(b12, b13, b23) = -2 p β` from the rotor log `p β`.
struct RotationLog<T: Scalar> {
    rotor: RotorLog<T>,
    /// `(b12, b13, b23)`.
    b: Vector3<T>,
    /// Half the rotation angle.
    h: T,
}

impl<T: Scalar> RotationLog<T> {
    fn of(c: &[T; 8]) -> Self {
        let rotor = RotorLog::of(c[0], Vector3::new(c[1], c[2], c[3]));
        RotationLog { b: rotor.value() * lit::<T>(-2.0), h: rotor.half_angle, rotor }
    }

    /// `ω = (b23, -b13, b12)`, the rotation axis scaled by the angle.
    fn omega(&self) -> Vector3<T> {
        Vector3::new(self.b.z, -self.b.y, self.b.x)
    }

    /// `∂(b12, b13, b23)/∂(s, β)` as a 3 x 4 matrix.
    fn jacobian(&self) -> SMatrix<T, 3, 4> {
        self.rotor.jacobian() * lit::<T>(-2.0)
    }
}

/// The `e1∞, e2∞, e3∞` coefficients.
fn infinity_part<T: Scalar>(c: &[T; 8]) -> Vector3<T> {
    Vector3::new(c[4], c[5], c[6])
}

/// The decoupled translation `t = -2 ⟨M R̃⟩_{e∞}`.
pub(crate) fn decoupled_translation<T: Scalar>(c: &[T; 8]) -> Vector3<T> {
    Vector3::from(motor_gp_rotor_to_translation(c, &rotor_part_reverse(c))) * lit::<T>(-2.0)
}

/// The screw translation `-2 [m / sinc h + ¼ G(h) ω (ω·m) - ½ sinc(h) m₁₂₃ ω]`.
fn screw_translation<T: Scalar>(c: &[T; 8], r: &RotationLog<T>) -> Vector3<T> {
    let (m, w) = (infinity_part(c), r.omega());
    let s = sinc(r.h);
    (m / s + w * (secant_term(r.h) * lit::<T>(0.25) * w.dot(&m)) - w * (lit::<T>(0.5) * s * c[7])) * lit::<T>(-2.0)
}

/// `log M` as the generator `[b12, b13, b23, t1, t2, t3]` of `M = exp(-½ B)`, without checks
/// (a finite motor that is not a full turn; off the unit manifold, the formula's extension).
pub fn log<T: Scalar>(m: &Motor<T>, convention: LogConvention) -> Generator<T> {
    let r = RotationLog::of(&m.c);
    let t = match convention {
        LogConvention::Decoupled => decoupled_translation(&m.c),
        LogConvention::Screw => screw_translation(&m.c, &r),
    };
    Generator::from([r.b.x, r.b.y, r.b.z, t.x, t.y, t.z])
}

/// `log M` and its 6 x 8 Jacobian `∂B/∂M`, without checks (see [`log`]).
pub fn log_with_jacobian<T: Scalar>(m: &Motor<T>, convention: LogConvention) -> (Generator<T>, LogJacobian<T>) {
    let c = &m.c;
    let r = RotationLog::of(c);
    let mut jac = LogJacobian::<T>::zeros();
    let db = r.jacobian();
    jac.fixed_view_mut::<3, 4>(0, 0).copy_from(&db);
    let t = match convention {
        LogConvention::Decoupled => {
            let (t, dt) = translation_times_rotor_reverse(c, motor_gp_rotor_to_translation);
            jac.fixed_view_mut::<3, 8>(3, 0).copy_from(&(dt * lit::<T>(-2.0)));
            Vector3::from(t) * lit::<T>(-2.0)
        }
        LogConvention::Screw => {
            let (mv, w) = (infinity_part(c), r.omega());
            let (s, s1) = (sinc(r.h), sinc_d1(r.h));
            let (g, g1) = (secant_term(r.h), secant_term_d1(r.h));
            let (quarter, half, m2) = (lit::<T>(0.25), lit::<T>(0.5), lit::<T>(-2.0));
            let wm = w.dot(&mv);
            // Direct dependence on m and m₁₂₃.
            let dt_dm = (Matrix3::identity() / s + w * w.transpose() * (quarter * g)) * m2;
            jac.fixed_view_mut::<3, 3>(3, 4).copy_from(&dt_dm);
            jac.fixed_view_mut::<3, 1>(3, 7).copy_from(&(w * s));
            // Through ω (∂ω/∂b is the fixed signed permutation ω = (b23, -b13, b12)).
            let dt_dw = (w * mv.transpose() + Matrix3::identity() * wm) * (quarter * g * m2)
                - Matrix3::identity() * (half * s * c[7] * m2);
            let perm = Matrix3::new(
                T::zero(),
                T::zero(),
                T::one(),
                T::zero(),
                -T::one(),
                T::zero(),
                T::one(),
                T::zero(),
                T::zero(),
            );
            let mut d_rotor = dt_dw * perm * db;
            // Through h: ∂t/∂h = h K with K from sinc' = h sinc_d1 and G' = h G₁, and
            // h ∂h/∂s = -p|β|²/(s²+|β|²), h ∂h/∂β = p s β/(s²+|β|²).
            let k = (-mv * (s1 / (s * s)) + w * (quarter * g1 * wm) - w * (half * s1 * c[7])) * m2;
            let (hdh_ds, hdh_dbeta) = r.rotor.half_angle_rates();
            for i in 0..3 {
                d_rotor[(i, 0)] += k[i] * hdh_ds;
                for j in 0..3 {
                    d_rotor[(i, 1 + j)] += k[i] * hdh_dbeta[j];
                }
            }
            jac.fixed_view_mut::<3, 4>(3, 0).copy_from(&d_rotor);
            screw_translation(c, &r)
        }
    };
    (Generator::from([r.b.x, r.b.y, r.b.z, t.x, t.y, t.z]), jac)
}
