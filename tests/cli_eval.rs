//! `cdts eval` as a user runs it: the binary, a JSON request on stdin, the response on stdout.

mod common;

use cdts_algebra::{Isomorphism, LogConvention, RigidMotion};
use cdts_cga::Motor;
use cdts_core::kinematics::Chain;
use cdts_core::robot::{panda, Pose};
use cdts_core::space::DualArm;
use cdts_dq::DualQuaternion;
use common::cli::Output;
use nalgebra::{SVector, UnitQuaternion, Vector3};
use serde_json::{json, Value};

type Dq = DualQuaternion<f64>;
type Cga = Motor<f64>;

fn cdts_eval(args: &[&str], stdin: &str) -> Output {
    let args: Vec<&str> = std::iter::once("eval").chain(args.iter().copied()).collect();
    common::cli::run(&args, stdin)
}

fn ok(args: &[&str], request: &Value) -> Value {
    let out = cdts_eval(args, &request.to_string());
    assert_eq!(out.code, 0, "stderr: {}", out.stderr);
    assert!(out.stderr.is_empty(), "{}", out.stderr);
    serde_json::from_str(&out.stdout).expect("response is JSON")
}

/// Bad input: exit code non-zero, nothing on stdout, one line on stderr that mentions `needle`.
fn refused(args: &[&str], stdin: &str, needle: &str) {
    let out = cdts_eval(args, stdin);
    assert_ne!(out.code, 0, "accepted: {stdin}");
    assert!(out.stdout.is_empty(), "stdout not empty for {stdin}: {}", out.stdout);
    assert_eq!(out.stderr.lines().count(), 1, "{}", out.stderr);
    assert!(out.stderr.starts_with("cdts eval: "), "{}", out.stderr);
    assert!(out.stderr.contains(needle), "'{needle}' not in: {}", out.stderr);
}

const Q1: [f64; 7] = [0.3, -0.6, 0.2, -2.1, 0.4, 1.7, -0.5];
const Q2: [f64; 7] = [-0.4, 0.3, -0.7, -1.5, -0.2, 2.2, 1.1];

fn configuration(shift: f64) -> Vec<f64> {
    Q1.iter().chain(Q2.iter()).map(|q| q + shift).collect()
}

fn bases() -> Value {
    let r = UnitQuaternion::from_scaled_axis(Vector3::new(0.1, -0.2, 0.9));
    json!([
        {"translation": [0.1, 0.45, 0.02], "quaternion": [1.0, 0.0, 0.0, 0.0]},
        {"translation": [-0.05, -0.4, 0.1], "quaternion": [r.w, r.i, r.j, r.k]}
    ])
}

