//! Forward kinematics and Jacobians of a serial chain, generic over the motor algebra.
//!
//! A [`Chain`] instantiates an [`ArmModel`] for an algebra (placement motors, joint generators,
//! base and tip); [`Chain::evaluate`] fills a reusable [`ChainState`] with every joint frame,
//! the end-effector motor `M = B Π_i (P_i J_i(q_i)) E` (paper eq. 4) and the analytic Jacobian
//! `∂M/∂q` (eq. 5), in O(n) and without allocating.
//!
//! With `J_i(q) = exp(q G_i)` (`G_i` half the joint axis as a pure element, commuting with
//! `J_i`), `∂M/∂q_i = F_i G_i S_i` where `F_i` is the frame of joint i after its motion and
//! `S_i = F̃_i M` the rest of the chain; that is `W_i M` with `W_i = F_i G_i F̃_i` the joint's axis
//! line in the world, which is how it is computed (no products of the rest of the chain).

use crate::robot::{ArmModel, JointKind, Pose, LENGTH_LIMIT};
use cdts_algebra::MotorChart;
use cdts_algebra::{lit, Backend, CoefficientVector, Native, RigidMotion};
use nalgebra::ComplexField;
use nalgebra::{DMatrix, Matrix3, Matrix6xX, Quaternion, UnitQuaternion, Vector3};
use std::fmt;

mod backend;
mod blade_rates;
mod canonical;
mod composed;
pub(crate) mod frame;
mod native;
mod own;
pub(crate) mod rates;
pub use backend::KinematicsBackend;
pub use canonical::CanonicalArm;
pub use composed::ComposedArm;
pub use frame::Frame as CanonicalFrame;
pub use native::NativeArm;
pub use own::{OwnArm, OwnKinematics};
pub(crate) use rates::check_velocity;
pub use rates::{split_dual, twist_jacobian_derivative_into, ChainRateState, ChainRates, Rates};

/// An analytic Jacobian, `N x n` for a representation of `N` coefficients: column i is
/// `∂M/∂q_i`, the rate of the motor in the representation's own coefficients.
pub type AnalyticJacobian<T> = DMatrix<T>;

/// The number of coefficients of the representation `A` (the rows of its analytic Jacobians).
pub const fn coefficient_count<A: RigidMotion>() -> usize {
    <A::Coefficients as CoefficientVector<A::Scalar>>::LEN
}

/// An analytic Jacobian of `A` for `n` joints, all zero.
pub fn zero_jacobian<A: RigidMotion>(n: usize) -> AnalyticJacobian<A::Scalar> {
    AnalyticJacobian::zeros(coefficient_count::<A>(), n)
}

/// Column `k` of an analytic Jacobian as a rate `Ṁ` of the representation.
#[inline(always)]
pub fn column_rate<A: RigidMotion>(jacobian: &AnalyticJacobian<A::Scalar>, k: usize) -> A {
    let n = coefficient_count::<A>();
    let mut c = <A::Coefficients as CoefficientVector<A::Scalar>>::zeros();
    c.as_mut_slice().copy_from_slice(&jacobian.as_slice()[n * k..n * (k + 1)]);
    A::from_coefficients(&c)
}

/// Writes the rate `rate` into column `k` of an analytic Jacobian.
#[inline(always)]
pub fn set_column_rate<A: RigidMotion>(jacobian: &mut AnalyticJacobian<A::Scalar>, k: usize, rate: &A) {
    let n = coefficient_count::<A>();
    jacobian.as_mut_slice()[n * k..n * (k + 1)].copy_from_slice(rate.coefficients().as_slice());
}

/// Why a configuration was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum KinematicsError {
    /// Wrong number of joint values.
    Dimension {
        /// Expected number.
        expected: usize,
        /// Number given.
        found: usize,
    },
    /// A joint value is NaN or infinite.
    NonFinite {
        /// Index of the joint.
        joint: usize,
    },
    /// Wrong number of joint velocities (a time derivative's `q̇`).
    VelocityDimension {
        /// Expected number.
        expected: usize,
        /// Number given.
        found: usize,
    },
    /// A joint velocity is NaN or infinite.
    NonFiniteVelocity {
        /// Index of the joint.
        joint: usize,
    },
    /// A prismatic joint value lies outside the validity range of lengths, ±[`LENGTH_LIMIT`]
    /// metres (revolute angles have no range: any finite angle is reduced keeping the double
    /// cover).
    OutOfRange {
        /// Index of the joint.
        joint: usize,
        /// Its value (m).
        value: f64,
    },
}

