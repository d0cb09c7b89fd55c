//! The cooperative dual-task space of two arms, written once for every motor algebra.
//!
//! - relative motor `Mr = M̃2 M1`, `Jr = [M̃2 J1, J̃2 M1]` (paper eq. 6-7);
//! - absolute motor `Ma = M2 exp(½ log Mr)` (eq. 8) with the exact Jacobian
//!   `Ja = M2 J_half + [0, J2 exp(½ log Mr)]`, `J_half = J_exp(½ log Mr) · ½ · J_log(Mr) · Jr`
//!   (eq. 9-10; the paper's eq. 10 omits the factor ½).
//!
//! [`DualArm::evaluate`] runs one kinematics pass per arm and derives everything from it,
//! allocating nothing on a reused [`CdtsState`]. The products run in the canonical chart (every
//! algebra's [`MotorAlgebra::CHART`] is a signed permutation onto it): a motor product is three
//! quaternion products there whatever the algebra's own product costs, and the exp/log
//! Jacobians' zero blocks are where the chain of eq. 10 can skip them.

use crate::kinematics::frame::{dq_mul, dq_reverse, qmul, Canonical};
use crate::kinematics::{twist_jacobian_into, AnalyticJacobian, Chain, ChainState, KinematicsError, TwistFrame};
use cdts_algebra::MotorChart;
use cdts_algebra::{lit, AlgebraError, Backend, LogConvention, MotorAlgebra, Scalar};
use nalgebra::{Matrix6xX, SMatrix};
use std::fmt;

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

/// Column k of an analytic Jacobian in the canonical chart.
#[inline(always)]
fn canonical_column<A: MotorAlgebra>(j: &AnalyticJacobian<A::Scalar>, k: usize) -> Canonical<A::Scalar> {
    let own = &j.as_slice()[8 * k..8 * k + 8];
    let mut out = [nalgebra::zero::<A::Scalar>(); 8];
    for (i, o) in out.iter_mut().enumerate() {
        *o = cdts_algebra::chart::scale(A::CHART.factor[i], own[A::CHART.index[i]]);
    }
    out
}

/// Writes a canonical column into column k of an analytic Jacobian in the algebra's chart.
#[inline(always)]
fn set_canonical_column<A: MotorAlgebra>(j: &mut AnalyticJacobian<A::Scalar>, k: usize, c: &Canonical<A::Scalar>) {
    let own = &mut j.as_mut_slice()[8 * k..8 * k + 8];
    for i in 0..8 {
        own[A::CHART.index[i]] = cdts_algebra::chart::scale(1.0 / A::CHART.factor[i], c[i]);
    }
}

/// The linear map `δMr ↦ M2 · ½ J_exp(½ log Mr) J_log(Mr) · δMr` of eq. 9-10 (the absolute
/// motor's rate from the relative motor's, arm 2 held still), in the canonical chart.
///
/// `J_log`'s rotation rows do not depend on the dual part and `J_exp`'s rotation rows do not
/// depend on the translation generator, so the chain `½ J_exp J_log` is block lower triangular
/// `[C_rr 0; C_dr C_dd]` (192 multiplications instead of 384), and so is its product with
/// `M2`'s left-multiplication matrix `[L(r) 0; L(d) L(r)]`; each column then costs 48
/// multiplications instead of 64.
struct AbsoluteChain<T> {
    /// `L(r) C_rr`, `L(d) C_rr + L(r) C_dr`, `L(r) C_dd`, as 4 columns of 4.
    rr: [[T; 4]; 4],
    dr: [[T; 4]; 4],
    dd: [[T; 4]; 4],
}

impl<T: Scalar> AbsoluteChain<T> {
    #[inline(always)]
    fn new(m2: &Canonical<T>, exp_jacobian: &SMatrix<T, 8, 6>, log_jacobian: &SMatrix<T, 6, 8>) -> Self {
        let (e, l) = (exp_jacobian, log_jacobian);
        let (m2r, m2d) = ([m2[0], m2[1], m2[2], m2[3]], [m2[4], m2[5], m2[6], m2[7]]);
        let (zero, half) = (T::zero(), lit::<T>(0.5));
        // Σ_p e_ip l_pj from its first term.
        let half_sum = |i: usize, j: usize, mut p: core::ops::Range<usize>| {
            let first = p.next().map_or(zero, |p| e[(i, p)] * l[(p, j)]);
            half * p.fold(first, |acc, p| acc + e[(i, p)] * l[(p, j)])
        };
        let (mut rr, mut dr, mut dd) = ([[zero; 4]; 4], [[zero; 4]; 4], [[zero; 4]; 4]);
        for j in 0..4 {
            let (mut c_rr, mut c_dr, mut c_dd) = ([zero; 4], [zero; 4], [zero; 4]);
            for i in 0..4 {
                c_rr[i] = half_sum(i, j, 0..3);
                c_dr[i] = half_sum(4 + i, j, 0..6);
                c_dd[i] = half_sum(4 + i, 4 + j, 3..6);
            }
            let (a, b) = (qmul(&m2d, &c_rr), qmul(&m2r, &c_dr));
            rr[j] = qmul(&m2r, &c_rr);
            for i in 0..4 {
                dr[j][i] = a[i] + b[i];
            }
            dd[j] = qmul(&m2r, &c_dd);
        }
        AbsoluteChain { rr, dr, dd }
    }

