//! The PGA motor product, generated from the metric of G(3,0,1), against the Hamilton product of
//! dual quaternions through the constant chart: the even subalgebra of G(3,0,1) is the algebra of
//! dual quaternions, with `ε` the pseudoscalar.

use cdts_algebra::{check_isomorphism, Coefficients, Isomorphism, LogConvention, RigidMotion};
use cdts_dq::DualQuaternion;
use cdts_pga::Motor;
use proptest::prelude::*;

type Pga = Motor<f64>;
type Dq = DualQuaternion<f64>;

fn element() -> impl Strategy<Value = Pga> {
    proptest::collection::vec(-2.0..2.0f64, 8)
        .prop_map(|c| Pga::from_coefficients(&Coefficients::from_column_slice(&c)))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]
    #[test]
    fn the_generated_even_subalgebra_is_the_dual_quaternions(a in element(), b in element()) {
        // Any elements, not only unit motors: the product agrees coefficient by coefficient.
        let report = check_isomorphism::<Pga, Dq>(&[(a, b)]);
        prop_assert!(report.holds(1e-13), "{report:?}");
        let via_dq = Isomorphism::<Dq, Pga>::map(&Isomorphism::<Pga, Dq>::map(&a).compose(&Isomorphism::<Pga, Dq>::map(&b)));
        prop_assert!((via_dq.coefficients() - a.compose(&b).coefficients()).amax() < 1e-13);
    }
}

#[test]
fn exp_and_log_through_the_chart_invert_each_other() {
    let g = nalgebra::SVector::<f64, 6>::from([0.3, -0.2, 0.5, 1.0, -2.0, 0.5]);
    for c in LogConvention::ALL {
        let m = Pga::exp(&g, c);
        assert!((m.log(c).unwrap() - g).amax() < 1e-14);
    }
}
