//! Rigid-body dynamics against Pinocchio (tests/data/pinocchio_dynamics.json) at 1e-9, both
//! algebras, and its consistency: forward inverts inverse dynamics, M is symmetric positive
//! definite, energy is conserved without torque and gravity.

mod common;

use cdts_algebra::MotorAlgebra;
use cdts_api::each_backend;
use cdts_cga::Motor;
use cdts_core::dynamics::{Dynamics, DynamicsError};
use cdts_core::robot::{panda, Pose};
use cdts_core::space::CdtsBackend;
use cdts_dq::DualQuaternion;
use common::*;
use nalgebra::{DMatrix, DVector, Vector3};

fn against_pinocchio<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>() {
    let data = reference("pinocchio_dynamics.json");
    let dynamics = Dynamics::<A>::new(panda("panda_hand_tcp").unwrap(), &Pose::identity()).with_backend::<B>();
    let masses = numbers(&data["masses"]);
    for (joint, m) in dynamics.chain().model().joints.iter().zip(&masses) {
        assert!((joint.inertial.unwrap().mass - m).abs() < 1e-12, "{}: mass", joint.name);
    }
    let mut s = dynamics.state();
    let (mut tau, mut g, mut ddq) = ([0.0; 7], [0.0; 7], [0.0; 7]);
    let mut m = DMatrix::zeros(7, 7);
    for sample in data["samples"].as_array().unwrap() {
        let (q, v, a, tau_in) =
            (numbers(&sample["q"]), numbers(&sample["v"]), numbers(&sample["a"]), numbers(&sample["tau_in"]));
        dynamics.rnea(&q, &v, &a, &mut s, &mut tau).unwrap();
        let close = |x: &[f64], key: &str| {
            let y = numbers(&sample[key]);
            let err = x.iter().zip(&y).fold(0.0_f64, |e, (a, b)| e.max((a - b).abs()));
            assert!(err < 1e-9, "{} {key}: {err}", A::NAME);
        };
        close(&tau, "rnea_tau");
        dynamics.gravity_torque(&q, &mut s, &mut g).unwrap();
        close(&g, "gravity_tau");
        dynamics.mass_matrix(&q, &mut s, &mut m).unwrap();
        assert!((&m - matrix(&sample["mass_matrix"])).amax() < 1e-9, "{}: mass matrix", A::NAME);
        dynamics.forward(&q, &v, &tau_in, &mut s, &mut ddq).unwrap();
        close(&ddq, "aba_ddq");
    }
}

#[test]
fn dynamics_match_pinocchio() {
    each_backend!(B => {
        against_pinocchio::<Motor<f64>, B>();
        against_pinocchio::<DualQuaternion<f64>, B>();
        against_pinocchio::<cdts_pga::Motor<f64>, B>();
    });
}

/// `|x - y|∞ / max(1, |y|∞)`.
fn relative(x: &[f64], y: &[f64]) -> f64 {
    let scale = y.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
    x.iter().zip(y).fold(0.0_f64, |e, (a, b)| e.max((a - b).abs())) / scale
}

