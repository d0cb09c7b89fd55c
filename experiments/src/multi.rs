//! Cooperative task spaces of more than two arms (Löw, Bilaloglu, Calinon, arXiv 2510.26362):
//!
//! - `three-arm-circle`: three Pandas 120° apart around a table, facing its centre, bring their
//!   end effectors onto a target circle through the cooperative circle `X1 ∧ X2 ∧ X3`;
//! - `four-arm-sphere`: four Pandas 90° apart onto a target sphere through `X1 ∧ … ∧ X4`;
//! - `three-arm-mean`: the mean motor `exp(⅓ Σ log M_i)` of three arms reaches a pose, in DQ,
//!   CGA and PGA.
//!
//! A primitive is reached twice: when `X_c / |X_c|` equals `±Y / |Y|` (both a primitive's
//! coefficient vector up to scale: equal iff the primitives coincide), and when the cooperative
//! similarity reaches the target's, `log(V_t⁻¹ V) = 0` in the coordinates that move the primitive
//! (all but the rotation about a circle's normal; translation and scale for a sphere). Both are
//! solved by damped Gauss-Newton with the null space pulled toward the start. The checks are recomputed from the final configurations by
//! an independent computation: end-effector positions from homogeneous matrices, the circle
//! through three points and the sphere through four by plain linear algebra, the mean of the
//! rotations' axis-angles and of the translations.

use super::figure::{render, Figure, Scene, Shape};
use super::view;
use super::{Check, Experiment};
use crate::error::ExperimentError;
use cdts_algebra::BladeMatrices;
use cdts_algebra::MotorChart;
use cdts_algebra::Native;
use cdts_algebra::{LogConvention, MotorAlgebra};
use cdts_conformal::cooperative_tasks::{circle_similarity, sphere_similarity, Coordinates, ReachSimilarity};
use cdts_conformal::primitive::CooperativePrimitiveState;
use cdts_conformal::similarity::CooperativeSimilarityState;
use cdts_conformal::ConformalBackend;
use cdts_core::kinematics::Chain;
use cdts_core::multi_arm::{CooperativeState, CooperativeTaskSpace};
use cdts_core::robot::{panda, Pose};
use cdts_core::space::CdtsBackend;
use cdts_core::workcell::{DEFAULT_EE_FRAME, PANDA_READY};
use cdts_solvers::{least_squares, FnLeastSquares, Method, NullSpacePull, Options, ProblemError};
use cdts_view::{Shape as ViewShape, ViewScene};
use nalgebra::{DMatrix, DVector, UnitQuaternion, Vector3};
use serde::Serialize;

type Cga = cdts_cga::Motor<f64>;

/// Distance of the bases from the table's centre (m).
const RING: f64 = 0.75;

/// N Pandas on a circle of radius `RING` (0.75 m) around the origin, 360°/N apart, each facing the
/// centre (its x-axis toward it).
pub fn ring_bases(n: usize) -> Vec<Pose> {
    (0..n)
        .map(|k| {
            let angle = std::f64::consts::TAU * k as f64 / n as f64;
            Pose {
                rotation: UnitQuaternion::from_axis_angle(&Vector3::z_axis(), angle + std::f64::consts::PI),
                translation: Vector3::new(RING * angle.cos(), RING * angle.sin(), 0.0),
            }
        })
        .collect()
}

/// Three Pandas hanging from a ring 1.2 m above the table, 120° apart, facing its centre: their
/// hands point up, so that every end-effector rotation is far from a half turn (where the
/// logarithm, and with it the mean of logarithms, jumps between `±` axes).
pub fn ceiling_bases(n: usize) -> Vec<Pose> {
    ring_bases(n)
        .into_iter()
        .map(|b| Pose {
            rotation: b.rotation * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI),
            translation: b.translation + Vector3::new(0.0, 0.0, 1.2),
        })
        .collect()
}

fn space<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    n: usize,
) -> Result<CooperativeTaskSpace<A, B>, ExperimentError> {
    space_at::<A, B>(&ring_bases(n))
}

fn space_at<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    bases: &[Pose],
) -> Result<CooperativeTaskSpace<A, B>, ExperimentError> {
    let model = panda(DEFAULT_EE_FRAME)?;
    let chains = bases.iter().map(|b| Chain::<A, B>::new(model.clone(), b)).collect();
    Ok(CooperativeTaskSpace::new(chains, LogConvention::Decoupled)?)
}

