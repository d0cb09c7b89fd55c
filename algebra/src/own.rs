//! Operations every motor algebra has in its own terms, written once over its blade table and
//! its product, and the chart readings an algebra without its own falls back on.
//!
//! The unit check, the multiplication matrices and the twists of a motion need nothing but the
//! algebra's product ([`MotorAlgebra::compose`], [`MotorAlgebra::PRODUCTS`]) and its own reading
//! of a line ([`MotorAlgebra::twist_of`]). The `chart_*` functions are the defaults of the
//! readings an algebra is expected to override (translation, its rate, the twist of a line, the
//! hemisphere); each conversion they make is counted ([`chart_conversions`]), so that a test can
//! assert that a native evaluation makes none.

use crate::canonical::{self, unit_tolerance};
use crate::error::AlgebraError;
use crate::motor::{Coefficients, MotorAlgebra};
use crate::scalar::{lit, Scalar};
use crate::sparse::{central_slots, null_slots, product_on, BladeProducts, SlotMask};
use nalgebra::{ComplexField, SMatrix, SVector, Vector3};
use num_traits::{One, Zero};
use std::cell::Cell;

thread_local! {
    static CONVERSIONS: Cell<u64> = const { Cell::new(0) };
}

/// Counts one conversion between an algebra's coefficients and the canonical chart's.
#[inline(always)]
pub(crate) fn count_conversion() {
    CONVERSIONS.with(|c| c.set(c.get() + 1));
}

/// How many chart conversions this thread has made ([`crate::Chart::to_canonical`],
/// [`crate::Chart::from_canonical`], [`crate::chart::jacobian_to_own`]) since it started: the
/// difference over a computation says whether it read anything through the chart.
pub fn chart_conversions() -> u64 {
    CONVERSIONS.with(Cell::get)
}

/// The slot of the scalar blade: the one whose products leave every blade unchanged.
pub const fn scalar_slot(table: &BladeProducts) -> usize {
    let mut k = 0;
    while k < 8 {
        let mut unit = true;
        let mut j = 0;
        while j < 8 {
            if table[k][j].0 as usize != j || table[k][j].1 != 1 {
                unit = false;
            }
            j += 1;
        }
        if unit {
            return k;
        }
        k += 1;
    }
    0
}

/// The rotor slots other than the scalar: the blades that square to -1 (a rotation's bivector).
pub const fn rotation_slots(table: &BladeProducts) -> SlotMask {
    !null_slots(table) & !(1 << scalar_slot(table))
}

#[inline(always)]
fn coefficients_of<A: MotorAlgebra>(m: &A) -> [A::Scalar; 8] {
    m.coefficients().into()
}

/// `H⁺(a)`: column j is `a e_j`, read off the blade table.
pub fn left_matrix<A: MotorAlgebra>(a: &A) -> SMatrix<A::Scalar, 8, 8> {
    let c = coefficients_of(a);
    let mut m = SMatrix::<A::Scalar, 8, 8>::zeros();
    for (i, row) in A::PRODUCTS.iter().enumerate() {
        for (j, &(k, sign)) in row.iter().enumerate() {
            if sign != 0 {
                m[(k as usize, j)] += c[i] * lit::<A::Scalar>(f64::from(sign));
            }
        }
    }
    m
}

/// `H⁻(b)`: column i is `e_i b`, read off the blade table.
pub fn right_matrix<A: MotorAlgebra>(b: &A) -> SMatrix<A::Scalar, 8, 8> {
    let c = coefficients_of(b);
    let mut m = SMatrix::<A::Scalar, 8, 8>::zeros();
    for (i, row) in A::PRODUCTS.iter().enumerate() {
        for (j, &(k, sign)) in row.iter().enumerate() {
            if sign != 0 {
                m[(k as usize, i)] += c[j] * lit::<A::Scalar>(f64::from(sign));
            }
        }
    }
    m
}

/// How far `M M̃` is from 1: `|⟨M M̃⟩₀ - 1|` and half the pseudoscalar (or `ε`) part, which is
/// `2 r·d` in every algebra (the canonical check's `| |r|² - 1 |` and `|r·d|`).
#[inline]
pub fn unit_deviation<A: MotorAlgebra>(m: &A) -> A::Scalar {
    let central = const { central_slots(&A::PRODUCTS) };
    let scalar = const { scalar_slot(&A::PRODUCTS) };
    let (c, r) = (coefficients_of(m), coefficients_of(&m.reverse()));
    let p = product_on::<A>(&c, &r, !0, !0, central);
    let mut deviation = (p[scalar] - A::Scalar::one()).abs();
    for (k, &x) in p.iter().enumerate() {
        if central & (1 << k) != 0 && k != scalar {
            deviation = nalgebra::RealField::max(deviation, (x * lit::<A::Scalar>(0.5)).abs());
        }
    }
    deviation
}

