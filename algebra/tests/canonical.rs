//! The canonical exp/log maps: inverse of each other, and their Jacobians equal central finite
//! differences, at random generators and at every edge case (tiny angles, pure translation,
//! angles near π and 2π, the identity), under both conventions.

use cdts_algebra::canonical::{exp, exp_with_jacobian, log_unchecked, log_with_jacobian_unchecked};
use cdts_algebra::finite_difference::{central_jacobian, relative_error};
use cdts_algebra::LogConvention;
use nalgebra::{DMatrix, DVector, SVector, Vector3};
use proptest::prelude::*;

fn gen(axis: Vector3<f64>, half_angle: f64, b: Vector3<f64>) -> SVector<f64, 6> {
    let a = axis.normalize() * half_angle;
    SVector::from([a.x, a.y, a.z, b.x, b.y, b.z])
}

fn exp_fd_error(g: &SVector<f64, 6>, c: LogConvention) -> f64 {
    let (_, j) = exp_with_jacobian(g, c);
    let f = |x: &DVector<f64>| {
        DVector::from_iterator(8, exp(&SVector::<f64, 6>::from_iterator(x.iter().copied()), c).iter().copied())
    };
    let h = 1e-6 * (1.0 + g.norm());
    let fd = central_jacobian(f, &DVector::from_iterator(6, g.iter().copied()), h);
    relative_error(&DMatrix::from_iterator(8, 6, j.iter().copied()), &fd)
}

fn log_fd_error(x: &SVector<f64, 8>, c: LogConvention) -> f64 {
    let (_, j) = log_with_jacobian_unchecked(x, c);
    let f = |y: &DVector<f64>| {
        DVector::from_iterator(
            6,
            log_unchecked(&SVector::<f64, 8>::from_iterator(y.iter().copied()), c).iter().copied(),
        )
    };
    let h = 1e-7;
    let fd = central_jacobian(f, &DVector::from_iterator(8, x.iter().copied()), h);
    relative_error(&DMatrix::from_iterator(6, 8, j.iter().copied()), &fd)
}

fn edge_generators() -> Vec<SVector<f64, 6>> {
    let axis = Vector3::new(0.3, -0.5, 0.8);
    let b = Vector3::new(0.4, -0.2, 0.7);
    let mut v = vec![SVector::zeros(), gen(axis, 0.0, b)];
    for &theta in &[1e-9, 1e-7, 1e-5, 1e-4, 1e-3, 0.999, 1.0001, 0.4, 0.6] {
        v.push(gen(axis, 0.5 * theta, b));
    }
    // Near π (half angle π/2) and past it, and near 2π (half angle near π).
    for &theta in &[std::f64::consts::PI - 1e-6, std::f64::consts::PI, std::f64::consts::PI + 1e-3, 5.0, 6.0] {
        v.push(gen(axis, 0.5 * theta, b));
    }
    v
}

#[test]
fn jacobians_match_finite_differences_at_edge_cases() {
    for c in LogConvention::ALL {
        for g in edge_generators() {
            let e = exp_fd_error(&g, c);
            assert!(e < 1e-7, "exp {c:?} at {g:?}: {e:e}");
            let x = exp(&g, c);
            let e = log_fd_error(&x, c);
            assert!(e < 1e-7, "log {c:?} at {x:?}: {e:e}");
        }
    }
}

#[test]
fn log_inverts_exp_at_edge_cases_to_machine_precision() {
    for c in LogConvention::ALL {
        for g in edge_generators() {
            let back = log_unchecked(&exp(&g, c), c);
            assert!((back - g).amax() < 4e-15 * (1.0 + g.amax()), "{c:?} {g:?} -> {back:?}");
        }
    }
}

#[test]
fn tiny_rotations_keep_their_precision() {
    // A rotation of 1e-9 rad: gafro's acos-based log returns 0; ours returns it to 1e-16 relative.
    let g = gen(Vector3::z(), 0.5e-9, Vector3::zeros());
    let back = log_unchecked(&exp(&g, LogConvention::Decoupled), LogConvention::Decoupled);
    assert!(((back[2] - g[2]) / g[2]).abs() < 1e-15);
}

