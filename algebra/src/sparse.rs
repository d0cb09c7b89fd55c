//! Products with elements of few blades, written once from an algebra's own blade table.
//!
//! Every motor algebra of the project multiplies its basis blades into signed basis blades
//! ([`MotorAlgebra::PRODUCTS`]: generated from the metric for CGA and PGA, from Hamilton's rules
//! for the dual quaternions). A constant element with few non-zero coefficients, found once when
//! a model is built (a URDF placement about one axis, a translation along one, a joint's motion
//! `c + s e_k`), then multiplies a dense one in only the terms its blades reach: the loops below
//! run over constant tables and are unrolled and folded by the compiler, so that each call is the
//! straight-line code of its blade set, as gafro's compile-time blade types are. Which terms run
//! is decided by the algebra's table, so each algebra's kernels are its own.

use crate::motor::MotorAlgebra;
use crate::scalar::Scalar;

/// `PRODUCTS[i][j] = (k, sign)`: blade i times blade j is `sign` times blade k (`sign` 0: zero).
pub type BladeProducts = [[(u8, i8); 8]; 8];

/// A mask of coefficient slots (bit k: slot k).
pub type SlotMask = u8;

/// The slots whose blade commutes with every blade (the scalar and the pseudoscalar, or `ε`).
pub const fn central_slots(table: &BladeProducts) -> SlotMask {
    let mut mask = 0;
    let mut k = 0;
    while k < 8 {
        let mut central = true;
        let mut j = 0;
        while j < 8 {
            let (a, b) = (table[k][j], table[j][k]);
            if a.0 != b.0 || a.1 != b.1 {
                central = false;
            }
            j += 1;
        }
        if central {
            mask |= 1 << k;
        }
        k += 1;
    }
    mask
}

/// The slots of the line (bivector) part: every slot but the central ones. A joint's axis, a
/// twist and a Jacobian column's `W = F Ġ F̃` live there.
pub const fn line_slots(table: &BladeProducts) -> SlotMask {
    !central_slots(table)
}

/// The slots whose blade squares to zero (the translation part and the pseudoscalar, or the
/// `ε` part): a product of two such blades vanishes.
pub const fn null_slots(table: &BladeProducts) -> SlotMask {
    let mut mask = 0;
    let mut k = 0;
    while k < 8 {
        if table[k][k].1 == 0 {
            mask |= 1 << k;
        }
        k += 1;
    }
    mask
}

/// Calls `$body` with the const `$k` bound to each slot `0..8` in turn (a literal unrolling, so
/// that table lookups on `$k` are constants).
macro_rules! each_slot {
    ($k:ident => $body:block) => {{
        {
            const $k: usize = 0;
            $body
        }
        {
            const $k: usize = 1;
            $body
        }
        {
            const $k: usize = 2;
            $body
        }
        {
            const $k: usize = 3;
            $body
        }
        {
            const $k: usize = 4;
            $body
        }
        {
            const $k: usize = 5;
            $body
        }
        {
            const $k: usize = 6;
            $body
        }
        {
            const $k: usize = 7;
            $body
        }
    }};
}

pub(crate) use each_slot;

/// Dispatches a runtime slot to a const generic one: `with_slot!(slot, K => expr)`.
macro_rules! with_slot {
    ($slot:expr, $k:ident => $e:expr) => {
        match $slot {
            0 => { const $k: usize = 0; $e }
            1 => { const $k: usize = 1; $e }
            2 => { const $k: usize = 2; $e }
            3 => { const $k: usize = 3; $e }
            4 => { const $k: usize = 4; $e }
            5 => { const $k: usize = 5; $e }
            6 => { const $k: usize = 6; $e }
            _ => { const $k: usize = 7; $e }
        }
    };
}

pub(crate) use with_slot;

/// `out[k] += sign · x` for a table sign (±1).
#[inline(always)]
pub(crate) fn accumulate<T: Scalar>(out: &mut T, sign: i8, x: T) {
    if sign > 0 {
        *out += x;
    } else {
        *out -= x;
    }
}

/// `out += β (x e_K)` over the slots of `x` in `mask`: the signed permutation `x e_K` of the
/// algebra's table, scaled.
#[inline(always)]
fn add_times_blade<A: MotorAlgebra, const K: usize>(
    out: &mut [A::Scalar; 8],
    x: &[A::Scalar; 8],
    beta: A::Scalar,
    mask: SlotMask,
) {
    each_slot!(I => {
        let (k, sign) = A::PRODUCTS[I][K];
        if sign != 0 && mask & (1 << I) != 0 {
            accumulate(&mut out[k as usize], sign, beta * x[I]);
        }
    });
}

