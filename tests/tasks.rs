//! Tasks: every residual's Jacobian against central differences (random and near-singular
//! configurations, both algebras where the task exists), geometric truth on random primitives,
//! the point pair against an independent computation, and DQ vs CGA formulations.

use cdts_algebra::MotorBackend;
use cdts_algebra::MotorChart;
use cdts_api::each_backend;
use cdts_conformal::ConformalBackend;
use cdts_core::space::CdtsBackend;
mod common;

use cdts::tasks_report::NormalEquations;
use cdts_algebra::finite_difference::{central_jacobian, relative_error};
use cdts_algebra::{LogConvention, MotorAlgebra, RigidMotion};
use cdts_cga::{Circle, Line, Motor, Plane, Point, PointPair, Primitive, Sphere};
use cdts_conformal::tasks::{self as conformal, axis_line};
use cdts_conformal::ConformalDualArm;
use cdts_core::kinematics::Chain;
use cdts_core::robot::{panda, Pose};
use cdts_core::space::DualArm;
use cdts_core::tasks::generic::{self, line_element};
use cdts_core::tasks::joint::{JointLimits, JointTarget};
use cdts_core::tasks::{Evaluator, F64Evaluator, MotorSource, Residual, TaskError, TaskStack};
use cdts_dq::DualQuaternion;
use nalgebra::{DMatrix, DVector, UnitQuaternion, Vector3};
use proptest::prelude::*;
use proptest::strategy::ValueTree;

type Dq = DualQuaternion<f64>;
type Cga = Motor<f64>;

const Q: [f64; 14] = [0.3, -0.5, 0.2, -2.0, 0.4, 1.8, -0.4, -0.2, 0.1, -0.3, -1.7, -0.5, 2.1, 0.9];

fn pair<A: MotorAlgebra<Scalar = f64>>(b1: &Pose, b2: &Pose) -> DualArm<A> {
    let model = panda("panda_hand_tcp").unwrap();
    DualArm::new(Chain::new(model.clone(), b1), Chain::new(model, b2), LogConvention::Decoupled)
}

fn workcell<A: MotorAlgebra<Scalar = f64>>() -> DualArm<A> {
    let b1 = Pose { translation: Vector3::new(0.0, 0.4, 0.0), ..Pose::identity() };
    let b2 = Pose {
        translation: Vector3::new(0.05, -0.4, 0.02),
        rotation: UnitQuaternion::from_scaled_axis(Vector3::new(0.0, 0.0, 0.3)),
    };
    pair(&b1, &b2)
}

fn value_and_jacobian<E: F64Evaluator>(
    arms: &E,
    task: &dyn Residual<E::State>,
    q: &[f64],
) -> Result<(DVector<f64>, DMatrix<f64>), TaskError> {
    let mut s = arms.new_state();
    arms.evaluate(q, &mut s)?;
    let mut v = DVector::zeros(task.dim());
    let mut j = DMatrix::from_element(task.dim(), q.len(), f64::NAN);
    task.evaluate(&s, v.as_mut_slice(), j.rows_mut(0, task.dim()))?;
    Ok((v, j))
}

/// Relative error of a task's Jacobian against central differences at `q`.
fn fd_error<E: F64Evaluator>(arms: &E, task: &dyn Residual<E::State>, q: &[f64]) -> f64 {
    let (_, j) = value_and_jacobian(arms, task, q).expect("evaluates");
    assert!(j.iter().all(|x| x.is_finite()), "{}: every Jacobian entry written", task.name());
    let f = |x: &DVector<f64>| value_and_jacobian(arms, task, x.as_slice()).expect("evaluates").0;
    relative_error(&j, &central_jacobian(f, &DVector::from_column_slice(q), 1e-6))
}

