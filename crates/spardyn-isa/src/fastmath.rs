//! Branch-free `exp`, `sin_cos` and `cos` for the loops over wave components and strips.
//!
//! The standard library's `exp` and `sin_cos` are calls into libm, which keep a loop over a sea
//! state's components scalar. These are the textbook reductions written with additions,
//! multiplications and selects only, so that the compiler can vectorize the loops calling them,
//! generic over the [`MulAdd`] of their polynomials (fused in the AVX2 and FMA build,
//! [`crate::multiversion!`]):
//!
//! - `exp(x) = 2^n e^r`, `n = round(x / ln 2)`, `r = x - n ln 2` (two-part `ln 2`, Cody-Waite),
//!   `|r| <= ln(2)/2`, `e^r` by its Taylor polynomial to `r^13` (truncation below 5e-18
//!   relative), `2^n` assembled in the exponent bits. Below `x = -708` the result is 0 (the true
//!   value is below 3e-308: subnormals are flushed).
//! - `sin_cos(x)`: `q = round(2 x / pi)`, `r = x - q pi/2` (two-part `pi/2` of fdlibm: the
//!   product with the 33-bit head is exact for `|q| < 2^20`, and beyond that the reduction's
//!   error stays at the rounding level of `x` itself), `sin r`, `cos r` by fdlibm's minimax
//!   polynomials of degrees 13 and 14 on `|r| <= pi/4` (below `2^-58` relative), the quadrant
//!   `q mod 4` choosing the swap and the signs.
//! - `cos(x)` alone (the surface elevation's): `q = round(x / pi)`, `r = x - q pi` (the same
//!   split, doubled), `cos r` by a Chebyshev fit of degree 16 on `|r| <= pi/2` (4e-18 from
//!   `cos r`), the sign `(-1)^q` from the low bit of the rounded `q`: one polynomial and no
//!   quadrant selects.
//!
//! Rounding to the nearest integer uses the `1.5 * 2^52` trick (exact for `|v| < 2^51`). The
//! accuracy is a few ulp, checked against the standard library in the tests, with either
//! multiply-add.

/// `1.5 * 2^52`: adding and subtracting it rounds a double with `|v| < 2^51` to an integer.
const ROUNDER: f64 = 6_755_399_441_055_744.0;
// fdlibm's split constants: the heads have trailing zero bits, so `n * head` is exact.
const LN2_HI: f64 = f64::from_bits(0x3FE6_2E42_FEE0_0000);
const LN2_LO: f64 = f64::from_bits(0x3DEA_39EF_3579_3C76);
const PIO2_HI: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
const PIO2_LO: f64 = f64::from_bits(0x3DD0_B461_1A62_6331);

use crate::MulAdd;

#[inline(always)]
fn round(v: f64) -> f64 {
    (v + ROUNDER) - ROUNDER
}

/// Taylor coefficients of `e^r`, `1/j!` for j = 0 to 13.
const EXP_TAYLOR: [f64; 14] = [
    1.0,
    1.0,
    0.5,
    1.0 / 6.0,
    1.0 / 24.0,
    1.0 / 120.0,
    1.0 / 720.0,
    1.0 / 5_040.0,
    1.0 / 40_320.0,
    1.0 / 362_880.0,
    1.0 / 3_628_800.0,
    1.0 / 39_916_800.0,
    1.0 / 479_001_600.0,
    1.0 / 6_227_020_800.0,
];

/// `e^x` (module docs).
#[inline(always)]
pub fn exp<M: MulAdd>(x: f64) -> f64 {
    let clamped = x.clamp(-708.0, 709.0);
    let shifted = clamped * std::f64::consts::LOG2_E + ROUNDER;
    let n = shifted - ROUNDER;
    let r = (clamped - n * LN2_HI) - n * LN2_LO;
    let p = polynomial::<M, 14>(&EXP_TAYLOR, r);
    // The low bits of `shifted` hold n (two's complement): 2^n from the exponent field.
    let n_bits = shifted.to_bits().wrapping_sub(ROUNDER.to_bits());
    let scale = f64::from_bits(n_bits.wrapping_add(1023) << 52);
    if x < -708.0 { 0.0 } else { p * scale }
}

