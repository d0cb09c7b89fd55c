//! A rigid motion as a translator times a rotor, `(1 + τ) R`, in an algebra's own blades.
//!
//! Every motor algebra of the project factors its unit motors so: CGA's `T R`, the dual
//! quaternions' `(1 + ½ ε t) r`, PGA's translator and rotor. The rotor `R` lives in the *rotor
//! slots* (the scalar and the blades squaring to -1), the translator's bivector `τ` in the
//! *translation slots* (the null bivectors). Carrying a chain's frame in these two factors keeps
//! its rotation in four coefficients:
//! - a rotation about a principal axis, `R (α + β e_k)`, costs 8 multiplications instead of a
//!   full motor's 16;
//! - a translation `β e_k` after `R` moves `τ` by `β R e_k R̃` ([`rotor_sandwich`]), a quadratic
//!   form in `R` whose coefficients the blade table folds when the program is compiled (the terms
//!   `r_i r_j` and `r_j r_i` land on one blade and are taken once);
//! - translators add, `(1 + τ)(1 + τ') = 1 + τ + τ'`, since null bivectors multiply to zero;
//! - a line `L` moves by the translator as `L + τ L - L τ` ([`translate_line`]).
//!
//! The motor itself is `R + τ R` ([`compose`]), taken once at the end of a chain. Which terms
//! run is decided by each algebra's own table ([`MotorAlgebra::PRODUCTS`]), so the kernels are
//! each algebra's own, as in [`crate::sparse`].

use crate::motor::MotorAlgebra;
use crate::own::scalar_slot;
use crate::scalar::Scalar;
use crate::sparse::{central_slots, each_slot, line_slots, null_slots, product_on, with_slot, BladeProducts, SlotMask};

/// The rotor slots: the scalar and the blades that square to -1 (closed under the product).
pub const fn rotor_slots(table: &BladeProducts) -> SlotMask {
    !null_slots(table)
}

/// The translation slots: the null bivectors (CGA's `e_i∞`, PGA's `e_0i`, the dual
/// quaternions' `ε i, ε j, ε k`).
pub const fn translation_slots(table: &BladeProducts) -> SlotMask {
    null_slots(table) & !central_slots(table)
}

/// The reverse's sign on a slot: a motor's reverse keeps its central part (the scalar and the
/// pseudoscalar, or `ε`) and negates its bivector part.
const fn reverse_sign(table: &BladeProducts, j: usize) -> i8 {
    if central_slots(table) & (1 << j) != 0 {
        1
    } else {
        -1
    }
}

/// `e_i e_k ẽ_j` as `(slot, sign)` (sign 0: zero).
pub const fn sandwich_term(table: &BladeProducts, i: usize, k: usize, j: usize) -> (u8, i8) {
    let (a, s1) = table[i][k];
    let (b, s2) = table[a as usize][j];
    (b, s1 * s2 * reverse_sign(table, j))
}

/// The coefficient of `r_i r_j` in `R e_k R̃`, each pair taken once (at `i ≤ j`; zero for
/// `i > j`): both orders of the pair, which land on one blade (each is the other's reverse, up
/// to sign), added.
const fn folded_sandwich(table: &BladeProducts, i: usize, k: usize, j: usize) -> (u8, i8) {
    if i > j {
        return (0, 0);
    }
    let a = sandwich_term(table, i, k, j);
    if i == j {
        return a;
    }
    let b = sandwich_term(table, j, k, i);
    if a.1 == 0 {
        return b;
    }
    if b.1 == 0 {
        return a;
    }
    // Evaluated only in `const` blocks: a malformed blade table fails the build, never a run.
    assert!(
        a.0 == b.0,
        "the two orders of a sandwich pair land on different blades: the table's reverse is not an anti-automorphism"
    );
    (a.0, a.1 + b.1)
}

/// The coefficient of `a_i b_j` in `a b - b a`: `±2` or 0, since basis blades commute or
/// anticommute.
const fn folded_commutator(table: &BladeProducts, i: usize, j: usize) -> (u8, i8) {
    let (a, s1) = table[i][j];
    let (b, s2) = table[j][i];
    // Evaluated only in `const` blocks: a malformed blade table fails the build, never a run.
    assert!(s1 == 0 || s2 == 0 || a == b, "two basis blades neither commute nor anticommute");
    (a, s1 - s2)
}