fn generic_tasks<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
) -> Vec<Box<dyn Residual<cdts_core::space::CdtsState<A, B>>>> {
    let target = A::from_rotation_translation(
        &UnitQuaternion::from_scaled_axis(Vector3::new(0.3, -1.2, 0.4)),
        &Vector3::new(0.4, 0.1, 0.5),
    );
    let mut out: Vec<Box<dyn Residual<_>>> = Vec::new();
    for source in [MotorSource::Arm1, MotorSource::Arm2, MotorSource::Relative, MotorSource::Absolute] {
        for c in LogConvention::ALL {
            out.push(Box::new(generic::MotorTarget::new(source, &target, c)));
        }
        out.push(Box::new(generic::PointOnPlane::new(source, &Vector3::new(0.2, -0.3, 1.0), 0.4).unwrap()));
        out.push(Box::new(generic::Position { source, target: Vector3::new(0.4, 0.1, 0.3) }));
    }
    out.push(Box::new(generic::Distance { distance: 0.3 }));
    let x_axis = line_element::<A>(&Vector3::zeros(), &Vector3::x()).unwrap();
    let offset = line_element::<A>(&Vector3::new(0.0, 0.02, 0.1), &Vector3::new(0.3, 1.0, 0.2)).unwrap();
    out.push(Box::new(generic::LineAlignment { line1: x_axis, line2: offset }));
    out.push(Box::new(generic::AbsoluteAxis { line: line_element::<A>(&Vector3::zeros(), &Vector3::z()).unwrap() }));
    out.push(Box::new(JointTarget { reference: vec![0.1; 14] }));
    let model = panda("panda_hand_tcp").unwrap();
    let (mut lower, mut upper) = (model.lower_limits(), model.upper_limits());
    lower.extend(model.lower_limits());
    upper.extend(model.upper_limits());
    // Tight limits, so that some joints are outside.
    out.push(Box::new(JointLimits {
        lower: lower.iter().map(|l| l * 0.1).collect(),
        upper: upper.iter().map(|u| u * 0.1).collect(),
    }));
    out
}

fn conformal_tasks<B: ConformalBackend>() -> Vec<Box<dyn Residual<cdts_conformal::ConformalState<Cga, B>>>> {
    let (a, b, c, d) = (
        Vector3::new(0.5, 0.1, 0.3),
        Vector3::new(0.4, -0.3, 0.5),
        Vector3::new(0.6, 0.2, 0.7),
        Vector3::new(0.2, 0.0, 0.4),
    );
    let circle = Circle::through(&a, &b, &c).unwrap();
    let sphere = Sphere::through(&a, &b, &c, &d).unwrap();
    let plane = Plane::through(&a, &b, &c).unwrap();
    let line = Line::through(&a, &b).unwrap();
    let mut out: Vec<Box<dyn Residual<_>>> = vec![
        Box::new(conformal::CooperativePointReach::new(&a)),
        Box::new(conformal::Containment { target: circle }),
        Box::new(conformal::Containment { target: sphere }),
        Box::new(conformal::Containment { target: plane }),
        Box::new(conformal::Containment { target: line }),
        Box::new(conformal::ConformalDistance { distance: 0.3 }),
        Box::new(conformal::LineAlignment {
            line1: axis_line::<cdts_cga::Motor<f64>>(&Vector3::x()).unwrap(),
            line2: Line::through(&a, &d).unwrap(),
        }),
        Box::new(conformal::AbsoluteAxis { line: axis_line::<cdts_cga::Motor<f64>>(&Vector3::z()).unwrap() }),
    ];
    for source in [MotorSource::Arm1, MotorSource::Arm2, MotorSource::Relative, MotorSource::Absolute] {
        out.push(Box::new(
            conformal::PrimitiveReach::<cdts_cga::Motor<f64>, Point<f64>>::point(source, &plane).unwrap(),
        ));
        out.push(Box::new(
            conformal::PrimitiveReach::<cdts_cga::Motor<f64>, Point<f64>>::point(source, &circle).unwrap(),
        ));
        out.push(Box::new(
            conformal::PrimitiveReach::<cdts_cga::Motor<f64>, Point<f64>>::point(source, &Point::new(&a)).unwrap(),
        ));
        out.push(Box::new(conformal::PrimitiveReach::new(source, line, &Point::new(&b)).unwrap()));
    }
    out
}

fn random_configurations(n: usize) -> Vec<Vec<f64>> {
    let model = panda("panda_hand_tcp").unwrap();
    let ranges: Vec<_> = model.joints.iter().map(|j| j.lower..j.upper).collect();
    let mut rng = proptest::test_runner::TestRunner::deterministic();
    (0..n)
        .map(|_| {
            let (a, b) = (ranges.clone(), ranges.clone()).new_tree(&mut rng).unwrap().current();
            a.into_iter().chain(b).collect()
        })
        .collect()
}

