//! eq. 6-10 in the representation's own terms: its product, reverse, exp and log and their
//! Jacobians. The native backend runs [`OwnKinematics::relative_absolute`]: the composed step
//! below for any representation, the same step with the blade-sparse absolute chain for an
//! 8-blade motor algebra.

use super::{CdtsBackend, CdtsError, CdtsRateState, CdtsState, DualArm};
use crate::kinematics::{column_rate, set_column_rate, OwnKinematics, Rates};
use cdts_algebra::sparse::{ExpLogChain, ProductMap};
use cdts_algebra::{lit, Coefficients, LogConvention, MotorAlgebra, Native};
use cdts_algebra::{CoefficientVector, ExpJacobianOf, LogJacobianOf};

impl CdtsBackend for Native {
    #[inline]
    fn relative_absolute<A: OwnKinematics>(
        arms: &DualArm<A, Self>,
        state: &mut CdtsState<A, Self>,
    ) -> Result<(), CdtsError> {
        A::relative_absolute(arms, state)
    }

    #[inline]
    fn relative_absolute_rates<A: Rates>(
        convention: LogConvention,
        state: &mut CdtsRateState<A, Self>,
    ) -> Option<Result<(), CdtsError>> {
        A::relative_absolute_rates(convention, state)
    }
}

/// The motors of eq. 6 and 8 — `Mr = ±M̃2 M1` in the identity's hemisphere (the other sheet of
/// the double cover when the relative rotation exceeds π), `Mr^½`, `Ma` — and what their
/// Jacobians need: whether `Mr` is the antipode of `M̃2 M1`, and the Jacobians of the log at `Mr`
/// and of the exp at `½ log Mr`.
pub(crate) struct RelativeMotors<A: OwnKinematics> {
    pub relative: A,
    pub half: A,
    pub absolute: A,
    pub flip: bool,
    pub log_jacobian: LogJacobianOf<A>,
    pub exp_jacobian: ExpJacobianOf<A>,
}

impl<A: OwnKinematics> RelativeMotors<A> {
    /// eq. 6 and 8 for the end-effector motors `m1` and `m2`.
    pub(crate) fn of(m1: &A, m2: &A, convention: LogConvention) -> Result<Self, CdtsError> {
        let raw = m2.reverse().compose(m1);
        let flip = raw.hemisphere() < nalgebra::zero::<A::Scalar>();
        let relative = if flip { raw.antipode() } else { raw };
        relative.check_loggable("log").map_err(CdtsError::relative)?;
        let (log, log_jacobian) = relative.log_with_jacobian_unchecked(convention);
        let (half, exp_jacobian) = A::exp_with_jacobian(&(log * lit::<A::Scalar>(0.5)), convention);
        Ok(RelativeMotors { relative, half, absolute: m2.compose(&half), flip, log_jacobian, exp_jacobian })
    }
}

/// [`RelativeMotors::of`] the state's arms, its motors stored.
fn relative_motors<A: OwnKinematics>(
    arms: &DualArm<A, Native>,
    state: &mut CdtsState<A, Native>,
) -> Result<(bool, LogJacobianOf<A>, ExpJacobianOf<A>), CdtsError> {
    let r = RelativeMotors::of(&state.arm1.ee, &state.arm2.ee, arms.convention)?;
    (state.relative, state.half_relative, state.absolute) = (r.relative, r.half, r.absolute);
    Ok((r.flip, r.log_jacobian, r.exp_jacobian))
}

