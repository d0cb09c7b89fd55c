//! The exponential and logarithm of rigid motions and their Jacobians, written once, on the
//! canonical chart: a motor is the unit dual quaternion `x = r + ε d` with coefficients
//! `[r_w, r_x, r_y, r_z, d_w, d_x, d_y, d_z]` (DQ Robotics' `vec8`), and a generator is the pure
//! dual quaternion `a + ε b` with coefficients `[a_x, a_y, a_z, b_x, b_y, b_z]` (DQ Robotics'
//! `log`). A rotation by θ about the unit axis n has `a = ½θn`; a translation t has `b = ½t`
//! under the decoupled convention.
//!
//! With `α = |a|`, `r = exp(a) = cos α + sinc(α) a` and its 4x3 Jacobian
//! `E(a) = [-sinc(α) aᵀ; sinc(α) I + sinc_d1(α) a aᵀ]`, the two conventions are
//! - **decoupled**: `exp(a + εb) = r + ε b r`: translate by `t = 2b` after rotating;
//! - **screw**: `exp(a + εb) = r + ε E(a) b`, the true exponential of the dual quaternion
//!   (`exp(a + εb) = exp(a) + ε Dexp(a)[b]` since `ε² = 0`), whose square root squares back.
//!
//! The logarithm inverts each on unit motors. Off the unit manifold it is extended by the same
//! formulas (`a = atan2(|v|, w) v/|v|`, `b` from `vec(d r*)`), and the 6x8 Jacobians are the
//! exact derivatives of that extension; along the manifold (the only directions a chain rule
//! ever feeds them) every extension agrees.
//!
//! ```
//! use cdts_algebra::canonical::{exp, log_unchecked};
//! use cdts_algebra::LogConvention;
//! use nalgebra::SVector;
//!
//! // A quarter turn about z and a translation, as the generator [½θn; ½t].
//! let g = SVector::<f64, 6>::from([0.0, 0.0, std::f64::consts::FRAC_PI_4, 0.5, 1.0, 1.5]);
//! for convention in LogConvention::ALL {
//!     let x = exp(&g, convention);
//!     assert!((log_unchecked(&x, convention) - g).norm() < 1e-15);
//! }
//! ```

use crate::error::AlgebraError;
use crate::scalar::{lit, Scalar};
use crate::series::{atan_terms, cot_term, cot_term_d1, sinc, sinc_d1, sinc_d2};
use nalgebra::{Matrix3, Matrix4x3, SMatrix, SVector, Vector3, Vector4};

/// How a 6-D generator is turned into a motor (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LogConvention {
    /// `exp(b, t) = T(t) R(b)`: rotation log plus translation. What DQ Robotics' `log/exp/pow`
    /// and gafro's `Motor::log/exp` compute; the CDTS absolute frame then lies at the midpoint
    /// of the two end effectors, but `(x^½)² ≠ x` in general.
    Decoupled,
    /// The true exponential map of the motor group: `(x^½)² = x` exactly; the absolute frame
    /// lies on the screw motion between the hands.
    Screw,
}

impl LogConvention {
    /// Both conventions, for tests and comparisons.
    pub const ALL: [LogConvention; 2] = [LogConvention::Decoupled, LogConvention::Screw];

    /// The lower-case name used on the command line and in JSON (`decoupled`, `screw`).
    pub fn name(self) -> &'static str {
        match self {
            LogConvention::Decoupled => "decoupled",
            LogConvention::Screw => "screw",
        }
    }
}

/// `+1` or `-1`: the sign that puts the canonical motor `x` in the identity's hemisphere (rotation
/// angle in `[0, π]`; see [`crate::RigidMotion::hemisphere`]). The scalar part decides; on the
/// equator the first non-zero rotation coefficient does, so that `x` and `-x` always get
/// opposite signs.
#[inline]
pub fn hemisphere<T: Scalar>(x: &SVector<T, 8>) -> T {
    let zero = T::zero();
    let decisive = [x[0], x[1], x[2]].into_iter().find(|c| *c != zero).unwrap_or(x[3]);
    if decisive < zero {
        -T::one()
    } else {
        T::one()
    }
}

/// Tolerance of the unit check of [`check_loggable`] in `f64` (and any scalar at least as
/// precise): `| |r|² - 1 |` and `|r·d|` must not exceed it.
pub const UNIT_TOLERANCE: f64 = 1e-6;