#[test]
fn every_jacobian_matches_finite_differences() {
    let configurations = random_configurations(6);
    each_backend!(B => {
        let b = B::NAME;
        for q in configurations.iter().map(|q| q.as_slice()).chain([Q.as_slice()]) {
            for task in generic_tasks::<Cga, B>() {
                let e = fd_error(&workcell::<Cga>().with_backend::<B>(), task.as_ref(), q);
                assert!(e < 1e-6, "cga {b} {}: {e}", task.name());
            }
            for task in generic_tasks::<Dq, B>() {
                let e = fd_error(&workcell::<Dq>().with_backend::<B>(), task.as_ref(), q);
                assert!(e < 1e-6, "dq {b} {}: {e}", task.name());
            }
            for task in generic_tasks::<cdts_pga::Motor<f64>, B>() {
                let e = fd_error(&workcell::<cdts_pga::Motor<f64>>().with_backend::<B>(), task.as_ref(), q);
                assert!(e < 1e-6, "pga {b} {}: {e}", task.name());
            }
            // PGA's own formulation of a point on a plane (incidence with its trivector point).
            for source in [MotorSource::Arm1, MotorSource::Absolute] {
                let normal = Vector3::new(0.2, -0.3, 1.0);
                let task =
                    cdts_core::tasks::projective::PlaneIncidence::<cdts_pga::Motor<f64>>::new(source, &normal, 0.4)
                        .unwrap();
                let e = fd_error(&workcell::<cdts_pga::Motor<f64>>().with_backend::<B>(), &task, q);
                assert!(e < 1e-6, "pga {b} plane incidence: {e}");
            }
            let pga = workcell::<cdts_pga::Motor<f64>>().with_backend::<B>();
            let distance = cdts_core::tasks::projective::PointDistance { distance: 0.3 };
            let e = fd_error(&pga, &distance, q);
            assert!(e < 1e-6, "pga {b} point distance: {e}");
            // The same residual as the translations' |t1 - t2|² - d² (PGA's points, DQ's numbers).
            let (a, t) = (
                value_norm(&pga, &distance, q),
                value_norm(&pga, &cdts_core::tasks::generic::Distance { distance: 0.3 }, q),
            );
            assert!((a - t).abs() < 1e-12 * (1.0 + t), "pga {b}: {a} against {t}");
            for task in conformal_tasks::<B>() {
                let e = fd_error(&ConformalDualArm(workcell::<Cga>().with_backend::<B>()), task.as_ref(), q);
                assert!(e < 1e-6, "cga {b} {}: {e}", task.name());
            }
        }
    });
}

/// Arm 2 on arm 1's base, in arm 1's configuration nudged by `eps` at joint 4: the end
/// effectors are about `eps` x 0.3 m apart.
fn nearly_coincident(eps: f64) -> (DualArm<Cga>, Vec<f64>) {
    let arms = pair::<Cga>(&Pose::identity(), &Pose::identity());
    let mut q: Vec<f64> = Q[..7].iter().chain(Q[..7].iter()).copied().collect();
    q[10] += eps;
    (arms, q)
}

#[test]
fn jacobians_near_singular_cases() {
    each_backend!(B => {
        jacobians_near_singular_cases_with::<B>();
    });
}

fn jacobians_near_singular_cases_with<B: ConformalBackend>() {
    // The point pair nearly vanishes (end effectors ~0.3 mm apart).
    let (arms, q) = nearly_coincident(1e-3);
    let arms = arms.with_backend::<B>();
    let conformal = ConformalDualArm(arms.clone());
    for task in conformal_tasks::<B>() {
        let e = fd_error(&conformal, task.as_ref(), &q);
        assert!(e < 1e-5, "near-coincident {}: {e}", task.name());
    }
    // Nearly collinear lines: the same end-effector x-axis for both arms, nudged.
    let lines = conformal::LineAlignment {
        line1: axis_line::<cdts_cga::Motor<f64>>(&Vector3::x()).unwrap(),
        line2: axis_line::<cdts_cga::Motor<f64>>(&Vector3::x()).unwrap(),
    };
    let e = fd_error(&conformal, &lines, &q);
    assert!(e < 1e-5, "nearly collinear CGA lines: {e}");
    let x = line_element::<Cga>(&Vector3::zeros(), &Vector3::x()).unwrap();
    let plucker = generic::LineAlignment { line1: x, line2: x };
    let e = fd_error(&arms, &plucker, &q);
    assert!(e < 1e-5, "nearly collinear Plücker lines: {e}");
}

