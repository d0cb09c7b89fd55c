//! CGA's own exponential (`cdts_cga::exp`, in blades) against the canonical chart's dual-quaternion
//! formulas and against central differences: two independent computations that agree to
//! rounding, not bit for bit; and a deliberately wrong exp that the comparison catches.

use cdts_algebra::finite_difference::{central_jacobian, relative_error};
use cdts_algebra::{ExpJacobian, Generator, LogConvention, RigidMotion};
use cdts_cga::Motor;
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;

type Cga = Motor<f64>;

/// The chart's route: map the generator to the canonical pure dual quaternion, exponentiate
/// there, map back.
fn chart_exp(g: &Generator<f64>, c: LogConvention) -> (Cga, ExpJacobian<f64>) {
    cdts_algebra::backend::chart_exp_with_jacobian(g, c)
}

/// `max |native - chart|` over the motor and its Jacobian, for an exp under test.
fn disagreement(exp: impl Fn(&Generator<f64>, LogConvention) -> (Cga, ExpJacobian<f64>), g: &Generator<f64>) -> f64 {
    LogConvention::ALL
        .iter()
        .map(|&c| {
            let ((m, j), (mc, jc)) = (exp(g, c), chart_exp(g, c));
            (m.coefficients() - mc.coefficients()).amax().max((j - jc).amax())
        })
        .fold(0.0, f64::max)
}

fn native(g: &Generator<f64>, c: LogConvention) -> (Cga, ExpJacobian<f64>) {
    Cga::exp_with_jacobian(g, c)
}

fn generator() -> impl Strategy<Value = Generator<f64>> {
    (proptest::collection::vec(-2.0..2.0f64, 3), proptest::collection::vec(-2.0..2.0f64, 3), 0..4usize).prop_map(
        |(b, t, scale)| {
            // Rotations from 2 rad down to 1e-9 rad and zero, where the series take over.
            let s = [1.0, 1e-3, 1e-9, 0.0][scale];
            Generator::from([b[0] * s, b[1] * s, b[2] * s, t[0], t[1], t[2]])
        },
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]
    #[test]
    fn native_exp_agrees_with_the_chart(g in generator()) {
        prop_assert!(disagreement(native, &g) < 1e-14, "{}", disagreement(native, &g));
        for c in LogConvention::ALL {
            // exp and exp_with_jacobian give the same motor.
            prop_assert_eq!(Cga::exp(&g, c), Cga::exp_with_jacobian(&g, c).0);
        }
    }

    #[test]
    fn native_exp_jacobian_matches_central_differences(g in generator()) {
        for c in LogConvention::ALL {
            let (_, j) = Cga::exp_with_jacobian(&g, c);
            let f = |x: &DVector<f64>| {
                DVector::from_column_slice(Cga::exp(&Generator::from_column_slice(x.as_slice()), c).coefficients().as_slice())
            };
            let fd = central_jacobian(f, &DVector::from_column_slice(g.as_slice()), 1e-6);
            let ours = DMatrix::from_column_slice(8, 6, j.as_slice());
            prop_assert!(relative_error(&ours, &fd) < 1e-8, "{c:?}: {}", relative_error(&ours, &fd));
        }
    }
}

#[test]
fn the_two_computations_are_independent() {
    // Agreeing to rounding is not being the same computation: some coefficients differ in bits.
    let mut differing = 0;
    for k in 0..64 {
        let x = k as f64 * 0.37;
        let g = Generator::from([x.sin(), (2.0 * x).cos(), 0.3 * x.sin(), x.cos(), 0.5, -x.sin()]);
        for c in LogConvention::ALL {
            let (m, mc) = (Cga::exp(&g, c), chart_exp(&g, c).0);
            differing += m.c.iter().zip(mc.c.iter()).filter(|(a, b)| a != b).count();
        }
    }
    assert!(differing > 0, "bit-identical to the chart: not an independent computation");
}

/// A screw exp that forgets its correction (the decoupled `T R` under the screw name) must be
/// caught by the comparison; so must a sign error in the rotor.
#[test]
fn a_wrong_cga_exp_fails_the_comparison() {
    let g = Generator::from([0.4, -0.7, 0.2, 1.0, -0.5, 0.3]);
    let forgot_correction = |g: &Generator<f64>, _: LogConvention| native(g, LogConvention::Decoupled);
    let wrong_sign = |g: &Generator<f64>, c: LogConvention| {
        let (m, j) = native(&Generator::from([-g[0], g[1], g[2], g[3], g[4], g[5]]), c);
        (m, j)
    };
    assert!(disagreement(native, &g) < 1e-14);
    assert!(disagreement(forgot_correction, &g) > 1e-2, "{}", disagreement(forgot_correction, &g));
    assert!(disagreement(wrong_sign, &g) > 1e-2, "{}", disagreement(wrong_sign, &g));
}

#[test]
fn pure_motions_are_what_the_conventions_say() {
    for c in LogConvention::ALL {
        // A pure translation: the translator, in both conventions.
        let m = Cga::exp(&Generator::from([0.0, 0.0, 0.0, 1.0, 2.0, 3.0]), c);
        assert_eq!(m.c, [1.0, 0.0, 0.0, 0.0, -0.5, -1.0, -1.5, 0.0]);
        // A translation along the rotation axis commutes with it: both conventions give T R.
        let along = Cga::exp(&Generator::from([0.6, 0.0, 0.0, 0.0, 0.0, 2.0]), c);
        let tr = Cga::exp(&Generator::from([0.6, 0.0, 0.0, 0.0, 0.0, 2.0]), LogConvention::Decoupled);
        assert!((along.coefficients() - tr.coefficients()).amax() < 1e-16);
    }
}

#[test]
fn the_blade_table_is_the_product() {
    // The generated table the sparse kernels read is the generated product's; a table with one
    // sign flipped is seen.
    assert_eq!(cdts_algebra::conformance::blade_products_disagreement::<cdts_cga::Motor<f64>>(), 0.0);
}

#[test]
fn the_factored_kernels_are_the_product() {
    // (1 + τ) R, R e_k R̃, R R and T L T̃ from the blade table, against the full product.
    let worst = cdts_algebra::conformance::factored_disagreement_at_samples::<cdts_cga::Motor<f64>>();
    assert!(worst < 1e-14, "{worst:e}");
}
