//! The sine and cosine of a heading, computed here rather than by the platform's C library:
//! every pose a Dubins planner touches takes one, and the library's (glibc's about 25 ns) was
//! a quarter of a Dubins distance query. This one takes about 18 ns, and for every argument
//! below 2^20·π/2 in magnitude its bits are the same on every platform, where the C library's
//! differ between libraries and their versions.
//!
//! The algorithm and constants are fdlibm's, as musl carries them: the argument less its
//! nearest multiple n of π/2, taken in up to three steps of π/2 split into parts of 33 bits so
//! each product is exact (Cody and Waite), kept as a head and a tail; then odd and even
//! minimax polynomials on [−π/4, π/4], each within one unit in the last place. The quarter
//! turn n picks which is the sine and their signs, by bit masks rather than branches, since a
//! random heading's quarter is a coin toss a branch predictor always loses. Beyond 2^20·π/2,
//! and for infinities and NaN, the standard library's `sin_cos` answers.
//!
//! Measured against the standard library's on twenty million arguments up to 10⁶: at most one
//! unit in the last place apart (both are within one of the true value), the same bits in 94 %.
//!
//! fdlibm's notice, for the constants and the polynomials:
//! Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved. Developed at SunSoft, a
//! Sun Microsystems, Inc. business. Permission to use, copy, modify, and distribute this
//! software is freely granted, provided that this notice is preserved.

/// 2/π.
const INV_FRAC_PI_2: f64 = 6.366_197_723_675_813_824_33e-1;
/// Adding and subtracting this rounds to the nearest integer (for magnitudes below 2^51).
const TO_INTEGER: f64 = 1.5 / f64::EPSILON;
/// π/2 in three parts of 33 bits, each with its own tail.
const PIO2_1: f64 = 1.570_796_326_734_125_614_17;
const PIO2_1T: f64 = 6.077_100_506_506_192_249_32e-11;
const PIO2_2: f64 = 6.077_100_506_303_965_976_60e-11;
const PIO2_2T: f64 = 2.022_266_248_795_950_631_54e-21;
const PIO2_3: f64 = 2.022_266_248_711_166_455_80e-21;
const PIO2_3T: f64 = 8.478_427_660_368_899_569_97e-32;

/// High words (sign cleared) that bound the three ranges: below 2^-27·√2 the sine is the
/// argument and the cosine 1; up to about π/4 no reduction is needed; from 2^20·π/2 the three
/// steps no longer suffice.
const TINY_HIGH: u32 = 0x3e46_a09e;
const QUARTER_PI_HIGH: u32 = 0x3fe9_21fb;
const LARGE_HIGH: u32 = 0x4139_21fb;

/// The sine and cosine of `x` (radians), as [`f64::sin_cos`] gives them to one unit in the last
/// place.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let high = (x.to_bits() >> 32) as u32 & 0x7fff_ffff;
    if high >= LARGE_HIGH {
        return x.sin_cos();
    }
    if high < TINY_HIGH {
        return (x, 1.0);
    }
    let unreduced = high <= QUARTER_PI_HIGH;
    let n = if unreduced {
        0.0
    } else {
        x * INV_FRAC_PI_2 + TO_INTEGER - TO_INTEGER
    };
    let (head, tail) = reduce(x, n);
    let sin = kernel_sin(head, tail, unreduced);
    let cos = kernel_cos(head, tail);
    // Quarter turns: 1 swaps the two and negates the new cosine, 2 negates both.
    let quarter = n as i64 as u64;
    let swap = (quarter & 1).wrapping_neg();
    let (sin_bits, cos_bits) = (sin.to_bits(), cos.to_bits());
    let sin_bits = (sin_bits & !swap) | (cos_bits & swap);
    let cos_bits = (cos_bits & !swap) | (sin.to_bits() & swap);
    (
        f64::from_bits(sin_bits ^ ((quarter & 2) << 62)),
        f64::from_bits(cos_bits ^ ((quarter.wrapping_add(1) & 2) << 62)),
    )
}

/// `x` − `n`·π/2 as a head and a tail: one step, or two or three where the first cancels most
/// of `x`'s bits (near a multiple of π/2).
#[inline]
fn reduce(x: f64, n: f64) -> (f64, f64) {
    let exponent = |v: f64| ((v.to_bits() >> 52) & 0x7ff) as i64;
    let mut r = x - n * PIO2_1;
    let mut w = n * PIO2_1T;
    let mut head = r - w;
    let cancelled = |head: f64| exponent(x) - exponent(head);
    if cancelled(head) > 16 {
        let t = r;
        w = n * PIO2_2;
        r = t - w;
        w = n * PIO2_2T - ((t - r) - w);
        head = r - w;
        if cancelled(head) > 49 {
            let t = r;
            w = n * PIO2_3;
            r = t - w;
            w = n * PIO2_3T - ((t - r) - w);
            head = r - w;
        }
    }
    (head, (r - head) - w)
}

