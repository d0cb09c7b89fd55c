//! Numbers at the edges of the validity ranges: the dynamics of a Panda a thousand kilometres
//! from the origin equal its dynamics at the origin; URDF axes of any finite non-zero length
//! give the same joint; any finite revolute angle has one answer in both backends; and the
//! concyclic test of the cooperative similarity reads the shape, not the size.

use cdts_algebra::Canonical;
use cdts_algebra::MotorBackend;
use cdts_algebra::Native;
use cdts_algebra::{LogConvention, MotorAlgebra, RigidMotion};
use cdts_api::each_backend;
use cdts_conformal::similarity::{CooperativeSimilarityState, SimilarityError};
use cdts_core::dynamics::Dynamics;
use cdts_core::kinematics::KinematicsBackend;
use cdts_core::kinematics::{Chain, KinematicsError};
use cdts_core::multi_arm::CooperativeTaskSpace;
use cdts_core::robot::{panda, ArmModel, Pose, PANDA_URDF};
use nalgebra::{DMatrix, UnitQuaternion, Vector3};

type Cga = cdts_cga::Motor<f64>;
type Dq = cdts_dq::DualQuaternion<f64>;

/// The Panda's URDF with a fixed root joint placing `panda_link0` at `(l, l, l)`, turned a little
/// (so that gravity is not along the first axis).
fn panda_at(l: f64) -> ArmModel {
    let root = format!(
        r#"<robot name="panda">
  <link name="world"/>
  <joint name="root" type="fixed"><parent link="world"/><child link="panda_link0"/>
    <origin xyz="{l:e} {l:e} {l:e}" rpy="0.2 -0.1 0.3"/></joint>"#
    );
    ArmModel::from_urdf_str(&PANDA_URDF.replacen(r#"<robot name="panda">"#, &root, 1), "panda_hand_tcp").unwrap()
}

fn relative(a: &[f64], b: &[f64]) -> f64 {
    let norm = b.iter().fold(0.0_f64, |m, x| m.max(x.abs())).max(f64::MIN_POSITIVE);
    a.iter().zip(b).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs())) / norm
}

/// Mass matrix, RNEA and ABA of a dynamics at three states.
fn dynamics_results<A: MotorAlgebra<Scalar = f64>, B: KinematicsBackend>(d: &Dynamics<A, B>) -> Vec<[Vec<f64>; 3]> {
    let mut s = d.state();
    (0..3)
        .map(|k| {
            let q: Vec<f64> = (0..7).map(|i| ((k * 7 + i) as f64 * 0.37).sin() * 1.5).collect();
            let v: Vec<f64> = (0..7).map(|i| ((k + i) as f64 * 0.91).cos()).collect();
            let a: Vec<f64> = (0..7).map(|i| ((k * 3 + i) as f64 * 0.53).sin() * 2.0).collect();
            let (mut tau, mut ddq, mut m) = (vec![0.0; 7], vec![0.0; 7], DMatrix::zeros(7, 7));
            d.mass_matrix(&q, &mut s, &mut m).unwrap();
            d.rnea(&q, &v, &a, &mut s, &mut tau).unwrap();
            d.forward(&q, &v, &a, &mut s, &mut ddq).unwrap();
            [m.as_slice().to_vec(), tau, ddq]
        })
        .collect()
}

fn dynamics_far_away<A: MotorAlgebra<Scalar = f64>, B: KinematicsBackend>() {
    let backend = B::NAME;
    let at_origin = dynamics_results(&Dynamics::<A>::new(panda_at(0.0), &Pose::identity()).with_backend::<B>());
    for l in [1e3, 1e6] {
        // Placed by the URDF's root joint, and by the base pose.
        let by_urdf = Dynamics::<A>::new(panda_at(l), &Pose::identity()).with_backend::<B>();
        let base = Pose { rotation: UnitQuaternion::identity(), translation: Vector3::new(l, -l, l) };
        let by_base = Dynamics::<A>::new(panda_at(0.0), &base).with_backend::<B>();
        for far in [by_urdf, by_base] {
            for (near, far) in at_origin.iter().zip(dynamics_results(&far)) {
                for (name, (x, y)) in ["M", "rnea", "aba"].iter().zip(far.iter().zip(near)) {
                    let e = relative(x, y);
                    assert!(e <= 1e-12, "{name} at {l} m ({backend:?}): {e:e} relative");
                }
            }
        }
    }
}

#[test]
fn dynamics_far_from_the_origin_equals_the_dynamics_at_it() {
    each_backend!(B => {
        dynamics_far_away::<Cga, B>();
        dynamics_far_away::<Dq, B>();
    });
}

/// One revolute joint about `axis` as a URDF.
fn one_joint(axis: &str) -> ArmModel {
    let urdf = format!(
        r#"<robot name="r"><link name="a"/><link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="{axis}"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint></robot>"#
    );
    ArmModel::from_urdf_str(&urdf, "b").unwrap()
}

#[test]
fn urdf_axes_of_any_finite_length_are_the_same_joint() {
    let unit = Chain::<Cga>::new(one_joint("1 0 0"), &Pose::identity()).forward(&[0.3]).unwrap();
    for axis in ["1e200 0 0", "1e-160 0 0", "1e-300 0 0", "5e-324 0 0", "1.7e308 0 0"] {
        let model = one_joint(axis);
        assert_eq!(model.joints[0].axis.into_inner(), Vector3::x(), "{axis}");
        each_backend!(B => {
        let backend = B::NAME;
            let m = Chain::<Cga>::new(model.clone(), &Pose::identity()).with_backend::<B>().forward(&[0.3]).unwrap();
            let e = (m.coefficients() - unit.coefficients()).amax();
            assert!(e < 1e-16, "{axis} {backend:?}: {e:e}");
        });
    }
}

