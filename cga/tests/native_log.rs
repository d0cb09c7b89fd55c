//! CGA's own logarithm (`cdts_cga::log`, read off the blades) against its own exponential, the
//! canonical chart's dual-quaternion formulas and central differences, at ordinary, small and
//! near-half-turn rotations; and a deliberately wrong log that the comparison catches.

use cdts_algebra::finite_difference::{central_jacobian, relative_error};
use cdts_algebra::{Generator, LogConvention, LogJacobian, RigidMotion};
use cdts_cga::Motor;
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;

type Cga = Motor<f64>;

/// The chart's route: map the motor to the canonical dual quaternion, take the log there, map back.
fn chart_log(m: &Cga, c: LogConvention) -> (Generator<f64>, LogJacobian<f64>) {
    cdts_algebra::backend::chart_log_with_jacobian_unchecked(m, c)
}

/// Generators whose rotation angle runs from 5 rad (past the half turn; the log's domain ends at
/// the full turn, 2π) and from just below π down to zero.
fn generator() -> impl Strategy<Value = Generator<f64>> {
    (proptest::collection::vec(-1.0..1.0f64, 3), proptest::collection::vec(-2.0..2.0f64, 3), 0..7usize).prop_map(
        |(axis, t, kind)| {
            let n = nalgebra::Vector3::new(axis[0], axis[1], axis[2] + 1e-3).normalize();
            let angle = [2.5, 1.0, 1e-3, 1e-9, 0.0, std::f64::consts::PI - 1e-7, 5.0][kind];
            // ω = (b23, -b13, b12) = angle n.
            let w = n * angle;
            Generator::from([w.z, -w.y, w.x, t[0], t[1], t[2]])
        },
    )
}

/// The log's tangent directions: FD along the motor manifold through exp (the chart's and the
/// native log extend differently off it, and agree on it).
fn on_manifold_jacobian(j: &LogJacobian<f64>, g: &Generator<f64>, c: LogConvention) -> DMatrix<f64> {
    let (_, e) = Cga::exp_with_jacobian(g, c);
    DMatrix::from_column_slice(6, 6, (j * e).as_slice())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]
    #[test]
    fn native_log_inverts_native_exp(g in generator()) {
        for c in LogConvention::ALL {
            let m = Cga::exp(&g, c);
            let back = m.log(c).unwrap();
            prop_assert!((back - g).amax() < 1e-12 * (1.0 + g.amax()), "{c:?}: {}", (back - g).amax());
            prop_assert_eq!(back, m.log_with_jacobian(c).unwrap().0);
        }
    }

    #[test]
    fn native_log_agrees_with_the_chart(g in generator()) {
        for c in LogConvention::ALL {
            let m = Cga::exp(&g, c);
            let ((gn, jn), (gc, jc)) = (m.log_with_jacobian(c).unwrap(), chart_log(&m, c));
            prop_assert!((gn - gc).amax() < 1e-12, "{c:?}: {}", (gn - gc).amax());
            // Along the manifold (through exp) the two Jacobians agree: J_log J_exp = I.
            let (an, ac) = (on_manifold_jacobian(&jn, &g, c), on_manifold_jacobian(&jc, &g, c));
            prop_assert!((&an - DMatrix::identity(6, 6)).amax() < 1e-9, "{c:?}: {}", (&an - DMatrix::identity(6, 6)).amax());
            prop_assert!((an - ac).amax() < 1e-9);
        }
    }

    #[test]
    fn native_log_jacobian_matches_central_differences(g in generator()) {
        for c in LogConvention::ALL {
            let m = Cga::exp(&g, c);
            let (_, j) = m.log_with_jacobian(c).unwrap();
            let f = |x: &DVector<f64>| {
                let m = Cga::from_coefficients(&nalgebra::SVector::<f64, 8>::from_column_slice(x.as_slice()));
                DVector::from_column_slice(cdts_cga::log::log(&m, c).as_slice())
            };
            let fd = central_jacobian(f, &DVector::from_column_slice(m.coefficients().as_slice()), 1e-6);
            let ours = DMatrix::from_column_slice(6, 8, j.as_slice());
            prop_assert!(relative_error(&ours, &fd) < 1e-7, "{c:?}: {}", relative_error(&ours, &fd));
        }
    }
}

#[test]
fn the_two_logs_are_independent_computations() {
    let mut differing = 0;
    for k in 0..64 {
        let x = k as f64 * 0.37;
        let g = Generator::from([x.sin(), (2.0 * x).cos(), 0.3 * x.sin(), x.cos(), 0.5, -x.sin()]);
        for c in LogConvention::ALL {
            let m = Cga::exp(&g, c);
            let (a, b) = (m.log(c).unwrap(), chart_log(&m, c).0);
            differing += a.iter().zip(b.iter()).filter(|(a, b)| a != b).count();
        }
    }
    assert!(differing > 0, "the native log returned the chart's bits everywhere");
}

#[test]
fn a_wrong_log_is_caught() {
    // Mutation: the screw log with the e123∞ term's sign flipped (the along-axis translation
    // read with the wrong orientation) must fail the round trip.
    let g = Generator::from([0.9, -0.4, 1.3, 0.2, -0.7, 0.5]);
    let m = Cga::exp(&g, LogConvention::Screw);
    let mut flipped = m;
    flipped.c[7] = -flipped.c[7];
    let wrong = cdts_cga::log::log(&flipped, LogConvention::Screw);
    assert!((wrong - g).amax() > 1e-3, "the round trip does not see the e123∞ term");
}
