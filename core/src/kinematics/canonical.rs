//! The canonical kinematics pass: eq. 4 and 5 composed in the canonical chart (rotation
//! quaternion and translation), with every constant transform classified by its zeros.
//!
//! The frames, the end effector and each Jacobian column are mapped into the algebra's
//! coefficients by its chart. The Jacobian column of joint i is `∂M/∂q_i = W_i M` (eq. 5
//! rewritten: `F_i G_i S_i = (F_i G_i F̃_i) M`), with `W_i` the joint's world axis line
//! `½(u + ε p × u)` (revolute) or `½ ε u` (prismatic): no suffix products. [`CanonicalArm`]
//! classifies every constant transform (a placement about one principal axis, a translation along
//! one axis, a principal joint axis), so that each product of the pass costs only the
//! multiplications its non-zero terms need, with the same result as the dense product.

use super::frame::{self, Axis, Frame, Placement};
use super::{set_column_rate, AnalyticJacobian, KinematicsBackend, OwnKinematics};
use crate::robot::{ArmModel, JointKind, Pose};
use cdts_algebra::{lit, Canonical, RigidMotion, Scalar};
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

/// Joints processed together: the half angles' sines and cosines, and the Jacobian columns.
const LANES: usize = 8;

/// The canonical Jacobian column `W_i M` of a revolute joint (eq. 5 as `∂M/∂q_i = W_i M`): with
/// the joint's world axis line `W_i = u + ε t_i × u` (`u` half the world axis) and
/// `M_d = ½ t_e M_r`, the column is `[u M_r; n M_r]` with `n = ½ u t_e + t_i × u
/// = (-u·½t_e, u × (½t_e - t_i))`: two quaternion products with `M_r`.
#[inline(always)]
fn joint_column<T: Scalar>(u: &[T; 3], t: &[T; 3], half_ee: &[T; 3], mr: &[T; 4]) -> [T; 8] {
    let h = [half_ee[0] - t[0], half_ee[1] - t[1], half_ee[2] - t[2]];
    let n0 = -(u[0] * half_ee[0] + u[1] * half_ee[1] + u[2] * half_ee[2]);
    let [n1, n2, n3] = frame::cross(u, &h);
    let (r, d) = (frame::pure_mul(u, mr), frame::qmul(&[n0, n1, n2, n3], mr));
    [r[0], r[1], r[2], r[3], d[0], d[1], d[2], d[3]]
}

/// A joint's constant data in the canonical chart.
#[derive(Clone, Copy, Debug)]
struct JointFrame<T> {
    kind: JointKind,
    /// The placement `P`, classified by its zeros.
    placement: Placement<T>,
    /// The axis in the joint frame, classified.
    axis: Axis<T>,
    /// Prismatic motion: the placement, and the axis in the parent frame `R_P a`.
    dense: Frame<T>,
    moved_axis: [T; 3],
}

impl<T: Scalar> JointFrame<T> {
    fn new(j: &crate::robot::Joint) -> Self {
        let dense = Frame::of(&j.placement);
        let a = [j.axis.x, j.axis.y, j.axis.z].map(lit);
        JointFrame {
            kind: j.kind,
            placement: Placement::new(&dense),
            axis: Axis::classify(&a),
            dense,
            moved_axis: frame::rotate(&dense.r, &a),
        }
    }

    /// `F P exp(q G)`: the joint's frame after its motion, from its parent's frame `F`, with
    /// `(c, s)` the cosine and sine of `q / 2` (unused by a prismatic joint).
    #[inline(always)]
    fn advance(&self, parent: &Frame<T>, q: T, c: T, s: T) -> Frame<T> {
        match self.kind {
            JointKind::Revolute => {
                let placed = self.placement.after(parent);
                Frame { r: self.axis.turned(&placed.r, c, s), t: placed.t }
            }
            JointKind::Prismatic => parent.compose(&Frame {
                r: self.dense.r,
                t: core::array::from_fn(|i| self.dense.t[i] + q * self.moved_axis[i]),
            }),
        }
    }
}

/// An arm's constant transforms in the canonical chart, classified by their zeros.
#[derive(Clone, Debug)]
pub struct CanonicalArm<T> {
    base: Frame<T>,
    joints: Vec<JointFrame<T>>,
    tip: Placement<T>,
}

