//! The cooperative dual-task space of two arms, written once for every motor algebra.
//!
//! - relative motor `Mr = M̃2 M1`, `Jr = [M̃2 J1, J̃2 M1]` (paper eq. 6-7);
//! - absolute motor `Ma = M2 exp(½ log Mr)` (eq. 8) with the exact Jacobian
//!   `Ja = M2 J_half + [0, J2 exp(½ log Mr)]`, `J_half = J_exp(½ log Mr) · ½ · J_log(Mr) · Jr`
//!   (eq. 9-10; the paper's eq. 10 omits the factor ½).
//!
//! [`DualArm::evaluate`] runs one kinematics pass per arm and derives everything from it,
//! allocating nothing on a reused [`CdtsState`]. The products are the backend's
//! ([`CdtsBackend`]): [`cdts_algebra::Canonical`] runs them in the canonical chart (`canonical.rs`),
//! [`cdts_algebra::Native`] in the algebra's own product, exp and log (`native.rs`).

use crate::kinematics::{
    twist_jacobian_into, zero_jacobian, AnalyticJacobian, Chain, ChainState, KinematicsBackend, KinematicsError,
    OwnKinematics, Rates, TwistFrame,
};
use cdts_algebra::{AlgebraError, Backend, LogConvention, MotorChart, Native};
use nalgebra::Matrix6xX;
use std::fmt;

mod blade_rates;
mod canonical;
mod native;
mod rates;
pub use blade_rates::blade_relative_absolute_rates;
pub use native::{blade_relative_absolute, composed_relative_absolute};
pub use rates::{CdtsRateState, CdtsRates};

/// The CDTS products of a backend: eq. 6-10 from both arms' kinematics.
pub trait CdtsBackend: KinematicsBackend {
    /// `Mr`, `Jr`, `Mr^½`, `Ma` and `Ja` into `state`, whose arm kinematics and configuration
    /// are already evaluated.
    fn relative_absolute<A: OwnKinematics>(
        arms: &DualArm<A, Self>,
        state: &mut CdtsState<A, Self>,
    ) -> Result<(), CdtsError>;

    /// eq. 6-10 differentiated by this backend's own formula: `Jr`, `J̇r`, `Ja`, `J̇a` and the
    /// motors' rates into `state`, whose arms' `M`, `Ṁ`, `J` and `J̇` are evaluated. `None` (the
    /// default): the backend has none, and the CDTS runs over dual numbers
    /// ([`CdtsRates::evaluate_dual`]).
    fn relative_absolute_rates<A: Rates>(
        _convention: LogConvention,
        _state: &mut CdtsRateState<A, Self>,
    ) -> Option<Result<(), CdtsError>> {
        None
    }
}

/// Why a CDTS evaluation failed.
#[derive(Clone, Debug, PartialEq)]
pub enum CdtsError {
    /// The configuration was refused.
    Kinematics(KinematicsError),
    /// A motor whose logarithm is needed has none (it is not a unit motor to working precision:
    /// the arms' coordinates are too large for double precision). `quantity` names it: the
    /// relative motor `M̃2 M1` of two arms, or an arm's motor in the N-arm mean.
    Algebra {
        /// Which motor: `"relative motor"`, `"mean motor (arm 2)"`, ...
        quantity: String,
        /// What the algebra said.
        error: AlgebraError,
    },
}

impl fmt::Display for CdtsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CdtsError::Kinematics(e) => write!(f, "{e}"),
            CdtsError::Algebra { quantity, error } => write!(f, "{quantity}: {error}"),
        }
    }
}

impl std::error::Error for CdtsError {}

impl CdtsError {
    /// The relative motor has no logarithm.
    pub fn relative(error: AlgebraError) -> Self {
        CdtsError::Algebra { quantity: "relative motor".into(), error }
    }
}

impl From<KinematicsError> for CdtsError {
    fn from(e: KinematicsError) -> Self {
        CdtsError::Kinematics(e)
    }
}

/// Two arms and the exp/log convention of the absolute motor.
#[derive(Clone, Debug)]
pub struct DualArm<A: OwnKinematics, B: CdtsBackend = Native> {
    /// Arm 1 (its joints come first in the configuration).
    pub arm1: Chain<A, B>,
    /// Arm 2.
    pub arm2: Chain<A, B>,
    /// Convention of `exp(½ log Mr)`.
    pub convention: LogConvention,
}

