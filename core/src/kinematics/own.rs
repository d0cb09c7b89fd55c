//! What the native backend runs for a representation: its own kinematics pass and its own
//! two-arm step (eq. 4-10).
//!
//! Every 8-blade [`MotorAlgebra`] has the blade-sparse pass ([`NativeArm`]) and the sparse
//! absolute-motor chain; any other [`RigidMotion`] takes the pass composed from its own
//! product, exp and their rates ([`ComposedArm`](super::ComposedArm)) and the composed two-arm step, with one line:
//!
//! ```ignore
//! impl cdts_core::kinematics::OwnKinematics for MyPose {
//!     type Arm = cdts_core::kinematics::ComposedArm<Self>;
//! }
//! ```

use super::{AnalyticJacobian, NativeArm, Rates};
use crate::robot::{ArmModel, Pose};
use crate::space::{CdtsError, CdtsRateState, CdtsState, DualArm};
use cdts_algebra::{LogConvention, MotorAlgebra, Native, RigidMotion};
use nalgebra::{Matrix3, Vector3};
use std::fmt::Debug;

/// One arm's constant data and its kinematics pass in a representation `A`, as the native
/// backend evaluates it: eq. 4 (the end-effector motor) and eq. 5 (its analytic Jacobian, in
/// `A`'s own coefficients).
pub trait OwnArm<A: RigidMotion>: Clone + Debug + Send + Sync {
    /// A joint frame, as the pass carries it.
    type Frame: Copy + Debug + Send + Sync;

    /// Instantiates `model` with its root link at `base`.
    fn new(model: &ArmModel, base: &Pose) -> Self;
    /// The base frame (what a state's frames hold before the first pass).
    fn base_frame(&self) -> Self::Frame;
    /// The end-effector motor of a checked configuration.
    fn forward(&self, q: &[A::Scalar]) -> A;
    /// Every joint frame, the analytic Jacobian and the end-effector motor of a checked
    /// configuration.
    fn evaluate(&self, q: &[A::Scalar], frames: &mut [Self::Frame], jacobian: &mut AnalyticJacobian<A::Scalar>) -> A;
    /// [`OwnArm::evaluate`] with `J̇` along the joint velocities `dq` (into `jacobian_dot`),
    /// returning `M` and `Ṁ`, by the representation's own formula. `None` (the default): it has
    /// none, and the pass runs over dual numbers instead ([`super::ChainRates::evaluate_dual`]).
    fn evaluate_rates(
        &self,
        _q: &[A::Scalar],
        _dq: &[A::Scalar],
        _frames: &mut [Self::Frame],
        _jacobian: &mut AnalyticJacobian<A::Scalar>,
        _jacobian_dot: &mut AnalyticJacobian<A::Scalar>,
    ) -> Option<(A, A)> {
        None
    }
    /// A joint frame as an element of `A`.
    fn motor(frame: &Self::Frame) -> A;
    /// A joint frame's rotation matrix and position.
    fn rotation_translation(frame: &Self::Frame) -> (Matrix3<A::Scalar>, Vector3<A::Scalar>);
}

/// A representation the kinematics and the CDTS run on: its native kinematics pass
/// ([`OwnKinematics::Arm`]) and its native two-arm step (module documentation).
pub trait OwnKinematics: RigidMotion {
    /// The native backend's arm: [`NativeArm`] for every [`MotorAlgebra`], [`ComposedArm`](super::ComposedArm) for
    /// a representation without a blade table.
    type Arm: OwnArm<Self>;

    /// eq. 6-10 for the native backend: `Mr`, `Jr`, `Mr^½`, `Ma`, `Ja` from both arms'
    /// kinematics. Default: composed from the representation's own product, exp, log and their
    /// rates ([`crate::space::composed_relative_absolute`]).
    fn relative_absolute(arms: &DualArm<Self, Native>, state: &mut CdtsState<Self, Native>) -> Result<(), CdtsError> {
        crate::space::composed_relative_absolute(arms, state)
    }

    /// eq. 6-10 differentiated for the native backend: `Jr`, `J̇r`, `Ja`, `J̇a` and the motors'
    /// rates from both arms' `M`, `Ṁ`, `J`, `J̇` in `state`. `None` (the default): the CDTS runs
    /// over dual numbers instead ([`crate::space::CdtsRates::evaluate_dual`]).
    fn relative_absolute_rates(
        _convention: LogConvention,
        _state: &mut CdtsRateState<Self, Native>,
    ) -> Option<Result<(), CdtsError>>
    where
        Self: Rates,
    {
        None
    }
}

/// Every 8-blade motor algebra runs its own blade-sparse kernels.
impl<A: MotorAlgebra> OwnKinematics for A {
    type Arm = NativeArm<A>;

    #[inline]
    fn relative_absolute(arms: &DualArm<A, Native>, state: &mut CdtsState<A, Native>) -> Result<(), CdtsError> {
        crate::space::blade_relative_absolute(arms, state)
    }

    #[inline]
    fn relative_absolute_rates(
        convention: LogConvention,
        state: &mut CdtsRateState<A, Native>,
    ) -> Option<Result<(), CdtsError>>
    where
        A: Rates,
    {
        crate::space::blade_relative_absolute_rates(convention, state)
    }
}

/// The native backend: each representation's own pass ([`OwnKinematics::Arm`]).
impl super::KinematicsBackend for Native {
    type Arm<A: OwnKinematics> = A::Arm;
    type Frame<A: OwnKinematics> = <A::Arm as OwnArm<A>>::Frame;

    fn arm<A: OwnKinematics>(model: &ArmModel, base: &Pose) -> Self::Arm<A> {
        A::Arm::new(model, base)
    }

    fn base_frame<A: OwnKinematics>(arm: &Self::Arm<A>) -> Self::Frame<A> {
        arm.base_frame()
    }

    #[inline]
    fn forward<A: OwnKinematics>(arm: &Self::Arm<A>, q: &[A::Scalar]) -> A {
        arm.forward(q)
    }

    #[inline]
    fn evaluate<A: OwnKinematics>(
        arm: &Self::Arm<A>,
        q: &[A::Scalar],
        frames: &mut [Self::Frame<A>],
        jacobian: &mut AnalyticJacobian<A::Scalar>,
    ) -> A {
        arm.evaluate(q, frames, jacobian)
    }

    #[inline]
    fn evaluate_rates<A: OwnKinematics>(
        arm: &Self::Arm<A>,
        q: &[A::Scalar],
        dq: &[A::Scalar],
        frames: &mut [Self::Frame<A>],
        jacobian: &mut AnalyticJacobian<A::Scalar>,
        jacobian_dot: &mut AnalyticJacobian<A::Scalar>,
    ) -> Option<(A, A)> {
        arm.evaluate_rates(q, dq, frames, jacobian, jacobian_dot)
    }

    fn motor<A: OwnKinematics>(frame: &Self::Frame<A>) -> A {
        A::Arm::motor(frame)
    }

    fn rotation_translation<A: OwnKinematics>(frame: &Self::Frame<A>) -> (Matrix3<A::Scalar>, Vector3<A::Scalar>) {
        A::Arm::rotation_translation(frame)
    }
}
