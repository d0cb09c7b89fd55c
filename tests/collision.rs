//! Distances between links of two Pandas (point-point, point-line, point-plane, line-line,
//! point-segment, segment-segment, sphere-sphere, capsule-capsule, capsule-sphere, capsule-plane,
//! sphere-plane) and between links and the workcell: each Jacobian row against central
//! differences over all 14 joints at random configurations, at the stretched (singular)
//! configuration, for nearly parallel lines and for touching capsules; the three algebras' values
//! and rows agreeing; the Panda's capsules where the kinematics puts the links.

use cdts_algebra::LogConvention;
use cdts_core::collision::{distance, ArmShapes, Body, BodyFrames, CollisionError, Measure, Measuring, Placed, Shape};
use cdts_core::robot::panda;
use cdts_core::space::DualArm;
use cdts_core::workcell::{ready_configuration, two_pandas, DEFAULT_EE_FRAME};
use nalgebra::Vector3;
use proptest::prelude::*;

type Dq = cdts_dq::DualQuaternion<f64>;
type Cga = cdts_cga::Motor<f64>;
type Pga = cdts_pga::Motor<f64>;

fn arms<A: Measuring>() -> DualArm<A> {
    two_pandas::<A>(DEFAULT_EE_FRAME, LogConvention::Screw).unwrap()
}

fn frames_at<A: Measuring>(arms: &DualArm<A>, q: &[f64]) -> BodyFrames<A> {
    let mut state = arms.state();
    arms.evaluate(q, &mut state).unwrap();
    BodyFrames::of_cdts(&state)
}

/// `(value, row)` at `q`.
fn measured<A: Measuring>(arms: &DualArm<A>, q: &[f64], x: &Placed, y: &Placed) -> (f64, Vec<f64>) {
    let frames = frames_at(arms, q);
    let mut row = vec![0.0; 14];
    let d = distance(&frames, x, y, Some(&mut row)).unwrap();
    (d.value, row)
}

/// The row against central differences (relative to the largest entry).
fn check_row<A: Measuring>(arms: &DualArm<A>, q: &[f64], x: &Placed, y: &Placed, what: &str) -> (f64, Vec<f64>) {
    let (value, row) = measured(arms, q, x, y);
    let h = 1e-6;
    let mut scale: f64 = 1.0;
    let mut fd = vec![0.0; 14];
    for c in 0..14 {
        let (mut qp, mut qm) = (q.to_vec(), q.to_vec());
        qp[c] += h;
        qm[c] -= h;
        fd[c] = (measured(arms, &qp, x, y).0 - measured(arms, &qm, x, y).0) / (2.0 * h);
        scale = scale.max(fd[c].abs());
    }
    let err = row.iter().zip(&fd).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(err <= 1e-6 * scale, "{} {what}: |J - FD| = {err:e}\n J  {row:?}\n FD {fd:?}", A::NAME_OF);
    (value, row)
}

trait Named {
    const NAME_OF: &'static str;
}
impl<A: cdts_algebra::RigidMotion> Named for A {
    const NAME_OF: &'static str = A::NAME;
}

fn link(arm: usize, joint: usize, shape: Shape) -> Placed {
    Placed { body: Body::Link { arm, joint }, shape }
}

fn world(shape: Shape) -> Placed {
    Placed { body: Body::World, shape }
}