#[test]
fn coincident_end_effectors_are_a_typed_error() {
    let (arms, q) = nearly_coincident(0.0);
    let conformal = ConformalDualArm(arms);
    let mut s = conformal.new_state();
    conformal.evaluate(&q, &mut s).unwrap();
    assert!(s.point_pair.distance < 1e-9);
    assert!(s.point_pair.value.c.iter().all(|x| x.is_finite() && x.abs() < 1e-12));
    for task in [
        Box::new(conformal::CooperativePointReach::new(&Vector3::new(0.4, 0.0, 0.3))) as Box<dyn Residual<_>>,
        Box::new(conformal::Containment { target: Plane::from_normal_distance(&Vector3::z(), 0.3).unwrap() }),
    ] {
        let mut v = DVector::zeros(task.dim());
        let mut j = DMatrix::zeros(task.dim(), 14);
        match task.evaluate(&s, v.as_mut_slice(), j.rows_mut(0, task.dim())) {
            Err(TaskError::Coincident(c)) => {
                assert!(c.distance < 1e-9);
                assert!(TaskError::Coincident(c).to_string().contains("coincide"));
            }
            other => panic!("{}: {other:?}", task.name()),
        }
    }
}

fn end_effector_positions<E: Evaluator<State = cdts_conformal::ConformalState<Cga>>>(
    arms: &E,
    q: &[f64],
) -> (Vector3<f64>, Vector3<f64>) {
    let mut s = arms.new_state();
    arms.evaluate(q, &mut s).unwrap();
    (s.cdts.arm1.ee.translation(), s.cdts.arm2.ee.translation())
}

fn value_norm<E: F64Evaluator>(arms: &E, task: &dyn Residual<E::State>, q: &[f64]) -> f64 {
    value_and_jacobian(arms, task, q).unwrap().0.norm()
}

fn pose() -> impl Strategy<Value = Pose> {
    (common::vec3(), common::vec3())
        .prop_map(|(r, t)| Pose { rotation: UnitQuaternion::from_scaled_axis(r * 0.8), translation: t * 0.5 })
}

fn configuration() -> impl Strategy<Value = Vec<f64>> {
    let model = panda("panda_hand_tcp").unwrap();
    let ranges: Vec<_> = model.joints.iter().map(|j| j.lower..j.upper).collect();
    (ranges.clone(), ranges).prop_map(|(a, b)| a.into_iter().chain(b).collect())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// The point pair and its Jacobian from the paper's sandwich formulas (eq. 11-14) equal
    /// `up(x1) ∧ up(x2)` built from the end-effector positions, and its Jacobian the product
    /// rule on `∂x/∂q` from the LOCAL_WORLD_ALIGNED geometric Jacobians.
    #[test]
    fn point_pair_matches_an_independent_computation(q in configuration(), b1 in pose(), b2 in pose()) {
        let arms = ConformalDualArm(pair::<Cga>(&b1, &b2));
        let mut s = arms.new_state();
        arms.evaluate(&q, &mut s).unwrap();
        let (x1, x2) = (s.cdts.arm1.ee.translation(), s.cdts.arm2.ee.translation());
        let expected = PointPair::from_points(&x1, &x2);
        let err = (0..10).map(|i| (expected.c[i] - s.point_pair.value.c[i]).abs()).fold(0.0, f64::max);
        prop_assert!(err < 1e-12, "value {}", err);
        prop_assert!((s.point_pair.distance - (x1 - x2).norm()).abs() < 1e-12);
        let j1 = arms.0.arm1.geometric_jacobian_local_world_aligned(&s.cdts.arm1);
        let j2 = arms.0.arm2.geometric_jacobian_local_world_aligned(&s.cdts.arm2);
        let up_rate = |x: &Vector3<f64>, dx: Vector3<f64>| Point { c: [0.0, dx.x, dx.y, dx.z, x.dot(&dx)] };
        for k in 0..14 {
            let column = if k < 7 {
                up_rate(&x1, j1.fixed_view::<3, 1>(0, k).into_owned()).wedge(&Point::new(&x2))
            } else {
                Point::new(&x1).wedge(&up_rate(&x2, j2.fixed_view::<3, 1>(0, k - 7).into_owned()))
            };
            for i in 0..10 {
                prop_assert!((column.c[i] - s.point_pair.jacobian[(i, k)]).abs() < 1e-12, "J[{}, {}]", i, k);
            }
        }
    }
}

