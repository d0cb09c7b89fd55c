//! Library-level bad input: errors keep their type through a solve, buffers of the wrong size and
//! degenerate geometry are typed errors (never a panic, never a NaN), non-finite results are
//! refused.

use cdts_algebra::LogConvention;
use cdts_algebra::MotorChart;
use cdts_cga::Motor;
use cdts_conformal::tasks::{self as conformal, axis_line};
use cdts_conformal::ConformalDualArm;
use cdts_core::dynamics::{Dynamics, DynamicsError};
use cdts_core::kinematics::Chain;
use cdts_core::robot::{panda, Pose};
use cdts_core::space::DualArm;
use cdts_core::tasks::generic::{self, line_element};
use cdts_core::tasks::problem::TaskProblem;
use cdts_core::tasks::{Evaluator, MotorSource, Residual, TaskError, TaskStack};
use cdts_solvers::{least_squares, Options, Status};
use nalgebra::{DMatrix, DVector, Vector3};

type Cga = Motor<f64>;

const Q1: [f64; 7] = [0.3, -0.5, 0.2, -2.0, 0.4, 1.8, -0.4];

/// Both arms on one base in one configuration: the end effectors coincide.
fn coincident() -> (ConformalDualArm<Cga>, Vec<f64>) {
    let model = panda("panda_hand_tcp").unwrap();
    let arms = DualArm::<Cga>::new(
        Chain::new(model.clone(), &Pose::identity()),
        Chain::new(model, &Pose::identity()),
        LogConvention::Decoupled,
    );
    (ConformalDualArm(arms), Q1.iter().chain(Q1.iter()).copied().collect())
}

#[test]
fn a_task_error_keeps_its_type_through_a_solve() {
    let (arms, q) = coincident();
    let stack = TaskStack::new().with(conformal::CooperativePointReach::new(&Vector3::new(0.4, 0.0, 0.3)), 1.0);
    let report = least_squares::solve(&mut TaskProblem::new(&arms, &stack), &q, &Options::default());
    let Status::Failed(error) = &report.status else { panic!("{:?}", report.status) };
    match error.downcast_ref::<TaskError>() {
        Some(TaskError::Coincident(c)) => assert!(c.distance < 1e-9),
        other => panic!("the source is not a typed TaskError::Coincident: {other:?}"),
    }
    assert!(std::error::Error::source(error).is_some());
    assert!(error.message().contains("coincide"), "{}", error.message());
}

#[test]
fn buffers_of_the_wrong_size_are_typed_errors() {
    let (arms, q) = coincident();
    let mut s = arms.new_state();
    let q = {
        let mut q = q;
        q[10] += 0.3;
        q
    };
    arms.evaluate(&q, &mut s).unwrap();
    let task = generic::MotorTarget::new(MotorSource::Absolute, &Cga::identity(), LogConvention::Decoupled);
    let check = |value_len: usize, rows: usize, cols: usize, what: &str| {
        let mut v = DVector::zeros(value_len);
        let mut j = DMatrix::zeros(rows, cols);
        match Residual::<_>::evaluate(&task, &s, v.as_mut_slice(), j.rows_mut(0, rows)) {
            Err(TaskError::Buffer { what: w, .. }) => assert_eq!(w, what),
            other => panic!("{what}: {other:?}"),
        }
    };
    check(5, 6, 14, "value");
    check(6, 5, 14, "jacobian rows");
    check(6, 6, 13, "jacobian columns");
    let mut v = DVector::zeros(6);
    let mut j = DMatrix::zeros(6, 14);
    Residual::<_>::evaluate(&task, &s, v.as_mut_slice(), j.rows_mut(0, 6)).unwrap();
    assert!(v.iter().chain(j.iter()).all(|x| x.is_finite()));
}

#[test]
fn degenerate_directions_are_refused() {
    let zero = Vector3::zeros();
    let nan = Vector3::new(f64::NAN, 0.0, 1.0);
    for direction in [zero, nan, Vector3::new(1e-320, 0.0, 0.0)] {
        assert!(matches!(line_element::<Cga>(&zero, &direction), Err(TaskError::Degenerate { .. })));
        assert!(matches!(axis_line::<cdts_cga::Motor<f64>>(&direction), Err(TaskError::Degenerate { .. })));
        assert!(matches!(
            generic::PointOnPlane::new(MotorSource::Arm1, &direction, 0.1),
            Err(TaskError::Degenerate { .. })
        ));
    }
    assert!(matches!(line_element::<Cga>(&nan, &Vector3::x()), Err(TaskError::Degenerate { .. })));
    assert!(generic::PointOnPlane::new(MotorSource::Arm1, &Vector3::z(), f64::INFINITY).is_err());
    // A valid axis is the same line whatever its length.
    assert_eq!(
        axis_line::<cdts_cga::Motor<f64>>(&(Vector3::z() * 3.0)).unwrap().c,
        axis_line::<cdts_cga::Motor<f64>>(&Vector3::z()).unwrap().c
    );
}

#[test]
fn dynamics_refuse_wrong_lengths_and_non_finite_results() {
    let dynamics = Dynamics::<Cga>::new(panda("panda_hand_tcp").unwrap(), &Pose::identity());
    let mut s = dynamics.state();
    let (q, zero) = ([0.1; 7], [0.0; 7]);
    let mut tau = [0.0; 7];
    dynamics.rnea(&q, &zero, &zero, &mut s, &mut tau).unwrap();
    let mut short = [0.0; 6];
    assert!(matches!(
        dynamics.external_torque(&s, &Vector3::x(), &mut short),
        Err(DynamicsError::Output { expected: 7, found: 6 })
    ));
    assert!(dynamics.external_torque(&s, &Vector3::new(f64::NAN, 0.0, 0.0), &mut tau).is_err());
    let fast = [1e155, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    assert_eq!(dynamics.rnea(&q, &fast, &zero, &mut s, &mut tau), Err(DynamicsError::NotFinite { quantity: "tau" }));
    let mut ddq = [0.0; 7];
    let huge = [1e308, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    assert_eq!(dynamics.forward(&q, &zero, &huge, &mut s, &mut ddq), Err(DynamicsError::NotFinite { quantity: "ddq" }));
}