/// One pair of every kind, on links of both arms and the world, from local coordinates `p`.
fn pairs(p: &[Vector3<f64>; 4], joints: (usize, usize)) -> Vec<(&'static str, Placed, Placed)> {
    let (j1, j2) = joints;
    let cap = |a, b, r| Shape::Capsule { a, b, radius: r };
    vec![
        ("point-point", link(0, j1, Shape::Point(p[0])), link(1, j2, Shape::Point(p[1]))),
        ("point-line", link(0, j1, Shape::Point(p[0])), link(1, j2, Shape::Line { point: p[1], direction: p[2] })),
        ("line-point", link(1, j2, Shape::Line { point: p[1], direction: p[2] }), link(0, j1, Shape::Point(p[0]))),
        ("point-plane", link(0, j1, Shape::Point(p[0])), link(1, j2, Shape::Plane { normal: p[3], offset: 0.1 })),
        (
            "line-line",
            link(0, j1, Shape::Line { point: p[0], direction: p[3] }),
            link(1, j2, Shape::Line { point: p[1], direction: p[2] }),
        ),
        ("point-segment", link(0, j1, Shape::Point(p[0])), link(1, j2, Shape::Segment(p[1], p[2]))),
        ("segment-segment", link(0, j1, Shape::Segment(p[0], p[3])), link(1, j2, Shape::Segment(p[1], p[2]))),
        (
            "sphere-sphere",
            link(0, j1, Shape::Sphere { center: p[0], radius: 0.05 }),
            link(1, j2, Shape::Sphere { center: p[1], radius: 0.07 }),
        ),
        ("capsule-capsule", link(0, j1, cap(p[0], p[3], 0.05)), link(1, j2, cap(p[1], p[2], 0.06))),
        (
            "capsule-sphere",
            link(0, j1, cap(p[0], p[3], 0.05)),
            link(1, j2, Shape::Sphere { center: p[1], radius: 0.04 }),
        ),
        (
            "capsule-world plane",
            link(1, j2, cap(p[1], p[2], 0.06)),
            world(Shape::Plane { normal: Vector3::new(0.1, 0.2, 1.0), offset: 0.05 }),
        ),
        (
            "world plane-sphere",
            world(Shape::Plane { normal: Vector3::new(-0.3, 0.0, 1.0), offset: 0.2 }),
            link(0, j1, Shape::Sphere { center: p[0], radius: 0.03 }),
        ),
        (
            "capsule-world sphere",
            link(0, j1, cap(p[0], p[3], 0.05)),
            world(Shape::Sphere { center: Vector3::new(0.5, 0.0, 0.4), radius: 0.1 }),
        ),
        ("same arm: capsule-capsule", link(0, j1, cap(p[0], p[3], 0.05)), link(0, j2, cap(p[1], p[2], 0.05))),
    ]
}

fn coordinates() -> impl Strategy<Value = [Vector3<f64>; 4]> {
    let v = || (-0.2..0.2f64, -0.2..0.2f64, -0.2..0.2f64).prop_map(|(x, y, z)| Vector3::new(x, y, z));
    (v(), v(), v(), v())
        .prop_map(|(a, b, c, d)| [a, b, c + Vector3::new(0.05, 0.0, 0.0), d + Vector3::new(0.0, 0.0, 0.05)])
}

fn configuration() -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(-2.5..2.5f64, 14)
}

