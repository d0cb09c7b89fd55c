//! PGA's primitives move as the homogeneous matrices of their motors say, and meet as they should.

use cdts_algebra::MotorChart;
use cdts_pga::{Line, Motor, Plane, Point};
use nalgebra::{UnitQuaternion, Vector3};
use proptest::prelude::*;

type Pga = Motor<f64>;

fn vec3() -> impl Strategy<Value = Vector3<f64>> {
    (-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]
    #[test]
    fn primitives_move_with_their_motor(r in vec3(), t in vec3(), x in vec3(), n in vec3()) {
        prop_assume!(n.norm() > 1e-3);
        let m = Pga::from_rotation_translation(&UnitQuaternion::from_scaled_axis(r), &t);
        // A point moves as M x.
        let moved = Point::new(&x).transform(&m).position().unwrap();
        prop_assert!((moved - m.transform_point(&x)).amax() < 1e-12);
        // A plane through x, moved, passes through the moved point and has the rotated normal.
        let plane = Plane::from_normal_distance(&n, n.normalize().dot(&x)).unwrap();
        prop_assert!(plane.incidence(&Point::new(&x)).abs() < 1e-12);
        let moved_plane = plane.transform(&m);
        prop_assert!(moved_plane.incidence(&Point::new(&moved)).abs() < 1e-11);
        let (rot, _) = m.to_rotation_translation();
        let normal = Vector3::new(moved_plane.c[1], moved_plane.c[2], moved_plane.c[3]);
        prop_assert!((normal - rot * n.normalize()).amax() < 1e-12);
        // A line through x along n: moved, its Plücker coordinates are those of the moved line.
        let (u, moment) = Line::from_point_direction(&x, &n).unwrap().transform(&m).plucker();
        let (u_expected, p) = (rot * n.normalize(), m.transform_point(&x));
        prop_assert!((u - u_expected).amax() < 1e-12);
        prop_assert!((moment - p.cross(&u_expected)).amax() < 1e-11);
    }
}

#[test]
fn off_plane_points_are_not_incident_and_bad_input_is_an_error() {
    let plane = Plane::<f64>::from_normal_distance(&Vector3::z(), 0.5).unwrap();
    assert!(plane.incidence(&Point::new(&Vector3::new(0.3, -0.2, 0.5))).abs() < 1e-15);
    assert!((plane.incidence(&Point::new(&Vector3::new(0.3, -0.2, 0.6))).abs() - 0.1).abs() < 1e-12);
    assert!(Plane::from_normal_distance(&Vector3::zeros(), 1.0).is_err());
    assert!(Line::from_point_direction(&Vector3::zeros(), &Vector3::new(f64::NAN, 0.0, 0.0)).is_err());
    assert!(Point::<f64> { c: [1.0, 0.0, 0.0, 0.0] }.position().is_err());
}