/// Every arm at the ready pose; with four, the elbows alternately bent ±0.3 rad, so that the end
/// effectors start off one plane (four coplanar points span a plane, not a sphere).
fn start(n: usize) -> Vec<f64> {
    (0..n)
        .flat_map(|k| {
            let mut q = PANDA_READY;
            if n == 4 {
                q[3] += if k % 2 == 0 { 0.3 } else { -0.3 };
            }
            q
        })
        .collect()
}

/// A base as the JSON writes it.
#[derive(Clone, Debug, Serialize)]
pub struct BaseRecord {
    translation: [f64; 3],
    quaternion: [f64; 4],
}

/// The workcell of an experiment.
#[derive(Clone, Debug, Serialize)]
pub struct Workcell {
    robot: &'static str,
    ee_frame: &'static str,
    bases: Vec<BaseRecord>,
}

pub(crate) fn workcell(bases: &[Pose]) -> Workcell {
    let bases = bases
        .iter()
        .map(|p| {
            let q = p.rotation.quaternion();
            BaseRecord { translation: p.translation.into(), quaternion: [q.w, q.i, q.j, q.k] }
        })
        .collect();
    Workcell { robot: "panda", ee_frame: DEFAULT_EE_FRAME, bases }
}

/// One solve of a multi-arm experiment.
#[derive(Clone, Debug, Serialize)]
pub struct MultiSolve {
    algebra: String,
    /// The residual the solver drove to zero.
    residual: String,
    status: String,
    iterations: usize,
    residual_norm: f64,
    q_initial: Vec<f64>,
    q_final: Vec<f64>,
    /// Every arm's joint positions at the start and after each iteration (the 3-D page).
    #[serde(skip)]
    frames: Vec<Vec<Vec<Vector3<f64>>>>,
    /// The configurations `frames` are drawn from (the page's frame `k` is `iterates[k]`).
    iterates: Vec<Vec<f64>>,
}

/// `x / |x|`, its Jacobian `(I - x̂ x̂ᵀ) J / |x|`, against `± y / |y|` (the sign of the nearer).
fn normalized_difference(x: &[f64], jx: &DMatrix<f64>, y: &[f64], r: &mut DVector<f64>, j: &mut DMatrix<f64>) {
    let (x, y) = (DVector::from_column_slice(x), DVector::from_column_slice(y));
    let (nx, ny) = (x.norm(), y.norm());
    let (xh, yh) = (&x / nx, &y / ny);
    let sign = if xh.dot(&yh) >= 0.0 { 1.0 } else { -1.0 };
    r.copy_from(&(&xh - yh * sign));
    let projector = DMatrix::identity(x.len(), x.len()) - &xh * xh.transpose();
    j.copy_from(&(projector * jx / nx));
}

/// Reaches the primitive `target` (coefficients of grade N) with N arms.
fn reach_primitive<B: ConformalBackend>(
    n: usize,
    target: &[f64],
) -> Result<(MultiSolve, CooperativeState<Cga, B>), ExperimentError> {
    let space = space::<Cga, B>(n)?;
    let dofs: Vec<usize> = space.chains().iter().map(|c| c.dof()).collect();
    let (mut s, mut x) = (space.state(), CooperativePrimitiveState::<Cga>::new(&dofs)?);
    let q0 = start(n);
    let rows = x.value.len();
    let mut problem = FnLeastSquares {
        dimensions: (space.dof(), rows),
        evaluate: |q: &[f64], r: &mut DVector<f64>, j: &mut DMatrix<f64>| {
            space.evaluate(q, &mut s).map_err(ProblemError::from_source)?;
            x.evaluate(&s).map_err(ProblemError::from_source)?;
            x.check().map_err(ProblemError::from_source)?;
            normalized_difference(&x.value, &x.jacobian, target, r, j);
            Ok(())
        },
    };
    solve_pulled(&space, &mut problem, q0, ("cga", "X_c/|X_c| - ±Y/|Y|"))
}