impl KinematicsError {
    /// The same error with its joint index counted from `first` (the chain's first joint in a
    /// longer configuration).
    pub fn offset(self, first: usize) -> Self {
        match self {
            KinematicsError::NonFinite { joint } => KinematicsError::NonFinite { joint: joint + first },
            KinematicsError::NonFiniteVelocity { joint } => KinematicsError::NonFiniteVelocity { joint: joint + first },
            KinematicsError::OutOfRange { joint, value } => KinematicsError::OutOfRange { joint: joint + first, value },
            other => other,
        }
    }
}

impl fmt::Display for KinematicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            KinematicsError::Dimension { expected, found } => {
                write!(f, "expected {expected} joint values, found {found}")
            }
            KinematicsError::NonFinite { joint } => write!(f, "joint {joint} is NaN or infinite"),
            KinematicsError::VelocityDimension { expected, found } => {
                write!(f, "expected {expected} joint velocities, found {found}")
            }
            KinematicsError::NonFiniteVelocity { joint } => {
                write!(f, "the velocity of joint {joint} is NaN or infinite")
            }
            KinematicsError::OutOfRange { joint, value } => write!(
                f,
                "joint {joint} (prismatic) at {} m is outside the validity range of ±{LENGTH_LIMIT:e} m",
                crate::robot::show_number(*value)
            ),
        }
    }
}

impl std::error::Error for KinematicsError {}

/// The frame in which a geometric (twist) Jacobian is expressed, named as in Pinocchio. Rows
/// are always `[v; ω]` (linear, then angular).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TwistFrame {
    /// Spatial twist in the reference frame: `ω`, and the velocity of the point at the
    /// reference origin (`2 Ṁ M̃`, [`RigidMotion::spatial_twist`]).
    World,
    /// Velocity of the moving frame's origin and `ω`, in the reference frame's axes
    /// ([`RigidMotion::aligned_twist`]).
    LocalWorldAligned,
    /// Body twist in the moving frame's axes (`2 M̃ Ṁ`, [`RigidMotion::body_twist`]).
    Local,
}

/// The geometric Jacobian (6 x n, rows `[v; ω]`) of any motor-valued map `M(q)` from its value
/// and analytic Jacobian `∂M/∂q`, in `frame`; the reference frame is the one `M` is expressed
/// in (the world for an arm or the absolute motor, arm 2's end effector for `Mr = M̃2 M1`).
/// Writes into `out` (resized only if its width differs).
///
/// In the representation's own terms: each column is [`RigidMotion::spatial_twist`] (or
/// [`RigidMotion::body_twist`] in the moving frame) of the column's rate; the shift to the moving
/// origin uses the representation's own translation, once for all columns.
pub fn twist_jacobian_into<A: RigidMotion>(
    motor: &A,
    jacobian: &AnalyticJacobian<A::Scalar>,
    frame: TwistFrame,
    out: &mut Matrix6xX<A::Scalar>,
) {
    if out.ncols() != jacobian.ncols() {
        *out = Matrix6xX::zeros(jacobian.ncols());
    }
    let t = match frame {
        TwistFrame::LocalWorldAligned => motor.translation(),
        _ => Vector3::zeros(),
    };
    for k in 0..jacobian.ncols() {
        let rate = column_rate::<A>(jacobian, k);
        let mut twist = match frame {
            TwistFrame::World | TwistFrame::LocalWorldAligned => motor.spatial_twist(&rate),
            TwistFrame::Local => motor.body_twist(&rate),
        };
        if frame == TwistFrame::LocalWorldAligned {
            let w = Vector3::new(twist[3], twist[4], twist[5]);
            let v = Vector3::new(twist[0], twist[1], twist[2]) + w.cross(&t);
            twist.fixed_rows_mut::<3>(0).copy_from(&v);
        }
        out.fixed_view_mut::<6, 1>(0, k).copy_from(&twist);
    }
}

/// [`twist_jacobian_into`], allocating the result.
pub fn twist_jacobian<A: RigidMotion<Scalar = f64>>(
    motor: &A,
    jacobian: &AnalyticJacobian<f64>,
    frame: TwistFrame,
) -> Matrix6xX<f64> {
    let mut out = Matrix6xX::zeros(jacobian.ncols());
    twist_jacobian_into(motor, jacobian, frame, &mut out);
    out
}

