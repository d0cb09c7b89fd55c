//! The five inverse-kinematics experiments.

use super::figure::{render, Scene, Shape};
use super::{
    bounded, draw_solve, max_difference, solve_constrained_ls, solve_least_squares, Check, ConstrainedSolver,
    Experiment, Solve,
};
use crate::error::ExperimentError;
use cdts_algebra::Backend;
use cdts_algebra::MotorChart;
use cdts_algebra::{LogConvention, MotorAlgebra, RigidMotion};
use cdts_cga::{Circle, Motor, Plane};
use cdts_conformal::tasks::{self as conformal, axis_line};
use cdts_conformal::ConformalBackend;
use cdts_conformal::ConformalDualArm;
use cdts_core::space::CdtsBackend;
use cdts_core::space::DualArm;
use cdts_core::tasks::generic::{self, line_element};
use cdts_core::tasks::{Evaluator, F64Evaluator, MotorSource, TaskStack};
use cdts_core::workcell::{ready_configuration, two_pandas, DEFAULT_EE_FRAME};
use cdts_dq::DualQuaternion;
use cdts_solvers::{ConstrainedOptions, Method, NullSpacePull, Options, SqpOptions};
use nalgebra::Vector3;

type Cga = Motor<f64>;
type Dq = DualQuaternion<f64>;
type Pga = cdts_pga::Motor<f64>;

/// The experiments, in order.
pub const NAMES: [&str; 10] = [
    "reach-point",
    "reach-circle",
    "align-axes",
    "absolute-axis",
    "reach-plane",
    "balance-plate",
    "three-arm-circle",
    "four-arm-sphere",
    "three-arm-mean",
    "cross-arms",
];

/// Runs one experiment by name (balance-plate on the rigid-body plant).
pub fn run_experiment(name: &str) -> Result<Experiment, ExperimentError> {
    run_experiment_on(name, super::balance::PlantKind::RigidBody, Backend::default())
}

/// Runs one experiment by name, the control experiment on `plant`, the kinematics, CDTS and
/// tasks by `backend`.
pub fn run_experiment_on(
    name: &str,
    plant: super::balance::PlantKind,
    backend: Backend,
) -> Result<Experiment, ExperimentError> {
    cdts_api::with_backend!(backend, B => run_experiment_by::<B>(name, plant))
}

/// [`run_experiment_on`] by the backend type `B`.
pub fn run_experiment_by<B: ConformalBackend>(
    name: &str,
    plant: super::balance::PlantKind,
) -> Result<Experiment, ExperimentError> {
    let mut e = run_named::<B>(name, plant)?;
    if e.view.is_none() {
        e.view = super::view::of_experiment(&e);
    }
    Ok(e)
}

fn run_named<B: ConformalBackend>(name: &str, plant: super::balance::PlantKind) -> Result<Experiment, ExperimentError> {
    match name {
        "reach-point" => reach_point::<B>(),
        "reach-circle" => reach_circle::<B>(),
        "align-axes" => align_axes::<B>(),
        "absolute-axis" => absolute_axis::<B>(),
        "reach-plane" => reach_plane::<B>(),
        "balance-plate" => super::balance::balance_plate::<B>(plant),
        "three-arm-circle" => super::multi::three_arm_circle::<B>(),
        "four-arm-sphere" => super::multi::four_arm_sphere::<B>(),
        "three-arm-mean" => super::multi::three_arm_mean::<B>(),
        "cross-arms" => super::cross_arms::cross_arms::<B>(),
        other => Err(ExperimentError::Unknown { name: other.to_string() }),
    }
}

pub(crate) fn arms<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>() -> Result<DualArm<A, B>, ExperimentError> {
    Ok(two_pandas::<A>(DEFAULT_EE_FRAME, LogConvention::Decoupled)?.with_backend::<B>())
}

