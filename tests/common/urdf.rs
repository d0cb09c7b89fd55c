//! Small URDF texts for the tests: a two-joint arm to vary one thing at a time.

/// A link with mass properties (`inertia` as `ixx ixy ixz iyy iyz izz`).
pub fn link(name: &str, mass: &str, inertia: [&str; 6]) -> String {
    let [xx, xy, xz, yy, yz, zz] = inertia;
    format!(
        r#"<link name="{name}"><inertial><origin xyz="0 0 0.1"/><mass value="{mass}"/>
<inertia ixx="{xx}" ixy="{xy}" ixz="{xz}" iyy="{yy}" iyz="{yz}" izz="{zz}"/></inertial></link>"#
    )
}

/// A joint between two links.
pub fn joint(name: &str, kind: &str, parent: &str, child: &str, extra: &str) -> String {
    format!(
        r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>
<origin xyz="0 0 0.3"/><axis xyz="0 0 1"/>{extra}</joint>"#
    )
}

/// `<robot>` around the elements.
pub fn robot(elements: &[String]) -> String {
    format!("<?xml version=\"1.0\"?>\n<robot name=\"test\">\n{}\n</robot>\n", elements.join("\n"))
}

pub const LIMIT: &str = r#"<limit lower="-2" upper="2" effort="10" velocity="1"/>"#;
pub const UNIT: [&str; 6] = ["0.01", "0", "0", "0.01", "0", "0.01"];

/// base -(revolute j0)- l1 -(prismatic j1)- tip, the tip of mass `tip_mass`.
pub fn slider_arm(tip_mass: f64) -> String {
    robot(&[
        link("base", "1", UNIT),
        link("l1", "1", UNIT),
        link("tip", &tip_mass.to_string(), UNIT),
        joint("j0", "revolute", "base", "l1", LIMIT),
        joint("j1", "prismatic", "l1", "tip", LIMIT),
    ])
}
