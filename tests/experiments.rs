//! Each experiment's outcome, checked from its result (the final configurations, re-evaluated
//! here with the native dual-quaternion kinematics: another algebra and another computation than
//! the canonical pass the experiments ran on), not from the checks the experiment reports itself.

use cdts::experiments::{run_experiment, Experiment, Solve};
use cdts_algebra::LogConvention;
use cdts_algebra::MotorChart;
use cdts_algebra::Native;
use cdts_algebra::RigidMotion as _;
use cdts_core::space::CdtsState;
use cdts_core::workcell::{two_pandas, DEFAULT_EE_FRAME};
use cdts_dq::DualQuaternion;
use nalgebra::Vector3;

#[path = "common/drawn.rs"]
mod drawn;

type Dq = DualQuaternion<f64>;

fn fk(q: &[f64]) -> CdtsState<Dq, Native> {
    let arms = two_pandas::<Dq>(DEFAULT_EE_FRAME, LogConvention::Decoupled).unwrap().with_backend::<Native>();
    let mut s = arms.state();
    arms.evaluate(q, &mut s).unwrap();
    s
}

fn experiment(name: &str) -> Experiment {
    let e = run_experiment(name).unwrap();
    drawn::check_drawn_geometry(&e);
    // Solved in exactly the algebras the task catalogue says express its tasks.
    let mut solved: Vec<String> = e.solves.iter().map(|s| s.algebra.clone()).collect();
    solved.extend(e.series.iter().map(|s| s.algebra.clone()));
    for key in ["multi_solves", "runs"] {
        if let Some(runs) = e.extra.get(key).and_then(|m| m.as_array()) {
            solved.extend(runs.iter().filter_map(|s| s["algebra"].as_str().map(str::to_string)));
        }
    }
    solved.sort();
    solved.dedup();
    assert_eq!(solved, cdts::experiments::algebras_of(name), "{name}");
    for s in &e.solves {
        assert!(
            s.status == "converged" || s.status == "stationary",
            "{name} / {} ({}): {}",
            s.variant,
            s.algebra,
            s.status
        );
        assert!(s.q_final.iter().all(|q| q.is_finite()));
    }
    assert!(e.figure.svg.starts_with("<svg") && e.figure.svg.contains("</svg>"));
    // The 3-D page's view: every scene animated, every frame with all arms from base to end
    // effector (9 points for a Panda), the page under 2 MB.
    let view = e.view.as_ref().unwrap_or_else(|| panic!("{name}: no view"));
    assert!(!view.scenes.is_empty(), "{name}");
    for scene in &view.scenes {
        assert!(scene.frames.len() >= 2, "{name} / {}: {} frames", scene.name, scene.frames.len());
        for f in &scene.frames {
            assert!(f.arms.len() >= 2 && f.arms.iter().all(|a| a.len() == 9), "{name} / {}", scene.name);
            assert!(f.arms.iter().flatten().flatten().all(|x| x.is_finite()));
        }
    }
    assert!(
        cdts_view::page(&view.clone().with_meshes(&cdts_view::built_in_meshes)).len() <= 2 << 20,
        "{name}: page over 2 MB"
    );
    assert!(e.passed(), "{name}: {:#?}", e.checks.iter().filter(|c| !c.passed).collect::<Vec<_>>());
    e
}

fn solve<'a>(e: &'a Experiment, variant: &str, algebra: &str) -> &'a Solve {
    e.solves.iter().find(|s| s.variant.contains(variant) && s.algebra == algebra).unwrap()
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()))
}

#[test]
fn reach_point() {
    let e = experiment("reach-point");
    for (where_, target, mover) in [
        ("near the left arm", Vector3::new(0.45, 0.32, 0.32), 0),
        ("near the right arm", Vector3::new(0.42, -0.28, 0.36), 1),
    ] {
        let paper = solve(&e, &format!("pull to q0 (paper), target {where_}"), "cga");
        let s = fk(&paper.q_final);
        let ee = [s.arm1.ee.translation(), s.arm2.ee.translation()];
        assert!((ee[mover] - target).norm() < 1e-6, "{where_}: {}", (ee[mover] - target).norm());
        let other = 1 - mover;
        let moved = max_diff(&paper.q_final[other * 7..other * 7 + 7], &paper.q_initial[other * 7..other * 7 + 7]);
        assert!(moved < 1e-6, "{where_}: the other arm moved {moved} rad");
        // Plain minimum-norm Gauss-Newton reaches too, but moves both arms.
        let plain = solve(&e, &format!("min-norm GN, target {where_}"), "cga");
        let s = fk(&plain.q_final);
        let d = (s.arm1.ee.translation() - target).norm().min((s.arm2.ee.translation() - target).norm());
        assert!(d < 1e-6);
        assert!(max_diff(&plain.q_final[other * 7..other * 7 + 7], &plain.q_initial[other * 7..other * 7 + 7]) > 1e-3);
    }
}

