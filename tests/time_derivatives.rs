//! Time derivatives along a motion (`J̇ = Σ_k q̇_k ∂J/∂q_k`): the analytic FK Jacobian, the
//! geometric Jacobians in the three frames, `Jr` and `Ja` (both conventions), in every algebra
//! and backend, against central differences along the motion `(J(q + h q̇) - J(q - h q̇)) / 2h`
//! at random configurations and velocities, at the Panda's stretched (singular) configuration
//! and where the relative motor is the identity (the log's small-angle branch). The value parts
//! of the dual pass are the `f64` pass's results.

use cdts_algebra::{Canonical, CoefficientVector, LogConvention, Native};
use cdts_core::kinematics::{Chain, KinematicsError, Rates, TwistFrame};
use cdts_core::robot::{panda, Pose};
use cdts_core::space::{CdtsBackend, DualArm};
use cdts_core::workcell::{default_bases, DEFAULT_EE_FRAME};
use nalgebra::{DMatrix, Matrix6xX, UnitQuaternion, Vector3};
use proptest::prelude::*;

type Dq = cdts_dq::DualQuaternion<f64>;
type Cga = cdts_cga::Motor<f64>;
type Pga = cdts_pga::Motor<f64>;

/// Central-difference step along the motion, and the tolerance relative to the largest entry.
const STEP: f64 = 1e-5;
const RELATIVE: f64 = 1e-7;

fn assert_close(name: &str, analytic: &DMatrix<f64>, fd: &DMatrix<f64>) {
    let scale = fd.amax().max(analytic.amax()).max(1.0);
    let err = (analytic - fd).amax();
    assert!(err <= RELATIVE * scale, "{name}: |J̇ - FD| = {err:e} (scale {scale:e})");
}

fn moved(q: &[f64], dq: &[f64], h: f64) -> Vec<f64> {
    q.iter().zip(dq).map(|(x, v)| x + h * v).collect()
}

fn central<F: Fn(&[f64]) -> DMatrix<f64>>(f: F, q: &[f64], dq: &[f64]) -> DMatrix<f64> {
    (f(&moved(q, dq, STEP)) - f(&moved(q, dq, -STEP))) / (2.0 * STEP)
}

const FRAMES: [TwistFrame; 3] = [TwistFrame::World, TwistFrame::LocalWorldAligned, TwistFrame::Local];

fn twist_of<A: Rates>(m: &A, j: &DMatrix<f64>, frame: TwistFrame) -> DMatrix<f64> {
    let t = cdts_core::kinematics::twist_jacobian(m, j, frame);
    DMatrix::from_column_slice(6, t.ncols(), t.as_slice())
}

fn check_chain<A: Rates, B: CdtsBackend>(q: &[f64], dq: &[f64]) {
    let base =
        Pose { rotation: UnitQuaternion::from_euler_angles(0.3, -0.2, 0.7), translation: Vector3::new(0.2, -0.4, 0.1) };
    let chain = Chain::<A, B>::new(panda(DEFAULT_EE_FRAME).unwrap(), &base);
    let rates = chain.rates();
    let mut s = rates.state();
    rates.evaluate(q, dq, &mut s).unwrap();
    let mut plain = chain.state();
    chain.evaluate(q, &mut plain).unwrap();
    assert_eq!(s.jacobian, plain.jacobian, "the dual pass's values are the f64 pass's");
    assert_eq!(s.ee, plain.ee);
    let j = |x: &[f64]| {
        let mut st = chain.state();
        chain.evaluate(x, &mut st).unwrap();
        (st.ee, st.jacobian)
    };
    let name = format!("{} {:?}", A::NAME, B::NAME);
    assert_close(&format!("{name} J̇"), &s.jacobian_dot, &central(|x| j(x).1, q, dq));
    for frame in FRAMES {
        let analytic = s.twist_jacobian_derivative(frame);
        let analytic = DMatrix::from_column_slice(6, analytic.ncols(), analytic.as_slice());
        let fd = central(
            |x| {
                let (m, jj) = j(x);
                twist_of(&m, &jj, frame)
            },
            q,
            dq,
        );
        assert_close(&format!("{name} {frame:?} J̇"), &analytic, &fd);
    }
}

