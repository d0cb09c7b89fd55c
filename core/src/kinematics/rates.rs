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
//! The geometric Jacobians' `J̇` come from the geometric Jacobian itself, the bracket of each
//! joint's twist with the motion of the joints before it
//! ([`ChainRateState::twist_jacobian_derivative_into`]), as Pinocchio computes it.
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
use cdts_algebra::RigidMotion;
use cdts_algebra::{MotorChart, Native};
use nalgebra::{DMatrix, Dim, Matrix, Matrix6xX, RawStorage, Vector6};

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
    velocity: Vec<f64>,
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
            velocity: vec![0.0; n],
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
        state.velocity.copy_from_slice(dq);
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
        state.velocity.copy_from_slice(dq);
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
    ///
    /// From the geometric Jacobian itself ([`twist_jacobian_derivative_into`]); the algebra's own
    /// `J̇` mapped into twists over dual numbers gives the same to 1e-12
    /// (`bracket_is_the_rate_of_the_twists`).
    pub fn twist_jacobian_derivative_into(&self, frame: TwistFrame, out: &mut Matrix6xX<f64>) {
        twist_rates_into(&self.ee, &self.jacobian, &self.velocity, frame, out);
    }

    /// [`ChainRateState::twist_jacobian_derivative_into`], allocating the result.
    pub fn twist_jacobian_derivative(&self, frame: TwistFrame) -> Matrix6xX<f64> {
        let mut out = Matrix6xX::zeros(self.jacobian.ncols());
        self.twist_jacobian_derivative_into(frame, &mut out);
        out
    }
}

/// The time derivative of a serial chain's geometric Jacobian in `frame` (6 x n, rows `[v; ω]`,
/// Pinocchio's `getFrameJacobianTimeVariation`) from its end-effector motor and analytic Jacobian
/// at `q` (a [`ChainState`]'s `ee` and `jacobian`) and the joint velocities `dq`, into `out`
/// (resized only if its width differs); no pass over the chain, no allocation.
///
/// Joint k's world twist `ξ_k` moves with the joints before it, `ξ̇_k = [V_<k, ξ_k]` (`V_<k =
/// Σ_{j<k} q̇_j ξ_j`, the bracket of twists); the body twists move with the joints after it,
/// `ξ̇ᵇ_k = [ξᵇ_k, Vᵇ_>k]`; and `LOCAL_WORLD_ALIGNED`'s `ṫ_k = v_k + ω_k × t` has the rate
/// `v̇_k + ω̇_k × t + ω_k × ṫ`.
///
/// ```
/// use cdts_core::kinematics::{twist_jacobian_derivative_into, Chain, TwistFrame};
/// use cdts_core::robot::{panda, Pose};
/// use cdts_core::workcell::{DEFAULT_EE_FRAME, PANDA_READY};
/// use cdts_dq::DualQuaternion;
///
/// let chain = Chain::<DualQuaternion<f64>>::new(panda(DEFAULT_EE_FRAME)?, &Pose::identity());
/// let mut state = chain.state();
/// chain.evaluate(&PANDA_READY, &mut state)?;
/// let dq = [0.1, -0.2, 0.3, 0.1, 0.2, -0.1, 0.5];
/// let mut j_dot = nalgebra::Matrix6xX::zeros(7);
/// twist_jacobian_derivative_into(&state.ee, &state.jacobian, &dq, TwistFrame::LocalWorldAligned, &mut j_dot)?;
/// // The same as the rates' state gives.
/// let rates = chain.rates();
/// let mut moving = rates.state();
/// rates.evaluate(&PANDA_READY, &dq, &mut moving)?;
/// assert_eq!(j_dot, moving.twist_jacobian_derivative(TwistFrame::LocalWorldAligned));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
///
/// [`KinematicsError::VelocityDimension`] when `dq` has not one entry per column, and
/// [`KinematicsError::NonFiniteVelocity`] when one is not finite.
pub fn twist_jacobian_derivative_into<A: RigidMotion<Scalar = f64>>(
    motor: &A,
    jacobian: &AnalyticJacobian<f64>,
    dq: &[f64],
    frame: TwistFrame,
    out: &mut Matrix6xX<f64>,
) -> Result<(), KinematicsError> {
    check_velocity(dq, jacobian.ncols())?;
    twist_rates_into(motor, jacobian, dq, frame, out);
    Ok(())
}

