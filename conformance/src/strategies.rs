//! Random draws of the suite: motors, generators, and robots with every class of placement and
//! joint the kinematics pass distinguishes.

use cdts_algebra::{Generator, MotorChart, RigidMotion};
use cdts_core::robot::{ArmModel, Joint, JointKind, Pose};
use nalgebra::{Quaternion, Unit, UnitQuaternion, Vector3};
use proptest::prelude::*;
use std::f64::consts::FRAC_PI_2;

/// A vector with coordinates in (-2, 2).
pub fn vec3() -> impl Strategy<Value = Vector3<f64>> {
    (-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

/// A unit motor of `A` (rotation vector up to about 3.5 rad, translation up to 2 m per axis).
pub fn motor<A: RigidMotion<Scalar = f64>>() -> impl Strategy<Value = A> {
    (vec3(), vec3()).prop_map(|(r, t)| A::from_rotation_translation(&UnitQuaternion::from_scaled_axis(r), &t))
}

/// A generator of `A` in the principal range (rotation angle below π), built from the canonical
/// one by the algebra's generator chart.
pub fn principal_generator<A: RigidMotion<Scalar = f64>>() -> impl Strategy<Value = Generator<f64>> {
    (vec3(), vec3()).prop_map(|(r, t)| {
        let r = if r.norm() > 3.0 { r * (3.0 / r.norm()) } else { r };
        let canonical = Generator::from([0.5 * r.x, 0.5 * r.y, 0.5 * r.z, 0.5 * t.x, 0.5 * t.y, 0.5 * t.z]);
        A::GENERATOR_CHART.from_canonical(&canonical)
    })
}

/// A rotation of each class: identity, about a principal axis (quarter turns among them), a
/// half turn (scalar part exactly zero), general.
pub fn rotation() -> impl Strategy<Value = UnitQuaternion<f64>> {
    let axes = [Vector3::x_axis(), Vector3::y_axis(), Vector3::z_axis()];
    prop_oneof![
        Just(UnitQuaternion::identity()),
        (0..3usize, prop_oneof![Just(FRAC_PI_2), Just(-FRAC_PI_2), -3.1..3.1f64])
            .prop_map(move |(a, angle)| UnitQuaternion::from_axis_angle(&axes[a], angle)),
        (0..3usize).prop_map(|a| {
            let mut q = [0.0; 4];
            q[a + 1] = 1.0;
            UnitQuaternion::new_unchecked(Quaternion::new(q[0], q[1], q[2], q[3]))
        }),
        vec3().prop_map(|v| UnitQuaternion::from_scaled_axis(v * 1.3)),
    ]
}

/// A translation of each class: zero, along one axis, general.
pub fn translation() -> impl Strategy<Value = Vector3<f64>> {
    prop_oneof![
        Just(Vector3::zeros()),
        (0..3usize, -0.5..0.5f64).prop_map(|(a, v)| {
            let mut t = Vector3::zeros();
            t[a] = v;
            t
        }),
        vec3().prop_map(|v| v * 0.4),
    ]
}

/// A joint axis: principal (either sign) or general.
pub fn axis() -> impl Strategy<Value = Unit<Vector3<f64>>> {
    prop_oneof![
        (0..3usize, prop_oneof![Just(1.0), Just(-1.0)]).prop_map(|(a, s)| {
            let mut v = Vector3::zeros();
            v[a] = s;
            Unit::new_unchecked(v)
        }),
        vec3().prop_filter("a joint axis needs a direction", |v| v.norm() > 0.1).prop_map(Unit::new_normalize),
    ]
}

/// A pose of any class.
pub fn pose() -> impl Strategy<Value = Pose> {
    (rotation(), translation()).prop_map(|(rotation, translation)| Pose { rotation, translation })
}

/// A revolute (four in five) or prismatic joint with limits ±3.
pub fn joint() -> impl Strategy<Value = Joint> {
    (pose(), axis(), prop_oneof![4 => Just(JointKind::Revolute), 1 => Just(JointKind::Prismatic)]).prop_map(
        |(placement, axis, kind)| Joint {
            name: "j".into(),
            kind,
            placement,
            axis,
            lower: -3.0,
            upper: 3.0,
            velocity: 1.0,
            effort: 1.0,
            inertial: None,
        },
    )
}

/// A serial arm of 1 to `max_joints` joints.
pub fn arm(max_joints: usize) -> impl Strategy<Value = ArmModel> {
    (proptest::collection::vec(joint(), 1..=max_joints), pose()).prop_map(|(joints, tip)| ArmModel {
        name: "random".into(),
        root: "base".into(),
        ee_frame: "tip".into(),
        joints,
        tip,
        warnings: vec![],
        collisions: vec![],
        visuals: vec![],
    })
}

/// An arm, its base and a configuration within its limits.
pub fn placed_arm(max_joints: usize) -> impl Strategy<Value = (ArmModel, Pose, Vec<f64>)> {
    (arm(max_joints), pose()).prop_flat_map(|(model, base)| {
        let q = proptest::collection::vec(-3.0..3.0f64, model.joints.len());
        (Just(model), Just(base), q)
    })
}
