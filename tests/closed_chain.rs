//! Closed-chain forward dynamics (two Pandas welded to one plate) against Pinocchio's
//! `constraintDynamics` (tests/data/pinocchio_closed_chain.json) at 1e-9 relative, in every
//! algebra and backend, and its physics: the closure holds at the reference states, the welds'
//! accelerations agree, and the multipliers balance the plate.

mod common;

use cdts_algebra::{Canonical, Native};
use cdts_core::dynamics::{ClosedChain, ClosedChainError, Plate, PlateState};
use cdts_core::kinematics::{KinematicsBackend, OwnKinematics};
use cdts_core::robot::{panda, Pose};
use common::{numbers, reference};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};

fn pose(v: &serde_json::Value) -> Pose {
    let q = numbers(&v["quaternion"]);
    let t = numbers(&v["translation"]);
    Pose {
        rotation: UnitQuaternion::from_quaternion(Quaternion::new(q[0], q[1], q[2], q[3])),
        translation: Vector3::new(t[0], t[1], t[2]),
    }
}

fn vec3(v: &serde_json::Value) -> Vector3<f64> {
    let x = numbers(v);
    Vector3::new(x[0], x[1], x[2])
}

fn chain<A: OwnKinematics<Scalar = f64>, B: KinematicsBackend>(data: &serde_json::Value) -> ClosedChain<A, B> {
    let model = panda(data["ee_frame"].as_str().unwrap()).unwrap();
    let bases: Vec<Pose> = data["bases"].as_array().unwrap().iter().map(pose).collect();
    let plate = Plate::cuboid(data["plate"]["mass"].as_f64().unwrap(), vec3(&data["plate"]["size"]));
    ClosedChain::new([(model.clone(), bases[0]), (model, bases[1])], plate, [Pose::identity(); 2])
}

fn plate_state(v: &serde_json::Value) -> PlateState {
    let p = pose(v);
    PlateState {
        position: p.translation,
        rotation: p.rotation,
        velocity: vec3(&v["velocity"]),
        angular_velocity: vec3(&v["angular_velocity"]),
    }
}

fn relative(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
    a.iter().zip(b).fold(0.0_f64, |e, (x, y)| e.max((x - y).abs())) / scale
}

fn against_pinocchio<A: OwnKinematics<Scalar = f64>, B: KinematicsBackend>() -> f64 {
    let data = reference("pinocchio_closed_chain.json");
    let mut cc = chain::<A, B>(&data);
    let mut s = cc.state();
    let mut worst = 0.0_f64;
    for sample in data["samples"].as_array().unwrap() {
        cc.grasps = [pose(&sample["grasps"][0]), pose(&sample["grasps"][1])];
        let plate = plate_state(&sample["plate"]);
        let (q, v, tau) = (numbers(&sample["q"]), numbers(&sample["v"]), numbers(&sample["tau"]));
        cc.forward(&q, &v, &tau, &plate, &mut s).unwrap();
        for k in 0..2 {
            assert!(s.weld_error[k].amax() < 1e-12, "the reference state is closed: {}", s.weld_error[k]);
            assert!(
                s.weld_rate_error[k].amax() < 1e-12,
                "and moves in the welds' null space: {}",
                s.weld_rate_error[k]
            );
        }
        worst = worst.max(relative(&s.ddq, &numbers(&sample["ddq"])));
        worst = worst.max(relative(s.plate_acceleration.as_slice(), &numbers(&sample["plate_acceleration"])));
        worst = worst
            .max(relative(s.plate_angular_acceleration.as_slice(), &numbers(&sample["plate_angular_acceleration"])));
        // The plate's Newton equation: m a_c = m g - Σ f_k.
        let force: Vector3<f64> = s.weld_wrench.iter().map(|w| w.fixed_rows::<3>(0).into_owned()).sum();
        let newton = cc.plate.mass * (s.plate_acceleration - cc.gravity()) + force;
        assert!(newton.amax() < 1e-9, "Newton: {newton}");
    }
    worst
}

#[test]
fn closed_chain_matches_pinocchio_constraint_dynamics() {
    let errors = [
        against_pinocchio::<cdts_dq::DualQuaternion<f64>, Native>(),
        against_pinocchio::<cdts_cga::Motor<f64>, Native>(),
        against_pinocchio::<cdts_pga::Motor<f64>, Native>(),
        against_pinocchio::<cdts_dq::DualQuaternion<f64>, Canonical>(),
        against_pinocchio::<cdts_cga::Motor<f64>, Canonical>(),
        against_pinocchio::<cdts_pga::Motor<f64>, Canonical>(),
    ];
    eprintln!("relative deviation from Pinocchio: {errors:?}");
    for e in errors {
        assert!(e < 1e-9, "relative deviation from Pinocchio {e:e}");
    }
}

