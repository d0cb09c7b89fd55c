//! The two-arm CDTS of the CGA instantiation against pygafro 1.3.5's sample
//! (`tests/data/pygafro_values.json`, field `cdts`): M1, M2, Mr and the relative Jacobian at
//! 1e-12, by both backends (the native one in CGA's own products, exp and log). pygafro's logarithm is accurate to about 1e-10 here (exp of twice its ½ log Mr misses
//! Mr by 9e-11, ours by 2e-16), so ½ log Mr, Ma and the absolute Jacobian, which derive from it,
//! agree to 1e-9 and the test says which side is exact.

use cdts_algebra::MotorBackend;
use cdts_algebra::MotorChart;
use cdts_api::each_backend;
use cdts_conformal::ConformalBackend;
mod common;

use cdts_algebra::{LogConvention, RigidMotion};
use cdts_cga::Motor;
use cdts_core::kinematics::Chain;
use cdts_core::robot::{panda, Pose};
use cdts_core::space::DualArm;
use common::*;
use nalgebra::SVector;

type Cga = Motor<f64>;

fn motor(v: &serde_json::Value) -> SVector<f64, 8> {
    SVector::from_iterator(numbers(v))
}

#[test]
fn cga_cdts_matches_pygafro() {
    each_backend!(B => {
        let backend = B::NAME;
        println!("backend {backend}");
        cga_cdts_matches_pygafro_with::<B>();
    });
}

fn cga_cdts_matches_pygafro_with<B: ConformalBackend>() {
    let data = reference("pygafro_values.json");
    let sample = &data["cdts"];
    // The bases are given as motors (translators by ±0.3 m along y).
    let pose = |key: &str| {
        let m = Cga::from_coefficients(&motor(&sample[key]));
        let q = m.rotation_quaternion();
        Pose { rotation: nalgebra::UnitQuaternion::new_normalize(q), translation: m.translation() }
    };
    let model = panda("panda_hand_tcp").unwrap();
    let arms = DualArm::<Cga>::new(
        Chain::new(model.clone(), &pose("base1")),
        Chain::new(model, &pose("base2")),
        LogConvention::Decoupled,
    )
    .with_backend::<B>();
    let q: Vec<f64> = numbers(&sample["q1"]).into_iter().chain(numbers(&sample["q2"])).collect();
    let mut s = arms.state();
    arms.evaluate(&q, &mut s).unwrap();
    let report = |name: &str, ours: &[f64], theirs: &[f64]| {
        let err = ours.iter().zip(theirs).fold(0.0_f64, |e, (a, b)| e.max((a - b).abs()));
        println!("{name}: {err:.1e}");
        err
    };
    let mut worst = vec![];
    for (key, ours) in [("M1", s.arm1.ee), ("M2", s.arm2.ee), ("Mr", s.relative), ("Ma", s.absolute)] {
        worst.push((key, report(key, ours.coefficients().as_slice(), motor(&sample[key]).as_slice())));
    }
    let half = B::log(&s.relative, LogConvention::Decoupled).unwrap() * 0.5;
    worst.push(("half_log_Mr", report("half_log_Mr", half.as_slice(), &numbers(&sample["half_log_Mr"]))));
    for (key, ours) in
        [("relative_analytic_jacobian", &s.relative_jacobian), ("absolute_analytic_jacobian", &s.absolute_jacobian)]
    {
        let theirs = matrix(&sample[key]);
        worst.push((key, report(key, ours.as_slice(), theirs.as_slice())));
    }
    let theirs = SVector::<f64, 6>::from_iterator(numbers(&sample["half_log_Mr"]));
    let inverts = |g: SVector<f64, 6>| {
        (Cga::exp(&(g * 2.0), LogConvention::Decoupled).coefficients() - s.relative.coefficients()).amax()
    };
    assert!(inverts(half) < 1e-15, "our log inverts exp: {:e}", inverts(half));
    assert!(inverts(theirs) > 1e-11, "pygafro's log is the inexact one: {:e}", inverts(theirs));
    for (key, err) in worst {
        let bound = if ["half_log_Mr", "Ma", "absolute_analytic_jacobian"].contains(&key) { 1e-9 } else { 1e-12 };
        assert!(err < bound, "{key}: {err:e}");
    }
}