/// Gauss-Newton with a small relative damping: the arms are redundant, so the Jacobians are rank
/// deficient, and a vanishing damping would amplify rounding along the solution manifold (the
/// DQ and CGA solves, whose normal equations agree to 1e-15, would then drift apart by 1e-5).
pub(crate) fn gauss_newton() -> Options {
    Options {
        max_iterations: 200,
        residual_tolerance: 1e-12,
        method: Method::GaussNewton { relative_damping: 1e-6 },
        ..Options::default()
    }
}

/// Gauss-Newton SQP with the joint limits as bounds (damped like [`gauss_newton`], for the same
/// reason).
pub(crate) fn constrained<E: F64Evaluator>(evaluator: &E) -> ConstrainedSolver {
    ConstrainedSolver::Sqp(SqpOptions {
        max_iterations: 200,
        relative_damping: 1e-6,
        relative_regularisation: 1e-8,
        lower: Some(evaluator.lower_limits()),
        upper: Some(evaluator.upper_limits()),
        ..SqpOptions::default()
    })
}

/// The augmented Lagrangian, for `reach-circle`: there the objective (keep the relative motor)
/// fights the rank-deficient circle constraint, and SQP's merit line search stalls (measured: it
/// ends 0.1 m off the circle after 200 iterations) where the penalty method converges.
pub(crate) fn augmented_lagrangian<E: F64Evaluator>(evaluator: &E) -> ConstrainedSolver {
    // The objective keeps a non-zero residual: stationarity, not a zero residual, ends each inner
    // solve. Levenberg-Marquardt inside: its adaptive damping copes with the penalty's growing
    // scale (Gauss-Newton with a damping relative to it took 1100 iterations, measured).
    let inner = bounded(
        evaluator,
        Options {
            max_iterations: 100,
            gradient_tolerance: 1e-8,
            method: Method::LevenbergMarquardt { initial_damping: 1e-4 },
            ..gauss_newton()
        },
    );
    ConstrainedSolver::AugmentedLagrangian(ConstrainedOptions { inner, ..ConstrainedOptions::default() })
}

fn require(solve: &Solve) -> Result<(), ExperimentError> {
    if solve.q_final.iter().all(|q| q.is_finite()) {
        Ok(())
    } else {
        Err(ExperimentError::Failed(format!("{} ({}): non-finite solution", solve.variant, solve.algebra)))
    }
}

fn position(solve: &Solve, arm: usize) -> Vector3<f64> {
    solve.ee_final[arm].position()
}

fn joint_motion(solve: &Solve, arm: usize) -> f64 {
    let r = arm * 7..arm * 7 + 7;
    max_difference(&solve.q_final[r.clone()], &solve.q_initial[r])
}

/// The checks of one reach-point target: the paper's variant moves only the nearer arm, plain
/// minimum-norm Gauss-Newton moves both.
fn reach_point_checks(where_: &str, target: &Vector3<f64>, plain: &Solve, pulled: &Solve) -> Vec<Check> {
    let mut checks = Vec::new();
    // The closer arm at the start is the one that must reach.
    let d0 = [0, 1].map(|a| (pulled.ee_initial[a].position() - *target).norm());
    let (mover, other) = if d0[0] <= d0[1] { (0, 1) } else { (1, 0) };
    let arm_name = ["left (1)", "right (2)"];
    checks.push(Check::at_most(
        format!("paper variant, target {where_}: {} arm's end effector to the target (m)", arm_name[mover]),
        (position(pulled, mover) - *target).norm(),
        1e-6,
    ));
    checks.push(Check::at_most(
        format!("paper variant, target {where_}: {} arm's joint motion (rad)", arm_name[other]),
        joint_motion(pulled, other),
        1e-6,
    ));
    checks.push(Check::at_most(
        format!("min-norm GN, target {where_}: distance of the nearer end effector to the target (m)"),
        (position(plain, 0) - *target).norm().min((position(plain, 1) - *target).norm()),
        1e-6,
    ));
    checks.push(Check::at_least(
        format!("min-norm GN, target {where_}: the far arm moves too (rad)"),
        joint_motion(plain, other),
        1e-3,
    ));
    checks
}