/// Reaches a target similarity (`log(V_t⁻¹ V)` in `task`'s coordinates) with N arms.
fn reach_similarity<B: ConformalBackend>(
    n: usize,
    task: ReachSimilarity<Cga>,
) -> Result<(MultiSolve, CooperativeState<Cga, B>), ExperimentError> {
    let space = space::<Cga, B>(n)?;
    let dofs: Vec<usize> = space.chains().iter().map(|c| c.dof()).collect();
    let mut s = space.state();
    let mut v = CooperativeSimilarityState::<Cga>::new(&dofs, LogConvention::Decoupled)?;
    let mut problem = FnLeastSquares {
        dimensions: (space.dof(), task.rows()),
        evaluate: |q: &[f64], r: &mut DVector<f64>, j: &mut DMatrix<f64>| {
            space.evaluate(q, &mut s).map_err(ProblemError::from_source)?;
            v.evaluate(&s).map_err(ProblemError::from_source)?;
            task.evaluate(&v, r.as_mut_slice(), j).map_err(ProblemError::from_source)
        },
    };
    let name = match task.coordinates {
        Coordinates::Similarity => "log(V_t^-1 V)",
        Coordinates::Circle => "log(V_t^-1 V) without the rotation about the normal",
        Coordinates::Sphere => "log(V_t^-1 V), translation and scale",
    };
    solve_pulled(&space, &mut problem, start(n), ("cga", name))
}

/// Solves `problem` from `q0` with [`pulled`]'s options, and the state at the solution.
fn solve_pulled<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    space: &CooperativeTaskSpace<A, B>,
    problem: &mut impl cdts_solvers::LeastSquares,
    q0: Vec<f64>,
    (algebra, residual): (&str, &str),
) -> Result<(MultiSolve, CooperativeState<A, B>), ExperimentError> {
    let report = least_squares::solve(problem, &q0, &Options { record_iterates: true, ..pulled(space, &q0) });
    let mut state = space.state();
    let mut frames = Vec::with_capacity(report.iterates.len());
    let bases: Vec<Pose> = space.chains().iter().map(|c| *c.base_pose()).collect();
    for q in &report.iterates {
        space.evaluate(q, &mut state)?;
        frames.push(arms(&state, &bases));
    }
    space.evaluate(&report.x, &mut state)?;
    let solve = MultiSolve {
        algebra: algebra.into(),
        residual: residual.into(),
        status: report.status.to_string(),
        iterations: report.iterations,
        residual_norm: report.residual_norm,
        q_initial: q0,
        q_final: report.x,
        frames,
        iterates: report.iterates,
    };
    Ok((solve, state))
}

/// Damped Gauss-Newton inside the joint limits, the null space pulled toward `q0`.
fn pulled<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(space: &CooperativeTaskSpace<A, B>, q0: &[f64]) -> Options {
    let (lower, upper) = space.chains().iter().fold((Vec::new(), Vec::new()), |(mut l, mut u), c| {
        l.extend(c.model().lower_limits());
        u.extend(c.model().upper_limits());
        (l, u)
    });
    Options {
        method: Method::GaussNewton { relative_damping: 1e-6 },
        max_iterations: 300,
        // The residual is a difference of unit vectors: 1e-10 is sub-micrometre on the arms.
        residual_tolerance: 1e-10,
        lower: Some(lower),
        upper: Some(upper),
        pull: Some(NullSpacePull { reference: q0.to_vec(), gain: 0.5, tolerance: 1e-9 }),
        ..Options::default()
    }
}

/// End-effector positions from the chains' homogeneous matrices (the checks' independent path).
fn positions<B: ConformalBackend>(s: &CooperativeState<Cga, B>) -> Vec<Vector3<f64>> {
    s.chains.iter().map(|c| c.ee.to_homogeneous().fixed_view::<3, 1>(0, 3).into_owned()).collect()
}

/// The circle through three points: centre, unit normal, radius (plain linear algebra).
pub fn circle_through(p: &[Vector3<f64>]) -> (Vector3<f64>, Vector3<f64>, f64) {
    let (a, b) = (p[1] - p[0], p[2] - p[0]);
    let normal = a.cross(&b);
    let center = p[0]
        + (normal.cross(&a) * b.norm_squared() + b.cross(&normal) * a.norm_squared()) / (2.0 * normal.norm_squared());
    (center, normal.normalize(), (p[0] - center).norm())
}