/// `x (α + β e_K)` on coefficients, `x` in the slots `mask` (zero elsewhere).
#[inline(always)]
fn binomial_const<A: MotorAlgebra, const K: usize>(
    x: &[A::Scalar; 8],
    alpha: A::Scalar,
    beta: A::Scalar,
    mask: SlotMask,
) -> [A::Scalar; 8] {
    let zero = nalgebra::zero::<A::Scalar>();
    let mut out: [A::Scalar; 8] = core::array::from_fn(|k| if mask & (1 << k) != 0 { alpha * x[k] } else { zero });
    add_times_blade::<A, K>(&mut out, x, beta, mask);
    out
}

/// `x (α + β e_slot)` for `x` in the slots `mask` (zero elsewhere; `!0` for any element): a
/// rotation about one axis (`α = cos ½θ`), in the algebra's own table.
#[inline(always)]
pub fn binomial<A: MotorAlgebra>(
    x: &[A::Scalar; 8],
    slot: u8,
    alpha: A::Scalar,
    beta: A::Scalar,
    mask: SlotMask,
) -> [A::Scalar; 8] {
    with_slot!(slot, K => binomial_const::<A, K>(x, alpha, beta, mask))
}

/// The product `a b` in the algebra's own table, with only the terms whose left factor is in
/// `left`, right factor in `right` and result in `out` (constants at every call, so the unrolled
/// loops keep exactly those terms); the other result slots are zero.
// `started` is read by the next term of the same slot, if any (the last writes are dead).
#[allow(unused_assignments)]
#[inline(always)]
pub fn product_on<A: MotorAlgebra>(
    a: &[A::Scalar; 8],
    b: &[A::Scalar; 8],
    left: SlotMask,
    right: SlotMask,
    out: SlotMask,
) -> [A::Scalar; 8] {
    let mut result = [nalgebra::zero::<A::Scalar>(); 8];
    let mut started = [false; 8];
    each_slot!(I => {
        each_slot!(J => {
            let (k, sign) = A::PRODUCTS[I][J];
            let k = k as usize;
            if sign != 0 && left & (1 << I) != 0 && right & (1 << J) != 0 && out & (1 << k) != 0 {
                let term = a[I] * b[J];
                // The first term is stored, not added to zero, so that no `0 + x` is left.
                if started[k] {
                    accumulate(&mut result[k], sign, term);
                } else {
                    result[k] = if sign > 0 { term } else { -term };
                    started[k] = true;
                }
            }
        });
    });
    result
}

/// The generator coordinates of rotations (bit p: coordinate p), by the algebra's generator
/// basis ([`RigidMotion::GENERATOR_CHART`](crate::RigidMotion::GENERATOR_CHART) says which three coordinates rotate).
pub const fn rotation_generators(chart: &crate::Chart<6>) -> u8 {
    (1 << chart.index[0]) | (1 << chart.index[1]) | (1 << chart.index[2])
}

/// The linear map `δMr ↦ M2 · ½ J_exp J_log · δMr` of eq. 9-10 in the algebra's own
/// coordinates, with the zeros every motor algebra's exp and log Jacobians have: a log's
/// rotation coordinates do not depend on the null (translation) slots, and an exp's rotor slots
/// not on the translation coordinates. So `½ J_exp J_log` maps null slots to null slots only,
/// and each product with `M2` (the algebra's own, from its blade table) and each column applied
/// skips those terms: 192 + 256 multiplications to build, 48 per column, in every algebra.
#[derive(Clone, Copy, Debug)]
pub struct ExpLogChain<T> {
    /// Column j: `M2 · ½ J_exp J_log e_j`.
    columns: [[T; 8]; 8],
}

impl<T: Scalar> ExpLogChain<T> {
    /// The chain for the absolute motor `M2 exp(½ log Mr)`, from `M2` and the Jacobians of the
    /// log at `Mr` and of the exp at `½ log Mr`.
    #[inline(always)]
    pub fn new<A: MotorAlgebra<Scalar = T>>(
        m2: &[T; 8],
        exp_jacobian: &crate::ExpJacobian<T>,
        log_jacobian: &crate::LogJacobian<T>,
    ) -> Self {
        let columns = core::array::from_fn(|j| outer::<A>(m2, &inner::<A>(exp_jacobian, log_jacobian, j), j));
        ExpLogChain { columns }
    }