impl<T: Scalar> CanonicalArm<T> {
    fn new(model: &ArmModel, base: &Pose) -> Self {
        let joints = model.joints.iter().map(JointFrame::new).collect();
        CanonicalArm { base: Frame::of(base), joints, tip: Placement::new(&Frame::of(&model.tip)) }
    }
}

/// The kinematics pass over a checked configuration: hands each joint frame to `visit` and
/// returns the last. The half angles' sines and cosines are taken eight joints at a time
/// (independent of the chain of products, and vectorised).
#[inline(always)]
fn pass<A: RigidMotion>(
    arm: &CanonicalArm<A::Scalar>,
    q: &[A::Scalar],
    mut visit: impl FnMut(usize, &Frame<A::Scalar>),
) -> Frame<A::Scalar> {
    let mut frame = arm.base;
    let one_half = lit::<A::Scalar>(0.5);
    for (chunk, (joints, q)) in arm.joints.chunks(LANES).zip(q.chunks(LANES)).enumerate() {
        let mut half = [nalgebra::zero::<A::Scalar>(); LANES];
        for (h, &qi) in half.iter_mut().zip(q) {
            *h = one_half * qi;
        }
        let (sin, cos) = A::Scalar::sin_cos_lanes(&half);
        for (k, (joint, &qk)) in joints.iter().zip(q).enumerate() {
            frame = joint.advance(&frame, qk, cos[k], sin[k]);
            visit(chunk * LANES + k, &frame);
        }
    }
    frame
}

impl KinematicsBackend for Canonical {
    type Arm<A: OwnKinematics> = CanonicalArm<A::Scalar>;
    type Frame<A: OwnKinematics> = Frame<A::Scalar>;

    fn arm<A: OwnKinematics>(model: &ArmModel, base: &Pose) -> Self::Arm<A> {
        CanonicalArm::new(model, base)
    }

    fn base_frame<A: OwnKinematics>(arm: &Self::Arm<A>) -> Self::Frame<A> {
        arm.base
    }

    #[inline]
    fn forward<A: OwnKinematics>(arm: &Self::Arm<A>, q: &[A::Scalar]) -> A {
        let last = pass::<A>(arm, q, |_, _| ());
        A::from_canonical(&arm.tip.after(&last).canonical())
    }

    #[inline]
    fn evaluate<A: OwnKinematics>(
        arm: &Self::Arm<A>,
        q: &[A::Scalar],
        frames: &mut [Self::Frame<A>],
        jacobian: &mut AnalyticJacobian<A::Scalar>,
    ) -> A {
        let last = pass::<A>(arm, q, |i, frame| frames[i] = *frame);
        let tip = arm.tip.after(&last);
        let ee = tip.canonical();
        let (zero, one_half) = (nalgebra::zero::<A::Scalar>(), lit::<A::Scalar>(0.5));

        let mr = [ee[0], ee[1], ee[2], ee[3]];
        let half_ee = tip.t.map(|v| one_half * v);
        let own = A::from_canonical(&ee);
        for (i, joint) in arm.joints.iter().enumerate() {
            let f = &frames[i];
            let c = joint_column(&joint.axis.half_moved(&f.r), &f.t, &half_ee, &mr);
            let c = match joint.kind {
                JointKind::Revolute => c,
                // ½ ε u M: the revolute column's real part moves to the dual part.
                JointKind::Prismatic => [zero, zero, zero, zero, c[0], c[1], c[2], c[3]],
            };
            // The chart map (as in space.rs) written in place: moved into a shared helper, the
            // compiler schedules this loop worse (CGA FK + Jacobian 151 -> 164 ns, measured).
            set_column_rate(jacobian, i, &own.own_rate(&c.into()));
        }
        own
    }

    fn motor<A: OwnKinematics>(frame: &Self::Frame<A>) -> A {
        A::from_canonical(&frame.canonical())
    }

    fn rotation_translation<A: OwnKinematics>(f: &Self::Frame<A>) -> (Matrix3<A::Scalar>, Vector3<A::Scalar>) {
        let q = UnitQuaternion::new_unchecked(Quaternion::new(f.r[0], f.r[1], f.r[2], f.r[3]));
        (q.to_rotation_matrix().into_inner(), Vector3::new(f.t[0], f.t[1], f.t[2]))
    }
}