/// fdlibm's minimax coefficients of `sin r = r + r^3 (S1 + S2 r^2 + ... + S6 r^10)` and
/// `cos r = 1 - r^2/2 + r^4 (C1 + C2 r^2 + ... + C6 r^10)` on `|r| <= pi/4` (FreeBSD msun
/// `k_sin.c`, `k_cos.c`: relative error below `2^-58`).
const SIN_COEFFICIENTS: [f64; 6] = [
    f64::from_bits(0xBFC5_5555_5555_5549), // -1.66666666666666324348e-01
    f64::from_bits(0x3F81_1111_1110_F8A6), // 8.33333333332248946124e-03
    f64::from_bits(0xBF2A_01A0_19C1_61D5), // -1.98412698298579493134e-04
    f64::from_bits(0x3EC7_1DE3_57B1_FE7D), // 2.75573137070700676789e-06
    f64::from_bits(0xBE5A_E5E6_8A2B_9CEB), // -2.50507602534068634195e-08
    f64::from_bits(0x3DE5_D93A_5ACF_D57C), // 1.58969099521155010221e-10
];
const COS_COEFFICIENTS: [f64; 6] = [
    f64::from_bits(0x3FA5_5555_5555_554C), // 4.16666666666666019037e-02
    f64::from_bits(0xBF56_C16C_16C1_5177), // -1.38888888888741095749e-03
    f64::from_bits(0x3EFA_01A0_19CB_1590), // 2.48015872894767294178e-05
    f64::from_bits(0xBE92_7E4F_809C_52AD), // -2.75573143513906633035e-07
    f64::from_bits(0x3E21_EE9E_BDB4_B1C4), // 2.08757232129817482790e-09
    f64::from_bits(0xBDA8_FAE9_BE88_38D4), // -1.13596475577881948265e-11
];

/// `c[0] + c[1] z + ... + c[n-1] z^(n-1)` by Horner.
#[inline(always)]
fn polynomial<M: MulAdd, const N: usize>(coefficients: &[f64; N], z: f64) -> f64 {
    let mut p = coefficients[N - 1];
    for &c in coefficients[..N - 1].iter().rev() {
        p = M::mul_add(p, z, c);
    }
    p
}

