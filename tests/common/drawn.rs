//! What the experiments draw, checked against where things are: shared by the experiment tests.

use cdts::experiments::Experiment;
use cdts_algebra::{Native, RigidMotion as _};
use cdts_core::kinematics::Chain;
use cdts_core::robot::{panda, Pose};
use cdts_core::workcell::{default_bases, DEFAULT_EE_FRAME};
use cdts_dq::DualQuaternion;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use serde_json::Value;

/// Pandas at `bases`, by the native dual-quaternion kinematics.
fn pandas(bases: &[Pose]) -> Vec<Chain<DualQuaternion<f64>, Native>> {
    let model = panda(DEFAULT_EE_FRAME).unwrap();
    bases.iter().map(|base| Chain::new(model.clone(), base)).collect()
}

/// The end effectors of `chains` at `q` (7 joints each).
fn end_effectors(chains: &[Chain<DualQuaternion<f64>, Native>], q: &[f64]) -> Vec<Vector3<f64>> {
    chains
        .iter()
        .enumerate()
        .map(|(k, chain)| {
            let mut s = chain.state();
            chain.evaluate(&q[7 * k..7 * k + 7], &mut s).unwrap();
            s.ee.translation()
        })
        .collect()
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

/// A scene's configurations: `(at, q)`, `at` the iteration or the time.
type Configurations = Vec<(f64, Vec<f64>)>;

/// Every scene of `e`'s page by name, with the configurations its frames are drawn from.
fn configurations(e: &Experiment) -> Vec<(String, Configurations)> {
    let mut out = Vec::new();
    for s in &e.solves {
        let at = s.iterates.iter().enumerate().map(|(k, q)| (k as f64, q.clone())).collect();
        out.push((format!("{} ({})", s.variant, s.algebra), at));
    }
    for s in &e.series {
        out.push((format!("{} plant ({})", s.plant, s.algebra), s.time.iter().copied().zip(s.q.clone()).collect()));
    }
    for m in e.extra.get("multi_solves").and_then(Value::as_array).into_iter().flatten() {
        let at = m["iterates"].as_array().unwrap().iter().enumerate().map(|(k, q)| (k as f64, numbers(q))).collect();
        out.push((format!("{} ({})", m["residual"].as_str().unwrap(), m["algebra"].as_str().unwrap()), at));
    }
    for r in e.extra.get("runs").and_then(Value::as_array).into_iter().flatten() {
        let with = if r["vfi"].as_bool().unwrap() { "with" } else { "without" };
        let at = numbers(&r["time"]).into_iter().zip(r["q"].as_array().unwrap().iter().map(numbers)).collect();
        out.push((format!("{} {with} VFIs", r["algebra"].as_str().unwrap()), at));
    }
    out
}

/// The bases of `e`'s arms: its JSON's `workcell`, or the two default bases.
fn drawn_bases(e: &Experiment) -> Vec<Pose> {
    let Some(bases) = e.extra.get("workcell").and_then(|w| w["bases"].as_array()) else {
        return default_bases().to_vec();
    };
    bases
        .iter()
        .map(|b| {
            let (t, q) = (numbers(&b["translation"]), numbers(&b["quaternion"]));
            Pose {
                translation: Vector3::new(t[0], t[1], t[2]),
                rotation: UnitQuaternion::from_quaternion(Quaternion::new(q[0], q[1], q[2], q[3])),
            }
        })
        .collect()
}

/// Every arm drawn (the page's frames and the figure's chains) starts at its base, wherever the
/// base is mounted, with the first joint where the model puts it; the solves' chains end at the
/// end effectors their records give. Points are drawn to 0.1 mm.
pub fn check_drawn_geometry(e: &Experiment) {
    let bases = drawn_bases(e);
    let chains = pandas(&bases);
    let first_joint = panda(DEFAULT_EE_FRAME).unwrap().joints[0].placement.translation;
    let near = |a: [f64; 3], b: Vector3<f64>, what: &str| {
        let d = (Vector3::from(a) - b).norm();
        assert!(d < 2e-4, "{}: {what}: drawn at {a:?}, is at {b:?} ({d} m)", e.name);
    };
    let check_arm = |arm: &[[f64; 3]], k: usize, what: &str| {
        near(arm[0], bases[k].translation, &format!("{what}, arm {} base", k + 1));
        near(arm[1], bases[k].translation + bases[k].rotation * first_joint, &format!("{what}, arm {} joint 1", k + 1));
    };
    let view = e.view.as_ref().unwrap_or_else(|| panic!("{}: no view", e.name));
    let configurations = configurations(e);
    for scene in &view.scenes {
        let (_, at) = configurations
            .iter()
            .find(|(name, _)| *name == scene.name)
            .unwrap_or_else(|| panic!("{}: no configurations for the scene {}", e.name, scene.name));
        for (i, frame) in scene.frames.iter().enumerate() {
            assert_eq!(frame.arms.len(), bases.len(), "{}: {}", e.name, scene.name);
            let (_, q) = at
                .iter()
                .find(|(t, _)| (t - frame.at).abs() < 1e-9)
                .unwrap_or_else(|| panic!("{}: {} frame {i} at {} has no configuration", e.name, scene.name, frame.at));
            let ends = end_effectors(&chains, q);
            for (k, arm) in frame.arms.iter().enumerate() {
                check_arm(arm, k, &format!("{} frame {i}", scene.name));
                near(*arm.last().unwrap(), ends[k], &format!("{} frame {i}, arm {} end effector", scene.name, k + 1));
            }
        }
    }
    let p = |v: &Vector3<f64>| [v.x, v.y, v.z];
    for s in &e.solves {
        for (chains, ends, what) in [(&s.chains[0], &s.ee_initial, "initial"), (&s.chains[1], &s.ee_final, "final")] {
            for k in 0..2 {
                check_arm(&chains[k].iter().map(p).collect::<Vec<_>>(), k, &format!("{} {what}", s.variant));
                let end = chains[k].last().unwrap();
                near(
                    p(end),
                    Vector3::from(ends[k].position),
                    &format!("{} {what} arm {} end effector", s.variant, k + 1),
                );
            }
        }
        // The page's first and last frames are the solve's ends.
        let scene = view.scenes.iter().find(|c| c.name == format!("{} ({})", s.variant, s.algebra)).unwrap();
        let (first, last) = (&scene.frames[0], scene.frames.last().unwrap());
        for k in 0..2 {
            near(
                *first.arms[k].last().unwrap(),
                Vector3::from(s.ee_initial[k].position),
                "page, first frame end effector",
            );
            near(*last.arms[k].last().unwrap(), Vector3::from(s.ee_final[k].position), "page, last frame end effector");
        }
    }
}
