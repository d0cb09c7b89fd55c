//! The kinematics pass composed from a representation's own operations alone: eq. 4 as the
//! product `M = B Π_i P_i exp(q_i G_i) E`, eq. 5 from the rates of that product.
//!
//! With `F_i = F_{i-1} P_i exp(q_i G_i)` the frame of joint `i` after its motion and
//! `M = F_i S_i` (`S_i = F_i⁻¹ M` the rest of the chain), the column is the rate of the product
//! when `F_i` moves: `∂M/∂q_i = (F_i S_i)˙` with `Ḟ_i = (F_{i-1} P_i · J_i)˙` and
//! `J̇_i = J_exp(q_i G_i) G_i`, each through [`RigidMotion::compose_moving_left`] and
//! [`RigidMotion::compose_moving_right`]. Nothing here assumes the product is bilinear, so any
//! representation of rigid motions (a unit quaternion and a translation, a matrix) runs it.

use super::{motor_of, set_column_rate, AnalyticJacobian, OwnArm};
use crate::robot::{ArmModel, JointKind, Pose};
use cdts_algebra::{lit, CoefficientVector, Generator, LogConvention, MotorChart, RigidMotion};
use nalgebra::{Matrix3, Vector3};

/// One joint: its placement and its generator in the representation's own coordinates.
#[derive(Clone, Copy, Debug)]
struct ComposedJoint<A: RigidMotion> {
    placement: A,
    generator: Generator<A::Scalar>,
}

/// An arm for the composed pass: base, placements, joint generators and tip as elements of `A`.
#[derive(Clone, Debug)]
pub struct ComposedArm<A: RigidMotion> {
    base: A,
    joints: Vec<ComposedJoint<A>>,
    tip: A,
}

/// The unit joint generator in `A`'s coordinates: a rotation about the joint axis through the
/// joint frame's origin (canonical `a = ½ axis`) or a translation along it (`b = ½ axis`).
pub(crate) fn joint_generator<A: RigidMotion>(kind: JointKind, axis: &Vector3<f64>) -> Generator<A::Scalar> {
    let h = (axis * 0.5).map(lit::<A::Scalar>);
    let z = lit(0.0);
    let canonical = match kind {
        JointKind::Revolute => Generator::from([h.x, h.y, h.z, z, z, z]),
        JointKind::Prismatic => Generator::from([z, z, z, h.x, h.y, h.z]),
    };
    A::GENERATOR_CHART.from_canonical(&canonical)
}

/// `J_exp g`: the rate of `exp(q G)` along `q` when `jacobian` is the exp Jacobian at `q G`.
fn exp_rate<A: RigidMotion>(jacobian: &cdts_algebra::ExpJacobianOf<A>, g: &Generator<A::Scalar>) -> A {
    let mut rate = <A::Coefficients as CoefficientVector<A::Scalar>>::zeros();
    for k in 0..6 {
        rate += <A::Coefficients as CoefficientVector<A::Scalar>>::exp_column(jacobian, k) * g[k];
    }
    A::from_coefficients(&rate)
}

impl<A: RigidMotion> OwnArm<A> for ComposedArm<A> {
    type Frame = A;

    fn new(model: &ArmModel, base: &Pose) -> Self {
        let joint = |j: &crate::robot::Joint| ComposedJoint {
            placement: motor_of::<A>(&j.placement),
            generator: joint_generator::<A>(j.kind, &j.axis),
        };
        ComposedArm {
            base: motor_of(base),
            joints: model.joints.iter().map(joint).collect(),
            tip: motor_of(&model.tip),
        }
    }

    fn base_frame(&self) -> A {
        self.base
    }

    /// `F_i = F_{i-1} P_i exp(q_i G_i)` for every joint, and the end effector.
    fn forward(&self, q: &[A::Scalar]) -> A {
        let frame = self.joints.iter().zip(q).fold(self.base, |frame, (joint, &qi)| {
            frame.compose(&joint.placement).compose(&A::exp(&(joint.generator * qi), LogConvention::Decoupled))
        });
        frame.compose(&self.tip)
    }

    fn evaluate(&self, q: &[A::Scalar], frames: &mut [A], jacobian: &mut AnalyticJacobian<A::Scalar>) -> A {
        // The pass with each joint's exp and its Jacobian taken once; the frame rate
        // Ḟ_i = (F_{i-1} P_i J_i)˙ waits in the Jacobian's column until the end effector is known.
        let mut frame = self.base;
        for (i, (joint, &qi)) in self.joints.iter().zip(q).enumerate() {
            let placed = frame.compose(&joint.placement);
            let (motion, exp_jacobian) = A::exp_with_jacobian(&(joint.generator * qi), LogConvention::Decoupled);
            frame = placed.compose(&motion);
            frames[i] = frame;
            let frame_rate = placed.compose_moving_right(&motion, &exp_rate::<A>(&exp_jacobian, &joint.generator));
            set_column_rate(jacobian, i, &frame_rate);
        }
        let ee = frame.compose(&self.tip);
        for (i, frame) in frames.iter().enumerate() {
            // eq. 5: ∂M/∂q_i = (F_i S_i)˙ with F_i moving, S_i = F_i⁻¹ M.
            let rest = frame.reverse().compose(&ee);
            let frame_rate = super::column_rate::<A>(jacobian, i);
            set_column_rate(jacobian, i, &frame.compose_moving_left(&frame_rate, &rest));
        }
        ee
    }

    fn motor(frame: &A) -> A {
        *frame
    }

    fn rotation_translation(frame: &A) -> (Matrix3<A::Scalar>, Vector3<A::Scalar>) {
        frame.to_rotation_translation()
    }
}
