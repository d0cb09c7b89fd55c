//! Kinematics and the two-arm CDTS on random robots, against independent computations:
//! nalgebra isometries, central differences, and the dual-quaternion reference. Every check runs
//! on any representation the kinematics runs on ([`OwnKinematics`]), through quantities that do
//! not depend on it (poses, twists, residuals) or against central differences in its own
//! coefficients.

use crate::algebra::dense;
use crate::strategies::{arm, placed_arm, pose};
use crate::{run_cases, within, Config, Failure};
use cdts_algebra::finite_difference::{central_jacobian, relative_error};
use cdts_algebra::{Canonical, LogConvention, MotorChart, Native, RigidMotion};
use cdts_core::kinematics::{
    coefficient_count, twist_jacobian_into, AnalyticJacobian, Chain, OwnKinematics, TwistFrame,
};
use cdts_core::robot::{ArmModel, JointKind, Pose};
use cdts_core::space::{CdtsBackend, CdtsState, DualArm};
use cdts_core::tasks::generic::{Distance, PointOnPlane, Position};
use cdts_core::tasks::{pose, MotorSource, Residual};
use cdts_dq::DualQuaternion;
use nalgebra::{DMatrix, DVector, Isometry3, Matrix6xX, Translation3, UnitQuaternion, Vector3};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// The reference every algebra is compared with: the dual quaternions by the canonical pass.
type Reference = DualQuaternion<f64>;

const FRAMES: [TwistFrame; 3] = [TwistFrame::World, TwistFrame::LocalWorldAligned, TwistFrame::Local];

fn isometry(p: &Pose) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::from(p.translation), p.rotation)
}

/// Every joint's world frame after its motion, and the end effector, by isometries.
fn isometries(model: &ArmModel, base: &Pose, q: &[f64]) -> (Vec<Isometry3<f64>>, Isometry3<f64>) {
    let mut frame = isometry(base);
    let mut frames = Vec::new();
    for (j, &qj) in model.joints.iter().zip(q) {
        let motion = match j.kind {
            JointKind::Revolute => {
                Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&j.axis, qj))
            }
            JointKind::Prismatic => {
                Isometry3::from_parts(Translation3::from(j.axis.into_inner() * qj), UnitQuaternion::identity())
            }
        };
        frame = frame * isometry(&j.placement) * motion;
        frames.push(frame);
    }
    (frames, frame * isometry(&model.tip))
}

fn refused(what: &str, e: impl std::fmt::Display) -> TestCaseError {
    TestCaseError::fail(format!("{what} refused a configuration within the limits: {e}"))
}

fn chain_at<A: OwnKinematics<Scalar = f64>, B: CdtsBackend>(
    model: &ArmModel,
    base: &Pose,
    q: &[f64],
) -> Result<(), TestCaseError> {
    let chain = Chain::<A>::new(model.clone(), base).with_backend::<B>();
    let mut state = chain.state();
    chain.evaluate(q, &mut state).map_err(|e| refused("evaluate", e))?;
    let b = B::NAME;
    let forward = chain.forward(q).map_err(|e| refused("forward", e))?;
    within(&format!("{b} forward - evaluate"), (dense(&forward) - dense(&state.ee)).amax(), 1e-15)?;
    let (frames, ee) = isometries(model, base, q);
    within(
        &format!("{b} end effector (homogeneous)"),
        (state.ee.to_homogeneous() - ee.to_homogeneous()).amax(),
        1e-13,
    )?;
    for (i, f) in frames.iter().enumerate() {
        let err = (state.frame(i).to_homogeneous() - f.to_homogeneous()).amax();
        within(&format!("{b} joint frame {i} (homogeneous)"), err, 1e-13)?;
    }
    // The motor's sign follows the product, so it is a smooth function of q.
    let h = 1e-6;
    for k in 0..q.len() {
        let (mut plus, mut minus) = (q.to_vec(), q.to_vec());
        plus[k] += h;
        minus[k] -= h;
        let (p, m) = (
            chain.forward(&plus).map_err(|e| refused("forward", e))?,
            chain.forward(&minus).map_err(|e| refused("forward", e))?,
        );
        let fd = (dense(&p) - dense(&m)) / (2.0 * h);
        within(
            &format!("{b} analytic Jacobian column {k} (central differences)"),
            (fd - state.jacobian.column(k)).amax(),
            1e-8,
        )?;
    }
    Ok(())
}

/// [`random_chains`]'s check of one arm, base and configuration by the backend `B`: what differs,
/// and by how much, as `Err`.
pub fn chain_agreement<A: OwnKinematics<Scalar = f64>, B: CdtsBackend>(
    model: &ArmModel,
    base: &Pose,
    q: &[f64],
) -> Result<(), String> {
    chain_at::<A, B>(model, base, q).map_err(|e| format!("{} {e}", A::NAME))
}

