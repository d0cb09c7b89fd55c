//! The cooperative similarity `V = T R D` of three and four Pandas: it maps the unit reference
//! onto `X_c` and `e1` onto the first end effector, its centre and radius are the circle's and
//! sphere's by plain linear algebra, `log V` and every residual on it have Jacobians equal to
//! central differences (random configurations, nearly collinear and nearly coplanar end
//! effectors), and flat or unsupported input is a typed error.

use cdts_algebra::finite_difference::central_jacobian;
use cdts_algebra::MotorBackend;
use cdts_algebra::MotorChart;
use cdts_algebra::{ConformalPrimitive, LogConvention, Native, RigidMotion, Similarity};
use cdts_api::each_backend;
use cdts_conformal::cooperative_tasks::{circle_similarity, Containment, Coordinates, Radius, ReachSimilarity};
use cdts_conformal::similarity::{CooperativeSimilarityState, SimilarityError};
use cdts_conformal::ConformalBackend;
use cdts_core::kinematics::Chain;
use cdts_core::multi_arm::CooperativeTaskSpace;
use cdts_core::robot::{panda, Pose};
use nalgebra::{DMatrix, DVector, Matrix3, UnitQuaternion, Vector3};

type Cga = cdts_cga::Motor<f64>;

fn space<B: ConformalBackend>(bases: &[Pose], convention: LogConvention) -> CooperativeTaskSpace<Cga, B> {
    let model = panda("panda_hand_tcp").unwrap();
    let chains = bases.iter().map(|b| Chain::<Cga, B>::new(model.clone(), b)).collect();
    CooperativeTaskSpace::new(chains, convention).unwrap()
}

/// N Pandas on a circle of radius 0.6 m, facing its centre.
fn ring(n: usize) -> Vec<Pose> {
    (0..n)
        .map(|k| {
            let angle = std::f64::consts::TAU * k as f64 / n as f64;
            Pose {
                rotation: UnitQuaternion::from_axis_angle(&Vector3::z_axis(), angle + std::f64::consts::PI),
                translation: Vector3::new(0.6 * angle.cos(), 0.6 * angle.sin(), 0.0),
            }
        })
        .collect()
}

/// Pandas side by side, shifted by `offsets`: at one configuration their end effectors are the
/// bases' shifts apart.
fn shifted(offsets: &[Vector3<f64>]) -> Vec<Pose> {
    offsets.iter().map(|t| Pose { rotation: UnitQuaternion::identity(), translation: *t }).collect()
}

fn nearly_collinear() -> Vec<Pose> {
    shifted(&[Vector3::zeros(), Vector3::new(0.5, 0.0, 0.0), Vector3::new(1.0, 1e-3, 0.0)])
}

fn nearly_coplanar() -> Vec<Pose> {
    let z = Vector3::new(0.0, 0.0, 1e-3);
    shifted(&[
        Vector3::zeros(),
        Vector3::new(0.6, 0.0, 0.0),
        Vector3::new(0.0, 0.6, 0.0),
        Vector3::new(0.5, 0.4, 0.0) + z,
    ])
}

fn configuration(n: usize, seed: f64) -> Vec<f64> {
    (0..7 * n).map(|i| 0.9 * ((i as f64 + 1.0) * seed).sin()).collect()
}

/// Every arm at one configuration.
fn same(n: usize) -> Vec<f64> {
    (0..n).flat_map(|_| configuration(1, 0.5)).collect()
}

fn state<B: ConformalBackend>(
    space: &CooperativeTaskSpace<Cga, B>,
    q: &[f64],
) -> Result<CooperativeSimilarityState<Cga>, SimilarityError> {
    let dofs: Vec<usize> = space.chains().iter().map(|c| c.dof()).collect();
    let mut s = space.state();
    space.evaluate(q, &mut s).unwrap();
    let mut v = CooperativeSimilarityState::new(&dofs, space.convention).unwrap();
    v.evaluate(&s)?;
    Ok(v)
}

