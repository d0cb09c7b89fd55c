//! The cooperative task space of N chains: the mean motor's Jacobian against central differences
//! (2, 3 and 4 Pandas, every algebra and backend, random configurations and nearly equal
//! end-effector poses), the mean the same pose in every algebra, and bad input.

use cdts_algebra::finite_difference::central_jacobian;
use cdts_algebra::MotorBackend;
use cdts_algebra::MotorChart;
use cdts_algebra::Native;
use cdts_algebra::{Backend, LogConvention, MotorAlgebra, RigidMotion};
use cdts_api::each_backend;
use cdts_conformal::ConformalBackend;
use cdts_core::kinematics::Chain;
use cdts_core::multi_arm::CooperativeTaskSpace;
use cdts_core::robot::{panda, Pose};
use cdts_core::space::CdtsBackend;
use nalgebra::{DVector, UnitQuaternion, Vector3};

/// N Pandas on a circle of radius 0.6 m around the origin, facing its centre.
fn ring<A: MotorAlgebra<Scalar = f64>>(n: usize, convention: LogConvention) -> CooperativeTaskSpace<A> {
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
    CooperativeTaskSpace::new(chains, convention).unwrap()
}

fn configuration(n: usize, seed: f64) -> Vec<f64> {
    (0..7 * n).map(|i| 0.9 * ((i as f64 + 1.0) * seed).sin()).collect()
}