fn check_cdts<A: Rates, B: CdtsBackend>(arms: &DualArm<A, B>, q: &[f64], dq: &[f64]) {
    let rates = arms.rates();
    let mut s = rates.state();
    rates.evaluate(q, dq, &mut s).unwrap();
    let mut plain = arms.state();
    arms.evaluate(q, &mut plain).unwrap();
    assert_eq!(s.relative.0, plain.relative_jacobian);
    let d = (&s.absolute.0 - &plain.absolute_jacobian).amax();
    assert!(d <= 1e-15, "{} {:?}: Ja value differs by {d:e}", A::NAME, B::NAME);
    let eval = |x: &[f64]| {
        let mut st = arms.state();
        arms.evaluate(x, &mut st).unwrap();
        st
    };
    let name = format!("{} {:?} {:?}", A::NAME, B::NAME, arms.convention);
    assert_close(&format!("{name} J̇1"), &s.arm1.1, &central(|x| eval(x).arm1.jacobian, q, dq));
    assert_close(&format!("{name} J̇2"), &s.arm2.1, &central(|x| eval(x).arm2.jacobian, q, dq));
    assert_close(&format!("{name} J̇r"), &s.relative.1, &central(|x| eval(x).relative_jacobian, q, dq));
    assert_close(&format!("{name} J̇a"), &s.absolute.1, &central(|x| eval(x).absolute_jacobian, q, dq));
    let n = arms.dof();
    for frame in FRAMES {
        let mut out = Matrix6xX::zeros(n);
        s.relative_twist_jacobian_derivative_into(frame, &mut out);
        let fd = central(
            |x| {
                let t = eval(x).relative_twist_jacobian(frame);
                DMatrix::from_column_slice(6, n, t.as_slice())
            },
            q,
            dq,
        );
        assert_close(
            &format!("{name} {frame:?} relative twist J̇"),
            &DMatrix::from_column_slice(6, n, out.as_slice()),
            &fd,
        );
        s.absolute_twist_jacobian_derivative_into(frame, &mut out);
        let fd = central(
            |x| {
                let t = eval(x).absolute_twist_jacobian(frame);
                DMatrix::from_column_slice(6, n, t.as_slice())
            },
            q,
            dq,
        );
        assert_close(
            &format!("{name} {frame:?} absolute twist J̇"),
            &DMatrix::from_column_slice(6, n, out.as_slice()),
            &fd,
        );
    }
}

fn two<A: Rates, B: CdtsBackend>(bases: &[Pose; 2], convention: LogConvention) -> DualArm<A, B> {
    let model = panda(DEFAULT_EE_FRAME).unwrap();
    DualArm::new(Chain::new(model.clone(), &bases[0]), Chain::new(model, &bases[1]), convention)
}

fn every_cdts(bases: &[Pose; 2], q: &[f64], dq: &[f64]) {
    for c in LogConvention::ALL {
        check_cdts(&two::<Dq, Native>(bases, c), q, dq);
        check_cdts(&two::<Cga, Native>(bases, c), q, dq);
        check_cdts(&two::<Pga, Native>(bases, c), q, dq);
        check_cdts(&two::<Dq, Canonical>(bases, c), q, dq);
        check_cdts(&two::<Cga, Canonical>(bases, c), q, dq);
        check_cdts(&two::<Pga, Canonical>(bases, c), q, dq);
    }
}

fn every_chain(q: &[f64], dq: &[f64]) {
    check_chain::<Dq, Native>(q, dq);
    check_chain::<Cga, Native>(q, dq);
    check_chain::<Pga, Native>(q, dq);
    check_chain::<Dq, Canonical>(q, dq);
    check_chain::<Cga, Canonical>(q, dq);
    check_chain::<Pga, Canonical>(q, dq);
}

