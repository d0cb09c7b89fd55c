//! `cdts eval` at the edges: the validity range, the sign of a quaternion, exact numbers,
//! output failures, size limits, joint limits. Each test names the rule it holds.

use cdts_algebra::MotorChart;
mod common;

use cdts_algebra::{LogConvention, RigidMotion};
use cdts_cga::Motor;
use cdts_core::kinematics::Chain;
use cdts_core::robot::{panda, Pose};
use common::cli::{run, Output};
use serde_json::{json, Value};

const Q: [f64; 14] = [0.3, -0.6, 0.2, -2.1, 0.4, 1.7, -0.5, -0.4, 0.3, -0.7, -1.5, -0.2, 2.2, 1.1];

fn eval(request: &Value) -> Output {
    run(&["eval"], &request.to_string())
}

fn accepted(request: &Value) -> Value {
    let out = eval(request);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(out.stderr.is_empty(), "{}", out.stderr);
    serde_json::from_str(&out.stdout).expect("JSON")
}

fn refused_with(out: &Output, needle: &str) {
    assert_ne!(out.code, 0, "accepted");
    assert!(out.stdout.is_empty(), "{}", out.stdout);
    assert_eq!(out.stderr.lines().count(), 1, "{}", out.stderr);
    assert!(out.stderr.contains(needle), "'{needle}' not in {}", out.stderr);
}

/// No `null` anywhere: serde_json writes NaN and infinity as `null`.
fn has_null(v: &Value) -> bool {
    match v {
        Value::Null => true,
        Value::Array(a) => a.iter().any(has_null),
        Value::Object(o) => o.values().any(has_null),
        _ => false,
    }
}

fn two_bases(t1: [f64; 3], t2: [f64; 3]) -> Value {
    json!([{"translation": t1}, {"translation": t2}])
}

#[test]
fn results_are_finite_and_consistent_across_the_validity_range() {
    // The same workcell shifted by 10^k m: every number finite, the relative motor the same.
    let base = accepted(&json!({"bases": two_bases([0.0, 0.4, 0.0], [0.0, -0.4, 0.0]), "configurations": [Q]}));
    let tr0 = common::matrix(&base["results"][0]["Tr"]);
    for k in 0..=6 {
        let s = 10f64.powi(k);
        let r = accepted(&json!({"bases": two_bases([s, 0.4, 0.0], [s, -0.4, 0.0]), "configurations": [Q]}));
        assert!(!has_null(&r), "a null at 1e{k} m");
        let tr = common::matrix(&r["results"][0]["Tr"]);
        // Rounding at coordinates of size L is about 1e-16 L.
        assert!((&tr - &tr0).amax() < 1e-15 * s.max(1.0) * 100.0, "Tr at 1e{k} m: {}", (&tr - &tr0).amax());
    }
    // Beyond it, a clear refusal instead of an error that blames the motor (1e12) or a null (1e103).
    for t in [1.1e6, 1e12, 1e101, 1e103, 1e300] {
        let out = eval(&json!({"bases": two_bases([t, 0.0, 0.0], [t, 0.0, 0.0]), "configurations": [Q]}));
        refused_with(&out, "bases[0].translation");
        refused_with(&out, "outside the validity range of ±1e6 m");
    }
}

#[test]
fn a_quaternion_and_its_negative_give_the_same_answer() {
    let r = |w: f64, z: f64, sign: f64| json!([sign * w, 0.0, 0.0, sign * z]);
    let (c, s) = (0.3f64.cos(), 0.3f64.sin());
    let request = |q1: Value, q2: Value| {
        json!({"bases": [{"translation": [0.1, 0.45, 0.02], "quaternion": q1},
                         {"translation": [-0.05, -0.4, 0.1], "quaternion": q2}],
               "configurations": [Q]})
    };
    let plain = accepted(&request(json!([1, 0, 0, 0]), r(c, s, 1.0)));
    for (q1, q2) in [
        (json!([-1, 0, 0, 0]), r(c, s, 1.0)),
        (json!([1, 0, 0, 0]), r(c, s, -1.0)),
        (json!([-1, 0, 0, 0]), r(c, s, -1.0)),
    ] {
        let flipped = accepted(&request(q1.clone(), q2.clone()));
        let (a, b) = (&plain["results"][0], &flipped["results"][0]);
        for key in ["T1", "T2", "Tr", "Ta"] {
            assert!((common::matrix(&a[key]) - common::matrix(&b[key])).amax() < 1e-15, "{key} with {q1} {q2}");
        }
        let (pa, pb) = (common::numbers(&a["pointpair"]["value"]), common::numbers(&b["pointpair"]["value"]));
        assert!(pa.iter().zip(&pb).all(|(x, y)| (x - y).abs() < 1e-15), "point pair");
    }
}

