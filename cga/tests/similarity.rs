//! Property tests of CGA's similarity transformations `V = T R D`: the dilator scales, the
//! factored product and inverse agree with the full versor product, a versor factors back, and
//! the round-geometry readings (centre, normal, dual contraction) agree with elementary geometry
//! and, for rates, with central differences.

use cdts_algebra::MotorChart;
use cdts_algebra::RigidMotion;
use cdts_algebra::{ConformalAlgebra, ConformalPrimitive, LogConvention, Similarity, SimilarityAlgebra};
use cdts_cga::{Circle, Line, Motor, Multivector, Plane, Point, PointPair, Sphere};
use nalgebra::{UnitQuaternion, Vector3};
use proptest::prelude::*;

type Sim = Similarity<Motor<f64>>;

fn vec3() -> impl Strategy<Value = Vector3<f64>> {
    (-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

fn similarity() -> impl Strategy<Value = Sim> {
    (vec3(), vec3(), -1.5..1.5f64).prop_map(|(r, t, mu)| Similarity {
        motor: Motor::from_rotation_translation(&UnitQuaternion::from_scaled_axis(r), &t),
        half_log_scale: mu,
    })
}

fn close(a: &Multivector<f64>, b: &Multivector<f64>, tol: f64) -> bool {
    (*a - *b).amax() <= tol * (1.0 + b.amax())
}

fn same<X: ConformalPrimitive<Motor<f64>>>(a: &X, b: &Multivector<f64>) -> bool {
    close(&a.to_multivector(), b, 1e-12)
}

#[test]
fn the_dilator_of_half_log_two_doubles_positions() {
    let d = Motor::<f64>::dilator(0.5 * 2f64.ln());
    let x = Point::new(&Vector3::new(0.3, -0.2, 0.5));
    let moved = Point { c: x.to_multivector().sandwich_by(&d).to_blades(&Point::<f64>::BLADES) };
    assert!((moved.try_position().unwrap() - Vector3::new(0.6, -0.4, 1.0)).norm() < 1e-15);
    // D D̃ = 1, and e0i² = 1 makes D = cosh μ + sinh μ e0i the exponential of μ e0i.
    assert!(close(&d.geometric(&d.reverse()), &Multivector::scalar_value(1.0), 1e-15));
    let e = Multivector::<f64>::blade(17);
    assert_eq!(e.geometric(&e).scalar(), 1.0);
}

#[test]
fn a_similarity_needs_a_positive_finite_scale() {
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(Sim::new(Motor::identity(), bad).is_err(), "{bad}");
    }
    let v = Sim::new(Motor::identity(), 3.0).unwrap();
    assert!((v.scale() - 3.0).abs() < 1e-15);
}

#[test]
fn a_versor_that_is_no_similarity_is_refused() {
    let mut nan = Sim::identity().versor();
    nan.c[0] = f64::NAN;
    assert!(Sim::from_versor(&nan).is_err());
    // A translator along e0 (a transversion) moves e∞: not a similarity.
    let mut transversion = Multivector::scalar_value(1.0);
    transversion.c[3] = 0.4;
    assert!(Sim::from_versor(&transversion).is_err());
    // A motor times 2 is not a unit versor.
    assert!(Sim::from_versor(&(Sim::identity().versor() * 2.0)).is_err());
}

proptest! {
    #[test]
    fn dilated_primitives_are_the_sandwich_by_the_dilator(
        a in vec3(), b in vec3(), c in vec3(), d in vec3(), mu in -1.5..1.5f64,
    ) {
        let dilator = Motor::<f64>::dilator(mu);
        let check = |x: &Multivector<f64>| x.sandwich_by(&dilator);
        let (pa, pb) = (Point::new(&a), Point::new(&b));
        prop_assert!(same(&pa.dilated(mu), &check(&pa.to_multivector())));
        let pair = PointPair { c: pa.to_multivector().outer(&pb.to_multivector()).to_blades(&PointPair::<f64>::BLADES) };
        prop_assert!(same(&pair.dilated(mu), &check(&pair.to_multivector())));
        if let Ok(l) = Line::through(&a, &b) {
            prop_assert!(same(&l.dilated(mu), &check(&l.to_multivector())));
        }
        if let Ok(k) = Circle::through(&a, &b, &c) {
            prop_assert!(same(&k.dilated(mu), &check(&k.to_multivector())));
        }
        if let Ok(p) = Plane::through(&a, &b, &c) {
            prop_assert!(same(&p.dilated(mu), &check(&p.to_multivector())));
        }
        if let Ok(s) = Sphere::through(&a, &b, &c, &d) {
            prop_assert!(same(&s.dilated(mu), &check(&s.to_multivector())));
        }
        // Positions scale by e^{2μ} about the origin.
        let moved = pa.dilated(mu).try_position().unwrap();
        prop_assert!((moved - a * (2.0 * mu).exp()).norm() < 1e-12 * (1.0 + a.norm()));
    }

    #[test]
    fn the_factored_product_and_inverse_are_the_versor_product(v in similarity(), w in similarity()) {
        let conj = Motor::conjugate_by_dilator(&v.motor, w.half_log_scale).to_multivector();
        let dilator = Motor::<f64>::dilator(w.half_log_scale);
        prop_assert!(close(&conj, &v.motor.to_multivector().sandwich_by(&dilator), 1e-12));
        prop_assert!(close(&v.compose(&w).versor(), &v.versor().geometric(&w.versor()), 1e-12));
        prop_assert!(close(&v.inverse().versor(), &v.versor().reverse(), 1e-12));
        prop_assert!(close(&v.compose(&v.inverse()).versor(), &Multivector::scalar_value(1.0), 1e-12));
    }

    #[test]
    fn a_versor_factors_back_and_the_log_inverts_exp(v in similarity(), x in vec3()) {
        let back = Sim::from_versor(&v.versor()).unwrap();
        prop_assert!((back.half_log_scale - v.half_log_scale).abs() < 1e-12);
        let (m, n) = (back.motor.to_canonical(), v.motor.to_canonical());
        prop_assert!((m - n).amax() < 1e-11 * (1.0 + n.amax()));
        for convention in LogConvention::ALL {
            let g = v.log(convention).unwrap();
            prop_assert_eq!(g[6], v.half_log_scale);
            let again = Sim::exp(&g, convention);
            prop_assert!(close(&again.versor(), &v.versor(), 1e-12));
        }
        // V maps x to R (s x) + t, as its sandwich does.
        let p = Point::new(&x);
        let moved = v.apply(&p);
        prop_assert!(same(&moved, &p.to_multivector().sandwich_by(&v.versor())));
        let expected = v.motor.transform_point(&(x * v.scale()));
        prop_assert!((moved.try_position().unwrap() - expected).norm() < 1e-11 * (1.0 + expected.norm()));
    }

    #[test]
    fn round_centres_normals_and_containment(a in vec3(), b in vec3(), c in vec3(), d in vec3(), off in 0.05..0.5f64) {
        let Ok(circle) = Circle::through(&a, &b, &c) else { return Ok(()) };
        let Ok(center) = circle.center() else { return Ok(()) };
        let (k, dk) = (circle.to_multivector(), circle.to_multivector() * 0.0);
        let (center_read, rate) = Motor::round_center_rate(&k, &dk).unwrap();
        prop_assert!((center_read - center).norm() < 1e-9 * (1.0 + center.norm()));
        prop_assert!(rate.norm() == 0.0);
        let (normal, _) = Motor::circle_normal_rate(&k, &dk);
        let along = (b - a).cross(&(c - a));
        prop_assert!(normal.normalize().dot(&along.normalize()) > 1.0 - 1e-9);
        // Y* ⌋ X vanishes for a circle on a sphere or plane, not off it.
        let mut out = [0.0; 10];
        if let Ok(sphere) = Sphere::through(&a, &b, &c, &d) {
            Motor::dual_contraction(&sphere.to_multivector(), &k, 3, &mut out);
            let scale = sphere.to_multivector().amax() * k.amax();
            prop_assert!(out.iter().all(|x| x.abs() < 1e-10 * scale));
            let lifted = Circle::through(&a, &b, &(center + (c - center) * (1.0 + off))).unwrap();
            Motor::dual_contraction(&sphere.to_multivector(), &lifted.to_multivector(), 3, &mut out);
            prop_assert!(out.iter().any(|x| x.abs() > 1e-6 * scale));
        }
        let plane = Plane::through(&a, &b, &c).unwrap();
        Motor::dual_contraction(&plane.to_multivector(), &k, 3, &mut out);
        prop_assert!(out.iter().all(|x| x.abs() < 1e-10 * plane.to_multivector().amax() * k.amax()));
    }

    #[test]
    fn round_centre_and_normal_rates_match_central_differences(
        a in vec3(), b in vec3(), c in vec3(), d in vec3(), va in vec3(), vd in vec3(),
    ) {
        let h = 1e-6;
        let circle = |t: f64| Circle::through(&(a + va * t), &b, &c).map(|k| k.to_multivector());
        let sphere = |t: f64| Sphere::through(&a, &b, &c, &(d + vd * t)).map(|k| k.to_multivector());
        for x in [&circle as &dyn Fn(f64) -> Result<Multivector<f64>, _>, &sphere] {
            let (Ok(x0), Ok(xp), Ok(xm)) = (x(0.0), x(h), x(-h)) else { continue };
            let dx = (xp - xm) * (0.5 / h);
            let (Some((_, rate)), Some((cp, _)), Some((cm, _))) = (
                Motor::round_center_rate(&x0, &dx),
                Motor::round_center_rate(&xp, &dx),
                Motor::round_center_rate(&xm, &dx),
            ) else { continue };
            let fd = (cp - cm) / (2.0 * h);
            // Skip near-flat rounds, whose centre races away.
            prop_assume!(fd.norm() < 1e3);
            prop_assert!((rate - fd).norm() < 1e-5 * (1.0 + fd.norm()), "{rate} {fd}");
        }
        if let (Ok(x0), Ok(xp), Ok(xm)) = (circle(0.0), circle(h), circle(-h)) {
            let dx = (xp - xm) * (0.5 / h);
            let (_, rate) = Motor::circle_normal_rate(&x0, &dx);
            let fd = (Motor::circle_normal_rate(&xp, &dx).0 - Motor::circle_normal_rate(&xm, &dx).0) / (2.0 * h);
            prop_assert!((rate - fd).norm() < 1e-6 * (1.0 + fd.norm()));
        }
    }
}

proptest! {
    #[test]
    fn round_rates_read_what_the_single_readings_read(a in vec3(), b in vec3(), c in vec3(), d in vec3(), m in vec3()) {
        let moved = Motor::from_rotation_translation(&UnitQuaternion::from_scaled_axis(m * 0.1), &(m * 0.05));
        let rounds = [
            (Circle::through(&a, &b, &c).map(|k| (k.to_multivector(), k.transform(&moved).to_multivector())), true),
            (Sphere::through(&a, &b, &c, &d).map(|k| (k.to_multivector(), k.transform(&moved).to_multivector())), false),
        ];
        for (round, circle) in rounds {
            let Ok((x, y)) = round else { continue };
            let directions = [y, y - x];
            let zero = Vector3::zeros();
            let mut rates = [cdts_algebra::RoundReading { center: zero, squared_radius: 0.0, normal: zero }; 2];
            let Some(reading) = Motor::round_rates(&x, circle, &directions, &mut rates) else { continue };
            let (Some((center, _)), Some((r2, _))) = (Motor::round_center_rate(&x, &y), Motor::squared_radius_rate(&x, &y)) else { continue };
            let scale = 1.0 + center.norm() + r2.abs();
            prop_assert!((reading.center - center).norm() <= 1e-12 * scale && (reading.squared_radius - r2).abs() <= 1e-12 * scale);
            for (dx, rate) in directions.iter().zip(&rates) {
                let (_, dc) = Motor::round_center_rate(&x, dx).unwrap();
                let (_, dr2) = Motor::squared_radius_rate(&x, dx).unwrap();
                let dn = if circle { Motor::circle_normal_rate(&x, dx).1 } else { zero };
                let s = 1.0 + dc.norm() + dr2.abs() + dn.norm();
                prop_assert!((rate.center - dc).norm() <= 1e-12 * s, "{} {}", rate.center, dc);
                prop_assert!((rate.squared_radius - dr2).abs() <= 1e-12 * s && (rate.normal - dn).norm() <= 1e-12 * s);
            }
        }
    }
}
