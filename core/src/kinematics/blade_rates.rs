//! eq. 5 differentiated along a motion in an 8-blade motor algebra's own products: the native
//! backend's `J̇`, with no pass over dual numbers.
//!
//! Column i of the Jacobian is `J_i = W_i M`, `W_i = F_i Ġ_i F̃_i` joint i's world line (a
//! bivector, independent of `q_i`). Along a motion `Ṁ = V M` with `V = Σ_k q̇_k W_k`, and joint
//! i's frame moves with the joints before it, `Ḟ_i = V_{≤i} F_i`, so that (a line's reverse being
//! its negative) `Ẇ_i = V_{<i} W_i − W_i V_{<i}`. Then
//!
//! `J̇_i = Ẇ_i M + W_i V M = V_{<i} J_i + W_i U_i`,  `U_i = V_{≥i} M = Σ_{k≥i} q̇_k J_k`:
//!
//! sums of lines and of columns from the tip down (`V_{<i} = V − V_{≥i}`) and two
//! line-times-element products per joint, each over the terms the algebra's blade table gives a
//! line ([`cdts_algebra::sparse`]). The
//! native pass parks each `W_i` in `J̇`'s column as it makes `J_i`
//! ([`super::NativeArm`]'s `evaluate_rates`). Finite differences, the pass over dual numbers and
//! Pinocchio's and DQ Robotics' `J̇` check it (`tests/time_derivatives.rs`,
//! `tests/reference_jacobian_derivatives.rs`).

use super::AnalyticJacobian;
use cdts_algebra::sparse::{line_slots, product_on};
use cdts_algebra::{Coefficients, MotorAlgebra};

type Coeffs<A> = [<A as cdts_algebra::RigidMotion>::Scalar; 8];

#[inline(always)]
fn column<T: Copy>(columns: &[T], i: usize) -> [T; 8] {
    core::array::from_fn(|r| columns[8 * i + r])
}

#[inline(always)]
fn add_scaled<T: cdts_algebra::Scalar>(sum: &mut [T; 8], scale: T, x: &[T; 8]) {
    for (s, &x) in sum.iter_mut().zip(x) {
        *s += scale * x;
    }
}

/// The rates from the world lines: `jacobian_dot` holds `W_i` in column i on entry and `J̇_i`
/// on exit; `v = V = Σ_k q̇_k W_k`. One pass from the tip down: `U_i` and `V_{≥i}` are suffix
/// sums, `V_{<i} = V − V_{≥i}`. Returns `Ṁ = U_0`.
#[inline(always)]
pub(crate) fn rates_from_lines<A: MotorAlgebra>(
    jacobian: &AnalyticJacobian<A::Scalar>,
    dq: &[A::Scalar],
    v: &Coeffs<A>,
    jacobian_dot: &mut AnalyticJacobian<A::Scalar>,
) -> A {
    let line = const { line_slots(&A::PRODUCTS) };
    let (j, out) = (jacobian.as_slice(), jacobian_dot.as_mut_slice());
    let (mut u, mut v_tail): (Coeffs<A>, Coeffs<A>) = ([nalgebra::zero(); 8], [nalgebra::zero(); 8]);
    for (i, &rate) in dq.iter().enumerate().rev() {
        let (ji, world_line) = (column(j, i), column(out, i));
        add_scaled(&mut u, rate, &ji);
        add_scaled(&mut v_tail, rate, &world_line);
        let v_head: Coeffs<A> = core::array::from_fn(|r| v[r] - v_tail[r]);
        let moved = product_on::<A>(&v_head, &ji, line, !0, !0);
        let turned = product_on::<A>(&world_line, &u, line, !0, !0);
        for r in 0..8 {
            out[8 * i + r] = moved[r] + turned[r];
        }
    }
    A::from_coefficients(&Coefficients::from(u))
}
