//! The cooperative task space of N chains: the mean motor's Jacobian against central differences
//! (2, 3 and 4 Pandas, every algebra and backend, random configurations and nearly equal
//! end-effector poses), the mean the same pose in every algebra, and bad input.

use cdts_algebra::finite_difference::central_jacobian;
use cdts_algebra::{Backend, LogConvention, MotorAlgebra};
use cdts_core::cooperative::CooperativeTaskSpace;
use cdts_core::kinematics::Chain;
use cdts_core::robot::{panda, Pose};
use nalgebra::{DVector, UnitQuaternion, Vector3};

/// N Pandas on a circle of radius 0.6 m around the origin, facing its centre.
fn ring<A: MotorAlgebra<Scalar = f64>>(
    n: usize,
    convention: LogConvention,
    backend: Backend,
) -> CooperativeTaskSpace<A> {
    let model = panda("panda_hand_tcp").unwrap();
    let chains = (0..n)
        .map(|k| {
            let angle = std::f64::consts::TAU * k as f64 / n as f64;
            let base = Pose {
                rotation: UnitQuaternion::from_axis_angle(&Vector3::z_axis(), angle + std::f64::consts::PI),
                translation: Vector3::new(0.6 * angle.cos(), 0.6 * angle.sin(), 0.0),
            };
            Chain::<A>::new(model.clone(), &base)
        })
        .collect();
    CooperativeTaskSpace::new(chains, convention).unwrap().with_backend(backend)
}

fn configuration(n: usize, seed: f64) -> Vec<f64> {
    (0..7 * n).map(|i| 0.9 * ((i as f64 + 1.0) * seed).sin()).collect()
}

fn mean_fd_error<A: MotorAlgebra<Scalar = f64>>(space: &CooperativeTaskSpace<A>, q: &[f64]) -> f64 {
    let mut s = space.state();
    space.evaluate(q, &mut s).unwrap();
    let sign = s.mean.coefficients();
    let f = |x: &DVector<f64>| {
        let mut t = space.state();
        space.evaluate(x.as_slice(), &mut t).unwrap();
        // The same sheet of the double cover as at q.
        let c = t.mean.coefficients();
        DVector::from_column_slice((c * c.dot(&sign).signum()).as_slice())
    };
    let fd = central_jacobian(f, &DVector::from_column_slice(q), 1e-6);
    let scale = 1.0 + s.mean_jacobian.amax();
    (fd - &s.mean_jacobian).amax() / scale
}

fn each_algebra(check: &dyn Fn(&str, &dyn Fn(usize, LogConvention, Backend, &[f64]) -> f64)) {
    check("cga", &|n, c, b, q| mean_fd_error(&ring::<cdts_cga::Motor<f64>>(n, c, b), q));
    check("dq", &|n, c, b, q| mean_fd_error(&ring::<cdts_dq::DualQuaternion<f64>>(n, c, b), q));
    check("pga", &|n, c, b, q| mean_fd_error(&ring::<cdts_pga::Motor<f64>>(n, c, b), q));
}

#[test]
fn the_mean_motor_jacobian_is_its_derivative() {
    each_algebra(&|name, error| {
        for n in 2..=4 {
            for c in LogConvention::ALL {
                for b in Backend::ALL {
                    for seed in [0.37, 1.3, 2.9] {
                        let e = error(n, c, b, &configuration(n, seed));
                        assert!(e < 1e-6, "{name} N={n} {c:?} {b:?} seed {seed}: {e:e}");
                    }
                    // Nearly equal end-effector orientations: every arm at the same configuration
                    // (their poses differ by the ring's rotation only), small rotations between.
                    let same: Vec<f64> = (0..n).flat_map(|_| configuration(1, 0.5)).collect();
                    let e = error(n, c, b, &same);
                    assert!(e < 1e-6, "{name} N={n} {c:?} {b:?} same configuration: {e:e}");
                }
            }
        }
    });
}

#[test]
fn the_mean_is_one_pose_in_every_algebra_and_not_the_absolute_motor() {
    for n in 2..=4 {
        let q = configuration(n, 0.8);
        let pose = |t: nalgebra::Matrix4<f64>| t;
        let cga = ring::<cdts_cga::Motor<f64>>(n, LogConvention::Decoupled, Backend::Native);
        let dq = ring::<cdts_dq::DualQuaternion<f64>>(n, LogConvention::Decoupled, Backend::Native);
        let pga = ring::<cdts_pga::Motor<f64>>(n, LogConvention::Decoupled, Backend::Canonical);
        let (mut a, mut b, mut c) = (cga.state(), dq.state(), pga.state());
        cga.evaluate(&q, &mut a).unwrap();
        dq.evaluate(&q, &mut b).unwrap();
        pga.evaluate(&q, &mut c).unwrap();
        let (ta, tb, tc) = (pose(a.mean.to_homogeneous()), b.mean.to_homogeneous(), c.mean.to_homogeneous());
        assert!((ta - tb).amax() < 1e-12 && (tc - tb).amax() < 1e-12, "N={n}");
        if n == 2 {
            // Ma = M2 (M̃2 M1)^½ is the geodesic midpoint; the mean of the logarithms is not.
            let (m1, m2) = (b.chains[0].ee, b.chains[1].ee);
            let relative = m2.reverse().compose(&m1).with_positive_scalar();
            let half = relative.pow(0.5, LogConvention::Decoupled).unwrap();
            let absolute = m2.compose(&half).to_homogeneous();
            assert!((absolute - tb).amax() > 1e-3, "the two means coincide here: {}", (absolute - tb).amax());
        }
    }
}

#[test]
fn bad_input_is_a_typed_error() {
    let model = panda("panda_hand_tcp").unwrap();
    let one = vec![Chain::<cdts_dq::DualQuaternion<f64>>::new(model, &Pose::identity())];
    let e = CooperativeTaskSpace::new(one, LogConvention::Decoupled).unwrap_err();
    assert!(e.to_string().contains("at least 2 chains"));
    let space = ring::<cdts_dq::DualQuaternion<f64>>(3, LogConvention::Decoupled, Backend::Canonical);
    let mut s = space.state();
    assert!(space.evaluate(&[0.0; 20], &mut s).is_err());
    let mut q = vec![0.0; 21];
    q[15] = f64::NAN;
    let e = space.evaluate(&q, &mut s).unwrap_err();
    assert!(e.to_string().contains("joint 15"), "{e}");
}
