//! The exponential and logarithm of SE(3) on the pose `(q, t)`, with their Jacobians.
//!
//! The generator is `[φ; ρ]`: `φ` the rotation vector (angle `θ = |φ|`), `q = exp(φ/2) =
//! (cos ½θ, sin ½θ φ/θ)`. Under the decoupled convention `t = ρ`; under the screw convention
//! `t = V(φ) ρ` with `V = I + A [φ]× + B [φ]×²`, `A = (1 - cos θ)/θ²`, `B = (θ - sin θ)/θ³` (the
//! SE(3) exponential of the twist `(ρ, φ)`; Barfoot, *State Estimation for Robotics*, §7.1).
//! The logarithm inverts both (`ρ = V⁻¹ t`, `V⁻¹ = I - ½ [φ]× + C [φ]×²`,
//! `C = (1 - ½θ cot ½θ)/θ²`). Below `θ = 0.2` every ratio is its Taylor series.
//!
//! The log's Jacobian is the exp's inverse on the tangent space: `log(exp g) = g` gives
//! `J_log J_exp = I`, and the log reads `q` only through its direction (`q / |q|`), so
//! `J_log (q, 0) = 0`; the two determine `J_log` (a 7 x 7 solve).

use crate::pose::Pose;
use cdts_algebra::{lit, Generator, LogConvention, Scalar};
use nalgebra::{Matrix3, Quaternion, RealField, SMatrix, Vector3};

/// Below this angle the ratios take their series.
const SERIES: f64 = 0.2;

/// The ratios of `θ` the rotation uses: `sin ½θ / θ` and its `(d/dθ)/θ`, with `cos ½θ`.
struct Rotation<T> {
    cos_half: T,
    sin_half: T,
    s: T,
    ds: T,
}

/// The ratios of the screw's translation: `(1 - cos θ)/θ²`, `(θ - sin θ)/θ³` and their
/// `(d/dθ)/θ`.
struct Screw<T> {
    a: T,
    da: T,
    b: T,
    db: T,
}

fn series<T: Scalar>(x: T, coefficients: &[f64]) -> T {
    coefficients.iter().rev().fold(T::zero(), |acc, &c| acc * x + lit::<T>(c))
}

impl<T: Scalar> Rotation<T> {
    fn of(theta: T) -> Self {
        let (sin_half, cos_half) = (theta * lit(0.5)).sin_cos();
        if theta < lit(SERIES) {
            let t2 = theta * theta;
            let s = series(t2, &[0.5, -1.0 / 48.0, 1.0 / 3840.0, -1.0 / 645120.0]);
            let ds = series(t2, &[-1.0 / 24.0, 1.0 / 960.0, -1.0 / 107520.0, 1.0 / 23224320.0]);
            return Rotation { cos_half, sin_half, s, ds };
        }
        let s = sin_half / theta;
        Rotation { cos_half, sin_half, s, ds: (theta * lit(0.5) * cos_half - sin_half) / (theta * theta * theta) }
    }

    /// The screw's ratios from the same half-angle sine and cosine.
    fn screw(&self, theta: T) -> Screw<T> {
        let t2 = theta * theta;
        if theta < lit(SERIES) {
            return Screw {
                a: series(t2, &[0.5, -1.0 / 24.0, 1.0 / 720.0, -1.0 / 40320.0]),
                da: series(t2, &[-1.0 / 12.0, 1.0 / 180.0, -1.0 / 6720.0, 1.0 / 453600.0]),
                b: series(t2, &[1.0 / 6.0, -1.0 / 120.0, 1.0 / 5040.0, -1.0 / 362880.0]),
                db: series(t2, &[-1.0 / 60.0, 1.0 / 1260.0, -1.0 / 60480.0, 1.0 / 4989600.0]),
            };
        }
        // 1 - cos θ = 2 sin² ½θ, sin θ = 2 sin ½θ cos ½θ.
        let two = lit::<T>(2.0);
        let (versine, sin) = (two * self.sin_half * self.sin_half, two * self.sin_half * self.cos_half);
        let (t3, t4) = (t2 * theta, t2 * t2);
        Screw {
            a: versine / t2,
            da: (theta * sin - versine * two) / t4,
            b: (theta - sin) / t3,
            db: (versine * theta - (theta - sin) * lit(3.0)) / (t4 * theta),
        }
    }
}

fn parts<T: Scalar>(g: &Generator<T>) -> (Vector3<T>, Vector3<T>) {
    (Vector3::new(g[0], g[1], g[2]), Vector3::new(g[3], g[4], g[5]))
}

/// `exp([φ; ρ])` under `convention`.
pub(crate) fn exp<T: Scalar>(g: &Generator<T>, convention: LogConvention) -> Pose<T> {
    let (phi, rho) = parts(g);
    let theta = phi.norm();
    let r = Rotation::of(theta);
    let q = Quaternion::from_parts(r.cos_half, phi * r.s);
    let t = match convention {
        LogConvention::Decoupled => rho,
        LogConvention::Screw => {
            let screw = r.screw(theta);
            rho + phi.cross(&rho) * screw.a + phi.cross(&phi.cross(&rho)) * screw.b
        }
    };
    Pose::new(q, t)
}