/// eq. 6-10 composed from the representation's own operations and their rates, for any
/// representation: `Mr = ±M̃2 M1` in the identity's hemisphere, `Jr` the rate of that product
/// (eq. 7), `Ma = M2 exp(½ log Mr)` and `Ja` its rate through the exp and log Jacobians
/// (eq. 9-10).
pub fn composed_relative_absolute<A: OwnKinematics>(
    arms: &DualArm<A, Native>,
    state: &mut CdtsState<A, Native>,
) -> Result<(), CdtsError> {
    let n1 = arms.arm1.dof();
    let (m1, m2) = (state.arm1.ee, state.arm2.ee);
    let (flip, log_jacobian, exp_jacobian) = relative_motors(arms, state)?;
    let (m2_rev, half) = (m2.reverse(), state.half_relative);
    let raw = m2_rev.compose(&m1);
    let one_half = lit::<A::Scalar>(0.5);
    for k in 0..arms.dof() {
        // eq. 7: the rate of M̃2 M1 with arm 1 or arm 2 moving.
        let raw_rate = if k < n1 {
            m2_rev.compose_moving_right(&m1, &column_rate::<A>(&state.arm1.jacobian, k))
        } else {
            let j2 = column_rate::<A>(&state.arm2.jacobian, k - n1);
            m2_rev.compose_moving_left(&m2.reverse_rate(&j2), &m1)
        };
        let jr = if flip { raw.antipode_rate(&raw_rate) } else { raw_rate };
        // eq. 9-10: (Mr^½)˙ = J_exp · ½ J_log · J̇r, then Ṁa = (M2 Mr^½)˙.
        let half_log_rate =
            <A::Coefficients as CoefficientVector<A::Scalar>>::log_apply(&log_jacobian, &jr.coefficients()) * one_half;
        let mut half_rate = <A::Coefficients as CoefficientVector<A::Scalar>>::zeros();
        for p in 0..6 {
            half_rate +=
                <A::Coefficients as CoefficientVector<A::Scalar>>::exp_column(&exp_jacobian, p) * half_log_rate[p];
        }
        let mut ja = m2.compose_moving_right(&half, &A::from_coefficients(&half_rate)).coefficients();
        if k >= n1 {
            ja += m2.compose_moving_left(&column_rate::<A>(&state.arm2.jacobian, k - n1), &half).coefficients();
        }
        set_column_rate(&mut state.relative_jacobian, k, &jr);
        set_column_rate(&mut state.absolute_jacobian, k, &A::from_coefficients(&ja));
    }
    Ok(())
}

/// eq. 6-10 for an 8-blade motor algebra: the composed step with each product by a fixed motor
/// (`M̃2`, `M1`, `Mr^½`) as its linear map from the blade table ([`ProductMap`]), and the
/// absolute chain `M2 · ½ J_exp J_log` reduced to the blades ([`ExpLogChain`]).
pub fn blade_relative_absolute<A: MotorAlgebra>(
    arms: &DualArm<A, Native>,
    state: &mut CdtsState<A, Native>,
) -> Result<(), CdtsError> {
    let n1 = arms.arm1.dof();
    let (m1, m2) = (state.arm1.ee, state.arm2.ee);
    let (flip, log_jacobian, exp_jacobian) = relative_motors(arms, state)?;
    let half = state.half_relative;
    // The antipode is -M: the sign folded into M̃2 for arm 1's columns and into M1 for arm 2's.
    let signed = |m: &A| -> [A::Scalar; 8] { (if flip { m.antipode() } else { *m }).coefficients().into() };
    // Each product with a fixed motor as its linear map, as the rates' step applies it
    // (`blade_rates.rs`: the same `Jr`, bit for bit).
    let by_m2_rev = ProductMap::left::<A>(&signed(&m2.reverse()));
    let (by_m1, by_half) = (ProductMap::right::<A>(&signed(&m1)), ProductMap::right::<A>(&half.coefficients().into()));
    // δMa = M2 · ½ J_exp J_log · δMr for arm 1's motion and arm 2's through Mr.
    let chain = ExpLogChain::new::<A>(&m2.coefficients().into(), &exp_jacobian, &log_jacobian);
    for k in 0..arms.dof() {
        let coefficients = |m: A| -> [A::Scalar; 8] { m.coefficients().into() };
        let (jr, tail) = if k < n1 {
            let j1 = column_rate::<A>(&state.arm1.jacobian, k);
            (by_m2_rev.apply::<A>(&coefficients(j1)), None)
        } else {
            let j2 = column_rate::<A>(&state.arm2.jacobian, k - n1);
            (by_m1.apply::<A>(&coefficients(j2.reverse())), Some(by_half.apply::<A>(&coefficients(j2))))
        };
        let mut ja = Coefficients::from(chain.apply::<A>(&jr));
        if let Some(tail) = tail {
            ja += Coefficients::from(tail);
        }
        let jr = Coefficients::from(jr);
        set_column_rate(&mut state.relative_jacobian, k, &A::from_coefficients(&jr));
        set_column_rate(&mut state.absolute_jacobian, k, &A::from_coefficients(&ja));
    }
    Ok(())
}