/// The unit check before a logarithm, in the algebra's own terms: finite, `M M̃ = 1` within
/// [`unit_tolerance`], and not a full turn (scalar part negative with no rotation bivector).
pub fn check_loggable<A: MotorAlgebra>(m: &A, operation: &'static str) -> Result<(), AlgebraError> {
    let c = coefficients_of(m);
    if c.iter().any(|x| !x.is_finite()) {
        return Err(AlgebraError::NonFinite { operation });
    }
    let (deviation, tolerance) = (unit_deviation(m), unit_tolerance::<A::Scalar>());
    if deviation > lit::<A::Scalar>(tolerance) {
        let deviation = crate::to_f64(deviation);
        return Err(AlgebraError::NotUnit { operation, deviation, tolerance });
    }
    let (scalar, rotation) = (const { scalar_slot(&A::PRODUCTS) }, const { rotation_slots(&A::PRODUCTS) });
    let mut bivector = A::Scalar::zero();
    for (k, &x) in c.iter().enumerate() {
        if rotation & (1 << k) != 0 {
            bivector += x * x;
        }
    }
    if c[scalar] < A::Scalar::zero() && bivector.sqrt() <= lit::<A::Scalar>(1e-12) * (-c[scalar]) {
        return Err(AlgebraError::FullTurn { operation });
    }
    Ok(())
}

/// The translation read through the chart (the default of [`MotorAlgebra::translation`]).
pub fn chart_translation<A: MotorAlgebra>(m: &A) -> Vector3<A::Scalar> {
    canonical::rotation_translation(&A::CHART.to_canonical(&m.coefficients())).1
}

/// `ṫ` through the chart: with `x = r + ε d`, `t = 2 d r̄`, so `ṫ = 2 (ḋ r̄ + d ṙ̄)` (the default
/// of [`MotorAlgebra::translation_rate`]).
pub fn chart_translation_rate<A: MotorAlgebra>(m: &A, rate: &A) -> Vector3<A::Scalar> {
    let (x, dx) = (A::CHART.to_canonical(&m.coefficients()), A::CHART.to_canonical(&rate.coefficients()));
    let q = |c: &Coefficients<A::Scalar>, i: usize| nalgebra::Vector4::new(c[i], c[i + 1], c[i + 2], c[i + 3]);
    let conj = |v: nalgebra::Vector4<A::Scalar>| nalgebra::Vector4::new(v[0], -v[1], -v[2], -v[3]);
    let (r, d, dr, dd) = (q(&x, 0), q(&x, 4), q(&dx, 0), q(&dx, 4));
    let v = (canonical::quat_mul(&dd, &conj(r)) + canonical::quat_mul(&d, &conj(dr))) * lit::<A::Scalar>(2.0);
    Vector3::new(v[1], v[2], v[3])
}

/// The twist of a line read through the chart: `Ṁ M̃ = ½(ω + ε v)` (the default of
/// [`MotorAlgebra::twist_of`]).
pub fn chart_twist_of<A: MotorAlgebra>(line: &A) -> SVector<A::Scalar, 6> {
    let xi = A::CHART.to_canonical(&line.coefficients());
    SVector::<A::Scalar, 6>::from([xi[5], xi[6], xi[7], xi[1], xi[2], xi[3]]) * lit::<A::Scalar>(2.0)
}

/// The hemisphere sign read through the chart (the default of [`MotorAlgebra::hemisphere`]).
pub fn chart_hemisphere<A: MotorAlgebra>(m: &A) -> A::Scalar {
    canonical::hemisphere(&A::CHART.to_canonical(&m.coefficients()))
}

/// The hemisphere rule on the rotation's coefficients as an algebra reads them: `w` the scalar
/// part and `x, y, z` the rotation's quaternion components in the algebra's own terms. The scalar
/// part decides; on the equator (a half turn) the first non-zero of `x, y` does, else `z`, so that
/// `M` and `-M` always get opposite signs and every algebra picks the same one of the two.
#[inline]
pub fn hemisphere_of<T: Scalar>(w: T, x: T, y: T, z: T) -> T {
    let decisive = [w, x, y].into_iter().find(|c| *c != T::zero()).unwrap_or(z);
    if decisive < T::zero() {
        -T::one()
    } else {
        T::one()
    }
}
