//! Plücker lines and planes move with their points under a unit dual quaternion; f32 works.

use cdts_algebra::MotorChart;
use cdts_algebra::{LogConvention, RigidMotion};
use cdts_dq::{DqPlane, DualQuaternion, PluckerLine};
use nalgebra::{UnitQuaternion, Vector3};
use proptest::prelude::*;

fn vec3() -> impl Strategy<Value = Vector3<f64>> {
    (-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn lines_and_planes_move_with_their_points(r in vec3(), t in vec3(), p in vec3(), d in vec3(), s in -3.0..3.0f64) {
        let side = d.cross(&Vector3::new(0.3, 0.1, 0.7));
        prop_assume!(d.norm() > 0.1 && side.norm() > 0.05);
        let side = side.normalize();
        let x = DualQuaternion::from_rotation_translation(&UnitQuaternion::from_scaled_axis(r), &t);
        let line = PluckerLine::new(&p, &d).unwrap();
        let moved = line.transform(&x);
        prop_assert!(moved.contains(&x.transform_point(&(p + d * s)), 1e-12));
        prop_assert!(!moved.contains(&x.transform_point(&(p + side * 0.1 + d * s)), 1e-3));
        prop_assert!((moved.direction.norm() - 1.0).abs() < 1e-14);
        let plane = DqPlane::through(&p, &d).unwrap();
        let in_plane = p + side * s;
        prop_assert!(plane.signed_distance(&in_plane).abs() < 1e-12);
        let moved = plane.transform(&x);
        prop_assert!(moved.signed_distance(&x.transform_point(&in_plane)).abs() < 1e-12);
        prop_assert!((moved.signed_distance(&x.transform_point(&(in_plane + plane.normal * s))) - s).abs() < 1e-12);
    }
}

#[test]
fn bad_lines_and_planes_are_errors() {
    assert!(PluckerLine::new(&Vector3::zeros(), &Vector3::<f64>::zeros()).is_err());
    assert!(PluckerLine::new(&Vector3::new(f64::NAN, 0.0, 0.0), &Vector3::x()).is_err());
    assert!(DqPlane::new(&Vector3::<f64>::zeros(), 1.0).is_err());
    assert!(DqPlane::new(&Vector3::z(), f64::INFINITY).is_err());
}

#[test]
fn single_precision_instantiates() {
    let x = DualQuaternion::<f32>::from_rotation_translation(
        &UnitQuaternion::from_scaled_axis(Vector3::new(0.1, 0.2, 0.3)),
        &Vector3::new(1.0, 2.0, 3.0),
    );
    for c in LogConvention::ALL {
        let back = DualQuaternion::<f32>::exp(&x.log(c).unwrap(), c);
        assert!((back.vec8() - x.vec8()).amax() < 1e-6);
    }
}