fn joints(n: usize, scale: f64) -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(-scale..scale, n)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn chain_rates_match_central_differences(q in joints(7, 2.5), dq in joints(7, 2.0)) {
        every_chain(&q, &dq);
    }

    #[test]
    fn cdts_rates_match_central_differences(q in joints(14, 2.5), dq in joints(14, 2.0)) {
        every_cdts(&default_bases(), &q, &dq);
    }
}

/// `a` equals `b` to `1e-12` relative to the larger entry (at least 1).
fn assert_same(name: &str, a: &DMatrix<f64>, b: &DMatrix<f64>) {
    let scale = a.amax().max(b.amax()).max(1.0);
    let err = (a - b).amax();
    assert!(err <= 1e-12 * scale, "{name}: own rates and the dual pass differ by {err:e} (scale {scale:e})");
}

fn coefficients<A: Rates>(m: &A) -> DMatrix<f64> {
    let c = m.coefficients();
    DMatrix::from_column_slice(c.as_slice().len(), 1, c.as_slice())
}

/// The native backend's own rates (`blade_rates.rs`: `J̇_i = V_{<i} J_i + W_i U_i` in the
/// chain, the products' rates and the exp-log chain's rate in the CDTS) are the pass over dual
/// numbers, to rounding, for every algebra and convention.
fn own_rates_match_the_dual_pass<A: Rates>(bases: &[Pose; 2], q: &[f64], dq: &[f64]) -> bool {
    let chain = Chain::<A, Native>::new(panda(DEFAULT_EE_FRAME).unwrap(), &bases[0]);
    let rates = chain.rates();
    let (mut own, mut dual) = (rates.state(), rates.state());
    rates.evaluate(&q[..7], &dq[..7], &mut own).unwrap();
    rates.evaluate_dual(&q[..7], &dq[..7], &mut dual).unwrap();
    let name = A::NAME;
    assert_same(&format!("{name} J"), &own.jacobian, &dual.jacobian);
    assert_same(&format!("{name} J̇"), &own.jacobian_dot, &dual.jacobian_dot);
    assert_same(&format!("{name} Ṁ"), &coefficients(&own.ee_rate), &coefficients(&dual.ee_rate));
    let mut flipped = false;
    for convention in LogConvention::ALL {
        let arms = two::<A, Native>(bases, convention);
        let rates = arms.rates();
        let (mut own, mut dual) = (rates.state(), rates.state());
        rates.evaluate(q, dq, &mut own).unwrap();
        rates.evaluate_dual(q, dq, &mut dual).unwrap();
        let name = format!("{name} {convention:?}");
        for (part, a, b) in [
            ("J1", &own.arm1, &dual.arm1),
            ("J2", &own.arm2, &dual.arm2),
            ("Jr", &own.relative, &dual.relative),
            ("Ja", &own.absolute, &dual.absolute),
        ] {
            assert_same(&format!("{name} {part}"), &a.0, &b.0);
            assert_same(&format!("{name} {part} rate"), &a.1, &b.1);
        }
        for (part, a, b) in [
            ("Mr", own.relative_motor(), dual.relative_motor()),
            ("Ṁr", own.relative_rate(), dual.relative_rate()),
            ("Ma", own.absolute_motor(), dual.absolute_motor()),
            ("Ṁa", own.absolute_rate(), dual.absolute_rate()),
        ] {
            assert_same(&format!("{name} {part}"), &coefficients(&a), &coefficients(&b));
        }
        let mut plain = arms.state();
        arms.evaluate(q, &mut plain).unwrap();
        let raw = plain.arm2.ee.reverse().compose(&plain.arm1.ee);
        flipped |= (coefficients(&plain.relative) + coefficients(&raw)).amax() < 1e-12;
    }
    flipped
}

fn own_rates_in_every_algebra(bases: &[Pose; 2], q: &[f64], dq: &[f64]) -> bool {
    let flips = [
        own_rates_match_the_dual_pass::<Dq>(bases, q, dq),
        own_rates_match_the_dual_pass::<Cga>(bases, q, dq),
        own_rates_match_the_dual_pass::<Pga>(bases, q, dq),
    ];
    assert!(flips.iter().all(|&f| f == flips[0]), "the algebras disagree on the sheet of Mr");
    flips[0]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn own_rates_are_the_dual_pass(q in joints(14, 2.5), dq in joints(14, 2.0)) {
        own_rates_in_every_algebra(&default_bases(), &q, &dq);
    }
}