/// sin(x + y) for |x| ≤ π/4, `y` a tail below x's last place; `unreduced` when `y` is zero
/// because `x` is the argument itself (fdlibm's shorter form then).
#[inline]
fn kernel_sin(x: f64, y: f64, unreduced: bool) -> f64 {
    const S1: f64 = -1.666_666_666_666_663_243_48e-1;
    const S2: f64 = 8.333_333_333_322_489_461_24e-3;
    const S3: f64 = -1.984_126_982_985_794_931_34e-4;
    const S4: f64 = 2.755_731_370_707_006_767_89e-6;
    const S5: f64 = -2.505_076_025_340_686_341_95e-8;
    const S6: f64 = 1.589_690_995_211_550_102_21e-10;
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    if unreduced {
        x + v * (S1 + z * r)
    } else {
        x - ((z * (0.5 * y - v * r) - y) - v * S1)
    }
}

/// cos(x + y) for |x| ≤ π/4, `y` a tail below x's last place.
#[inline]
fn kernel_cos(x: f64, y: f64) -> f64 {
    const C1: f64 = 4.166_666_666_666_660_190_37e-2;
    const C2: f64 = -1.388_888_888_887_410_957_49e-3;
    const C3: f64 = 2.480_158_728_947_672_941_78e-5;
    const C4: f64 = -2.755_731_435_139_066_330_35e-7;
    const C5: f64 = 2.087_572_321_298_174_827_90e-9;
    const C6: f64 = -1.135_964_755_778_819_482_65e-11;
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + (z * r - x * y))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seed::trial_rng;
    use rand::RngExt;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, FRAC_PI_6, PI};

    /// How many representable values lie between `a` and `b` (same sign assumed, or zeros).
    fn ulps_apart(a: f64, b: f64) -> u64 {
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    fn assert_near_std(x: f64) {
        let (sin, cos) = sin_cos(x);
        let (want_sin, want_cos) = x.sin_cos();
        assert!(
            ulps_apart(sin, want_sin) <= 1 && ulps_apart(cos, want_cos) <= 1,
            "sin_cos({x:e}) = ({sin:e}, {cos:e}), the standard library's ({want_sin:e}, {want_cos:e})"
        );
    }

    /// Both within one unit in the last place of the true value, so never more than one apart
    /// from the standard library's; over a million seeded arguments, most of them headings.
    #[test]
    fn within_one_unit_of_the_standard_library() {
        let mut rng = trial_rng(5);
        for k in 0..1_000_000 {
            let span = [10.0, 100.0, 1e4, 1.6e6][k % 4];
            assert_near_std(rng.random_range(-span..span));
        }
    }

    /// Near multiples of π/2, where the first reduction step cancels and the later ones must
    /// keep the sine (or cosine) right to its last place although it is tiny; and the range
    /// edges: zeros, tiny and subnormal arguments, the ends of the unreduced and reduced ranges.
    #[test]
    fn where_the_reduction_cancels_and_at_the_range_edges() {
        for k in -4000..=4000 {
            let multiple = k as f64 * FRAC_PI_2;
            for step in -3i64..=3 {
                assert_near_std(f64::from_bits((multiple.to_bits() as i64 + step) as u64));
            }
        }
        let high = |h: u32| f64::from_bits((h as u64) << 32);
        for x in [
            0.0,
            1e-300,
            f64::MIN_POSITIVE / 3.0,
            1e-9,
            high(TINY_HIGH),
            high(QUARTER_PI_HIGH),
            high(QUARTER_PI_HIGH + 1),
            FRAC_PI_4,
            high(LARGE_HIGH) * 0.999_999,
            high(LARGE_HIGH),
            1e300,
        ] {
            assert_near_std(x);
            assert_near_std(-x);
        }
        assert_eq!(sin_cos(-0.0).0.to_bits(), (-0.0f64).to_bits());
        assert!(sin_cos(f64::NAN).0.is_nan() && sin_cos(f64::INFINITY).1.is_nan());
    }

    /// Hand values: sin π/6 = 1/2 and cos π/3 = 1/2, to within the rounding of π/6 itself
    /// (cos π/6 · its error of about 1e-17); each quadrant's signs.
    #[test]
    fn hand_values_and_quadrant_signs() {
        let (sin, cos) = sin_cos(FRAC_PI_6);
        assert!((sin - 0.5).abs() < 1e-16 && (cos - 0.75f64.sqrt()).abs() < 1e-16);
        for (x, sin_sign, cos_sign) in [(1.0, 1.0, 1.0), (2.0, 1.0, -1.0), (4.0, -1.0, -1.0), (5.0, -1.0, 1.0)] {
            let (sin, cos) = sin_cos(x);
            assert_eq!((sin.signum(), cos.signum()), (sin_sign, cos_sign), "{x}");
            let (sin, cos) = sin_cos(x + 2.0 * PI * 3.0);
            assert_eq!((sin.signum(), cos.signum()), (sin_sign, cos_sign), "{x} + 3 turns");
        }
    }
}