/// Whether `τ x τ' = 0` for every pair of translation blades and every blade `x`, so that a
/// translator moves a line by a commutator alone.
pub const fn translations_annihilate(table: &BladeProducts) -> bool {
    let t = translation_slots(table);
    let mut i = 0;
    while i < 8 {
        let mut j = 0;
        while j < 8 {
            let mut l = 0;
            while l < 8 {
                let (a, s1) = table[i][j];
                if t & (1 << i) != 0 && t & (1 << l) != 0 && s1 != 0 && table[a as usize][l].1 != 0 {
                    return false;
                }
                l += 1;
            }
            j += 1;
        }
        i += 1;
    }
    true
}

/// Whether `e_i e_K ẽ_i` is `±e_K` (or zero) for every rotor blade `e_i`: basis blades commute
/// or anticommute.
const fn squares_keep_their_blade(table: &BladeProducts, k: usize) -> bool {
    let rotor = rotor_slots(table);
    let mut i = 0;
    while i < 8 {
        let (b, sign) = sandwich_term(table, i, k, i);
        if rotor & (1 << i) != 0 && sign != 0 && b as usize != k {
            return false;
        }
        i += 1;
    }
    true
}

/// `β R e_K R̃` for a unit rotor `R` (rotor slots only), restricted to the line slots.
///
/// The squares `r_i²` land on `e_K` itself, with `+` where `e_i` commutes with `e_K` and `-` where
/// it anticommutes: with `R R̃ = Σ r_i² = 1` their sum is `1 - 2 Σ_anti r_i²`, half the squares
/// (a rotation matrix's diagonal `1 - 2(y² + z²)`, in the algebra's terms). The pairs `r_i r_j`
/// come twice (folded to `±2`), so they are summed once and scaled by `2β`.
#[inline(always)]
fn rotor_sandwich_const<A: MotorAlgebra, const K: usize>(r: &[A::Scalar; 8], beta: A::Scalar) -> [A::Scalar; 8] {
    let (rotor, line) = (const { rotor_slots(&A::PRODUCTS) }, const { line_slots(&A::PRODUCTS) });
    // A compile-time check of the algebra's table, not of any input.
    const { assert!(squares_keep_their_blade(&A::PRODUCTS, K), "e_i e_K e_i is not ±e_K in this algebra") };
    // Per slot, the pairs folded to ±2 and to ±1; and Σ_anti r_i².
    let (mut doubled, mut single) = ([None::<A::Scalar>; 8], [None::<A::Scalar>; 8]);
    let mut anti = None::<A::Scalar>;
    each_slot!(I => {
        each_slot!(J => {
            let (k, c) = const { folded_sandwich(&A::PRODUCTS, I, K, J) };
            if c != 0 && rotor & (1 << I) != 0 && rotor & (1 << J) != 0 && line & (1 << k) != 0 {
                let k = k as usize;
                match (I == J, c.abs()) {
                    (true, _) if c < 0 => signed_add(&mut anti, 1, r[I] * r[I]),
                    (true, _) => {}
                    (false, 2) => signed_add(&mut doubled[k], c, r[I] * r[J]),
                    (false, _) => signed_add(&mut single[k], c, r[I] * r[J]),
                }
            }
        });
    });
    let twice = beta + beta;
    let mut out = [nalgebra::zero::<A::Scalar>(); 8];
    each_slot!(S => {
        let diagonal = (S == K && line & (1 << K) != 0).then(|| anti.map_or(beta, |a| beta - twice * a));
        out[S] = sum_of(&[doubled[S].map(|d| twice * d), single[S].map(|p| beta * p), diagonal]);
    });
    out
}

/// The sum of the terms present (zero if none), without adding zeros.
#[inline(always)]
fn sum_of<T: Scalar>(terms: &[Option<T>; 3]) -> T {
    match *terms {
        [None, None, None] => nalgebra::zero(),
        [Some(a), None, None] | [None, Some(a), None] | [None, None, Some(a)] => a,
        [Some(a), Some(b), None] | [Some(a), None, Some(b)] | [None, Some(a), Some(b)] => a + b,
        [Some(a), Some(b), Some(c)] => a + b + c,
    }
}

/// `sum += sign · p`, the first term stored rather than added to zero.
#[inline(always)]
fn signed_add<T: Scalar>(sum: &mut Option<T>, sign: i8, p: T) {
    *sum = Some(match *sum {
        None if sign > 0 => p,
        None => -p,
        Some(s) if sign > 0 => s + p,
        Some(s) => s - p,
    });
}

