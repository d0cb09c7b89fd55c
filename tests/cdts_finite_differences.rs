//! Finite differences judge every CDTS derivative, at random configurations and at the singular
//! ones: the stretched arm, `Mr` near the identity, relative rotation angles near π and near a
//! full turn; analytic (8 x n) and geometric (6 x n, every frame) Jacobians, both algebras.

use cdts_algebra::MotorChart;
mod common;

use cdts_algebra::finite_difference::relative_error;
use cdts_algebra::{LogConvention, MotorAlgebra, RigidMotion};
use cdts_api::each_backend;
use cdts_cga::Motor;
use cdts_core::kinematics::{Chain, TwistFrame};
use cdts_core::robot::{panda, Pose};
use cdts_core::space::{CdtsBackend, CdtsState, DualArm};
use cdts_dq::DualQuaternion;
use common::cdts_fd_errors;
use nalgebra::{DMatrix, Matrix3, Matrix6xX, UnitQuaternion, Vector3};
use proptest::prelude::*;
use proptest::strategy::ValueTree;
use std::f64::consts::PI;

type Dq = DualQuaternion<f64>;
type Cga = Motor<f64>;
type Pga = cdts_pga::Motor<f64>;

const Q: [f64; 7] = [0.2, -0.4, 0.3, -2.0, 0.5, 1.9, -0.6];
const STRETCHED: [f64; 7] = [0.0; 7];

fn arms<A: MotorAlgebra<Scalar = f64>>(b1: &Pose, b2: &Pose, c: LogConvention) -> DualArm<A> {
    let model = panda("panda_hand_tcp").unwrap();
    DualArm::new(Chain::new(model.clone(), b1), Chain::new(model, b2), c)
}

fn workcell<A: MotorAlgebra<Scalar = f64>>(c: LogConvention) -> DualArm<A> {
    let b1 = Pose { translation: Vector3::new(0.0, 0.4, 0.0), ..Pose::identity() };
    let b2 = Pose {
        translation: Vector3::new(0.1, -0.4, 0.05),
        rotation: UnitQuaternion::from_scaled_axis(Vector3::new(0.1, 0.2, -0.4)),
    };
    arms(&b1, &b2, c)
}

fn joined(a: &[f64], b: &[f64]) -> Vec<f64> {
    a.iter().chain(b).copied().collect()
}

/// Arm 2 equal to arm 1 on the same base with its last joint turned by `delta`: `Mr` is a
/// rotation by `-delta` about the flange axis.
fn relative_turn(delta: f64) -> Vec<f64> {
    let mut q2 = Q;
    q2[6] += delta;
    joined(&Q, &q2)
}

fn assert_fd<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(arms: &DualArm<A, B>, q: &[f64], tol: f64, what: &str) {
    let errs = cdts_fd_errors(arms, q);
    let b = arms.backend();
    assert!(errs.iter().all(|e| *e < tol), "{} {b} {what}: [J1, J2, Jr, Ja] errors {errs:?}", A::NAME);
    let twist = twist_fd_error(arms, q);
    assert!(twist < tol, "{} {b} {what}: geometric Jacobians error {twist}", A::NAME);
}

/// `[ṫ; ω]` of a motor-valued map by central differences (LOCAL_WORLD_ALIGNED), then World and
/// Local from it by the textbook frame changes.
fn twist_fd<A: MotorAlgebra<Scalar = f64>>(f: impl Fn(&[f64]) -> A, q: &[f64], frame: TwistFrame) -> Matrix6xX<f64> {
    let h = 1e-6;
    let (r0, t0) = f(q).to_rotation_translation();
    let mut out = Matrix6xX::zeros(q.len());
    for k in 0..q.len() {
        let shifted = |s: f64| {
            let mut x = q.to_vec();
            x[k] += s;
            f(&x).to_rotation_translation()
        };
        let ((rp, tp), (rm, tm)) = (shifted(h), shifted(-h));
        let dt = (tp - tm) / (2.0 * h);
        // The skew part of R+ R-ᵀ = exp([ω] 2h): acos-based axis-angle loses half the digits here.
        let d = rp * rm.transpose();
        let w = Vector3::new(d[(2, 1)] - d[(1, 2)], d[(0, 2)] - d[(2, 0)], d[(1, 0)] - d[(0, 1)]) / (4.0 * h);
        let (v, w) = match frame {
            TwistFrame::LocalWorldAligned => (dt, w),
            TwistFrame::World => (dt - w.cross(&t0), w),
            TwistFrame::Local => (r0.transpose() * dt, r0.transpose() * w),
        };
        out.fixed_view_mut::<3, 1>(0, k).copy_from(&v);
        out.fixed_view_mut::<3, 1>(3, k).copy_from(&w);
    }
    out
}

