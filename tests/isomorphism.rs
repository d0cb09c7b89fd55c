//! The CGA ↔ DQ map is an algebra isomorphism that commutes with exp and log under each
//! convention. The group identities and the exp/log Jacobians of each algebra are the exported
//! suite's (`cdts-conformance`, run by `tests/conformance.rs`).

use cdts_algebra::MotorChart;
mod common;

use cdts_algebra::{check_isomorphism, Isomorphism, LogConvention, RigidMotion};
use cdts_cga::Motor;
use cdts_dq::DualQuaternion;
use common::*;
use proptest::prelude::*;

type Dq = DualQuaternion<f64>;
type Cga = Motor<f64>;

#[test]
fn the_map_is_the_one_of_conventions_md() {
    // vec8 = [s, -e23, e13, -e12, -e123i, -e1i, -e2i, -e3i]
    let m = Isomorphism::<Cga, Dq>::matrix();
    let expected =
        [(0, 0, 1.0), (1, 3, -1.0), (2, 2, 1.0), (3, 1, -1.0), (4, 7, -1.0), (5, 4, -1.0), (6, 5, -1.0), (7, 6, -1.0)];
    let mut e = nalgebra::SMatrix::<f64, 8, 8>::zeros();
    for (i, j, v) in expected {
        e[(i, j)] = v;
    }
    assert_eq!(m, e);
    assert!((m.determinant().abs() - 1.0).abs() < 1e-15);
    let back = Isomorphism::<Dq, Cga>::matrix();
    assert_eq!(back * m, nalgebra::SMatrix::<f64, 8, 8>::identity());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Products of arbitrary (non-unit) elements too: Jacobian columns are such elements.
    #[test]
    fn the_map_preserves_products_and_reverse(a in motor::<Cga>(), b in motor::<Cga>(), s in -3.0..3.0f64, k in 0usize..8) {
        let mut shifted = a.coefficients();
        shifted[k] += s;
        let a2 = Cga::from_coefficients(&shifted);
        let report = check_isomorphism::<Cga, Dq>(&[(a, b), (a2, b), (b, a2)]);
        prop_assert!(report.holds(1e-13), "{:?}", report);
        let report = check_isomorphism::<Dq, Cga>(&[(Isomorphism::<Cga, Dq>::map(&a), Isomorphism::<Cga, Dq>::map(&a2))]);
        prop_assert!(report.holds(1e-13), "{:?}", report);
    }

    #[test]
    fn the_map_commutes_with_exp_and_log(m in motor::<Cga>(), g in principal_generator::<Cga>()) {
        let to_dq = Isomorphism::<Cga, Dq>::map;
        for c in LogConvention::ALL {
            let mapped_exp = to_dq(&Cga::exp(&g, c)).coefficients();
            let exp_mapped = Dq::exp(&Isomorphism::<Cga, Dq>::map_generator(&g), c).coefficients();
            prop_assert!((mapped_exp - exp_mapped).amax() < 1e-14);
            let mapped_log = Isomorphism::<Cga, Dq>::map_generator(&m.log(c).unwrap());
            prop_assert!((mapped_log - to_dq(&m).log(c).unwrap()).amax() < 1e-14);
            // Jacobians map by the two constant matrices.
            let (_, jc) = Cga::exp_with_jacobian(&g, c);
            let (_, jd) = Dq::exp_with_jacobian(&Isomorphism::<Cga, Dq>::map_generator(&g), c);
            let p = Isomorphism::<Cga, Dq>::matrix();
            let gm = Isomorphism::<Cga, Dq>::generator_matrix();
            prop_assert!((p * jc - jd * gm).amax() < 1e-13);
            // The log Jacobians agree along the manifold (on the tangent directions, the columns
            // of exp's Jacobian at log m); off it each algebra's log extends its own formula.
            let (lm, lc) = m.log_with_jacobian(c).unwrap();
            let (_, ld) = to_dq(&m).log_with_jacobian(c).unwrap();
            let (_, tangent) = Cga::exp_with_jacobian(&lm, c);
            prop_assert!(((gm * lc - ld * p) * tangent).amax() < 1e-12);
        }
        // Homogeneous matrices agree without any sign.
        prop_assert!((m.to_homogeneous() - to_dq(&m).to_homogeneous()).amax() < 1e-15);
        prop_assert!((m.to_homogeneous() - (-m).to_homogeneous()).amax() == 0.0);
    }
}