    #[inline(always)]
    fn apply(&self, x: &Canonical<T>) -> Canonical<T> {
        let mut out = [T::zero(); 8];
        for j in 0..4 {
            for i in 0..4 {
                out[i] += self.rr[j][i] * x[j];
                out[4 + i] += self.dr[j][i] * x[j] + self.dd[j][i] * x[4 + j];
            }
        }
        out
    }
}

/// Two arms and the exp/log convention of the absolute motor.
#[derive(Clone, Debug)]
pub struct DualArm<A: MotorAlgebra> {
    /// Arm 1 (its joints come first in the configuration).
    pub arm1: Chain<A>,
    /// Arm 2.
    pub arm2: Chain<A>,
    /// Convention of `exp(½ log Mr)`.
    pub convention: LogConvention,
}

/// Everything the CDTS computes for one configuration.
#[derive(Clone, Debug)]
pub struct CdtsState<A: MotorAlgebra> {
    /// The configuration `[q1; q2]` this state was evaluated at.
    pub configuration: Vec<A::Scalar>,
    /// Arm 1's kinematics (M1, J1).
    pub arm1: ChainState<A>,
    /// Arm 2's kinematics (M2, J2).
    pub arm2: ChainState<A>,
    /// `Mr = M̃2 M1`.
    pub relative: A,
    /// `Jr` (8 x (n1 + n2)).
    pub relative_jacobian: AnalyticJacobian<A::Scalar>,
    /// `Mr^½ = exp(½ log Mr)`.
    pub half_relative: A,
    /// `Ma = M2 Mr^½`.
    pub absolute: A,
    /// `Ja` (8 x (n1 + n2)).
    pub absolute_jacobian: AnalyticJacobian<A::Scalar>,
    /// The backend that computed this state (tasks take their logarithms from the same one).
    pub backend: Backend,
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

impl<A: MotorAlgebra> DualArm<A> {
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
            configuration: vec![nalgebra::zero::<A::Scalar>(); n],
            arm1: self.arm1.state(),
            arm2: self.arm2.state(),
            relative: A::identity(),
            relative_jacobian: AnalyticJacobian::zeros(n),
            half_relative: A::identity(),
            absolute: A::identity(),
            absolute_jacobian: AnalyticJacobian::zeros(n),
            backend: self.backend(),
        }
    }

    /// The backend of the kinematics and of the CDTS products (arm 1's; [`DualArm::with_backend`]
    /// sets both arms').
    pub fn backend(&self) -> Backend {
        self.arm1.backend()
    }

    /// The same arms, evaluated by `backend`.
    pub fn with_backend(self, backend: Backend) -> Self {
        DualArm { arm1: self.arm1.with_backend(backend), arm2: self.arm2.with_backend(backend), ..self }
    }

    /// Evaluates the CDTS at `q = [q1; q2]`.
    pub fn evaluate(&self, q: &[A::Scalar], state: &mut CdtsState<A>) -> Result<(), CdtsError> {
        let n1 = self.arm1.dof();
        if q.len() != self.dof() {
            return Err(KinematicsError::Dimension { expected: self.dof(), found: q.len() }.into());
        }
        self.arm1.evaluate(&q[..n1], &mut state.arm1)?;
        self.arm2.evaluate(&q[n1..], &mut state.arm2).map_err(|e| e.offset(n1))?;
        state.configuration.copy_from_slice(q);
        state.backend = self.backend();
        if state.backend == Backend::Native {
            return self.evaluate_native(state);
        }
        // Everything below runs in the canonical chart, where the algebra's products are three
        // quaternion products and the exp/log Jacobians have their zero blocks in known places;
        // the chart is a signed permutation, so the results are the algebra's own numbers.
        let (m1, m2): (Canonical<A::Scalar>, Canonical<A::Scalar>) =
            (state.arm1.ee.to_canonical().into(), state.arm2.ee.to_canonical().into());
        // The double cover: M̃2 M1 and -M̃2 M1 are one relative pose but their halves are two
        // poses half a turn apart. Mr = ±M̃2 M1 is taken in the identity's hemisphere (relative rotation
        // angle in [0, π]), so Ma is the midpoint along the shorter arc, whatever signs M1 and
        // M2 carry. The sign s is folded into
        // M̃2 for arm 1's Jr columns (s M̃2 J1) and into M1 for arm 2's (J̃2 s M1).
        let m2_rev = dq_reverse(&m2);
        let relative = dq_mul(&m2_rev, &m1);
        let sign = cdts_algebra::canonical::hemisphere(&relative.into());
        let relative: Canonical<A::Scalar> = core::array::from_fn(|i| relative[i] * sign);
        let m2_rev: Canonical<A::Scalar> = core::array::from_fn(|i| m2_rev[i] * sign);
        let m1: Canonical<A::Scalar> = core::array::from_fn(|i| m1[i] * sign);
        state.relative = A::from_canonical(&relative.into());
        cdts_algebra::canonical::check_loggable(&relative.into(), "log").map_err(CdtsError::relative)?;
        let (log, log_jacobian) =
            cdts_algebra::canonical::log_with_jacobian_unchecked(&relative.into(), self.convention);
        let (half, exp_jacobian) =
            cdts_algebra::canonical::exp_with_jacobian(&(log * lit::<A::Scalar>(0.5)), self.convention);
        let half: Canonical<A::Scalar> = half.into();
        state.half_relative = A::from_canonical(&half.into());
        state.absolute = A::from_canonical(&dq_mul(&m2, &half).into());
        let absolute = AbsoluteChain::new(&m2, &exp_jacobian, &log_jacobian);
        for k in 0..self.dof() {
            // Jr (eq. 7): M̃2 J1 for arm 1, J̃2 M1 for arm 2; Ja = M2 J_half + [0, J2 Mr^½].
            let (jr, ja) = if k < n1 {
                let jr = dq_mul(&m2_rev, &canonical_column::<A>(&state.arm1.jacobian, k));
                (jr, absolute.apply(&jr))
            } else {
                let j2 = canonical_column::<A>(&state.arm2.jacobian, k - n1);
                let jr = dq_mul(&dq_reverse(&j2), &m1);
                let (ja, tail) = (absolute.apply(&jr), dq_mul(&j2, &half));
                (jr, core::array::from_fn(|i| ja[i] + tail[i]))
            };
            set_canonical_column::<A>(&mut state.relative_jacobian, k, &jr);
            set_canonical_column::<A>(&mut state.absolute_jacobian, k, &ja);
        }
        Ok(())
    }

    /// eq. 6-10 in the algebra's own terms: its product, reverse, exp and log and their
    /// Jacobians, on the kinematics already in `state`.
    fn evaluate_native(&self, state: &mut CdtsState<A>) -> Result<(), CdtsError> {
        let n1 = self.arm1.dof();
        let (m1, m2) = (state.arm1.ee, state.arm2.ee);
        // The hemisphere rule of the canonical path, on the algebra's own product.
        let m2_rev = m2.reverse();
        let relative = m2_rev.compose(&m1);
        let sign = relative.hemisphere();
        let scaled = |m: &A| A::from_coefficients(&(m.coefficients() * sign));
        let (relative, m2_rev, m1) = (scaled(&relative), scaled(&m2_rev), scaled(&m1));
        state.relative = relative;
        cdts_algebra::canonical::check_loggable(&relative.to_canonical(), "log").map_err(CdtsError::relative)?;
        let (log, log_jacobian) = relative.log_with_jacobian_unchecked(self.convention);
        let one_half = lit::<A::Scalar>(0.5);
        let (half, exp_jacobian) = A::exp_with_jacobian(&(log * one_half), self.convention);
        state.half_relative = half;
        state.absolute = m2.compose(&half);
        // δMa = M2 · ½ J_exp J_log · δMr for arm 1's motion and arm 2's through Mr.
        let chain = m2.left_matrix() * (exp_jacobian * log_jacobian * one_half);
        for k in 0..self.dof() {
            let (jr, tail) = if k < n1 {
                let j1 = A::from_coefficients(&state.arm1.jacobian.fixed_view::<8, 1>(0, k).into_owned());
                (m2_rev.compose(&j1), None)
            } else {
                let j2 = A::from_coefficients(&state.arm2.jacobian.fixed_view::<8, 1>(0, k - n1).into_owned());
                (j2.reverse().compose(&m1), Some(j2.compose(&half)))
            };
            let jr = jr.coefficients();
            let mut ja = chain * jr;
            if let Some(tail) = tail {
                ja += tail.coefficients();
            }
            state.relative_jacobian.fixed_view_mut::<8, 1>(0, k).copy_from(&jr);
            state.absolute_jacobian.fixed_view_mut::<8, 1>(0, k).copy_from(&ja);
        }
        Ok(())
    }
}
