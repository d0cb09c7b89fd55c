//! The built-in default: two table-top Pandas side by side, as in the paper's setup.
//!
//! The paper (Section IV) uses "two table-top mounted Franka Emika robots" without giving their
//! poses; we place both bases on the table plane `z = 0`, facing `+x`, 0.8 m apart along `y`
//! (the spacing of DQ Robotics' dual-Panda examples): arm 1 (left) at `y = +0.4`, arm 2 (right)
//! at `y = -0.4`. Their common workspace is the region `x ∈ [0.3, 0.7]` in front of both.

use crate::kinematics::Chain;
use crate::kinematics::OwnKinematics;
use crate::robot::{panda, ModelError, Pose};
use crate::space::DualArm;
use cdts_algebra::LogConvention;
use nalgebra::Vector3;

/// The Panda's "ready" configuration (franka_ros' default pose).
pub const PANDA_READY: [f64; 7] = [
    0.0,
    -std::f64::consts::FRAC_PI_4,
    0.0,
    -3.0 * std::f64::consts::FRAC_PI_4,
    0.0,
    std::f64::consts::FRAC_PI_2,
    std::f64::consts::FRAC_PI_4,
];

/// The default end-effector frame: the tool centre point between the fingers.
pub const DEFAULT_EE_FRAME: &str = "panda_hand_tcp";

/// The world poses of the two bases: left (arm 1) at `y = +0.4 m`, right (arm 2) at `y = -0.4 m`.
pub fn default_bases() -> [Pose; 2] {
    [
        Pose { translation: Vector3::new(0.0, 0.4, 0.0), ..Pose::identity() },
        Pose { translation: Vector3::new(0.0, -0.4, 0.0), ..Pose::identity() },
    ]
}

/// Both arms in [`PANDA_READY`]: `[q1; q2]`.
pub fn ready_configuration() -> [f64; 14] {
    let mut q = [0.0; 14];
    q[..7].copy_from_slice(&PANDA_READY);
    q[7..].copy_from_slice(&PANDA_READY);
    q
}

/// Two Pandas on [`default_bases`] with the end-effector frame `ee_frame`.
pub fn two_pandas<A: OwnKinematics>(ee_frame: &str, convention: LogConvention) -> Result<DualArm<A>, ModelError> {
    let model = panda(ee_frame)?;
    let [left, right] = default_bases();
    Ok(DualArm::new(Chain::new(model.clone(), &left), Chain::new(model, &right), convention))
}
