//! The algebra against DQ Robotics 26.4.0a7 and pygafro 1.3.5 (tests/data/), at 1e-12 where
//! the libraries are right. Where we deliberately differ (DQ Robotics' log(-1) = 0, gafro's
//! acos-based log and its log Jacobian off the unit manifold) the test says so and checks our
//! value against the definition or finite differences instead.

use cdts_algebra::MotorChart;
mod common;

use cdts_algebra::BladeMatrices;
use cdts_algebra::{AlgebraError, Coefficients, Generator, LogConvention, RigidMotion};
use cdts_cga::Motor;
use cdts_dq::DualQuaternion;
use common::*;
use nalgebra::{DMatrix, SMatrix};

type Dq = DualQuaternion<f64>;

fn dq(v: &serde_json::Value) -> Dq {
    Dq::from_coefficients(&Coefficients::from_iterator(numbers(v)))
}

fn assert_close(ours: &[f64], theirs: &[f64], tol: f64, what: &str) {
    assert_eq!(ours.len(), theirs.len(), "{what}: length");
    let err = ours.iter().zip(theirs).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(err <= tol, "{what}: max error {err:e}\n ours   {ours:?}\n theirs {theirs:?}");
}

#[test]
fn dq_products_conjugates_norm_inverse() {
    let data = reference("dqrobotics_algebra_and_cdts.json");
    let m = &data["mul"];
    let (a, b) = (dq(&m["a"]), dq(&m["b"]));
    assert_close((a * b).vec8().as_slice(), &numbers(&m["a*b"]), 1e-12, "a*b");
    assert_close(a.conj().vec8().as_slice(), &numbers(&m["conj(a)"]), 0.0, "conj");
    assert_close(a.sharp().vec8().as_slice(), &numbers(&m["sharp(a)"]), 0.0, "sharp");
    assert_close(a.norm().vec8().as_slice(), &numbers(&m["norm(a)"]), 1e-12, "norm");
    assert_close(a.inv().unwrap().vec8().as_slice(), &numbers(&m["inv(a)"]), 1e-12, "inv");
    assert_close(a.normalize().unwrap().vec8().as_slice(), &numbers(&m["normalize(a)"]), 1e-12, "normalize");
    // H+8 / H-8 (hamiplus8 / haminus8) reproduce the product.
    assert_close((a.hamiplus8() * b.vec8()).as_slice(), &numbers(&m["a*b"]), 1e-12, "hamiplus8");
    assert_close((b.haminus8() * a.vec8()).as_slice(), &numbers(&m["a*b"]), 1e-12, "haminus8");
}

#[test]
fn dq_log_exp_pow_at_the_edge_cases() {
    let data = reference("dqrobotics_algebra_and_cdts.json");
    let cases = data["log_exp_pow"].as_object().unwrap();
    assert_eq!(cases.len(), 6);
    let c = LogConvention::Decoupled;
    for (name, case) in cases {
        let x = dq(&case["x"]);
        let translation: Vec<f64> = numbers(&case["translation"])[1..4].to_vec();
        assert_close(x.translation_vector().as_slice(), &translation, 1e-12, &format!("{name}: translation"));
        assert_close(x.rotation().vec8().as_slice(), &numbers(&case["rotation"]), 0.0, &format!("{name}: rotation"));
        if name == "minus_one" {
            // DQ Robotics: log(-1) = 0, pow(-1, ½) = 1, and exp(log(-1)) = 1 ≠ -1. The logarithm of
            // a full turn is not unique; we report it.
            assert!(matches!(x.log(c), Err(AlgebraError::FullTurn { .. })));
            assert!(matches!(x.pow(0.5, c), Err(AlgebraError::FullTurn { .. })));
            assert_close(
                &numbers(&case["exp(log x)"]),
                Dq::identity().vec8().as_slice(),
                0.0,
                "DQ Robotics' exp(log(-1))",
            );
            continue;
        }
        assert!((x.rotation_angle() - case["rotation_angle"].as_f64().unwrap()).abs() < 1e-12, "{name}: angle");
        if case["rotation_angle"].as_f64().unwrap() > 0.0 {
            let axis: Vec<f64> = numbers(&case["rotation_axis"])[1..4].to_vec();
            assert_close(x.rotation_axis().as_slice(), &axis, 1e-12, &format!("{name}: axis"));
        }
        assert_close(x.log_pure(c).unwrap().vec8().as_slice(), &numbers(&case["log"]), 1e-12, &format!("{name}: log"));
        let back = Dq::exp(&x.log(c).unwrap(), c);
        assert_close(back.vec8().as_slice(), &numbers(&case["exp(log x)"]), 1e-12, &format!("{name}: exp(log)"));
        assert_close(back.vec8().as_slice(), x.vec8().as_slice(), 1e-15, &format!("{name}: exp(log) = x"));
        let half = x.pow(0.5, c).unwrap();
        assert_close(half.vec8().as_slice(), &numbers(&case["pow0.5"]), 1e-12, &format!("{name}: pow 0.5"));
        assert_close((half * half).vec8().as_slice(), &numbers(&case["pow0.5^2"]), 1e-12, &format!("{name}: pow^2"));
        // The screw square root is exact where the decoupled one is not.
        let screw_half = x.sqrt(LogConvention::Screw).unwrap();
        assert_close(
            (screw_half * screw_half).vec8().as_slice(),
            x.vec8().as_slice(),
            1e-14,
            &format!("{name}: screw sqrt²"),
        );
    }
}