/// The relative difference of `jacobian` from central differences of `f` at `q`.
/// The step is 1e-6, 1e-7 near the degenerate cases (where the radius is 250 m and 65 m, and the
/// difference quotient's truncation error grows with its curvature).
fn fd_error(f: impl Fn(&[f64]) -> Vec<f64>, jacobian: &DMatrix<f64>, q: &[f64]) -> f64 {
    let near = jacobian.amax() > 1e3;
    let step = if near { 1e-7 } else { 1e-6 };
    let fd =
        central_jacobian(|x: &DVector<f64>| DVector::from_vec(f(x.as_slice())), &DVector::from_column_slice(q), step);
    (fd - jacobian).amax() / (1.0 + jacobian.amax())
}

fn cases() -> Vec<(&'static str, Vec<Pose>, Vec<f64>)> {
    let mut cases = Vec::new();
    for n in [3, 4] {
        for seed in [0.37, 1.3, 2.9] {
            cases.push(("ring", ring(n), configuration(n, seed)));
        }
    }
    cases.push(("nearly collinear", nearly_collinear(), same(3)));
    cases.push(("nearly coplanar", nearly_coplanar(), same(4)));
    cases
}

#[test]
fn the_log_jacobian_is_its_derivative() {
    for (name, bases, q) in cases() {
        for convention in LogConvention::ALL {
            each_backend!(B => {
            let backend = B::NAME;
                    let space = space::<B>(&bases, convention);
                    let v = state(&space, &q).unwrap();
                    let e = fd_error(|x| state(&space, x).unwrap().value.as_slice().to_vec(), &v.jacobian, &q);
                    assert!(e < 1e-6, "{name} N={} {convention:?} {backend:?}: {e:e}", bases.len());
                    assert!(v.value.iter().chain(v.jacobian.iter()).all(|x| x.is_finite()));
                });
        }
    }
}

/// The circle through three points and the sphere through four, by plain linear algebra.
fn round_through(p: &[Vector3<f64>]) -> (Vector3<f64>, f64) {
    let rows: Vec<_> = p[1..].iter().map(|x| (x - p[0]).transpose()).collect();
    let rhs: Vec<f64> = p[1..].iter().map(|x| 0.5 * (x.norm_squared() - p[0].norm_squared())).collect();
    let center = if p.len() == 4 {
        Matrix3::from_rows(&rows).lu().solve(&Vector3::from_column_slice(&rhs)).unwrap()
    } else {
        // The circle's centre: in the plane of the three points.
        let normal = rows[0].transpose().cross(&rows[1].transpose());
        let m = Matrix3::from_rows(&[rows[0], rows[1], normal.transpose()]);
        m.lu().solve(&Vector3::new(rhs[0], rhs[1], normal.dot(&p[0]))).unwrap()
    };
    (center, (p[0] - center).norm())
}

#[test]
fn the_similarity_maps_the_reference_onto_the_primitive() {
    for (name, bases, q) in cases() {
        let space = space::<Native>(&bases, LogConvention::Decoupled);
        let v = state(&space, &q).unwrap();
        let mut s = space.state();
        space.evaluate(&q, &mut s).unwrap();
        let p: Vec<Vector3<f64>> =
            s.chains.iter().map(|c| c.ee.to_homogeneous().fixed_view::<3, 1>(0, 3).into()).collect();
        let (center, radius) = round_through(&p);
        let scale = 1.0 + center.norm();
        assert!((v.center - center).norm() < 1e-9 * scale * radius.max(1.0), "{name}: {} vs {center}", v.center);
        assert!((v.radius - radius).abs() < 1e-9 * radius.max(1.0), "{name}: {} vs {radius}", v.radius);
        // e1 onto the first end effector.
        let e1 = v.similarity.apply(&cdts_cga::Point::new(&Vector3::x())).try_position().unwrap();
        assert!((e1 - p[0]).norm() < 1e-9 * scale * radius.max(1.0), "{name}");
        // The unit reference onto X_c, up to a positive factor.
        let reference: Vec<f64> = if p.len() == 3 {
            let r = cdts_cga::Circle::through(&Vector3::x(), &Vector3::y(), &-Vector3::x()).unwrap();
            v.similarity.apply(&r).coefficients().to_vec()
        } else {
            let r = cdts_cga::Sphere::through(&Vector3::x(), &Vector3::y(), &-Vector3::x(), &Vector3::z()).unwrap();
            v.similarity.apply(&r).coefficients().to_vec()
        };
        let (a, b) = (DVector::from_vec(reference), DVector::from_column_slice(&v.primitive.value));
        let cosine = a.dot(&b) / (a.norm() * b.norm());
        assert!(cosine.abs() > 1.0 - 1e-12, "{name}: {cosine}");
        if p.len() == 3 {
            assert!(cosine > 0.0, "{name}: the circle's orientation");
        }
    }
}