/// bolt's left leg: its foot has zero mass but rotational inertia, which must be kept (dropping it
/// put M, RNEA and ABA 2.3e-3 off Pinocchio).
#[test]
fn a_massless_body_with_inertia_matches_pinocchio() {
    let data = reference("pinocchio_bolt.json");
    let text = std::fs::read_to_string(format!("{}/tests/data/bolt.urdf", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let model = cdts_core::robot::ArmModel::from_urdf_str(&text, "FL_FOOT").unwrap();
    let names: Vec<&str> = model.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(serde_json::json!(names), data["joints"]);
    let dynamics = Dynamics::<Motor<f64>>::new(model, &Pose::identity());
    let mut s = dynamics.state();
    let (mut tau, mut g, mut ddq) = ([0.0; 3], [0.0; 3], [0.0; 3]);
    let mut m = DMatrix::zeros(3, 3);
    for sample in data["samples"].as_array().unwrap() {
        let (q, v, a, tau_in) =
            (numbers(&sample["q"]), numbers(&sample["v"]), numbers(&sample["a"]), numbers(&sample["tau"]));
        dynamics.rnea(&q, &v, &a, &mut s, &mut tau).unwrap();
        dynamics.gravity_torque(&q, &mut s, &mut g).unwrap();
        dynamics.mass_matrix(&q, &mut s, &mut m).unwrap();
        dynamics.forward(&q, &v, &tau_in, &mut s, &mut ddq).unwrap();
        let theirs = matrix(&sample["mass_matrix"]);
        assert!(relative(m.as_slice(), theirs.as_slice()) < 1e-12, "mass matrix");
        for (ours, key) in [(&tau[..], "rnea_tau"), (&g[..], "gravity_tau"), (&ddq[..], "aba_ddq")] {
            let err = relative(ours, &numbers(&sample[key]));
            assert!(err < 1e-12, "{key}: {err:e}");
        }
    }
}

#[test]
fn forward_inverts_inverse_dynamics_and_the_mass_matrix_is_spd() {
    // A tilted base: gravity is no longer along the first joint axis.
    let base = Pose {
        rotation: nalgebra::UnitQuaternion::from_scaled_axis(Vector3::new(0.3, -0.2, 0.1)),
        translation: Vector3::new(0.1, 0.4, 0.0),
    };
    let dynamics = Dynamics::<Motor<f64>>::new(panda("panda_hand_tcp").unwrap(), &base);
    let mut s = dynamics.state();
    for k in 0..20 {
        let q: Vec<f64> = (0..7).map(|i| ((k * 7 + i) as f64 * 0.37).sin() * 1.5).collect();
        let v: Vec<f64> = (0..7).map(|i| ((k + i) as f64 * 0.91).cos()).collect();
        let a: Vec<f64> = (0..7).map(|i| ((k * 3 + i) as f64 * 0.53).sin() * 2.0).collect();
        let mut tau = [0.0; 7];
        dynamics.rnea(&q, &v, &a, &mut s, &mut tau).unwrap();
        let mut ddq = [0.0; 7];
        dynamics.forward(&q, &v, &tau, &mut s, &mut ddq).unwrap();
        let err = ddq.iter().zip(&a).fold(0.0_f64, |e, (x, y)| e.max((x - y).abs()));
        assert!(err < 1e-10, "{err}");
        let mut m = DMatrix::zeros(7, 7);
        dynamics.mass_matrix(&q, &mut s, &mut m).unwrap();
        assert!((&m - m.transpose()).amax() < 1e-14);
        assert!(m.clone().symmetric_eigen().eigenvalues.iter().all(|e| *e > 0.0));
        // M a = RNEA(q, 0, a) without gravity.
        let mut no_gravity = dynamics.clone();
        no_gravity.gravity = Vector3::zeros();
        let mut ma = [0.0; 7];
        no_gravity.rnea(&q, &[0.0; 7], &a, &mut s, &mut ma).unwrap();
        let expected = &m * DVector::from_column_slice(&a);
        assert!(ma.iter().zip(expected.iter()).all(|(x, y)| (x - y).abs() < 1e-12));
    }
}

#[test]
fn energy_is_conserved_without_torque_and_gravity() {
    let mut dynamics = Dynamics::<DualQuaternion<f64>>::new(panda("panda_hand_tcp").unwrap(), &Pose::identity());
    dynamics.gravity = Vector3::zeros();
    let mut s = dynamics.state();
    let energy = |q: &[f64], v: &[f64], s: &mut cdts_core::dynamics::DynamicsState<DualQuaternion<f64>>| {
        let mut m = DMatrix::zeros(7, 7);
        dynamics.mass_matrix(q, s, &mut m).unwrap();
        let v = DVector::from_column_slice(v);
        0.5 * v.dot(&(m * &v))
    };
    // Classical RK4: the energy drift shrinks as dt⁴.
    let drift = |dt: f64, s: &mut cdts_core::dynamics::DynamicsState<DualQuaternion<f64>>| {
        let mut q = vec![0.1, -0.5, 0.3, -2.0, 0.2, 1.5, 0.4];
        let mut v = vec![0.8, -0.6, 0.5, 0.7, -0.9, 0.4, 1.0];
        let e0 = energy(&q, &v, s);
        let steps = (0.5 / dt).round() as usize;
        let f = |q: &[f64], v: &[f64], s: &mut _| {
            let mut a = [0.0; 7];
            dynamics.forward(q, v, &[0.0; 7], s, &mut a).unwrap();
            a
        };
        for _ in 0..steps {
            let add = |x: &[f64], d: &[f64], h: f64| -> Vec<f64> { x.iter().zip(d).map(|(a, b)| a + h * b).collect() };
            let a1 = f(&q, &v, s);
            let (q2, v2) = (add(&q, &v, dt / 2.0), add(&v, &a1, dt / 2.0));
            let a2 = f(&q2, &v2, s);
            let (q3, v3) = (add(&q, &v2, dt / 2.0), add(&v, &a2, dt / 2.0));
            let a3 = f(&q3, &v3, s);
            let (q4, v4) = (add(&q, &v3, dt), add(&v, &a3, dt));
            let a4 = f(&q4, &v4, s);
            for i in 0..7 {
                q[i] += dt / 6.0 * (v[i] + 2.0 * v2[i] + 2.0 * v3[i] + v4[i]);
                v[i] += dt / 6.0 * (a1[i] + 2.0 * a2[i] + 2.0 * a3[i] + a4[i]);
            }
        }
        (energy(&q, &v, s) - e0).abs() / e0
    };
    let (coarse, fine) = (drift(0.01, &mut s), drift(0.005, &mut s));
    assert!(fine < 1e-6, "relative drift {fine}");
    // Fourth order: halving the step divides the drift by about 16.
    assert!(coarse / fine > 8.0, "{coarse} / {fine}");
}

#[test]
fn bad_input_is_a_typed_error() {
    let dynamics = Dynamics::<Motor<f64>>::new(panda("panda_hand_tcp").unwrap(), &Pose::identity());
    let mut s = dynamics.state();
    let mut tau = [0.0; 7];
    assert!(matches!(
        dynamics.rnea(&[0.0; 6], &[0.0; 7], &[0.0; 7], &mut s, &mut tau),
        Err(DynamicsError::Kinematics(_))
    ));
    let mut nan = [0.0; 7];
    nan[3] = f64::NAN;
    assert!(matches!(
        dynamics.forward(&[0.0; 7], &nan, &[0.0; 7], &mut s, &mut tau),
        Err(DynamicsError::Kinematics(_))
    ));
    assert!(matches!(dynamics.gravity_torque(&[0.0; 7], &mut s, &mut [0.0; 3]), Err(DynamicsError::Output { .. })));
}

/// `body_force_torque` is the transposed point Jacobian: `τ_i = ∂p/∂q_i · f` for the body's
/// centre of mass `p`, by central differences of its position, at every body of the Panda; on
/// the last body at the end effector's point it is `external_torque`.
#[test]
fn a_force_on_a_body_is_its_point_jacobian_transposed() {
    use cdts_algebra::MotorChart;
    let base = Pose { translation: Vector3::new(0.1, -0.4, 0.2), ..Pose::identity() };
    let dynamics = Dynamics::<DualQuaternion<f64>>::new(panda("panda_hand_tcp").unwrap(), &base);
    let mut s = dynamics.state();
    let (q, force) = ([0.3, -0.5, 0.2, -2.0, 0.4, 1.6, -0.3], Vector3::new(10.0, -20.0, 10.0));
    let (mut tau, zeros) = ([0.0; 7], [0.0; 7]);
    let point_at = |s: &mut cdts_core::dynamics::DynamicsState<DualQuaternion<f64>>,
                    q: &[f64],
                    body: usize,
                    com: &Vector3<f64>| {
        dynamics.rnea(q, &zeros, &zeros, s, &mut [0.0; 7]).unwrap();
        let (r, t) = s.kinematics.frame(body).to_rotation_translation();
        t + r * com
    };
    for body in 0..7 {
        let com = dynamics.chain().model().joints[body].inertial.unwrap().com;
        dynamics.rnea(&q, &zeros, &zeros, &mut s, &mut [0.0; 7]).unwrap();
        dynamics.body_force_torque(&s, body, &com, &force, &mut tau).unwrap();
        for i in 0..7 {
            let h = 1e-6;
            let (mut plus, mut minus) = (q, q);
            plus[i] += h;
            minus[i] -= h;
            let mut scratch = dynamics.state();
            let fd =
                (point_at(&mut scratch, &plus, body, &com) - point_at(&mut scratch, &minus, body, &com)) / (2.0 * h);
            assert!((fd.dot(&force) - tau[i]).abs() < 1e-6, "body {body} joint {i}: {} vs {}", fd.dot(&force), tau[i]);
        }
    }
    let tip = dynamics.chain().model().tip.translation;
    dynamics.body_force_torque(&s, 6, &tip, &force, &mut tau).unwrap();
    let mut at_ee = [0.0; 7];
    dynamics.external_torque(&s, &force, &mut at_ee).unwrap();
    assert!(tau.iter().zip(&at_ee).all(|(a, b)| (a - b).abs() < 1e-12), "{tau:?} {at_ee:?}");
    assert!(matches!(
        dynamics.body_force_torque(&s, 7, &Vector3::zeros(), &force, &mut tau),
        Err(DynamicsError::Body { .. })
    ));
}
