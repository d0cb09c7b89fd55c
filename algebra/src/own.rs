//! Operations every motor algebra has in its own terms, written once over its blade table and
//! its product, and the chart readings an algebra without its own falls back on.
//!
//! The unit check, the multiplication matrices and the twists of a motion need nothing but the
//! algebra's product ([`RigidMotion::compose`], [`MotorAlgebra::PRODUCTS`]) and its own reading
//! of a line ([`MotorAlgebra::twist_of`]). The `chart_*` functions are the defaults of the
//! readings an algebra is expected to override (translation, its rate, the twist of a line, the
//! hemisphere); each conversion they make is counted ([`chart_conversions`]), so that a test can
//! assert that a native evaluation makes none.

use crate::canonical::{self, unit_tolerance};
use crate::error::AlgebraError;
use crate::motor::{
    CoefficientVector, Coefficients, ExpJacobian, ExpJacobianOf, LogJacobian, LogJacobianOf, MotorAlgebra, RigidMotion,
};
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

/// Whether `M M̃ = 1` within `tolerance` (and finite), in the algebra's own product.
#[inline]
pub fn is_unit<A: MotorAlgebra>(m: &A, tolerance: A::Scalar) -> bool {
    m.coefficients().iter().all(|x| x.is_finite()) && unit_deviation(m) <= tolerance
}

/// [`MotorAlgebra::twist_of`] the product `a b` restricted to the line slots: the twist of
/// `Ṁ M̃` (`a = Ṁ`, `b = M̃`) or `M̃ Ṁ`, in the algebra's own reading of its line.
#[inline]
pub fn line_twist<A: MotorAlgebra>(a: &A, b: &A) -> SVector<A::Scalar, 6> {
    let line = const { crate::sparse::line_slots(&A::PRODUCTS) };
    let xi = product_on::<A>(&coefficients_of(a), &coefficients_of(b), !0, !0, line);
    A::twist_of(&A::from_coefficients(&xi.into()))
}

type Canonical<T> = Coefficients<T>;

fn conjugate<T: Scalar>(v: nalgebra::Vector4<T>) -> nalgebra::Vector4<T> {
    nalgebra::Vector4::new(v[0], -v[1], -v[2], -v[3])
}

/// The canonical product `x y` of two dual quaternions (`vec8`).
fn canonical_product<T: Scalar>(x: &Canonical<T>, y: &Canonical<T>) -> Canonical<T> {
    let x: [T; 8] = (*x).into();
    let y: [T; 8] = (*y).into();
    crate::quaternion::dual_hamilton(&x, &y).into()
}

/// The canonical conjugate `r* + ε d*`.
fn canonical_conjugate<T: Scalar>(x: &Canonical<T>) -> Canonical<T> {
    Canonical::from_fn(|i, _| if i % 4 == 0 { x[i] } else { -x[i] })
}

/// The translation read through the chart (the default of [`RigidMotion::translation`]).
pub fn chart_translation<A: RigidMotion>(m: &A) -> Vector3<A::Scalar> {
    canonical::rotation_translation(&m.to_canonical()).1
}

/// `ṫ` through the chart: with `x = r + ε d`, `t = 2 d r̄`, so `ṫ = 2 (ḋ r̄ + d ṙ̄)` (the default
/// of [`RigidMotion::translation_rate`]).
pub fn chart_translation_rate<A: RigidMotion>(m: &A, rate: &A) -> Vector3<A::Scalar> {
    let (x, dx) = (m.to_canonical(), m.canonical_rate(rate));
    let ((r, d), (dr, dd)) = (canonical::quat_split(&x), canonical::quat_split(&dx));
    let v = (canonical::quat_mul(&dd, &conjugate(r)) + canonical::quat_mul(&d, &conjugate(dr))) * lit::<A::Scalar>(2.0);
    Vector3::new(v[1], v[2], v[3])
}

/// The hemisphere sign read through the chart (the default of [`RigidMotion::hemisphere`]).
pub fn chart_hemisphere<A: RigidMotion>(m: &A) -> A::Scalar {
    canonical::hemisphere(&m.to_canonical())
}

/// The canonical unit check through the chart (the default of [`RigidMotion::check_loggable`]).
pub fn chart_check_loggable<A: RigidMotion>(m: &A, operation: &'static str) -> Result<(), AlgebraError> {
    if m.coefficients().as_slice().iter().any(|x| !x.is_finite()) {
        return Err(AlgebraError::NonFinite { operation });
    }
    canonical::check_loggable(&m.to_canonical(), operation)
}