#[test]
fn containment_is_zero_exactly_on_the_primitive() {
    let arms = ConformalDualArm(workcell::<Cga>());
    for q in random_configurations(32) {
        let (x1, x2) = end_effector_positions(&arms, &q);
        let extra = Vector3::new(0.3, -0.7, 0.9) + x1 * 0.5;
        // "Off": the primitive through arm 1's point moved 5 cm out of the plane of x1, x2, extra.
        let normal = (x2 - x1).cross(&(extra - x1)).normalize();
        let fourth = extra + Vector3::new(0.1, 0.05, 0.15);
        // Each residual relative to the primitive's own scale (primitives are homogeneous).
        fn scaled<X: Primitive<f64> + Send + Sync + 'static, B: ConformalBackend>(
            x: X,
        ) -> (Box<dyn Residual<cdts_conformal::ConformalState<Cga, B>>>, f64) {
            let scale = x.coefficients().iter().fold(0.0_f64, |m, c| m.max(c.abs()));
            (Box::new(conformal::Containment { target: x }), scale)
        }
        let through = |a: Vector3<f64>| {
            vec![
                scaled(Circle::through(&a, &x2, &extra).unwrap()),
                scaled(Sphere::through(&a, &x2, &extra, &fourth).unwrap()),
                scaled(Plane::through(&a, &x2, &extra).unwrap()),
                scaled(Line::through(&a, &x2).unwrap()),
            ]
        };
        for (task, scale) in through(x1) {
            let n = value_norm(&arms, task.as_ref(), &q) / scale;
            assert!(n < 1e-12, "on: {} = {n}", task.name());
        }
        for (task, scale) in through(x1 + normal * 0.05) {
            let n = value_norm(&arms, task.as_ref(), &q) / scale;
            assert!(n > 1e-3, "off: {} = {n}", task.name());
        }
    }
}

#[test]
fn point_reaching_is_zero_iff_the_target_is_an_end_effector() {
    let arms = ConformalDualArm(workcell::<Cga>());
    for q in random_configurations(32) {
        let (x1, x2) = end_effector_positions(&arms, &q);
        for target in [x1, x2] {
            assert!(value_norm(&arms, &conformal::CooperativePointReach::new(&target), &q) < 1e-12);
        }
        for target in [x1 + Vector3::new(0.0, 0.01, 0.0), (x1 + x2) * 0.5, x2 * 1.1] {
            assert!(value_norm(&arms, &conformal::CooperativePointReach::new(&target), &q) > 1e-6);
        }
    }
}

#[test]
fn line_and_distance_residuals_vanish_exactly_when_they_should() {
    let arms = workcell::<Cga>();
    let conformal_arms = ConformalDualArm(arms.clone());
    for q in random_configurations(32) {
        let mut s = arms.state();
        arms.evaluate(&q, &mut s).unwrap();
        // The line of arm 2's x-axis, expressed in arm 1's end-effector frame: collinear.
        let in_ee1 = s.arm1.ee.reverse().compose(&s.arm2.ee);
        let (r, t) = in_ee1.to_rotation_translation();
        let x_axis = r * Vector3::x();
        let same = conformal::LineAlignment {
            line1: Line::from_point_direction(&t, &x_axis).unwrap(),
            line2: axis_line::<cdts_cga::Motor<f64>>(&Vector3::x()).unwrap(),
        };
        assert!(value_norm(&conformal_arms, &same, &q) < 1e-12);
        // Opposite direction is the same line too; a parallel shift or a tilt is not.
        let flipped = conformal::LineAlignment { line1: Line::from_point_direction(&t, &(-x_axis)).unwrap(), ..same };
        assert!(value_norm(&conformal_arms, &flipped, &q) < 1e-12);
        let shifted = conformal::LineAlignment {
            line1: Line::from_point_direction(&(t + r * Vector3::y() * 0.01), &x_axis).unwrap(),
            ..same
        };
        assert!(value_norm(&conformal_arms, &shifted, &q) > 1e-4);
        let tilted = conformal::LineAlignment {
            line1: Line::from_point_direction(&t, &(x_axis + r * Vector3::z() * 0.01)).unwrap(),
            ..same
        };
        assert!(value_norm(&conformal_arms, &tilted, &q) > 1e-4);
        let plucker = generic::LineAlignment {
            line1: line_element::<Cga>(&t, &x_axis).unwrap(),
            line2: line_element::<Cga>(&Vector3::zeros(), &Vector3::x()).unwrap(),
        };
        assert!(value_norm(&arms, &plucker, &q) < 1e-12);
        // Distance.
        let d = (s.arm1.ee.translation() - s.arm2.ee.translation()).norm();
        assert!(value_norm(&conformal_arms, &conformal::ConformalDistance { distance: d }, &q) < 1e-12);
        assert!(value_norm(&conformal_arms, &conformal::ConformalDistance { distance: d + 1e-3 }, &q) > 1e-4);
        assert!(value_norm(&arms, &generic::Distance { distance: d }, &q) < 1e-12);
    }
}

