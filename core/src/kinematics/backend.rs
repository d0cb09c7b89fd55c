//! What a kinematics backend brings: its own model data per arm and its own joint frames, with
//! eq. 4 (the end-effector motor) and eq. 5 (its analytic Jacobian) computed from them, for every
//! representation of rigid motions.

use super::AnalyticJacobian;
use super::OwnKinematics;
use crate::robot::{ArmModel, Pose};
use cdts_algebra::MotorBackend;
use nalgebra::{Matrix3, Vector3};
use std::fmt::Debug;

/// A kinematics pass. Implemented by [`cdts_algebra::Canonical`] (the canonical chart,
/// [`super::CanonicalArm`]) and [`cdts_algebra::Native`] (the algebra's own operations,
/// [`super::NativeArm`]); [`super::Chain`] calls it on checked configurations.
pub trait KinematicsBackend: MotorBackend {
    /// The constant data of one arm in the algebra `A`, as this backend evaluates it.
    type Arm<A: OwnKinematics>: Clone + Debug + Send + Sync;
    /// A joint frame, as this backend computes it.
    type Frame<A: OwnKinematics>: Copy + Debug + Send + Sync;

    /// Instantiates `model` with its root link at `base`.
    fn arm<A: OwnKinematics>(model: &ArmModel, base: &Pose) -> Self::Arm<A>;

    /// The base frame (what a state's frames hold before the first pass).
    fn base_frame<A: OwnKinematics>(arm: &Self::Arm<A>) -> Self::Frame<A>;

    /// The end-effector motor `M(q)` (eq. 4) of a checked configuration.
    fn forward<A: OwnKinematics>(arm: &Self::Arm<A>, q: &[A::Scalar]) -> A;

    /// Every joint frame (into `frames`), the analytic Jacobian `∂M/∂q` (eq. 5, into
    /// `jacobian`) and the end-effector motor (returned), of a checked configuration.
    fn evaluate<A: OwnKinematics>(
        arm: &Self::Arm<A>,
        q: &[A::Scalar],
        frames: &mut [Self::Frame<A>],
        jacobian: &mut AnalyticJacobian<A::Scalar>,
    ) -> A;

    /// [`KinematicsBackend::evaluate`] with `J̇` along the joint velocities `dq` (into
    /// `jacobian_dot`), returning `M` and `Ṁ`, by this backend's own formula. `None` (the
    /// default): it has none, and its pass runs over dual numbers
    /// ([`super::ChainRates::evaluate_dual`]).
    fn evaluate_rates<A: OwnKinematics>(
        _arm: &Self::Arm<A>,
        _q: &[A::Scalar],
        _dq: &[A::Scalar],
        _frames: &mut [Self::Frame<A>],
        _jacobian: &mut AnalyticJacobian<A::Scalar>,
        _jacobian_dot: &mut AnalyticJacobian<A::Scalar>,
    ) -> Option<(A, A)> {
        None
    }

    /// A joint frame as a motor of the algebra.
    fn motor<A: OwnKinematics>(frame: &Self::Frame<A>) -> A;

    /// A joint frame's rotation matrix and position.
    fn rotation_translation<A: OwnKinematics>(frame: &Self::Frame<A>) -> (Matrix3<A::Scalar>, Vector3<A::Scalar>);
}