#[test]
fn bad_closed_chain_input_is_a_typed_error() {
    let data = reference("pinocchio_closed_chain.json");
    let cc = chain::<cdts_dq::DualQuaternion<f64>, Native>(&data);
    let mut s = cc.state();
    let sample = &data["samples"][0];
    let plate = plate_state(&sample["plate"]);
    let (q, v, tau) = (numbers(&sample["q"]), numbers(&sample["v"]), numbers(&sample["tau"]));
    assert!(matches!(cc.forward(&q[..13], &v, &tau, &plate, &mut s), Err(ClosedChainError::Dimension { .. })));
    let mut nan = plate;
    nan.velocity.x = f64::NAN;
    assert!(matches!(cc.forward(&q, &v, &tau, &nan, &mut s), Err(ClosedChainError::Plate(_))));
    let mut bad = q.clone();
    bad[9] = f64::INFINITY;
    assert!(matches!(cc.forward(&bad, &v, &tau, &plate, &mut s), Err(ClosedChainError::Arm { arm: 1, .. })));
    let mut massless = cc.clone();
    massless.plate.mass = 0.0;
    assert!(matches!(massless.forward(&q, &v, &tau, &plate, &mut s), Err(ClosedChainError::Plate(_))));
}

#[test]
fn the_plate_a_hand_holds_is_the_reference_plate_and_closes_its_weld() {
    let data = reference("pinocchio_closed_chain.json");
    let mut cc = chain::<cdts_cga::Motor<f64>, Native>(&data);
    for sample in data["samples"].as_array().unwrap() {
        cc.grasps = [pose(&sample["grasps"][0]), pose(&sample["grasps"][1])];
        let (q, v) = (numbers(&sample["q"]), numbers(&sample["v"]));
        let expected = plate_state(&sample["plate"]);
        for (arm, range) in [(0, 0..7), (1, 7..14)] {
            let held = cc.plate_state(arm, &q[range.clone()], &v[range]).unwrap();
            let velocity = (held.velocity - expected.velocity).amax();
            let angular = (held.angular_velocity - expected.angular_velocity).amax();
            assert!((held.position - expected.position).amax() < 1e-12, "arm {arm}");
            assert!(held.rotation.angle_to(&expected.rotation) < 1e-12, "arm {arm}");
            assert!(velocity.max(angular) < 1e-12, "arm {arm}: {velocity:e} {angular:e}");
        }
    }
    let q = numbers(&data["samples"][0]["q"]);
    assert!(matches!(cc.plate_state(0, &q[..7], &[0.0; 6]), Err(ClosedChainError::Arm { arm: 0, .. })));
    assert_eq!(cc.plate_state(2, &q[..7], &[0.0; 7]), Err(ClosedChainError::ArmIndex { found: 2 }));
    assert_eq!(cc.plate_pose(7, &q[..7]).map(|_| ()), Err(ClosedChainError::ArmIndex { found: 7 }));
}

#[test]
fn a_load_on_the_plate_enters_its_newton_and_euler_equations() {
    use nalgebra::Vector6;
    let data = reference("pinocchio_closed_chain.json");
    let mut cc = chain::<cdts_dq::DualQuaternion<f64>, Native>(&data);
    let mut s = cc.state();
    let load = Vector6::new(8.0, 0.0, -10.0, 0.3, -0.2, 0.5);
    for sample in data["samples"].as_array().unwrap() {
        cc.grasps = [pose(&sample["grasps"][0]), pose(&sample["grasps"][1])];
        let plate = plate_state(&sample["plate"]);
        let (q, v, tau) = (numbers(&sample["q"]), numbers(&sample["v"]), numbers(&sample["tau"]));
        cc.forward_loaded(&q, &v, &tau, &plate, &load, &mut s).unwrap();
        let (f, n) = (load.fixed_rows::<3>(0).into_owned(), load.fixed_rows::<3>(3).into_owned());
        // m a_c = m g + f - Σ f_k.
        let welds: Vector3<f64> = s.weld_wrench.iter().map(|w| w.fixed_rows::<3>(0).into_owned()).sum();
        let newton = cc.plate.mass * (s.plate_acceleration - cc.gravity()) - f + welds;
        // I α + ω × I ω = n - Σ (r_k × f_k + n_k), r_k = R t_k.
        let r = plate.rotation.to_rotation_matrix().into_inner();
        let inertia = r * cc.plate.inertia * r.transpose();
        let w = plate.angular_velocity;
        let mut moment = n;
        for (k, wrench) in s.weld_wrench.iter().enumerate() {
            let arm = plate.rotation * cc.grasps[k].translation;
            moment -= arm.cross(&wrench.fixed_rows::<3>(0).into_owned()) + wrench.fixed_rows::<3>(3);
        }
        let euler = inertia * s.plate_angular_acceleration + w.cross(&(inertia * w)) - moment;
        assert!(newton.amax() < 1e-9 && euler.amax() < 1e-9, "Newton {newton}, Euler {euler}");
    }
    let plate = plate_state(&data["samples"][0]["plate"]);
    let q = numbers(&data["samples"][0]["q"]);
    let bad = Vector6::new(f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0);
    assert!(matches!(cc.forward_loaded(&q, &q, &q, &plate, &bad, &mut s), Err(ClosedChainError::Plate(_))));
}