    /// The chain applied to one relative-Jacobian column.
    #[inline(always)]
    pub fn apply<A: MotorAlgebra<Scalar = T>>(&self, x: &[T; 8]) -> [T; 8] {
        apply::<A, T>(&self.columns, x)
    }
}

/// Column `j` of `½ J_exp J_log`, skipping the terms every motor algebra's Jacobians have zero
/// (a rotor slot does not move with a null one; a log's rotation coordinates do not depend on
/// the null slots, an exp's rotor slots not on the translation coordinates).
#[inline(always)]
fn inner<A: MotorAlgebra>(
    exp_jacobian: &crate::ExpJacobian<A::Scalar>,
    log_jacobian: &crate::LogJacobian<A::Scalar>,
    j: usize,
) -> [A::Scalar; 8] {
    let null = const { null_slots(&A::PRODUCTS) };
    let rotation = const { rotation_generators(&A::GENERATOR_CHART) };
    let null_column = null & (1 << j) != 0;
    core::array::from_fn(|i| {
        let rotor_row = null & (1 << i) == 0;
        let mut sum = nalgebra::zero::<A::Scalar>();
        if rotor_row && null_column {
            return sum;
        }
        for p in 0..6 {
            let rotation_coordinate = rotation & (1 << p) != 0;
            if (rotor_row && !rotation_coordinate) || (rotation_coordinate && null_column) {
                continue;
            }
            sum += exp_jacobian[(i, p)] * log_jacobian[(p, j)];
        }
        crate::lit::<A::Scalar>(0.5) * sum
    })
}

/// `M2 c` for column `j` of the chain (a null column's `c` has null slots only).
#[inline(always)]
fn outer<A: MotorAlgebra>(m2: &[A::Scalar; 8], c: &[A::Scalar; 8], j: usize) -> [A::Scalar; 8] {
    let null = const { null_slots(&A::PRODUCTS) };
    if null & (1 << j) != 0 {
        product_on::<A>(m2, c, !0, null, !0)
    } else {
        product_on::<A>(m2, c, !0, !0, !0)
    }
}

impl<T: Scalar> ExpLogChain<T> {
    /// `(C x, Ċ x + C ẋ)` for the chain `C` (`self`) and its rate `Ċ`: a column of `Ja` and its
    /// time derivative from one of `Jr` and its.
    #[inline(always)]
    pub fn apply_moving<A: MotorAlgebra<Scalar = T>>(&self, rate: &Self, x: &[T; 8], x_dot: &[T; 8]) -> [[T; 8]; 2] {
        apply_moving::<A, T>(&self.columns, &rate.columns, x, x_dot)
    }
}

/// `(C x, Ċ x + C ẋ)` for a linear map `C` (columns) that sends null slots to null slots only,
/// and its rate `Ċ`: the terms a null column has in a rotor row are skipped.
#[inline(always)]
fn apply_moving<A: MotorAlgebra<Scalar = T>, T: Scalar>(
    columns: &[[T; 8]; 8],
    rates: &[[T; 8]; 8],
    x: &[T; 8],
    x_dot: &[T; 8],
) -> [[T; 8]; 2] {
    let null = const { null_slots(&A::PRODUCTS) };
    let (mut out, mut out_dot) = ([T::zero(); 8], [T::zero(); 8]);
    for (j, (column, column_dot)) in columns.iter().zip(rates).enumerate() {
        for i in 0..8 {
            if null & (1 << j) != 0 && null & (1 << i) == 0 {
                continue;
            }
            out[i] += column[i] * x[j];
            out_dot[i] += column_dot[i] * x[j] + column[i] * x_dot[j];
        }
    }
    [out, out_dot]
}

/// A product with a fixed element as a linear map on coefficients, from the algebra's own blade
/// table: `x ↦ m x` ([`ProductMap::left`]) or `x ↦ x m` ([`ProductMap::right`]). Column j is
/// `m e_j` (or `e_j m`): one signed coefficient of `m` per entry, so building it costs no
/// multiplication; a null blade times a null blade is zero in every motor algebra, so a column
/// costs 48 multiplications, laid out column by column as the compiler vectorises best. With the
/// map of `ṁ` beside it, [`ProductMap::apply_moving`] gives a moving product and its rate.
#[derive(Clone, Copy, Debug)]
pub struct ProductMap<T> {
    columns: [[T; 8]; 8],
}

impl<T: Scalar> ProductMap<T> {
    /// `x ↦ m x`.
    #[inline(always)]
    pub fn left<A: MotorAlgebra<Scalar = T>>(m: &[T; 8]) -> Self {
        ProductMap { columns: product_columns::<A, true>(m) }
    }