/// Forward kinematics, every joint frame and the analytic Jacobian of random arms (up to 10
/// joints, every class of placement and joint) by both backends, against nalgebra isometries and
/// central differences.
pub fn random_chains<A: OwnKinematics<Scalar = f64>>(config: &Config) -> Result<(), Failure> {
    run_cases::<A, _>("random_chains", config, placed_arm(10), |(model, base, q)| {
        chain_at::<A, Native>(&model, &base, &q)?;
        chain_at::<A, Canonical>(&model, &base, &q)
    })
}

/// Two random arms (up to 7 joints each), their bases and a configuration.
#[derive(Clone, Debug)]
pub struct TwoArms {
    /// Arm 1, its base.
    pub arm1: (ArmModel, Pose),
    /// Arm 2, its base.
    pub arm2: (ArmModel, Pose),
    /// `[q1; q2]`.
    pub q: Vec<f64>,
}

fn two_arms() -> impl Strategy<Value = TwoArms> {
    (arm(7), pose(), arm(7), pose()).prop_flat_map(|(m1, b1, m2, b2)| {
        let n = m1.joints.len() + m2.joints.len();
        let q = proptest::collection::vec(-3.0..3.0f64, n);
        (Just((m1, b1)), Just((m2, b2)), q).prop_map(|(arm1, arm2, q)| TwoArms { arm1, arm2, q })
    })
}

fn dual_arm_of<A: OwnKinematics<Scalar = f64>, B: CdtsBackend>(d: &TwoArms, c: LogConvention) -> DualArm<A, B> {
    let chain = |(m, b): &(ArmModel, Pose)| Chain::<A>::new(m.clone(), b).with_backend::<B>();
    DualArm::new(chain(&d.arm1), chain(&d.arm2), c)
}

/// The 6 x n geometric Jacobians of M1 and M2 (padded to both arms' columns), Mr and Ma in `frame`.
fn twists<A: OwnKinematics<Scalar = f64>, B: CdtsBackend>(
    s: &CdtsState<A, B>,
    frame: TwistFrame,
) -> [Matrix6xX<f64>; 4] {
    let (n1, n2) = (s.arm1.jacobian.ncols(), s.arm2.jacobian.ncols());
    let arm = |ee: &A, j: &AnalyticJacobian<f64>, offset: usize| {
        let mut own = Matrix6xX::zeros(j.ncols());
        twist_jacobian_into(ee, j, frame, &mut own);
        let mut padded = Matrix6xX::zeros(n1 + n2);
        padded.columns_mut(offset, j.ncols()).copy_from(&own);
        padded
    };
    let (j1, j2) = (arm(&s.arm1.ee, &s.arm1.jacobian, 0), arm(&s.arm2.ee, &s.arm2.jacobian, n1));
    [j1, j2, s.relative_twist_jacobian(frame), s.absolute_twist_jacobian(frame)]
}

/// Relative errors of J1, J2, Jr and Ja (the algebra's own coefficients, J1 and J2 padded to both
/// arms' columns) in the evaluated state `s` at `q`, against central differences of M1, M2, Mr and
/// Ma.
pub fn analytic_jacobian_errors<A: OwnKinematics<Scalar = f64>, B: CdtsBackend>(
    arms: &DualArm<A, B>,
    s: &CdtsState<A, B>,
    q: &[f64],
) -> [f64; 4] {
    let motors = |t: &CdtsState<A, B>| [t.arm1.ee, t.arm2.ee, t.relative, t.absolute];
    let at = motors(s);
    let eval = |which: usize| {
        let at = &at;
        move |x: &DVector<f64>| {
            let mut t = arms.state();
            if arms.evaluate(x.as_slice(), &mut t).is_err() {
                return DVector::from_element(coefficient_count::<A>(), f64::NAN);
            }
            // The branch of the double cover that continues the motor at q.
            let m = motors(&t)[which];
            let m = if (dense(&m) - dense(&at[which])).amax() > 1.0 { m.antipode() } else { m };
            dense(&m)
        }
    };
    let n1 = s.arm1.jacobian.ncols();
    let rows = coefficient_count::<A>();
    let mut j1 = DMatrix::zeros(rows, q.len());
    j1.columns_mut(0, n1).copy_from(&s.arm1.jacobian);
    let mut j2 = DMatrix::zeros(rows, q.len());
    j2.columns_mut(n1, q.len() - n1).copy_from(&s.arm2.jacobian);
    let x = DVector::from_column_slice(q);
    let analytic = [j1, j2, s.relative_jacobian.clone(), s.absolute_jacobian.clone()];
    core::array::from_fn(|k| relative_error(&analytic[k], &central_jacobian(eval(k), &x, 1e-6)))
}

