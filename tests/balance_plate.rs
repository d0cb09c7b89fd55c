//! The plate-balancing MPC experiment, checked from its own time series (configurations
//! re-evaluated with dual-quaternion kinematics), and the derivatives its stage costs hand to
//! iLQR, by finite differences.

use cdts::experiments::balance::{self, windows, LIFT, LIFT_END};
use cdts::experiments::run_experiment;
use cdts_algebra::finite_difference::{central_jacobian, relative_error};
use cdts_algebra::LogConvention;
use cdts_algebra::MotorChart;
use cdts_algebra::Native;
use cdts_algebra::RigidMotion as _;
use cdts_cga::Motor;
use cdts_conformal::tasks as conformal;
use cdts_conformal::ConformalDualArm;
use cdts_core::tasks::control::TaskCost;
use cdts_core::tasks::{generic, MotorSource, TaskStack};
use cdts_core::workcell::{ready_configuration, two_pandas, DEFAULT_EE_FRAME};
use cdts_dq::DualQuaternion;
use cdts_solvers::StageResiduals;
use nalgebra::{DMatrix, DVector, Vector3};

type Dq = DualQuaternion<f64>;

#[path = "common/drawn.rs"]
mod drawn;

#[test]
fn the_plate_stays_level_and_the_grasp_holds_on_the_rigid_body_plant() {
    let e = run_experiment("balance-plate").unwrap();
    drawn::check_drawn_geometry(&e);
    check_welded_outcome(&e);
    for series in &e.series {
        assert_eq!(series.plant, "rigid-body");
        let worst = series.torque_ratio.iter().fold(0.0_f64, |m, v| m.max(*v));
        assert!(worst > 0.05 && worst <= 1.0, "{}: torque / effort limit {worst}", series.algebra);
    }
}

#[test]
fn the_plate_stays_level_and_the_grasp_holds_on_the_double_integrator() {
    let e = cdts::experiments::run_experiment_on(
        "balance-plate",
        balance::PlantKind::DoubleIntegrator,
        cdts_algebra::Backend::Canonical,
    )
    .unwrap();
    assert!(e.series.iter().all(|s| s.plant == "double-integrator"));
    check_outcome(&e);
}

/// The welded plant, from its own series over the whole run: each hand (re-evaluated by native
/// DQ kinematics) stays on its grasp of the simulated plate (the grasp taken at t = 0), the plate
/// stays level and at its height, and recovers after each push.
fn check_welded_outcome(e: &cdts::experiments::Experiment) {
    use nalgebra::{Quaternion, UnitQuaternion};
    assert_eq!(e.series.len(), 3);
    assert!(e.extra.contains_key("workcell"));
    let arms = two_pandas::<Dq>(DEFAULT_EE_FRAME, LogConvention::Decoupled).unwrap().with_backend::<Native>();
    let mut s = arms.state();
    for series in &e.series {
        let n = series.time.len();
        assert!(
            series.plate_position.len() == n && series.plate_quaternion.len() == n && series.weld_force_n.len() == n
        );
        let plate = |k: usize| {
            let [w, x, y, z] = series.plate_quaternion[k];
            (UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z)), Vector3::from(series.plate_position[k]))
        };
        let hands = |s: &cdts_core::space::CdtsState<Dq, Native>| {
            [&s.arm1.ee, &s.arm2.ee].map(|m| {
                let (r, t) = m.to_rotation_translation();
                (UnitQuaternion::from_matrix(&r), t)
            })
        };
        arms.evaluate(&series.q[0], &mut s).unwrap();
        let (r0, c0) = plate(0);
        let grasps = hands(&s).map(|(r, t)| (r0.inverse() * r, r0.inverse() * (t - c0)));
        let (mut drift, mut turn, mut tilt_max, mut loss_max) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
        for k in 0..n {
            arms.evaluate(&series.q[k], &mut s).unwrap();
            let (r, c) = plate(k);
            for ((rh, th), (rg, tg)) in hands(&s).into_iter().zip(&grasps) {
                drift = drift.max((th - (c + r * tg)).norm());
                turn = turn.max((r * rg).angle_to(&rh).to_degrees());
            }
            let tilt = (r * Vector3::z()).z.min(1.0).acos().to_degrees();
            assert!((tilt - series.tilt_deg[k]).abs() < 1e-9, "{}: tilt series", series.algebra);
            tilt_max = tilt_max.max(tilt);
            if series.time[k] >= LIFT_END {
                loss_max = loss_max.max(LIFT - (c.z - c0.z));
            }
        }
        let a = &series.algebra;
        assert!(drift < 1e-3 && turn < 0.1, "{a}: hands off their grasp by {drift} m, {turn} deg");
        assert!(tilt_max <= 3.0, "{a}: tilt {tilt_max} deg");
        assert!(loss_max <= 0.03, "{a}: the plate sank {loss_max} m");
        let pushes = balance::pushes();
        for (i, push) in pushes.iter().enumerate() {
            let end = pushes.get(i + 1).map_or(balance::DURATION, |p| p.time);
            for k in (0..n).filter(|&k| series.time[k] >= push.time + 1.0 && series.time[k] < end) {
                assert!(series.tilt_deg[k] < 0.1, "{a}: tilt {} deg at {} s", series.tilt_deg[k], series.time[k]);
                assert!((series.height_m[k] - LIFT).abs() < 2e-3, "{a}: height at {} s", series.time[k]);
            }
            // The push really moved the plate (measured: 2.3, 5.1 and 14 mm within 0.5 s).
            let start = series.time.iter().position(|t| *t >= push.time).unwrap();
            let at = |k: usize| Vector3::from(series.plate_position[k]);
            let moved = (0..n)
                .filter(|&k| series.time[k] >= push.time && series.time[k] < push.time + 0.5)
                .fold(0.0_f64, |m, k| m.max((at(k) - at(start)).norm()));
            assert!(moved > 1e-3, "{a}: the push at {} s moved the plate by only {moved} m", push.time);
        }
        let force = series.weld_force_n.iter().fold(0.0_f64, |m, f| m.max(f[0]).max(f[1]));
        assert!(force > 4.0 && force < balance::WELD_FORCE_BOUND_N, "{a}: weld force {force} N");
    }
    assert!(e.checks.iter().all(|c| c.passed));
}

