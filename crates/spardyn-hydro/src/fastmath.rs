//! Branch-free `exp`, `sin_cos`, `cos` and `mul_add` for the irregular sea's per-component
//! loops.
//!
//! The standard library's `exp` and `sin_cos` are calls into libm, which keep a loop over a sea
//! state's components scalar. These are the textbook reductions written with additions,
//! multiplications and selects only, so that the compiler can vectorize the loops calling them:
//!
//! - `exp(x) = 2^n e^r`, `n = round(x / ln 2)`, `r = x - n ln 2` (two-part `ln 2`, Cody-Waite),
//!   `|r| <= ln(2)/2`, `e^r` by its Taylor polynomial to `r^14` (truncation below 3e-18
//!   relative), `2^n` assembled in the exponent bits. Below `x = -708` the result is 0 (the true
//!   value is below 3e-308: subnormals are flushed).
//! - `sin_cos(x)`: `q = round(2 x / pi)`, `r = x - q pi/2` (two-part `pi/2` of fdlibm: the
//!   product with the 33-bit head is exact for `|q| < 2^20`, and beyond that the reduction's
//!   error stays at the rounding level of `x` itself), `sin r`, `cos r` by their Taylor
//!   polynomials to `r^17` and `r^18` on `|r| <= pi/4` (truncation below 1e-16), the quadrant
//!   `q mod 4` choosing the swap and the signs.
//!
//! - `cos(x)` alone (the surface elevation's): `q = round(x / pi)`, `r = x - q pi` (the same
//!   split, doubled), `cos r` by its Taylor polynomial to `r^20` on `|r| <= pi/2` (truncation
//!   below 2e-17), the sign `(-1)^q` from the low bit of the rounded `q`: one polynomial and no
//!   quadrant selects.
//!
//! Rounding to the nearest integer uses the `1.5 * 2^52` trick (exact for `|v| < 2^51`). The
//! accuracy is a few ulp, checked against the standard library in the tests.

/// `1.5 * 2^52`: adding and subtracting it rounds a double with `|v| < 2^51` to an integer.
const ROUNDER: f64 = 6_755_399_441_055_744.0;
// fdlibm's split constants: the heads have trailing zero bits, so `n * head` is exact.
const LN2_HI: f64 = f64::from_bits(0x3FE6_2E42_FEE0_0000);
const LN2_LO: f64 = f64::from_bits(0x3DEA_39EF_3579_3C76);
const PIO2_HI: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
const PIO2_LO: f64 = f64::from_bits(0x3DD0_B461_1A62_6331);

#[inline(always)]
fn round(v: f64) -> f64 {
    (v + ROUNDER) - ROUNDER
}

/// `a b + c`: one fused multiply-add where the build enables FMA (`-C target-feature=+fma`, or
/// a `-C target-cpu` that has it), else a multiplication and an addition (`f64::mul_add`
/// without FMA is a libm call).
#[inline(always)]
pub(crate) fn mul_add(a: f64, b: f64, c: f64) -> f64 {
    if cfg!(target_feature = "fma") {
        a.mul_add(b, c)
    } else {
        a * b + c
    }
}

/// `e^x` (module docs).
#[inline(always)]
pub(crate) fn exp(x: f64) -> f64 {
    let clamped = x.clamp(-708.0, 709.0);
    let shifted = clamped * std::f64::consts::LOG2_E + ROUNDER;
    let n = shifted - ROUNDER;
    let r = (clamped - n * LN2_HI) - n * LN2_LO;
    // Horner on the Taylor coefficients 1/j!, j = 14 down to 0.
    let mut p = 1.0 / 87_178_291_200.0;
    for inverse_factorial in [
        1.0 / 6_227_020_800.0,
        1.0 / 479_001_600.0,
        1.0 / 39_916_800.0,
        1.0 / 3_628_800.0,
        1.0 / 362_880.0,
        1.0 / 40_320.0,
        1.0 / 5_040.0,
        1.0 / 720.0,
        1.0 / 120.0,
        1.0 / 24.0,
        1.0 / 6.0,
        0.5,
        1.0,
        1.0,
    ] {
        p = p * r + inverse_factorial;
    }
    // The low bits of `shifted` hold n (two's complement): 2^n from the exponent field.
    let n_bits = shifted.to_bits().wrapping_sub(ROUNDER.to_bits());
    let scale = f64::from_bits(n_bits.wrapping_add(1023) << 52);
    if x < -708.0 { 0.0 } else { p * scale }
}