#[test]
fn reach_circle() {
    let e = experiment("reach-circle");
    let s = fk(&e.solves[0].q_final);
    let (center, normal, radius) = (Vector3::new(0.45, 0.0, 0.42), Vector3::x(), 0.3);
    for p in [s.arm1.ee.translation(), s.arm2.ee.translation()] {
        let d = p - center;
        let along = d.dot(&normal);
        let off = (along * along + ((d - normal * along).norm() - radius).powi(2)).sqrt();
        assert!(off < 1e-6, "{off}");
    }
}

#[test]
fn align_axes() {
    let e = experiment("align-axes");
    for algebra in ["cga", "dq"] {
        let s = fk(&solve(&e, "", algebra).q_final);
        let (r1, p1) = s.arm1.ee.to_rotation_translation();
        let (r2, p2) = s.arm2.ee.to_rotation_translation();
        let (u1, u2) = (r1 * Vector3::x(), r2 * Vector3::x());
        assert!(u1.cross(&u2).norm() < 1e-9 && (p2 - p1).cross(&u1).norm() < 1e-9, "{algebra}");
    }
    assert!(max_diff(&solve(&e, "", "cga").q_final, &solve(&e, "", "dq").q_final) < 1e-9);
}

#[test]
fn absolute_axis() {
    let e = experiment("absolute-axis");
    let start = fk(&e.solves[0].q_initial).absolute.translation();
    for algebra in ["cga", "dq"] {
        let s = fk(&solve(&e, "", algebra).q_final);
        let (r, t) = s.absolute.to_rotation_translation();
        assert!((r * Vector3::z()).cross(&Vector3::z()).norm() < 1e-9, "{algebra}");
        assert!((t - start - Vector3::new(0.0, 0.0, 0.15)).norm() < 1e-6, "{algebra}");
    }
    assert!(max_diff(&solve(&e, "", "cga").q_final, &solve(&e, "", "dq").q_final) < 1e-9);
}

#[test]
fn reach_plane() {
    let e = experiment("reach-plane");
    let normal = Vector3::new(-0.35, 0.0, 1.0).normalize();
    let offset = normal.dot(&Vector3::new(0.45, 0.0, 0.3));
    for s in &e.solves {
        let st = fk(&s.q_final);
        for p in [st.arm1.ee.translation(), st.arm2.ee.translation()] {
            assert!((normal.dot(&p) - offset).abs() < 1e-6, "{}", s.variant);
        }
    }
    let (individual, cooperative) = (solve(&e, "individually", "cga"), solve(&e, "cooperatively", "cga"));
    assert!(max_diff(&individual.q_final, &solve(&e, "individually", "dq").q_final) < 1e-9);
    assert!(max_diff(&individual.q_final, &cooperative.q_final) > 1e-3);
}