fn check_outcome(e: &cdts::experiments::Experiment) {
    assert_eq!(e.series.len(), 3);
    // The native DQ pass: another algebra and another computation than the run's canonical one.
    let arms = two_pandas::<Dq>(DEFAULT_EE_FRAME, LogConvention::Decoupled).unwrap().with_backend::<Native>();
    let mut s = arms.state();
    arms.evaluate(&ready_configuration(), &mut s).unwrap();
    let (p1, p2) = (s.arm1.ee.translation(), s.arm2.ee.translation());
    let (z0, d0) = (s.absolute.translation().z, (p2 - p1).norm());
    for series in &e.series {
        assert!(series.status.iter().all(|st| st == "converged" || st == "iteration limit"), "{}", series.algebra);
        assert_eq!(series.status.len(), series.time.len());
        let mut tilt = Vec::new();
        let mut distance_error = Vec::new();
        for q in &series.q {
            assert!(q.iter().all(|v| v.is_finite()));
            arms.evaluate(q, &mut s).unwrap();
            let (r, _) = s.absolute.to_rotation_translation();
            tilt.push((r * Vector3::z()).z.abs().min(1.0).acos().to_degrees());
            distance_error.push(((s.arm2.ee.translation() - s.arm1.ee.translation()).norm() - d0).abs());
        }
        let lift = series.time.iter().position(|t| *t >= LIFT_END).unwrap();
        arms.evaluate(&series.q[lift], &mut s).unwrap();
        assert!((s.absolute.translation().z - z0 - LIFT).abs() < 5e-3, "{}: lifted", series.algebra);
        for (from, to, what) in windows() {
            let inside = |t: &f64| *t >= from && *t < to;
            let max =
                |v: &[f64]| series.time.iter().zip(v).filter(|(t, _)| inside(t)).fold(0.0_f64, |m, (_, x)| m.max(*x));
            assert!(max(&tilt) < 1.0, "{} {what}: tilt {}", series.algebra, max(&tilt));
            assert!(max(&distance_error) < 1e-3, "{} {what}: grasp distance {}", series.algebra, max(&distance_error));
            assert!(max(&series.grasp_error_m) < 1e-3, "{} {what}: grasp", series.algebra);
        }
        // The pushes really disturbed the plate.
        for push in balance::pushes() {
            let after = series
                .time
                .iter()
                .zip(&tilt)
                .filter(|(t, _)| **t >= push.time && **t < push.time + 0.2)
                .fold(0.0_f64, |m, (_, x)| m.max(*x));
            assert!(after > 0.5, "{}: push at {} s tilted the plate by only {after} deg", series.algebra, push.time);
        }
    }
    let diff = e.series[0]
        .q
        .iter()
        .zip(&e.series[1].q)
        .flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs()))
        .fold(0.0_f64, f64::max);
    assert!(diff < 1e-6, "DQ vs CGA trajectories: {diff}");
    assert!(e.figure.svg.contains("push on a2_panda_link4") && e.figure.svg.contains("push on plate"));
}

#[test]
fn stage_cost_jacobians_match_finite_differences() {
    let arms = ConformalDualArm(two_pandas::<Motor<f64>>(DEFAULT_EE_FRAME, LogConvention::Decoupled).unwrap());
    let target = Motor::<f64>::from_translation(&Vector3::new(0.3, 0.0, 0.7));
    let stack = TaskStack::new()
        .with(generic::MotorTarget::new(MotorSource::Absolute, &target, LogConvention::Decoupled), 2.0)
        .with(
            conformal::AbsoluteAxis { line: conformal::axis_line::<cdts_cga::Motor<f64>>(&Vector3::z()).unwrap() },
            3.0,
        )
        .with(conformal::ConformalDistance { distance: 0.7 }, 1.0);
    let mut cost = TaskCost::new(&arms, &stack, &stack, 10);
    cost.velocity_weight = 0.4;
    cost.terminal_velocity_weight = 0.9;
    let m = cost.dim(0);
    let mut x = DVector::zeros(28);
    for (i, q) in ready_configuration().iter().enumerate() {
        x[i] = q + 0.05 * (i as f64).sin();
        x[14 + i] = 0.3 * (i as f64).cos();
    }
    for k in [0, 10] {
        let mut r = DVector::zeros(m);
        let mut rx = DMatrix::from_element(m, 28, f64::NAN);
        cost.evaluate(k, &x, &mut r, &mut rx).unwrap();
        assert!(rx.iter().all(|v| v.is_finite()));
        let f = |y: &DVector<f64>| {
            let mut c = TaskCost::new(&arms, &stack, &stack, 10);
            c.velocity_weight = 0.4;
            c.terminal_velocity_weight = 0.9;
            let mut r = DVector::zeros(m);
            let mut rx = DMatrix::zeros(m, 28);
            c.evaluate(k, y, &mut r, &mut rx).unwrap();
            r
        };
        let e = relative_error(&rx, &central_jacobian(f, &x, 1e-6));
        assert!(e < 1e-6, "stage {k}: {e}");
    }
    // Too small a buffer is an error, not a panic.
    let mut small = DMatrix::zeros(3, 28);
    assert!(cost.evaluate(0, &x, &mut DVector::zeros(3), &mut small).is_err());
}
