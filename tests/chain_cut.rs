//! Chains cut from one URDF below a shared joint (a bimanual robot's torso): the joints above
//! the cut are held at a stated value and folded into the first placement, so that the cut
//! chain is the full chain with those joints fixed, and every refusal names what is wrong.

use cdts_algebra::RigidMotion;
use cdts_core::kinematics::Chain;
use cdts_core::robot::{ArmModel, ChainCut, LockedJoint, Pose};
use cdts_dq::DualQuaternion;

const BIMANUAL: &str = include_str!("data/bimanual.urdf");

fn cut(ee: &str, root: Option<&str>, locked: &[(&str, f64)]) -> Result<(ArmModel, Vec<LockedJoint>), String> {
    let cut =
        ChainCut { root: root.map(str::to_string), locked: locked.iter().map(|(n, v)| (n.to_string(), *v)).collect() };
    ArmModel::cut_from_urdf_str(BIMANUAL, ee, &cut).map_err(|e| e.to_string())
}

#[test]
fn a_cut_chain_is_the_full_chain_with_the_torso_held() {
    for (ee, torso) in [("left_tool", 0.0), ("left_tool", 0.7), ("right_tool", -1.3)] {
        let full = ArmModel::from_urdf_str(BIMANUAL, ee).unwrap();
        let (arm, locked) = cut(ee, Some("torso"), &[("torso_joint", torso)]).unwrap();
        assert_eq!(locked, vec![LockedJoint { name: "torso_joint".into(), value: torso }]);
        assert_eq!(full.dof(), 4);
        assert_eq!(arm.dof(), 3);
        assert_eq!(
            arm.joints.iter().map(|j| &j.name).collect::<Vec<_>>(),
            full.joints[1..].iter().map(|j| &j.name).collect::<Vec<_>>()
        );
        let base = Pose::from_xyz_rpy([0.3, -0.2, 0.1], [0.1, 0.2, 0.3]);
        let (full, arm) =
            (Chain::<DualQuaternion<f64>>::new(full, &base), Chain::<DualQuaternion<f64>>::new(arm, &base));
        for q in [[0.0, 0.0, 0.0], [0.4, -1.1, 0.05], [-1.9, 1.7, -0.08]] {
            let whole = [torso, q[0], q[1], q[2]];
            let (a, b) = (full.forward(&whole).unwrap(), arm.forward(&q).unwrap());
            let gap = (a.coefficients() - b.coefficients()).amax().min((a.coefficients() + b.coefficients()).amax());
            assert!(gap < 1e-15, "{ee} torso {torso} q {q:?}: {gap:e}");
        }
    }
}

#[test]
fn the_two_arms_share_only_the_torso() {
    let (left, _) = cut("left_tool", Some("torso"), &[]).unwrap();
    let (right, held) = cut("right_tool", Some("torso"), &[]).unwrap();
    assert_eq!(held, vec![LockedJoint { name: "torso_joint".into(), value: 0.0 }]);
    assert!(left.joints.iter().all(|j| right.joints.iter().all(|k| k.name != j.name)));
    // Without a cut nothing is held.
    assert!(cut("left_tool", None, &[]).unwrap().1.is_empty());
}

#[test]
fn bad_cuts_are_refused_by_name() {
    for (root, locked, needle) in [
        (Some("right_upper"), vec![], "root 'right_upper' is not on the path from 'base' to 'left_tool'"),
        (Some("torso"), vec![("left_elbow", 0.1)], "locked joint 'left_elbow' is not a movable joint above"),
        (Some("torso"), vec![("torso_joint", 3.0)], "outside its limits [-2.5, 2.5]"),
        (Some("torso"), vec![("torso_joint", f64::NAN)], "not finite"),
        (None, vec![("torso_joint", 0.1)], "(those are: none)"),
    ] {
        let e = cut("left_tool", root, &locked).unwrap_err();
        assert!(e.contains(needle), "'{needle}' not in: {e}");
    }
}