fn request(algebra: &str, log: &str) -> Value {
    json!({"algebra": algebra, "log": log, "robot": "panda", "ee_frame": "panda_hand_tcp", "bases": bases(),
           "configurations": [configuration(0.0), configuration(0.1), configuration(-0.2)]})
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

fn motor(v: &Value) -> SVector<f64, 8> {
    SVector::from_iterator(common::numbers(v))
}

#[test]
fn round_trip_matches_the_library_and_the_algebras_agree() {
    for log in ["decoupled", "screw"] {
        let cga = ok(&[], &request("cga", log));
        let dq = ok(&[], &request("dq", log));
        assert_eq!(cga["algebra"], "cga");
        assert_eq!(dq["algebra"], "dq");
        assert_eq!(cga["log"], log);
        assert_eq!(cga["motor_basis"], json!(Cga::BASIS));
        assert_eq!(dq["motor_basis"], json!(Dq::BASIS));

        // The library, on the same arms.
        let convention = cdts_eval_convention(log);
        let b: Vec<Pose> = bases()
            .as_array()
            .unwrap()
            .iter()
            .map(|b| {
                let t = common::numbers(&b["translation"]);
                let q = common::numbers(&b["quaternion"]);
                Pose {
                    translation: Vector3::new(t[0], t[1], t[2]),
                    rotation: UnitQuaternion::new_normalize(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3])),
                }
            })
            .collect();
        let model = panda("panda_hand_tcp").unwrap();
        let arms = DualArm::<Cga>::new(Chain::new(model.clone(), &b[0]), Chain::new(model, &b[1]), convention);
        let mut s = arms.state();

        let results = cga["results"].as_array().unwrap();
        assert_eq!(results.len(), 3);
        for (k, (rc, rd)) in results.iter().zip(dq["results"].as_array().unwrap()).enumerate() {
            arms.evaluate(&configuration([0.0, 0.1, -0.2][k]), &mut s).unwrap();
            assert!((motor(&rc["Ma"]) - s.absolute.coefficients()).amax() < 1e-15);
            assert!((common::matrix(&rc["Ja"]) - &s.absolute_jacobian).amax() < 1e-15);
            for key in ["M1", "M2", "Mr", "Ma"] {
                let mapped = Isomorphism::<Cga, Dq>::map_coefficients(&motor(&rc[key]));
                assert!(common::pose_distance(&mapped, &motor(&rd[key])) < 1e-12, "{log} {key}");
            }
            for (key, cols) in [("J1", 7), ("J2", 7), ("Jr", 14), ("Ja", 14)] {
                let (jc, jd) = (common::matrix(&rc[key]), common::matrix(&rd[key]));
                assert_eq!((jc.nrows(), jc.ncols()), (8, cols), "{key}");
                let mapped = Isomorphism::<Cga, Dq>::matrix() * &jc;
                let err = (&mapped - &jd).amax().min((&mapped + &jd).amax());
                assert!(err < 1e-12, "{log} {key}: {err}");
            }
            for key in ["T1", "T2", "Tr", "Ta"] {
                let (tc, td) = (common::matrix(&rc[key]), common::matrix(&rd[key]));
                assert_eq!((tc.nrows(), tc.ncols()), (4, 4));
                assert!((&tc - &td).amax() < 1e-12, "{log} {key}");
            }
        }
    }
}

fn cdts_eval_convention(log: &str) -> LogConvention {
    LogConvention::ALL.into_iter().find(|c| c.name() == log).unwrap()
}

#[test]
fn defaults_and_overrides() {
    // Only configurations: CGA, decoupled, the built-in two-Panda workcell.
    let r = ok(&[], &json!({"configurations": [configuration(0.0)]}));
    assert_eq!((r["algebra"].as_str(), r["log"].as_str()), (Some("cga"), Some("decoupled")));
    assert!(r["results"][0]["Ja"].is_array());
    // Flags override the request.
    let r = ok(&["--algebra", "dq", "--log", "screw"], &request("cga", "decoupled"));
    assert_eq!((r["algebra"].as_str(), r["log"].as_str()), (Some("dq"), Some("screw")));
    assert_eq!(r["motor_basis"], json!(Dq::BASIS));
}

#[test]
fn one_arm_returns_arm_one_only() {
    let req = json!({"algebra": "dq", "ee_frame": "panda_link8",
                     "bases": [{"translation": [0.0413, 0.0, 0.0], "quaternion": [1, 0, 0, 0]}],
                     "configurations": [Q1]});
    let r = ok(&[], &req);
    let result = r["results"][0].as_object().unwrap();
    let mut keys: Vec<&str> = result.keys().map(|k| k.as_str()).collect();
    keys.sort();
    assert_eq!(keys, ["J1", "M1", "T1"]);
    let chain = Chain::<Dq>::new(
        panda("panda_link8").unwrap(),
        &Pose { translation: Vector3::new(0.0413, 0.0, 0.0), ..Pose::identity() },
    );
    let m = chain.forward(&Q1).unwrap();
    assert!((motor(&result["M1"]) - m.coefficients()).amax() < 1e-15);
}