/// The sphere through four points: centre and radius (a 3 x 3 linear solve).
pub fn sphere_through(p: &[Vector3<f64>]) -> Option<(Vector3<f64>, f64)> {
    let m = nalgebra::Matrix3::from_rows(&[
        (p[1] - p[0]).transpose(),
        (p[2] - p[0]).transpose(),
        (p[3] - p[0]).transpose(),
    ]);
    let rhs = Vector3::new(
        0.5 * (p[1].norm_squared() - p[0].norm_squared()),
        0.5 * (p[2].norm_squared() - p[0].norm_squared()),
        0.5 * (p[3].norm_squared() - p[0].norm_squared()),
    );
    let center = m.lu().solve(&rhs)?;
    Some((center, (p[0] - center).norm()))
}

/// The shape through the end effectors of a frame: the circle through three, the sphere through
/// four (none where they are degenerate), the mean point of others.
fn primitive_through(arms: &[Vec<Vector3<f64>>]) -> Vec<ViewShape> {
    let p: Vec<Vector3<f64>> = arms.iter().filter_map(|a| a.last().copied()).collect();
    let color = "#17becf";
    match p.len() {
        3 => {
            let (c, n, r) = circle_through(&p);
            if c.iter().chain(n.iter()).all(|x| x.is_finite()) && r < 10.0 {
                vec![ViewShape::circle(view::point(&c), view::point(&n), r, color)
                    .labelled("cooperative circle X1 ∧ X2 ∧ X3")]
            } else {
                Vec::new()
            }
        }
        4 => sphere_through(&p)
            .filter(|(_, r)| *r < 10.0)
            .map(|(c, r)| vec![ViewShape::sphere(view::point(&c), r, color).labelled("cooperative sphere X1 ∧ … ∧ X4")])
            .unwrap_or_default(),
        _ => {
            let mean = p.iter().sum::<Vector3<f64>>() / p.len().max(1) as f64;
            vec![ViewShape::point(view::point(&mean), color).labelled("mean of the hands")]
        }
    }
}

/// The arms as chains of joint positions (base, joints, end effector), for the figure and the
/// page: each chain starts at its base, wherever it is mounted (floor, ring, ceiling).
fn arms<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    s: &CooperativeState<A, B>,
    bases: &[Pose],
) -> Vec<Vec<Vector3<f64>>> {
    s.chains
        .iter()
        .zip(bases)
        .map(|(c, base)| {
            let mut points = vec![base.translation];
            points.extend((0..c.dof()).map(|i| c.frame_rotation_translation(i).1));
            points.push(c.ee.translation());
            points
        })
        .collect()
}

fn figure<B: ConformalBackend>(
    title: &str,
    bases: &[Pose],
    (initial, last): (&CooperativeState<Cga>, &CooperativeState<Cga, B>),
    draw: impl Fn(&mut Scene),
) -> Figure {
    let mut scene = Scene::new("the arms at the start (grey) and at the solution (blue)");
    for a in arms(initial, bases) {
        scene.arm(a, "#b0b0b0", false);
    }
    for a in arms(last, bases) {
        scene.arm(a, "#3a6fd8", false);
    }
    draw(&mut scene);
    scene.label("#b0b0b0", "initial configuration");
    scene.label("#3a6fd8", "solution");
    scene.label("#d62728", "target");
    render(title, &[scene])
}

fn initial_state(n: usize) -> Result<CooperativeState<Cga>, ExperimentError> {
    let space = space::<Cga, Native>(n)?;
    let mut s = space.state();
    space.evaluate(&start(n), &mut s)?;
    Ok(s)
}

/// The checks of one circle solve, recomputed from the end effectors' homogeneous matrices.
fn circle_checks<B: ConformalBackend>(
    label: &str,
    solve: &MultiSolve,
    last: &CooperativeState<Cga, B>,
    (center, normal, radius): (&Vector3<f64>, &Vector3<f64>, f64),
) -> Vec<Check> {
    let p = positions(last);
    let (c, n, r) = circle_through(&p);
    let mut checks = vec![
        Check::at_most(
            format!("{label}: circle through the end effectors: centre error (m)"),
            (c - center).norm(),
            1e-6,
        ),
        Check::at_most(format!("{label}: its radius error (m)"), (r - radius).abs(), 1e-6),
        Check::at_most(format!("{label}: its normal error (rad)"), n.cross(normal).norm().asin(), 1e-6),
        Check::at_least(format!("{label}: solve status is success (1 = yes)"), success(solve), 1.0),
    ];
    for (i, x) in p.iter().enumerate() {
        let d = x - center;
        let off = (d.dot(normal)).hypot((d - normal * d.dot(normal)).norm() - radius);
        checks.push(Check::at_most(format!("{label}: arm {} end effector to the circle (m)", i + 1), off, 1e-6));
    }
    checks
}

