//! The equivalence suite: the DQ and CGA instantiations of the same generic kinematics and CDTS
//! code, mapped by the isomorphism, agree on every quantity at random configurations and random
//! base poses, under each exp/log convention.

mod common;

use cdts_algebra::{Isomorphism, LogConvention, MotorAlgebra};
use cdts_cga::Motor;
use cdts_core::kinematics::{AnalyticJacobian, Chain, TwistFrame};
use cdts_core::robot::{panda, ArmModel, Pose};
use cdts_core::space::{CdtsState, DualArm};
use cdts_dq::DualQuaternion;
use nalgebra::{SMatrix, UnitQuaternion};
use proptest::prelude::*;

type Dq = DualQuaternion<f64>;
type Cga = Motor<f64>;

const TOLERANCE: f64 = 1e-12;

fn pose() -> impl Strategy<Value = Pose> {
    (common::vec3(), common::vec3())
        .prop_map(|(r, t)| Pose { rotation: UnitQuaternion::from_scaled_axis(r * 0.8), translation: t * 0.5 })
}

/// Joint values uniformly inside the Panda's limits, both arms.
fn configuration(model: &ArmModel) -> impl Strategy<Value = Vec<f64>> {
    let ranges: Vec<_> = model.joints.iter().map(|j| j.lower..j.upper).collect();
    (ranges.clone(), ranges).prop_map(|(a, b)| a.into_iter().chain(b).collect())
}

fn pair<A: MotorAlgebra<Scalar = f64>>(model: &ArmModel, b1: &Pose, b2: &Pose, c: LogConvention) -> DualArm<A> {
    DualArm::new(Chain::new(model.clone(), b1), Chain::new(model.clone(), b2), c)
}

/// Maps a CGA motor and its Jacobian to DQ; returns the sign that aligns it with `dq`.
fn check_motor(
    name: &str,
    cga: &Cga,
    cga_j: Option<&AnalyticJacobian<f64>>,
    dq: &Dq,
    dq_j: Option<&AnalyticJacobian<f64>>,
) {
    let mapped = Isomorphism::<Cga, Dq>::map(cga);
    let (plus, minus) =
        ((mapped.coefficients() - dq.coefficients()).amax(), (mapped.coefficients() + dq.coefficients()).amax());
    let sign = if plus <= minus { 1.0 } else { -1.0 };
    assert!(plus.min(minus) < TOLERANCE, "{name}: motors differ by {}", plus.min(minus));
    if let (Some(jc), Some(jd)) = (cga_j, dq_j) {
        let mapped = Isomorphism::<Cga, Dq>::matrix() * jc * sign;
        // Relative to the Jacobian's size: Ja's entries grow like 1/sin(θ/2) of the relative angle.
        let err = (&mapped - jd).amax() / (1.0 + jd.amax());
        assert!(err < TOLERANCE, "{name}: Jacobians differ by {err} (relative; max entry {})", jd.amax());
    }
    // Homogeneous matrices: no sign.
    let err = (cga.to_homogeneous() - dq.to_homogeneous()).amax();
    assert!(err < TOLERANCE, "{name}: homogeneous matrices differ by {err}");
}

fn twist_difference(cga: &CdtsState<Cga>, dq: &CdtsState<Dq>) -> f64 {
    let mut worst = 0.0_f64;
    for frame in [TwistFrame::World, TwistFrame::LocalWorldAligned, TwistFrame::Local] {
        let (rd, ad) = (dq.relative_twist_jacobian(frame), dq.absolute_twist_jacobian(frame));
        let r = cga.relative_twist_jacobian(frame) - &rd;
        let a = cga.absolute_twist_jacobian(frame) - &ad;
        // Relative to the Jacobians' size, as for the analytic ones.
        worst = worst.max(r.amax() / (1.0 + rd.amax())).max(a.amax() / (1.0 + ad.amax()));
    }
    worst
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn dq_and_cga_cdts_agree(q in configuration(&panda("panda_hand_tcp").unwrap()), b1 in pose(), b2 in pose()) {
        let model = panda("panda_hand_tcp").unwrap();
        for c in LogConvention::ALL {
            let (cga, dq) = (pair::<Cga>(&model, &b1, &b2, c), pair::<Dq>(&model, &b1, &b2, c));
            let (mut sc, mut sd) = (cga.state(), dq.state());
            cga.evaluate(&q, &mut sc).unwrap();
            dq.evaluate(&q, &mut sd).unwrap();
            check_motor("M1", &sc.arm1.ee, Some(&sc.arm1.jacobian), &sd.arm1.ee, Some(&sd.arm1.jacobian));
            check_motor("M2", &sc.arm2.ee, Some(&sc.arm2.jacobian), &sd.arm2.ee, Some(&sd.arm2.jacobian));
            check_motor("Mr", &sc.relative, Some(&sc.relative_jacobian), &sd.relative, Some(&sd.relative_jacobian));
            check_motor("Ma", &sc.absolute, Some(&sc.absolute_jacobian), &sd.absolute, Some(&sd.absolute_jacobian));
            for (fc, fd) in sc.arm1.frames().zip(sd.arm1.frames()) {
                check_motor("joint frame", &fc, None, &fd, None);
            }
            let twist = twist_difference(&sc, &sd);
            prop_assert!(twist < TOLERANCE, "geometric Jacobians differ by {}", twist);
        }
    }

    #[test]
    fn dq_and_cga_geometric_jacobians_of_one_arm_agree(q in configuration(&panda("panda_link8").unwrap()), b in pose()) {
        let model = panda("panda_link8").unwrap();
        let (cga, dq) = (Chain::<Cga>::new(model.clone(), &b), Chain::<Dq>::new(model, &b));
        let (mut sc, mut sd) = (cga.state(), dq.state());
        cga.evaluate(&q[..7], &mut sc).unwrap();
        dq.evaluate(&q[..7], &mut sd).unwrap();
        let world = cga.geometric_jacobian_world(&sc) - dq.geometric_jacobian_world(&sd);
        let aligned = cga.geometric_jacobian_local_world_aligned(&sc) - dq.geometric_jacobian_local_world_aligned(&sd);
        prop_assert!(world.amax() < TOLERANCE && aligned.amax() < TOLERANCE);
    }
}

#[test]
fn isomorphism_matrix_is_a_signed_permutation() {
    // The map used above is exact (no rounding): entries are 0 and ±1 only.
    let m: SMatrix<f64, 8, 8> = Isomorphism::<Cga, Dq>::matrix();
    assert!(m.iter().all(|x| *x == 0.0 || x.abs() == 1.0));
    assert!((m.transpose() * m - SMatrix::<f64, 8, 8>::identity()).amax() == 0.0);
}