/// A motor of the algebra from an `f64` pose (converted into the algebra's scalar).
pub fn motor_of<A: RigidMotion>(pose: &Pose) -> A {
    let q = pose.rotation.quaternion();
    let rotation = UnitQuaternion::new_unchecked(Quaternion::new(lit(q.w), lit(q.i), lit(q.j), lit(q.k)));
    A::from_rotation_translation(&rotation, &pose.translation.map(lit))
}

/// An arm model instantiated for the algebra `A` and evaluated by the backend `B`, with a base
/// pose.
///
/// The backend is a type ([`KinematicsBackend`]) with its own model data and its own joint
/// frames: [`Native`] (the default) in the algebra's own exp and blade table, each constant
/// reduced to its non-zero blades ([`NativeArm`]); [`cdts_algebra::Canonical`] in the canonical
/// chart with every constant transform classified by its zeros ([`CanonicalArm`]). Both give
/// eq. 4 and eq. 5; the choice is made once, where the chain is built
/// (`Chain::<A, Canonical>::new`, or [`Chain::with_backend`]).
///
/// ```
/// use cdts_algebra::RigidMotion;
/// use cdts_core::kinematics::Chain;
/// use cdts_core::robot::{panda, Pose};
/// use cdts_core::workcell::{DEFAULT_EE_FRAME, PANDA_READY};
/// use cdts_dq::DualQuaternion;
///
/// let chain = Chain::<DualQuaternion<f64>>::new(panda(DEFAULT_EE_FRAME)?, &Pose::identity());
/// // The same arm in the canonical chart (the cross-check): the same motor to rounding.
/// let canonical = chain.clone().with_backend::<cdts_algebra::Canonical>();
/// let (a, b) = (chain.forward(&PANDA_READY)?, canonical.forward(&PANDA_READY)?);
/// assert!((a.coefficients() - b.coefficients()).norm() < 1e-14);
/// let mut state = chain.state(); // reuse it: evaluation allocates nothing
/// chain.evaluate(&PANDA_READY, &mut state)?;
/// assert_eq!(state.jacobian.shape(), (8, 7));
/// assert_eq!(state.ee.coefficients(), chain.forward(&PANDA_READY)?.coefficients());
/// // Bad input is a typed error, not a panic or a NaN.
/// assert!(chain.forward(&[0.0; 6]).is_err() && chain.forward(&[f64::NAN; 7]).is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug)]
pub struct Chain<A: OwnKinematics, B: KinematicsBackend = Native> {
    model: ArmModel,
    base_pose: Pose,
    base: A,
    arm: B::Arm<A>,
}

/// Everything one kinematics pass computes; reuse it across calls (no allocation).
#[derive(Clone, Debug)]
pub struct ChainState<A: OwnKinematics, B: KinematicsBackend = Native> {
    /// The end-effector motor `M`.
    pub ee: A,
    /// The analytic Jacobian `∂M/∂q` (N x n, N the representation's coefficient count).
    pub jacobian: AnalyticJacobian<A::Scalar>,
    /// The joint frames `F_i`, as the backend keeps them.
    frames: Vec<B::Frame<A>>,
}

impl<A: OwnKinematics, B: KinematicsBackend> ChainState<A, B> {
    /// `F_i`: the world frame of joint i after its motion, as a motor of the algebra.
    pub fn frame(&self, i: usize) -> A {
        B::motor::<A>(&self.frames[i])
    }

    /// Every joint frame, as motors of the algebra.
    pub fn frames(&self) -> impl Iterator<Item = A> + '_ {
        self.frames.iter().map(B::motor::<A>)
    }

    /// The backend that filled this state.
    pub fn backend(&self) -> Backend {
        B::NAME
    }

    /// Rotation matrix and position of joint frame i.
    pub fn frame_rotation_translation(&self, i: usize) -> (Matrix3<A::Scalar>, Vector3<A::Scalar>) {
        B::rotation_translation::<A>(&self.frames[i])
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.frames.len()
    }
}

impl<A: OwnKinematics, B: KinematicsBackend> Chain<A, B> {
    /// Instantiates `model` for the algebra and the backend, with its root link at `base` in the
    /// world.
    pub fn new(model: ArmModel, base: &Pose) -> Self {
        let arm = B::arm::<A>(&model, base);
        Chain { base: B::motor::<A>(&B::base_frame::<A>(&arm)), arm, base_pose: *base, model }
    }

    /// The same arm, evaluated by the backend `C` (its model data built afresh).
    pub fn with_backend<C: KinematicsBackend>(self) -> Chain<A, C> {
        Chain::new(self.model, &self.base_pose)
    }