    /// `x ↦ x m`.
    #[inline(always)]
    pub fn right<A: MotorAlgebra<Scalar = T>>(m: &[T; 8]) -> Self {
        ProductMap { columns: product_columns::<A, false>(m) }
    }

    /// The product with `x`: `m x` (or `x m`).
    #[inline(always)]
    pub fn apply<A: MotorAlgebra<Scalar = T>>(&self, x: &[T; 8]) -> [T; 8] {
        apply::<A, T>(&self.columns, x)
    }

    /// The product of the moving `(m, ṁ)` (`self` and `rate`, the map of `ṁ`) with the moving
    /// `(x, ẋ)`, and its rate: `[m x, ṁ x + m ẋ]` (or `x m`, ...), the value bit for bit
    /// [`ProductMap::apply`]'s.
    #[inline(always)]
    pub fn apply_moving<A: MotorAlgebra<Scalar = T>>(&self, rate: &Self, x: &[T; 8], x_dot: &[T; 8]) -> [[T; 8]; 2] {
        apply_moving::<A, T>(&self.columns, &rate.columns, x, x_dot)
    }
}

/// `C x` for a linear map `C` (columns) that sends null slots to null slots only: the terms a
/// null column has in a rotor row are skipped (in [`apply_moving`]'s order).
#[inline(always)]
fn apply<A: MotorAlgebra<Scalar = T>, T: Scalar>(columns: &[[T; 8]; 8], x: &[T; 8]) -> [T; 8] {
    let null = const { null_slots(&A::PRODUCTS) };
    let mut out = [T::zero(); 8];
    for (j, column) in columns.iter().enumerate() {
        for (i, o) in out.iter_mut().enumerate() {
            if null & (1 << j) != 0 && null & (1 << i) == 0 {
                continue;
            }
            *o += column[i] * x[j];
        }
    }
    out
}

/// The columns of `x ↦ m x` (`LEFT`) or `x ↦ x m`: column j gets `± m_i` in the slot of
/// `e_i e_j` (or `e_j e_i`).
#[inline(always)]
fn product_columns<A: MotorAlgebra, const LEFT: bool>(m: &[A::Scalar; 8]) -> [[A::Scalar; 8]; 8] {
    let mut columns = [[nalgebra::zero::<A::Scalar>(); 8]; 8];
    each_slot!(I => {
        each_slot!(J => {
            let (k, sign) = if LEFT { A::PRODUCTS[I][J] } else { A::PRODUCTS[J][I] };
            if sign != 0 {
                accumulate(&mut columns[J][k as usize], sign, m[I]);
            }
        });
    });
    columns
}

impl ExpLogChain<f64> {
    /// The chain and its time derivative `[C, Ċ]` from `M2 + ε Ṁ2` and the exp and log
    /// Jacobians over dual numbers (coefficients in `A`'s slots): `C` as [`ExpLogChain::new`]
    /// builds it from the values, `Ċ = Ṁ2 · ½ J_exp J_log + M2 · ½ (J̇_exp J_log + J_exp J̇_log)`
    /// with the same zeros.
    #[inline(always)]
    pub fn with_rate<A: MotorAlgebra<Scalar = f64>>(
        m2: &[crate::Dual; 8],
        exp_jacobian: &crate::ExpJacobian<crate::Dual>,
        log_jacobian: &crate::LogJacobian<crate::Dual>,
    ) -> [Self; 2] {
        let (m, m_dot) = (m2.map(|x| x.re), m2.map(|x| x.eps));
        let (e, e_dot) = (exp_jacobian.map(|x| x.re), exp_jacobian.map(|x| x.eps));
        let (l, l_dot) = (log_jacobian.map(|x| x.re), log_jacobian.map(|x| x.eps));
        let mut chain = [[0.0; 8]; 8];
        let mut rate = [[0.0; 8]; 8];
        for j in 0..8 {
            let c = inner::<A>(&e, &l, j);
            let (c_e, c_l) = (inner::<A>(&e_dot, &l, j), inner::<A>(&e, &l_dot, j));
            let c_dot = core::array::from_fn(|i| c_e[i] + c_l[i]);
            chain[j] = outer::<A>(&m, &c, j);
            let (moving, turning) = (outer::<A>(&m_dot, &c, j), outer::<A>(&m, &c_dot, j));
            rate[j] = core::array::from_fn(|i| moving[i] + turning[i]);
        }
        [ExpLogChain { columns: chain }, ExpLogChain { columns: rate }]
    }
}
