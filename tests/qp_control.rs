//! The QP controller: its statuses reach the caller (infeasible equalities, refused input), bad
//! workcells and configurations are typed errors, an obstacle plane holds the arm above it, the
//! joint bounds hold at every step, and a reachable target is reached.

use cdts_algebra::{LogConvention, RigidMotion};
use cdts_core::collision::ArmShapes;
use cdts_core::qp_control::{ControlError, LinkPair, Obstacle, QpController, QpSettings, Workcell};
use cdts_core::robot::panda;
use cdts_core::tasks::generic::{MotorTarget, Position};
use cdts_core::tasks::joint::JointTarget;
use cdts_core::tasks::{MotorSource, TaskStack};
use cdts_core::workcell::{ready_configuration, two_pandas, DEFAULT_EE_FRAME};
use cdts_solvers::QpStatus;
use nalgebra::{DVector, Vector3};

type Dq = cdts_dq::DualQuaternion<f64>;

fn workcell() -> Workcell {
    let shapes = ArmShapes::panda(&panda(DEFAULT_EE_FRAME).unwrap());
    Workcell::cross_arm([shapes.clone(), shapes], &Workcell::PANDA_MONITORED)
}

fn controller(settings: QpSettings, workcell: Workcell) -> QpController<cdts_core::space::DualArm<Dq>> {
    let arms = two_pandas::<Dq>(DEFAULT_EE_FRAME, LogConvention::Decoupled).unwrap();
    QpController::for_dual_arm(arms, workcell, settings).unwrap()
}

#[test]
fn the_default_workcell_monitors_36_pairs() {
    assert_eq!(workcell().pairs.len(), 36);
}

#[test]
fn a_reachable_target_is_reached_within_the_joint_bounds() {
    let mut c = controller(QpSettings::default(), workcell());
    let arms = two_pandas::<Dq>(DEFAULT_EE_FRAME, LogConvention::Decoupled).unwrap();
    let q0 = ready_configuration();
    let mut goal = q0;
    goal[1] += 0.3;
    goal[8] -= 0.2;
    let target = arms.arm1.forward(&goal[..7]).unwrap();
    let tasks =
        TaskStack::new().with(MotorTarget::new(MotorSource::Arm1, &target, LogConvention::Decoupled), 1.0).with(
            Position { source: MotorSource::Arm2, target: arms.arm2.forward(&goal[7..]).unwrap().translation() },
            1.0,
        );
    let model = panda(DEFAULT_EE_FRAME).unwrap();
    let mut q = q0.to_vec();
    let mut first = None;
    for _ in 0..400 {
        let step = c.step(&q, &tasks, None).unwrap();
        assert_eq!(step.status, QpStatus::Solved);
        first.get_or_insert(step.task_error);
        for (i, (x, v)) in q.iter_mut().zip(step.velocity.iter()).enumerate() {
            let j = &model.joints[i % 7];
            assert!(v.abs() <= j.velocity * (1.0 + 1e-6), "joint {i}: {v} beyond {}", j.velocity);
            *x += 0.01 * v;
            assert!(*x >= j.lower - 1e-9 && *x <= j.upper + 1e-9);
        }
    }
    let last = c.step(&q, &tasks, None).unwrap().task_error;
    assert!(last < 1e-6 * first.unwrap().max(1.0), "{last}");
}

#[test]
fn infeasible_equalities_are_a_status() {
    // The first joint held to move at 10 rad/s: beyond its velocity limit.
    let mut c = controller(QpSettings::default(), workcell());
    let q = ready_configuration();
    let mut far = q.to_vec();
    far[0] += 2.0; // η e = 5 · 2 = 10 rad/s
    let equality = TaskStack::new().with(JointTarget { reference: far }, 1.0);
    let tasks = TaskStack::new().with(JointTarget { reference: q.to_vec() }, 1.0);
    let step = c.step(&q, &tasks, Some(&equality)).unwrap();
    assert_eq!(step.status, QpStatus::Infeasible);
    assert_eq!(step.velocity, DVector::zeros(14));
    // The same controller solves the next, feasible step.
    let step = c.step(&q, &tasks, None).unwrap();
    assert_eq!(step.status, QpStatus::Solved);
}

#[test]
fn bad_input_is_a_typed_error() {
    let mut c = controller(QpSettings::default(), workcell());
    let tasks = TaskStack::new().with(JointTarget { reference: vec![0.0; 14] }, 1.0);
    let mut q = ready_configuration().to_vec();
    q[3] = f64::NAN;
    assert!(matches!(c.step(&q, &tasks, None), Err(ControlError::Task(_))));
    assert!(matches!(c.step(&q[..7], &tasks, None), Err(ControlError::Task(_))));
    let mut broken = workcell();
    broken.pairs.push(LinkPair { first: (0, 99), second: (1, 0) });
    let arms = two_pandas::<Dq>(DEFAULT_EE_FRAME, LogConvention::Decoupled).unwrap();
    let e = QpController::for_dual_arm(arms, broken, QpSettings::default()).unwrap_err();
    assert!(e.to_string().contains("no capsule 99 on arm 1"), "{e}");
    let huge = TaskStack::new().with(JointTarget { reference: vec![0.0; 14] }, 1e300);
    assert!(matches!(c.step(&ready_configuration(), &huge, None), Err(ControlError::NonFinite(_))));
    let mut nan_gain = controller(QpSettings { gain: f64::NAN, ..QpSettings::default() }, workcell());
    let step = nan_gain.step(&ready_configuration(), &tasks, None).unwrap();
    assert!(matches!(step.status, QpStatus::InvalidInput(_)), "{:?}", step.status);
}

#[test]
fn an_obstacle_plane_holds_the_hand_above_it() {
    // A table top at z = 0.25 m; arm 1's hand is driven to z = 0.05 m below it.
    let mut cell = workcell();
    let hand = cell.shapes[0].index("hand").unwrap();
    cell.obstacles.push((Obstacle::Plane { normal: Vector3::z(), offset: 0.25 }, vec![(0, hand)]));
    let mut c = controller(QpSettings::default(), cell);
    let arms = two_pandas::<Dq>(DEFAULT_EE_FRAME, LogConvention::Decoupled).unwrap();
    let q0 = ready_configuration();
    let start = arms.arm1.forward(&q0[..7]).unwrap().translation();
    let tasks = TaskStack::new()
        .with(Position { source: MotorSource::Arm1, target: Vector3::new(start.x, start.y, 0.05) }, 1.0);
    let mut q = q0.to_vec();
    let mut lowest = f64::INFINITY;
    for _ in 0..500 {
        let step = c.step(&q, &tasks, None).unwrap();
        assert!(step.status.is_success());
        // The hand's two ends against the table: the last two constrained pairs.
        let ends = &step.distances[step.distances.len() - 2..];
        lowest = lowest.min(ends[0].min(ends[1]));
        q.iter_mut().zip(step.velocity.iter()).for_each(|(x, v)| *x += 0.01 * v);
    }
    let safe = QpSettings::default().safe_distance;
    assert!(lowest >= safe - 2e-3, "the hand went to {lowest} m from the table");
    assert!(lowest <= safe + 2e-3, "the hand stopped early: {lowest}");
}
