//! Property tests of CGA G(4,1): the generated kernels, the algebraic identities, the
//! primitives' incidence and extraction, and the covariance of the motor sandwich.

use cdts_algebra::MotorChart;
use cdts_algebra::{LogConvention, RigidMotion};
use cdts_cga::kernels;
use cdts_cga::{Circle, Line, Motor, Multivector, Plane, Point, PointPair, Primitive, Sphere, MOTOR_GP_MOTOR_TERMS};
use nalgebra::{UnitQuaternion, Vector3};
use proptest::prelude::*;

fn vec3() -> impl Strategy<Value = Vector3<f64>> {
    (-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

fn motor() -> impl Strategy<Value = Motor<f64>> {
    (vec3(), vec3()).prop_map(|(r, t)| Motor::from_rotation_translation(&UnitQuaternion::from_scaled_axis(r), &t))
}

fn multivector() -> impl Strategy<Value = Multivector<f64>> {
    proptest::collection::vec(-1.0..1.0f64, 32).prop_map(|v| Multivector { c: core::array::from_fn(|i| v[i]) })
}

fn close(a: &Multivector<f64>, b: &Multivector<f64>, tol: f64) -> bool {
    (*a - *b).amax() <= tol * (1.0 + b.amax())
}

#[test]
fn motor_product_is_48_multiplications() {
    assert_eq!(MOTOR_GP_MOTOR_TERMS, 48);
}

#[test]
fn null_basis_metric() {
    let e = |m| Multivector::<f64>::blade(m);
    assert_eq!(e(1).left_contraction(&e(16)).scalar(), -1.0);
    assert_eq!(e(1).geometric(&e(1)).amax(), 0.0);
    assert_eq!(e(16).geometric(&e(16)).amax(), 0.0);
    for k in [2, 4, 8] {
        assert_eq!(e(k).geometric(&e(k)).scalar(), 1.0);
    }
    assert_eq!(Multivector::<f64>::pseudoscalar().geometric(&Multivector::pseudoscalar()).scalar(), -1.0);
    assert_eq!(Multivector::<f64>::BLADE_NAMES[17], "e0i");
    assert_eq!(Multivector::<f64>::BLADE_NAMES[30], "e123i");
    assert_eq!(Motor::<f64>::BASIS, ["1", "e12", "e13", "e23", "e1i", "e2i", "e3i", "e123i"]);
    assert_eq!(PointPair::<f64>::basis(), ["e01", "e02", "e12", "e03", "e13", "e23", "e0i", "e1i", "e2i", "e3i"]);
    assert_eq!(Point::<f64>::basis(), ["e0", "e1", "e2", "e3", "ei"]);
}

/// exp(B) by scaling and squaring of the truncated power series, in the full multivector algebra.
fn series_exp(b: &Multivector<f64>) -> Multivector<f64> {
    let scaled = *b * (1.0 / 1024.0);
    let mut term = Multivector::scalar_value(1.0);
    let mut sum = term;
    for k in 1..20 {
        term = term.geometric(&scaled) * (1.0 / k as f64);
        sum = sum + term;
    }
    for _ in 0..10 {
        sum = sum.geometric(&sum);
    }
    sum
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn geometric_product_is_associative(a in multivector(), b in multivector(), c in multivector()) {
        let lhs = a.geometric(&b).geometric(&c);
        let rhs = a.geometric(&b.geometric(&c));
        prop_assert!(close(&lhs, &rhs, 1e-12));
        prop_assert!(close(&a.outer(&b).outer(&c), &a.outer(&b.outer(&c)), 1e-12));
    }

    #[test]
    fn reverse_is_an_anti_automorphism(a in multivector(), b in multivector()) {
        prop_assert!(close(&a.geometric(&b).reverse(), &b.reverse().geometric(&a.reverse()), 1e-12));
        prop_assert!(close(&a.geometric(&b).grade_involution(), &a.grade_involution().geometric(&b.grade_involution()), 1e-12));
        prop_assert!(close(&a.dual().undual(), &a, 1e-14));
        // Vectors: the geometric product is inner plus outer product (paper eq. 1).
        let (u, v) = (a.grade(1), b.grade(1));
        prop_assert!(close(&u.geometric(&v), &(u.left_contraction(&v) + u.outer(&v)), 1e-13));
    }

    #[test]
    fn generated_kernels_match_the_general_product(m1 in motor(), m2 in motor(), x in vec3(), y in vec3()) {
        let general = m1.to_multivector().geometric(&m2.to_multivector());
        prop_assert!(close(&(m1 * m2).to_multivector(), &general, 1e-14));
        prop_assert!(close(&general.grade(0).grade(0), &general.grade(0), 0.0));
        let p = Point::new(&x);
        let moved = m1.sandwich_point(&p).to_multivector();
        prop_assert!(close(&moved, &p.to_multivector().sandwich_by(&m1.to_multivector()), 1e-13));
        let pp = PointPair::from_points(&x, &y);
        let general_pp = pp.to_multivector().sandwich_by(&m1.to_multivector());
        prop_assert!(close(&m1.sandwich(&pp).to_multivector(), &general_pp, 1e-13));
        prop_assert!(close(&general_pp.grade(2), &general_pp, 1e-13));
        let ip = kernels::vector_ip_vector(&p.c, &Point::new(&y).c)[0];
        prop_assert!((ip - p.to_multivector().left_contraction(&Point::new(&y).to_multivector()).scalar()).abs() < 1e-14);
    }

    #[test]
    fn points_are_null_and_measure_distance(x in vec3(), y in vec3()) {
        let (p, q) = (Point::new(&x), Point::new(&y));
        prop_assert!(p.inner(&p).abs() < 1e-14);
        prop_assert!((-2.0 * p.inner(&q) - (x - y).norm_squared()).abs() < 1e-13);
    }

    #[test]
    fn incidence_and_extraction(a in vec3(), b in vec3(), c in vec3(), d in vec3(), s in 0.1..0.9f64, off in 0.05..1.0f64) {
        prop_assume!((b - a).norm() > 0.1 && (c - a).cross(&(b - a)).norm() > 0.1);
        // Point pair: its two points, in order.
        let pp = PointPair::from_points(&a, &b);
        let (x1, x2) = pp.points().unwrap();
        prop_assert!((x1 - a).norm() < 1e-10 && (x2 - b).norm() < 1e-10);
        // Line through a and b: contains every a + s(b - a), not a point off it.
        let line = Line::through(&a, &b).unwrap();
        let on = a + (b - a) * (3.0 * s - 1.0);
        prop_assert!(line.incidence(&Point::new(&on)) < 1e-12);
        let normal_dir = (b - a).cross(&(c - a)).normalize();
        prop_assert!(line.incidence(&Point::new(&(on + normal_dir * off))) > 1e-4);
        prop_assert!((line.direction() - (b - a)).norm() < 1e-12);
        let closest = line.closest_point_to_origin().unwrap();
        prop_assert!(closest.dot(&(b - a)).abs() < 1e-10 && line.incidence(&Point::new(&closest)) < 1e-10);
        // Circle through a, b, c.
        let circle = Circle::through(&a, &b, &c).unwrap();
        for p in [a, b, c] {
            prop_assert!(circle.incidence(&Point::new(&p)) < 1e-11);
        }
        let centre = circle.center().unwrap();
        let radius = circle.radius().unwrap();
        let normal = circle.normal().unwrap();
        for p in [a, b, c] {
            prop_assert!(((p - centre).norm() - radius).abs() < 1e-8 * (1.0 + radius));
            prop_assert!((p - centre).dot(&normal).abs() < 1e-8 * (1.0 + radius));
        }
        prop_assert!((normal - normal_dir).norm() < 1e-9, "normal {:?} expected {:?}", normal, normal_dir);
        let circle2 = Circle::from_center_radius_normal(&centre, radius, &normal).unwrap();
        prop_assert!(circle2.incidence(&Point::new(&a)) < 1e-9 * (1.0 + radius.powi(3)));
        prop_assert!(circle.incidence(&Point::new(&(centre + normal * off))) > 1e-6);
        // Plane through a, b, c.
        let plane = Plane::through(&a, &b, &c).unwrap();
        let in_plane = a + (b - a) * s + (c - a) * (1.0 - 2.0 * s);
        prop_assert!(plane.incidence(&Point::new(&in_plane)) < 1e-11);
        prop_assert!(plane.incidence(&Point::new(&(in_plane + normal_dir * off))) > 1e-4);
        let (n, dist) = plane.normal_distance().unwrap();
        prop_assert!((n.dot(&a) - dist).abs() < 1e-10 && (n - normal_dir).norm() < 1e-10);
        let plane2 = Plane::from_normal_distance(&n, dist).unwrap();
        prop_assert!(plane2.incidence(&Point::new(&in_plane)) < 1e-11);
        // Sphere through four points.
        prop_assume!((d - a).dot(&normal_dir).abs() > 0.1);
        let sphere = Sphere::through(&a, &b, &c, &d).unwrap();
        let (sc, sr) = sphere.center_radius().unwrap();
        for p in [a, b, c, d] {
            prop_assert!(((p - sc).norm() - sr).abs() < 1e-7 * (1.0 + sr));
        }
        let sphere2 = Sphere::from_center_radius(&sc, sr).unwrap();
        let on_sphere = sc + Vector3::new(s, 1.0 - s, 0.3).normalize() * sr;
        prop_assert!(sphere2.incidence(&Point::new(&on_sphere)) < 1e-9 * (1.0 + sr.powi(4)));
        prop_assert!(sphere2.incidence(&Point::new(&(on_sphere * (1.0 + off)))) > 1e-6);
        let (sc2, sr2) = sphere2.center_radius().unwrap();
        prop_assert!((sc2 - sc).norm() < 1e-9 * (1.0 + sr) && (sr2 - sr).abs() < 1e-9 * (1.0 + sr));
    }

    #[test]
    fn sandwich_moves_primitives_as_the_homogeneous_matrix_moves_points(m in motor(), a in vec3(), b in vec3(), c in vec3(), d in vec3()) {
        prop_assume!((b - a).norm() > 0.1 && (c - a).cross(&(b - a)).norm() > 0.1);
        let h = m.to_homogeneous();
        let mv = |p: &Vector3<f64>| (h * p.push(1.0)).xyz();
        let tol = 1e-12;
        let diff = |x: &Multivector<f64>, y: &Multivector<f64>| (*x - *y).amax() / (1.0 + y.amax());
        prop_assert!(diff(&m.sandwich(&Point::new(&a)).to_multivector(), &Point::new(&mv(&a)).to_multivector()) < tol);
        prop_assert!(diff(&m.sandwich(&PointPair::from_points(&a, &b)).to_multivector(),
            &PointPair::from_points(&mv(&a), &mv(&b)).to_multivector()) < tol);
        prop_assert!(diff(&m.sandwich(&Line::through(&a, &b).unwrap()).to_multivector(),
            &Line::through(&mv(&a), &mv(&b)).unwrap().to_multivector()) < tol);
        prop_assert!(diff(&m.sandwich(&Circle::through(&a, &b, &c).unwrap()).to_multivector(),
            &Circle::through(&mv(&a), &mv(&b), &mv(&c)).unwrap().to_multivector()) < tol);
        prop_assert!(diff(&m.sandwich(&Plane::through(&a, &b, &c).unwrap()).to_multivector(),
            &Plane::through(&mv(&a), &mv(&b), &mv(&c)).unwrap().to_multivector()) < tol);
        prop_assume!((d - a).dot(&(b - a).cross(&(c - a)).normalize()).abs() > 0.1);
        prop_assert!(diff(&m.sandwich(&Sphere::through(&a, &b, &c, &d).unwrap()).to_multivector(),
            &Sphere::through(&mv(&a), &mv(&b), &mv(&c), &mv(&d)).unwrap().to_multivector()) < tol);
    }

    /// The screw exponential of the trait layer (computed on the canonical chart) equals the
    /// power series `exp(-½ B)` in the full multivector algebra; the decoupled one equals
    /// `exp(-½ t ei) exp(-½ B_rot)`. An independent check of the chart of CGA.
    #[test]
    fn exp_agrees_with_the_multivector_power_series(r in vec3(), t in vec3()) {
        let g = cdts_algebra::Generator::from([r.x, r.y, r.z, t.x, t.y, t.z]);
        let blades = [6u8, 10, 12, 18, 20, 24];
        let bivector = Multivector::from_blades(&blades, g.as_slice()) * -0.5;
        let screw = Motor::exp(&g, LogConvention::Screw).to_multivector();
        prop_assert!(close(&screw, &series_exp(&bivector), 1e-11));
        let rot = Multivector::from_blades(&blades[..3], &g.as_slice()[..3]) * -0.5;
        let tra = Multivector::from_blades(&blades[3..], &g.as_slice()[3..]) * -0.5;
        let decoupled = Motor::exp(&g, LogConvention::Decoupled).to_multivector();
        prop_assert!(close(&decoupled, &series_exp(&tra).geometric(&series_exp(&rot)), 1e-11));
    }
}

#[test]
fn rotors_and_translators_compose_into_motors() {
    use cdts_cga::{Rotor, Translator};
    let axis = nalgebra::Unit::new_normalize(Vector3::new(0.2, -0.4, 0.9));
    let (r, t) = (Rotor::from_axis_angle(&axis, 0.7), Translator::new(&Vector3::new(0.3, -1.0, 2.0)));
    let m = Motor::from_axis_angle_translation(&axis, 0.7, &Vector3::new(0.3, -1.0, 2.0));
    assert!((t.then_after(&r).coefficients() - m.coefficients()).amax() < 1e-15);
    assert!(((t.to_motor() * r.to_motor()).coefficients() - m.coefficients()).amax() < 1e-15);
    let (t2, r2) = m.split();
    assert!((t2.translation() - Vector3::new(0.3, -1.0, 2.0)).norm() < 1e-15);
    assert!((r2.compose(&r2).to_motor().coefficients() - (r.to_motor() * r.to_motor()).coefficients()).amax() < 1e-15);
    // The CONVENTIONS.md rotor: R = cos(θ/2) - sin(θ/2)(n1 e23 - n2 e13 + n3 e12).
    let (s, c) = (0.35f64.sin(), 0.35f64.cos());
    let expected = [c, -s * axis.z, s * axis.y, -s * axis.x];
    assert!(r.c.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-15));
}

#[test]
fn single_precision_instantiates() {
    let m = Motor::<f32>::from_translation(&Vector3::new(1.0, 2.0, 3.0));
    let p = m.sandwich_point(&Point::<f32>::origin()).position();
    assert!((p - Vector3::new(1.0, 2.0, 3.0)).norm() < 1e-6);
}

#[test]
fn degenerate_primitives_are_errors() {
    let o = Vector3::<f64>::zeros();
    assert!(PointPair::from_points(&o, &o).points().is_err());
    assert!(Line::through(&o, &o).is_err());
    assert!(Circle::through(&o, &Vector3::x(), &(Vector3::x() * 2.0)).is_err());
    assert!(Circle::from_center_radius_normal(&o, -1.0, &Vector3::z()).is_err());
    assert!(Sphere::from_center_radius(&o, f64::NAN).is_err());
    assert!(Plane::from_normal_distance(&o, 1.0).is_err());
    assert!(Sphere::through(&o, &Vector3::x(), &Vector3::y(), &(Vector3::x() + Vector3::y())).is_err());
    let imaginary = Sphere::from_center_radius(&o, 1.0).unwrap().scaled(-1.0);
    assert!(imaginary.center_radius().is_ok());
    assert!(Point::<f64>::from_multivector(&Multivector::blade(16)).try_position().is_err());
}

proptest! {
    /// The commutator kernels equal the general `½(AB - BA)` on random multivectors of their grades.
    #[test]
    fn commutator_kernels_match_the_general_product(a in multivector(), b in multivector()) {
        use cdts_cga::kernels::*;
        let g = |m: &Multivector<f64>, k: u32| m.grade(k);
        let cp = |x: &Multivector<f64>, y: &Multivector<f64>| x.commutator(y);
        let from = |blades: &[u8], c: &[f64]| Multivector::from_blades(blades, c);
        let (a1, a2, a3, a4, b2, b3) = (g(&a, 1), g(&a, 2), g(&a, 3), g(&a, 4), g(&b, 2), g(&b, 3));
        let b2c = b2.to_blades(&BIVECTOR_BLADES);
        let cases = [
            (from(&VECTOR_BLADES, &vector_cp_bivector(&a1.to_blades(&VECTOR_BLADES), &b2c)), cp(&a1, &b2)),
            (from(&BIVECTOR_BLADES, &bivector_cp_bivector(&a2.to_blades(&BIVECTOR_BLADES), &b2c)), cp(&a2, &b2)),
            (from(&TRIVECTOR_BLADES, &trivector_cp_bivector(&a3.to_blades(&TRIVECTOR_BLADES), &b2c)), cp(&a3, &b2)),
            (from(&QUADVECTOR_BLADES, &quadvector_cp_bivector(&a4.to_blades(&QUADVECTOR_BLADES), &b2c)), cp(&a4, &b2)),
            (
                from(&BIVECTOR_BLADES, &trivector_cp_trivector(&a3.to_blades(&TRIVECTOR_BLADES), &b3.to_blades(&TRIVECTOR_BLADES))),
                cp(&a3, &b3),
            ),
        ];
        for (kernel, general) in cases {
            prop_assert!(close(&kernel, &general, 1e-14));
        }
    }
}
