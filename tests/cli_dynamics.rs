//! `cdts dynamics` as a user runs it: Pinocchio's samples in, the same numbers out (1e-9).

mod common;

use serde_json::{json, Value};
use std::process::Command;

fn cdts_dynamics(stdin: &str) -> (i32, String, String) {
    let out = common::cli::run(&["dynamics"], stdin);
    (out.code, out.stdout, out.stderr)
}

#[test]
fn pinocchio_samples_round_trip() {
    let data = common::reference("pinocchio_dynamics.json");
    let samples: Vec<Value> = data["samples"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| json!({"q": s["q"], "v": s["v"], "a": s["a"], "tau": s["tau_in"]}))
        .collect();
    let (code, out, err) = cdts_dynamics(&json!({"robot": "panda", "samples": samples}).to_string());
    assert_eq!(code, 0, "{err}");
    let response: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(response["dof"], 7);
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