/// `β R e_slot R̃`: the blade `e_slot` moved by the rotor `R` (rotor slots only), as a quadratic
/// form in `R` folded from the blade table (a rotation matrix's column, in the algebra's terms),
/// scaled by `β`.
#[inline(always)]
pub fn rotor_sandwich<A: MotorAlgebra>(r: &[A::Scalar; 8], slot: u8, beta: A::Scalar) -> [A::Scalar; 8] {
    with_slot!(slot, K => rotor_sandwich_const::<A, K>(r, beta))
}

/// `a b - b a` with `a` in the slots `left` and `b` in `right`, each pair of terms taken once
/// (basis blades commute or anticommute, so a pair comes twice or not at all: summed once per
/// slot, then doubled).
#[inline(always)]
pub fn commutator_on<A: MotorAlgebra>(
    a: &[A::Scalar; 8],
    b: &[A::Scalar; 8],
    left: SlotMask,
    right: SlotMask,
) -> [A::Scalar; 8] {
    let (mut doubled, mut single) = ([None::<A::Scalar>; 8], [None::<A::Scalar>; 8]);
    each_slot!(I => {
        each_slot!(J => {
            let (k, c) = const { folded_commutator(&A::PRODUCTS, I, J) };
            if c != 0 && left & (1 << I) != 0 && right & (1 << J) != 0 {
                let sum = if c.abs() == 2 { &mut doubled[k as usize] } else { &mut single[k as usize] };
                signed_add(sum, c, a[I] * b[J]);
            }
        });
    });
    let mut out = [nalgebra::zero::<A::Scalar>(); 8];
    each_slot!(S => {
        out[S] = sum_of(&[doubled[S].map(|d| d + d), single[S], None]);
    });
    out
}

/// `(1 + τ) L (1 - τ) = L + τ L - L τ`: a line moved by a translator (`τ L τ` vanishes, which
/// [`translations_annihilate`] checks of the table when the program is compiled).
#[inline(always)]
pub fn translate_line<A: MotorAlgebra>(tau: &[A::Scalar; 8], line: &[A::Scalar; 8]) -> [A::Scalar; 8] {
    // A compile-time check of the algebra's table, not of any input.
    const { assert!(translations_annihilate(&A::PRODUCTS), "τ x τ' is not zero in this algebra") };
    let (t, l) = (const { translation_slots(&A::PRODUCTS) }, const { line_slots(&A::PRODUCTS) });
    let moved = commutator_on::<A>(tau, line, t, l);
    core::array::from_fn(|k| if l & (1 << k) != 0 { line[k] + moved[k] } else { line[k] })
}

/// The motor `(1 + τ) R = R + τ R`.
#[inline(always)]
pub fn compose<A: MotorAlgebra>(tau: &[A::Scalar; 8], r: &[A::Scalar; 8]) -> [A::Scalar; 8] {
    let (t, rotor) = (const { translation_slots(&A::PRODUCTS) }, const { rotor_slots(&A::PRODUCTS) });
    let shift = product_on::<A>(tau, r, t, rotor, !rotor);
    core::array::from_fn(|k| if rotor & (1 << k) != 0 { r[k] } else { shift[k] })
}

/// A unit motor `M` as `(τ, R)`: `R` its rotor slots, `τ` the translation slots of `M R̃` (its
/// null slots times `R̃`).
#[inline]
pub fn split<A: MotorAlgebra>(m: &[A::Scalar; 8]) -> ([A::Scalar; 8], [A::Scalar; 8]) {
    let (t, rotor) = (const { translation_slots(&A::PRODUCTS) }, const { rotor_slots(&A::PRODUCTS) });
    let zero = nalgebra::zero::<A::Scalar>();
    let r: [A::Scalar; 8] = core::array::from_fn(|k| if rotor & (1 << k) != 0 { m[k] } else { zero });
    let reverse: [A::Scalar; 8] = core::array::from_fn(|k| if k == scalar_slot(&A::PRODUCTS) { r[k] } else { -r[k] });
    (product_on::<A>(m, &reverse, const { null_slots(&A::PRODUCTS) }, rotor, t), r)
}

/// The product of two rotors (rotor slots only): 16 multiplications.
#[inline(always)]
pub fn rotor_product<A: MotorAlgebra>(a: &[A::Scalar; 8], b: &[A::Scalar; 8]) -> [A::Scalar; 8] {
    let rotor = const { rotor_slots(&A::PRODUCTS) };
    product_on::<A>(a, b, rotor, rotor, rotor)
}
