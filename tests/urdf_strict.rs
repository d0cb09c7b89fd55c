//! The URDF reader refuses what urdfdom refuses and what would silently give wrong numbers, each
//! with a message naming the element and its line; it loads what only visuals make unusual.

mod common;

use cdts_core::robot::{ArmModel, ModelError};
use common::urdf::{joint, link, robot, LIMIT, UNIT};

fn refused(text: &str, ee_frame: &str, needles: &[&str]) {
    match ArmModel::from_urdf_str(text, ee_frame) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => {
            let message = e.to_string();
            for needle in needles {
                assert!(message.contains(needle), "'{needle}' not in: {message}");
            }
        }
    }
}

fn arm(links: &[String], joints: &[String]) -> String {
    robot(&links.iter().chain(joints).cloned().collect::<Vec<_>>())
}

fn links(names: &[&str]) -> Vec<String> {
    names.iter().map(|n| link(n, "1", UNIT)).collect()
}

#[test]
fn the_joint_graph_must_be_one_tree() {
    let ls = links(&["base", "l1", "tip"]);
    let j = |n: &str, p: &str, c: &str| joint(n, "revolute", p, c, LIMIT);
    refused(
        &arm(&ls, &[j("j0", "base", "l1"), j("j1", "l1", "ghost")]),
        "l1",
        &["joint 'j1'", "child link 'ghost' does not exist", "line "],
    );
    refused(
        &arm(&ls, &[j("j0", "nobody", "l1"), j("j1", "l1", "tip")]),
        "l1",
        &["joint 'j0'", "parent link 'nobody' does not exist"],
    );
    refused(
        &arm(&ls, &[j("j0", "base", "tip"), j("j1", "l1", "tip")]),
        "tip",
        &["link 'tip' has two parent joints", "'j0'", "'j1'"],
    );
    refused(&arm(&ls, &[j("j0", "base", "l1")]), "l1", &["two root links", "'base'", "'tip'"]);
    let dup = links(&["base", "l1", "l1"]);
    refused(&arm(&dup, &[j("j0", "base", "l1")]), "l1", &["link 'l1' is defined twice (first at line 5)", "line 7:"]);
    refused(&arm(&ls, &[j("j0", "base", "l1"), j("j0", "l1", "tip")]), "tip", &["joint 'j0' is defined twice"]);
    // A cycle apart from the root.
    let cyc = links(&["base", "a", "b"]);
    refused(&arm(&cyc, &[j("j0", "a", "b"), j("j1", "b", "a")]), "a", &["not connected to the root link 'base'"]);
}

