//! The kinematics pass on a chain longer than one batch of half angles. Random chains of every
//! class of placement and joint (half turns, negative axes, general placements, prismatic joints)
//! are the exported suite's `random_chains` (`cdts-conformance`, run by `tests/conformance.rs`);
//! this file runs the same check on a 17-joint chain.

use cdts_algebra::MotorBackend;
use cdts_api::each_backend;
use cdts_cga::Motor;
use cdts_conformance::kinematics::chain_agreement;
use cdts_core::robot::{ArmModel, Joint, JointKind, Pose};
use cdts_dq::DualQuaternion;
use nalgebra::Vector3;

#[test]
fn chains_longer_than_one_batch_of_half_angles() {
    // The pass takes the joints' sines and cosines eight at a time: 17 joints span three batches.
    let joint = |k: usize| Joint {
        name: format!("j{k}"),
        kind: if k % 5 == 4 { JointKind::Prismatic } else { JointKind::Revolute },
        placement: Pose::from_xyz_rpy([0.0, 0.0, 0.1], [std::f64::consts::FRAC_PI_2 * (k % 3) as f64, 0.0, 0.0]),
        axis: Vector3::z_axis(),
        lower: -3.0,
        upper: 3.0,
        velocity: 1.0,
        effort: 1.0,
        inertial: None,
    };
    let model = ArmModel {
        name: "long".into(),
        root: "base".into(),
        ee_frame: "tip".into(),
        joints: (0..17).map(joint).collect(),
        tip: Pose::identity(),
        warnings: vec![],
        collisions: vec![],
        visuals: vec![],
    };
    let q: Vec<f64> = (0..17).map(|k| 0.3 * (k as f64).cos()).collect();
    each_backend!(B => {
        let _backend = B::NAME;
        chain_agreement::<DualQuaternion<f64>, B>(&model, &Pose::identity(), &q).unwrap();
        chain_agreement::<Motor<f64>, B>(&model, &Pose::identity(), &q).unwrap();
        chain_agreement::<cdts_pga::Motor<f64>, B>(&model, &Pose::identity(), &q).unwrap();
    });
}
