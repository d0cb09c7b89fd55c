//! Panda kinematics against pygafro, DQ Robotics and Pinocchio (tests/data/panda_three_libraries.json),
//! for every algebra (CGA, DQ, PGA) and both backends, at 1e-12.

use cdts_algebra::MotorBackend;
use cdts_algebra::MotorChart;
use cdts_api::each_backend;
use cdts_core::space::CdtsBackend;
mod common;

use cdts_algebra::{Isomorphism, MotorAlgebra, RigidMotion};
use cdts_cga::Motor;
use cdts_core::kinematics::Chain;
use cdts_core::robot::{panda, Pose};
use cdts_dq::DualQuaternion;
use common::*;
use nalgebra::{DMatrix, Vector3};

type Dq = DualQuaternion<f64>;
type Cga = Motor<f64>;

fn max_diff(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    assert_eq!(a.shape(), b.shape());
    (a - b).amax()
}

fn gafro_and_pinocchio<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>() {
    let data = reference("panda_three_libraries.json");
    let chain = Chain::<A>::new(panda("panda_hand_tcp").unwrap(), &Pose::identity()).with_backend::<B>();
    let mut state = chain.state();
    let to_cga = |c: &nalgebra::SVector<f64, 8>| Isomorphism::<A, Cga>::map_coefficients(c);
    for sample in data["single"].as_array().unwrap() {
        let q = numbers(&sample["q"]);
        chain.evaluate(&q, &mut state).unwrap();
        let g = &sample["pygafro"];
        let ours = to_cga(&state.ee.coefficients());
        let theirs = nalgebra::SVector::<f64, 8>::from_iterator(numbers(&g["ee_motor"]));
        assert!(pose_distance(&ours, &theirs) < 1e-12, "{}: ee motor", A::NAME);
        // The analytic Jacobian, mapped to CGA, with the same sign as the motor.
        let sign = if (ours - theirs).amax() < 1e-9 { 1.0 } else { -1.0 };
        let jac =
            DMatrix::from_fn(8, 7, |r, k| to_cga(&state.jacobian.fixed_view::<8, 1>(0, k).into_owned())[r] * sign);
        assert!(max_diff(&jac, &matrix(&g["analytic_jacobian"])) < 1e-12, "{}: analytic Jacobian", A::NAME);
        assert!(
            max_diff(&DMatrix::from_iterator(4, 4, state.ee.to_homogeneous().iter().copied()), &matrix(&g["ee_T"]))
                < 1e-12
        );
        // pygafro's geometric Jacobian [e12, e13, e23, e1i, e2i, e3i] = WORLD [wz, -wy, wx, vx, vy, vz].
        let world = chain.geometric_jacobian_world(&state);
        let gg = matrix(&g["geometric_jacobian"]);
        for k in 0..7 {
            let expected = [world[(5, k)], -world[(4, k)], world[(3, k)], world[(0, k)], world[(1, k)], world[(2, k)]];
            for (r, e) in expected.iter().enumerate() {
                assert!((gg[(r, k)] - e).abs() < 1e-12, "{}: geometric Jacobian", A::NAME);
            }
        }
        // Pinocchio: tcp position/rotation and LOCAL_WORLD_ALIGNED Jacobian.
        let p = &sample["pinocchio"]["panda_hand_tcp"];
        let (rot, t) = state.ee.to_rotation_translation();
        assert!((t - Vector3::from_iterator(numbers(&p["p"]))).amax() < 1e-12);
        assert!(max_diff(&DMatrix::from_iterator(3, 3, rot.iter().copied()), &matrix(&p["R"])) < 1e-12);
        let lwa = chain.geometric_jacobian_local_world_aligned(&state);
        let lwa = DMatrix::from_iterator(6, 7, lwa.iter().copied());
        assert!(max_diff(&lwa, &matrix(&sample["pinocchio"]["tcp_jacobian_LWA"])) < 1e-12, "{}: LWA", A::NAME);
    }
}

fn dq_robotics<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>() {
    let data = reference("panda_three_libraries.json");
    let base = Pose { translation: Vector3::new(0.0413, 0.0, 0.0), ..Pose::identity() };
    let chain = Chain::<A>::new(panda("panda_link8").unwrap(), &base).with_backend::<B>();
    let mut state = chain.state();
    let to_dq = |c: &nalgebra::SVector<f64, 8>| Isomorphism::<A, Dq>::map_coefficients(c);
    for sample in data["single"].as_array().unwrap() {
        let q = numbers(&sample["q"]);
        chain.evaluate(&q, &mut state).unwrap();
        let d = &sample["dqrobotics"];
        let ours = to_dq(&state.ee.coefficients());
        let theirs = nalgebra::SVector::<f64, 8>::from_iterator(numbers(&d["fkm"]));
        assert!(pose_distance(&ours, &theirs) < 1e-12, "{}: fkm", A::NAME);
        let sign = if (ours - theirs).amax() < 1e-9 { 1.0 } else { -1.0 };
        let jac = DMatrix::from_fn(8, 7, |r, k| to_dq(&state.jacobian.fixed_view::<8, 1>(0, k).into_owned())[r] * sign);
        assert!(max_diff(&jac, &matrix(&d["pose_jacobian"])) < 1e-12, "{}: pose_jacobian", A::NAME);
        for (name, frame) in [("panda_link8", "panda_link8"), ("panda_hand", "panda_hand")] {
            let c = Chain::<A>::new(panda(frame).unwrap(), &Pose::identity()).with_backend::<B>();
            let (rot, t) = c.forward(&q).unwrap().to_rotation_translation();
            let p = &sample["pinocchio"][name];
            assert!((t - Vector3::from_iterator(numbers(&p["p"]))).amax() < 1e-12);
            assert!(max_diff(&DMatrix::from_iterator(3, 3, rot.iter().copied()), &matrix(&p["R"])) < 1e-12);
        }
    }
}

#[test]
fn panda_matches_pygafro_and_pinocchio() {
    each_backend!(B => {
        gafro_and_pinocchio::<Cga, B>();
        gafro_and_pinocchio::<Dq, B>();
        gafro_and_pinocchio::<cdts_pga::Motor<f64>, B>();
    });
}

#[test]
fn panda_matches_dq_robotics() {
    each_backend!(B => {
        let _backend = B::NAME;
        dq_robotics::<Cga, B>();
        dq_robotics::<Dq, B>();
        dq_robotics::<cdts_pga::Motor<f64>, B>();
    });
}

#[test]
fn frames_at_zero() {
    let q = [0.0; 7];
    let tcp = Chain::<Cga>::new(panda("panda_hand_tcp").unwrap(), &Pose::identity()).forward(&q).unwrap();
    assert!((tcp.translation() - Vector3::new(0.088, 0.0, 0.8226)).norm() < 1e-12);
    let flange = Chain::<Dq>::new(panda("panda_link8").unwrap(), &Pose::identity()).forward(&q).unwrap();
    assert!((flange.translation() - Vector3::new(0.088, 0.0, 0.926)).norm() < 1e-12);
}