#[test]
fn joints_must_be_complete_and_consistent() {
    let ls = links(&["base", "l1"]);
    let one = |kind: &str, extra: &str| arm(&ls, &[joint("j0", kind, "base", "l1", extra)]);
    refused(&one("revolute", ""), "l1", &["joint 'j0' (revolute) has no <limit>", "line "]);
    refused(&one("prismatic", ""), "l1", &["joint 'j0' (prismatic) has no <limit>"]);
    refused(
        &one("revolute", r#"<limit lower="2" upper="1" effort="1" velocity="1"/>"#),
        "l1",
        &["lower limit 2 > upper limit 1"],
    );
    refused(
        &one("revolute", r#"<limit lower="nan" upper="1" effort="1" velocity="1"/>"#),
        "l1",
        &["<limit> holds NaN"],
    );
    refused(&one("hinge", LIMIT), "l1", &["unknown type 'hinge'"]);
    refused(
        &one("revolute", &format!(r#"{LIMIT}<axis xyz="0 0 0"/>"#)).replace(r#"<axis xyz="0 0 1"/>"#, ""),
        "l1",
        &["zero or non-finite axis"],
    );
    refused(
        &one("revolute", LIMIT).replace(r#"xyz="0 0 0.3""#, r#"xyz="1e300 0 0""#),
        "l1",
        &["outside the validity range"],
    );
    refused(
        &one("revolute", LIMIT).replace(r#"xyz="0 0 0.3""#, r#"xyz="0 0""#),
        "l1",
        &["<origin>", "expected 3 numbers, got 2"],
    );
    refused(
        &one("revolute", LIMIT).replace(r#"xyz="0 0 0.3""#, r#"xyz="0 zero 0""#),
        "l1",
        &["'zero' is not a number"],
    );
    // A continuous joint needs no limit.
    assert_eq!(ArmModel::from_urdf_str(&one("continuous", ""), "l1").unwrap().dof(), 1);
}

#[test]
fn masses_and_inertias_must_be_a_body() {
    let j = joint("j0", "revolute", "base", "l1", LIMIT);
    let with = |mass: &str, inertia: [&str; 6]| {
        arm(&[link("base", "2", UNIT), link("l1", mass, inertia)], std::slice::from_ref(&j))
    };
    refused(&with("-1", UNIT), "l1", &["link 'l1'", "mass -1 is not a finite non-negative number", "line "]);
    refused(&with("nan", UNIT), "l1", &["mass NaN"]);
    refused(&with("1", ["-5", "0", "0", "1", "0", "1"]), "l1", &["ixx=\"-5\" is negative"]);
    refused(&with("1", ["inf", "0", "0", "1", "0", "1"]), "l1", &["non-finite inertia"]);
    refused(&with("1", UNIT).replace(r#"<mass value="1"/>"#, ""), "l1", &["<inertial> of link 'l1': no <mass>"]);
    // Rounding noise below zero is no negative moment (iCub writes ixx="-5.42101e-20").
    assert!(ArmModel::from_urdf_str(&with("1", ["-5.42101e-20", "0", "0", "1", "0", "1"]), "l1").is_ok());
}

#[test]
fn visuals_never_stop_a_model_and_parse_errors_name_the_line() {
    // An empty <texture/> in a visual material (icub.urdf, romeo_laas_small.urdf).
    let visual = r#"<link name="l1"><visual><geometry><mesh filename="x.stl"/></geometry>
<material name="m"><texture/></material></visual><collision><geometry><box/></geometry></collision></link>"#;
    let text = arm(&[link("base", "1", UNIT), visual.to_string()], &[joint("j0", "revolute", "base", "l1", LIMIT)]);
    let model = ArmModel::from_urdf_str(&text, "l1").unwrap();
    assert_eq!((model.dof(), model.joints[0].inertial), (1, None));
    assert_eq!(
        (model.visuals.len(), model.visuals[0].filename.as_str(), model.visuals[0].joint),
        (1, "x.stl", Some(0))
    );
    // Visuals that cannot be read are dropped, the model loads: a bad scale, no file name, a
    // non-numeric origin, an origin beyond the length limit.
    for bad in [
        r#"<mesh filename="x.stl" scale="1 0 1"/>"#,
        r#"<mesh scale="1 1 1"/>"#,
        r#"<mesh filename="x.stl" scale="a b c"/>"#,
        r#"<mesh filename="x.stl"/></geometry><origin xyz="one 0 0"/><geometry>"#,
        r#"<mesh filename="x.stl"/></geometry><origin xyz="1e9 0 0"/><geometry>"#,
    ] {
        let visual = format!(r#"<link name="l1"><visual><geometry>{bad}</geometry></visual></link>"#);
        let text = arm(&[link("base", "1", UNIT), visual], &[joint("j0", "revolute", "base", "l1", LIMIT)]);
        let model = ArmModel::from_urdf_str(&text, "l1").unwrap_or_else(|e| panic!("{bad}: {e}"));
        assert!(model.visuals.is_empty(), "{bad}");
    }
    // Malformed XML: the line of the fault.
    let broken = "<robot name=\"r\">\n<link name=\"a\">\n</joint>\n</robot>";
    match ArmModel::from_urdf_str(broken, "a") {
        Err(ModelError::Urdf(m)) => assert!(m.starts_with("line 3:"), "{m}"),
        other => panic!("{other:?}"),
    }
    match ArmModel::from_urdf_str("<robot name='x'><link name='a'/>", "a") {
        Err(ModelError::Urdf(m)) => assert!(m.contains("not closed"), "{m}"),
        other => panic!("{other:?}"),
    }
    assert!(matches!(ArmModel::from_urdf_str("<model/>", "a"), Err(ModelError::Urdf(m)) if m.contains("not <robot>")));
}