/// The largest error of the LOCAL_WORLD_ALIGNED geometric Jacobians of M1, M2, Mr and Ma
/// against central differences of their poses: `ṫ`, and `ω` from the skew part of
/// `R(q + h) R(q - h)ᵀ = exp([ω] 2h)`.
fn twist_fd_error<A: OwnKinematics<Scalar = f64>, B: CdtsBackend>(
    arms: &DualArm<A, B>,
    s: &CdtsState<A, B>,
    q: &[f64],
) -> Result<f64, TestCaseError> {
    let h = 1e-6;
    let analytic = twists(s, TwistFrame::LocalWorldAligned);
    let mut t = arms.state();
    let mut poses = |x: &[f64]| -> Result<Vec<_>, TestCaseError> {
        arms.evaluate(x, &mut t).map_err(|e| refused("the CDTS", e))?;
        Ok([t.arm1.ee, t.arm2.ee, t.relative, t.absolute].iter().map(|m| m.to_rotation_translation()).collect())
    };
    let mut worst = 0.0_f64;
    for k in 0..q.len() {
        let (mut plus, mut minus) = (q.to_vec(), q.to_vec());
        plus[k] += h;
        minus[k] -= h;
        for (i, ((rp, tp), (rm, tm))) in poses(&plus)?.into_iter().zip(poses(&minus)?).enumerate() {
            let d = rp * rm.transpose();
            let w = Vector3::new(d[(2, 1)] - d[(1, 2)], d[(0, 2)] - d[(2, 0)], d[(1, 0)] - d[(0, 1)]) / (4.0 * h);
            let v = (tp - tm) / (2.0 * h);
            let column = analytic[i].column(k);
            let scale = analytic[i].amax().max(1.0);
            worst = worst.max((column.fixed_rows::<3>(0) - v).amax() / scale);
            worst = worst.max((column.fixed_rows::<3>(3) - w).amax() / scale);
        }
    }
    Ok(worst)
}

/// The residual and Jacobian of a generic task.
fn task<A: OwnKinematics<Scalar = f64>, B: CdtsBackend>(
    r: &dyn Residual<CdtsState<A, B>>,
    s: &CdtsState<A, B>,
) -> Result<(DVector<f64>, DMatrix<f64>), TestCaseError> {
    let (mut v, mut j) = (DVector::zeros(r.dim()), DMatrix::zeros(r.dim(), s.configuration.len()));
    r.evaluate(s, v.as_mut_slice(), j.as_view_mut())
        .map_err(|e| TestCaseError::fail(format!("a task refused: {e}")))?;
    Ok((v, j))
}

