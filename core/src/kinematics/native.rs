//! The native kinematics pass: eq. 4 and 5 in the algebra's own terms, written once.
//!
//! `M = B Π_i P_i exp(q_i G_i) E` with [`MotorAlgebra::compose`] and the algebra's own
//! [`MotorAlgebra::exp`]; the Jacobian column `∂M/∂q_i = F_i Ġ_i F̃_i M`, where `F_i` is joint
//! i's frame after its motion and `Ġ_i = ∂exp(q G_i)/∂q` at `q = 0` is the joint's generator as
//! an element of the algebra (read off the algebra's own exp Jacobian, so that a CGA chain
//! differentiates `exp(-½ B)` and a dual-quaternion chain `exp(a + ε b)`). No chart, no
//! classification of zeros: the algebra's product does all the work, which is what a comparison
//! of algebras measures.

use super::{AnalyticJacobian, KinematicsBackend};
use crate::robot::{ArmModel, JointKind, Pose};
use cdts_algebra::{lit, Generator, LogConvention, MotorAlgebra, MotorChart, Native};
use nalgebra::{ComplexField, Matrix3, RealField, Vector3};

/// A joint in the algebra: its placement, its generator and the generator as an element.
#[derive(Clone, Debug)]
struct NativeJoint<A: MotorAlgebra> {
    placement: A,
    generator: Generator<A::Scalar>,
    rate: A,
    revolute: bool,
}

/// An arm's constant motors and generators in the algebra `A`.
#[derive(Clone, Debug)]
pub struct NativeArm<A: MotorAlgebra> {
    base: A,
    joints: Vec<NativeJoint<A>>,
    tip: A,
}

/// The unit joint generator in the algebra's coordinates: a rotation about the joint axis
/// through the joint frame's origin (`a = ½ axis` in the canonical chart) or a translation
/// along it (`b = ½ axis`).
fn joint_generator<A: MotorAlgebra>(kind: JointKind, axis: &Vector3<f64>) -> Generator<A::Scalar> {
    let h = (axis * 0.5).map(lit::<A::Scalar>);
    let z = lit(0.0);
    let canonical = match kind {
        JointKind::Revolute => Generator::from([h.x, h.y, h.z, z, z, z]),
        JointKind::Prismatic => Generator::from([z, z, z, h.x, h.y, h.z]),
    };
    A::GENERATOR_CHART.from_canonical(&canonical)
}

use super::motor_of as motor;

impl<A: MotorAlgebra> NativeJoint<A> {
    /// The joint value with the same motor and a bounded generator: a revolute angle beyond
    /// ±4π is taken to `2 atan2(sin ½q, cos ½q)` in (-2π, 2π], the angle with the same half-angle
    /// sine and cosine (the canonical pass's), so the double cover is kept and the generator's
    /// square never overflows (it did from 1.34e154 rad). Prismatic values pass unchanged.
    #[inline(always)]
    fn reduced(&self, q: A::Scalar) -> A::Scalar {
        let bound = lit::<A::Scalar>(4.0 * std::f64::consts::PI);
        if !self.revolute || q.abs() <= bound {
            return q;
        }
        let (sin, cos) = (q * lit::<A::Scalar>(0.5)).sin_cos();
        sin.atan2(cos) * lit::<A::Scalar>(2.0)
    }
}

impl<A: MotorAlgebra> NativeArm<A> {
    fn new(model: &ArmModel, base: &Pose) -> Self {
        // Ġ = J_exp(0) G: the algebra's own exp Jacobian at the identity, the same for every joint.
        let (_, at_identity) = A::exp_with_jacobian(&Generator::zeros(), LogConvention::Decoupled);
        let joints = model
            .joints
            .iter()
            .map(|j| {
                let generator = joint_generator::<A>(j.kind, &j.axis);
                let rate = A::from_coefficients(&(at_identity * generator));
                NativeJoint {
                    placement: motor::<A>(&j.placement),
                    generator,
                    rate,
                    revolute: j.kind == JointKind::Revolute,
                }
            })
            .collect();
        NativeArm { base: motor::<A>(base), joints, tip: motor::<A>(&model.tip) }
    }

    /// `F_i = F_{i-1} P_i exp(q_i G_i)` for every joint (into `frames`), and the end effector.
    #[inline]
    fn pass(&self, q: &[A::Scalar], mut visit: impl FnMut(usize, &A)) -> A {
        let mut frame = self.base;
        for (i, (joint, &qi)) in self.joints.iter().zip(q).enumerate() {
            // A rotation about a line through the origin or a translation: both conventions agree.
            let motion = A::exp(&(joint.generator * joint.reduced(qi)), LogConvention::Decoupled);
            frame = frame.compose(&joint.placement).compose(&motion);
            visit(i, &frame);
        }
        frame.compose(&self.tip)
    }
}

impl KinematicsBackend for Native {
    type Arm<A: MotorAlgebra> = NativeArm<A>;
    type Frame<A: MotorAlgebra> = A;

    fn arm<A: MotorAlgebra>(model: &ArmModel, base: &Pose) -> Self::Arm<A> {
        NativeArm::new(model, base)
    }

    fn base_frame<A: MotorAlgebra>(arm: &Self::Arm<A>) -> A {
        arm.base
    }

    #[inline]
    fn forward<A: MotorAlgebra>(arm: &Self::Arm<A>, q: &[A::Scalar]) -> A {
        arm.pass(q, |_, _| ())
    }

    #[inline]
    fn evaluate<A: MotorAlgebra>(
        arm: &Self::Arm<A>,
        q: &[A::Scalar],
        frames: &mut [A],
        jacobian: &mut AnalyticJacobian<A::Scalar>,
    ) -> A {
        let ee = arm.pass(q, |i, f| frames[i] = *f);
        for (i, joint) in arm.joints.iter().enumerate() {
            // eq. 5: ∂M/∂q_i = F_i Ġ_i F̃_i M.
            let f = &frames[i];
            let column = f.compose(&joint.rate).compose(&f.reverse()).compose(&ee);
            jacobian.fixed_view_mut::<8, 1>(0, i).copy_from(&column.coefficients());
        }
        ee
    }

    fn motor<A: MotorAlgebra>(frame: &A) -> A {
        *frame
    }

    fn rotation_translation<A: MotorAlgebra>(frame: &A) -> (Matrix3<A::Scalar>, Vector3<A::Scalar>) {
        frame.to_rotation_translation()
    }
}
