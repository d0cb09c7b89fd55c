//! Smooth scalar functions of the exp/log maps, exact to machine precision near their removable
//! singularities (zero angle), where a direct formula cancels catastrophically.
//!
//! Each function switches to its Taylor series below a threshold chosen so that the series
//! truncation error and the direct formula's cancellation error are both below 1e-15 relative.
//! The coefficients were generated with sympy (`series(f, a, 0, 26)`).

use crate::scalar::{lit, Scalar};

/// Evaluates `Σ c_k x^k` by Horner's rule (`c` in ascending order).
#[inline(always)]
fn horner<T: Scalar>(x: T, c: &[f64]) -> T {
    let mut acc = T::zero();
    for &ck in c.iter().rev() {
        acc = acc * x + lit::<T>(ck);
    }
    acc
}

const ENTIRE_SERIES_LIMIT: f64 = 0.5;

/// `sin(α)/α`.
#[inline]
pub fn sinc<T: Scalar>(alpha: T) -> T {
    if alpha.abs() < lit(ENTIRE_SERIES_LIMIT) {
        const C: [f64; 9] = [
            1.0,
            -1.0 / 6.0,
            1.0 / 120.0,
            -1.0 / 5040.0,
            1.0 / 362880.0,
            -1.0 / 39916800.0,
            1.0 / 6227020800.0,
            -1.0 / 1307674368000.0,
            1.0 / 355687428096000.0,
        ];
        horner(alpha * alpha, &C)
    } else {
        alpha.sin() / alpha
    }
}

/// `(α cos α - sin α)/α³`, i.e. `sinc'(α)/α`.
#[inline]
pub fn sinc_d1<T: Scalar>(alpha: T) -> T {
    if alpha.abs() < lit(ENTIRE_SERIES_LIMIT) {
        const C: [f64; 9] = [
            -1.0 / 3.0,
            1.0 / 30.0,
            -1.0 / 840.0,
            1.0 / 45360.0,
            -1.0 / 3991680.0,
            1.0 / 518918400.0,
            -1.0 / 93405312000.0,
            1.0 / 22230464256000.0,
            -1.0 / 6758061133824000.0,
        ];
        horner(alpha * alpha, &C)
    } else {
        (alpha * alpha.cos() - alpha.sin()) / (alpha * alpha * alpha)
    }
}

/// `sinc_d1'(α)/α = (3 sin α - 3α cos α - α² sin α)/α⁵`.
#[inline]
pub fn sinc_d2<T: Scalar>(alpha: T) -> T {
    if alpha.abs() < lit(ENTIRE_SERIES_LIMIT) {
        const C: [f64; 9] = [
            1.0 / 15.0,
            -1.0 / 210.0,
            1.0 / 7560.0,
            -1.0 / 498960.0,
            1.0 / 51891840.0,
            -1.0 / 7783776000.0,
            1.0 / 1587890304000.0,
            -1.0 / 422378820864000.0,
            1.0 / 141919283810304000.0,
        ];
        horner(alpha * alpha, &C)
    } else {
        let (s, c) = alpha.sin_cos();
        let a2 = alpha * alpha;
        (lit::<T>(3.0) * s - lit::<T>(3.0) * alpha * c - a2 * s) / (a2 * a2 * alpha)
    }
}

/// `(1 - α cot α)/α²`: the coefficient of `[a]×²` in the inverse left Jacobian (screw log).
/// Singular at α = π (a full turn).
#[inline]
pub fn cot_term<T: Scalar>(alpha: T) -> T {
    if alpha.abs() < lit(ENTIRE_SERIES_LIMIT) {
        const C: [f64; 12] = [
            1.0 / 3.0,
            1.0 / 45.0,
            2.0 / 945.0,
            1.0 / 4725.0,
            2.0 / 93555.0,
            1382.0 / 638512875.0,
            4.0 / 18243225.0,
            3617.0 / 162820783125.0,
            87734.0 / 38979295480125.0,
            349222.0 / 1531329465290625.0,
            310732.0 / 13447856940643125.0,
            472728182.0 / 201919571963756521875.0,
        ];
        horner(alpha * alpha, &C)
    } else {
        let (s, c) = alpha.sin_cos();
        (T::one() - alpha * c / s) / (alpha * alpha)
    }
}