/// `(sin x, cos x)` (module docs).
#[inline(always)]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    let q = round(x * std::f64::consts::FRAC_2_PI);
    let r = (x - q * PIO2_HI) - q * PIO2_LO;
    let r2 = r * r;
    // sin r = r (1 - r^2/3! + r^4/5! - ... + r^16/17!), cos r from `cos_series`.
    let mut s = 1.0 / 355_687_428_096_000.0;
    for c in [
        -1.0 / 1_307_674_368_000.0,
        1.0 / 6_227_020_800.0,
        -1.0 / 39_916_800.0,
        1.0 / 362_880.0,
        -1.0 / 5_040.0,
        1.0 / 120.0,
        -1.0 / 6.0,
        1.0,
    ] {
        s = s * r2 + c;
    }
    let s = s * r;
    let c = cos_series::<10>(r2);
    // q mod 4 as one of -2, -1, 0, 1, 2 (q - 4 round(q/4)); -2 and 2 are the same quadrant.
    let quadrant = q - 4.0 * round(0.25 * q);
    let odd = quadrant.abs() == 1.0;
    let half_turn = quadrant.abs() == 2.0;
    let (sin, cos) = if odd { (c, s) } else { (s, c) };
    let sin = if half_turn || quadrant == -1.0 {
        -sin
    } else {
        sin
    };
    let cos = if half_turn || quadrant == 1.0 {
        -cos
    } else {
        cos
    };
    (sin, cos)
}

/// Taylor coefficients of `cos r` in `r^2`, from `r^20/20!` down to 1.
const COS_COEFFICIENTS: [f64; 11] = [
    1.0 / 2_432_902_008_176_640_000.0,
    -1.0 / 6_402_373_705_728_000.0,
    1.0 / 20_922_789_888_000.0,
    -1.0 / 87_178_291_200.0,
    1.0 / 479_001_600.0,
    -1.0 / 3_628_800.0,
    1.0 / 40_320.0,
    -1.0 / 720.0,
    1.0 / 24.0,
    -0.5,
    1.0,
];

/// `cos r` from `r2 = r^2` by Horner on the last `TERMS` of [`COS_COEFFICIENTS`]: 11 (to
/// `r^20`) for `|r| <= pi/2` ([`cos`]), 10 (to `r^18`) for `|r| <= pi/4` ([`sin_cos`]), each
/// to rounding.
#[inline(always)]
fn cos_series<const TERMS: usize>(r2: f64) -> f64 {
    let coefficients = &COS_COEFFICIENTS[COS_COEFFICIENTS.len() - TERMS..];
    coefficients[1..]
        .iter()
        .fold(coefficients[0], |c, &k| c * r2 + k)
}

/// `cos x` (module docs).
#[inline(always)]
pub(crate) fn cos(x: f64) -> f64 {
    let shifted = x * std::f64::consts::FRAC_1_PI + ROUNDER;
    let q = shifted - ROUNDER;
    let r = (x - q * (2.0 * PIO2_HI)) - q * (2.0 * PIO2_LO);
    let r2 = r * r;
    let c = cos_series::<11>(r2);
    // The low bit of `shifted` is that of q (two's complement): odd q flips the sign.
    f64::from_bits(c.to_bits() ^ (shifted.to_bits() << 63))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exp_matches_the_standard_library_to_a_few_ulp() {
        let mut worst: f64 = 0.0;
        for i in 0..200_001 {
            let x = -740.0 + 745.0 * f64::from(i) / 200_000.0;
            let reference = x.exp();
            let value = exp(x);
            if reference > 1e-300 {
                worst = worst.max(((value - reference) / reference).abs());
            } else {
                assert!(value <= 1e-300, "x {x}: {value}");
            }
        }
        assert!(
            worst <= 4.0 * f64::EPSILON,
            "worst relative error {worst:e}"
        );
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(exp(-1.0e6), 0.0);
        assert!(exp(f64::NEG_INFINITY) == 0.0);
    }

    #[test]
    fn cos_matches_the_standard_library_over_every_half_turn_and_large_phases() {
        let mut worst: f64 = 0.0;
        for i in 0..400_001 {
            let x = -1.0e5 + 2.0e5 * (f64::from(i) / 400_000.0).powi(3);
            let tolerance = 4.0 * f64::EPSILON * (1.0 + x.abs() * f64::EPSILON * 4.0);
            worst = worst.max((cos(x) - x.cos()).abs() / tolerance);
        }
        assert!(worst <= 1.0, "worst error {worst} of the tolerance");
        for k in -8..=8 {
            let x = f64::from(k) * std::f64::consts::FRAC_PI_2;
            assert!((cos(x) - x.cos()).abs() < 1e-15, "{k}");
        }
    }

    #[test]
    fn sin_cos_matches_the_standard_library_over_every_quadrant_and_large_phases() {
        let mut worst: f64 = 0.0;
        for i in 0..400_001 {
            // Up to 1e5 rad: omega t of a three-hour record at 9 rad/s.
            let x = -1.0e5 + 2.0e5 * (f64::from(i) / 400_000.0).powi(3);
            let (s, c) = sin_cos(x);
            let (rs, rc) = x.sin_cos();
            // Absolute error, relative to the rounding of x itself near large phases.
            let tolerance = 4.0 * f64::EPSILON * (1.0 + x.abs() * f64::EPSILON * 4.0);
            worst = worst.max((s - rs).abs().max((c - rc).abs()) / tolerance);
        }
        assert!(worst <= 1.0, "worst error {worst} of the tolerance");
        for k in -8..=8 {
            let x = f64::from(k) * std::f64::consts::FRAC_PI_2;
            let (s, c) = sin_cos(x);
            assert!(
                (s - x.sin()).abs() < 1e-15 && (c - x.cos()).abs() < 1e-15,
                "{k}"
            );
        }
    }
}
