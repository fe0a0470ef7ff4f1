//! The sine and cosine of a heading and the arctangent of a direction, computed here rather
//! than by the platform's C library: every pose a Dubins planner touches takes a sine and
//! cosine, every Dubins word an arctangent, and the library's were half of a Dubins distance
//! query. Criterion medians (`cargo bench -p planner-core --bench trig`, one run): 16.5 ns for
//! [`sin_cos`] against glibc's 24.7, 22.6 ns for [`atan2`] against 29.5. Their bits are the same
//! on every platform (below 2^20·π/2 for the sine and cosine), where the C library's differ
//! between libraries and their versions.
//!
//! Both are fdlibm's algorithms, with the constants musl carries. [`sin_cos`]: the argument
//! less its nearest multiple n of π/2, taken in up to three steps of π/2 split into parts of
//! 33 bits so each product is exact (Cody and Waite), kept as a head and a tail; then odd and
//! even minimax polynomials on [−π/4, π/4], each within one unit in the last place; the
//! quarter turn n picks which is the sine and their signs. [`atan2`]: see its doc. Both are
//! written to avoid branches on the data (bit masks, selects, factors of 0 or 1), since a
//! random heading's quarter and a random direction's octant are coin tosses a branch predictor
//! always loses; the compiler still turns some selects into short branches.
//! Arguments out of range (huge, infinite, NaN, a zero vector) go to the standard library.
//!
//! Measured once against the standard library's (a throwaway program, not a test): on twenty
//! million arguments up to 10⁶ the sine
//! and cosine are at most one unit in the last place apart (both are within one of the true
//! value), the same bits in 94 %; on ten million random directions the arctangent is at most
//! one unit apart, the same bits in 79 %. The tests allow one and two units.
//!
//! fdlibm's notice, for the constants and the polynomials:
//! Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved. Developed at SunSoft, a
//! Sun Microsystems, Inc. business. Permission to use, copy, modify, and distribute this
//! software is freely granted, provided that this notice is preserved.

// The constants are written as fdlibm writes them, to be checked against it digit for digit.
#![allow(clippy::excessive_precision)]

use std::f64::consts::{FRAC_2_PI, FRAC_PI_2, FRAC_PI_4, PI};

/// Adding this rounds to the nearest integer n (for magnitudes below 2^51), held in the sum's
/// last bits as 2^51 + n; subtracting it again leaves n.
const TO_INTEGER: f64 = 1.5 / f64::EPSILON;
/// π/2 in three parts of 33 bits, each with its own tail.
const PIO2_1: f64 = 1.570_796_326_734_125_614_17;
const PIO2_1T: f64 = 6.077_100_506_506_192_249_32e-11;
const PIO2_2: f64 = 6.077_100_506_303_965_976_60e-11;
const PIO2_2T: f64 = 2.022_266_248_795_950_631_54e-21;
const PIO2_3: f64 = 2.022_266_248_711_166_455_80e-21;
const PIO2_3T: f64 = 8.478_427_660_368_899_569_97e-32;

/// High words (sign cleared) that bound the ranges: below 2^-27·√2 the sine is the argument
/// and the cosine 1; from 2^20·π/2 the three reduction steps no longer suffice.
const TINY_HIGH: u32 = 0x3e46_a09e;
const LARGE_HIGH: u32 = 0x4139_21fb;

/// The sine and cosine of `x` (radians), as [`f64::sin_cos`] gives them to one unit in the last
/// place.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let high = (x.to_bits() >> 32) as u32 & 0x7fff_ffff;
    // Both range ends in one comparison (below TINY_HIGH the difference wraps around).
    if high.wrapping_sub(TINY_HIGH) >= LARGE_HIGH - TINY_HIGH {
        return outside_range(x, high);
    }
    // The shifted value's last bits are n's, so the quarter needs no conversion.
    let shifted = x * FRAC_2_PI + TO_INTEGER;
    let n = shifted - TO_INTEGER;
    let (head, tail) = reduce(x, n);
    let sin = kernel_sin(head, tail);
    let cos = kernel_cos(head, tail);
    // Quarter turns: 1 swaps the two and negates the new cosine, 2 negates both.
    let quarter = shifted.to_bits();
    let swap = (quarter & 1).wrapping_neg();
    let (sin_bits, cos_bits) = (sin.to_bits(), cos.to_bits());
    let (sin_bits, cos_bits) = (
        (sin_bits & !swap) | (cos_bits & swap),
        (cos_bits & !swap) | (sin_bits & swap),
    );
    (
        f64::from_bits(sin_bits ^ ((quarter & 2) << 62)),
        f64::from_bits(cos_bits ^ ((quarter.wrapping_add(1) & 2) << 62)),
    )
}

