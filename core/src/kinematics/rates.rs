//! Time derivatives of the kinematics along a motion: `J̇ = Σ_k q̇_k ∂J/∂q_k` of the analytic
//! Jacobian (eq. 5) and of the geometric Jacobians in the three frames.
//!
//! Two ways, each checking the other:
//! - the backend's own formula where it has one ([`KinematicsBackend::evaluate_rates`]): the
//!   native backend of every 8-blade motor algebra runs `J̇_i = V_{<i} J_i + W_i U_i` in the
//!   algebra's own products, fused with its pass (`blade_rates.rs`);
//! - the chain's own pass, written once over [`RigidMotion`](cdts_algebra::RigidMotion), run over
//!   dual numbers at `q + ε q̇` ([`cdts_algebra::dual`], [`ChainRates::evaluate_dual`]): each
//!   algebra's own product, exp and chart, each backend's own pass, and the derivative exact to
//!   rounding (no step size). Any other representation, and the canonical backend, take it.
//!
//! ```
//! use cdts_algebra::RigidMotion;
//! use cdts_core::kinematics::{Chain, TwistFrame};
//! use cdts_core::robot::{panda, Pose};
//! use cdts_core::workcell::{DEFAULT_EE_FRAME, PANDA_READY};
//! use cdts_dq::DualQuaternion;
//!
//! let chain = Chain::<DualQuaternion<f64>>::new(panda(DEFAULT_EE_FRAME)?, &Pose::identity());
//! let rates = chain.rates();
//! let mut state = rates.state();
//! let dq = [0.1, -0.2, 0.3, 0.1, 0.2, -0.1, 0.5];
//! rates.evaluate(&PANDA_READY, &dq, &mut state)?;
//! assert_eq!(state.jacobian_dot.shape(), (8, 7));
//! // Ṁ = J q̇.
//! let m_dot = &state.jacobian * nalgebra::DVector::from_column_slice(&dq);
//! assert!((m_dot - nalgebra::DVector::from_column_slice(state.ee_rate.coefficients().as_slice())).amax() < 1e-15);
//! let world_dot = state.twist_jacobian_derivative(TwistFrame::World);
//! assert_eq!(world_dot.shape(), (6, 7));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use super::{twist_jacobian_into, zero_jacobian, AnalyticJacobian, Chain, ChainState, KinematicsBackend};
use super::{KinematicsError, OwnKinematics, TwistFrame};
use cdts_algebra::dual::{along_into, Differentiable, Dual};
use cdts_algebra::{MotorChart, Native};
use nalgebra::{DMatrix, Dim, Matrix, Matrix6xX, RawStorage, RawStorageMut};

/// A representation whose kinematics run over dual numbers too: every [`OwnKinematics`] over
/// `f64` whose [`Differentiable::Dual`] is one (the three algebras, and any representation
/// generic over its scalar).
pub trait Rates: OwnKinematics<Scalar = f64> + Differentiable<Dual: OwnKinematics> {}

impl<A: OwnKinematics<Scalar = f64> + Differentiable<Dual: OwnKinematics>> Rates for A {}

/// Splits a matrix of dual numbers into its values and its derivatives (same shapes; the outputs
/// are resized only if their shapes differ).
pub fn split_dual<R: Dim, C: Dim, S: RawStorage<Dual, R, C>>(
    dual: &Matrix<Dual, R, C, S>,
    value: &mut DMatrix<f64>,
    rate: &mut DMatrix<f64>,
) {
    let shape = dual.shape();
    for out in [&mut *value, &mut *rate] {
        if out.shape() != shape {
            *out = DMatrix::zeros(shape.0, shape.1);
        }
    }
    for (k, d) in dual.iter().enumerate() {
        value[k] = d.re;
        rate[k] = d.eps;
    }
}

/// The derivative parts of a matrix of dual numbers into `rate` (same shape).
fn rates_into<R: Dim, C: Dim, S: RawStorage<Dual, R, C>, T: RawStorageMut<f64, R, C>>(
    dual: &Matrix<Dual, R, C, S>,
    rate: &mut Matrix<f64, R, C, T>,
) {
    for (r, d) in rate.iter_mut().zip(dual.iter()) {
        *r = d.eps;
    }
}

/// Checks a velocity vector's length and values.
pub(crate) fn check_velocity(dq: &[f64], dof: usize) -> Result<(), KinematicsError> {
    if dq.len() != dof {
        return Err(KinematicsError::VelocityDimension { expected: dof, found: dq.len() });
    }
    match dq.iter().position(|v| !v.is_finite()) {
        Some(joint) => Err(KinematicsError::NonFiniteVelocity { joint }),
        None => Ok(()),
    }
}

/// A chain evaluated along a motion: its backend's own `J̇` where it has one (the native
/// backend of an 8-blade motor algebra: `blade_rates.rs`), else its pass over dual
/// numbers ([`Chain::rates`]).
#[derive(Clone, Debug)]
pub struct ChainRates<A: Rates, B: KinematicsBackend = Native> {
    plain: Chain<A, B>,
    chain: Chain<A::Dual, B>,
}