/// Every kind of pair in the three algebras: rows against central differences, and the
/// algebras' values and rows the same.
fn all_algebras(q: &[f64], p: &[Vector3<f64>; 4], joints: (usize, usize)) {
    let (dq, cga, pga) = (arms::<Dq>(), arms::<Cga>(), arms::<Pga>());
    for (what, x, y) in pairs(p, joints) {
        let a = check_row(&dq, q, &x, &y, what);
        let b = check_row(&cga, q, &x, &y, what);
        let c = check_row(&pga, q, &x, &y, what);
        for (name, other) in [("cga", &b), ("pga", &c)] {
            assert!((a.0 - other.0).abs() <= 1e-12 * a.0.abs().max(1.0), "{what}: dq {} vs {name} {}", a.0, other.0);
            let diff = a.1.iter().zip(&other.1).map(|(u, v)| (u - v).abs()).fold(0.0, f64::max);
            assert!(
                diff <= 1e-10 * a.1.iter().fold(1.0f64, |m, v| m.max(v.abs())),
                "{what}: rows of dq and {name} differ by {diff:e}"
            );
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn jacobians_against_central_differences(q in configuration(), p in coordinates(), j1 in 0..7usize, j2 in 0..7usize) {
        all_algebras(&q, &p, (j1, j2));
    }
}

#[test]
fn at_the_stretched_singular_configuration() {
    let p = [
        Vector3::new(0.05, 0.0, 0.1),
        Vector3::new(0.0, 0.1, 0.0),
        Vector3::new(0.1, 0.0, 0.05),
        Vector3::new(0.0, 0.0, 0.2),
    ];
    all_algebras(&[0.0; 14], &p, (6, 3));
    all_algebras(&ready_configuration(), &p, (4, 6));
}

#[test]
fn parallel_and_nearly_parallel_lines() {
    // Two lines on the same link of arm 1 and of arm 2 along their z axes: at q = 0 both arms
    // stand straight up, so the lines are parallel (the parallel branch), then nearly so.
    let line = |arm, point| link(arm, 6, Shape::Line { point, direction: Vector3::z() });
    let (dq, cga, pga) = (arms::<Dq>(), arms::<Cga>(), arms::<Pga>());
    let (x, y) = (line(0, Vector3::zeros()), line(1, Vector3::new(0.05, 0.0, 0.0)));
    let frames = (frames_at(&dq, &[0.0; 14]), frames_at(&cga, &[0.0; 14]), frames_at(&pga, &[0.0; 14]));
    // The bases are 0.8 m apart along y, the second line 0.05 m off along x.
    let expected = 0.8f64.powi(2) + 0.05f64.powi(2);
    for v in [distance(&frames.0, &x, &y, None), distance(&frames.1, &x, &y, None), distance(&frames.2, &x, &y, None)] {
        assert!((v.unwrap().value - expected).abs() < 1e-12);
    }
    // Tilted a little (the distance of lines jumps at parallelism: the rows are checked off it).
    for tilt in [1e-3, 1e-2] {
        let mut q = [0.0; 14];
        q[8] = tilt; // arm 2's second joint tilts it
        check_row(&dq, &q, &x, &y, "nearly parallel lines");
        check_row(&cga, &q, &x, &y, "nearly parallel lines");
        check_row(&pga, &q, &x, &y, "nearly parallel lines");
    }
    // The hands' capsules.
    let arms = arms::<Dq>();
    let shapes = ArmShapes::panda(&panda(DEFAULT_EE_FRAME).unwrap());
    let hand = &shapes.capsules[shapes.index("hand").unwrap()];
    let cap = |arm| link(arm, hand.joint, Shape::of(hand));
    let q = ready_configuration();
    let (d, _) = measured(&arms, &q, &cap(0), &cap(1));
    assert!(d > 0.3, "the ready hands are apart: {d}");
    check_row(&arms, &q, &cap(0), &cap(1), "hands");
}

#[test]
fn the_panda_capsules_follow_the_links() {
    let model = panda(DEFAULT_EE_FRAME).unwrap();
    let shapes = ArmShapes::panda(&model);
    let names: Vec<&str> = shapes.capsules.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["link1", "link2", "link3", "link4", "link5", "link6", "link7", "hand"]);
    // Link 4's capsule ends where joint 5 is, and the hand's centre lies 0.07 m behind the TCP.
    let arms = arms::<Dq>();
    let q = ready_configuration();
    let mut state = arms.state();
    arms.evaluate(&q, &mut state).unwrap();
    let frames = BodyFrames::of_cdts(&state);
    let f = |k: usize| state.arm1.frame_rotation_translation(k);
    let link4 = &shapes.capsules[3];
    let end = f(3).0 * link4.b + f(3).1;
    assert!((end - f(4).1).norm() < 1e-12);
    let hand = Placed {
        body: Body::Link { arm: 0, joint: 6 },
        shape: Shape::Sphere { center: (shapes.capsules[7].a + shapes.capsules[7].b) / 2.0, radius: 0.0 },
    };
    let tcp = state.arm1.ee;
    let tcp_point = Placed {
        body: Body::World,
        shape: Shape::Point(cdts_algebra::MotorChart::transform_point(&tcp, &Vector3::new(0.0, 0.0, -0.07))),
    };
    let d = distance(&frames, &hand, &tcp_point, None).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(d.measure, Measure::Surface);
    assert!(d.value.abs() < 1e-12, "{}", d.value);
}

#[test]
fn bad_shapes_are_errors() {
    let arms = arms::<Dq>();
    let frames = frames_at(&arms, &ready_configuration());
    let p = link(0, 3, Shape::Point(Vector3::zeros()));
    let cases = [
        (link(0, 9, Shape::Point(Vector3::zeros())), "no such body"),
        (link(2, 0, Shape::Point(Vector3::zeros())), "no such body"),
        (link(1, 0, Shape::Line { point: Vector3::zeros(), direction: Vector3::zeros() }), "degenerate"),
        (link(1, 0, Shape::Sphere { center: Vector3::zeros(), radius: -1.0 }), "degenerate"),
        (link(1, 0, Shape::Point(Vector3::new(f64::NAN, 0.0, 0.0))), "degenerate"),
        (link(1, 0, Shape::Plane { normal: Vector3::zeros(), offset: 0.0 }), "degenerate"),
    ];
    for (y, message) in cases {
        let e = distance(&frames, &p, &y, None).unwrap_err();
        assert!(e.to_string().contains(message), "{e}");
    }
    let line = link(1, 0, Shape::Line { point: Vector3::zeros(), direction: Vector3::x() });
    let plane = world(Shape::Plane { normal: Vector3::z(), offset: 0.0 });
    assert!(matches!(distance(&frames, &line, &plane, None), Err(CollisionError::Unsupported { .. })));
    let mut short = [0.0; 3];
    assert!(matches!(
        distance(&frames, &p, &line, Some(&mut short)),
        Err(CollisionError::RowLength { expected: 14, found: 3 })
    ));
}

#[test]
fn a_urdfs_collision_cylinders_and_spheres_are_capsules() {
    // Panda's link 4 gets a cylinder 0.2 m long centred 0.1 m below its origin, the hand a sphere
    // (on the hand, rigidly below joint 7) and a mesh (skipped).
    let cylinder = r#"<collision><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.2"/></geometry></collision>"#;
    let sphere = r#"<collision><origin xyz="0 0 0.05"/><geometry><sphere radius="0.04"/></geometry></collision><collision><geometry><mesh filename="hand.stl"/></geometry></collision>"#;
    let urdf = cdts_core::robot::PANDA_URDF
        .replacen(r#"<link name="panda_link4">"#, &format!(r#"<link name="panda_link4">{cylinder}"#), 1)
        .replacen(r#"<link name="panda_hand">"#, &format!(r#"<link name="panda_hand">{sphere}"#), 1);
    let model = cdts_core::robot::ArmModel::from_urdf_str(&urdf, DEFAULT_EE_FRAME).unwrap();
    let shapes = ArmShapes::from_collisions(&model).unwrap();
    let names: Vec<&str> = shapes.capsules.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["panda_link4", "panda_hand"]);
    let (link4, hand) = (&shapes.capsules[0], &shapes.capsules[1]);
    assert_eq!((link4.joint, link4.radius), (3, 0.06));
    assert!((link4.a - Vector3::new(0.0, 0.0, -0.2)).norm() < 1e-15 && link4.b.norm() < 1e-15);
    // The hand sits 0.107 m above joint 7, turned -45° about z: its sphere 0.157 m up.
    assert_eq!((hand.joint, hand.radius), (6, 0.04));
    assert!((hand.a - Vector3::new(0.0, 0.0, 0.157)).norm() < 1e-12 && hand.a == hand.b, "{:?}", hand.a);
    assert!(ArmShapes::from_collisions(&panda(DEFAULT_EE_FRAME).unwrap()).is_none());
    // A negative radius is refused with its line.
    let bad = cdts_core::robot::PANDA_URDF.replacen(
        r#"<link name="panda_link4">"#,
        r#"<link name="panda_link4"><collision><geometry><sphere radius="-1"/></geometry></collision>"#,
        1,
    );
    let e = cdts_core::robot::ArmModel::from_urdf_str(&bad, DEFAULT_EE_FRAME).unwrap_err();
    assert!(e.to_string().contains("radius"), "{e}");
}

#[test]
fn distances_beyond_double_precision_are_errors() {
    let arms = arms::<Dq>();
    let frames = frames_at(&arms, &ready_configuration());
    let huge = link(0, 6, Shape::Point(Vector3::new(1.3e154, 1.3e154, 0.0)));
    let mut row = [0.0; 14];
    let e = distance(&frames, &huge, &world(Shape::Point(Vector3::zeros())), Some(&mut row)).unwrap_err();
    assert!(e.to_string().contains("beyond double precision"), "{e}");
}
