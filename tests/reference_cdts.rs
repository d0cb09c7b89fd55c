//! The two-arm CDTS against DQ Robotics' dual samples (tests/data/panda_three_libraries.json),
//! both algebras, and every CDTS Jacobian against central finite differences.

use cdts_algebra::MotorChart;
use cdts_api::each_backend;
use cdts_core::space::CdtsBackend;
mod common;

use cdts_algebra::{Isomorphism, LogConvention, MotorAlgebra, RigidMotion};
use cdts_cga::Motor;
use cdts_core::kinematics::{AnalyticJacobian, Chain};
use cdts_core::robot::{panda, Pose};
use cdts_core::space::DualArm;
use cdts_dq::DualQuaternion;
use common::*;
use nalgebra::{DMatrix, SVector, Vector3};

type Dq = DualQuaternion<f64>;
type Cga = Motor<f64>;

/// DQ Robotics' two Pandas: flange frames, bases at +0.0413 m x and (0.0413, 0.8, 0).
fn dq_robotics_pair<A: MotorAlgebra<Scalar = f64>>(c: LogConvention) -> DualArm<A> {
    let base1 = Pose { translation: Vector3::new(0.0413, 0.0, 0.0), ..Pose::identity() };
    let base2 = Pose { translation: Vector3::new(0.0413, 0.8, 0.0), ..Pose::identity() };
    let model = panda("panda_link8").unwrap();
    DualArm::new(Chain::new(model.clone(), &base1), Chain::new(model, &base2), c)
}

fn mapped<A: MotorAlgebra<Scalar = f64>>(j: &AnalyticJacobian<f64>, sign: f64) -> DMatrix<f64> {
    DMatrix::from_fn(8, j.ncols(), |r, k| {
        Isomorphism::<A, Dq>::map_coefficients(&j.fixed_view::<8, 1>(0, k).into_owned())[r] * sign
    })
}

fn against_dq_robotics<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>() -> f64 {
    let data = reference("panda_three_libraries.json");
    let arms = dq_robotics_pair::<A>(LogConvention::Decoupled).with_backend::<B>();
    let mut s = arms.state();
    let mut worst_dq_robotics_ja = 0.0_f64;
    let mut other_hemisphere = 0;
    for sample in data["dual"].as_array().unwrap() {
        arms.evaluate(&numbers(&sample["theta"]), &mut s).unwrap();
        let check = |ours: &A, key: &str| {
            let o = Isomorphism::<A, Dq>::map_coefficients(&ours.coefficients());
            let t = SVector::<f64, 8>::from_iterator(numbers(&sample[key]));
            assert!(pose_distance(&o, &t) < 1e-12, "{}: {key}", A::NAME);
            if (o - t).amax() < 1e-9 {
                1.0
            } else {
                -1.0
            }
        };
        check(&s.arm1.ee, "pose1");
        check(&s.arm2.ee, "pose2");
        let sr = check(&s.relative, "relative_pose");
        let jr = mapped::<A>(&s.relative_jacobian, sr);
        assert!((&jr - matrix(&sample["relative_pose_jacobian"])).amax() < 1e-12, "{}: Jr", A::NAME);
        // DQ Robotics halves the relative pose in whichever lift its product gave; we take the
        // identity's hemisphere. Where its lift has a negative scalar part, its absolute pose is
        // the other midpoint: the same translation (decoupled halving), rotated by π about the
        // relative axis (expressed in arm 2's frame) from ours.
        let theirs = SVector::<f64, 8>::from_iterator(numbers(&sample["absolute_pose"]));
        if numbers(&sample["relative_pose"])[0] < 0.0 {
            other_hemisphere += 1;
            let ours = Isomorphism::<A, Dq>::map_coefficients(&s.absolute.coefficients());
            let (ours, theirs) = (Dq::from_coefficients(&ours), Dq::from_coefficients(&theirs));
            assert!((ours.translation() - theirs.translation()).amax() < 1e-12, "{}: Ta translation", A::NAME);
            let (r_ours, _) = ours.to_rotation_translation();
            let (r_theirs, _) = theirs.to_rotation_translation();
            // Ours is M2 (θ/2 about n), theirs M2 (π - θ/2 about -n): they differ by R(n, π) = 2nnᵀ - 1.
            let n = s.relative.rotation_quaternion().vector().normalize();
            let half_turn = n * n.transpose() * 2.0 - nalgebra::Matrix3::identity();
            let turn = r_ours.transpose() * r_theirs;
            assert!((turn - half_turn).amax() < 1e-12, "{}: a half turn about the relative axis", A::NAME);
            continue;
        }
        let sa = check(&s.absolute, "absolute_pose");
        let ja = mapped::<A>(&s.absolute_jacobian, sa);
        let fd = matrix(&sample["absolute_pose_jacobian_fd"]);
        assert!((&ja - &fd).amax() < 1e-6, "{}: Ja vs DQ Robotics' finite differences", A::NAME);
        worst_dq_robotics_ja = worst_dq_robotics_ja.max((&ja - matrix(&sample["absolute_pose_jacobian"])).amax());
    }
    assert!(other_hemisphere > 0 && other_hemisphere < data["dual"].as_array().unwrap().len());
    worst_dq_robotics_ja
}

#[test]
fn cdts_matches_dq_robotics() {
    let mut errors = Vec::new();
    each_backend!(B => errors.extend([
        against_dq_robotics::<Cga, B>(),
        against_dq_robotics::<Dq, B>(),
        against_dq_robotics::<cdts_pga::Motor<f64>, B>(),
    ]));
    for err in errors {
        // DQ Robotics' own absolute_pose_jacobian is not the derivative of its absolute_pose.
        println!("max |Ja - DQ Robotics absolute_pose_jacobian| = {err:.3}");
        assert!(err > 0.1);
    }
}

#[test]
fn cdts_jacobians_match_finite_differences() {
    let data = reference("panda_three_libraries.json");
    for c in LogConvention::ALL {
        for sample in data["dual"].as_array().unwrap().iter().take(8) {
            let q = numbers(&sample["theta"]);
            for (name, errs) in [
                ("cga", cdts_fd_errors(&dq_robotics_pair::<Cga>(c), &q)),
                ("dq", cdts_fd_errors(&dq_robotics_pair::<Dq>(c), &q)),
            ] {
                assert!(errs.iter().all(|e| *e < 1e-7), "{name} {c:?}: {errs:?}");
            }
        }
        // Mr near the identity: both arms on the same base, the same configuration, nudged.
        let model = panda("panda_hand_tcp").unwrap();
        let same =
            DualArm::<Cga>::new(Chain::new(model.clone(), &Pose::identity()), Chain::new(model, &Pose::identity()), c);
        let q1 = [0.1, -0.3, 0.2, -1.8, 0.1, 1.6, 0.4];
        let mut q: Vec<f64> = q1.iter().chain(q1.iter()).copied().collect();
        q[13] += 1e-4;
        let errs = cdts_fd_errors(&same, &q);
        assert!(errs.iter().all(|e| *e < 1e-6), "near-identity Mr {c:?}: {errs:?}");
    }
}
