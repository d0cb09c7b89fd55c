//! The Jacobians' time derivatives against the peers' numbers (tests/data/jacobian_derivatives.json,
//! written by the script beside it), at 1e-12: Pinocchio's `getFrameJacobianTimeVariation` in its
//! three frames, in every algebra and backend, and DQ Robotics' `pose_jacobian_derivative` (the
//! analytic 8 x 7 Jacobian's derivative of the dual quaternion, up to the pose's sign). Each set
//! includes the stretched Panda (q = 0, singular).

mod common;

use cdts_algebra::{Canonical, Native, RigidMotion};
use cdts_core::kinematics::{Chain, KinematicsBackend, Rates, TwistFrame};
use cdts_core::robot::{panda, Pose};
use common::{matrix, numbers, reference};
use nalgebra::DMatrix;

const TOLERANCE: f64 = 1e-12;

fn frame(name: &str) -> TwistFrame {
    match name {
        "world" => TwistFrame::World,
        "local_world_aligned" => TwistFrame::LocalWorldAligned,
        _ => TwistFrame::Local,
    }
}

fn check_pinocchio<A: Rates, B: KinematicsBackend>() -> usize {
    let data = reference("jacobian_derivatives.json");
    let set = &data["pinocchio"];
    let chain = Chain::<A, B>::new(panda(set["frame"].as_str().unwrap()).unwrap(), &Pose::identity());
    let rates = chain.rates();
    let mut state = rates.state();
    let mut checked = 0;
    for sample in set["samples"].as_array().unwrap() {
        let (q, v) = (numbers(&sample["q"]), numbers(&sample["v"]));
        rates.evaluate(&q, &v, &mut state).unwrap();
        for (name, expected) in sample["jacobian_dot"].as_object().unwrap() {
            let expected = matrix(expected);
            let ours = state.twist_jacobian_derivative(frame(name));
            let ours = DMatrix::from_column_slice(6, ours.ncols(), ours.as_slice());
            let err = (&ours - &expected).amax();
            assert!(err < TOLERANCE * (1.0 + expected.amax()), "{} {name}: {err:e}", A::NAME);
            checked += 1;
        }
    }
    checked
}

#[test]
fn geometric_jacobian_derivatives_match_pinocchio_in_every_algebra_and_backend() {
    type Dq = cdts_dq::DualQuaternion<f64>;
    type Cga = cdts_cga::Motor<f64>;
    type Pga = cdts_pga::Motor<f64>;
    let checked = [
        check_pinocchio::<Dq, Native>(),
        check_pinocchio::<Cga, Native>(),
        check_pinocchio::<Pga, Native>(),
        check_pinocchio::<Dq, Canonical>(),
        check_pinocchio::<Cga, Canonical>(),
        check_pinocchio::<Pga, Canonical>(),
    ];
    assert!(checked.iter().all(|&n| n == 27), "9 states x 3 frames each: {checked:?}");
}

#[test]
fn pose_jacobian_derivative_matches_dqrobotics() {
    let data = reference("jacobian_derivatives.json");
    let set = &data["dqrobotics"];
    let chain =
        Chain::<cdts_dq::DualQuaternion<f64>>::new(panda(set["frame"].as_str().unwrap()).unwrap(), &Pose::identity());
    let rates = chain.rates();
    let mut state = rates.state();
    let samples = set["samples"].as_array().unwrap();
    for sample in samples {
        let (q, dq) = (numbers(&sample["q"]), numbers(&sample["dq"]));
        rates.evaluate(&q, &dq, &mut state).unwrap();
        let fkm = numbers(&sample["fkm"]);
        let ours_pose = state.ee.coefficients();
        let sign = if ours_pose.iter().zip(&fkm).map(|(a, b)| a * b).sum::<f64>() < 0.0 { -1.0 } else { 1.0 };
        let pose_err = ours_pose.iter().zip(&fkm).map(|(a, b)| (a - sign * b).abs()).fold(0.0, f64::max);
        assert!(pose_err < TOLERANCE, "fkm: {pose_err:e}");
        let expected = matrix(&sample["pose_jacobian_derivative"]) * sign;
        let err = (&state.jacobian_dot - &expected).amax();
        assert!(err < TOLERANCE, "pose_jacobian_derivative: {err:e}");
    }
    assert_eq!(samples.len(), 9);
}
