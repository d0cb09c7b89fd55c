//! The CGA ↔ DQ map of CONVENTIONS.md is an algebra isomorphism that commutes with exp and log
//! under each convention, and both instantiations of the trait layer satisfy the group
//! identities and have exact exp/log Jacobians.

use cdts_algebra::MotorChart;
mod common;

use cdts_algebra::{check_isomorphism, Isomorphism, LogConvention, MotorAlgebra};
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

fn group_identities<A: MotorAlgebra<Scalar = f64>>(a: A, b: A, c: A) -> Result<(), TestCaseError> {
    let tol = 1e-13;
    let abc1 = a.compose(&b).compose(&c).coefficients();
    let abc2 = a.compose(&b.compose(&c)).coefficients();
    prop_assert!((abc1 - abc2).amax() < tol);
    let rev = a.compose(&b).reverse().coefficients() - b.reverse().compose(&a.reverse()).coefficients();
    prop_assert!(rev.amax() < tol);
    prop_assert!((a.compose(&a.reverse()).coefficients() - A::identity().coefficients()).amax() < tol);
    prop_assert!((a.left_matrix() * b.coefficients() - a.compose(&b).coefficients()).amax() < tol);
    prop_assert!((b.right_matrix() * a.coefficients() - a.compose(&b).coefficients()).amax() < tol);
    prop_assert!((A::reverse_matrix() * a.coefficients() - a.reverse().coefficients()).amax() < 1e-15);
    // The homogeneous matrix is a group homomorphism.
    prop_assert!(((a.compose(&b)).to_homogeneous() - a.to_homogeneous() * b.to_homogeneous()).amax() < 1e-12);
    Ok(())
}

fn exp_log_identities<A: MotorAlgebra<Scalar = f64>>(
    m: A,
    g: cdts_algebra::Generator<f64>,
) -> Result<(), TestCaseError> {
    for c in LogConvention::ALL {
        let back = A::exp(&m.log(c).unwrap(), c);
        prop_assert!(pose_distance(&back.coefficients(), &m.coefficients()) < 1e-13);
        prop_assert!((A::exp(&g, c).log(c).unwrap() - g).amax() < 1e-12);
        prop_assert!(exp_jacobian_error::<A>(&g, c) < 1e-7);
        prop_assert!(log_jacobian_error(&m, c) < 1e-6);
    }
    let half = m.sqrt(LogConvention::Screw).unwrap();
    prop_assert!((half.compose(&half).coefficients() - m.coefficients()).amax() < 1e-12);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn dq_group_identities(a in motor::<Dq>(), b in motor::<Dq>(), c in motor::<Dq>()) { group_identities(a, b, c)?; }

    #[test]
    fn cga_group_identities(a in motor::<Cga>(), b in motor::<Cga>(), c in motor::<Cga>()) { group_identities(a, b, c)?; }

    #[test]
    fn dq_exp_log(m in motor::<Dq>(), g in principal_generator::<Dq>()) { exp_log_identities(m, g)?; }

    #[test]
    fn cga_exp_log(m in motor::<Cga>(), g in principal_generator::<Cga>()) { exp_log_identities(m, g)?; }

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

#[test]
fn exp_log_jacobians_at_the_edge_cases() {
    fn check<A: MotorAlgebra<Scalar = f64>>() {
        for c in LogConvention::ALL {
            for g in edge_generators::<A>() {
                let e = exp_jacobian_error::<A>(&g, c);
                assert!(e < 1e-7, "{} exp {c:?} at {g:?}: {e:e}", A::NAME);
                let m = A::exp(&g, c);
                let e = log_jacobian_error(&m, c);
                assert!(e < 1e-7, "{} log {c:?} at {g:?}: {e:e}", A::NAME);
                let back = m.log(c).unwrap();
                assert!((back - g).amax() < 1e-14 * (1.0 + g.amax()), "{} log(exp) {c:?} at {g:?}", A::NAME);
            }
        }
    }
    check::<Dq>();
    check::<Cga>();
}