/// What [`ChainRates::evaluate`] computes: the motor, the analytic Jacobian and their time
/// derivatives. Reuse it across calls (no allocation).
#[derive(Clone, Debug)]
pub struct ChainRateState<A: Rates, B: KinematicsBackend = Native> {
    /// The pass over dual numbers (frames, `M + ε Ṁ`, `J + ε J̇`), filled by
    /// [`ChainRates::evaluate_dual`] (and by [`ChainRates::evaluate`] when the backend has no
    /// `J̇` of its own).
    pub dual: ChainState<A::Dual, B>,
    plain: ChainState<A, B>,
    q: Vec<Dual>,
    /// The end-effector motor `M`.
    pub ee: A,
    /// Its rate `Ṁ = J q̇`.
    pub ee_rate: A,
    /// The analytic Jacobian `J = ∂M/∂q`.
    pub jacobian: AnalyticJacobian<f64>,
    /// Its time derivative `J̇`.
    pub jacobian_dot: AnalyticJacobian<f64>,
    along: AnalyticJacobian<Dual>,
    twist: Matrix6xX<Dual>,
}

impl<A: Rates, B: KinematicsBackend> Chain<A, B> {
    /// The same arm and backend along a motion, for time derivatives ([`ChainRates`]).
    pub fn rates(&self) -> ChainRates<A, B> {
        ChainRates { plain: self.clone(), chain: Chain::new(self.model().clone(), self.base_pose()) }
    }
}

impl<A: Rates, B: KinematicsBackend> ChainRates<A, B> {
    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.chain.dof()
    }

    /// The chain over dual numbers.
    pub fn chain(&self) -> &Chain<A::Dual, B> {
        &self.chain
    }

    /// A state buffer sized for this chain.
    pub fn state(&self) -> ChainRateState<A, B> {
        let n = self.dof();
        ChainRateState {
            dual: self.chain.state(),
            plain: self.plain.state(),
            q: vec![Dual::from(0.0); n],
            ee: A::identity(),
            ee_rate: A::identity(),
            jacobian: zero_jacobian::<A>(n),
            jacobian_dot: zero_jacobian::<A>(n),
            along: zero_jacobian::<A::Dual>(n),
            twist: Matrix6xX::zeros(n),
        }
    }

    fn check(&self, q: &[f64], dq: &[f64]) -> Result<(), KinematicsError> {
        check_velocity(dq, self.dof())?;
        if q.len() != self.dof() {
            return Err(KinematicsError::Dimension { expected: self.dof(), found: q.len() });
        }
        Ok(())
    }

    /// The kinematics at `q` moving at `dq`: `M`, `Ṁ`, `J` and `J̇` into `state`, by the
    /// backend's own `J̇` where it has one ([`KinematicsBackend::evaluate_rates`]), else over dual
    /// numbers.
    pub fn evaluate(&self, q: &[f64], dq: &[f64], state: &mut ChainRateState<A, B>) -> Result<(), KinematicsError> {
        self.check(q, dq)?;
        match self.plain.evaluate_rates(q, dq, &mut state.plain, &mut state.jacobian_dot)? {
            Some(rate) => {
                (state.ee, state.ee_rate) = (state.plain.ee, rate);
                state.jacobian.copy_from(&state.plain.jacobian);
                Ok(())
            }
            None => self.evaluate_dual(q, dq, state),
        }
    }

    /// [`ChainRates::evaluate`] by the pass over dual numbers, whatever the backend, filling
    /// [`ChainRateState::dual`] too (every frame with its rate).
    pub fn evaluate_dual(
        &self,
        q: &[f64],
        dq: &[f64],
        state: &mut ChainRateState<A, B>,
    ) -> Result<(), KinematicsError> {
        self.check(q, dq)?;
        along_into(q, dq, &mut state.q);
        self.chain.evaluate(&state.q, &mut state.dual)?;
        state.ee = A::value_of(&state.dual.ee);
        state.ee_rate = A::rate_of(&state.dual.ee);
        split_dual(&state.dual.jacobian, &mut state.jacobian, &mut state.jacobian_dot);
        Ok(())
    }
}

/// `x + ε ẋ` of an analytic Jacobian, into `out` (same shape).
pub(crate) fn join_dual(value: &AnalyticJacobian<f64>, rate: &AnalyticJacobian<f64>, out: &mut AnalyticJacobian<Dual>) {
    for ((o, &v), &r) in out.iter_mut().zip(value.iter()).zip(rate.iter()) {
        *o = Dual::new(v, r);
    }
}

impl<A: Rates, B: KinematicsBackend> ChainRateState<A, B> {
    /// The time derivative of the geometric Jacobian in `frame` (6 x n, rows `[v; ω]`, as
    /// [`twist_jacobian_into`]) into `out`: Pinocchio's `getFrameJacobianTimeVariation`.
    pub fn twist_jacobian_derivative_into(&mut self, frame: TwistFrame, out: &mut Matrix6xX<f64>) {
        join_dual(&self.jacobian, &self.jacobian_dot, &mut self.along);
        twist_jacobian_into(&A::dual_of(&self.ee, &self.ee_rate), &self.along, frame, &mut self.twist);
        if out.ncols() != self.twist.ncols() {
            *out = Matrix6xX::zeros(self.twist.ncols());
        }
        rates_into(&self.twist, out);
    }

    /// [`ChainRateState::twist_jacobian_derivative_into`], allocating the result.
    pub fn twist_jacobian_derivative(&mut self, frame: TwistFrame) -> Matrix6xX<f64> {
        let mut out = Matrix6xX::zeros(self.jacobian.ncols());
        self.twist_jacobian_derivative_into(frame, &mut out);
        out
    }
}