/// The own rates at the stretched singularity, where `Mr` is the identity, and on the other
/// sheet of the double cover (arm 2's base turned by 300° about z: `M̃2 M1` has a negative
/// scalar part, and `Mr` is its antipode).
#[test]
fn own_rates_at_the_special_configurations() {
    let dq: Vec<f64> = (0..14).map(|k| 0.4 * (k as f64 * 1.3).sin()).collect();
    own_rates_in_every_algebra(&default_bases(), &[0.0; 14], &dq);
    let q7 = [0.1, -0.4, 0.2, -2.0, 0.1, 1.7, 0.6];
    let q: Vec<f64> = q7.iter().chain(&q7).copied().collect();
    own_rates_in_every_algebra(&[Pose::identity(), Pose::identity()], &q, &dq);
    let half = 150f64.to_radians();
    let rotation = UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(half.cos(), 0.0, 0.0, half.sin()));
    let turned = Pose { rotation, translation: Vector3::x() };
    assert!(own_rates_in_every_algebra(&[Pose::identity(), turned], &q, &dq), "Mr is not on the other sheet");
    every_cdts(&[Pose::identity(), turned], &q, &dq);
}

/// The Panda stretched upright (joints 1, 3, 5 and 7 on one line: the Jacobian loses rank).
#[test]
fn rates_at_the_stretched_singularity() {
    let dq = [0.3, -0.5, 0.2, 0.7, -0.4, 0.6, -0.1];
    every_chain(&[0.0; 7], &dq);
    let q = [0.0; 14];
    let dq2: Vec<f64> = dq.iter().chain(&dq).map(|v| v * 0.9).collect();
    every_cdts(&default_bases(), &q, &dq2);
}

/// Both arms on one base in one configuration: `Mr` is the identity, its log in the series
/// branch, while the arms move apart.
#[test]
fn rates_where_the_relative_motor_is_the_identity() {
    let q7 = [0.1, -0.4, 0.2, -2.0, 0.1, 1.7, 0.6];
    let q: Vec<f64> = q7.iter().chain(&q7).copied().collect();
    let dq = [0.2, -0.1, 0.3, 0.1, -0.2, 0.4, 0.1, -0.3, 0.2, 0.1, 0.3, -0.1, 0.2, 0.5];
    let base = Pose::identity();
    every_cdts(&[base, base], &q, &dq);
}

/// Velocities of the wrong length or not finite are typed errors.
#[test]
fn bad_velocities_are_refused() {
    let chain = Chain::<Dq>::new(panda(DEFAULT_EE_FRAME).unwrap(), &Pose::identity());
    let rates = chain.rates();
    let mut s = rates.state();
    assert_eq!(
        rates.evaluate(&[0.0; 7], &[0.0; 6], &mut s),
        Err(KinematicsError::VelocityDimension { expected: 7, found: 6 })
    );
    let mut dq = [0.0; 7];
    dq[3] = f64::NAN;
    assert_eq!(rates.evaluate(&[0.0; 7], &dq, &mut s), Err(KinematicsError::NonFiniteVelocity { joint: 3 }));
    let arms = two::<Dq, Native>(&default_bases(), LogConvention::Decoupled);
    let rates = arms.rates();
    let mut s = rates.state();
    let mut dq = [0.0; 14];
    dq[9] = f64::INFINITY;
    assert!(rates.evaluate(&[0.0; 14], &dq, &mut s).is_err());
}

/// The time derivative of every task's Jacobian: the task built for the dual-number state
/// ([`TaskBuilder`], the same spec), evaluated on the CDTS at `q + ε q̇`.
mod tasks {
    use super::*;
    use cdts_algebra::dual::{along_into, Dual};
    use cdts_api::tasks::{TaskBuilder, TaskSpec};
    use cdts_conformal::point_pair::PointPairState;
    use cdts_conformal::state::ConformalDualArm;
    use cdts_core::tasks::{Evaluator, MotorSource, Residual};