#[test]
fn numbers_are_read_exactly() {
    // serde_json without float_roundtrip reads about one value in eight 1 ulp off; at a joint
    // angle of 1e15 rad (inside iris.urdf's limits) one ulp is 0.125 rad.
    let texts = ["-9.208142466715943", "1000000000000000.1", "1.0000000000000002", "0.30000000000000004"];
    for text in texts {
        let exact: f64 = text.parse().unwrap();
        let q: Vec<String> = (0..7).map(|k| if k == 6 { text.to_string() } else { "0.1".into() }).collect();
        let request = format!(r#"{{"bases": [{{"translation": [0, 0, 0]}}], "configurations": [[{}]]}}"#, q.join(","));
        let out = run(&["eval"], &request);
        assert_eq!(out.code, 0, "{}", out.stderr);
        let r: Value = serde_json::from_str(&out.stdout).unwrap();
        let chain = Chain::<Motor<f64>>::new(panda("panda_hand_tcp").unwrap(), &Pose::identity());
        let mut joints = [0.1; 7];
        joints[6] = exact;
        let expected = chain.forward(&joints).unwrap().to_homogeneous();
        let t1 = common::matrix(&r["results"][0]["T1"]);
        let t1 = nalgebra::Matrix4::from_fn(|i, j| t1[(i, j)]);
        assert_eq!(t1, expected, "{text}: T1 is not the one of the exact value");
    }
}

#[test]
fn output_failures_are_reported() {
    let request = json!({"configurations": [Q]}).to_string();
    for name in ["eval", "dynamics"] {
        let stdin = if name == "eval" {
            request.clone()
        } else {
            json!({"samples": [{"q": [0, 0, 0, 0, 0, 0, 0]}]}).to_string()
        };
        // A full disk.
        let full = std::process::Command::new("sh")
            .args(["-c", &format!("printf '%s' '{stdin}' | \"$0\" {name} > /dev/full"), env!("CARGO_BIN_EXE_cdts")])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&full.stderr);
        assert_ne!(full.status.code(), Some(0), "{name} > /dev/full");
        assert!(err.contains("cannot write the response") && err.lines().count() == 1, "{name}: {err}");
        // A closed standard output.
        let closed = std::process::Command::new("sh")
            .args(["-c", &format!("printf '%s' '{stdin}' | \"$0\" {name} >&-"), env!("CARGO_BIN_EXE_cdts")])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&closed.stderr);
        assert_ne!(closed.status.code(), Some(0), "{name} >&-");
        assert!(err.contains("standard output is closed"), "{name}: {err}");
    }
    // A user's /dev/null is not a closed stdout.
    let null = std::process::Command::new("sh")
        .args(["-c", "\"$0\" bench --millis 1 > /dev/null", env!("CARGO_BIN_EXE_cdts")])
        .output()
        .unwrap();
    assert!(null.status.success(), "{}", String::from_utf8_lossy(&null.stderr));
}