/// The canonical unit deviation `max(| |r|² - 1 |, |r·d|)` within `tolerance`, through the
/// chart (the default of [`RigidMotion::is_unit`]).
pub fn chart_is_unit<A: RigidMotion>(m: &A, tolerance: A::Scalar) -> bool {
    if m.coefficients().as_slice().iter().any(|x| !x.is_finite()) {
        return false;
    }
    let x = m.to_canonical();
    let (r, d) = canonical::quat_split(&x);
    nalgebra::RealField::max((r.norm_squared() - A::Scalar::one()).abs(), r.dot(&d).abs()) <= tolerance
}

/// The rate of a product through the chart: `product` is `A B`, `(left, right)` are
/// `(Ẋ_A, X_B)` or `(X_A, Ẋ_B)`, and the canonical rate `left · right` is read back at the
/// product (the default of [`RigidMotion::compose_moving_left`] and `_right`).
pub fn chart_compose_rate<A: RigidMotion>(product: &A, left: &Canonical<A::Scalar>, right: &Canonical<A::Scalar>) -> A {
    product.own_rate(&canonical_product(left, right))
}

/// The rate of the inverse through the chart: `(X̃)˙ = Ẋ*` (the default of
/// [`RigidMotion::reverse_rate`]).
pub fn chart_reverse_rate<A: RigidMotion>(m: &A, rate: &A) -> A {
    m.reverse().own_rate(&canonical_conjugate(&m.canonical_rate(rate)))
}

/// A twist through the chart: `2 Ẋ X*` (`spatial`) or `2 X* Ẋ`, read as `[v; ω]` (the defaults
/// of [`RigidMotion::spatial_twist`] and [`RigidMotion::body_twist`]).
pub fn chart_twist<A: RigidMotion>(m: &A, rate: &A, spatial: bool) -> SVector<A::Scalar, 6> {
    let (x, dx) = (canonical_conjugate(&m.to_canonical()), m.canonical_rate(rate));
    let xi = if spatial { canonical_product(&dx, &x) } else { canonical_product(&x, &dx) };
    SVector::<A::Scalar, 6>::from([xi[5], xi[6], xi[7], xi[1], xi[2], xi[3]]) * lit::<A::Scalar>(2.0)
}

/// A canonical exp Jacobian in own coefficients through the chart's differential at `m`
/// (the default of [`RigidMotion::exp_jacobian_to_own`]): own column `index[i]` is the own rate
/// of canonical column `i`, times the generator chart's `factor[i]`.
pub fn chart_exp_jacobian_to_own<A: RigidMotion>(m: &A, canonical: &ExpJacobian<A::Scalar>) -> ExpJacobianOf<A> {
    let chart = A::GENERATOR_CHART;
    let mut columns = [<A::Coefficients as CoefficientVector<A::Scalar>>::zeros(); 6];
    for i in 0..6 {
        let column: Canonical<A::Scalar> = canonical.column(i).into_owned();
        columns[chart.index[i]] = m.own_rate(&column).coefficients() * lit::<A::Scalar>(chart.factor[i]);
    }
    <A::Coefficients as CoefficientVector<A::Scalar>>::exp_jacobian(columns)
}

/// A canonical log Jacobian in own coefficients through the chart's differential at `m` (the
/// default of [`RigidMotion::log_jacobian_to_own`]): column `c` is the canonical Jacobian
/// applied to the canonical rate of the own direction `e_c`, in own generator coordinates.
pub fn chart_log_jacobian_to_own<A: RigidMotion>(m: &A, canonical: &LogJacobian<A::Scalar>) -> LogJacobianOf<A> {
    <A::Coefficients as CoefficientVector<A::Scalar>>::log_jacobian(|c| {
        let mut direction = <A::Coefficients as CoefficientVector<A::Scalar>>::zeros();
        direction[c] = A::Scalar::one();
        let rate = m.canonical_rate(&A::from_coefficients(&direction));
        A::GENERATOR_CHART.from_canonical(&(canonical * rate))
    })
}

/// The twist of a line read through the chart: `Ṁ M̃ = ½(ω + ε v)` (the default of
/// [`MotorAlgebra::twist_of`]).
pub fn chart_twist_of<A: MotorAlgebra>(line: &A) -> SVector<A::Scalar, 6> {
    let xi = A::CHART.to_canonical(&line.coefficients());
    SVector::<A::Scalar, 6>::from([xi[5], xi[6], xi[7], xi[1], xi[2], xi[3]]) * lit::<A::Scalar>(2.0)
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