/// The unit check's tolerance in the scalar `T`: [`UNIT_TOLERANCE`], or a thousand units of
/// `T`'s rounding where that is coarser (`f32`: 1.2e-4), so that a motor composed to working
/// precision passes in every scalar (a 7-joint `f32` chain drifts past 1e-6).
pub fn unit_tolerance<T: Scalar>() -> f64 {
    UNIT_TOLERANCE.max(1e3 * crate::to_f64(T::default_epsilon()))
}

/// The rotation and dual parts `(r, d)` of `x = r + ε d`.
#[inline(always)]
pub(crate) fn quat_split<T: Scalar>(x: &SVector<T, 8>) -> (Vector4<T>, Vector4<T>) {
    (Vector4::new(x[0], x[1], x[2], x[3]), Vector4::new(x[4], x[5], x[6], x[7]))
}

#[inline(always)]
fn join<T: Scalar>(r: &Vector4<T>, d: &Vector4<T>) -> SVector<T, 8> {
    SVector::<T, 8>::from([r[0], r[1], r[2], r[3], d[0], d[1], d[2], d[3]])
}

#[inline(always)]
fn skew<T: Scalar>(v: &Vector3<T>) -> Matrix3<T> {
    Matrix3::new(T::zero(), -v.z, v.y, v.z, T::zero(), -v.x, -v.y, v.x, T::zero())
}

/// Hamilton product of quaternions `[w, x, y, z]` ([`crate::quaternion::hamilton`]).
#[inline(always)]
pub fn quat_mul<T: Scalar>(p: &Vector4<T>, q: &Vector4<T>) -> Vector4<T> {
    Vector4::from(crate::quaternion::hamilton(&[p[0], p[1], p[2], p[3]], &[q[0], q[1], q[2], q[3]]))
}

/// The product of the pure quaternion `b` with `q` ([`crate::quaternion::pure_hamilton`]).
#[inline(always)]
fn pure_mul<T: Scalar>(b: &Vector3<T>, q: &Vector4<T>) -> Vector4<T> {
    Vector4::from(crate::quaternion::pure_hamilton(&[b.x, b.y, b.z], &[q[0], q[1], q[2], q[3]]))
}

/// `vec(d r*)`: for a unit motor, half the translation (decoupled reading).
#[inline(always)]
fn half_translation<T: Scalar>(r: &Vector4<T>, d: &Vector4<T>) -> Vector3<T> {
    let v = Vector3::new(r[1], r[2], r[3]);
    let dv = Vector3::new(d[1], d[2], d[3]);
    dv * r[0] - v * d[0] + v.cross(&dv)
}

struct QuatExp<T: Scalar> {
    r: Vector4<T>,
    sinc: T,
    sinc_d1: T,
    alpha: T,
}

#[inline(always)]
fn quat_exp<T: Scalar>(a: &Vector3<T>) -> QuatExp<T> {
    let alpha = crate::scalar::norm(a);
    let s = sinc(alpha);
    QuatExp { r: Vector4::new(alpha.cos(), s * a.x, s * a.y, s * a.z), sinc: s, sinc_d1: sinc_d1(alpha), alpha }
}

/// `E(a) = ∂exp(a)/∂a` (4x3).
#[inline(always)]
fn quat_exp_jacobian<T: Scalar>(a: &Vector3<T>, e: &QuatExp<T>) -> Matrix4x3<T> {
    let mut m = Matrix4x3::zeros();
    let lower = Matrix3::identity() * e.sinc + a * a.transpose() * e.sinc_d1;
    for j in 0..3 {
        m[(0, j)] = -e.sinc * a[j];
        for i in 0..3 {
            m[(i + 1, j)] = lower[(i, j)];
        }
    }
    m
}

/// The motor `exp(g)` in canonical coordinates.
#[inline]
pub fn exp<T: Scalar>(g: &SVector<T, 6>, convention: LogConvention) -> SVector<T, 8> {
    let a = Vector3::new(g[0], g[1], g[2]);
    let b = Vector3::new(g[3], g[4], g[5]);
    let e = quat_exp(&a);
    let d = match convention {
        LogConvention::Decoupled => pure_mul(&b, &e.r),
        LogConvention::Screw => {
            let ab = a.dot(&b);
            let v = b * e.sinc + a * (e.sinc_d1 * ab);
            Vector4::new(-e.sinc * ab, v.x, v.y, v.z)
        }
    };
    join(&e.r, &d)
}