/// Paper Section IV-A: one point, two arms, `min |P_target ∧ P_cdts|²` (eq. 22).
fn reach_point<B: ConformalBackend>() -> Result<Experiment, ExperimentError> {
    let evaluator = ConformalDualArm(arms::<Cga, B>()?);
    let q0 = ready_configuration();
    let targets = [
        ("near the left arm", Vector3::new(0.45, 0.32, 0.32)),
        ("near the right arm", Vector3::new(0.42, -0.28, 0.36)),
    ];
    let mut solves = Vec::new();
    let mut checks = Vec::new();
    let mut scenes = Vec::new();
    for (where_, target) in targets {
        let stack = TaskStack::new().with(conformal::CooperativePointReach::new(&target), 1.0);
        let plain = solve_least_squares(
            &format!("min-norm GN, target {where_}"),
            &evaluator,
            &stack,
            &q0,
            &bounded(&evaluator, gauss_newton()),
        )?;
        // The pull needs the exact minimum-norm step (no damping bias) to settle at q0.
        let pulled_options = Options {
            pull: Some(NullSpacePull { reference: q0.to_vec(), gain: 1.0, tolerance: 1e-9 }),
            method: Method::GaussNewton { relative_damping: 1e-12 },
            step_tolerance: 1e-11,
            ..gauss_newton()
        };
        let pulled = solve_least_squares(
            &format!("GN + null-space pull to q0 (paper), target {where_}"),
            &evaluator,
            &stack,
            &q0,
            &bounded(&evaluator, pulled_options),
        )?;
        require(&plain)?;
        require(&pulled)?;
        checks.extend(reach_point_checks(where_, &target, &plain, &pulled));
        let mut scene = Scene::new(format!("target {where_}"));
        draw_solve(&mut scene, &pulled, "#3a6fd8", false, true);
        draw_solve(&mut scene, &plain, "#e08a1e", true, false);
        scene.shapes.push(Shape::Point { at: target, color: "#d62728".into() });
        scene.label("#b0b0b0", "initial configuration (both arms)");
        scene.label("#3a6fd8", "GN + null-space pull to q0 (the paper's result)");
        scene.label("#e08a1e", "plain minimum-norm GN: the far arm moves too");
        scene.label("#d62728", "target point");
        scenes.push(scene);
        solves.push(plain);
        solves.push(pulled);
    }
    Ok(Experiment {
        extra: Default::default(),
        backend: B::NAME.name().into(),
        name: "reach-point".into(),
        description: "Paper IV-A: min |P_target ∧ P_cdts|² (eq. 22), CGA only; plain minimum-norm Gauss-Newton vs \
                      Gauss-Newton with a null-space pull toward the initial configuration"
            .into(),
        figure: render("reach-point: cooperatively reaching a point (eq. 22)", &scenes),
        view: None,
        timing: crate::Timing::default(),
        solves,
        series: Vec::new(),
        checks,
    })
}

/// The circle of `reach-circle`: vertical, facing the robots.
fn target_circle() -> (Vector3<f64>, Vector3<f64>, f64) {
    (Vector3::new(0.45, 0.0, 0.42), Vector3::x(), 0.3)
}

/// Distance of a point to a circle (centre, unit normal, radius).
pub(crate) fn circle_distance(p: &Vector3<f64>, center: &Vector3<f64>, normal: &Vector3<f64>, radius: f64) -> f64 {
    let d = p - center;
    let along = d.dot(normal);
    let in_plane = (d - normal * along).norm();
    (along * along + (in_plane - radius).powi(2)).sqrt()
}

