//! The cooperative task space of N ≥ 2 chains (arms, or the fingers of a hand), written once for
//! every motor algebra: one kinematics pass per chain, and the **mean motor**
//! `M̄ = exp((1/N) Σ_i log M_i)` with its exact Jacobian
//! `∂M̄/∂q_i = J_exp(ḡ) · (1/N) · J_log(M_i) · ∂M_i/∂q_i` (Löw, Bilaloglu, Calinon, "Cooperative
//! Task Spaces for Multi-Arm Manipulation Control based on Similarity Transformations", the part
//! every motor algebra expresses). Each `M_i` is taken in the identity's hemisphere (`±M_i` are
//! one pose, their logarithms are not), so the mean does not depend on the signs the chains carry.
//! The logarithms of the algebras differ by their generator charts (linear maps), so the mean is
//! the same pose in every algebra. For N = 2 it is not the absolute motor `Ma = M2 (M̃2 M1)^½`
//! unless `M1` and `M2` commute: the mean of two logarithms is not the geodesic midpoint.
//! Near a half turn the logarithm of a rotation jumps between opposite axes, and the mean with it:
//! a limit of the definition, not of the code (the `three-arm-mean` experiment hangs its arms from
//! the ceiling, hands up, to stay away from it; hands pointing down are half turns).
//!
//! ```
//! use cdts_algebra::LogConvention;
//! use cdts_core::multi_arm::CooperativeTaskSpace;
//! use cdts_core::kinematics::Chain;
//! use cdts_core::robot::{panda, Pose};
//! use cdts_dq::DualQuaternion;
//! use nalgebra::Vector3;
//!
//! let model = panda("panda_hand_tcp")?;
//! let base = |y: f64| Pose { translation: Vector3::new(0.0, y, 0.0), ..Pose::identity() };
//! let arms = (0..3).map(|k| Chain::<DualQuaternion<f64>>::new(model.clone(), &base(0.5 * k as f64))).collect();
//! let space = CooperativeTaskSpace::new(arms, LogConvention::Decoupled)?;
//! let mut s = space.state();
//! space.evaluate(&[0.1; 21], &mut s)?;
//! assert_eq!(s.mean_jacobian.shape(), (8, 21));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use crate::kinematics::{
    column_rate, set_column_rate, AnalyticJacobian, Chain, ChainState, KinematicsBackend, KinematicsError,
};
use crate::space::CdtsError;
use cdts_algebra::MotorChart;
use cdts_algebra::{lit, Backend, LogConvention, LogJacobian, MotorAlgebra, Native};
use std::fmt;

/// Why a cooperative task space could not be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TooFewChains {
    /// Chains given.
    pub found: usize,
}

impl fmt::Display for TooFewChains {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "a cooperative task space needs at least 2 chains, found {}", self.found)
    }
}

impl std::error::Error for TooFewChains {}

/// N chains and the exp/log convention of their mean motor.
#[derive(Clone, Debug)]
pub struct CooperativeTaskSpace<A: MotorAlgebra, B: KinematicsBackend = Native> {
    chains: Vec<Chain<A, B>>,
    /// Convention of the mean motor's exp and log.
    pub convention: LogConvention,
    /// First configuration index of each chain.
    offsets: Vec<usize>,
}

/// Everything the cooperative task space computes for one configuration.
#[derive(Clone, Debug)]
pub struct CooperativeState<A: MotorAlgebra, B: KinematicsBackend = Native> {
    /// The configuration `[q1; ...; qN]` this state was evaluated at.
    pub configuration: Vec<A::Scalar>,
    /// Each chain's kinematics (`M_i`, `∂M_i/∂q_i`).
    pub chains: Vec<ChainState<A, B>>,
    /// The mean motor `M̄`.
    pub mean: A,
    /// `∂M̄/∂q` (8 x Σ n_i).
    pub mean_jacobian: AnalyticJacobian<A::Scalar>,
    /// Each chain's `s_i J_log(s_i M_i) / N` (a workspace: the mean's Jacobian is formed from it).
    log_jacobians: Vec<LogJacobian<A::Scalar>>,
}

impl<A: MotorAlgebra, B: KinematicsBackend> CooperativeState<A, B> {
    /// The backend that computed this state.
    pub fn backend(&self) -> Backend {
        B::NAME
    }
}

