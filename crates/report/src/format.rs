//! How the report writes numbers: significant digits, floating-point noise as 0, p-values,
//! means with their intervals, rates and verdicts.
//!
//! Design choice: one place decides how a number reads, so the same value prints the same in
//! every table and sentence.

use crate::summary::SummaryRow;

/// Below this magnitude a value is floating-point noise (a turn of 2.5e-14° on a straight
/// path) and prints as 0.
pub(super) const NOISE: f64 = 1e-9;

/// A number for prose: at most 4 significant digits, no exponent for ordinary magnitudes.
pub(super) fn num(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    let a = x.abs();
    if a < NOISE {
        return "0".to_string();
    }
    if (x.fract() == 0.0 && a < 1e15) || a >= 1000.0 {
        format!("{x:.0}")
    } else if a >= 100.0 {
        format!("{x:.1}")
    } else if a >= 1.0 {
        format!("{x:.2}")
    } else if a >= 1e-3 {
        format!("{x:.3}")
    } else {
        format!("{x:.2e}")
    }
}

pub(super) fn p_text(p: f64) -> String {
    // Below about 1e-16 the normal tail is not computed more precisely than "tiny".
    if p < 1e-16 {
        "< 1e-16".to_string()
    } else if p < 1e-4 {
        format!("{p:.1e}")
    } else {
        format!("{p:.4}")
    }
}

/// Below this many values a bootstrap interval of the mean is marked unreliable (†): it cannot
/// reach past the few values drawn, so it understates the uncertainty.
pub const BOOTSTRAP_MIN_N: u64 = 20;

pub(super) fn mean_ci(row: Option<&SummaryRow>) -> String {
    match row {
        Some(SummaryRow {
            n,
            mean: Some(m),
            ci_low: Some(lo),
            ci_high: Some(hi),
            ..
        }) => {
            let mark = if *n < BOOTSTRAP_MIN_N { "†" } else { "" };
            format!("{} [{}, {}]{mark}", num(*m), num(*lo), num(*hi))
        }
        _ => "–".to_string(),
    }
}

pub(super) fn rate(row: Option<&SummaryRow>) -> String {
    match row {
        Some(SummaryRow {
            mean: Some(m),
            ci_low: Some(lo),
            ci_high: Some(hi),
            ..
        }) => format!("{:.1} % [{:.1}, {:.1}]", m * 100.0, lo * 100.0, hi * 100.0),
        _ => "–".to_string(),
    }
}

/// Which way a two-sided Mann-Whitney test at 5 % points, read as "A is ... than B".
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Direction {
    /// A's values tend to be lower (A12 < 0.5).
    Lower,
    /// A's values tend to be higher.
    Higher,
    /// No significant difference.
    Neither,
}

/// The direction of a test with two-sided `p` and Vargha-Delaney `a12` (P(A > B) + P(A = B)/2).
pub(super) fn direction(p: f64, a12: f64) -> Direction {
    match (p < 0.05, a12 < 0.5) {
        (false, _) => Direction::Neither,
        (true, true) => Direction::Lower,
        (true, false) => Direction::Higher,
    }
}

/// How lower and higher values of `metric` read: time is faster or slower, a length shorter or
/// longer, a count fewer or more.
pub(super) fn words(metric: &str) -> (&'static str, &'static str) {
    match metric {
        "cpu_us" | "wall_us" => ("faster", "slower"),
        "path_length" | "path_length_simplified" | "length_ratio" => ("shorter", "longer"),
        "min_clearance" => ("less clearance", "more clearance"),
        _ => ("fewer", "more"),
    }
}

/// The verdict on "A is ... than B" on `metric`, with the effect's size (Vargha and Delaney's
/// thresholds: A12 ≤ 0.29 or ≥ 0.71 is large).
pub(super) fn verdict(p: f64, a12: f64, metric: &str) -> String {
    let (lower, higher) = words(metric);
    let large = a12 <= 0.29 || a12 >= 0.71;
    let word = match direction(p, a12) {
        Direction::Neither => return "no significant difference".to_string(),
        Direction::Lower => lower,
        Direction::Higher => higher,
    };
    if large {
        format!("{word} (large effect)")
    } else {
        word.to_string()
    }
}

pub(super) fn given(x: Option<f64>) -> String {
    x.map_or("–".into(), num)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_samples_mark_their_bootstrap_interval() {
        let row = |n| SummaryRow {
            n,
            mean: Some(2.0),
            ci_low: Some(1.0),
            ci_high: Some(3.0),
            ..SummaryRow::default()
        };
        assert_eq!(mean_ci(Some(&row(10))), "2 [1, 3]†");
        assert_eq!(mean_ci(Some(&row(20))), "2 [1, 3]");
    }

    #[test]
    fn floating_point_noise_prints_as_zero() {
        assert_eq!(num(2.5e-14), "0");
        assert_eq!(num(-3e-12), "0");
        assert_eq!(num(1e-6), "1.00e-6");
        assert_eq!(num(0.25), "0.250");
    }

    #[test]
    fn verdicts_read_by_metric_and_effect() {
        assert_eq!(verdict(0.01, 0.2, "path_nodes"), "fewer (large effect)");
        assert_eq!(verdict(0.01, 0.6, "cpu_us"), "slower");
        assert_eq!(verdict(0.01, 0.71, "path_length"), "longer (large effect)");
        assert_eq!(verdict(0.2, 0.1, "samples"), "no significant difference");
    }
}