/// The motor `exp(g)` and its 8x6 Jacobian `∂exp/∂g`, in canonical coordinates.
pub fn exp_with_jacobian<T: Scalar>(g: &SVector<T, 6>, convention: LogConvention) -> (SVector<T, 8>, SMatrix<T, 8, 6>) {
    let a = Vector3::new(g[0], g[1], g[2]);
    let b = Vector3::new(g[3], g[4], g[5]);
    let e = quat_exp(&a);
    let er = quat_exp_jacobian(&a, &e);
    let mut jac = SMatrix::<T, 8, 6>::zeros();
    jac.fixed_view_mut::<4, 3>(0, 0).copy_from(&er);
    let d = match convention {
        LogConvention::Decoupled => {
            // d = b r: ∂d/∂b = [-r_vᵀ; r_w I - [r_v]×], ∂d/∂a = L(b) E(a).
            let rv = Vector3::new(e.r[1], e.r[2], e.r[3]);
            let dd_db_lower = Matrix3::identity() * e.r[0] - skew(&rv);
            let mut left_b = nalgebra::Matrix4::<T>::zeros();
            for i in 0..3 {
                left_b[(0, i + 1)] = -b[i];
                left_b[(i + 1, 0)] = b[i];
            }
            left_b.fixed_view_mut::<3, 3>(1, 1).copy_from(&skew(&b));
            jac.fixed_view_mut::<4, 3>(4, 0).copy_from(&(left_b * er));
            for j in 0..3 {
                jac[(4, 3 + j)] = -rv[j];
                for i in 0..3 {
                    jac[(5 + i, 3 + j)] = dd_db_lower[(i, j)];
                }
            }
            pure_mul(&b, &e.r)
        }
        LogConvention::Screw => {
            // d = E(a) b: ∂d/∂b = E(a); ∂d/∂a from differentiating sinc and sinc_d1 (sinc_d2).
            let ab = a.dot(&b);
            let c1 = e.sinc_d1;
            let c2 = sinc_d2(e.alpha);
            let dw_da = -(b * e.sinc + a * (c1 * ab));
            let dv_da =
                (b * a.transpose() + a * b.transpose() + Matrix3::identity() * ab) * c1 + a * a.transpose() * (c2 * ab);
            jac.fixed_view_mut::<4, 3>(4, 3).copy_from(&er);
            for j in 0..3 {
                jac[(4, j)] = dw_da[j];
                for i in 0..3 {
                    jac[(5 + i, j)] = dv_da[(i, j)];
                }
            }
            let v = b * e.sinc + a * (c1 * ab);
            Vector4::new(-e.sinc * ab, v.x, v.y, v.z)
        }
    };
    (join(&e.r, &d), jac)
}

/// Checks that `x` is finite and a unit motor within [`unit_tolerance`], and that its rotation
/// is not a full turn (where the logarithm is not unique).
pub fn check_loggable<T: Scalar>(x: &SVector<T, 8>, operation: &'static str) -> Result<(), AlgebraError> {
    if x.iter().any(|xi| !xi.is_finite()) {
        return Err(AlgebraError::NonFinite { operation });
    }
    let (r, d) = quat_split(x);
    let deviation = (r.norm_squared() - T::one()).abs().max(r.dot(&d).abs());
    let tolerance = unit_tolerance::<T>();
    if deviation > lit::<T>(tolerance) {
        let deviation = deviation.to_subset().unwrap_or(f64::NAN);
        return Err(AlgebraError::NotUnit { operation, deviation, tolerance });
    }
    let n = crate::scalar::norm(&Vector3::new(r[1], r[2], r[3]));
    if r[0] < T::zero() && n <= lit::<T>(1e-12) * (-r[0]) {
        return Err(AlgebraError::FullTurn { operation });
    }
    Ok(())
}

/// The generator `log(x)` in canonical coordinates, without checks: `x` must be finite and
/// not a full turn (see [`check_loggable`]); off the unit manifold the formula's extension is
/// returned.
#[inline]
pub fn log_unchecked<T: Scalar>(x: &SVector<T, 8>, convention: LogConvention) -> SVector<T, 6> {
    let (r, d) = quat_split(x);
    let v = Vector3::new(r[1], r[2], r[3]);
    let (p, _) = atan_terms(r[0], crate::scalar::norm(&v));
    let a = v * p;
    let u = half_translation(&r, &d);
    let b = match convention {
        LogConvention::Decoupled => u,
        LogConvention::Screw => {
            let axu = a.cross(&u);
            u - axu + a.cross(&axu) * cot_term(crate::scalar::norm(&a))
        }
    };
    SVector::<T, 6>::from([a.x, a.y, a.z, b.x, b.y, b.z])
}