#[test]
fn cga_exp_log_and_jacobians_against_pygafro() {
    let data = reference("pygafro_values.json");
    let c = LogConvention::Decoupled;
    let samples = data["exp_log"].as_array().unwrap();
    assert_eq!(samples.len(), 2);
    for (k, s) in samples.iter().enumerate() {
        let g = Generator::from_iterator(numbers(&s["generator"]));
        let (m, jexp) = Motor::exp_with_jacobian(&g, c);
        assert_close(m.c.as_slice(), &numbers(&s["exp"]), 1e-12, &format!("exp {k}"));
        let theirs_jexp = matrix(&s["exp_jacobian"]);
        let ours_jexp = DMatrix::from_iterator(8, 6, jexp.iter().copied());
        assert_close(ours_jexp.as_slice(), theirs_jexp.as_slice(), 1e-12, &format!("exp Jacobian {k}"));

        let (log, jlog) = m.log_with_jacobian(c).unwrap();
        // gafro's log takes θ from acos(s) and loses ~1e-10 here; ours returns the generator.
        assert_close(log.as_slice(), g.as_slice(), 1e-15, &format!("log(exp g) = g {k}"));
        assert_close(log.as_slice(), &numbers(&s["log_of_exp"]), 1e-9, &format!("gafro log {k}"));
        // gafro extends the log off the unit manifold by acos(s); we use atan2(|v|, s). Both are
        // exact along the manifold: compare the Jacobians on its tangent space (columns of the
        // exp Jacobian), and the translation rows (the same bilinear extension) directly.
        let theirs_jlog = matrix(&s["log_jacobian"]);
        let ours_jlog = DMatrix::from_iterator(6, 8, jlog.iter().copied());
        let tangent_ours = &ours_jlog * &ours_jexp;
        let tangent_theirs = &theirs_jlog * &ours_jexp;
        assert_close(
            tangent_ours.as_slice(),
            tangent_theirs.as_slice(),
            1e-9,
            &format!("log Jacobian on the tangent space {k}"),
        );
        assert_close(
            tangent_ours.as_slice(),
            DMatrix::<f64>::identity(6, 6).as_slice(),
            1e-13,
            &format!("J_log J_exp = I {k}"),
        );
        let rows = |m: &DMatrix<f64>| m.rows(3, 3).into_owned();
        assert_close(
            rows(&ours_jlog).as_slice(),
            rows(&theirs_jlog).as_slice(),
            1e-12,
            &format!("log Jacobian translation rows {k}"),
        );
        // Our log Jacobian is the derivative of our log: central differences.
        assert!(log_jacobian_error(&m, c) < 1e-7);
    }
}

#[test]
fn bad_input_gives_typed_errors() {
    for c in LogConvention::ALL {
        let nan = Dq::from_vec8([f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        assert!(matches!(nan.log(c), Err(AlgebraError::NonFinite { .. })));
        let inf = Motor::new([1.0, 0.0, 0.0, 0.0, f64::INFINITY, 0.0, 0.0, 0.0]);
        assert!(matches!(inf.log_with_jacobian(c), Err(AlgebraError::NonFinite { .. })));
        let twice = Dq::from_vec8([2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        match twice.log(c) {
            Err(e @ AlgebraError::NotUnit { .. }) => assert!(e.to_string().contains("not a unit motor")),
            other => panic!("expected NotUnit, got {other:?}"),
        }
        // r·d ≠ 0: not a rigid motion.
        let sheared = Motor::new([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1]);
        assert!(matches!(sheared.log(c), Err(AlgebraError::NotUnit { .. })));
        assert!(matches!((-Motor::<f64>::identity()).log(c), Err(AlgebraError::FullTurn { .. })));
    }
    assert!(matches!(Dq::from_vec8([0.0; 8]).inv(), Err(AlgebraError::Degenerate { .. })));
    assert!(matches!(Dq::from_vec8([0.0; 8]).normalize(), Err(AlgebraError::Degenerate { .. })));
    assert!(matches!(Dq::from_vec8([f64::NAN; 8]).normalize(), Err(AlgebraError::NonFinite { .. })));
    // A non-unit motor is normalized back onto the manifold, where log works again.
    let m = Motor::<f64>::exp(&Generator::from([0.1, 0.2, 0.3, 1.0, 2.0, 3.0]), LogConvention::Screw) * 1.7;
    assert!(m.log(LogConvention::Screw).is_err());
    assert!(m.normalize().unwrap().log(LogConvention::Screw).is_ok());
    let _: SMatrix<f64, 8, 8> = Dq::reverse_matrix();
}
