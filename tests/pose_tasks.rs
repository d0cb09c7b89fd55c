//! The pose tasks (lines as a point and a direction, in vectors) compute the dual quaternions'
//! own Plücker-line residuals and Jacobians, coefficient for coefficient.

use cdts_core::tasks::generic::{line_element, AbsoluteAxis, LineAlignment};
use cdts_core::tasks::{pose, Residual};
use cdts_core::workcell::{ready_configuration, two_pandas, DEFAULT_EE_FRAME};
use cdts_dq::DualQuaternion;
use nalgebra::{DMatrix, DVector, Vector3};

type Dq = DualQuaternion<f64>;

fn reading<S: cdts_core::tasks::CdtsView<Algebra = Dq>>(
    r: &dyn Residual<S>,
    s: &S,
    n: usize,
) -> (DVector<f64>, DMatrix<f64>) {
    let (mut v, mut j) = (DVector::zeros(6), DMatrix::zeros(6, n));
    r.evaluate(s, v.as_mut_slice(), j.as_view_mut()).unwrap();
    (v, j)
}

#[test]
fn the_pose_line_tasks_are_the_plucker_commutators() {
    let arms = two_pandas::<Dq>(DEFAULT_EE_FRAME, cdts_algebra::LogConvention::Decoupled).unwrap();
    let mut q = ready_configuration().to_vec();
    for (k, x) in q.iter_mut().enumerate() {
        *x += 0.3 * (k as f64).sin();
    }
    let mut s = arms.state();
    arms.evaluate(&q, &mut s).unwrap();
    let (p1, u1, p2, u2) =
        (Vector3::new(0.1, 0.0, 0.05), Vector3::new(1.0, 0.2, 0.0), Vector3::zeros(), Vector3::new(0.0, 1.0, -0.3));
    let elements =
        LineAlignment::<Dq> { line1: line_element(&p1, &u1).unwrap(), line2: line_element(&p2, &u2).unwrap() };
    let vectors = pose::LineAlignment::new((&p1, &u1), (&p2, &u2)).unwrap();
    let (a, b) = (reading(&elements, &s, q.len()), reading(&vectors, &s, q.len()));
    assert!((&a.0 - &b.0).amax() < 1e-15 && (&a.1 - &b.1).amax() < 1e-14, "{a:?} {b:?}");
    let axis = Vector3::new(0.1, 0.2, 1.0).normalize();
    let elements = AbsoluteAxis::<Dq> { line: line_element(&Vector3::zeros(), &axis).unwrap() };
    let vectors = pose::AbsoluteAxis::new(&axis).unwrap();
    let (a, b) = (reading(&elements, &s, q.len()), reading(&vectors, &s, q.len()));
    assert!((&a.0 - &b.0).amax() < 1e-15 && (&a.1 - &b.1).amax() < 1e-14, "{a:?} {b:?}");
    assert!(a.0.amax() > 1e-3, "a configuration where the tasks are not at their zero");
}

#[test]
fn degenerate_pose_lines_are_typed_errors() {
    let z = Vector3::zeros();
    assert!(pose::LineAlignment::new((&z, &z), (&z, &Vector3::x())).is_err());
    assert!(pose::LineAlignment::new((&Vector3::new(f64::NAN, 0.0, 0.0), &Vector3::x()), (&z, &Vector3::x())).is_err());
    assert!(pose::AbsoluteAxis::new(&Vector3::new(f64::INFINITY, 0.0, 0.0)).is_err());
}