fn dense(m: &Matrix6xX<f64>) -> DMatrix<f64> {
    DMatrix::from_iterator(6, m.ncols(), m.iter().copied())
}

fn twist_fd_error<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(arms: &DualArm<A, B>, q: &[f64]) -> f64 {
    let mut s = arms.state();
    arms.evaluate(q, &mut s).unwrap();
    let at = |x: &[f64]| {
        let mut t = arms.state();
        arms.evaluate(x, &mut t).unwrap();
        t
    };
    let mut worst = 0.0_f64;
    for frame in [TwistFrame::World, TwistFrame::LocalWorldAligned, TwistFrame::Local] {
        let relative = twist_fd(|x| at(x).relative, q, frame);
        let absolute = twist_fd(|x| at(x).absolute, q, frame);
        worst = worst
            .max(relative_error(&dense(&s.relative_twist_jacobian(frame)), &dense(&relative)))
            .max(relative_error(&dense(&s.absolute_twist_jacobian(frame)), &dense(&absolute)));
    }
    worst
}

#[test]
fn jacobians_at_random_configurations() {
    let mut rng = proptest::test_runner::TestRunner::deterministic();
    let model = panda("panda_hand_tcp").unwrap();
    let ranges: Vec<_> = model.joints.iter().map(|j| j.lower..j.upper).collect();
    for _ in 0..16 {
        let q = (ranges.clone(), ranges.clone()).new_tree(&mut rng).unwrap().current();
        let q = joined(&q.0, &q.1);
        for c in LogConvention::ALL {
            each_backend!(B => {
                assert_fd(&workcell::<Cga>(c).with_backend::<B>(), &q, 1e-6, "random");
                assert_fd(&workcell::<Dq>(c).with_backend::<B>(), &q, 1e-6, "random");
                assert_fd(&workcell::<Pga>(c).with_backend::<B>(), &q, 1e-6, "random");
            });
        }
    }
}

#[test]
fn jacobians_at_singular_configurations() {
    let same = Pose::identity();
    for c in LogConvention::ALL {
        each_backend!(B => singular_configurations::<B>(c, &same));
    }
}

fn singular_configurations<B: CdtsBackend>(c: LogConvention, same: &Pose) {
    {
        // Both arms stretched upright: joints 1, 3, 5 and 7 are aligned.
        assert_fd(&workcell::<Cga>(c).with_backend::<B>(), &joined(&STRETCHED, &STRETCHED), 1e-6, "stretched");
        assert_fd(&workcell::<Dq>(c).with_backend::<B>(), &joined(&STRETCHED, &Q), 1e-6, "stretched arm 1");
        for (delta, what) in [
            (1e-5, "Mr near the identity"),
            (0.0, "Mr = identity"),
            (PI - 1e-3, "relative angle just below π"),
            (PI + 1e-3, "relative angle just above π (the other hemisphere)"),
            (2.0 * PI - 1e-2, "a turn of nearly 2π (Mr near the identity)"),
            (2.0 * PI, "a full turn (Mr = identity)"),
        ] {
            let q = relative_turn(delta);
            assert_fd(&arms::<Cga>(same, same, c).with_backend::<B>(), &q, 1e-5, what);
            assert_fd(&arms::<Dq>(same, same, c).with_backend::<B>(), &q, 1e-5, what);
            assert_fd(&arms::<Pga>(same, same, c).with_backend::<B>(), &q, 1e-5, what);
        }
    }
}

#[test]
fn relative_turn_builds_the_intended_relative_angle() {
    // The construction above really produces those relative rotations, with Mr in the identity's
    // hemisphere: a turn by δ about the flange is a relative angle of min(δ, 2π - δ).
    let same = Pose::identity();
    let a = arms::<Dq>(&same, &same, LogConvention::Decoupled);
    let mut s: CdtsState<Dq> = a.state();
    for delta in [1e-5, PI - 1e-3, PI + 1e-3, 2.0 * PI - 1e-2, 2.0 * PI] {
        a.evaluate(&relative_turn(delta), &mut s).unwrap();
        let r = s.relative.rotation_quaternion();
        assert!(r.w >= 0.0, "{delta}: Mr outside the identity's hemisphere");
        let angle = 2.0 * r.vector().norm().atan2(r.w);
        let expected = delta.min(2.0 * PI - delta);
        assert!((angle - expected).abs() < 1e-9, "{angle} vs {expected}");
    }
}

