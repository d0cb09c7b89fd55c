//! Each algebra's own readings against the chart's, and the native backend's independence from
//! the chart: a native evaluation (kinematics, CDTS, geometric Jacobians, tasks) converts
//! nothing to or from the canonical chart.

mod common;

use cdts_algebra::conformance::own_readings_disagreement;
use cdts_algebra::own::chart_conversions;
use cdts_algebra::{Canonical, Generator, LogConvention, MotorAlgebra, Native, RigidMotion};
use cdts_core::kinematics::{Chain, TwistFrame};
use cdts_core::robot::Pose;
use cdts_core::space::CdtsBackend;
use cdts_core::space::DualArm;
use nalgebra::Matrix6xX;
use proptest::prelude::*;

type Cga = cdts_cga::Motor<f64>;
type Dq = cdts_dq::DualQuaternion<f64>;
type Pga = cdts_pga::Motor<f64>;

fn readings<A: MotorAlgebra<Scalar = f64>>(g: &Generator<f64>, dg: &Generator<f64>) -> f64 {
    let (m, je) = A::exp_with_jacobian(g, LogConvention::Decoupled);
    let rate = A::from_coefficients(&(je * dg));
    let mut worst = own_readings_disagreement(&m, &rate);
    // The equator of the hemisphere rule: a half turn about each axis, both signs.
    for axis in 0..3 {
        let mut half_turn = Generator::zeros();
        half_turn[axis] = std::f64::consts::FRAC_PI_2;
        let h = A::exp(&A::GENERATOR_CHART.from_canonical(&half_turn), LogConvention::Decoupled);
        let negated = A::from_coefficients(&-h.coefficients());
        worst = worst.max(own_readings_disagreement(&h, &rate)).max(own_readings_disagreement(&negated, &rate));
    }
    worst
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn own_readings_agree_with_the_chart(g in common::principal_generator::<Dq>(), dg in common::principal_generator::<Dq>()) {
        for (name, e) in [("cga", readings::<Cga>(&g, &dg)), ("dq", readings::<Dq>(&g, &dg)), ("pga", readings::<Pga>(&g, &dg))] {
            prop_assert!(e < 1e-12, "{name}: own readings differ from the chart's by {e:e}");
        }
    }
}

/// The chart conversions one CDTS evaluation, its geometric Jacobians and a task make.
fn conversions<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>() -> u64 {
    let (b1, b2) =
        (Pose::from_xyz_rpy([0.0, 0.3, 0.0], [0.1, 0.0, 0.2]), Pose::from_xyz_rpy([0.0, -0.3, 0.1], [0.0, 0.3, -0.1]));
    let model = cdts_core::robot::panda(cdts_core::workcell::DEFAULT_EE_FRAME).unwrap();
    let arms = DualArm::new(Chain::<A, B>::new(model.clone(), &b1), Chain::new(model, &b2), LogConvention::Decoupled);
    let q = [0.1, -0.4, 0.3, -2.0, 0.2, 1.8, 0.7, -0.2, -0.5, 0.1, -1.9, -0.1, 1.6, 0.9];
    let mut state = arms.state();
    let mut twist = Matrix6xX::zeros(14);
    let before = chart_conversions();
    arms.evaluate(&q, &mut state).unwrap();
    for frame in [TwistFrame::World, TwistFrame::LocalWorldAligned, TwistFrame::Local] {
        state.relative_twist_jacobian_into(frame, &mut twist);
        state.absolute_twist_jacobian_into(frame, &mut twist);
    }
    chart_conversions() - before
}

#[test]
fn a_native_evaluation_converts_nothing_through_the_chart() {
    assert_eq!(conversions::<Cga, Native>(), 0);
    assert_eq!(conversions::<Dq, Native>(), 0);
    assert_eq!(conversions::<Pga, Native>(), 0);
    // The counter counts: the canonical backend converts every motor it reads and writes.
    assert!(conversions::<Cga, Canonical>() > 0);
}

#[test]
fn native_bases_upside_down_are_the_canonical_ones() {
    // A ceiling mount: a half turn about x after a turn about z (the scalar part is ~6e-17).
    use nalgebra::{UnitQuaternion, Vector3};
    let model = cdts_core::robot::panda(cdts_core::workcell::DEFAULT_EE_FRAME).unwrap();
    for yaw in [0.0, 2.0944, 4.18879] {
        let rotation = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw)
            * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
        let base = Pose { rotation, translation: Vector3::new(0.5, 0.2, 1.2) };
        let native =
            Chain::<Cga, Native>::new(model.clone(), &base).forward(&cdts_core::workcell::PANDA_READY).unwrap();
        let canonical =
            Chain::<Cga, Canonical>::new(model.clone(), &base).forward(&cdts_core::workcell::PANDA_READY).unwrap();
        let d = (native.coefficients() - canonical.coefficients()).amax();
        assert!(d < 1e-14, "yaw {yaw}: native and canonical differ by {d:e}");
    }
}