/// Paper Section IV-B: `min |log(M̃r(q0) Mr(q))|²` s.t. `C × P_cdts = 0` (eq. 23).
fn reach_circle<B: ConformalBackend>() -> Result<Experiment, ExperimentError> {
    let evaluator = ConformalDualArm(arms::<Cga, B>()?);
    let q0 = ready_configuration();
    let (center, normal, radius) = target_circle();
    let circle = Circle::from_center_radius_normal(&center, radius, &normal)?;
    let mut s = evaluator.new_state();
    evaluator.evaluate(&q0, &mut s)?;
    let relative0 = s.cdts.relative;
    let objective = TaskStack::new()
        .with(generic::MotorTarget::new(MotorSource::Relative, &relative0, LogConvention::Decoupled), 1.0);
    let constraint = TaskStack::new().with(conformal::Containment { target: circle }, 1.0);
    let solve = solve_constrained_ls(
        "min ‖log(M̃r0 Mr)‖² s.t. C × P = 0",
        &evaluator,
        &objective,
        &constraint,
        &q0,
        &augmented_lagrangian(&evaluator),
    )?;
    require(&solve)?;
    let checks = vec![
        Check::at_most(
            "left end effector to the circle (m)",
            circle_distance(&position(&solve, 0), &center, &normal, radius),
            1e-6,
        ),
        Check::at_most(
            "right end effector to the circle (m)",
            circle_distance(&position(&solve, 1), &center, &normal, radius),
            1e-6,
        ),
        Check::at_least("end effectors apart (m)", (position(&solve, 0) - position(&solve, 1)).norm(), 0.1),
    ];
    let mut scene = Scene::new("both end effectors on the circle, relative motor kept close to its start");
    draw_solve(&mut scene, &solve, "#3a6fd8", false, true);
    scene.circle(&center, &normal, radius, "#d62728");
    scene.label("#b0b0b0", "initial configuration");
    scene.label("#3a6fd8", "solution");
    scene.label("#d62728", "target circle");
    Ok(Experiment {
        extra: Default::default(),
        backend: B::NAME.name().into(),
        name: "reach-circle".into(),
        description:
            "Paper IV-B: min |log(M̃r(q0) Mr(q))|² s.t. C × P_cdts = 0 (eq. 23), augmented Lagrangian, CGA only".into(),
        figure: render("reach-circle: cooperatively reaching a circle (eq. 23)", &[scene]),
        view: None,
        timing: crate::Timing::default(),
        series: Vec::new(),
        solves: vec![solve],
        checks,
    })
}

/// The x-axes of both end effectors: `(point of arm 1's line, its direction, arm 2's ...)`.
fn x_axes(solve: &Solve) -> [(Vector3<f64>, Vector3<f64>); 2] {
    [0, 1].map(|a| {
        let r = &solve.ee_final[a].rotation;
        (solve.ee_final[a].position(), Vector3::new(r[0][0], r[1][0], r[2][0]))
    })
}

/// `"{prefix}DQ and X solutions agree"` for each other algebra's solve, to 1e-9 rad.
fn agreement_checks(prefix: &str, reference: &Solve, others: &[&Solve]) -> Vec<Check> {
    others
        .iter()
        .map(|s| {
            let name = format!("{prefix}DQ and {} solutions agree (rad)", s.algebra.to_uppercase());
            Check::at_most(name, max_difference(&reference.q_final, &s.q_final), 1e-9)
        })
        .collect()
}

/// eq. 24 with lines as motor-shaped elements of `A` (DQ's Plücker lines, PGA's bivectors).
fn motor_lines<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    variant: &str,
    q0: &[f64],
    options: &Options,
) -> Result<Solve, ExperimentError> {
    let x = line_element::<A>(&Vector3::zeros(), &Vector3::x())?;
    let stack = TaskStack::new().with(generic::LineAlignment { line1: x, line2: x }, 1.0);
    solve_least_squares(variant, &arms::<A, B>()?, &stack, q0, options)
}