/// `cot_term'(α)/α`.
#[inline]
pub fn cot_term_d1<T: Scalar>(alpha: T) -> T {
    if alpha.abs() < lit(ENTIRE_SERIES_LIMIT) {
        const C: [f64; 12] = [
            2.0 / 45.0,
            8.0 / 945.0,
            2.0 / 1575.0,
            16.0 / 93555.0,
            2764.0 / 127702575.0,
            16.0 / 6081075.0,
            7234.0 / 23260111875.0,
            1403744.0 / 38979295480125.0,
            698444.0 / 170147718365625.0,
            1242928.0 / 2689571388128625.0,
            945456364.0 / 18356324723977865625.0,
            21053792.0 / 3698160658676859375.0,
        ];
        horner(alpha * alpha, &C)
    } else {
        let (s, c) = alpha.sin_cos();
        let cot = c / s;
        let a2 = alpha * alpha;
        (alpha / (s * s) - cot) / (a2 * alpha) - lit::<T>(2.0) * (T::one() - alpha * cot) / (a2 * a2)
    }
}

/// `(cos h - h/sin h)/h²`: with `1/sinc h`, the coefficient that turns the `e∞` part of a CGA
/// motor into the screw generator's translation (`cga::log`). Singular at h = π (a full turn).
#[inline]
pub fn secant_term<T: Scalar>(h: T) -> T {
    if h.abs() < lit(ENTIRE_SERIES_LIMIT) {
        const C: [f64; 12] = [
            -2.0 / 3.0,
            1.0 / 45.0,
            -13.0 / 3780.0,
            -1.0 / 5400.0,
            -647.0 / 29937600.0,
            -176639.0 / 81729648000.0,
            -2867.0 / 13076743680.0,
            -284899.0 / 12825267840000.0,
            -1437422989.0 / 638636777146368000.0,
            -11443284649.0 / 50178603918643200000.0,
            -448010698133.0 / 19389012554163732480000.0,
            -123922841769367.0 / 52932004272866989670400000.0,
        ];
        horner(h * h, &C)
    } else {
        let (s, c) = h.sin_cos();
        (c - h / s) / (h * h)
    }
}

/// `secant_term'(h)/h`.
#[inline]
pub fn secant_term_d1<T: Scalar>(h: T) -> T {
    if h.abs() < lit(ENTIRE_SERIES_LIMIT) {
        const C: [f64; 12] = [
            2.0 / 45.0,
            -13.0 / 945.0,
            -1.0 / 900.0,
            -647.0 / 3742200.0,
            -176639.0 / 8172964800.0,
            -2867.0 / 1089728640.0,
            -284899.0 / 916090560000.0,
            -1437422989.0 / 39914798571648000.0,
            -11443284649.0 / 2787700217702400000.0,
            -448010698133.0 / 969450627708186624000.0,
            -123922841769367.0 / 2406000194221226803200000.0,
            -71748626112349.0 / 12602858160206426112000000.0,
        ];
        horner(h * h, &C)
    } else {
        let (s, c) = h.sin_cos();
        let h2 = h * h;
        (-s - (s - h * c) / (s * s)) / (h2 * h) - lit::<T>(2.0) * (c - h / s) / (h2 * h2)
    }
}

const ATAN_SERIES_LIMIT: f64 = 0.2;

/// The two coefficients of the quaternion logarithm `a = P v` and its derivative
/// `∂a/∂v = P I + Q v vᵀ`, for a quaternion `(w, v)` with `n = |v|`:
/// `P = atan2(n, w)/n`, `Q = (w/(w² + n²) - P)/n²`.
///
/// Uses `atan2` (not `acos w`, which loses every rotation below ~1e-8 rad) and a series in
/// `u = n/w` for small `u`. The caller rules out the full turn (`n = 0`, `w < 0`).
#[inline]
pub fn atan_terms<T: Scalar>(w: T, n: T) -> (T, T) {
    if w > T::zero() && n < lit::<T>(ATAN_SERIES_LIMIT) * w {
        // atan(u)/u and (1/(1+u²) - atan(u)/u)/u² as series in u² (sympy).
        const P: [f64; 14] = [
            1.0,
            -1.0 / 3.0,
            1.0 / 5.0,
            -1.0 / 7.0,
            1.0 / 9.0,
            -1.0 / 11.0,
            1.0 / 13.0,
            -1.0 / 15.0,
            1.0 / 17.0,
            -1.0 / 19.0,
            1.0 / 21.0,
            -1.0 / 23.0,
            1.0 / 25.0,
            -1.0 / 27.0,
        ];
        const Q: [f64; 14] = [
            -2.0 / 3.0,
            4.0 / 5.0,
            -6.0 / 7.0,
            8.0 / 9.0,
            -10.0 / 11.0,
            12.0 / 13.0,
            -14.0 / 15.0,
            16.0 / 17.0,
            -18.0 / 19.0,
            20.0 / 21.0,
            -22.0 / 23.0,
            24.0 / 25.0,
            -26.0 / 27.0,
            28.0 / 29.0,
        ];
        let u = n / w;
        let u2 = u * u;
        (horner(u2, &P) / w, horner(u2, &Q) / (w * w * w))
    } else {
        let p = n.atan2(w) / n;
        (p, (w / (w * w + n * n) - p) / (n * n))
    }
}