impl<A: MotorAlgebra, B: KinematicsBackend> CooperativeTaskSpace<A, B> {
    /// The space of `chains` (at least two, each with its own base).
    pub fn new(chains: Vec<Chain<A, B>>, convention: LogConvention) -> Result<Self, TooFewChains> {
        if chains.len() < 2 {
            return Err(TooFewChains { found: chains.len() });
        }
        let offsets = chains
            .iter()
            .scan(0, |start, c| {
                let first = *start;
                *start += c.dof();
                Some(first)
            })
            .collect();
        Ok(CooperativeTaskSpace { chains, convention, offsets })
    }

    /// The same chains, evaluated by the backend `C`.
    pub fn with_backend<C: KinematicsBackend>(self) -> CooperativeTaskSpace<A, C> {
        let chains = self.chains.into_iter().map(Chain::with_backend).collect();
        CooperativeTaskSpace { chains, convention: self.convention, offsets: self.offsets }
    }

    /// The chains.
    pub fn chains(&self) -> &[Chain<A, B>] {
        &self.chains
    }

    /// The first configuration index of each chain.
    pub fn offsets(&self) -> &[usize] {
        &self.offsets
    }

    /// Joints of all chains.
    pub fn dof(&self) -> usize {
        self.chains.iter().map(Chain::dof).sum()
    }

    /// The backend of the chains.
    pub fn backend(&self) -> Backend {
        B::NAME
    }

    /// A state buffer sized for these chains.
    pub fn state(&self) -> CooperativeState<A, B> {
        CooperativeState {
            configuration: vec![nalgebra::zero(); self.dof()],
            chains: self.chains.iter().map(Chain::state).collect(),
            mean: A::identity(),
            mean_jacobian: crate::kinematics::zero_jacobian::<A>(self.dof()),
            log_jacobians: vec![LogJacobian::zeros(); self.chains.len()],
        }
    }

    /// Evaluates every chain at its part of `q = [q1; ...; qN]`, and the mean motor.
    pub fn evaluate(&self, q: &[A::Scalar], state: &mut CooperativeState<A, B>) -> Result<(), CdtsError> {
        if q.len() != self.dof() {
            return Err(KinematicsError::Dimension { expected: self.dof(), found: q.len() }.into());
        }
        for ((chain, s), &first) in self.chains.iter().zip(&mut state.chains).zip(&self.offsets) {
            chain.evaluate(&q[first..first + chain.dof()], s).map_err(|e| e.offset(first))?;
        }
        state.configuration.copy_from_slice(q);
        self.mean(state)
    }

    /// eq. (mean motor): `M̄ = exp((1/N) Σ log(s_i M_i))` and its Jacobian, by the backend's exp
    /// and log, from the kinematics already in `state`.
    fn mean(&self, state: &mut CooperativeState<A, B>) -> Result<(), CdtsError> {
        let weight = lit::<A::Scalar>(1.0 / self.chains.len() as f64);
        let mut sum = cdts_algebra::Generator::<A::Scalar>::zeros();
        // Each chain's `s_i J_log(s_i M_i) / N`, applied to its columns below.
        for (arm, (s, chain_log)) in state.chains.iter().zip(&mut state.log_jacobians).enumerate() {
            let sign = s.ee.hemisphere();
            let m = s.ee.with_positive_scalar();
            cdts_algebra::canonical::check_loggable(&m.to_canonical(), "log").map_err(|error| CdtsError::Algebra {
                quantity: format!("mean motor (arm {} of {})", arm + 1, self.chains.len()),
                error,
            })?;
            let (log, jacobian) = B::log_with_jacobian_unchecked(&m, self.convention);
            sum += log * weight;
            *chain_log = jacobian * (weight * sign);
        }
        let (mean, exp_jacobian) = B::exp_with_jacobian::<A>(&sum, self.convention);
        state.mean = mean;
        for ((s, log_jacobian), &first) in state.chains.iter().zip(&state.log_jacobians).zip(&self.offsets) {
            let chain = exp_jacobian * log_jacobian;
            for k in 0..s.jacobian.ncols() {
                let column = chain * column_rate::<A>(&s.jacobian, k).coefficients();
                set_column_rate(&mut state.mean_jacobian, first + k, &A::from_coefficients(&column));
            }
        }
        Ok(())
    }
}
