//! eq. 6-10 in the canonical chart: every algebra's [`MotorAlgebra::CHART`] is a signed
//! permutation onto it, so a motor product is three quaternion products there whatever the
//! algebra's own product costs, and the exp/log Jacobians' zero blocks are where the chain of
//! eq. 10 can skip them.

use super::{CdtsBackend, CdtsError, CdtsState, DualArm};
use crate::kinematics::frame::{dq_mul, dq_reverse, qmul, Canonical as Dq};
use crate::kinematics::{column_rate, set_column_rate, AnalyticJacobian, OwnKinematics};
use cdts_algebra::{lit, Canonical, RigidMotion, Scalar};
use nalgebra::SMatrix;

/// Column k of an analytic Jacobian in the canonical chart: the chart's differential at the
/// motor `at` applied to the column's rate.
#[inline(always)]
fn canonical_column<A: RigidMotion>(at: &A, j: &AnalyticJacobian<A::Scalar>, k: usize) -> Dq<A::Scalar> {
    at.canonical_rate(&column_rate::<A>(j, k)).into()
}

/// Writes a canonical rate at the motor `at` into column k of an analytic Jacobian in the
/// representation's own coefficients.
#[inline(always)]
fn set_canonical_column<A: RigidMotion>(at: &A, j: &mut AnalyticJacobian<A::Scalar>, k: usize, c: &Dq<A::Scalar>) {
    set_column_rate(j, k, &at.own_rate(&(*c).into()));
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
    fn new(m2: &Dq<T>, exp_jacobian: &SMatrix<T, 8, 6>, log_jacobian: &SMatrix<T, 6, 8>) -> Self {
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
    fn apply(&self, x: &Dq<T>) -> Dq<T> {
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

impl CdtsBackend for Canonical {
    fn relative_absolute<A: OwnKinematics>(
        arms: &DualArm<A, Self>,
        state: &mut CdtsState<A, Self>,
    ) -> Result<(), CdtsError> {
        let n1 = arms.arm1.dof();
        // Everything below runs in the canonical chart, where the algebra's products are three
        // quaternion products and the exp/log Jacobians have their zero blocks in known places;
        // for a signed-permutation chart the results are the algebra's own numbers.
        let (m1, m2): (Dq<A::Scalar>, Dq<A::Scalar>) =
            (state.arm1.ee.to_canonical().into(), state.arm2.ee.to_canonical().into());
        // The double cover: M̃2 M1 and -M̃2 M1 are one relative pose but their halves are two
        // poses half a turn apart. Mr = ±M̃2 M1 is taken in the identity's hemisphere (relative rotation
        // angle in [0, π]), so Ma is the midpoint along the shorter arc, whatever signs M1 and
        // M2 carry. The sign s is folded into
        // M̃2 for arm 1's Jr columns (s M̃2 J1) and into M1 for arm 2's (J̃2 s M1).
        let m2_rev = dq_reverse(&m2);
        let relative = dq_mul(&m2_rev, &m1);
        let sign = cdts_algebra::canonical::hemisphere(&relative.into());
        let relative: Dq<A::Scalar> = core::array::from_fn(|i| relative[i] * sign);
        let m2_rev: Dq<A::Scalar> = core::array::from_fn(|i| m2_rev[i] * sign);
        let m1: Dq<A::Scalar> = core::array::from_fn(|i| m1[i] * sign);
        state.relative = A::from_canonical(&relative.into());
        cdts_algebra::canonical::check_loggable(&relative.into(), "log").map_err(CdtsError::relative)?;
        let (log, log_jacobian) =
            cdts_algebra::canonical::log_with_jacobian_unchecked(&relative.into(), arms.convention);
        let (half, exp_jacobian) =
            cdts_algebra::canonical::exp_with_jacobian(&(log * lit::<A::Scalar>(0.5)), arms.convention);
        let half: Dq<A::Scalar> = half.into();
        state.half_relative = A::from_canonical(&half.into());
        state.absolute = A::from_canonical(&dq_mul(&m2, &half).into());
        let absolute = AbsoluteChain::new(&m2, &exp_jacobian, &log_jacobian);
        for k in 0..arms.dof() {
            // Jr (eq. 7): M̃2 J1 for arm 1, J̃2 M1 for arm 2; Ja = M2 J_half + [0, J2 Mr^½].
            let (jr, ja) = if k < n1 {
                let jr = dq_mul(&m2_rev, &canonical_column::<A>(&state.arm1.ee, &state.arm1.jacobian, k));
                (jr, absolute.apply(&jr))
            } else {
                let j2 = canonical_column::<A>(&state.arm2.ee, &state.arm2.jacobian, k - n1);
                let jr = dq_mul(&dq_reverse(&j2), &m1);
                let (ja, tail) = (absolute.apply(&jr), dq_mul(&j2, &half));
                (jr, core::array::from_fn(|i| ja[i] + tail[i]))
            };
            set_canonical_column::<A>(&state.relative, &mut state.relative_jacobian, k, &jr);
            set_canonical_column::<A>(&state.absolute, &mut state.absolute_jacobian, k, &ja);
        }
        Ok(())
    }
}