fn revolute_angles_have_one_answer<A: MotorAlgebra<Scalar = f64>>() {
    let model = panda("panda_hand_tcp").unwrap();
    let native = Chain::<A>::new(model.clone(), &Pose::identity()).with_backend::<Native>();
    let canonical = Chain::<A>::new(model, &Pose::identity()).with_backend::<Canonical>();
    for angle in [13.0, -40.0, 1e3, 1e15, 1.34e154, 1e200, -1e300, f64::MAX] {
        let q = [0.1, -0.4, angle, -1.9, 0.3, 1.7, angle];
        let (a, b) = (native.forward(&q).unwrap(), canonical.forward(&q).unwrap());
        let e = (a.coefficients() - b.coefficients()).amax();
        assert!(e < 1e-12, "{angle:e}: native and canonical differ by {e:e}");
    }
    // The double cover: 2π more turns the motor to its negative, 4π more is the same motor.
    let q = |x: f64| [0.1, -0.4, x, -1.9, 0.3, 1.7, 0.2];
    let tau = std::f64::consts::TAU;
    let (m, turned) = (native.forward(&q(20.0)).unwrap(), native.forward(&q(20.0 + tau)).unwrap());
    assert!((m.coefficients() + turned.coefficients()).amax() < 1e-13);
}

#[test]
fn every_finite_revolute_angle_has_one_answer_in_both_backends() {
    revolute_angles_have_one_answer::<Cga>();
    revolute_angles_have_one_answer::<Dq>();
    revolute_angles_have_one_answer::<cdts_pga::Motor<f64>>();
}

#[test]
fn prismatic_values_outside_the_length_range_are_refused_by_the_kinematics() {
    let urdf = r#"<robot name="r"><link name="a"/><link name="b"/>
  <joint name="j" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>"#;
    let model = ArmModel::from_urdf_str(urdf, "b").unwrap();
    each_backend!(B => {
        let _backend = B::NAME;
        let chain = Chain::<Cga>::new(model.clone(), &Pose::identity()).with_backend::<B>();
        assert!(chain.forward(&[1e6]).is_ok());
        for x in [1.1e6, 1e7, -1e300] {
            let e = chain.forward(&[x]).unwrap_err();
            assert_eq!(e, KinematicsError::OutOfRange { joint: 0, value: x });
            assert!(e.to_string().contains("outside the validity range of ±1e6 m"), "{e}");
        }
    });
}

/// Four Pandas whose end effectors are the corners of a regular tetrahedron of edge `size`.
fn tetrahedron(size: f64) -> Result<f64, SimilarityError> {
    let corners = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
    let scale = size / 8f64.sqrt();
    let bases: Vec<Pose> = corners
        .iter()
        .map(|c| Pose { rotation: UnitQuaternion::identity(), translation: Vector3::from(*c) * scale })
        .collect();
    let model = panda("panda_hand_tcp").unwrap();
    let chains = bases.iter().map(|b| Chain::<Cga>::new(model.clone(), b)).collect();
    let space = CooperativeTaskSpace::new(chains, LogConvention::Decoupled).unwrap();
    let q: Vec<f64> = (0..4).flat_map(|_| [0.1, -0.4, 0.2, -1.9, 0.3, 1.7, 0.2]).collect();
    let mut s = space.state();
    space.evaluate(&q, &mut s).unwrap();
    let mut v = CooperativeSimilarityState::new(&[7; 4], LogConvention::Decoupled).unwrap();
    v.evaluate(&s)?;
    Ok(v.radius)
}

#[test]
fn the_concyclic_test_reads_the_shape_not_the_size() {
    // Before the test was relative, edges of 2e-5 m and below, 6e4 m and above were "concyclic".
    // The radius itself is read from X_c, built from points about 1 m from the origin: at an
    // edge of 10 µm it keeps two digits (the wedge's cancellation), at 1 mm and above six.
    for (size, precision) in
        [(1e-5, 0.1), (2e-5, 0.1), (1e-3, 1e-6), (1.0, 1e-9), (1e3, 1e-9), (6e4, 1e-9), (1e5, 1e-9)]
    {
        // The circumradius of a regular tetrahedron is √(3/8) times its edge.
        let radius = tetrahedron(size).unwrap_or_else(|e| panic!("edge {size:e} m: {e}"));
        let expected = (3.0_f64 / 8.0).sqrt() * size;
        let e = (radius - expected).abs() / expected;
        assert!(e <= precision, "edge {size:e}: radius {radius:e}, expected {expected:e}");
    }
}

#[test]
fn a_mean_motor_failure_names_the_mean_motor_and_the_arm() {
    // In single precision a base a thousand kilometres away leaves the arm's motor far from
    // unit: the mean motor's logarithm of it is refused, and the message says which.
    type Cga32 = cdts_cga::Motor<f32>;
    let model = panda("panda_hand_tcp").unwrap();
    let far = Pose { rotation: UnitQuaternion::identity(), translation: Vector3::new(1e6, 0.0, 0.0) };
    let bases = [Pose::identity(), Pose::identity(), far];
    let chains = bases.iter().map(|b| Chain::<Cga32>::new(model.clone(), b)).collect();
    let space = CooperativeTaskSpace::new(chains, LogConvention::Decoupled).unwrap();
    let mut s = space.state();
    let q = [0.1_f32; 21];
    let e = space.evaluate(&q, &mut s).unwrap_err().to_string();
    assert!(e.starts_with("mean motor (arm 3 of 3): "), "{e}");
}