/// `(sin x, cos x)` (module docs).
#[inline(always)]
pub fn sin_cos<M: MulAdd>(x: f64) -> (f64, f64) {
    let q = round(x * std::f64::consts::FRAC_2_PI);
    let r = (x - q * PIO2_HI) - q * PIO2_LO;
    let z = r * r;
    let s = M::mul_add(r * z, polynomial::<M, 6>(&SIN_COEFFICIENTS, z), r);
    // fdlibm's `cos r = w + (((1 - w) - z/2) + z^2 p)`, `w = 1 - z/2`: the parenthesis
    // restores the rounding error of `w`.
    let half = 0.5 * z;
    let w = 1.0 - half;
    let c = w + M::mul_add(
        z * z,
        polynomial::<M, 6>(&COS_COEFFICIENTS, z),
        (1.0 - w) - half,
    );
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

/// Coefficients of `cos r` in `r^2` on `|r| <= pi/2`, from the constant up: the Chebyshev fit
/// of degree 8 in `r^2` (`mpmath.chebyfit` of `cos(sqrt(u))` on `[0, pi^2/4]`, 50 digits,
/// rounded to doubles), 3.9e-18 from `cos r`, against 11 Taylor terms (to `r^20`) for the same
/// accuracy.
const COS_CHEBYSHEV: [f64; 9] = [
    1.0,
    -0.4999999999999997,
    0.04166666666666388,
    -0.001388888888877299,
    2.4801587277414926e-05,
    -2.755731639102575e-07,
    2.0876561839933163e-09,
    -1.1462901901757276e-11,
    4.608977003001797e-14,
];

/// `c[0] + c[1] z + ... + c[8] z^8` by Estrin's scheme: pairs, then pairs of pairs in `z^2`,
/// `z^4` and `z^8`, a chain of five operations where Horner's is nine (a scalar `cos` is
/// waited on: the waterline's secant).
#[inline(always)]
fn estrin9<M: MulAdd>(c: &[f64; 9], z: f64) -> f64 {
    let z2 = z * z;
    let z4 = z2 * z2;
    let low = M::mul_add(M::mul_add(c[3], z, c[2]), z2, M::mul_add(c[1], z, c[0]));
    let high = M::mul_add(M::mul_add(c[7], z, c[6]), z2, M::mul_add(c[5], z, c[4]));
    M::mul_add(c[8], z4 * z4, M::mul_add(high, z4, low))
}

/// `cos x` (module docs).
#[inline(always)]
pub fn cos<M: MulAdd>(x: f64) -> f64 {
    let shifted = x * std::f64::consts::FRAC_1_PI + ROUNDER;
    let q = shifted - ROUNDER;
    let r = (x - q * (2.0 * PIO2_HI)) - q * (2.0 * PIO2_LO);
    let c = estrin9::<M>(&COS_CHEBYSHEV, r * r);
    // The low bit of `shifted` is that of q (two's complement): odd q flips the sign.
    f64::from_bits(c.to_bits() ^ (shifted.to_bits() << 63))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Fused, Separate};

    /// Each test runs with both multiply-adds (the fused one is `f64::mul_add`, exact on any
    /// processor, a libm call where the instruction is missing).
    fn exp_within_a_few_ulp<M: MulAdd>() {
        let mut worst: f64 = 0.0;
        for i in 0..200_001 {
            let x = -740.0 + 745.0 * f64::from(i) / 200_000.0;
            let reference = x.exp();
            let value = exp::<M>(x);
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
        assert_eq!(exp::<M>(0.0), 1.0);
        assert_eq!(exp::<M>(-1.0e6), 0.0);
        assert!(exp::<M>(f64::NEG_INFINITY) == 0.0);
    }

    #[test]
    fn exp_matches_the_standard_library_to_a_few_ulp() {
        exp_within_a_few_ulp::<Separate>();
        exp_within_a_few_ulp::<Fused>();
    }

    /// Up to 1e5 rad (omega t of a three-hour record at 9 rad/s), cubically spaced; the
    /// tolerance is absolute, relative to the rounding of x itself near large phases.
    fn phases() -> impl Iterator<Item = (f64, f64)> {
        (0..400_001).map(|i| {
            let x = -1.0e5 + 2.0e5 * (f64::from(i) / 400_000.0).powi(3);
            (x, 4.0 * f64::EPSILON * (1.0 + x.abs() * f64::EPSILON * 4.0))
        })
    }

    fn cos_within_a_few_ulp<M: MulAdd>() {
        let worst = phases().fold(0.0_f64, |worst, (x, tolerance)| {
            worst.max((cos::<M>(x) - x.cos()).abs() / tolerance)
        });
        assert!(worst <= 1.0, "worst error {worst} of the tolerance");
        for k in -8..=8 {
            let x = f64::from(k) * std::f64::consts::FRAC_PI_2;
            assert!((cos::<M>(x) - x.cos()).abs() < 1e-15, "{k}");
        }
    }

    #[test]
    fn cos_matches_the_standard_library_over_every_half_turn_and_large_phases() {
        cos_within_a_few_ulp::<Separate>();
        cos_within_a_few_ulp::<Fused>();
    }

    fn sin_cos_within_a_few_ulp<M: MulAdd>() {
        let worst = phases().fold(0.0_f64, |worst, (x, tolerance)| {
            let (s, c) = sin_cos::<M>(x);
            let (rs, rc) = x.sin_cos();
            worst.max((s - rs).abs().max((c - rc).abs()) / tolerance)
        });
        assert!(worst <= 1.0, "worst error {worst} of the tolerance");
        for k in -8..=8 {
            let x = f64::from(k) * std::f64::consts::FRAC_PI_2;
            let (s, c) = sin_cos::<M>(x);
            assert!(
                (s - x.sin()).abs() < 1e-15 && (c - x.cos()).abs() < 1e-15,
                "{k}"
            );
        }
    }

    #[test]
    fn sin_cos_matches_the_standard_library_over_every_quadrant_and_large_phases() {
        sin_cos_within_a_few_ulp::<Separate>();
        sin_cos_within_a_few_ulp::<Fused>();
    }

    #[test]
    fn the_minimax_coefficients_are_fdlibms_decimals() {
        let decimals = [
            -1.666_666_666_666_663_2e-1,
            8.333_333_333_322_49e-3,
            -1.984_126_982_985_795e-4,
            2.755_731_370_707_007e-6,
            -2.505_076_025_340_686_3e-8,
            1.589_690_995_211_55e-10,
            4.166_666_666_666_66e-2,
            -1.388_888_888_887_411e-3,
            2.480_158_728_947_673e-5,
            -2.755_731_435_139_066_3e-7,
            2.087_572_321_298_175e-9,
            -1.135_964_755_778_819_5e-11,
        ];
        let words = SIN_COEFFICIENTS.iter().chain(&COS_COEFFICIENTS);
        for (word, decimal) in words.zip(decimals) {
            assert!((word - decimal).abs() <= 2e-16 * decimal.abs(), "{word:e}");
        }
    }
}
