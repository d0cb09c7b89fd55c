//! The cooperative dual-task space of two arms, written once for every motor algebra.
//!
//! - relative motor `Mr = M̃2 M1`, `Jr = [M̃2 J1, J̃2 M1]` (paper eq. 6-7);
//! - absolute motor `Ma = M2 exp(½ log Mr)` (eq. 8) with the exact Jacobian
//!   `Ja = M2 J_half + [0, J2 exp(½ log Mr)]`, `J_half = J_exp(½ log Mr) · ½ · J_log(Mr) · Jr`
//!   (eq. 9-10; the paper's eq. 10 omits the factor ½).
//!
//! [`DualArm::evaluate`] runs one kinematics pass per arm and derives everything from it,
//! allocating nothing on a reused [`CdtsState`].

use crate::kinematics::{twist_jacobian_into, AnalyticJacobian, Chain, ChainState, KinematicsError, TwistFrame};
use cdts_algebra::{AlgebraError, Coefficients, LogConvention, MotorAlgebra};
use nalgebra::Matrix6xX;
use std::fmt;

/// Why a CDTS evaluation failed.
#[derive(Clone, Debug, PartialEq)]
pub enum CdtsError {
    /// The configuration was refused.
    Kinematics(KinematicsError),
    /// The relative motor has no logarithm (a relative rotation of a full turn).
    Algebra(AlgebraError),
}

impl fmt::Display for CdtsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CdtsError::Kinematics(e) => write!(f, "{e}"),
            CdtsError::Algebra(e) => write!(f, "relative motor: {e}"),
        }
    }
}

impl std::error::Error for CdtsError {}

impl From<KinematicsError> for CdtsError {
    fn from(e: KinematicsError) -> Self {
        CdtsError::Kinematics(e)
    }
}

/// Two arms and the exp/log convention of the absolute motor.
#[derive(Clone, Debug)]
pub struct DualArm<A: MotorAlgebra<Scalar = f64>> {
    /// Arm 1 (its joints come first in the configuration).
    pub arm1: Chain<A>,
    /// Arm 2.
    pub arm2: Chain<A>,
    /// Convention of `exp(½ log Mr)`.
    pub convention: LogConvention,
}

/// Everything the CDTS computes for one configuration.
#[derive(Clone, Debug)]
pub struct CdtsState<A: MotorAlgebra<Scalar = f64>> {
    /// The configuration `[q1; q2]` this state was evaluated at.
    pub configuration: Vec<f64>,
    /// Arm 1's kinematics (M1, J1).
    pub arm1: ChainState<A>,
    /// Arm 2's kinematics (M2, J2).
    pub arm2: ChainState<A>,
    /// `Mr = M̃2 M1`.
    pub relative: A,
    /// `Jr` (8 x (n1 + n2)).
    pub relative_jacobian: AnalyticJacobian<f64>,
    /// `Mr^½ = exp(½ log Mr)`.
    pub half_relative: A,
    /// `Ma = M2 Mr^½`.
    pub absolute: A,
    /// `Ja` (8 x (n1 + n2)).
    pub absolute_jacobian: AnalyticJacobian<f64>,
}

impl<A: MotorAlgebra<Scalar = f64>> CdtsState<A> {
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

impl<A: MotorAlgebra<Scalar = f64>> DualArm<A> {
    /// Two arms with the given convention.
    pub fn new(arm1: Chain<A>, arm2: Chain<A>, convention: LogConvention) -> Self {
        DualArm { arm1, arm2, convention }
    }

    /// Total number of joints.
    pub fn dof(&self) -> usize {
        self.arm1.dof() + self.arm2.dof()
    }

    /// A state buffer sized for these arms.
    pub fn state(&self) -> CdtsState<A> {
        let n = self.dof();
        CdtsState {
            configuration: vec![0.0; n],
            arm1: self.arm1.state(),
            arm2: self.arm2.state(),
            relative: A::identity(),
            relative_jacobian: AnalyticJacobian::zeros(n),
            half_relative: A::identity(),
            absolute: A::identity(),
            absolute_jacobian: AnalyticJacobian::zeros(n),
        }
    }

