//! The URDF reader on arbitrary text: a model or a typed error, never a panic. The first line
//! names the end-effector link; a model's numbers are finite.
#![no_main]

use cdts_core::robot::ArmModel;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let (ee_frame, urdf) = text.split_once('\n').unwrap_or(("tip", text));
    if let Ok(model) = ArmModel::from_urdf_str(urdf, ee_frame) {
        for j in &model.joints {
            let p = &j.placement;
            assert!(p.translation.iter().chain(p.rotation.coords.iter()).all(|x| x.is_finite()));
            assert!(j.axis.iter().all(|x| x.is_finite()));
            if let Some(b) = &j.inertial {
                assert!(b.mass.is_finite() && b.mass >= 0.0 && b.inertia.iter().all(|x| x.is_finite()));
            }
        }
    }
});