/// Paper Section IV-C: `min |(M1 L1 M̃1) × (M2 L2 M̃2)|²` (eq. 24), L1 = L2 = the x-axis.
fn align_axes<B: ConformalBackend>() -> Result<Experiment, ExperimentError> {
    let q0 = ready_configuration();
    let cga = ConformalDualArm(arms::<Cga, B>()?);
    let conformal_stack = TaskStack::new().with(
        conformal::LineAlignment {
            line1: axis_line::<cdts_cga::Motor<f64>>(&Vector3::x())?,
            line2: axis_line::<cdts_cga::Motor<f64>>(&Vector3::x())?,
        },
        1.0,
    );
    let options = bounded(&arms::<Dq, B>()?, gauss_newton());
    let s_cga = solve_least_squares("(M1 L1 M̃1) × (M2 L2 M̃2), CGA lines", &cga, &conformal_stack, &q0, &options)?;
    let s_dq = motor_lines::<Dq, B>("Plücker (x1 l1 x1*) × (x2 l2 x2*), DQ lines", &q0, &options)?;
    let s_pga = motor_lines::<Pga, B>("(M1 l1 M̃1) × (M2 l2 M̃2), PGA lines (bivectors)", &q0, &options)?;
    for s in [&s_cga, &s_dq, &s_pga] {
        require(s)?;
    }
    let mut checks = Vec::new();
    for s in [&s_cga, &s_dq, &s_pga] {
        let [(p1, u1), (p2, u2)] = x_axes(s);
        checks.push(Check::at_most(format!("{}: x-axes parallel, ‖u1 × u2‖", s.algebra), u1.cross(&u2).norm(), 1e-9));
        checks.push(Check::at_most(
            format!("{}: end effector 2 on end effector 1's x-axis (m)", s.algebra),
            (p2 - p1).cross(&u1).norm(),
            1e-9,
        ));
    }
    checks.extend(agreement_checks("", &s_dq, &[&s_cga, &s_pga]));
    let mut scene = Scene::new("the end effectors' x-axes made collinear");
    draw_solve(&mut scene, &s_cga, "#3a6fd8", false, true);
    for (p, u) in x_axes(&s_cga) {
        scene.shapes.push(Shape::Segment { from: p - u * 0.25, to: p + u * 0.25, color: "#d62728".into() });
    }
    scene.label("#b0b0b0", "initial configuration");
    scene.label("#3a6fd8", "solution (CGA; DQ identical)");
    scene.label("#d62728", "end-effector x-axes");
    Ok(Experiment {
        extra: Default::default(),
        backend: B::NAME.name().into(),
        name: "align-axes".into(),
        description: "Paper IV-C: collinear end-effector x-axes (eq. 24), CGA lines, DQ Plücker lines and PGA lines"
            .into(),
        figure: render("align-axes: collinear end-effector lines (eq. 24)", &[scene]),
        view: None,
        timing: crate::Timing::default(),
        series: Vec::new(),
        solves: vec![s_cga, s_dq, s_pga],
        checks,
    })
}

/// A configuration with the absolute frame tilted: arm 1's wrist turned.
fn tilted_start() -> [f64; 14] {
    let mut q = ready_configuration();
    q[5] += 0.35;
    q[3] += 0.2;
    q[12] -= 0.25;
    q
}

/// eq. 25 with the axis as a motor-shaped element of `A`: raise the absolute frame subject to it.
fn motor_axis<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    variant: &str,
    raise: generic::Position,
    q0: &[f64],
    options: &ConstrainedSolver,
) -> Result<Solve, ExperimentError> {
    let axis = generic::AbsoluteAxis { line: line_element::<A>(&Vector3::zeros(), &Vector3::z())? };
    let (objective, constraint) = (TaskStack::new().with(raise, 1.0), TaskStack::new().with(axis, 1.0));
    solve_constrained_ls(variant, &arms::<A, B>()?, &objective, &constraint, q0, options)
}