    /// The backend that evaluates this chain.
    pub fn backend(&self) -> Backend {
        B::NAME
    }

    /// The model.
    pub fn model(&self) -> &ArmModel {
        &self.model
    }

    /// The base pose the chain was built with.
    pub fn base_pose(&self) -> &Pose {
        &self.base_pose
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.model.joints.len()
    }

    /// The base motor.
    pub fn base(&self) -> &A {
        &self.base
    }

    /// A state buffer sized for this chain.
    pub fn state(&self) -> ChainState<A, B> {
        let n = self.dof();
        ChainState {
            ee: A::identity(),
            jacobian: zero_jacobian::<A>(n),
            frames: vec![B::base_frame::<A>(&self.arm); n],
        }
    }

    /// Checks the configuration's length and values.
    pub fn check(&self, q: &[A::Scalar]) -> Result<(), KinematicsError> {
        if q.len() != self.dof() {
            return Err(KinematicsError::Dimension { expected: self.dof(), found: q.len() });
        }
        // 0 x is NaN exactly for NaN and ±∞: one branch for the whole configuration.
        let zero = nalgebra::zero::<A::Scalar>();
        if q.iter().fold(zero, |acc, &x| acc + zero * x) != zero {
            // The sum is NaN only if some value is not finite, so the search always finds one.
            let joint = q.iter().position(|x| !x.is_finite()).unwrap_or_default();
            return Err(KinematicsError::NonFinite { joint });
        }
        let limit = lit::<A::Scalar>(LENGTH_LIMIT);
        let prismatic = |(j, x): &(&crate::robot::Joint, &A::Scalar)| j.kind == JointKind::Prismatic && x.abs() > limit;
        match self.model.joints.iter().zip(q).enumerate().find(|(_, jx)| prismatic(jx)) {
            Some((joint, (_, &x))) => Err(KinematicsError::OutOfRange { joint, value: cdts_algebra::to_f64(x) }),
            None => Ok(()),
        }
    }

    /// Forward kinematics only: the end-effector motor.
    pub fn forward(&self, q: &[A::Scalar]) -> Result<A, KinematicsError> {
        self.check(q)?;
        Ok(B::forward::<A>(&self.arm, q))
    }

    /// One kinematics pass: every joint frame, the end-effector motor and the analytic Jacobian.
    pub fn evaluate(&self, q: &[A::Scalar], state: &mut ChainState<A, B>) -> Result<(), KinematicsError> {
        self.check(q)?;
        state.ee = B::evaluate::<A>(&self.arm, q, &mut state.frames, &mut state.jacobian);
        Ok(())
    }

    /// [`Chain::evaluate`] with `J̇` along the (checked) joint velocities `dq` into
    /// `jacobian_dot`, returning `Ṁ`, by the backend's own formula
    /// ([`KinematicsBackend::evaluate_rates`]); `Ok(None)` if it has none (nothing evaluated).
    pub(crate) fn evaluate_rates(
        &self,
        q: &[A::Scalar],
        dq: &[A::Scalar],
        state: &mut ChainState<A, B>,
        jacobian_dot: &mut AnalyticJacobian<A::Scalar>,
    ) -> Result<Option<A>, KinematicsError> {
        self.check(q)?;
        let rates = B::evaluate_rates::<A>(&self.arm, q, dq, &mut state.frames, &mut state.jacobian, jacobian_dot);
        Ok(rates.map(|(ee, rate)| {
            state.ee = ee;
            rate
        }))
    }

    /// The spatial geometric Jacobian (Pinocchio's WORLD frame), rows `[v; w]`: the twist of
    /// the end effector expressed at the world origin, from an evaluated state
    /// ([`twist_jacobian_into`] in the algebra's own terms).
    pub fn geometric_jacobian_world(&self, state: &ChainState<A, B>) -> Matrix6xX<A::Scalar>
    where
        A: RigidMotion<Scalar = f64>,
    {
        twist_jacobian(&state.ee, &state.jacobian, TwistFrame::World)
    }

    /// The geometric Jacobian in Pinocchio's LOCAL_WORLD_ALIGNED frame, rows `[v; w]`: the
    /// linear velocity of the end-effector point and the angular velocity, in world axes.
    pub fn geometric_jacobian_local_world_aligned(&self, state: &ChainState<A, B>) -> Matrix6xX<A::Scalar>
    where
        A: RigidMotion<Scalar = f64>,
    {
        twist_jacobian(&state.ee, &state.jacobian, TwistFrame::LocalWorldAligned)
    }
}
