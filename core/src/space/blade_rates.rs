//! eq. 6-10 differentiated along a motion in an 8-blade motor algebra's own products: the native
//! backend's `J̇r` and `J̇a` from both arms' `M`, `Ṁ`, `J`, `J̇`.
//!
//! - `Jr` columns are products of an arm's column with the other arm's motor (eq. 7), so their
//!   rates are two products each: `(M̃2 J1_k)˙ = Ṁ̃2 J1_k + M̃2 J̇1_k`, `(J̃2_k M1)˙ = J̇̃2_k M1 +
//!   J̃2_k Ṁ1`. Each product with a moving motor is its linear map, built once from the blade
//!   table ([`cdts_algebra::sparse::ProductMap`]) and applied column by column.
//! - `Ja` columns are the chain `C = M2 · ½ J_exp J_log` applied to `Jr`'s (eq. 9-10), plus
//!   `J2_k Mr^½` for arm 2's joints: `(C jr)˙ = Ċ jr + C J̇r`. `C` depends on the configuration
//!   only through `M2` and `Mr`, so `C` and `Ċ` are built once, by the blade-sparse chain over
//!   dual numbers at `M + ε Ṁ` (the algebra's own exp and log Jacobians and their rates;
//!   [`cdts_algebra::Differentiable::exp_log_chain_rate`]); the columns stay in `f64`.

use super::native::RelativeMotors;
use super::{CdtsError, CdtsRateState};
use crate::kinematics::{AnalyticJacobian, Rates};
use cdts_algebra::sparse::ProductMap;
use cdts_algebra::{Coefficients, LogConvention, MotorAlgebra, Native};

type Pair<A> = (A, A);
type Coeffs = [f64; 8];

fn split<A: Rates>(x: &A::Dual) -> Pair<A> {
    (A::value_of(x), A::rate_of(x))
}

fn coeffs<A: MotorAlgebra<Scalar = f64>>(m: &A) -> Coeffs {
    m.coefficients().into()
}

/// A moving element's coefficients and their rates, `-` both when `flip` (the relative motor on
/// the other sheet: the same sign on a motion and its rate).
fn signed<A: MotorAlgebra<Scalar = f64>>((m, rate): &Pair<A>, flip: bool) -> [Coeffs; 2] {
    let sign = if flip { -1.0 } else { 1.0 };
    [coeffs(m).map(|x| sign * x), coeffs(rate).map(|x| sign * x)]
}

fn element<A: MotorAlgebra<Scalar = f64>>(c: &Coeffs) -> A {
    A::from_coefficients(&Coefficients::from(*c))
}

/// Column `k` of a Jacobian and of its rate.
#[inline(always)]
fn columns((j, j_dot): &(AnalyticJacobian<f64>, AnalyticJacobian<f64>), k: usize) -> [Coeffs; 2] {
    let c = |m: &AnalyticJacobian<f64>| core::array::from_fn(|r| m.as_slice()[8 * k + r]);
    [c(j), c(j_dot)]
}

/// The reverse of a moving element (the reverse is linear).
fn reversed<A: MotorAlgebra<Scalar = f64>>([x, x_dot]: &[Coeffs; 2]) -> [Coeffs; 2] {
    let r = |c: &Coeffs| coeffs(&element::<A>(c).reverse());
    [r(x), r(x_dot)]
}

fn set_columns((j, j_dot): &mut (AnalyticJacobian<f64>, AnalyticJacobian<f64>), k: usize, [x, x_dot]: &[Coeffs; 2]) {
    j.as_mut_slice()[8 * k..8 * (k + 1)].copy_from_slice(x);
    j_dot.as_mut_slice()[8 * k..8 * (k + 1)].copy_from_slice(x_dot);
}

/// `Mr`, `Mr^½`, `Ma` with their rates, `Jr`, `J̇r`, `Ja`, `J̇a` into `state`, from its arms'
/// motors, rates and Jacobians. `None` when the algebra's dual instance has no blade-sparse chain
/// (then the CDTS runs over dual numbers).
pub fn blade_relative_absolute_rates<A: MotorAlgebra<Scalar = f64> + Rates>(
    convention: LogConvention,
    state: &mut CdtsRateState<A, Native>,
) -> Option<Result<(), CdtsError>> {
    let (ee1, ee2) = (state.motors.ee1, state.motors.ee2);
    let (d1, d2) = (A::dual_of(&ee1.0, &ee1.1), A::dual_of(&ee2.0, &ee2.1));
    let r = match RelativeMotors::<A::Dual>::of(&d1, &d2, convention) {
        Ok(r) => r,
        Err(e) => return Some(Err(e)),
    };
    let [chain, chain_rate] = A::exp_log_chain_rate(&d2, &r.exp_jacobian, &r.log_jacobian)?;
    let m = &mut state.motors;
    (m.relative, m.half, m.absolute) = (split::<A>(&r.relative), split::<A>(&r.half), split::<A>(&r.absolute));
    let [half, half_dot] = signed(&m.half, false);
    // The antipode's sign folded into M̃2 for arm 1's columns and into M1 for arm 2's.
    let [m2_reverse, m2_reverse_dot] = signed(&(ee2.0.reverse(), ee2.1.reverse()), r.flip);
    let [m1, m1_dot] = signed(&ee1, r.flip);
    let moving = |m: &Coeffs, m_dot: &Coeffs, left: bool| {
        let map = |x: &Coeffs| if left { ProductMap::left::<A>(x) } else { ProductMap::right::<A>(x) };
        (map(m), map(m_dot))
    };
    let by_m2_reverse = moving(&m2_reverse, &m2_reverse_dot, true);
    let (by_m1, by_half) = (moving(&m1, &m1_dot, false), moving(&half, &half_dot, false));
    let n1 = state.arm1.0.ncols();
    for k in 0..state.relative.0.ncols() {
        let (jr, tail) = if k < n1 {
            let [j1, j1_dot] = columns(&state.arm1, k);
            (by_m2_reverse.0.apply_moving::<A>(&by_m2_reverse.1, &j1, &j1_dot), None)
        } else {
            let [j2, j2_dot] = columns(&state.arm2, k - n1);
            let [j2_reverse, j2_reverse_dot] = reversed::<A>(&[j2, j2_dot]);
            let jr = by_m1.0.apply_moving::<A>(&by_m1.1, &j2_reverse, &j2_reverse_dot);
            (jr, Some(by_half.0.apply_moving::<A>(&by_half.1, &j2, &j2_dot)))
        };
        let mut ja = chain.apply_moving::<A>(&chain_rate, &jr[0], &jr[1]);
        if let Some(tail) = tail {
            for (a, t) in ja.iter_mut().zip(&tail) {
                *a = core::array::from_fn(|i| a[i] + t[i]);
            }
        }
        set_columns(&mut state.relative, k, &jr);
        set_columns(&mut state.absolute, k, &ja);
    }
    Some(Ok(()))
}