/// Paper eq. 25: the absolute frame raised by 15 cm while its z-axis stays vertical.
fn absolute_axis<B: ConformalBackend>() -> Result<Experiment, ExperimentError> {
    let q0 = tilted_start();
    let cga = ConformalDualArm(arms::<Cga, B>()?);
    let dq = arms::<Dq, B>()?;
    let mut s = dq.state();
    dq.evaluate(&q0, &mut s)?;
    let target = s.absolute.translation() + Vector3::new(0.0, 0.0, 0.15);
    let raise = generic::Position { source: MotorSource::Absolute, target };
    let options = constrained(&dq);
    let s_cga = solve_constrained_ls(
        "raise Ma s.t. (Ta L T̃a) × (Ma L M̃a) = 0, CGA",
        &cga,
        &TaskStack::new().with(raise, 1.0),
        &TaskStack::new()
            .with(conformal::AbsoluteAxis { line: axis_line::<cdts_cga::Motor<f64>>(&Vector3::z())? }, 1.0),
        &q0,
        &options,
    )?;
    let s_dq = motor_axis::<Dq, B>("raise xa s.t. (ta l ta*) × (xa l xa*) = 0, DQ", raise, &q0, &options)?;
    let s_pga = motor_axis::<Pga, B>("raise Ma s.t. (Ta l T̃a) × (Ma l M̃a) = 0, PGA", raise, &q0, &options)?;
    for s in [&s_cga, &s_dq, &s_pga] {
        require(s)?;
    }
    let mut checks = Vec::new();
    let mut axes = Vec::new();
    for solve in [&s_cga, &s_dq, &s_pga] {
        let mut st = dq.state();
        dq.evaluate(&solve.q_final, &mut st)?;
        let (r, t) = st.absolute.to_rotation_translation();
        let z = r * Vector3::z();
        checks.push(Check::at_most(
            format!("{}: absolute z-axis vertical, ‖z × e3‖", solve.algebra),
            z.cross(&Vector3::z()).norm(),
            1e-9,
        ));
        checks.push(Check::at_most(
            format!("{}: absolute frame at the target (m)", solve.algebra),
            (t - target).norm(),
            1e-6,
        ));
        axes.push((t, z));
    }
    let mut st = dq.state();
    dq.evaluate(&q0, &mut st)?;
    let (r0, t0) = st.absolute.to_rotation_translation();
    checks.push(Check::at_least(
        "the start is tilted, ‖z0 × e3‖",
        (r0 * Vector3::z()).cross(&Vector3::z()).norm(),
        0.05,
    ));
    checks.extend(agreement_checks("", &s_dq, &[&s_cga, &s_pga]));
    let mut scene = Scene::new("absolute frame raised 15 cm, its z-axis made vertical");
    draw_solve(&mut scene, &s_cga, "#3a6fd8", false, true);
    scene.shapes.push(Shape::Segment { from: t0, to: t0 + r0 * Vector3::z() * 0.2, color: "#888".into() });
    let (t, z) = axes[0];
    scene.shapes.push(Shape::Segment { from: t, to: t + z * 0.2, color: "#d62728".into() });
    scene.shapes.push(Shape::Point { at: target, color: "#d62728".into() });
    scene.label("#b0b0b0", "initial configuration (absolute z-axis tilted, grey)");
    scene.label("#3a6fd8", "solution (CGA; DQ identical)");
    scene.label("#d62728", "target and final absolute z-axis");
    Ok(Experiment {
        extra: Default::default(),
        backend: B::NAME.name().into(),
        name: "absolute-axis".into(),
        description: "Paper eq. 25: reach a position with the absolute motor subject to its z-axis staying vertical, \
                      CGA lines, DQ Plücker lines and PGA lines"
            .into(),
        figure: render("absolute-axis: the absolute motor's z-axis kept vertical (eq. 25)", &[scene]),
        view: None,
        timing: crate::Timing::default(),
        series: Vec::new(),
        solves: vec![s_cga, s_dq, s_pga],
        checks,
    })
}

/// Paper Section III-B: a plane reached individually (stacked per-arm residuals) and
/// cooperatively (the point pair contained in the plane).
/// The checks of reach-plane: every end effector on the plane, the individual formulations
/// agreeing across the algebras, and the cooperative one reaching other solutions.
fn reach_plane_checks((normal, offset): (&Vector3<f64>, f64), solves: [&Solve; 4]) -> Vec<Check> {
    let [s_dq, s_pga, s_cga, s_coop] = solves;
    let mut checks = Vec::new();
    for s in solves {
        for arm in 0..2 {
            checks.push(Check::at_most(
                format!(
                    "{} ({}): end effector {} on the plane (m)",
                    s.variant.split(':').next().unwrap_or(""),
                    s.algebra,
                    arm + 1
                ),
                (normal.dot(&position(s, arm)) - offset).abs(),
                1e-6,
            ));
        }
    }
    checks.extend(agreement_checks("individual ", s_dq, &[s_cga, s_pga]));
    checks.push(Check::at_least(
        "individual and cooperative solutions differ (rad)",
        max_difference(&s_cga.q_final, &s_coop.q_final),
        1e-3,
    ));
    checks.push(Check::at_least(
        "... and so do their end-effector positions (m)",
        (position(s_cga, 0) - position(s_coop, 0)).norm().max((position(s_cga, 1) - position(s_coop, 1)).norm()),
        1e-3,
    ));
    checks
}