/// A residual: state in, values and Jacobian out.
type Evaluate<'a> = &'a dyn Fn(&CooperativeSimilarityState<Cga>, &mut [f64], &mut DMatrix<f64>);

fn residual_error<B: ConformalBackend>(
    space: &CooperativeTaskSpace<Cga, B>,
    q: &[f64],
    rows: usize,
    evaluate: Evaluate<'_>,
) -> f64 {
    let n = space.dof();
    let run = |x: &[f64]| {
        let v = state(space, x).unwrap();
        let (mut r, mut j) = (vec![0.0; rows], DMatrix::zeros(rows, n));
        evaluate(&v, &mut r, &mut j);
        (r, j)
    };
    let (_, j) = run(q);
    fd_error(|x| run(x).0, &j, q)
}

#[test]
fn every_residual_jacobian_is_its_derivative() {
    let target =
        circle_similarity::<Cga>(&Vector3::new(0.1, -0.2, 0.5), &Vector3::new(0.2, 0.1, 1.0).normalize(), 0.3).unwrap();
    let sphere = cdts_cga::Sphere::from_center_radius(&Vector3::new(0.0, 0.1, 0.4), 0.5).unwrap();
    let plane = cdts_cga::Plane::from_normal_distance(&Vector3::new(0.1, 0.0, 1.0).normalize(), 0.4).unwrap();
    for (name, bases, q) in cases() {
        each_backend!(B => {
        let backend = B::NAME;
            let space = space::<B>(&bases, LogConvention::Decoupled);
            for coordinates in [Coordinates::Similarity, Coordinates::Circle, Coordinates::Sphere] {
                let task = ReachSimilarity { target, coordinates };
                let e = residual_error(&space, &q, task.rows(), &|v, r, j| task.evaluate(v, r, j).unwrap());
                assert!(e < 1e-6, "{name} {backend:?} {coordinates:?}: {e:e}");
            }
            let radius = Radius { target: 0.3 };
            let e = residual_error(&space, &q, 1, &|v, r, j| radius.evaluate(v, r, j));
            assert!(e < 1e-6, "{name} {backend:?} radius: {e:e}");
            for contain in [Containment::<Cga>::in_sphere(&sphere), Containment::in_plane(&plane)] {
                let e = residual_error(&space, &q, contain.rows(), &|v, r, j| contain.evaluate(v, r, j));
                assert!(e < 1e-6, "{name} {backend:?} containment: {e:e}");
            }
        });
    }
}

