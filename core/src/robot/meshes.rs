//! The built-in Panda's meshes (`robots/meshes/panda`, whose README says where they come from),
//! by the file names the visuals of its URDF ([`super::PANDA_URDF`]) give.

/// The built-in meshes: file name as the URDF writes it, binary STL.
const PANDA_MESHES: [(&str, &[u8]); 10] = [
    ("meshes/panda/link0.stl", include_bytes!("../../robots/meshes/panda/link0.stl")),
    ("meshes/panda/link1.stl", include_bytes!("../../robots/meshes/panda/link1.stl")),
    ("meshes/panda/link2.stl", include_bytes!("../../robots/meshes/panda/link2.stl")),
    ("meshes/panda/link3.stl", include_bytes!("../../robots/meshes/panda/link3.stl")),
    ("meshes/panda/link4.stl", include_bytes!("../../robots/meshes/panda/link4.stl")),
    ("meshes/panda/link5.stl", include_bytes!("../../robots/meshes/panda/link5.stl")),
    ("meshes/panda/link6.stl", include_bytes!("../../robots/meshes/panda/link6.stl")),
    ("meshes/panda/link7.stl", include_bytes!("../../robots/meshes/panda/link7.stl")),
    ("meshes/panda/hand.stl", include_bytes!("../../robots/meshes/panda/hand.stl")),
    ("meshes/panda/finger.stl", include_bytes!("../../robots/meshes/panda/finger.stl")),
];

/// The built-in Panda's mesh of `filename` (as its URDF's `<visual>` names it), binary STL.
pub fn built_in_mesh(filename: &str) -> Option<&'static [u8]> {
    PANDA_MESHES.iter().find(|(name, _)| *name == filename).map(|(_, bytes)| *bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_visual_of_the_panda_has_its_mesh() {
        let model = super::super::panda("panda_hand_tcp").unwrap();
        // The base, seven links, the hand and two fingers.
        assert_eq!(model.visuals.len(), 11);
        assert_eq!(model.visuals.iter().filter(|v| v.joint.is_none()).count(), 1);
        for v in &model.visuals {
            let bytes = built_in_mesh(&v.filename).unwrap_or_else(|| panic!("{} is not built in", v.filename));
            // A binary STL: an 80-byte header, a count, 50 bytes per triangle.
            let count = u32::from_le_bytes(bytes[80..84].try_into().unwrap()) as usize;
            assert_eq!(bytes.len(), 84 + 50 * count, "{}", v.filename);
        }
        assert!(built_in_mesh("meshes/panda/link9.stl").is_none());
        // The hand is merged into joint 7's body: the flange's 0.107 m, then the hand's -45° turn;
        // the right finger 58.4 mm further, turned half a turn about z.
        let on_last = |link: &str| model.visuals.iter().find(|v| v.link == link).unwrap();
        let hand = on_last("panda_hand");
        assert_eq!(hand.joint, Some(6));
        assert!((hand.placement.translation - nalgebra::Vector3::new(0.0, 0.0, 0.107)).norm() < 1e-15);
        assert!((hand.placement.rotation.angle() - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
        let finger = on_last("panda_rightfinger");
        assert!((finger.placement.translation.z - 0.1654).abs() < 1e-12);
        assert!((finger.placement.rotation.angle() - 0.75 * std::f64::consts::PI).abs() < 1e-12);
    }
}
