//! The kinematics pass on random chains, against an independent implementation.
//!
//! The pass classifies every constant transform by its zeros (identity, rotation about one
//! principal axis, translation along one axis, principal joint axes) and takes a sparse product
//! for each class; the Panda exercises only some of them. Here every class appears — including
//! half turns (`w = 0`), negative axes, general placements and prismatic joints — and the end
//! effector, every joint frame and the analytic Jacobian are compared with nalgebra isometries
//! and central finite differences, in both algebras.

use cdts_algebra::MotorBackend;
use cdts_algebra::MotorChart;
use cdts_api::each_backend;
use cdts_core::space::CdtsBackend;
mod common;

use cdts_algebra::MotorAlgebra;
use cdts_cga::Motor;
use cdts_core::kinematics::Chain;
use cdts_core::robot::{ArmModel, Joint, JointKind, Pose};
use cdts_dq::DualQuaternion;
use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};
use proptest::prelude::*;

/// A rotation of each class the pass distinguishes.
fn rotation() -> impl Strategy<Value = UnitQuaternion<f64>> {
    let axes = [Vector3::x_axis(), Vector3::y_axis(), Vector3::z_axis()];
    prop_oneof![
        Just(UnitQuaternion::identity()),
        (0..3usize, prop_oneof![Just(std::f64::consts::FRAC_PI_2), Just(-std::f64::consts::FRAC_PI_2), -3.1..3.1f64])
            .prop_map(move |(a, angle)| UnitQuaternion::from_axis_angle(&axes[a], angle)),
        // Half turns: the scalar part is exactly zero.
        (0..3usize).prop_map(|a| {
            let mut q = [0.0; 4];
            q[a + 1] = 1.0;
            UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3]))
        }),
        common::vec3().prop_map(|v| UnitQuaternion::from_scaled_axis(v * 1.3)),
    ]
}

fn translation() -> impl Strategy<Value = Vector3<f64>> {
    prop_oneof![
        Just(Vector3::zeros()),
        (0..3usize, -0.5..0.5f64).prop_map(|(a, v)| {
            let mut t = Vector3::zeros();
            t[a] = v;
            t
        }),
        common::vec3().prop_map(|v| v * 0.4),
    ]
}

fn axis() -> impl Strategy<Value = Unit<Vector3<f64>>> {
    prop_oneof![
        (0..3usize, prop_oneof![Just(1.0), Just(-1.0)]).prop_map(|(a, s)| {
            let mut v = Vector3::zeros();
            v[a] = s;
            Unit::new_unchecked(v)
        }),
        common::vec3().prop_filter("non-zero", |v| v.norm() > 0.1).prop_map(Unit::new_normalize),
    ]
}

fn pose() -> impl Strategy<Value = Pose> {
    (rotation(), translation()).prop_map(|(rotation, translation)| Pose { rotation, translation })
}

fn joint() -> impl Strategy<Value = Joint> {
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

fn model() -> impl Strategy<Value = ArmModel> {
    (proptest::collection::vec(joint(), 1..11), pose()).prop_map(|(joints, tip)| ArmModel {
        name: "random".into(),
        root: "base".into(),
        ee_frame: "tip".into(),
        joints,
        tip,
        warnings: vec![],
    })
}

fn isometry(p: &Pose) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::from(p.translation), p.rotation)
}

/// The world frame of every joint after its motion, and the end effector, by isometries.
fn reference(model: &ArmModel, base: &Pose, q: &[f64]) -> (Vec<Isometry3<f64>>, Isometry3<f64>) {
    let mut frame = isometry(base);
    let mut frames = Vec::new();
    for (j, &qj) in model.joints.iter().zip(q) {
        let motion = match j.kind {
            JointKind::Revolute => {
                Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&j.axis, qj))
            }
            JointKind::Prismatic => {
                Isometry3::from_parts(Translation3::from(j.axis.into_inner() * qj), UnitQuaternion::identity())
            }
        };
        frame = frame * isometry(&j.placement) * motion;
        frames.push(frame);
    }
    let ee = frame * isometry(&model.tip);
    (frames, ee)
}

fn homogeneous_error<A: MotorAlgebra<Scalar = f64>>(m: &A, iso: &Isometry3<f64>) -> f64 {
    (m.to_homogeneous() - iso.to_homogeneous()).amax()
}

fn check<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    model: &ArmModel,
    base: &Pose,
    q: &[f64],
) -> Result<(), TestCaseError> {
    let chain = Chain::<A>::new(model.clone(), base).with_backend::<B>();
    let mut state = chain.state();
    chain.evaluate(q, &mut state).map_err(|e| TestCaseError::fail(e.to_string()))?;
    let (frames, ee) = reference(model, base, q);
    let forward = chain.forward(q).map_err(|e| TestCaseError::fail(e.to_string()))?;
    prop_assert_eq!(forward.coefficients(), state.ee.coefficients(), "forward and evaluate differ");
    prop_assert!(
        homogeneous_error(&state.ee, &ee) < 1e-13,
        "{}: end effector off by {}",
        A::NAME,
        homogeneous_error(&state.ee, &ee)
    );
    for (i, f) in frames.iter().enumerate() {
        let err = homogeneous_error(&state.frame(i), f);
        prop_assert!(err < 1e-13, "{}: frame {} off by {}", A::NAME, i, err);
    }
    // Central differences of the end-effector motor (its sign follows the product, so it is a
    // smooth function of q).
    let h = 1e-6;
    for k in 0..q.len() {
        let (mut plus, mut minus) = (q.to_vec(), q.to_vec());
        plus[k] += h;
        minus[k] -= h;
        let fd =
            (chain.forward(&plus).unwrap().coefficients() - chain.forward(&minus).unwrap().coefficients()) / (2.0 * h);
        let err = (fd - state.jacobian.column(k)).amax();
        prop_assert!(err < 1e-8, "{}: Jacobian column {} off by {}", A::NAME, k, err);
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]
    #[test]
    fn random_chains_match_isometries_and_finite_differences(
        model in model(),
        base in pose(),
        seed in proptest::collection::vec(-3.0..3.0f64, 10),
    ) {
        let q = &seed[..model.dof()];
        each_backend!(B => {
            check::<DualQuaternion<f64>, B>(&model, &base, q)?;
            check::<Motor<f64>, B>(&model, &base, q)?;
            check::<cdts_pga::Motor<f64>, B>(&model, &base, q)?;
        });
    }
}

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
    };
    let q: Vec<f64> = (0..17).map(|k| 0.3 * (k as f64).cos()).collect();
    each_backend!(B => {
        let _backend = B::NAME;
        check::<DualQuaternion<f64>, B>(&model, &Pose::identity(), &q).unwrap();
        check::<Motor<f64>, B>(&model, &Pose::identity(), &q).unwrap();
        check::<cdts_pga::Motor<f64>, B>(&model, &Pose::identity(), &q).unwrap();
    });
}