/// Everything the CDTS computes for one configuration.
#[derive(Clone, Debug)]
pub struct CdtsState<A: OwnKinematics, B: CdtsBackend = Native> {
    /// The configuration `[q1; q2]` this state was evaluated at.
    pub configuration: Vec<A::Scalar>,
    /// Arm 1's kinematics (M1, J1).
    pub arm1: ChainState<A, B>,
    /// Arm 2's kinematics (M2, J2).
    pub arm2: ChainState<A, B>,
    /// `Mr = M̃2 M1`.
    pub relative: A,
    /// `Jr` (N x (n1 + n2), N the representation's coefficient count).
    pub relative_jacobian: AnalyticJacobian<A::Scalar>,
    /// `Mr^½ = exp(½ log Mr)`.
    pub half_relative: A,
    /// `Ma = M2 Mr^½`.
    pub absolute: A,
    /// `Ja` (N x (n1 + n2)).
    pub absolute_jacobian: AnalyticJacobian<A::Scalar>,
}

impl<A: OwnKinematics, B: CdtsBackend> CdtsState<A, B> {
    /// The backend that computed this state (tasks take their logarithms from the same one).
    pub fn backend(&self) -> Backend {
        B::NAME
    }
}

impl<A: OwnKinematics<Scalar = f64>, B: CdtsBackend> CdtsState<A, B> {
    /// The geometric Jacobian of the relative motion (6 x (n1 + n2), rows `[v; ω]`): the twist of
    /// end effector 1 relative to end effector 2, expressed in end effector 2's frame
    /// (`frame` as for any motor, with end effector 2 as the reference).
    pub fn relative_twist_jacobian_into(&self, frame: TwistFrame, out: &mut Matrix6xX<f64>) {
        twist_jacobian_into(&self.relative, &self.relative_jacobian, frame, out);
    }

    /// The geometric Jacobian of the absolute frame (6 x (n1 + n2), rows `[v; ω]`), in the world.
    pub fn absolute_twist_jacobian_into(&self, frame: TwistFrame, out: &mut Matrix6xX<f64>) {
        twist_jacobian_into(&self.absolute, &self.absolute_jacobian, frame, out);
    }

    /// [`CdtsState::relative_twist_jacobian_into`], allocating the result.
    pub fn relative_twist_jacobian(&self, frame: TwistFrame) -> Matrix6xX<f64> {
        let mut out = Matrix6xX::zeros(self.relative_jacobian.ncols());
        self.relative_twist_jacobian_into(frame, &mut out);
        out
    }

    /// [`CdtsState::absolute_twist_jacobian_into`], allocating the result.
    pub fn absolute_twist_jacobian(&self, frame: TwistFrame) -> Matrix6xX<f64> {
        let mut out = Matrix6xX::zeros(self.absolute_jacobian.ncols());
        self.absolute_twist_jacobian_into(frame, &mut out);
        out
    }
}

impl<A: OwnKinematics, B: CdtsBackend> DualArm<A, B> {
    /// Two arms with the given convention.
    pub fn new(arm1: Chain<A, B>, arm2: Chain<A, B>, convention: LogConvention) -> Self {
        DualArm { arm1, arm2, convention }
    }

    /// Total number of joints.
    pub fn dof(&self) -> usize {
        self.arm1.dof() + self.arm2.dof()
    }

    /// A state buffer sized for these arms.
    pub fn state(&self) -> CdtsState<A, B> {
        let n = self.dof();
        CdtsState {
            configuration: vec![nalgebra::zero::<A::Scalar>(); n],
            arm1: self.arm1.state(),
            arm2: self.arm2.state(),
            relative: A::identity(),
            relative_jacobian: zero_jacobian::<A>(n),
            half_relative: A::identity(),
            absolute: A::identity(),
            absolute_jacobian: zero_jacobian::<A>(n),
        }
    }

    /// The backend of the kinematics and of the CDTS products.
    pub fn backend(&self) -> Backend {
        B::NAME
    }

    /// The same arms, evaluated by the backend `C`.
    pub fn with_backend<C: CdtsBackend>(self) -> DualArm<A, C> {
        DualArm { arm1: self.arm1.with_backend(), arm2: self.arm2.with_backend(), convention: self.convention }
    }

    /// Evaluates the CDTS at `q = [q1; q2]`.
    pub fn evaluate(&self, q: &[A::Scalar], state: &mut CdtsState<A, B>) -> Result<(), CdtsError> {
        let n1 = self.arm1.dof();
        if q.len() != self.dof() {
            return Err(KinematicsError::Dimension { expected: self.dof(), found: q.len() }.into());
        }
        self.arm1.evaluate(&q[..n1], &mut state.arm1)?;
        self.arm2.evaluate(&q[n1..], &mut state.arm2).map_err(|e| e.offset(n1))?;
        state.configuration.copy_from_slice(q);
        B::relative_absolute::<A>(self, state)
    }
}