#[test]
fn urdf_file_robot() {
    let dir = std::env::temp_dir().join(format!("cdts-eval-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("panda.urdf");
    std::fs::write(&path, cdts_core::robot::PANDA_URDF).unwrap();
    let path = path.to_str().unwrap();
    let from_file = ok(&[], &json!({"robot": path, "ee_frame": "panda_hand", "configurations": [configuration(0.0)]}));
    let built_in =
        ok(&[], &json!({"robot": "panda", "ee_frame": "panda_hand", "configurations": [configuration(0.0)]}));
    assert_eq!(from_file["results"], built_in["results"]);
    // A URDF file needs its end-effector frame.
    refused(&[], &json!({"robot": path, "configurations": [configuration(0.0)]}).to_string(), "ee_frame");
    std::fs::write(dir.join("broken.urdf"), "<robot name='x'><link name='a'/>").unwrap();
    let broken = dir.join("broken.urdf");
    refused(
        &[],
        &json!({"robot": broken.to_str().unwrap(), "ee_frame": "a", "configurations": [[]]}).to_string(),
        "malformed URDF",
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_input_is_refused_with_a_message() {
    let good = configuration(0.0);
    let with = |key: &str, value: Value| {
        let mut r = request("cga", "decoupled");
        r[key] = value;
        r.to_string()
    };
    refused(&[], "{not json", "invalid request JSON");
    refused(&[], "", "invalid request JSON");
    refused(&[], "{}", "configurations");
    refused(&[], &json!({"configurations": [good], "typo": 1}).to_string(), "typo");
    refused(&[], &with("algebra", json!("sta")), "unknown algebra 'sta'");
    refused(&[], &with("log", json!("cayley")), "unknown log convention");
    // Wrong lengths.
    refused(
        &[],
        &with("configurations", json!([good, good[..13]])),
        "configuration 1: expected 14 joint values, found 13",
    );
    refused(&[], &with("bases", json!([])), "1 to 16 poses");
    refused(&[], &with("bases", json!(vec![bases()[0].clone(); 17])), "1 to 16 poses");
    refused(
        &[],
        &with("bases", json!([{"translation": [0, 0], "quaternion": [1, 0, 0, 0]}])),
        "bases[0].translation: expected 3 numbers, got 2",
    );
    refused(
        &[],
        &with("bases", json!([{"translation": [0, 0, 0, 1], "quaternion": [1, 0, 0, 0]}])),
        "bases[0].translation: expected 3 numbers, got 4",
    );
    // Non-finite numbers: JSON has no NaN; an overflowing literal is refused by the parser.
    refused(&[], &with("configurations", json!([good])).replace("0.3,", "1e999,"), "invalid request JSON");
    refused(&[], &with("configurations", json!([good])).replace("0.3,", "NaN,"), "invalid request JSON");
    // Unknown frame and robot file.
    refused(&[], &with("ee_frame", json!("panda_link9")), "unknown frame 'panda_link9'");
    refused(&[], &with("robot", json!("/no/such/robot.urdf")), "cannot read URDF");
    // Non-unit quaternions, their norms computed without overflow or underflow.
    let quaternion = |q: Value| with("bases", json!([{"translation": [0, 0, 0], "quaternion": q}]));
    refused(&[], &quaternion(json!([1, 0.1, 0, 0])), "quaternion: norm 1.004987562112089 is not 1");
    refused(&[], &quaternion(json!([0, 0, 0, 0])), "quaternion: norm 0 is not 1");
    refused(&[], &quaternion(json!([1e155, 0, 0, 0])), "quaternion: norm 1e155 is not 1");
    refused(&[], &quaternion(json!([1e-300, 0, 0, 0])), "quaternion: norm 1e-300 is not 1");
    // An invalid field is an error even where a flag overrides it.
    refused(&["--algebra", "dq"], &with("algebra", json!("nonsense")), "unknown algebra 'nonsense'");
    refused(&["--log", "screw"], &with("log", json!("nonsense")), "unknown log convention 'nonsense'");
    // A bad flag.
    let out = cdts_eval(&["--algebra", "sta"], &request("cga", "decoupled").to_string());
    assert_ne!(out.code, 0);
    assert!(out.stdout.is_empty());
}

#[test]
fn a_batch_is_all_or_nothing() {
    // Configuration 1 of a prismatic chain is outside the validity range: nothing is written,
    // though configuration 0 was fine.
    let dir = common::TempDir::new("all-or-nothing");
    let path = dir.write("slider.urdf", &common::urdf::slider_arm(1.0));
    let req = json!({"robot": path, "ee_frame": "tip", "bases": [{"translation": [0, 0, 0]}],
                     "configurations": [[0.1, 0.2], [0.1, 2e6]]});
    refused(&[], &req.to_string(), "configuration 1: joint 1 (prismatic) at 2e6 m is outside the validity range");
    let req = json!({"robot": path, "ee_frame": "tip", "bases": [{"translation": [0, 0, 0]}],
                     "configurations": [[0.1, 0.2], [0.1, 1e6]]});
    assert_eq!(ok(&[], &req)["results"].as_array().unwrap().len(), 2);
}

#[test]
fn point_pair_for_cga_only() {
    let cga = ok(&[], &request("cga", "decoupled"));
    let dq = ok(&[], &request("dq", "decoupled"));
    for (rc, rd) in cga["results"].as_array().unwrap().iter().zip(dq["results"].as_array().unwrap()) {
        assert!(rd.get("pointpair").is_none());
        let pp = &rc["pointpair"];
        assert_eq!(pp["basis"], json!(["e01", "e02", "e12", "e03", "e13", "e23", "e0i", "e1i", "e2i", "e3i"]));
        let (t1, t2) = (common::matrix(&rc["T1"]), common::matrix(&rc["T2"]));
        let x1 = Vector3::new(t1[(0, 3)], t1[(1, 3)], t1[(2, 3)]);
        let x2 = Vector3::new(t2[(0, 3)], t2[(1, 3)], t2[(2, 3)]);
        let expected = cdts_cga::PointPair::from_points(&x1, &x2);
        let value = common::numbers(&pp["value"]);
        assert!(value.iter().zip(expected.c).all(|(a, b)| (a - b).abs() < 1e-12));
        assert!((pp["distance"].as_f64().unwrap() - (x1 - x2).norm()).abs() < 1e-12);
        assert_eq!(pp["degenerate"], json!(false));
        let j = common::matrix(&pp["jacobian"]);
        assert_eq!((j.nrows(), j.ncols()), (10, 14));
    }
    // Coincident end effectors: flagged, finite, no error.
    let q: Vec<f64> = Q1.iter().chain(Q1.iter()).copied().collect();
    let same = json!({"bases": [{"translation": [0, 0, 0]}, {"translation": [0, 0, 0]}], "configurations": [q]});
    let r = ok(&[], &same);
    assert_eq!(r["results"][0]["pointpair"]["degenerate"], json!(true));
    assert!(r["results"][0]["pointpair"]["distance"].as_f64().unwrap() < 1e-9);
}

/// Every number of two responses, flattened in order.
fn numbers_of(v: &Value, out: &mut Vec<f64>) {
    match v {
        Value::Number(n) => out.push(n.as_f64().unwrap()),
        Value::Array(a) => a.iter().for_each(|x| numbers_of(x, out)),
        Value::Object(o) => o.values().for_each(|x| numbers_of(x, out)),
        _ => {}
    }
}

#[test]
fn the_native_backend_answers_and_agrees_with_the_canonical_one() {
    for (algebra, log) in [
        ("cga", "decoupled"),
        ("cga", "screw"),
        ("dq", "decoupled"),
        ("dq", "screw"),
        ("pga", "decoupled"),
        ("pga", "screw"),
    ] {
        // Native is the default; canonical is asked for, by the field or the flag.
        let native = ok(&[], &request(algebra, log));
        let mut canonical_request = request(algebra, log);
        canonical_request["backend"] = json!("canonical");
        let canonical = ok(&[], &canonical_request);
        assert_eq!(canonical["backend"], "canonical");
        assert_eq!(native["backend"], "native");
        assert_eq!(ok(&["--backend", "canonical"], &request(algebra, log)), canonical, "the flag and the field agree");
        let (mut a, mut b) = (vec![], vec![]);
        numbers_of(&native["results"], &mut a);
        numbers_of(&canonical["results"], &mut b);
        assert_eq!(a.len(), b.len());
        let worst = a.iter().zip(&b).map(|(x, y)| (x - y).abs() / (1.0 + y.abs())).fold(0.0, f64::max);
        assert!(worst < 1e-12, "{algebra} {log}: native and canonical differ by {worst:e}");
        assert!(a != b, "{algebra} {log}: the two backends returned the same bits (one computation?)");
    }
    assert_ne!(cdts_eval(&["--backend", "fast"], "{}").code, 0);
    let mut bad = request("cga", "decoupled");
    bad["backend"] = json!("fast");
    refused(&[], &bad.to_string(), "unknown backend \"fast\"");
}

#[test]
fn pga_answers_the_same_poses_as_dq() {
    // The homogeneous matrices (no basis, no sign) of PGA, by its own products, exp and log, are
    // DQ's.
    for log in ["decoupled", "screw"] {
        let mut pga = request("pga", log);
        pga["backend"] = json!("native");
        let (pga, dq) = (ok(&[], &pga), ok(&[], &request("dq", log)));
        assert_eq!(pga["motor_basis"], json!(cdts_pga::Motor::<f64>::BASIS));
        for (a, b) in pga["results"].as_array().unwrap().iter().zip(dq["results"].as_array().unwrap()) {
            for key in ["T1", "T2", "Tr", "Ta"] {
                let (x, y) = (common::matrix(&a[key]), common::matrix(&b[key]));
                assert!((x - y).amax() < 1e-12, "{log} {key}");
            }
            assert!(a.get("pointpair").is_none(), "PGA has no point pair");
        }
    }
}

#[test]
fn three_or_more_bases_give_every_arm_the_mean_and_the_cooperative_primitive() {
    let ring = json!([
        {"translation": [0.75, 0.0, 0.0], "quaternion": [0.0, 0.0, 0.0, 1.0]},
        {"translation": [-0.375, 0.65, 0.0], "quaternion": [0.5, 0.0, 0.0, -0.8660254037844386]},
        {"translation": [-0.375, -0.65, 0.0], "quaternion": [0.5, 0.0, 0.0, 0.8660254037844386]},
    ]);
    let q: Vec<f64> = (0..3).flat_map(|k| configuration(0.1 * k as f64)[..7].to_vec()).collect();
    for algebra in ["cga", "dq", "pga"] {
        let r = ok(&[], &json!({"algebra": algebra, "bases": ring, "configurations": [q]}));
        let result = &r["results"][0];
        let arms = result["arms"].as_array().unwrap();
        assert_eq!(arms.len(), 3);
        assert_eq!(result["mean"]["J"][0].as_array().unwrap().len(), 21);
        assert_eq!(result["M1"], arms[0]["M"]);
        // Each arm as a one-arm request at its base gives the same motor.
        for (k, arm) in arms.iter().enumerate() {
            let one =
                ok(&[], &json!({"algebra": algebra, "bases": [ring[k]], "configurations": [q[7 * k..7 * k + 7]]}));
            assert_eq!(one["results"][0]["M1"], arm["M"], "{algebra} arm {k}");
        }
        // The cooperative circle in CGA only; two bases keep the two-arm schema.
        assert_eq!(result["primitive"].is_object(), algebra == "cga", "{algebra}");
        assert_eq!(result["similarity"].is_object(), algebra == "cga", "{algebra}");
        if algebra == "cga" {
            assert_eq!(result["primitive"]["value"].as_array().unwrap().len(), 10);
            assert_eq!(result["primitive"]["degenerate"], false);
            // The similarity: seven coordinates, 7 x 21, its centre the circle's through the end
            // effectors (the homogeneous matrices' translations), its μ half the log radius.
            let v = &result["similarity"];
            assert_eq!(v["basis"].as_array().unwrap().len(), 7);
            assert_eq!(v["value"].as_array().unwrap().len(), 7);
            assert_eq!(v["jacobian"].as_array().unwrap().len(), 7);
            assert_eq!(v["jacobian"][0].as_array().unwrap().len(), 21);
            let p: Vec<nalgebra::Vector3<f64>> = arms
                .iter()
                .map(|a| nalgebra::Vector3::new(num(&a["T"][0][3]), num(&a["T"][1][3]), num(&a["T"][2][3])))
                .collect();
            let center = nalgebra::Vector3::new(num(&v["center"][0]), num(&v["center"][1]), num(&v["center"][2]));
            let radius = num(&v["radius"]);
            for x in &p {
                assert!(((x - center).norm() - radius).abs() < 1e-12, "{x} {center} {radius}");
            }
            assert!((num(&v["value"][6]) - 0.5 * radius.ln()).abs() < 1e-15);
        }
    }
    // Collinear end effectors (three bases in a row, one configuration): the primitive is a line,
    // the similarity absent with the reason.
    let row = json!([
        {"translation": [0.0, 0.0, 0.0]}, {"translation": [0.5, 0.0, 0.0]}, {"translation": [1.0, 0.0, 0.0]},
    ]);
    let same: Vec<f64> = (0..3).flat_map(|_| configuration(0.0)[..7].to_vec()).collect();
    let r = ok(&[], &json!({"algebra": "cga", "bases": row, "configurations": [same]}));
    assert!(r["results"][0]["primitive"].is_object() && r["results"][0].get("similarity").is_none());
    assert!(r["results"][0]["similarity_error"].as_str().unwrap().contains("collinear"));
    let two = ok(&[], &request("cga", "decoupled"));
    assert!(two["results"][0].get("arms").is_none() && two["results"][0]["Mr"].is_array());
}

/// `"velocities"`: the response adds `J1_dot`, `J2_dot`, `Jr_dot`, `Ja_dot` (and the point pair's
/// `jacobian_dot` in CGA), equal to the library's `DualArm::rates`; one arm adds `J1_dot` only.
#[test]
fn velocities_add_the_jacobians_time_derivatives() {
    let q = configuration(0.0);
    let dq: Vec<f64> = (0..14).map(|k| 0.2 * (k as f64).cos()).collect();
    for algebra in ["cga", "dq", "pga"] {
        let mut r = request(algebra, "screw");
        r["velocities"] = json!([dq.clone(), dq.clone(), dq.clone()]);
        let out = ok(&[], &r);
        let result = &out["results"][0];
        for key in ["J1_dot", "J2_dot", "Jr_dot", "Ja_dot"] {
            assert!(result[key].is_array(), "{algebra}: {key} missing");
        }
        assert_eq!(result["pointpair"]["jacobian_dot"].is_array(), algebra == "cga", "{algebra}");
        if algebra == "dq" {
            let model = panda("panda_hand_tcp").unwrap();
            let b = bases();
            let pose = |k: usize| {
                let t: Vec<f64> = b[k]["translation"].as_array().unwrap().iter().map(num).collect();
                let q: Vec<f64> = b[k]["quaternion"].as_array().unwrap().iter().map(num).collect();
                Pose {
                    rotation: UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3])),
                    translation: Vector3::new(t[0], t[1], t[2]),
                }
            };
            let arms = DualArm::<Dq>::new(
                Chain::new(model.clone(), &pose(0)),
                Chain::new(model, &pose(1)),
                LogConvention::Screw,
            );
            let rates = arms.rates();
            let mut s = rates.state();
            rates.evaluate(&q, &dq, &mut s).unwrap();
            for (row, expected) in result["Ja_dot"].as_array().unwrap().iter().zip(s.absolute.1.row_iter()) {
                for (x, y) in row.as_array().unwrap().iter().zip(expected.iter()) {
                    assert_eq!(num(x), *y);
                }
            }
        }
    }
    let (v7, z14, z13) = (vec![0.1; 7], vec![0.0; 14], vec![0.0; 13]);
    let one = json!({"algebra": "dq", "bases": [bases()[0].clone()], "configurations": [Q1], "velocities": [v7]});
    let out = ok(&[], &one);
    assert!(out["results"][0]["J1_dot"].is_array() && out["results"][0].get("Jr_dot").is_none());
    let mut bad = request("dq", "decoupled");
    bad["velocities"] = json!([z14.clone(), z13, z14]);
    refused(&[], &bad.to_string(), "velocities[1] has 13 values");
    bad["velocities"] = json!([]);
    refused(&[], &bad.to_string(), "one velocity per configuration");
}

#[test]
fn each_arm_its_own_robot() {
    let bimanual = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/bimanual.urdf");
    let b = bases();
    let q: Vec<f64> = Q1.iter().copied().chain([0.2, 0.3, -0.04, 0.5]).collect();
    let arms = json!([{"robot": "panda", "base": b[0]}, {"robot": bimanual, "ee_frame": "right_tool", "base": b[1]}]);
    for algebra in ["dq", "cga", "pga"] {
        let response = ok(&[], &json!({"algebra": algebra, "arms": arms, "configurations": [q]}));
        let r = &response["results"][0];
        assert_eq!(common::matrix(&r["Jr"]).shape(), (8, 11), "{algebra}");
        assert_eq!(common::matrix(&r["J2"]).shape(), (8, 4));
        if algebra != "dq" {
            continue;
        }
        let pose = |v: &Value| {
            let (t, w) = (common::numbers(&v["translation"]), common::numbers(&v["quaternion"]));
            Pose {
                translation: Vector3::new(t[0], t[1], t[2]),
                rotation: UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w[0], w[1], w[2], w[3])),
            }
        };
        let right = cdts_core::robot::ArmModel::from_urdf_file(std::path::Path::new(bimanual), "right_tool").unwrap();
        let library = DualArm::<Dq>::new(
            Chain::new(panda("panda_hand_tcp").unwrap(), &pose(&b[0])),
            Chain::new(right, &pose(&b[1])),
            LogConvention::Decoupled,
        );
        let mut s = library.state();
        library.evaluate(&q, &mut s).unwrap();
        assert!((motor(&r["Mr"]) - s.relative.coefficients()).amax() < 1e-15);
        assert!((motor(&r["Ma"]) - s.absolute.coefficients()).amax() < 1e-15);
        assert!((common::matrix(&r["Jr"]) - &s.relative_jacobian).amax() < 1e-15);
        assert!((common::matrix(&r["Ja"]) - &s.absolute_jacobian).amax() < 1e-15);
    }
    // Three arms of two robots: the mean motor over 7 + 4 + 7 joints.
    let three = json!([{"robot": "panda", "base": b[0]}, {"robot": bimanual, "ee_frame": "left_tool"}, {"base": b[1]}]);
    let q3: Vec<f64> = q.iter().copied().chain(Q2).collect();
    let response = ok(&[], &json!({"arms": three, "configurations": [q3]}));
    let r = &response["results"][0];
    assert_eq!(r["arms"].as_array().unwrap().len(), 3);
    assert_eq!(common::matrix(&r["mean"]["J"]).shape(), (8, 18));
    let config = json!([q]).to_string();
    for (arms, needle) in [
        (json!([{"robot": bimanual}]), "arms[0]: \"ee_frame\" is required"),
        (json!([{"base": {"quaternion": [2, 0, 0, 0]}}]), "arms[0].base.quaternion: norm"),
        (json!([{"robot": "/no/such.urdf", "ee_frame": "x"}]), "arms[0].robot: cannot read URDF"),
        (json!([]), "\"arms\" must hold 1 to 16 arms"),
    ] {
        refused(&[], &format!("{{\"arms\": {arms}, \"configurations\": {config}}}"), needle);
    }
    refused(&[], &format!("{{\"arms\": {arms}, \"robot\": \"panda\", \"configurations\": {config}}}"), "leave out");
}