    fn specs() -> Vec<TaskSpec> {
        let (x, z) = (Vector3::x(), Vector3::z());
        let p = Vector3::new(0.4, 0.1, 0.3);
        let (rotation, translation) = (UnitQuaternion::from_scaled_axis(Vector3::new(0.3, -1.2, 0.4)), p);
        vec![
            TaskSpec::ReachPose { source: MotorSource::Relative, rotation, translation },
            TaskSpec::ReachPose { source: MotorSource::Absolute, rotation, translation },
            TaskSpec::Position { source: MotorSource::Arm1, target: p },
            TaskSpec::Distance(0.3),
            TaskSpec::PointOnPlane { source: MotorSource::Arm2, normal: z, offset: 0.4 },
            TaskSpec::PointOnSphere { source: MotorSource::Arm1, center: p, radius: 0.2 },
            TaskSpec::LineAlignment { lines: [(Vector3::zeros(), x), (Vector3::new(0.1, 0.0, -0.03), z)] },
            TaskSpec::AbsoluteAxis(z),
            TaskSpec::CooperativePoint(p),
            TaskSpec::PointPairInCircle { center: p, normal: z, radius: 0.2 },
            TaskSpec::PointPairInSphere { center: p, radius: 0.2 },
            TaskSpec::PointPairInPlane { normal: z, offset: 0.4 },
            TaskSpec::JointTarget(vec![0.1; 14]),
        ]
    }

    fn jacobian<E: Evaluator>(
        e: &E,
        task: &dyn Residual<E::State>,
        q: &[cdts_core::tasks::ScalarOf<E::State>],
    ) -> DMatrix<cdts_core::tasks::ScalarOf<E::State>>
    where
        E::State: cdts_core::tasks::CdtsView,
    {
        let mut s = e.new_state();
        e.evaluate(q, &mut s).unwrap();
        let (mut v, mut j) = (vec![nalgebra::zero(); task.dim()], DMatrix::zeros(task.dim(), q.len()));
        task.evaluate(&s, &mut v, (&mut j).into()).unwrap();
        j
    }

    fn check<E: Evaluator, F: Evaluator>(name: &str, e: &E, f: &F, q: &[f64], dq: &[f64])
    where
        E::State: TaskBuilder + cdts_core::tasks::CdtsView<Algebra: cdts_algebra::RigidMotion<Scalar = f64>>,
        F::State: TaskBuilder + cdts_core::tasks::CdtsView<Algebra: cdts_algebra::RigidMotion<Scalar = Dual>>,
    {
        let mut qd = vec![Dual::from(0.0); q.len()];
        along_into(q, dq, &mut qd);
        let mut count = 0;
        for spec in specs() {
            let (Ok(plain), Ok(dual)) = (E::State::task(&spec), F::State::task(&spec)) else { continue };
            let jd = jacobian(f, dual.as_ref(), &qd);
            let rate = jd.map(|d| d.eps);
            let fd = central(|x| jacobian(e, plain.as_ref(), x), q, dq);
            assert_close(&format!("{name} {spec:?} J̇"), &rate, &fd);
            let values = (jd.map(|d| d.re) - jacobian(e, plain.as_ref(), q)).amax();
            assert!(values <= 1e-14, "{name} {spec:?}: values differ by {values:e}");
            count += 1;
        }
        assert!(count >= 8, "{name}: only {count} tasks expressed");
    }