/// The generator `log(x)` and its 6x8 Jacobian `∂log/∂x`, in canonical coordinates, without
/// checks (see [`log_unchecked`]).
pub fn log_with_jacobian_unchecked<T: Scalar>(
    x: &SVector<T, 8>,
    convention: LogConvention,
) -> (SVector<T, 6>, SMatrix<T, 6, 8>) {
    let (r, d) = quat_split(x);
    let w = r[0];
    let v = Vector3::new(r[1], r[2], r[3]);
    let n = crate::scalar::norm(&v);
    let (p, q) = atan_terms(w, n);
    let a = v * p;
    // ∂a/∂[w, v]
    let da_dw = -v / (w * w + n * n);
    let da_dv = Matrix3::identity() * p + v * v.transpose() * q;
    // u = vec(d r*) = w d_v - d_w v + v × d_v
    let dv = Vector3::new(d[1], d[2], d[3]);
    let u = half_translation(&r, &d);
    let du_dw = dv;
    let du_dv = -(Matrix3::identity() * d[0]) - skew(&dv);
    let du_ddw = -v;
    let du_ddv = Matrix3::identity() * w + skew(&v);

    let mut jac = SMatrix::<T, 6, 8>::zeros();
    for i in 0..3 {
        jac[(i, 0)] = da_dw[i];
        for j in 0..3 {
            jac[(i, 1 + j)] = da_dv[(i, j)];
        }
    }
    // ∂u/∂x as a 3x8 block.
    let mut du = SMatrix::<T, 3, 8>::zeros();
    for i in 0..3 {
        du[(i, 0)] = du_dw[i];
        du[(i, 4)] = du_ddw[i];
        for j in 0..3 {
            du[(i, 1 + j)] = du_dv[(i, j)];
            du[(i, 5 + j)] = du_ddv[(i, j)];
        }
    }
    let b = match convention {
        LogConvention::Decoupled => {
            jac.fixed_view_mut::<3, 8>(3, 0).copy_from(&du);
            u
        }
        LogConvention::Screw => {
            // b = V⁻¹(a) u = u - a×u + F(α) a×(a×u), α = |a|.
            let alpha = crate::scalar::norm(&a);
            let f = cot_term(alpha);
            let g = cot_term_d1(alpha);
            let ka = skew(&a);
            let axu = a.cross(&u);
            let axaxu = a.cross(&axu);
            let db_du = Matrix3::identity() - ka + ka * ka * f;
            let db_da = skew(&u)
                + (Matrix3::identity() * a.dot(&u) + a * u.transpose() - u * a.transpose() * lit::<T>(2.0)) * f
                + axaxu * a.transpose() * g;
            let da = jac.fixed_view::<3, 8>(0, 0).into_owned();
            jac.fixed_view_mut::<3, 8>(3, 0).copy_from(&(db_du * du + db_da * da));
            u - axu + axaxu * f
        }
    };
    (SVector::<T, 6>::from([a.x, a.y, a.z, b.x, b.y, b.z]), jac)
}

/// Rotation quaternion and translation of a canonical motor (`t = 2 vec(d r*)`).
#[inline]
pub fn rotation_translation<T: Scalar>(x: &SVector<T, 8>) -> (Vector4<T>, Vector3<T>) {
    let (r, d) = quat_split(x);
    (r, half_translation(&r, &d) * lit::<T>(2.0))
}

/// The canonical motor of rotation quaternion `r = [w, x, y, z]` followed by translation `t`:
/// `r + ε ½ t r`.
#[inline]
pub fn from_rotation_translation<T: Scalar>(r: &Vector4<T>, t: &Vector3<T>) -> SVector<T, 8> {
    join(r, &pure_mul(&(t * lit::<T>(0.5)), r))
}

/// Rotation matrix of a unit quaternion `[w, x, y, z]`.
#[inline]
pub fn rotation_matrix<T: Scalar>(r: &Vector4<T>) -> Matrix3<T> {
    let (w, x, y, z) = (r[0], r[1], r[2], r[3]);
    let two = lit::<T>(2.0);
    Matrix3::new(
        T::one() - two * (y * y + z * z),
        two * (x * y - w * z),
        two * (x * z + w * y),
        two * (x * y + w * z),
        T::one() - two * (x * x + z * z),
        two * (y * z - w * x),
        two * (x * z - w * y),
        two * (y * z + w * x),
        T::one() - two * (x * x + y * y),
    )
}