/// Where the relative rotation passes π the absolute motor jumps by half a turn about the
/// relative axis (the two midpoints of the double cover swap); Mr itself is continuous as a pose.
#[test]
fn absolute_motor_jumps_half_a_turn_where_the_relative_angle_passes_pi() {
    let same = Pose::identity();
    for c in LogConvention::ALL {
        let a = arms::<Cga>(&same, &same, c);
        let (mut below, mut above) = (a.state(), a.state());
        a.evaluate(&relative_turn(PI - 1e-9), &mut below).unwrap();
        a.evaluate(&relative_turn(PI + 1e-9), &mut above).unwrap();
        let (rb, _) = below.relative.to_rotation_translation();
        let (ra, _) = above.relative.to_rotation_translation();
        assert!((rb - ra).amax() < 1e-8, "Tr is continuous");
        let (tb, ta) = (below.absolute.to_homogeneous(), above.absolute.to_homogeneous());
        let jump = tb.fixed_view::<3, 3>(0, 0).transpose() * ta.fixed_view::<3, 3>(0, 0);
        let angle = ((jump.trace() - 1.0) / 2.0).clamp(-1.0, 1.0).acos();
        assert!((angle - PI).abs() < 1e-6, "{c:?}: Ta jumps by {angle} rad, expected π");
    }
}

#[test]
fn arm_twist_jacobians_match_the_joint_axis_formula() {
    for c in LogConvention::ALL {
        let a = workcell::<Cga>(c);
        let mut s = a.state();
        a.evaluate(&joined(&Q, &STRETCHED), &mut s).unwrap();
        let world = cdts_core::kinematics::twist_jacobian(&s.arm1.ee, &s.arm1.jacobian, TwistFrame::World);
        assert!((world - a.arm1.geometric_jacobian_world(&s.arm1)).amax() < 1e-12);
        let aligned =
            cdts_core::kinematics::twist_jacobian(&s.arm2.ee, &s.arm2.jacobian, TwistFrame::LocalWorldAligned);
        assert!((aligned - a.arm2.geometric_jacobian_local_world_aligned(&s.arm2)).amax() < 1e-12);
        // The body Jacobian is the aligned one rotated into the end-effector axes.
        let local = cdts_core::kinematics::twist_jacobian(&s.arm2.ee, &s.arm2.jacobian, TwistFrame::Local);
        let (rot, _) = s.arm2.ee.to_rotation_translation();
        let lwa = a.arm2.geometric_jacobian_local_world_aligned(&s.arm2);
        let mut rotated = Matrix6xX::zeros(7);
        let rt: Matrix3<f64> = rot.transpose();
        for k in 0..7 {
            let v = rt * lwa.fixed_view::<3, 1>(0, k);
            let w = rt * lwa.fixed_view::<3, 1>(3, k);
            rotated.fixed_view_mut::<3, 1>(0, k).copy_from(&v);
            rotated.fixed_view_mut::<3, 1>(3, k).copy_from(&w);
        }
        assert!((local - rotated).amax() < 1e-12);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]
    /// The sign a user gives a base quaternion (q or -q, one rotation) changes no pose-level
    /// output: T1, T2, Tr, Ta are the same numbers, and a full relative turn is the identity.
    #[test]
    fn base_quaternion_sign_changes_no_pose(
        q in proptest::collection::vec(-2.5..2.5f64, 14),
        r1 in common::vec3(),
        r2 in common::vec3(),
        flip1 in any::<bool>(),
        flip2 in any::<bool>(),
    ) {
        let base = |r: Vector3<f64>, flip: bool, y: f64| {
            let u = UnitQuaternion::from_scaled_axis(r);
            let u = if flip { UnitQuaternion::new_unchecked(-u.into_inner()) } else { u };
            Pose { rotation: u, translation: Vector3::new(0.1, y, 0.0) }
        };
        for c in LogConvention::ALL {
            let given = arms::<Cga>(&base(r1, flip1, 0.4), &base(r2, flip2, -0.4), c);
            let plain = arms::<Cga>(&base(r1, false, 0.4), &base(r2, false, -0.4), c);
            let (mut s, mut t) = (given.state(), plain.state());
            given.evaluate(&q, &mut s).unwrap();
            plain.evaluate(&q, &mut t).unwrap();
            for (a, b) in [(s.arm1.ee, t.arm1.ee), (s.arm2.ee, t.arm2.ee), (s.relative, t.relative), (s.absolute, t.absolute)] {
                prop_assert!((a.to_homogeneous() - b.to_homogeneous()).amax() < 1e-14);
            }
        }
        // Arm 2 = arm 1 turned by 2π at its last joint: Mr = +1, Ma = M2.
        let same = Pose::identity();
        let a = arms::<Cga>(&same, &same, LogConvention::Decoupled);
        let mut q2 = q[..7].to_vec();
        q2[6] += 2.0 * PI;
        let mut s = a.state();
        a.evaluate(&joined(&q[..7], &q2), &mut s).unwrap();
        prop_assert!((s.relative.coefficients() - Cga::identity().coefficients()).amax() < 1e-12);
        prop_assert!((s.absolute.to_homogeneous() - s.arm2.ee.to_homogeneous()).amax() < 1e-12);
    }
}