fn residual(task: &ReachSimilarity<Cga>, v: &CooperativeSimilarityState<Cga>) -> f64 {
    let (mut r, mut j) = (vec![0.0; task.rows()], DMatrix::zeros(task.rows(), v.jacobian.ncols()));
    task.evaluate(v, &mut r, &mut j).unwrap();
    r.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

#[test]
fn a_residual_vanishes_exactly_where_its_coordinates_say() {
    for n in [3, 4] {
        let space = space::<Native>(&ring(n), LogConvention::Decoupled);
        let v = state(&space, &configuration(n, 1.3)).unwrap();
        let reach = |target, coordinates| ReachSimilarity { target, coordinates };
        assert!(residual(&reach(v.similarity, Coordinates::Similarity), &v) < 1e-12);
        // The same primitive turned about its normal (circle) or any axis (sphere): only the
        // full similarity sees it.
        let axis = if n == 3 { v.frame.column(2).into_owned() } else { Vector3::new(0.3, -0.5, 0.8).normalize() };
        let turn =
            cdts_cga::Motor::from_axis_angle_translation(&nalgebra::Unit::new_normalize(axis), 0.7, &Vector3::zeros());
        let about_center = Cga::from_translation(&v.center).compose(&turn).compose(&Cga::from_translation(&-v.center));
        let turned = Similarity { motor: about_center, half_log_scale: 0.0 }.compose(&v.similarity);
        let free = if n == 3 { Coordinates::Circle } else { Coordinates::Sphere };
        assert!(residual(&reach(turned, free), &v) < 1e-12, "N={n}");
        assert!(residual(&reach(turned, Coordinates::Similarity), &v) > 0.1, "N={n}");
        // A bigger primitive: every selection sees it.
        let bigger = Similarity { motor: v.similarity.motor, half_log_scale: v.similarity.half_log_scale + 0.1 };
        assert!((residual(&reach(bigger, free), &v) - 0.1).abs() < 1e-12, "N={n}");
        // Containment: zero in the sphere through the end effectors (and one more point).
        let mut s = space.state();
        space.evaluate(&configuration(n, 1.3), &mut s).unwrap();
        let p: Vec<Vector3<f64>> = s.chains.iter().map(|c| c.ee.translation()).collect();
        let fourth = if n == 3 { v.center + v.frame.column(2) * v.radius } else { p[3] };
        let sphere = cdts_cga::Sphere::through(&p[0], &p[1], &p[2], &fourth).unwrap();
        let contain = Containment::<Cga>::in_sphere(&sphere);
        let (mut r, mut j) = (vec![0.0; 10], DMatrix::zeros(10, space.dof()));
        contain.evaluate(&v, &mut r, &mut j);
        let size = sphere.to_multivector().amax() * v.primitive.value.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        assert!(r.iter().all(|x| x.abs() < 1e-12 * size), "N={n}: {r:?}");
    }
}

#[test]
fn flat_and_unsupported_input_is_a_typed_error() {
    // Exactly collinear end effectors: bases in a row, one configuration.
    let row = shifted(&[Vector3::zeros(), Vector3::new(0.5, 0.0, 0.0), Vector3::new(1.0, 0.0, 0.0)]);
    let e = state(&space::<Native>(&row, LogConvention::Decoupled), &same(3)).unwrap_err();
    assert_eq!(e, SimilarityError::Flat { count: 3 });
    assert!(e.to_string().contains("collinear"));
    let plane = shifted(&[Vector3::zeros(), Vector3::x() * 0.6, Vector3::y() * 0.6, Vector3::new(0.5, 0.4, 0.0)]);
    let e = state(&space::<Native>(&plane, LogConvention::Decoupled), &same(4)).unwrap_err();
    assert_eq!(e, SimilarityError::Flat { count: 4 });
    assert!(e.to_string().contains("coplanar"));
    // A square's corners lie on one circle: X_c vanishes.
    let square = shifted(&[Vector3::zeros(), Vector3::x() * 0.6, Vector3::y() * 0.6, Vector3::new(0.6, 0.6, 0.0)]);
    let e = state(&space::<Native>(&square, LogConvention::Decoupled), &same(4)).unwrap_err();
    assert_eq!(e, SimilarityError::Concyclic);
    // Coincident end effectors.
    let twice = shifted(&[Vector3::zeros(), Vector3::zeros(), Vector3::x()]);
    let e = state(&space::<Native>(&twice, LogConvention::Decoupled), &same(3)).unwrap_err();
    assert!(matches!(e, SimilarityError::Coincident(_)), "{e}");
    // Two or five end effectors.
    for n in [2, 5] {
        let e = CooperativeSimilarityState::<Cga>::new(&vec![7; n], LogConvention::Decoupled).unwrap_err();
        assert_eq!(e.found, n);
    }
    // Bad targets.
    assert!(circle_similarity::<Cga>(&Vector3::zeros(), &Vector3::zeros(), 0.3).is_err());
    assert!(circle_similarity::<Cga>(&Vector3::zeros(), &Vector3::z(), -0.3).is_err());
    assert!(circle_similarity::<Cga>(&Vector3::new(f64::NAN, 0.0, 0.0), &Vector3::z(), 0.3).is_err());
}
