//! A fast `sin_cos` for `f64`: the joint motors' half angles need one per joint per
//! kinematics pass, and the C library's call dominates an otherwise ~50 ns forward kinematics.
//!
//! Range reduction by `π/2` in two parts (Cody-Waite, `π/2 = P1 + P1T` with `P1` exact in 33
//! bits), then fdlibm's minimax kernels on `[-π/4, π/4]` (errors below one ulp); arguments
//! beyond `|x| > 2²⁰ π/2` fall back to the standard library.

// The constants are quoted with fdlibm's digits, so that they can be checked against its source.
#![allow(clippy::excessive_precision)]

const FRAC_2_PI: f64 = std::f64::consts::FRAC_2_PI;
/// The first 33 bits of π/2.
const P1: f64 = 1.570_796_326_734_125_614_17;
/// π/2 - P1.
const P1T: f64 = 6.077_100_506_506_192_249_32e-11;

const S1: f64 = -1.666_666_666_666_663_243_48e-01;
const S2: f64 = 8.333_333_333_322_489_461_24e-03;
const S3: f64 = -1.984_126_982_985_794_931_34e-04;
const S4: f64 = 2.755_731_370_707_006_767_89e-06;
const S5: f64 = -2.505_076_025_340_686_341_95e-08;
const S6: f64 = 1.589_690_995_211_550_102_21e-10;

const C1: f64 = 4.166_666_666_666_660_190_37e-02;
const C2: f64 = -1.388_888_888_887_410_957_49e-03;
const C3: f64 = 2.480_158_728_947_672_941_78e-05;
const C4: f64 = -2.755_731_435_139_066_330_35e-07;
const C5: f64 = 2.087_572_321_298_174_827_90e-09;
const C6: f64 = -1.135_964_755_778_819_482_65e-11;

/// Arguments at or beyond this go to the standard library (the two-part reduction holds for
/// `|x 2/π| < 2²⁰`).
const REDUCIBLE: f64 = 1_647_099.0;

/// `(sin x, cos x)` for `|x| < REDUCIBLE`, without branches: the quadrant `k` is read off the
/// mantissa of the rounding sum (`x 2/π + 1.5·2⁵²` has unit spacing, so its low bits are `k` in
/// two's complement), and the swap and signs it selects are bit masks. Branch-free lanes let the
/// compiler vectorise [`sin_cos_lanes`] (two lanes per SSE2 register).
#[inline(always)]
fn reduced_sin_cos(x: f64) -> (f64, f64) {
    const SHIFT: f64 = 6_755_399_441_055_744.0;
    let shifted = x * FRAC_2_PI + SHIFT;
    let k = shifted - SHIFT;
    let quadrant = shifted.to_bits();
    let r = (x - k * P1) - k * P1T;
    // fdlibm's __kernel_sin and __kernel_cos, operation for operation.
    let z = r * r;
    let sin_tail = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
    let sin = r + z * r * (S1 + z * sin_tail);
    let cos_tail = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    let cos = w + (((1.0 - w) - hz) + z * cos_tail);
    // Quadrant k: (sin, cos) -> (s, c), (c, -s), (-s, -c), (-c, s).
    let swap = 0u64.wrapping_sub(quadrant & 1);
    let (sin, cos) = (sin.to_bits(), cos.to_bits());
    let (s, c) = ((sin & !swap) | (cos & swap), (cos & !swap) | (sin & swap));
    let (s_sign, c_sign) = ((quadrant & 2) << 62, (quadrant.wrapping_add(1) & 2) << 62);
    (f64::from_bits(s ^ s_sign), f64::from_bits(c ^ c_sign))
}

#[inline(always)]
fn needs_library(x: f64) -> bool {
    x.is_nan() || x.abs() >= REDUCIBLE
}

/// `(sin x, cos x)`, within about one ulp of the standard library's.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if needs_library(x) {
        // Large or non-finite arguments: the library handles them (NaN in, NaN out).
        return x.sin_cos();
    }
    reduced_sin_cos(x)
}

/// [`sin_cos`] of every element, as `(sines, cosines)`: the lanes are independent and branch
/// free, so the compiler evaluates them two at a time (a kinematics pass takes all its joints'
/// half angles in one call).
#[inline(always)]
pub fn sin_cos_lanes<const N: usize>(x: &[f64; N]) -> ([f64; N], [f64; N]) {
    let (mut sin, mut cos) = ([0.0; N], [0.0; N]);
    for k in 0..N {
        (sin[k], cos[k]) = reduced_sin_cos(x[k]);
    }
    if x.iter().any(|&v| needs_library(v)) {
        for k in 0..N {
            if needs_library(x[k]) {
                (sin[k], cos[k]) = x[k].sin_cos();
            }
        }
    }
    (sin, cos)
}
