//! # pose-algebra: rigid motions as a unit quaternion and a translation, plugged in from outside
//!
//! The representation most robotics code uses (ROS poses, Pinocchio's `XYZQUAT`, MuJoCo's free
//! joint): 7 numbers `[w, x, y, z, tx, ty, tz]`, composed as `(q1 q2, t1 + q1 t2 q̃1)`. This crate
//! is outside the `cdts` workspace and changes none of its files: it implements
//! [`cdts_algebra::RigidMotion`] in its own terms ([`Pose`]), takes the kinematics pass composed
//! from its own operations (one line, [`cdts_core::kinematics::OwnKinematics`]), builds its tasks
//! from the pose formulations ([`cdts_api::tasks::MotorTasks`]), passes the exported equivalence
//! suite (`tests/suite.rs`), and is compared beside DQ, CGA and PGA by the library's own
//! comparison (`cargo run --release -- compare --json`).
//!
//! ```
//! use cdts_algebra::{LogConvention, MotorChart, RigidMotion};
//! use pose_algebra::Pose;
//! use nalgebra::{UnitQuaternion, Vector3};
//!
//! let a = Pose::<f64>::from_rotation_translation(&UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3), &Vector3::new(1.0, 0.0, 0.5));
//! let g = a.log(LogConvention::Screw)?;
//! assert!((Pose::exp(&g, LogConvention::Screw).to_homogeneous() - a.to_homogeneous()).amax() < 1e-14);
//! # Ok::<(), cdts_algebra::AlgebraError>(())
//! ```

pub mod compared;
mod exp_log;
mod pose;

pub use pose::Pose;