/// `three-arm-circle`: by the normalized primitive and by the similarity.
pub fn three_arm_circle<B: ConformalBackend>() -> Result<Experiment, ExperimentError> {
    let (center, normal, radius) = (Vector3::new(0.0, 0.0, 0.45), Vector3::z(), 0.3);
    let target = cdts_cga::Circle::from_center_radius_normal(&center, radius, &normal)?;
    let (by_primitive, first) = reach_primitive::<B>(3, cdts_algebra::ConformalPrimitive::coefficients(&target))?;
    let similarity = circle_similarity::<Cga>(&center, &normal, radius)?;
    let task = ReachSimilarity { target: similarity, coordinates: Coordinates::Circle };
    let (by_similarity, last) = reach_similarity::<B>(3, task)?;
    let target_of = (&center, &normal, radius);
    let mut checks = circle_checks("primitive", &by_primitive, &first, target_of);
    checks.extend(circle_checks("similarity", &by_similarity, &last, target_of));
    let figure = figure(
        "three-arm-circle: three Pandas onto a circle (X1 ∧ X2 ∧ X3)",
        &ring_bases(3),
        (&initial_state(3)?, &last),
        |s| s.circle(&center, &normal, radius, "#d62728"),
    );
    let target_json = serde_json::json!({"kind": "circle", "center": center.as_slice(), "normal": normal.as_slice(), "radius": radius});
    Ok(multi_experiment::<B>("three-arm-circle", "Three Pandas 120° apart reach a target circle through their cooperative circle X1 ∧ X2 ∧ X3 (Löw, Bilaloglu, Calinon 2025), once by the normalized primitive, once by the cooperative similarity V = T R D (log(V_t⁻¹ V), the rotation about the normal left free), Gauss-Newton with the null space pulled to the start, CGA", 3, target_json, vec![by_primitive, by_similarity], checks, figure))
}

/// The checks of one sphere solve.
fn sphere_checks<B: ConformalBackend>(
    label: &str,
    solve: &MultiSolve,
    last: &CooperativeState<Cga, B>,
    center: &Vector3<f64>,
    radius: f64,
) -> Result<Vec<Check>, ExperimentError> {
    let p = positions(last);
    let (c, r) = sphere_through(&p).ok_or("the four end effectors are coplanar")?;
    let mut checks = vec![
        Check::at_most(
            format!("{label}: sphere through the end effectors: centre error (m)"),
            (c - center).norm(),
            1e-6,
        ),
        Check::at_most(format!("{label}: its radius error (m)"), (r - radius).abs(), 1e-6),
        Check::at_least(format!("{label}: solve status is success (1 = yes)"), success(solve), 1.0),
    ];
    for (i, x) in p.iter().enumerate() {
        checks.push(Check::at_most(
            format!("{label}: arm {} end effector to the sphere (m)", i + 1),
            ((x - center).norm() - radius).abs(),
            1e-6,
        ));
    }
    Ok(checks)
}

/// `four-arm-sphere`: by the normalized primitive and by the similarity.
pub fn four_arm_sphere<B: ConformalBackend>() -> Result<Experiment, ExperimentError> {
    let (center, radius) = (Vector3::new(0.0, 0.0, 0.4), 0.35);
    let target = cdts_cga::Sphere::from_center_radius(&center, radius)?;
    let (by_primitive, first) = reach_primitive::<B>(4, cdts_algebra::ConformalPrimitive::coefficients(&target))?;
    let similarity = sphere_similarity::<Cga>(&center, radius)?;
    let task = ReachSimilarity { target: similarity, coordinates: Coordinates::Sphere };
    let (by_similarity, last) = reach_similarity::<B>(4, task)?;
    let mut checks = sphere_checks("primitive", &by_primitive, &first, &center, radius)?;
    checks.extend(sphere_checks("similarity", &by_similarity, &last, &center, radius)?);
    let figure = figure(
        "four-arm-sphere: four Pandas onto a sphere (X1 ∧ … ∧ X4)",
        &ring_bases(4),
        (&initial_state(4)?, &last),
        |s| {
            s.circle(&center, &Vector3::z(), radius, "#d62728");
            s.circle(&center, &Vector3::x(), radius, "#d62728");
        },
    );
    let target_json = serde_json::json!({"kind": "sphere", "center": center.as_slice(), "radius": radius});
    Ok(multi_experiment::<B>("four-arm-sphere", "Four Pandas 90° apart reach a target sphere through their cooperative sphere X1 ∧ X2 ∧ X3 ∧ X4, once by the normalized primitive, once by the cooperative similarity (log(V_t⁻¹ V), translation and scale), Gauss-Newton with the null space pulled to the start, CGA", 4, target_json, vec![by_primitive, by_similarity], checks, figure))
}