fn reach_plane<B: ConformalBackend>() -> Result<Experiment, ExperimentError> {
    let q0 = ready_configuration();
    let normal = Vector3::new(-0.35, 0.0, 1.0).normalize();
    let point = Vector3::new(0.45, 0.0, 0.3);
    let offset = normal.dot(&point);
    let plane = Plane::from_normal_distance(&normal, offset)?;
    let cga = ConformalDualArm(arms::<Cga, B>()?);
    let dq = arms::<Dq, B>()?;
    let options = bounded(&dq, gauss_newton());
    let individual = |source| generic::PointOnPlane::new(source, &normal, offset);
    let stack = TaskStack::new().with(individual(MotorSource::Arm1)?, 1.0).with(individual(MotorSource::Arm2)?, 1.0);
    let s_dq = solve_least_squares("individually: [n·t1 - d; n·t2 - d], DQ", &dq, &stack, &q0, &options)?;
    let pga = arms::<Pga, B>()?;
    let stack = TaskStack::new().with(individual(MotorSource::Arm1)?, 1.0).with(individual(MotorSource::Arm2)?, 1.0);
    let s_pga = solve_least_squares("individually: [n·t1 - d; n·t2 - d], PGA", &pga, &stack, &q0, &options)?;
    let point_on =
        |source| conformal::PrimitiveReach::<cdts_cga::Motor<f64>, cdts_cga::Point<f64>>::point(source, &plane);
    let (Some(p1), Some(p2)) = (point_on(MotorSource::Arm1), point_on(MotorSource::Arm2)) else {
        return Err(ExperimentError::Failed("plane reaching: invalid grades".into()));
    };
    let s_cga = solve_least_squares(
        "individually: [Π ∧ X1; Π ∧ X2], CGA",
        &cga,
        &TaskStack::new().with(p1, 1.0).with(p2, 1.0),
        &q0,
        &options,
    )?;
    let s_coop = solve_least_squares(
        "cooperatively: Π × P_cdts, CGA",
        &cga,
        &TaskStack::new().with(conformal::Containment { target: plane }, 1.0),
        &q0,
        &options,
    )?;
    for s in [&s_dq, &s_pga, &s_cga, &s_coop] {
        require(s)?;
    }
    let checks = reach_plane_checks((&normal, offset), [&s_dq, &s_pga, &s_cga, &s_coop]);
    let mut scene = Scene::new("the same plane reached individually (green) and cooperatively (blue)");
    draw_solve(&mut scene, &s_cga, "#2ca02c", false, true);
    draw_solve(&mut scene, &s_coop, "#3a6fd8", false, false);
    scene.plane(&point, &normal, 0.9, "#d62728");
    scene.label("#b0b0b0", "initial configuration");
    scene.label("#2ca02c", "individually (stacked per-arm residuals)");
    scene.label("#3a6fd8", "cooperatively (point pair in the plane)");
    scene.label("#d62728", "target plane");
    Ok(Experiment {
        extra: Default::default(),
        backend: B::NAME.name().into(),
        name: "reach-plane".into(),
        description: "Paper III-B: a plane reached individually (per-arm, DQ and CGA) and cooperatively (Π × P_cdts)"
            .into(),
        figure: render("reach-plane: individually vs cooperatively (Section III-B)", &[scene]),
        view: None,
        timing: crate::Timing::default(),
        series: Vec::new(),
        solves: vec![s_dq, s_pga, s_cga, s_coop],
        checks,
    })
}