    fn every<B: cdts_conformal::ConformalBackend>(q: &[f64], dq: &[f64]) {
        let c = LogConvention::Decoupled;
        let cga = two::<Cga, B>(&default_bases(), c);
        check("cga", &ConformalDualArm(cga.clone()), &ConformalDualArm(cga.rates().arms().clone()), q, dq);
        let dq_arms = two::<Dq, B>(&default_bases(), c);
        check("dq", &dq_arms, dq_arms.rates().arms(), q, dq);
        let pga = two::<Pga, B>(&default_bases(), c);
        check("pga", &pga, pga.rates().arms(), q, dq);
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

        #[test]
        fn task_rates_match_central_differences(q in joints(14, 2.5), dq in joints(14, 2.0)) {
            every::<Native>(&q, &dq);
            every::<Canonical>(&q, &dq);
        }

        /// The cooperative point pair (CGA): `Ṗ_cdts` and the time derivative of its Jacobian.
        #[test]
        fn point_pair_rates_match_central_differences(q in joints(14, 2.5), dq in joints(14, 2.0)) {
            let arms = two::<Cga, Native>(&default_bases(), LogConvention::Decoupled);
            let rates = arms.rates();
            let mut s = rates.state();
            rates.evaluate_dual(&q, &dq, &mut s).unwrap();
            let mut pair = PointPairState::<cdts_cga::Motor<Dual>>::new(7, 7);
            pair.evaluate(&s.dual);
            let jac = |x: &[f64]| {
                let mut st = arms.state();
                arms.evaluate(x, &mut st).unwrap();
                let mut p = PointPairState::new(7, 7);
                p.evaluate(&st);
                p.jacobian
            };
            assert_close("point pair J̇", &pair.jacobian.map(|d| d.eps), &central(jac, &q, &dq));
        }
    }
}

/// N arms: the mean motor's Jacobian and the cooperative circle's and sphere's (CGA) time
/// derivatives, by the same N-arm code over dual numbers, against central differences.
mod cooperative {
    use super::*;
    use cdts_algebra::dual::{along_into, Dual};
    use cdts_conformal::primitive::CooperativePrimitiveState;
    use cdts_core::multi_arm::CooperativeTaskSpace;

    fn bases(n: usize) -> Vec<Pose> {
        (0..n)
            .map(|k| {
                let angle = k as f64 * std::f64::consts::TAU / n as f64;
                Pose {
                    rotation: UnitQuaternion::from_euler_angles(0.0, 0.0, angle + std::f64::consts::PI),
                    translation: Vector3::new(0.7 * angle.cos(), 0.7 * angle.sin(), 0.0),
                }
            })
            .collect()
    }

    fn space<A: cdts_algebra::MotorAlgebra>(n: usize) -> CooperativeTaskSpace<A> {
        let model = panda(DEFAULT_EE_FRAME).unwrap();
        CooperativeTaskSpace::new(
            bases(n).iter().map(|b| Chain::new(model.clone(), b)).collect(),
            LogConvention::Decoupled,
        )
        .unwrap()
    }

    fn check(n: usize, q: &[f64], dq: &[f64]) {
        let plain = space::<Cga>(n);
        let dual = space::<cdts_cga::Motor<Dual>>(n);
        let mut qd = vec![Dual::from(0.0); q.len()];
        along_into(q, dq, &mut qd);
        let mut s = dual.state();
        dual.evaluate(&qd, &mut s).unwrap();
        let mut primitive = CooperativePrimitiveState::<cdts_cga::Motor<Dual>>::new(&vec![7; n]).unwrap();
        primitive.evaluate(&s).unwrap();
        let evaluate = |x: &[f64]| {
            let mut st = plain.state();
            plain.evaluate(x, &mut st).unwrap();
            let mut p = CooperativePrimitiveState::<Cga>::new(&vec![7; n]).unwrap();
            p.evaluate(&st).unwrap();
            (st.mean_jacobian, p.jacobian)
        };
        let mean = s.mean_jacobian.map(|d| d.eps);
        assert_close(&format!("{n} arms: mean motor J̇"), &mean, &central(|x| evaluate(x).0, q, dq));
        let rate = primitive.jacobian.map(|d| d.eps);
        assert_close(&format!("{n} arms: cooperative primitive J̇"), &rate, &central(|x| evaluate(x).1, q, dq));
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 8, ..ProptestConfig::default() })]

        #[test]
        fn mean_and_primitive_rates_match_central_differences(q in joints(28, 1.5), dq in joints(28, 1.0)) {
            check(3, &q[..21], &dq[..21]);
            check(4, &q, &dq);
        }
    }
}