fn normal_equations<E: F64Evaluator>(arms: &E, task: &dyn Residual<E::State>, q: &[f64]) -> NormalEquations {
    cdts::tasks_report::normal_equations(arms, task, q).unwrap()
}

fn assert_same_normal_equations(a: NormalEquations, b: NormalEquations, scale: f64, what: &str) {
    let d = cdts::tasks_report::deviation(&a, &b, scale);
    assert!(d < 1e-12, "{what}: normal equations differ by {d}");
}

#[test]
fn the_tasks_table_finds_every_counterpart_equivalent() {
    let table = cdts::tasks_report::run(50).unwrap();
    assert_eq!(table.matches("| yes: ").count(), 6, "{table}");
    assert!(!table.contains("NO"), "{table}");
    // PGA, with DQ's formulations in its own products, has the same normal equations as DQ.
    assert_eq!(table.matches("| identical, ").count(), 6, "{table}");
    assert!(!table.contains("DIFFERENT"), "{table}");
}

#[test]
fn dq_and_cga_formulations_agree() {
    let (cga, dq) = (workcell::<Cga>(), workcell::<Dq>());
    let conformal_arms = ConformalDualArm(cga.clone());
    let normal = Vector3::new(0.2, -0.3, 1.0);
    let plane = Plane::from_normal_distance(&normal, 0.4).unwrap();
    let dq_line = |p: Vector3<f64>, u: Vector3<f64>| line_element::<Dq>(&p, &u).unwrap();
    let cga_line = |p: Vector3<f64>, u: Vector3<f64>| Line::from_point_direction(&p, &u.normalize()).unwrap();
    let (p1, u1, p2, u2) =
        (Vector3::new(0.0, 0.01, 0.02), Vector3::x(), Vector3::new(0.1, 0.0, -0.03), Vector3::new(0.2, 1.0, -0.1));
    for q in random_configurations(32) {
        let n = |a, b, s, what| assert_same_normal_equations(a, b, s, what);
        n(
            normal_equations(&conformal_arms, &conformal::ConformalDistance { distance: 0.3 }, &q),
            normal_equations(&dq, &generic::Distance { distance: 0.3 }, &q),
            1.0,
            "distance",
        );
        for source in [MotorSource::Arm1, MotorSource::Arm2, MotorSource::Absolute] {
            n(
                normal_equations(
                    &conformal_arms,
                    &conformal::PrimitiveReach::<cdts_cga::Motor<f64>, Point<f64>>::point(source, &plane).unwrap(),
                    &q,
                ),
                normal_equations(&dq, &generic::PointOnPlane::new(source, &normal, 0.4).unwrap(), &q),
                1.0,
                "point on plane",
            );
        }
        n(
            normal_equations(
                &conformal_arms,
                &conformal::LineAlignment { line1: cga_line(p1, u1), line2: cga_line(p2, u2) },
                &q,
            ),
            normal_equations(&dq, &generic::LineAlignment { line1: dq_line(p1, u1), line2: dq_line(p2, u2) }, &q),
            1.0,
            "collinear lines",
        );
        n(
            normal_equations(
                &conformal_arms,
                &conformal::AbsoluteAxis { line: cga_line(Vector3::zeros(), Vector3::z()) },
                &q,
            ),
            normal_equations(&dq, &generic::AbsoluteAxis { line: dq_line(Vector3::zeros(), Vector3::z()) }, &q),
            1.0,
            "absolute axis",
        );
        // The generic tasks on both algebras: the same numbers, except that the CGA generator
        // (gafro's bivector B, M = exp(-½B)) is twice DQ Robotics' log.
        let target =
            |_: ()| (UnitQuaternion::from_scaled_axis(Vector3::new(0.3, -1.2, 0.4)), Vector3::new(0.4, 0.1, 0.5));
        let (r, t) = target(());
        for source in [MotorSource::Relative, MotorSource::Absolute, MotorSource::Arm2] {
            for c in LogConvention::ALL {
                n(
                    normal_equations(
                        &cga,
                        &generic::MotorTarget::new(source, &Cga::from_rotation_translation(&r, &t), c),
                        &q,
                    ),
                    normal_equations(
                        &dq,
                        &generic::MotorTarget::new(source, &Dq::from_rotation_translation(&r, &t), c),
                        &q,
                    ),
                    2.0,
                    "motor target",
                );
            }
        }
        let x = Vector3::x();
        n(
            normal_equations(
                &cga,
                &generic::LineAlignment {
                    line1: line_element::<Cga>(&p1, &x).unwrap(),
                    line2: line_element::<Cga>(&p2, &u2).unwrap(),
                },
                &q,
            ),
            normal_equations(&dq, &generic::LineAlignment { line1: dq_line(p1, x), line2: dq_line(p2, u2) }, &q),
            1.0,
            "Plücker lines on both algebras",
        );
    }
}