/// `R = (∂Q/∂n)/n` for [`atan_terms`]' `Q` (with `∂P/∂v = Q v`, `∂Q/∂v = R v` and
/// `∂Q/∂w = 2/(w² + n²)²`): the second derivative of the quaternion logarithm, which the
/// dual-number logarithm of a dual quaternion needs for its Jacobian (`cdts-dq`).
#[inline]
pub fn atan_terms_d1<T: Scalar>(w: T, n: T) -> T {
    if w > T::zero() && n < lit::<T>(ATAN_SERIES_LIMIT) * w {
        // Σ 2k Q_k u^(2k-2) / w⁵ with the Q_k of atan_terms.
        const R: [f64; 13] = [
            8.0 / 5.0,
            -24.0 / 7.0,
            48.0 / 9.0,
            -80.0 / 11.0,
            120.0 / 13.0,
            -168.0 / 15.0,
            224.0 / 17.0,
            -288.0 / 19.0,
            360.0 / 21.0,
            -440.0 / 23.0,
            528.0 / 25.0,
            -624.0 / 27.0,
            728.0 / 29.0,
        ];
        let u = n / w;
        let w2 = w * w;
        horner(u * u, &R) / (w2 * w2 * w)
    } else {
        let s = w * w + n * n;
        let (_, q) = atan_terms(w, n);
        (lit::<T>(-2.0) * w / (s * s) - lit::<T>(3.0) * q) / (n * n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each function is continuous across its switch point and matches the direct formula
    /// evaluated in a regime where the direct formula is accurate.
    #[test]
    fn series_match_direct_formulas_at_the_switch() {
        for &a in &[0.4999999999, 0.5, 0.5000000001, 0.3, 0.45] {
            let (s, c) = f64::sin_cos(a);
            let direct_sinc = s / a;
            let direct_d1 = (a * c - s) / a.powi(3);
            let direct_d2 = (3.0 * s - 3.0 * a * c - a * a * s) / a.powi(5);
            let direct_cot = (1.0 - a * c / s) / (a * a);
            let direct_cot_d1 = (a / (s * s) - c / s) / a.powi(3) - 2.0 * (1.0 - a * c / s) / a.powi(4);
            assert!((sinc(a) - direct_sinc).abs() < 1e-15);
            assert!((sinc_d1(a) - direct_d1).abs() < 1e-14);
            assert!((sinc_d2(a) - direct_d2).abs() < 1e-13);
            assert!((cot_term(a) - direct_cot).abs() < 1e-14);
            assert!((cot_term_d1(a) - direct_cot_d1).abs() < 1e-12);
            let direct_sec = (c - a / s) / (a * a);
            let direct_sec_d1 = (-s - (s - a * c) / (s * s)) / a.powi(3) - 2.0 * (c - a / s) / a.powi(4);
            assert!((secant_term(a) - direct_sec).abs() < 1e-14);
            assert!((secant_term_d1(a) - direct_sec_d1).abs() < 1e-11, "{a}");
        }
        for &u in &[0.1, 0.19999999, 0.2, 0.2000001] {
            let (w, n): (f64, f64) = (0.8, 0.8 * u);
            let p = n.atan2(w) / n;
            let q = (w / (w * w + n * n) - p) / (n * n);
            let (ps, qs) = atan_terms(w, n);
            assert!((ps - p).abs() < 1e-15);
            assert!((qs - q).abs() < 1e-12, "{qs} {q}");
            let s = w * w + n * n;
            let r = (-2.0 * w / (s * s) - 3.0 * q) / (n * n);
            assert!((atan_terms_d1(w, n) - r).abs() < 1e-9 * r.abs(), "{} {r}", atan_terms_d1(w, n));
        }
    }

    #[test]
    fn limits_at_zero() {
        assert_eq!(sinc(0.0), 1.0);
        assert_eq!(sinc_d1(0.0), -1.0 / 3.0);
        assert_eq!(sinc_d2(0.0), 1.0 / 15.0);
        assert_eq!(cot_term(0.0), 1.0 / 3.0);
        assert_eq!(atan_terms(1.0, 0.0), (1.0, -2.0 / 3.0));
    }
}