/// [`sin_cos`] of a tiny argument (the argument and 1) or of one beyond the reduction's reach
/// (the standard library's).
#[cold]
fn outside_range(x: f64, high: u32) -> (f64, f64) {
    if high < TINY_HIGH {
        (x, 1.0)
    } else {
        x.sin_cos()
    }
}

/// `if condition { a } else { b }`, hinted to compile to no branch: the conditions here (which
/// octant a direction lies in) are coin tosses a branch predictor always loses.
#[inline]
fn select(condition: bool, a: f64, b: f64) -> f64 {
    std::hint::select_unpredictable(condition, a, b)
}

/// `x` − `n`·π/2 as a head and a tail: one step, or two or three where the first cancels most
/// of `x`'s bits (near a multiple of π/2).
#[inline]
fn reduce(x: f64, n: f64) -> (f64, f64) {
    let exponent = |v: f64| ((v.to_bits() >> 52) & 0x7ff) as i64;
    let cancelled = |head: f64| exponent(x) - exponent(head);
    let (r, w) = (x - n * PIO2_1, n * PIO2_1T);
    let mut step = (r, w, r - w);
    if cancelled(step.2) > 16 {
        step = refine(step.0, n, PIO2_2, PIO2_2T);
        if cancelled(step.2) > 49 {
            step = refine(step.0, n, PIO2_3, PIO2_3T);
        }
    }
    let (r, w, head) = step;
    (head, (r - head) - w)
}

/// One more reduction step: `r` less `n` times the next part of π/2 (`part`, with its tail),
/// as the new remainder, the amount still to subtract, and their difference, the new head.
fn refine(r: f64, n: f64, part: f64, part_tail: f64) -> (f64, f64, f64) {
    let w = n * part;
    let next = r - w;
    let w = n * part_tail - ((r - next) - w);
    (next, w, next - w)
}

