//! The dual quaternion's own exp and log (`cdts_dq::exp_log`: DQ Robotics' decoupled formulas and
//! the dual extension of the quaternion functions for the screw) against the canonical chart's
//! formulas and central differences, at ordinary, small and near-limit rotations.

use cdts_algebra::conformance::exp_log_report;
use cdts_algebra::{Generator, LogConvention, RigidMotion};
use cdts_dq::DualQuaternion;
use proptest::prelude::*;

type Dq = DualQuaternion<f64>;

/// Rotation angles from 5 rad (a rotor near the full turn) down to zero.
fn generator() -> impl Strategy<Value = Generator<f64>> {
    (proptest::collection::vec(-1.0..1.0f64, 3), proptest::collection::vec(-2.0..2.0f64, 3), 0..6usize).prop_map(
        |(axis, t, kind)| {
            let n = nalgebra::Vector3::new(axis[0], axis[1], axis[2] + 1e-3).normalize();
            let angle = [5.0, 1.0, 1e-3, 1e-9, 0.0, std::f64::consts::PI - 1e-7][kind];
            let a = n * (0.5 * angle);
            Generator::from([a.x, a.y, a.z, t[0], t[1], t[2]])
        },
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]
    #[test]
    fn native_exp_and_log_agree_with_the_chart_and_with_central_differences(g in generator()) {
        for c in LogConvention::ALL {
            let r = exp_log_report::<Dq>(&g, c);
            prop_assert!(r.round_trip < 1e-12 * (1.0 + g.amax()), "{c:?} {r:?}");
            prop_assert!(r.exp_vs_chart < 1e-14 && r.log_vs_chart < 1e-11, "{c:?} {r:?}");
            prop_assert!(r.inverse < 1e-10 && r.exp_fd < 1e-8 && r.log_fd < 1e-6, "{c:?} {r:?}");
            let m = Dq::exp(&g, c);
            prop_assert_eq!(m.log(c).unwrap(), m.log_with_jacobian(c).unwrap().0);
        }
    }
}

#[test]
fn the_screw_log_is_a_different_computation_from_the_chart() {
    // The dual extension Dlog(r)[d] and the chart's inverse left Jacobian V⁻¹(a) u agree to
    // rounding, not bit for bit.
    let differing: usize = (0..64)
        .map(|k| {
            let x = k as f64 * 0.37;
            let g = Generator::from([x.sin(), (2.0 * x).cos(), 0.3 * x.sin(), x.cos(), 0.5, -x.sin()]);
            exp_log_report::<Dq>(&g, LogConvention::Screw).differing_bits
        })
        .sum();
    assert!(differing > 0);
}

#[test]
fn the_blade_table_is_the_product() {
    // The table the sparse kernels read is Hamilton's product of vec8's units.
    assert_eq!(cdts_algebra::conformance::blade_products_disagreement::<cdts_dq::DualQuaternion<f64>>(), 0.0);
}

#[test]
fn the_factored_kernels_are_the_product() {
    // (1 + τ) R, R e_k R̃, R R and T L T̃ from the blade table, against the full product.
    let worst = cdts_algebra::conformance::factored_disagreement_at_samples::<cdts_dq::DualQuaternion<f64>>();
    assert!(worst < 1e-14, "{worst:e}");
}