#[test]
fn stacks_weight_and_compose() {
    let arms = ConformalDualArm(workcell::<Cga>());
    let target = Vector3::new(0.5, 0.2, 0.3);
    let stack = TaskStack::new()
        .with(conformal::CooperativePointReach::new(&target), 2.0)
        .with(conformal::ConformalDistance { distance: 0.4 }, 0.5)
        .with(JointTarget { reference: Q.to_vec() }, 0.1);
    assert_eq!(stack.dim(), 10 + 1 + 14);
    assert_eq!(stack.blocks(), vec![0..10, 10..11, 11..25]);
    assert_eq!(stack.basis().len(), 25);
    let (v, j) = value_and_jacobian(&arms, &stack, &Q).unwrap();
    let (v1, j1) = value_and_jacobian(&arms, &conformal::CooperativePointReach::new(&target), &Q).unwrap();
    assert!((v.rows(0, 10) - &v1 * 2.0).amax() < 1e-15);
    assert!((j.rows(0, 10) - &j1 * 2.0).amax() < 1e-15);
    assert!((j.rows(11, 14) - DMatrix::<f64>::identity(14, 14) * 0.1).amax() < 1e-15);
    // A stack of stacks is a residual too.
    let nested = TaskStack::new()
        .with(stack, 1.0)
        .with(conformal::AbsoluteAxis { line: axis_line::<cdts_cga::Motor<f64>>(&Vector3::z()).unwrap() }, 1.0);
    assert_eq!(nested.dim(), 35);
    assert!(fd_error(&arms, &nested, &Q) < 1e-6);
    // A wrong-length joint target is a typed error, not a panic.
    let bad = JointTarget { reference: vec![0.0; 3] };
    let mut s = arms.new_state();
    arms.evaluate(&Q, &mut s).unwrap();
    let mut v = vec![0.0; 3];
    let mut j = DMatrix::zeros(3, 14);
    assert!(matches!(bad.evaluate(&s, &mut v, j.rows_mut(0, 3)), Err(TaskError::Dimension { .. })));
}

/// A target motor and its negative are one pose: the pose-error residual log(±M̃t M) and its
/// Jacobian are the same numbers for both, for every source and convention, and they match
/// finite differences on the far side of the hemisphere too.
#[test]
fn motor_target_ignores_the_sign_of_the_target() {
    let arms = workcell::<Dq>();
    let target = Dq::from_rotation_translation(
        &UnitQuaternion::from_scaled_axis(Vector3::new(0.3, -1.2, 0.4)),
        &Vector3::new(0.4, 0.1, 0.5),
    );
    let negated = Dq::from_coefficients(&(-target.coefficients()));
    for source in [MotorSource::Arm1, MotorSource::Arm2, MotorSource::Relative, MotorSource::Absolute] {
        for c in LogConvention::ALL {
            let (plus, minus) =
                (generic::MotorTarget::new(source, &target, c), generic::MotorTarget::new(source, &negated, c));
            let (v1, j1) = value_and_jacobian(&arms, &plus, &Q).unwrap();
            let (v2, j2) = value_and_jacobian(&arms, &minus, &Q).unwrap();
            assert!((&v1 - &v2).amax() < 1e-14 && (&j1 - &j2).amax() < 1e-14, "{source:?} {c:?}");
            assert!(v1.norm() < std::f64::consts::PI * 2.0, "the shorter way: {}", v1.norm());
            assert!(fd_error(&arms, &minus, &Q) < 1e-6);
        }
    }
}