/// `exp([φ; ρ])` and its 7 x 6 Jacobian.
pub(crate) fn exp_with_jacobian<T: Scalar>(g: &Generator<T>, convention: LogConvention) -> (Pose<T>, SMatrix<T, 7, 6>) {
    let (phi, rho) = parts(g);
    let theta = phi.norm();
    let r = Rotation::of(theta);
    let mut j = SMatrix::<T, 7, 6>::zeros();
    // ∂q/∂φ: w = cos ½θ, v = s φ.
    let dw = -(phi * (r.s * lit(0.5)));
    let dv = Matrix3::identity() * r.s + phi * phi.transpose() * r.ds;
    j.fixed_view_mut::<1, 3>(0, 0).copy_from(&dw.transpose());
    j.fixed_view_mut::<3, 3>(1, 0).copy_from(&dv);
    match convention {
        LogConvention::Decoupled => j.fixed_view_mut::<3, 3>(4, 3).copy_from(&Matrix3::identity()),
        LogConvention::Screw => {
            let r = r.screw(theta);
            let (cross, double) = (phi.cross(&rho), phi.cross(&phi.cross(&rho)));
            let v = Matrix3::identity() + phi.cross_matrix() * r.a + phi.cross_matrix() * phi.cross_matrix() * r.b;
            let two = lit::<T>(2.0);
            let d_double: Matrix3<T> =
                Matrix3::identity() * phi.dot(&rho) + phi * rho.transpose() - rho * phi.transpose() * two;
            let dt: Matrix3<T> = cross * phi.transpose() * r.da - rho.cross_matrix() * r.a
                + double * phi.transpose() * r.db
                + d_double * r.b;
            j.fixed_view_mut::<3, 3>(4, 0).copy_from(&dt);
            j.fixed_view_mut::<3, 3>(4, 3).copy_from(&v);
        }
    }
    (exp(g, convention), j)
}

/// `(1 - ½θ cot ½θ)/θ²`.
fn inverse_ratio<T: Scalar>(theta: T) -> T {
    if theta < lit(SERIES) {
        return series(theta * theta, &[1.0 / 12.0, 1.0 / 720.0, 1.0 / 30240.0, 1.0 / 1209600.0]);
    }
    let half = theta * lit(0.5);
    (T::one() - half * half.cos() / half.sin()) / (theta * theta)
}

/// `log(x)` under `convention`, without checks: the rotation vector `2 atan2(|v|, w) v/|v|` of
/// `q`'s direction, and `ρ`.
pub(crate) fn log<T: Scalar>(x: &Pose<T>, convention: LogConvention) -> Generator<T> {
    let (w, v) = (x.rotation.w, x.rotation.imag());
    let n = v.norm();
    // θ / |v|: its series in |v| / w where the ratio is tiny and w > 0.
    let k = if w > T::zero() && n < w * lit(1e-3) {
        let r2 = (n / w) * (n / w);
        series(r2, &[1.0, -1.0 / 3.0, 1.0 / 5.0, -1.0 / 7.0]) * lit::<T>(2.0) / w
    } else {
        RealField::atan2(n, w) * lit::<T>(2.0) / n
    };
    let phi = v * k;
    let t = x.translation;
    let rho = match convention {
        LogConvention::Decoupled => t,
        LogConvention::Screw => {
            let c = inverse_ratio(phi.norm());
            let half: Vector3<T> = phi.cross(&t) * lit::<T>(0.5);
            t - half + phi.cross(&phi.cross(&t)) * c
        }
    };
    Generator::from([phi.x, phi.y, phi.z, rho.x, rho.y, rho.z])
}

/// `log(x)` and its 6 x 7 Jacobian (module documentation), without checks.
pub(crate) fn log_with_jacobian<T: Scalar>(x: &Pose<T>, convention: LogConvention) -> (Generator<T>, SMatrix<T, 6, 7>) {
    let g = log(x, convention);
    let (_, exp_jacobian) = exp_with_jacobian(&g, convention);
    let scale = x.rotation.norm();
    let direction = x.rotation / scale;
    let mut m = SMatrix::<T, 7, 7>::zeros();
    m.fixed_view_mut::<7, 6>(0, 0).copy_from(&exp_jacobian);
    m[(0, 6)] = direction.w;
    m[(1, 6)] = direction.i;
    m[(2, 6)] = direction.j;
    m[(3, 6)] = direction.k;
    let inverse = m.try_inverse().unwrap_or_else(|| SMatrix::from_element(lit(f64::NAN)));
    let mut j: SMatrix<T, 6, 7> = inverse.fixed_view::<6, 7>(0, 0).into_owned();
    for c in 0..4 {
        let column = j.column(c) / scale;
        j.set_column(c, &column);
    }
    (g, j)
}