fn success(s: &MultiSolve) -> f64 {
    if s.status == "converged" {
        1.0
    } else {
        0.0
    }
}

#[allow(clippy::too_many_arguments)]
fn multi_experiment<B: ConformalBackend>(
    name: &str,
    description: &str,
    n: usize,
    target: serde_json::Value,
    solves: Vec<MultiSolve>,
    checks: Vec<Check>,
    figure: Figure,
) -> Experiment {
    let bases = if name == "three-arm-mean" { ceiling_bases(n) } else { ring_bases(n) };
    let scenes = solves
        .iter()
        .map(|s| {
            let q = |k: usize| s.iterates.get(k).map_or(&[][..], Vec::as_slice);
            let frames = s
                .frames
                .iter()
                .enumerate()
                .map(|(k, arms)| view::frame(k as f64, arms, q(k), primitive_through(arms)))
                .collect();
            ViewScene {
                name: format!("{} ({})", s.residual, s.algebra),
                axis: "iteration".into(),
                frames,
                shapes: figure.targets.clone(),
                markers: Vec::new(),
                arms: view::pandas_at(&bases),
            }
            .thinned(view::MAX_FRAMES)
        })
        .collect();
    let view = view::panda_view(format!("{name}: {description}"), scenes).ok();
    let mut extra = serde_json::Map::new();
    extra.insert("workcell".into(), serde_json::to_value(workcell(&bases)).unwrap_or_default());
    extra.insert("target".into(), target);
    extra.insert("multi_solves".into(), serde_json::to_value(&solves).unwrap_or_default());
    Experiment {
        name: name.into(),
        description: description.into(),
        backend: B::NAME.name().into(),
        solves: Vec::new(),
        series: Vec::new(),
        checks,
        figure,
        view,
        extra,
        timing: crate::Timing::default(),
    }
}

/// `log(M̃_t M̄)` of the mean motor and its Jacobian `J_log · L(M̃_t) · ∂M̄/∂q`, by the backend.
fn reach_mean<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    target: &UnitQuaternion<f64>,
    translation: &Vector3<f64>,
) -> Result<(MultiSolve, CooperativeState<A, B>), ExperimentError> {
    let space = space_at::<A, B>(&ceiling_bases(3))?;
    let target_reverse = A::from_rotation_translation(target, translation).reverse();
    let left = target_reverse.left_matrix();
    let mut s = space.state();
    let q0 = mean_start();
    let mut problem = FnLeastSquares {
        dimensions: (space.dof(), 6),
        evaluate: |q: &[f64], r: &mut DVector<f64>, j: &mut DMatrix<f64>| {
            space.evaluate(q, &mut s).map_err(ProblemError::from_source)?;
            let error = target_reverse.compose(&s.mean);
            let sign = error.hemisphere();
            let error = error.with_positive_scalar();
            cdts_algebra::canonical::check_loggable(&error.to_canonical(), "log").map_err(ProblemError::from_source)?;
            let (log, jacobian) = B::log_with_jacobian_unchecked(&error, LogConvention::Decoupled);
            // The canonical generator (DQ Robotics' log), whatever the algebra's own scale.
            let to_canonical = A::GENERATOR_CHART.matrix::<f64>();
            r.copy_from(&(to_canonical * log));
            j.copy_from(&(to_canonical * jacobian * left * sign * &s.mean_jacobian));
            Ok(())
        },
    };
    solve_pulled(&space, &mut problem, q0, (A::NAME, "log(M_t~ M_mean)"))
}

