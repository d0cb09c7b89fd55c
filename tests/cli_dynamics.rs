//! `cdts dynamics` as a user runs it: Pinocchio's samples in, the same numbers out (1e-9), by
//! either backend of the kinematics pass.

mod common;

use serde_json::{json, Value};
use std::process::Command;

fn cdts_dynamics(stdin: &str) -> (i32, String, String) {
    let out = common::cli::run(&["dynamics"], stdin);
    (out.code, out.stdout, out.stderr)
}

#[test]
fn pinocchio_samples_round_trip() {
    for backend in ["canonical", "native"] {
        pinocchio_samples_round_trip_with(backend);
    }
}

fn pinocchio_samples_round_trip_with(backend: &str) {
    let data = common::reference("pinocchio_dynamics.json");
    let samples: Vec<Value> = data["samples"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| json!({"q": s["q"], "v": s["v"], "a": s["a"], "tau": s["tau_in"]}))
        .collect();
    let request = json!({"robot": "panda", "backend": backend, "samples": samples});
    let (code, out, err) = cdts_dynamics(&request.to_string());
    assert_eq!(code, 0, "{err}");
    let response: Value = serde_json::from_str(&out).unwrap();
    assert_eq!((response["dof"].as_u64(), response["backend"].as_str()), (Some(7), Some(backend)));
    for (r, s) in response["results"].as_array().unwrap().iter().zip(data["samples"].as_array().unwrap()) {
        for (ours, theirs) in [("rnea_tau", "rnea_tau"), ("gravity_tau", "gravity_tau"), ("aba_ddq", "aba_ddq")] {
            let (a, b) = (common::numbers(&r[ours]), common::numbers(&s[theirs]));
            assert!(a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-9), "{ours}");
        }
        assert!((common::matrix(&r["mass_matrix"]) - common::matrix(&s["mass_matrix"])).amax() < 1e-9);
    }
    // Gravity override: none, so no gravity torque.
    let (code, out, _) = cdts_dynamics(
        &json!({"gravity": [0, 0, 0], "samples": [{"q": [0.1, -0.3, 0.2, -1.5, 0.0, 1.2, 0.3]}]}).to_string(),
    );
    assert_eq!(code, 0);
    let r: Value = serde_json::from_str(&out).unwrap();
    assert!(common::numbers(&r["results"][0]["gravity_tau"]).iter().all(|g| g.abs() < 1e-15));
}