#[test]
fn screw_square_root_squares_back_and_decoupled_does_not() {
    use cdts_algebra::canonical::quat_mul;
    let g = gen(Vector3::new(1.0, 2.0, 0.5), 0.7, Vector3::new(0.3, -1.0, 0.2));
    let mul = |x: &SVector<f64, 8>, y: &SVector<f64, 8>| {
        let (r1, d1) = (x.fixed_rows::<4>(0).into_owned(), x.fixed_rows::<4>(4).into_owned());
        let (r2, d2) = (y.fixed_rows::<4>(0).into_owned(), y.fixed_rows::<4>(4).into_owned());
        let r = quat_mul(&r1, &r2);
        let d = quat_mul(&r1, &d2) + quat_mul(&d1, &r2);
        SVector::<f64, 8>::from_iterator(r.iter().chain(d.iter()).copied())
    };
    let x = exp(&g, LogConvention::Screw);
    let half = exp(&(log_unchecked(&x, LogConvention::Screw) * 0.5), LogConvention::Screw);
    assert!((mul(&half, &half) - x).amax() < 1e-15);
    let xd = exp(&g, LogConvention::Decoupled);
    let halfd = exp(&(log_unchecked(&xd, LogConvention::Decoupled) * 0.5), LogConvention::Decoupled);
    assert!((mul(&halfd, &halfd) - xd).amax() > 1e-3);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn random_generators(ax in -1.0..1.0f64, ay in -1.0..1.0f64, az in -1.0..1.0f64,
                         half_angle in 0.0..3.0f64,
                         bx in -2.0..2.0f64, by in -2.0..2.0f64, bz in -2.0..2.0f64) {
        let axis = Vector3::new(ax, ay, az);
        prop_assume!(axis.norm() > 1e-3);
        let g = gen(axis, half_angle, Vector3::new(bx, by, bz));
        for c in LogConvention::ALL {
            prop_assert!(exp_fd_error(&g, c) < 1e-7);
            let x = exp(&g, c);
            prop_assert!(log_fd_error(&x, c) < 1e-6);
            let back = log_unchecked(&x, c);
            prop_assert!((back - g).amax() < 1e-12 * (1.0 + g.amax()), "{:?} {:?}", g, back);
        }
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(2000))]
    /// The fast sin_cos agrees with the library's to about one ulp.
    #[test]
    fn fast_sin_cos_matches_the_library(x in -50.0..50.0f64) {
        let (s, c) = cdts_algebra::trig::sin_cos(x);
        let (s0, c0) = x.sin_cos();
        proptest::prop_assert!((s - s0).abs() <= 2.3e-16 && (c - c0).abs() <= 2.3e-16, "{x}: {s} {s0} {c} {c0}");
    }
}

#[test]
fn fast_sin_cos_edge_cases() {
    use cdts_algebra::trig::sin_cos;
    for x in [
        0.0,
        -0.0,
        1e-300,
        1e-8,
        std::f64::consts::FRAC_PI_4,
        std::f64::consts::FRAC_PI_2,
        std::f64::consts::PI,
        -3.0 * std::f64::consts::FRAC_PI_4,
        1e5,
        -2.5e5,
        1e6,
        1e7,
        1e300,
    ] {
        let (s, c) = sin_cos(x);
        let (s0, c0) = x.sin_cos();
        let tol = 4e-16 * (1.0 + (x.abs() / 1e5).max(0.0));
        assert!((s - s0).abs() <= tol && (c - c0).abs() <= tol, "{x}: {s} vs {s0}, {c} vs {c0}");
    }
    assert!(sin_cos(f64::NAN).0.is_nan() && sin_cos(f64::INFINITY).1.is_nan());
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(500))]
    /// The batched lanes are the scalar function, bit for bit, including lanes that fall back to
    /// the library (large, infinite, NaN) next to ordinary ones.
    #[test]
    fn sin_cos_lanes_equal_the_scalar_function(x in proptest::array::uniform8(-10.0..10.0f64), odd in 0..8usize) {
        use cdts_algebra::trig::{sin_cos, sin_cos_lanes};
        let mut x = x;
        x[odd] = [1e7, f64::INFINITY, f64::NAN, -3e300, x[odd], 1e-310, -0.0, 1_647_099.0][odd];
        let (s, c) = sin_cos_lanes(&x);
        for k in 0..8 {
            let (s0, c0) = sin_cos(x[k]);
            proptest::prop_assert!(s[k].to_bits() == s0.to_bits() || (s[k].is_nan() && s0.is_nan()), "{}", x[k]);
            proptest::prop_assert!(c[k].to_bits() == c0.to_bits() || (c[k].is_nan() && c0.is_nan()), "{}", x[k]);
        }
    }
}