/// sin(x + y) for |x| ≤ π/4, `y` a tail below x's last place (fdlibm's longer form, used
/// also when the tail is zero: one form, no select).
#[inline]
fn kernel_sin(x: f64, y: f64) -> f64 {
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
    x - ((z * (0.5 * y - v * r) - y) - v * S1)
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

/// The angle of (`x`, `y`), radians in [−π, π], as [`f64::atan2`] gives it to two units in the
/// last place.
///
/// fdlibm's arctangent, rearranged to run without branches on the direction: the smaller of
/// |x| and |y| over the larger gives an angle in [0, π/4]; from 7/16 on, the angle less π/4
/// comes from (small − large)/(small + large) instead; then fdlibm's
/// polynomial, evaluated by Estrin's scheme (the same terms, a shorter chain of dependent
/// steps); then the octant's symmetries as selects, with π/2 and π each in a head and a tail.
/// A zero vector and non-finite arguments go to the standard library.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    // fdlibm's atan: the polynomial's coefficients, and π/4, π/2 and π in a head and a tail.
    const AT: [f64; 11] = [
        3.333_333_333_333_293_180_27e-1,
        -1.999_999_999_987_648_324_76e-1,
        1.428_571_427_250_346_637_11e-1,
        -1.111_111_040_546_235_578_80e-1,
        9.090_887_133_436_506_561_96e-2,
        -7.691_876_205_044_829_994_95e-2,
        6.661_073_137_387_531_206_69e-2,
        -5.833_570_133_790_573_486_45e-2,
        4.976_877_994_615_932_360_17e-2,
        -3.653_157_274_421_691_552_70e-2,
        1.628_582_011_536_578_236_23e-2,
    ];
    const FRAC_PI_4_LO: f64 = 3.061_616_997_868_383_017_93e-17;
    const FRAC_PI_2_LO: f64 = 6.123_233_995_736_766_035_87e-17;
    const PI_LO: f64 = 1.224_646_799_147_353_207_2e-16;
    let (ax, ay) = (x.abs(), y.abs());
    let (small, large) = (ax.min(ay), ax.max(ay));
    if !(large > 0.0 && ax + ay < f64::INFINITY) {
        return y.atan2(x);
    }
    let past = small >= 0.4375 * large;
    // One quotient of selected terms, not a select of two quotients (which the compiler turns
    // back into a branch, to spare a division).
    let u = select(past, small - large, small) / select(past, small + large, large);
    let z = u * u;
    let w = z * z;
    // Estrin: odd terms s1 = z·(AT0 + w·AT2 + … + w⁵·AT10), even s2 = w·(AT1 + … + w⁴·AT9).
    let w2 = w * w;
    let w4 = w2 * w2;
    let odd = (AT[0] + w * AT[2]) + w2 * (AT[4] + w * AT[6]) + w4 * (AT[8] + w * AT[10]);
    let even = (AT[1] + w * AT[3]) + w2 * (AT[5] + w * AT[7]) + w4 * AT[9];
    let series = z * odd + w * even;
    // Scaled by 0 or 1 (exactly), since a select between constants compiles to a branch.
    let past_one = f64::from(u8::from(past));
    let (head, tail) = (FRAC_PI_4 * past_one, FRAC_PI_4_LO * past_one);
    let octant = head - ((u * series - tail) - u);
    let quadrant = select(ay > ax, FRAC_PI_2 - (octant - FRAC_PI_2_LO), octant);
    let half = select(x < 0.0, PI - (quadrant - PI_LO), quadrant);
    half.copysign(y)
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
            "sin_cos({x:e}) = ({sin:e}, {cos:e}), the standard library's ({want_sin:e}, \
                {want_cos:e})"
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
    /// edges: zeros, tiny and subnormal arguments, either side of π/4 and the end of the
    /// reduced range.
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
            FRAC_PI_4 - 1e-7,
            FRAC_PI_4 + 1e-7,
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
        for (x, sin_sign, cos_sign) in [
            (1.0, 1.0, 1.0),
            (2.0, 1.0, -1.0),
            (4.0, -1.0, -1.0),
            (5.0, -1.0, 1.0),
        ] {
            let (sin, cos) = sin_cos(x);
            assert_eq!((sin.signum(), cos.signum()), (sin_sign, cos_sign), "{x}");
            let (sin, cos) = sin_cos(x + 2.0 * PI * 3.0);
            assert_eq!(
                (sin.signum(), cos.signum()),
                (sin_sign, cos_sign),
                "{x} + 3 turns"
            );
        }
    }

    /// Within two units in the last place of the standard library's over every octant, on a
    /// million seeded directions at scales from 1e-300 to 1e300, and on the axes and diagonals.
    #[test]
    fn atan2_within_two_units_of_the_standard_library() {
        let check = |y: f64, x: f64| {
            let (got, want) = (atan2(y, x), y.atan2(x));
            assert!(
                ulps_apart(got, want) <= 2,
                "atan2({y:e}, {x:e}) = {got:e}, the standard library's {want:e}"
            );
        };
        let mut rng = trial_rng(6);
        for k in 0..1_000_000 {
            let scale = [1.0, 1e-300, 1e300, 1e-3][k % 4];
            check(
                rng.random_range(-1.0..1.0) * scale,
                rng.random_range(-1.0..1.0) * scale,
            );
        }
        for (y, x) in [
            (0.0, 1.0),
            (0.0, -1.0),
            (1.0, 0.0),
            (-1.0, 0.0),
            (1.0, 1.0),
            (-1.0, -1.0),
            (0.4375, 1.0),
            (1.0, 0.4375),
            (1e-320, 1.0),
            (1.0, 1e-320),
            (0.0, 0.0),
            (-0.0, -0.0),
        ] {
            check(y, x);
            check(-y, x);
            check(y, -x);
        }
        assert_eq!(atan2(-0.0, 2.0).to_bits(), (-0.0f64).to_bits());
        assert!(atan2(f64::NAN, 1.0).is_nan());
    }
}