#[test]
fn bad_input_is_refused() {
    let q = [0.1, -0.3, 0.2, -1.5, 0.0, 1.2, 0.3];
    for (stdin, needle) in [
        ("[", "invalid request JSON"),
        (r#"{"samples": [{"q": [0, 0]}]}"#, "sample 0: \"q\": expected 7 values, found 2"),
        (&json!({"samples": [{"q": q, "v": [1.0]}]}).to_string(), "\"v\": expected 7"),
        (&json!({"samples": [{"q": q}], "typo": 1}).to_string(), "typo"),
        (
            &json!({"samples": [{"q": q, "tau": [0, 0, 0, 0, 0, 0, 0]}], "robot": "/no/such.urdf", "ee_frame": "x"})
                .to_string(),
            "cannot read URDF",
        ),
        (&json!({"samples": [{"q": q}], "ee_frame": "panda_link99"}).to_string(), "unknown frame"),
        (&json!({"samples": [{"q": q}]}).to_string().replace("0.1,", "1e999,"), "invalid request JSON"),
    ] {
        let (code, out, err) = cdts_dynamics(stdin);
        assert_ne!(code, 0, "{stdin}");
        assert!(out.is_empty(), "{stdin}");
        assert!(err.starts_with("cdts dynamics: ") && err.contains(needle), "{stdin}: {err}");
        assert_eq!(err.lines().count(), 1);
    }
}

#[test]
fn cdts_bench_json_has_every_kernel() {
    let out = Command::new(env!("CARGO_BIN_EXE_cdts")).args(["bench", "--json", "--millis", "2"]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    for k in [
        "fk",
        "jacobian",
        "geometric_jacobian",
        "cdts",
        "pointpair",
        "ik_reach_point",
        "mpc_step",
        "rnea",
        "forward_dynamics",
    ] {
        assert!(v[k]["cga"].as_f64().is_some_and(|x| x > 0.0), "{k}");
    }
    for k in ["fk", "jacobian", "cdts", "mpc_step", "rnea"] {
        assert!(v[k]["dq"].as_f64().is_some_and(|x| x > 0.0), "{k}");
    }
    assert!(v["pointpair"]["dq"].is_null());
}

fn accepted(stdin: &str) -> Value {
    let (code, out, err) = cdts_dynamics(stdin);
    assert_eq!(code, 0, "{err}");
    assert!(err.is_empty(), "{err}");
    serde_json::from_str(&out).unwrap()
}

fn refused(stdin: &str, needles: &[&str]) {
    let (code, out, err) = cdts_dynamics(stdin);
    assert_ne!(code, 0, "accepted: {stdin}");
    assert!(out.is_empty(), "{out}");
    assert_eq!(err.lines().count(), 1, "{err}");
    for needle in needles {
        assert!(err.contains(needle), "'{needle}' not in {err}");
    }
}

#[test]
fn results_that_would_not_be_finite_are_refused_naming_sample_and_quantity() {
    let q = [0.1, -0.3, 0.2, -1.5, 0.0, 1.2, 0.3];
    let fine = json!({"q": q});
    let sample = |key: &str, x: f64| json!({"q": q, key: [x, 0, 0, 0, 0, 0, 0]});
    refused(&json!({"samples": [fine, sample("v", 1e155)]}).to_string(), &["sample 1", "rnea_tau", "not finite"]);
    refused(&json!({"samples": [sample("tau", 1e308)]}).to_string(), &["sample 0", "aba_ddq", "not finite"]);
    refused(
        &json!({"gravity": [1e308, 1e308, -1e308], "samples": [fine]}).to_string(),
        &["sample 0", "rnea_tau", "not finite"],
    );
    refused(&json!({"gravity": [0, 0], "samples": [fine]}).to_string(), &["\"gravity\": expected 3 numbers, got 2"]);
    // Large but representable: an answer, finite.
    let r = accepted(&json!({"samples": [sample("a", 1e300)]}).to_string());
    assert!(common::numbers(&r["results"][0]["rnea_tau"]).iter().all(|x| x.is_finite()));
}

#[test]
fn a_singular_sample_keeps_the_batch_and_says_why() {
    let dir = common::TempDir::new("singular");
    let q = json!([0.3, 0.1]);
    // The prismatic joint moves no mass (and then a subnormal one): M is singular to working
    // precision, forward dynamics has no answer there; RNEA, M and g do.
    for (mass, file) in [(0.0, "massless.urdf"), (1e-310, "subnormal.urdf")] {
        let path = dir.write(file, &common::urdf::slider_arm(mass));
        let request = json!({"robot": path, "ee_frame": "tip", "samples": [{"q": q}, {"q": q, "v": [1, 2]}]});
        let r = accepted(&request.to_string());
        for result in r["results"].as_array().unwrap() {
            assert!(result.get("aba_ddq").is_none(), "{result}");
            let why = result["aba_error"].as_str().unwrap();
            assert!(why.contains("singular to working precision") && why.contains("joint 1"), "{why}");
            assert!(common::numbers(&result["rnea_tau"]).iter().all(|x| x.is_finite()));
            assert_eq!(common::matrix(&result["mass_matrix"]).shape(), (2, 2));
        }
    }
    // With mass the same request has forward dynamics.
    let path = dir.write("massive.urdf", &common::urdf::slider_arm(2.0));
    let r = accepted(&json!({"robot": path, "ee_frame": "tip", "samples": [{"q": q}]}).to_string());
    assert!(r["results"][0].get("aba_error").is_none());
    assert_eq!(common::numbers(&r["results"][0]["aba_ddq"]).len(), 2);
}

#[test]
fn a_massless_link_keeps_its_rotational_inertia() {
    // One revolute joint about z whose only body has no mass but izz = 0.5 (as bolt.urdf's
    // feet): M = [0.5], and a torque of 1 gives q̈ = 2.
    use common::urdf::{joint, link, robot, LIMIT};
    let text = robot(&[
        link("base", "1", common::urdf::UNIT),
        link("foot", "0", ["0.1", "0", "0", "0.2", "0", "0.5"]),
        joint("j0", "revolute", "base", "foot", LIMIT),
    ]);
    let dir = common::TempDir::new("massless");
    let path = dir.write("foot.urdf", &text);
    let r = accepted(&json!({"robot": path, "ee_frame": "foot", "samples": [{"q": [0.4], "tau": [1.0]}]}).to_string());
    assert_eq!(common::matrix(&r["results"][0]["mass_matrix"])[(0, 0)], 0.5);
    assert!((common::numbers(&r["results"][0]["aba_ddq"])[0] - 2.0).abs() < 1e-15);
}

#[test]
fn inertias_no_body_has_load_with_a_warning() {
    // ixx + iyy < izz: no rigid body (many real files carry such values; Pinocchio loads them).
    use common::urdf::{joint, link, robot, LIMIT};
    let text = robot(&[
        link("base", "1", common::urdf::UNIT),
        link("l1", "1", ["0.01", "0", "0", "0.01", "0", "0.1"]),
        joint("j0", "revolute", "base", "l1", LIMIT),
    ]);
    let dir = common::TempDir::new("warning");
    let path = dir.write("odd.urdf", &text);
    let r = accepted(&json!({"robot": path, "ee_frame": "l1", "samples": [{"q": [0.0]}]}).to_string());
    let warnings = r["warnings"].as_array().unwrap();
    assert_eq!(warnings.len(), 1);
    assert!(warnings[0].as_str().unwrap().contains("link 'l1'") && warnings[0].as_str().unwrap().contains("triangle"));
    // The clean built-in Panda has none, and the field is absent.
    assert!(accepted(&json!({"samples": [{"q": [0, 0, 0, -1, 0, 1, 0]}]}).to_string()).get("warnings").is_none());
}

/// A closed-chain request from Pinocchio's closed reference states (one grasp pair per request).
fn closed_chain_request(sample: &Value, data: &Value, backend: &str, with_plate: bool) -> Value {
    let mut s = json!({"q": sample["q"], "v": sample["v"], "tau": sample["tau"]});
    if with_plate {
        s["plate"] = sample["plate"].clone();
    }
    json!({
        "ee_frame": data["ee_frame"], "backend": backend,
        "closed_chain": {"bases": data["bases"], "plate": {"mass": data["plate"]["mass"], "size": data["plate"]["size"]},
                         "grasps": sample["grasps"]},
        "samples": [s],
    })
}

#[test]
fn closed_chain_requests_match_pinocchio_constraint_dynamics() {
    let data = common::reference("pinocchio_closed_chain.json");
    let close = |a: &[f64], b: &[f64]| {
        let scale = b.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
        a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-9 * scale)
    };
    for backend in ["native", "canonical"] {
        for (i, sample) in data["samples"].as_array().unwrap().iter().enumerate() {
            // The plate as given, and by default where hand 1 holds it: the same answer.
            for with_plate in [true, false] {
                let response = accepted(&closed_chain_request(sample, &data, backend, with_plate).to_string());
                assert_eq!(response["dof"], 14);
                assert_eq!(response["closed_chain"]["baumgarte"], json!({"position": 0.0, "velocity": 0.0}));
                let r = &response["results"][0];
                let c = &r["closed_chain"];
                assert!(close(&common::numbers(&c["ddq"]), &common::numbers(&sample["ddq"])), "{backend} sample {i}");
                for key in ["plate_acceleration", "plate_angular_acceleration"] {
                    assert!(close(&common::numbers(&c[key]), &common::numbers(&sample[key])), "{key}");
                }
                assert_eq!(c["weld_wrench"].as_array().map(Vec::len), Some(2));
                let error: Vec<f64> = c["weld_error"].as_array().unwrap().iter().flat_map(common::numbers).collect();
                assert!(error.iter().all(|e| e.abs() < 1e-12), "the reference states are closed");
                assert_eq!(common::matrix(&r["mass_matrix"]).shape(), (14, 14));
                assert_eq!(common::matrix(&r["mass_matrix"])[(0, 7)], 0.0, "block diagonal");
            }
        }
    }
}

#[test]
fn bad_closed_chain_requests_are_refused() {
    let data = common::reference("pinocchio_closed_chain.json");
    let sample = &data["samples"][0];
    let good = closed_chain_request(sample, &data, "native", true);
    let with = |path: &[&str], value: Value| {
        let mut r = good.clone();
        let mut at = &mut r;
        for key in &path[..path.len() - 1] {
            at = if let Ok(i) = key.parse::<usize>() { &mut at[i] } else { &mut at[*key] };
        }
        at[path[path.len() - 1]] = value;
        r.to_string()
    };
    let q7 = [0.1, -0.3, 0.2, -1.5, 0.0, 1.2, 0.3];
    refused(&with(&["closed_chain", "plate", "mass"], json!(0.0)), &["plate.mass", "(0, 1e9] kg"]);
    refused(&with(&["closed_chain", "plate", "mass"], json!(-1.0)), &["plate.mass"]);
    refused(&with(&["closed_chain", "plate", "size"], json!([0.8, 0.2])), &["plate.size", "expected 3"]);
    refused(&with(&["closed_chain", "plate", "size"], json!([0.8, 0.0, 0.1])), &["plate.size", "is not in"]);
    refused(
        &with(&["closed_chain", "plate", "inertia"], json!([[1, 0, 0], [0, 1, 0], [0, 0, 1]])),
        &["exactly one of \"size\" and \"inertia\""],
    );
    let mut no_size = good.clone();
    no_size["closed_chain"]["plate"] = json!({"mass": 1.0, "inertia": [[1, 2, 0], [0, 1, 0], [0, 0, 1]]});
    refused(&no_size.to_string(), &["inertia: not symmetric"]);
    no_size["closed_chain"]["plate"] = json!({"mass": 1.0, "inertia": [[1, 0, 0], [0, -1, 0], [0, 0, 1]]});
    refused(&no_size.to_string(), &["inertia: not positive definite"]);
    no_size["closed_chain"]["plate"] = json!({"mass": 1.0, "inertia": [[1, 0], [0, 1]]});
    refused(&no_size.to_string(), &["inertia: expected 3 rows"]);
    refused(&with(&["closed_chain", "grasps"], json!([sample["grasps"][0]])), &["\"grasps\" must hold 2 poses"]);
    refused(
        &with(&["closed_chain", "grasps", "1", "quaternion"], json!([1.0, 1.0, 0.0, 0.0])),
        &["grasps", "norm", "is not 1"],
    );
    refused(&with(&["closed_chain", "baumgarte"], json!({"position": -1.0})), &["baumgarte.position"]);
    refused(&with(&["closed_chain", "baumgarte"], json!({"velocity": 1e300})), &["baumgarte.velocity"]);
    refused(&with(&["closed_chain", "typo"], json!(1)), &["typo"]);
    refused(&with(&["samples", "0", "q"], json!(q7)), &["sample 0", "expected 14 values, found 7"]);
    refused(&with(&["samples", "0", "plate", "velocity"], json!([0.0, 1.0])), &["plate.velocity", "expected 3"]);
    refused(&with(&["samples", "0", "plate", "quaternion"], json!([2.0, 0.0, 0.0, 0.0])), &["plate", "norm"]);
    refused(&with(&["samples", "0", "plate", "translation"], json!([1e300, 0.0, 0.0])), &["plate", "validity range"]);
    refused(
        &with(&["samples", "0", "plate", "angular_velocity"], json!([1e200, 0.0, 0.0])),
        &["sample 0", "closed_chain", "not finite"],
    );
    refused(&with(&["samples", "0", "tau"], json!(vec![1e308; 14])), &["sample 0", "aba_ddq", "not finite"]);
    // A plate needs a closed chain.
    refused(
        &json!({"samples": [{"q": q7, "plate": sample["plate"]}]}).to_string(),
        &["\"plate\" needs a \"closed_chain\""],
    );
}

#[test]
fn a_closed_chain_without_a_solution_keeps_the_batch_and_says_why() {
    // Two 2-joint arms cannot hold a plate in 6-D: 12 weld rows, 10 freedoms, the welds' Schur
    // complement is singular at every state. With a massless joint the arms' own mass matrices
    // are singular too. RNEA, M and g are answered all the same.
    let dir = common::TempDir::new("closed-singular");
    let grasps = json!([{"translation": [-0.3, 0, 0]}, {"translation": [0.3, 0, 0]}]);
    for (mass, needles) in
        [(2.0, ["Schur complement is singular", "pivot"]), (0.0, ["arm 1", "singular to working precision"])]
    {
        let path = dir.write("slider.urdf", &common::urdf::slider_arm(mass));
        let request = json!({"robot": path, "ee_frame": "tip",
            "closed_chain": {"plate": {"mass": 1.0, "size": [0.6, 0.1, 0.01]}, "grasps": grasps},
            "samples": [{"q": [0.3, 0.1, 0.2, 0.1]}, {"q": [0.1, 0.2, 0.3, 0.4], "v": [1, 0, 0, 1]}]});
        let r = accepted(&request.to_string());
        for result in r["results"].as_array().unwrap() {
            assert!(result["closed_chain"].is_null(), "{result}");
            let why = result["closed_chain_error"].as_str().unwrap();
            assert!(needles.iter().all(|n| why.contains(n)), "{why}");
            assert_eq!(common::matrix(&result["mass_matrix"]).shape(), (4, 4));
            assert_eq!(result["aba_error"].is_string(), mass == 0.0, "{result}");
        }
    }
}