/// The mean pose of the end effectors computed apart from the algebras: the rotation
/// `exp(mean of the axis-angles)` (each quaternion in the identity's hemisphere) and the mean
/// translation — the decoupled mean of logarithms, by nalgebra.
fn independent_mean<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    s: &CooperativeState<A, B>,
) -> (UnitQuaternion<f64>, Vector3<f64>) {
    let n = s.chains.len() as f64;
    let (mut axis_angle, mut translation) = (Vector3::zeros(), Vector3::zeros());
    for c in &s.chains {
        let t = c.ee.to_homogeneous();
        let r = nalgebra::Rotation3::from_matrix_unchecked(t.fixed_view::<3, 3>(0, 0).into_owned());
        axis_angle += UnitQuaternion::from_rotation_matrix(&r).scaled_axis();
        translation += t.fixed_view::<3, 1>(0, 3).into_owned();
    }
    (UnitQuaternion::from_scaled_axis(axis_angle / n), translation / n)
}

/// The start of `three-arm-mean`: [`start`] with the first arm's first joint turned -0.3 rad. At
/// the ready pose that arm's rotation is exactly a half turn, where `M` and `-M` are equally far
/// from the identity: the hemisphere of its motor is decided by rounding (a zero scalar part in
/// one backend, 6e-17 in the other) and the mean of logarithms jumps there. Turned the other
/// way (+0.3 rad) the solve's path crosses that half turn and stalls in both backends.
fn mean_start() -> Vec<f64> {
    let mut q = start(3);
    q[0] -= 0.3;
    q
}

/// `three-arm-mean`.
pub fn three_arm_mean<B: ConformalBackend>() -> Result<Experiment, ExperimentError> {
    // The target: the start's mean pose raised 0.1 m and turned 0.2 rad about the vertical.
    let initial = {
        let space = space_at::<Cga, Native>(&ceiling_bases(3))?;
        let mut s = space.state();
        space.evaluate(&mean_start(), &mut s)?;
        s
    };
    let (r0, t0) = independent_mean(&initial);
    let rotation = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.2) * r0;
    let translation = t0 + Vector3::new(0.0, 0.0, 0.1);
    let (dq, dq_state) = reach_mean::<cdts_dq::DualQuaternion<f64>, B>(&rotation, &translation)?;
    let (cga, cga_state) = reach_mean::<Cga, B>(&rotation, &translation)?;
    let (pga, _) = reach_mean::<cdts_pga::Motor<f64>, B>(&rotation, &translation)?;
    let mut checks = Vec::new();
    for (solve, (r, t)) in [(&dq, independent_mean(&dq_state)), (&cga, independent_mean(&cga_state))] {
        let a = solve.algebra.to_uppercase();
        checks.push(Check::at_most(format!("{a}: mean position error (m)"), (t - translation).norm(), 1e-6));
        checks.push(Check::at_most(format!("{a}: mean rotation error (rad)"), r.angle_to(&rotation), 1e-6));
        checks.push(Check::at_least(format!("{a}: solve status is success (1 = yes)"), success(solve), 1.0));
    }
    checks.push(Check::at_least("PGA: solve status is success (1 = yes)", success(&pga), 1.0));
    let difference = |a: &MultiSolve, b: &MultiSolve| {
        a.q_final.iter().zip(&b.q_final).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()))
    };
    checks.push(Check::at_most("DQ and CGA solutions agree (rad)", difference(&dq, &cga), 1e-9));
    checks.push(Check::at_most("DQ and PGA solutions agree (rad)", difference(&dq, &pga), 1e-9));
    let last = {
        let space = space_at::<Cga, Native>(&ceiling_bases(3))?;
        let mut s = space.state();
        space.evaluate(&cga.q_final, &mut s)?;
        s
    };
    let figure = figure(
        "three-arm-mean: the mean motor of three Pandas reaches a pose",
        &ceiling_bases(3),
        (&initial, &last),
        |s| {
            let axis = rotation * Vector3::z();
            s.shapes.push(Shape::Segment { from: translation, to: translation + axis * 0.15, color: "#d62728".into() });
            s.shapes.push(Shape::Point { at: translation, color: "#d62728".into() });
        },
    );
    let q = rotation.quaternion();
    let target_json =
        serde_json::json!({"kind": "pose", "translation": translation.as_slice(), "quaternion": [q.w, q.i, q.j, q.k]});
    Ok(multi_experiment::<B>("three-arm-mean", "The mean motor exp(⅓ Σ log M_i) of three Pandas reaches a pose, Gauss-Newton with the null space pulled to the start, in DQ, CGA and PGA", 3, target_json, vec![dq, cga, pga], checks, figure))
}