/// [`twist_jacobian_derivative_into`] for a `dq` of the right length: the twists are written
/// into `out`, then each column replaced by its rate.
fn twist_rates_into<A: RigidMotion<Scalar = f64>>(
    motor: &A,
    jacobian: &AnalyticJacobian<f64>,
    dq: &[f64],
    frame: TwistFrame,
    out: &mut Matrix6xX<f64>,
) {
    let n = jacobian.ncols();
    let own = if frame == TwistFrame::Local { TwistFrame::Local } else { TwistFrame::World };
    twist_jacobian_into(motor, jacobian, own, out);
    let twist = |out: &Matrix6xX<f64>, k: usize| Vector6::from_column_slice(out.fixed_view::<6, 1>(0, k).as_slice());
    let mut sum = Vector6::zeros();
    if frame == TwistFrame::Local {
        for k in (0..n).rev() {
            let xi = twist(out, k);
            out.set_column(k, &bracket(&xi, &sum));
            sum += xi * dq[k];
        }
        return;
    }
    // LOCAL_WORLD_ALIGNED's point t and its rate ṫ = v + ω × t of the whole motion.
    let aligned = (frame == TwistFrame::LocalWorldAligned).then(|| {
        let t = motor.translation();
        let velocity: Vector6<f64> = (0..n).map(|k| twist(out, k) * dq[k]).sum();
        (t, velocity.fixed_rows::<3>(0) + velocity.fixed_rows::<3>(3).cross(&t))
    });
    for (k, &q_dot) in dq.iter().enumerate() {
        let xi = twist(out, k);
        let mut rate = bracket(&sum, &xi);
        if let Some((t, t_dot)) = &aligned {
            let v_dot = rate.fixed_rows::<3>(0) + rate.fixed_rows::<3>(3).cross(t) + xi.fixed_rows::<3>(3).cross(t_dot);
            rate.fixed_rows_mut::<3>(0).copy_from(&v_dot);
        }
        out.set_column(k, &rate);
        sum += xi * q_dot;
    }
}

/// The bracket of twists `[a, b] = [ω_a × v_b + v_a × ω_b; ω_a × ω_b]` (rows `[v; ω]`): the rate
/// of `b` carried by the motion `a`, Pinocchio's motion cross product `a ×ₘ b`.
fn bracket(a: &Vector6<f64>, b: &Vector6<f64>) -> Vector6<f64> {
    let (va, wa, vb, wb) = (a.fixed_rows::<3>(0), a.fixed_rows::<3>(3), b.fixed_rows::<3>(0), b.fixed_rows::<3>(3));
    let (v, w) = (wa.cross(&vb) + va.cross(&wb), wa.cross(&wb));
    Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::{panda, Pose};
    use cdts_dq::DualQuaternion;
    use nalgebra::RawStorageMut;

    /// The derivative parts of a matrix of dual numbers into `rate` (same shape).
    fn rates_into<R: Dim, C: Dim, S: RawStorage<Dual, R, C>, T: RawStorageMut<f64, R, C>>(
        dual: &Matrix<Dual, R, C, S>,
        rate: &mut Matrix<f64, R, C, T>,
    ) {
        for (r, d) in rate.iter_mut().zip(dual.iter()) {
            *r = d.eps;
        }
    }

    /// The algebra's own `J̇` carried into twists over dual numbers, the way the bracket is checked.
    fn twist_rates_over_duals(s: &ChainRateState<DualQuaternion<f64>>, frame: TwistFrame) -> Matrix6xX<f64> {
        let n = s.jacobian.ncols();
        let mut along = zero_jacobian::<<DualQuaternion<f64> as Differentiable>::Dual>(n);
        join_dual(&s.jacobian, &s.jacobian_dot, &mut along);
        let mut twist = Matrix6xX::<Dual>::zeros(n);
        twist_jacobian_into(&DualQuaternion::dual_of(&s.ee, &s.ee_rate), &along, frame, &mut twist);
        let mut out = Matrix6xX::zeros(n);
        rates_into(&twist, &mut out);
        out
    }

    #[test]
    fn bracket_is_the_rate_of_the_twists() {
        let chain = Chain::<DualQuaternion<f64>>::new(panda("panda_hand_tcp").unwrap(), &Pose::identity());
        let (rates, mut s) = (chain.rates(), chain.rates().state());
        for sample in 0..20 {
            let q: Vec<f64> = (0..7).map(|k| (1.7 * (sample * 7 + k) as f64).sin() * 2.0).collect();
            let dq: Vec<f64> = (0..7).map(|k| (0.9 * (sample * 7 + k) as f64).cos() * 1.5).collect();
            rates.evaluate(&q, &dq, &mut s).unwrap();
            for frame in [TwistFrame::World, TwistFrame::Local, TwistFrame::LocalWorldAligned] {
                let (bracket, duals) = (s.twist_jacobian_derivative(frame), twist_rates_over_duals(&s, frame));
                assert!((&bracket - &duals).amax() <= 1e-12 * duals.amax().max(1.0), "{frame:?}: {bracket} {duals}");
            }
        }
    }

    #[test]
    fn a_bad_velocity_is_refused() {
        let chain = Chain::<DualQuaternion<f64>>::new(panda("panda_hand_tcp").unwrap(), &Pose::identity());
        let mut s = chain.state();
        chain.evaluate(&[0.0; 7], &mut s).unwrap();
        let mut out = Matrix6xX::zeros(7);
        let refused = |dq: &[f64], out: &mut Matrix6xX<f64>| {
            twist_jacobian_derivative_into(&s.ee, &s.jacobian, dq, TwistFrame::World, out).unwrap_err()
        };
        assert_eq!(refused(&[0.0; 6], &mut out), KinematicsError::VelocityDimension { expected: 7, found: 6 });
        let nan = [0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0];
        assert_eq!(refused(&nan, &mut out), KinematicsError::NonFiniteVelocity { joint: 2 });
    }
}