#[test]
fn the_cli_writes_json_and_figures() {
    let dir = std::env::temp_dir().join(format!("cdts-experiments-{}", std::process::id()));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cdts"))
        .args(["experiments", "--out", dir.to_str().unwrap(), "align-axes"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert!(stdout.contains("| align-axes |") && stdout.contains("pass"));
    assert!(String::from_utf8_lossy(&out.stderr).contains("align-axes: 3 solves"));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("align-axes.json")).unwrap()).unwrap();
    assert_eq!(json["solves"].as_array().unwrap().len(), 3);
    assert!(json["solves"][0]["residual_history"].as_array().unwrap().len() >= 2);
    assert!(std::fs::read_to_string(dir.join("align-axes.svg")).unwrap().starts_with("<svg"));
    // An unknown experiment is refused.
    let bad = std::process::Command::new(env!("CARGO_BIN_EXE_cdts"))
        .args(["experiments", "--out", dir.to_str().unwrap(), "juggle"])
        .output()
        .unwrap();
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("unknown experiment"));
    // --algebra keeps the experiments the algebra expresses, and refuses the others.
    let pga = std::process::Command::new(env!("CARGO_BIN_EXE_cdts"))
        .args(["experiments", "--algebra", "pga", "--out", dir.to_str().unwrap(), "reach-point"])
        .output()
        .unwrap();
    assert!(
        !pga.status.success() && String::from_utf8_lossy(&pga.stderr).contains("pga does not express 'reach-point'")
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_experiments_pga_expresses_are_solved_in_pga_and_agree_with_dq() {
    for name in ["align-axes", "absolute-axis", "reach-plane"] {
        let e = experiment(name);
        let pga: Vec<&Solve> = e.solves.iter().filter(|s| s.algebra == "pga").collect();
        assert!(!pga.is_empty(), "{name}: no PGA solve");
        for s in pga {
            let dq = e
                .solves
                .iter()
                .find(|d| d.algebra == "dq" && d.variant.replace("DQ", "") == s.variant.replace("PGA", ""));
            if let Some(dq) = dq {
                assert!(max_diff(&s.q_final, &dq.q_final) < 1e-9, "{name}: {}", s.variant);
            }
            // The outcome from the native DQ pass: the motion that the PGA solve found.
            let st = fk(&s.q_final);
            assert!(st.relative.to_homogeneous().iter().all(|x| x.is_finite()));
        }
    }
}

/// The end effectors of the multi-arm experiments' solutions, by native dual-quaternion chains at
/// the ring's bases (not the canonical CGA pass the experiment ran on).
fn ring_positions(e: &Experiment, n: usize, solve: usize) -> Vec<Vector3<f64>> {
    let model = cdts_core::robot::panda(DEFAULT_EE_FRAME).unwrap();
    let q: Vec<f64> =
        e.extra["multi_solves"][solve]["q_final"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    assert_eq!(q.len(), 7 * n);
    let bases = &e.extra["workcell"]["bases"];
    (0..n)
        .map(|k| {
            let t: Vec<f64> = bases[k]["translation"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
            let r: Vec<f64> = bases[k]["quaternion"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
            let base = cdts_core::robot::Pose {
                rotation: nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(r[0], r[1], r[2], r[3])),
                translation: Vector3::new(t[0], t[1], t[2]),
            };
            let chain = cdts_core::kinematics::Chain::<Dq>::new(model.clone(), &base).with_backend::<Native>();
            chain.forward(&q[7 * k..7 * k + 7]).unwrap().translation()
        })
        .collect()
}

#[test]
fn three_arm_circle() {
    let e = experiment("three-arm-circle");
    assert_eq!(e.extra["target"]["kind"], "circle");
    // The target: centre (0, 0, 0.45), normal z, radius 0.3 — each end effector in its plane at
    // its radius, by the normalized primitive and by the similarity.
    assert_eq!(e.extra["multi_solves"].as_array().unwrap().len(), 2);
    assert!(e.extra["multi_solves"][1]["residual"].as_str().unwrap().starts_with("log(V_t^-1 V)"));
    for solve in 0..2 {
        for p in ring_positions(&e, 3, solve) {
            assert!((p.z - 0.45).abs() < 1e-6 && (p.xy().norm() - 0.3).abs() < 1e-6, "{solve}: {p}");
        }
    }
}

#[test]
fn four_arm_sphere() {
    let e = experiment("four-arm-sphere");
    assert_eq!(e.extra["target"]["kind"], "sphere");
    for solve in 0..2 {
        let points = ring_positions(&e, 4, solve);
        for p in &points {
            assert!(((p - Vector3::new(0.0, 0.0, 0.4)).norm() - 0.35).abs() < 1e-6, "{solve}: {p}");
        }
        // Not four points of one circle: the sphere is determined.
        let heights: Vec<f64> = points.iter().map(|p| p.z).collect();
        assert!(heights.iter().fold(0.0_f64, |m, z| m.max((z - heights[0]).abs())) > 1e-3, "{heights:?}");
    }
}

#[test]
fn three_arm_mean() {
    let e = experiment("three-arm-mean");
    let solves = e.extra["multi_solves"].as_array().unwrap();
    let algebras: Vec<&str> = solves.iter().map(|s| s["algebra"].as_str().unwrap()).collect();
    assert_eq!(algebras, ["dq", "cga", "pga"]);
    // The mean of the end effectors' positions (the decoupled mean's translation), from native
    // DQ chains at the ceiling bases, is the target's.
    let target: Vec<f64> =
        e.extra["target"]["translation"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    let mean = ring_positions(&e, 3, 1).iter().sum::<Vector3<f64>>() / 3.0;
    assert!((mean - Vector3::new(target[0], target[1], target[2])).norm() < 1e-6, "{mean}");
}

#[test]
fn cross_arms() {
    let e = experiment("cross-arms");
    let runs = e.extra["runs"].as_array().unwrap();
    let d_safe = e.extra["d_safe"].as_f64().unwrap();
    assert_eq!(runs.len(), 6);
    assert_eq!(e.extra["workcell"]["robot"], "panda");
    for r in runs {
        let steps = r["time"].as_array().unwrap().len();
        for field in ["q", "min_distance", "closest_pair", "active_constraints", "task_error", "status"] {
            assert_eq!(r[field].as_array().unwrap().len(), steps, "{field}");
        }
        let min =
            r["min_distance"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).fold(f64::INFINITY, f64::min);
        let active = r["active_constraints"].as_array().unwrap().iter().map(|a| a.as_array().unwrap().len()).max();
        if r["vfi"].as_bool().unwrap() {
            assert!(min >= d_safe - cdts::experiments::cross_arms::SAFE_TOLERANCE, "{min}");
            assert!(active.unwrap_or(0) > 0, "the VFIs were never active");
        } else {
            assert!(min < 0.0, "without VFIs the links interpenetrate: {min}");
            assert_eq!(active, Some(0));
        }
    }
}