    /// Evaluates the CDTS at `q = [q1; q2]`.
    pub fn evaluate(&self, q: &[f64], state: &mut CdtsState<A>) -> Result<(), CdtsError> {
        let n1 = self.arm1.dof();
        if q.len() != self.dof() {
            return Err(KinematicsError::Dimension { expected: self.dof(), found: q.len() }.into());
        }
        self.arm1.evaluate(&q[..n1], &mut state.arm1)?;
        self.arm2.evaluate(&q[n1..], &mut state.arm2).map_err(|e| match e {
            KinematicsError::NonFinite { joint } => KinematicsError::NonFinite { joint: joint + n1 },
            other => other,
        })?;
        state.configuration.copy_from_slice(q);
        let (m1, m2) = (state.arm1.ee, state.arm2.ee);
        let m2_rev = m2.reverse();
        state.relative = m2_rev.compose(&m1);
        let column = |j: &AnalyticJacobian<f64>, k: usize| A::from_coefficients(&j.column(k).into_owned());
        for k in 0..n1 {
            let c = m2_rev.compose(&column(&state.arm1.jacobian, k));
            state.relative_jacobian.set_column(k, &c.coefficients());
        }
        for k in 0..self.arm2.dof() {
            let c = column(&state.arm2.jacobian, k).reverse().compose(&m1);
            state.relative_jacobian.set_column(n1 + k, &c.coefficients());
        }
        // exp(½ log Mr) and the chain ½ J_exp J_log in the canonical chart, where the trait's
        // formulas live (eq. 9-10), mapped to the algebra's coefficients once: the chart is a
        // signed permutation of the motor coefficients, chain_own[ι(i)][ι(j)] = chain[i][j] f_j / f_i.
        let relative = state.relative.to_canonical();
        cdts_algebra::canonical::check_loggable(&relative, "log").map_err(CdtsError::Algebra)?;
        let (log, log_jacobian) = cdts_algebra::canonical::log_with_jacobian_unchecked(&relative, self.convention);
        let (half, exp_jacobian) = cdts_algebra::canonical::exp_with_jacobian(&(log * 0.5), self.convention);
        let half = A::from_canonical(&half);
        state.half_relative = half;
        let (index, factor) = (A::CHART.index, A::CHART.factor);
        let mut chain = [[0.0_f64; 8]; 8];
        for i in 0..8 {
            for j in 0..8 {
                let mut acc = 0.0;
                for p in 0..6 {
                    acc += exp_jacobian[(i, p)] * log_jacobian[(p, j)];
                }
                chain[index[i]][index[j]] = 0.5 * acc * factor[j] / factor[i];
            }
        }
        // Ja = M2 J_half + [0, J2 Mr^½] with J_half = chain Jr: fold M2's left-multiplication
        // matrix into the chain once (8x8x8) instead of one motor product per column.
        state.absolute = m2.compose(&half);
        let mut folded = [[0.0_f64; 8]; 8];
        for c in 0..8 {
            let column = m2.compose(&A::from_coefficients(&Coefficients::from(core::array::from_fn(|r| chain[r][c]))));
            for (r, v) in column.coefficients().iter().enumerate() {
                folded[r][c] = *v;
            }
        }
        for k in 0..self.dof() {
            let jr: [f64; 8] = core::array::from_fn(|i| state.relative_jacobian[(i, k)]);
            let mut c: Coefficients<f64> = Coefficients::from(core::array::from_fn(|r| {
                folded[r].iter().zip(&jr).map(|(a, b)| a * b).sum::<f64>()
            }));
            if k >= n1 {
                c += column(&state.arm2.jacobian, k - n1).compose(&half).coefficients();
            }
            state.absolute_jacobian.set_column(k, &c);
        }
        Ok(())
    }
}