/// A task's name, residual and Jacobian.
type TaskReading = (&'static str, DVector<f64>, DMatrix<f64>);

fn tasks<A: OwnKinematics<Scalar = f64>, B: CdtsBackend>(
    s: &CdtsState<A, B>,
) -> Result<Vec<TaskReading>, TestCaseError> {
    let plane = PointOnPlane::new(MotorSource::Absolute, &Vector3::new(0.2, 0.1, 1.0), 0.4)
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    let relative = Position { source: MotorSource::Relative, target: Vector3::new(0.1, -0.2, 0.3) };
    let arm2 = Position { source: MotorSource::Arm2, target: Vector3::new(0.4, 0.0, 0.5) };
    let (p1, u1, p2, u2) =
        (Vector3::new(0.1, 0.0, 0.05), Vector3::new(1.0, 0.2, 0.0), Vector3::zeros(), Vector3::new(0.0, 1.0, -0.3));
    let lines = pose::LineAlignment::new((&p1, &u1), (&p2, &u2)).map_err(|e| TestCaseError::fail(e.to_string()))?;
    let axis = pose::AbsoluteAxis::new(&Vector3::new(0.1, 0.2, 1.0)).map_err(|e| TestCaseError::fail(e.to_string()))?;
    let residuals: [(&'static str, &dyn Residual<CdtsState<A, B>>); 6] = [
        ("distance", &Distance { distance: 0.3 }),
        ("absolute point on a plane", &plane),
        ("relative position", &relative),
        ("arm 2 position", &arm2),
        ("line alignment (vectors)", &lines),
        ("absolute axis (vectors)", &axis),
    ];
    residuals.into_iter().map(|(name, r)| task(r, s).map(|(v, j)| (name, v, j))).collect()
}

/// The largest relative error of the tasks' Jacobians against central differences of their
/// residuals.
fn task_fd_error<A: OwnKinematics<Scalar = f64>, B: CdtsBackend>(
    arms: &DualArm<A, B>,
    readings: &[TaskReading],
    q: &[f64],
) -> Result<f64, TestCaseError> {
    let h = 1e-6;
    let mut worst = 0.0_f64;
    let mut t = arms.state();
    let mut at = |x: &[f64]| -> Result<Vec<DVector<f64>>, TestCaseError> {
        arms.evaluate(x, &mut t).map_err(|e| refused("the CDTS", e))?;
        Ok(tasks(&t)?.into_iter().map(|(_, v, _)| v).collect())
    };
    for k in 0..q.len() {
        let (mut plus, mut minus) = (q.to_vec(), q.to_vec());
        plus[k] += h;
        minus[k] -= h;
        let (p, m) = (at(&plus)?, at(&minus)?);
        for ((_, _, j), (vp, vm)) in readings.iter().zip(p.iter().zip(&m)) {
            let fd = (vp - vm) / (2.0 * h);
            let scale = j.amax().max(1.0);
            worst = worst.max((fd - j.column(k)).amax() / scale);
        }
    }
    Ok(worst)
}

fn dual_arm_at<A: OwnKinematics<Scalar = f64>, B: CdtsBackend>(
    d: &TwoArms,
    c: LogConvention,
) -> Result<(), TestCaseError> {
    let (arms, reference) = (dual_arm_of::<A, B>(d, c), dual_arm_of::<Reference, Canonical>(d, c));
    let (mut s, mut r) = (arms.state(), reference.state());
    reference.evaluate(&d.q, &mut r).map_err(|e| refused("the reference CDTS", e))?;
    // Degenerate draws are left out: a relative rotation near a half turn (where the absolute
    // motor's half rotation changes branch) and coincident end effectors (the distance's gradient).
    let angle = UnitQuaternion::from_matrix(&r.relative.to_rotation_translation().0).angle();
    let gap = (r.arm1.ee.translation() - r.arm2.ee.translation()).norm();
    if angle > std::f64::consts::PI - 0.05 || gap < 1e-3 {
        return Err(TestCaseError::reject("a relative half turn or coincident end effectors"));
    }
    arms.evaluate(&d.q, &mut s).map_err(|e| refused("the CDTS", e))?;
    let b = B::NAME;
    let names = ["M1", "M2", "Mr", "Ma"];
    let (mine, theirs) =
        ([s.arm1.ee, s.arm2.ee, s.relative, s.absolute], [r.arm1.ee, r.arm2.ee, r.relative, r.absolute]);
    for k in 0..4 {
        let err = (mine[k].to_homogeneous() - theirs[k].to_homogeneous()).amax();
        within(&format!("{b} {c:?} {} (homogeneous, against the reference)", names[k]), err, 1e-11)?;
    }
    for frame in FRAMES {
        let (mine, theirs) = (twists(&s, frame), twists(&r, frame));
        for k in 0..4 {
            let err = (&mine[k] - &theirs[k]).amax();
            within(
                &format!("{b} {c:?} {} geometric Jacobian {frame:?} (against the reference)", names[k]),
                err,
                1e-10,
            )?;
        }
    }
    for (k, e) in analytic_jacobian_errors(&arms, &s, &d.q).into_iter().enumerate() {
        within(&format!("{b} {c:?} analytic Jacobian of {} (relative, central differences)", names[k]), e, 1e-6)?;
    }
    within(
        &format!("{b} {c:?} geometric Jacobians (relative, central differences)"),
        twist_fd_error(&arms, &s, &d.q)?,
        1e-6,
    )?;
    let readings = tasks(&s)?;
    within(
        &format!("{b} {c:?} task Jacobians (relative, central differences)"),
        task_fd_error(&arms, &readings, &d.q)?,
        1e-6,
    )?;
    for ((name, v, j), (_, rv, rj)) in readings.into_iter().zip(tasks(&r)?) {
        within(&format!("{b} {c:?} {name} residual (against the reference)"), (v - rv).amax(), 1e-11)?;
        within(&format!("{b} {c:?} {name} Jacobian (against the reference)"), (j - rj).amax(), 1e-10)?;
    }
    Ok(())
}

/// The two-arm CDTS of two random arms on random bases, by both backends and under both exp/log
/// conventions: M1, M2, Mr and Ma as poses, their geometric Jacobians in the three frames and
/// the pose tasks' residuals and Jacobians (distance, point on a plane, positions, line alignment, absolute axis) against the
/// dual-quaternion reference; the analytic Jacobians (in the algebra's own coefficients), the
/// geometric ones and the tasks' against central differences.
pub fn dual_arm<A: OwnKinematics<Scalar = f64>>(config: &Config) -> Result<(), Failure> {
    run_cases::<A, _>("dual_arm", config, two_arms(), |d| {
        for c in LogConvention::ALL {
            dual_arm_at::<A, Native>(&d, c)?;
            dual_arm_at::<A, Canonical>(&d, c)?;
        }
        Ok(())
    })
}