fn mean_fd_error<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(space: &CooperativeTaskSpace<A, B>, q: &[f64]) -> f64 {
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

/// The mean motor's finite-difference error for N chains, a convention, a backend and `q`.
type MeanError<'a> = &'a dyn Fn(usize, LogConvention, Backend, &[f64]) -> f64;

fn each_algebra(check: &dyn Fn(&str, MeanError<'_>)) {
    use cdts_api::with_backend;
    type Cga = cdts_cga::Motor<f64>;
    type Dq = cdts_dq::DualQuaternion<f64>;
    type Pga = cdts_pga::Motor<f64>;
    check("cga", &|n, c, b, q| with_backend!(b, B => mean_fd_error(&ring::<Cga>(n, c).with_backend::<B>(), q)));
    check("dq", &|n, c, b, q| with_backend!(b, B => mean_fd_error(&ring::<Dq>(n, c).with_backend::<B>(), q)));
    check("pga", &|n, c, b, q| with_backend!(b, B => mean_fd_error(&ring::<Pga>(n, c).with_backend::<B>(), q)));
}

#[test]
fn the_mean_motor_jacobian_is_its_derivative() {
    each_algebra(&|name, error| {
        for n in 2..=4 {
            for c in LogConvention::ALL {
                each_backend!(B => {
                let b = B::NAME;
                            for seed in [0.37, 1.3, 2.9] {
                                let e = error(n, c, b, &configuration(n, seed));
                                assert!(e < 1e-6, "{name} N={n} {c:?} {b:?} seed {seed}: {e:e}");
                            }
                            // Nearly equal end-effector orientations: every arm at the same configuration
                            // (their poses differ by the ring's rotation only), small rotations between.
                            let same: Vec<f64> = (0..n).flat_map(|_| configuration(1, 0.5)).collect();
                            let e = error(n, c, b, &same);
                            assert!(e < 1e-6, "{name} N={n} {c:?} {b:?} same configuration: {e:e}");
                        });
            }
        }
    });
}

#[test]
fn the_mean_is_one_pose_in_every_algebra_and_not_the_absolute_motor() {
    for n in 2..=4 {
        let q = configuration(n, 0.8);
        let pose = |t: nalgebra::Matrix4<f64>| t;
        let cga = ring::<cdts_cga::Motor<f64>>(n, LogConvention::Decoupled).with_backend::<Native>();
        let dq = ring::<cdts_dq::DualQuaternion<f64>>(n, LogConvention::Decoupled).with_backend::<Native>();
        let pga = ring::<cdts_pga::Motor<f64>>(n, LogConvention::Decoupled);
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
    let space = ring::<cdts_dq::DualQuaternion<f64>>(3, LogConvention::Decoupled);
    let mut s = space.state();
    assert!(space.evaluate(&[0.0; 20], &mut s).is_err());
    let mut q = vec![0.0; 21];
    q[15] = f64::NAN;
    let e = space.evaluate(&q, &mut s).unwrap_err();
    assert!(e.to_string().contains("joint 15"), "{e}");
}

mod primitive {
    use super::*;
    use cdts_algebra::{ConformalAlgebra, ConformalPrimitive};
    use cdts_conformal::point_pair::PointPairState;
    use cdts_conformal::primitive::CooperativePrimitiveState;
    use cdts_core::space::DualArm;

    type Cga = cdts_cga::Motor<f64>;

    fn primitive<B: ConformalBackend>(
        space: &CooperativeTaskSpace<Cga, B>,
        q: &[f64],
    ) -> CooperativePrimitiveState<Cga> {
        let mut s = space.state();
        space.evaluate(q, &mut s).unwrap();
        let dofs: Vec<usize> = space.chains().iter().map(|c| c.dof()).collect();
        let mut p = CooperativePrimitiveState::new(&dofs).unwrap();
        p.evaluate(&s).unwrap();
        p
    }

    fn fd_error<B: ConformalBackend>(space: &CooperativeTaskSpace<Cga, B>, q: &[f64]) -> f64 {
        let p = primitive(space, q);
        let f = |x: &DVector<f64>| DVector::from_vec(primitive(space, x.as_slice()).value);
        let fd = central_jacobian(f, &DVector::from_column_slice(q), 1e-6);
        (fd - &p.jacobian).amax() / (1.0 + p.jacobian.amax())
    }

    #[test]
    fn the_cooperative_primitive_jacobian_is_its_derivative() {
        for n in 2..=4 {
            each_backend!(B => {
            let b = B::NAME;
                    let space = ring::<Cga>(n, LogConvention::Decoupled).with_backend::<B>();
                    for seed in [0.37, 1.3, 2.9] {
                        let e = fd_error(&space, &configuration(n, seed));
                        assert!(e < 1e-6, "N={n} {b:?} seed {seed}: {e:e}");
                    }
                });
        }
    }

    #[test]
    fn near_degenerate_end_effectors_stay_finite_and_differentiable() {
        // Three arms in a row along y, same configuration: three collinear end effectors, the
        // circle a line; then nudged off the line by 1e-4 rad on one joint.
        let model = panda("panda_hand_tcp").unwrap();
        let row = |n: usize| {
            let chains = (0..n)
                .map(|k| {
                    Chain::<Cga>::new(
                        model.clone(),
                        &Pose { translation: Vector3::new(0.0, 0.4 * k as f64, 0.0), ..Pose::identity() },
                    )
                })
                .collect();
            CooperativeTaskSpace::new(chains, LogConvention::Decoupled).unwrap()
        };
        for n in [3, 4] {
            let mut q: Vec<f64> = (0..n).flat_map(|_| configuration(1, 0.5)).collect();
            let p = primitive(&row(n), &q);
            assert!(p.value.iter().chain(p.jacobian.iter()).all(|x| x.is_finite()), "N={n}");
            q[3] += 1e-4;
            let e = fd_error(&row(n), &q);
            assert!(e < 1e-6, "N={n} nudged: {e:e}");
        }
    }

    #[test]
    fn every_end_effector_lies_on_the_cooperative_primitive() {
        for n in [3, 4] {
            let p = primitive(&ring::<Cga>(n, LogConvention::Decoupled), &configuration(n, 1.1));
            let scale = p.value.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            for x in &p.points {
                // X ∧ X_c = 0 for a point on X_c (grade N + 1).
                let on: Vec<f64> = if n == 3 {
                    let circle = cdts_cga::Circle::from_coefficients(&p.value).unwrap();
                    Cga::wedge_point_circle(x, &circle).coefficients().to_vec()
                } else {
                    let sphere = cdts_cga::Sphere::from_coefficients(&p.value).unwrap();
                    let mut out = vec![0.0; 1];
                    Cga::outer_grade(&x.to_multivector(), &sphere.to_multivector(), 5, &mut out);
                    out
                };
                assert!(on.iter().all(|v| v.abs() < 1e-12 * (1.0 + scale)), "N={n}: {on:?}");
            }
        }
    }

    #[test]
    fn two_end_effectors_give_the_cdts_point_pair() {
        let space = ring::<Cga>(2, LogConvention::Decoupled);
        let q = configuration(2, 0.9);
        let p = primitive(&space, &q);
        let arms = DualArm::new(space.chains()[0].clone(), space.chains()[1].clone(), LogConvention::Decoupled);
        let mut s = arms.state();
        arms.evaluate(&q, &mut s).unwrap();
        let mut pair = PointPairState::<Cga>::new(7, 7);
        pair.evaluate(&s);
        let value_error = p.value.iter().zip(pair.value.coefficients()).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(value_error < 1e-15 && (&p.jacobian - &pair.jacobian).amax() < 1e-15);
    }

    fn ee_positions<B: ConformalBackend>(space: &CooperativeTaskSpace<Cga, B>, q: &[f64]) -> Vec<Vector3<f64>> {
        let mut s = space.state();
        space.evaluate(q, &mut s).unwrap();
        s.chains.iter().map(|c| c.ee.to_homogeneous().fixed_view::<3, 1>(0, 3).into_owned()).collect()
    }

    /// The radius of the round through the points, by elementary geometry (the experiments'
    /// independent checks, not the conformal code under test).
    fn radius_through(p: &[Vector3<f64>]) -> f64 {
        match p.len() {
            2 => 0.5 * (p[1] - p[0]).norm(),
            3 => cdts::experiments::multi::circle_through(p).2,
            _ => cdts::experiments::multi::sphere_through(p).unwrap().1,
        }
    }

    #[test]
    fn the_squared_radius_is_the_geometric_one_and_its_gradient_its_derivative() {
        for n in 2..=4 {
            let space = ring::<Cga>(n, LogConvention::Decoupled);
            for seed in [0.37, 1.3] {
                let q = configuration(n, seed);
                let (r2, gradient) = primitive(&space, &q).squared_radius().unwrap();
                let r = radius_through(&ee_positions(&space, &q));
                assert!((r2.sqrt() - r).abs() < 1e-12 * (1.0 + r), "N={n}: {} against {r}", r2.sqrt());
                let f = |x: &DVector<f64>| {
                    DVector::from_element(1, primitive(&space, x.as_slice()).squared_radius().unwrap().0)
                };
                let fd = central_jacobian(f, &DVector::from_column_slice(&q), 1e-6);
                let g = DVector::from_vec(gradient);
                let e = (fd.row(0).transpose() - &g).amax() / (1.0 + g.amax());
                assert!(e < 1e-6, "N={n} seed {seed}: {e:e}");
            }
        }
        // Three collinear end effectors: a line, no radius.
        let model = panda("panda_hand_tcp").unwrap();
        let chains = (0..3)
            .map(|k| {
                Chain::<Cga>::new(
                    model.clone(),
                    &Pose { translation: Vector3::new(0.0, 0.4 * k as f64, 0.0), ..Pose::identity() },
                )
            })
            .collect();
        let row = CooperativeTaskSpace::new(chains, LogConvention::Decoupled).unwrap();
        let q: Vec<f64> = (0..3).flat_map(|_| configuration(1, 0.5)).collect();
        let flat = primitive(&row, &q).squared_radius().map(|(r2, _)| r2);
        assert!(flat.is_none_or(|r2| r2.abs() > 1e6), "{flat:?}");
    }

    #[test]
    fn counts_other_than_two_to_four_are_refused() {
        for dofs in [vec![7], vec![7; 5]] {
            let e = CooperativePrimitiveState::<Cga>::new(&dofs).unwrap_err();
            assert!(e.to_string().contains("2, 3 or 4"));
        }
    }
}

#[test]
fn the_mean_motor_jacobian_is_its_derivative_for_ceiling_mounts() {
    // Upside-down bases (a half turn about x): the motors' signs as the poses give them. At the
    // ready pose the first arm's rotation is a half turn (its hemisphere is decided by rounding,
    // and the mean jumps there); its first joint turned -0.3 rad is off that equator.
    use cdts_algebra::Canonical;
    let model = panda("panda_hand_tcp").unwrap();
    let bases = cdts::experiments::multi::ceiling_bases(3);
    let mut q: Vec<f64> = (0..3).flat_map(|_| cdts_core::workcell::PANDA_READY).collect();
    q[0] -= 0.3;
    let chains = |b: &[Pose]| {
        b.iter().map(|b| cdts_core::kinematics::Chain::<cdts_cga::Motor<f64>>::new(model.clone(), b)).collect()
    };
    let native = CooperativeTaskSpace::new(chains(&bases), LogConvention::Decoupled).unwrap();
    let e = mean_fd_error(&native, &q);
    assert!(e < 1e-6, "native: {e:e}");
    let canonical: CooperativeTaskSpace<cdts_cga::Motor<f64>, Canonical> = CooperativeTaskSpace::new(
        bases.iter().map(|b| cdts_core::kinematics::Chain::new(model.clone(), b)).collect(),
        LogConvention::Decoupled,
    )
    .unwrap();
    let e = mean_fd_error(&canonical, &q);
    assert!(e < 1e-6, "canonical: {e:e}");
}
