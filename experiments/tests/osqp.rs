//! OSQP, warm-started, drives cross-arms as Clarabel does: the same trajectory to a stated bound
//! over the whole run, `d_safe` kept, every step solved. Needs the `osqp` feature (cmake).

#![cfg(feature = "osqp")]

use cdts_experiments::cross_arms::{compare_methods, SAFE_DISTANCE, SAFE_TOLERANCE};

#[test]
fn cross_arms_by_osqp_follows_clarabel() {
    let c = compare_methods::<cdts_dq::DualQuaternion<f64>, cdts_algebra::Native>().unwrap();
    eprintln!("{c:?}");
    assert_eq!(c.failed, 0, "{c:?}");
    assert!(c.min_distance >= SAFE_DISTANCE - SAFE_TOLERANCE, "{c:?}");
    assert!(c.joint_difference < 1e-5, "{c:?}");
}