#[test]
fn unbounded_inputs_are_refused_quickly() {
    let started = std::time::Instant::now();
    let zero = std::process::Command::new(env!("CARGO_BIN_EXE_cdts"))
        .arg("eval")
        .stdin(std::fs::File::open("/dev/zero").unwrap())
        .output()
        .unwrap();
    assert!(!zero.status.success());
    assert!(String::from_utf8_lossy(&zero.stderr).contains("invalid request JSON"));
    // A URDF that never ends is read up to its limit, then refused.
    let out = eval(&json!({"robot": "/dev/zero", "ee_frame": "x", "configurations": []}));
    refused_with(&out, "larger than the limit of 67108864 bytes");
    // Not a timing claim: a bound that catches reading until memory runs out.
    assert!(started.elapsed() < std::time::Duration::from_secs(60));
    // The request limit itself, on a small one.
    let big = vec![b' '; 2000];
    assert!(cdts::batch::read_json::<Value>(&big[..], 1000).unwrap_err().to_string().contains("larger than the limit"));
    assert_eq!(cdts::batch::read_json::<Value>(&b"  [1, 2]  "[..], 1000).unwrap(), json!([1, 2]));
    // cdts bench cannot be asked to run for ever.
    let bench = run(&["bench", "--millis", "18446744073709551615"], "");
    assert_ne!(bench.code, 0);
    assert!(bench.stderr.contains("1..=60000"), "{}", bench.stderr);
}

#[test]
fn joints_outside_their_limits_are_evaluated_and_reported() {
    let mut q = Q;
    q[3] = 0.5; // the Panda's joint 4 lies in [-3.07, -0.07]
    q[13] = 4.0; // joint 7 of arm 2 in [-2.9, 2.9]
    let r = accepted(&json!({"configurations": [Q, q]}));
    assert!(r["results"][0].get("outside_limits").is_none());
    assert_eq!(r["results"][1]["outside_limits"], json!([3, 13]));
    assert!(r["results"][1]["T1"].is_array());
}

#[test]
fn the_response_is_written_as_it_is_computed_and_equals_the_library() {
    // A batch larger than any buffer: the streamed document is the library's response.
    let configurations: Vec<Vec<f64>> = (0..300).map(|k| Q.iter().map(|q| q + 0.001 * k as f64).collect()).collect();
    let request = json!({"algebra": "dq", "log": "screw", "configurations": configurations});
    let streamed = accepted(&request);
    let parsed: cdts::eval::Request = serde_json::from_value(request).unwrap();
    let library = cdts::eval::evaluate(&parsed, cdts::eval::Overrides::default()).unwrap();
    assert_eq!(streamed, serde_json::to_value(&library).unwrap());
    assert_eq!(library.log, LogConvention::Screw.name());
    assert_eq!(
        library.motor_basis,
        cdts_dq::DualQuaternion::<f64>::BASIS.iter().map(|s| s.to_string()).collect::<Vec<_>>()
    );
}

#[test]
fn requests_must_be_json_objects() {
    for text in ["[]", "  [\"cga\", null, null, null, null, null, [[0.1]]]", "3", "\"panda\""] {
        for name in ["eval", "dynamics"] {
            refused_with(&run(&[name], text), "expected a JSON object");
        }
    }
}

#[test]
fn an_empty_robot_says_it_has_no_links() {
    let dir = std::env::temp_dir().join(format!("cdts-empty-robot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("empty.urdf");
    std::fs::write(&path, r#"<robot name="empty"></robot>"#).unwrap();
    let request = json!({"robot": path.to_str().unwrap(), "ee_frame": "a", "configurations": [[]]});
    refused_with(&eval(&request), "the robot has no links");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn report_sizes_are_bounded_and_outputs_checked_first() {
    for args in [["compare", "--samples", "10000000"], ["tasks", "--samples", "100001"], ["algebra", "--samples", "0"]]
    {
        let out = run(&args, "");
        assert_eq!(out.code, 2, "{args:?}: {}", out.stderr);
        assert!(out.stderr.contains("not in 1..=100000"), "{args:?}: {}", out.stderr);
    }
    // --out through a file: refused at once, before any measuring (which takes seconds).
    let file = std::env::temp_dir().join(format!("cdts-compare-out-{}", std::process::id()));
    std::fs::write(&file, "").unwrap();
    let out = run(&["compare", "--out", file.join("sub").to_str().unwrap()], "");
    // One line: no kernel was measured (each prints its progress line first).
    refused_with(&out, "cannot create");
    let _ = std::fs::remove_file(&file);
}
