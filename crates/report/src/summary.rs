//! `summary.csv` and `comparisons.csv`: per-(scenario, planner) statistics of every metric, and
//! pairwise tests between planners.
//!
//! Design choice: which trials a metric is computed over is part of its definition and is the
//! same everywhere: counters, the reported count and timing over every trial; path metrics
//! (`path_nodes` to `objective_j`, `length_ratio`, `arrival_time`, `arrival_ratio`) over valid
//! paths only, since a failed trial has no path and an invalid one is not an answer (a path
//! through an obstacle is short, and would make its planner look best); the rates over every
//! trial, with Wilson intervals instead of bootstrap ones. Solved-but-invalid paths are counted
//! on their own (`invalid_rate`), and [`invalid_values`] gives their path metrics for a report
//! to show apart.

use rayon::prelude::*;
use serde::Serialize;

use crate::stats::{
    BOOTSTRAP_MAX_N, BOOTSTRAP_RESAMPLES, bootstrap_mean_ci, bootstrap_rng, holm, mann_whitney,
    mean_sd, normal_mean_ci, quantile, wilson,
};
use results::record::{TrialRecord, TrialStatus};
use results::trial_table::TrialTable;

/// Which trials a metric is computed over.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Over {
    /// Every trial.
    All,
    /// Trials with a valid path only (solved, and accepted by the judge).
    Valid,
    /// A rate over every trial: the value is 0 or 1.
    Rate,
}

impl Over {
    /// How `summary.csv`'s `over` column names it.
    pub fn label(self) -> &'static str {
        match self {
            Self::All => "all_trials",
            Self::Valid => "valid_paths",
            Self::Rate => "all_trials_rate",
        }
    }
}

/// A metric of `trials.csv` that the report summarizes.
#[derive(Clone, Copy)]
pub struct Metric {
    /// Name in `summary.csv` (the column name, or `success_rate` / `valid_rate`).
    pub name: &'static str,
    /// Which trials count.
    pub over: Over,
    /// The value of one trial, if it has one.
    pub value: fn(&TrialRecord) -> Option<f64>,
}

macro_rules! metric {
    ($name:ident, $over:expr) => {
        Metric {
            name: stringify!($name),
            over: $over,
            value: |r| Some(r.$name as f64),
        }
    };
    ($name:ident?, $over:expr) => {
        Metric {
            name: stringify!($name),
            over: $over,
            value: |r| r.$name,
        }
    };
    ($name:ident as count?, $over:expr) => {
        Metric {
            name: stringify!($name),
            over: $over,
            value: |r| r.$name.map(|n| n as f64),
        }
    };
}

/// Every summarized metric, in output order.
pub const METRICS: [Metric; 23] = [
    Metric {
        name: "success_rate",
        over: Over::Rate,
        value: |r| Some(f64::from(u8::from(r.status == TrialStatus::Solved))),
    },
    Metric {
        name: "valid_rate",
        over: Over::Rate,
        value: |r| Some(f64::from(u8::from(r.valid))),
    },
    Metric {
        name: "invalid_rate",
        over: Over::Rate,
        value: |r| Some(f64::from(u8::from(is_invalid_path(r)))),
    },
    metric!(reported_nodes, Over::All),
    metric!(path_nodes as count?, Over::Valid),
    metric!(path_length?, Over::Valid),
    metric!(samples as count?, Over::All),
    metric!(vertices, Over::All),
    metric!(edges, Over::All),
    metric!(collision_checks as count?, Over::All),
    metric!(iterations as count?, Over::All),
    metric!(min_clearance?, Over::Valid),
    metric!(max_turn_deg?, Over::Valid),
    metric!(max_curvature?, Over::Valid),
    metric!(paper_kappa_max?, Over::Valid),
    metric!(objective_j?, Over::Valid),
    metric!(cpu_us?, Over::All),
    metric!(wall_us, Over::All),
    metric!(path_length_simplified?, Over::Valid),
    metric!(optimal_length?, Over::All),
    metric!(length_ratio?, Over::Valid),
    // Appended, so every earlier metric keeps its index and so its bootstrap stream.
    metric!(arrival_time?, Over::Valid),
    metric!(arrival_ratio?, Over::Valid),
];

/// The metric named `name`.
pub fn metric(name: &str) -> Option<&'static Metric> {
    METRICS.iter().find(|m| m.name == name)
}

/// Whether the trial returned a path that the judge rejects.
pub fn is_invalid_path(r: &TrialRecord) -> bool {
    r.status == TrialStatus::Solved && !r.valid
}

/// Whether the trial counts for a metric computed over `over`.
fn counts(over: Over, r: &TrialRecord) -> bool {
    match over {
        Over::All | Over::Rate => true,
        Over::Valid => r.status == TrialStatus::Solved && r.valid,
    }
}

/// The values of `metric` over the trials it is defined on.
pub fn values<'a>(metric: &Metric, rows: impl IntoIterator<Item = &'a TrialRecord>) -> Vec<f64> {
    rows.into_iter()
        .filter(|r| counts(metric.over, r))
        .filter_map(|r| (metric.value)(r))
        .collect()
}

/// The values of a path metric over the solved-but-invalid paths, which [`values`] leaves out;
/// empty for other metrics.
pub fn invalid_values<'a>(
    metric: &Metric,
    rows: impl IntoIterator<Item = &'a TrialRecord>,
) -> Vec<f64> {
    if metric.over != Over::Valid {
        return Vec::new();
    }
    rows.into_iter()
        .filter(|r| is_invalid_path(r))
        .filter_map(|r| (metric.value)(r))
        .collect()
}

/// One row of `summary.csv`.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct SummaryRow {
    /// Scenario name.
    pub scenario: String,
    /// Planner label.
    pub planner: String,
    /// Metric name.
    pub metric: String,
    /// Trials the metric is computed over.
    pub n: u64,
    /// Mean.
    pub mean: Option<f64>,
    /// Sample standard deviation.
    pub sd: Option<f64>,
    /// Median.
    pub median: Option<f64>,
    /// First quartile.
    pub q1: Option<f64>,
    /// Third quartile.
    pub q3: Option<f64>,
    /// Smallest value.
    pub min: Option<f64>,
    /// Largest value.
    pub max: Option<f64>,
    /// Lower end of the 95 % interval of the mean (bootstrap; Wilson for rates).
    pub ci_low: Option<f64>,
    /// Upper end.
    pub ci_high: Option<f64>,
    /// How the interval was computed: `wilson` (rates), `bootstrap` (means of up to
    /// [`BOOTSTRAP_MAX_N`] values) or `normal` (means of more).
    pub ci_method: &'static str,
    /// Which trials `n` counts: `all_trials`, `valid_paths`, or `all_trials_rate` (a share of
    /// every trial).
    pub over: &'static str,
}

/// The header of `summary.csv`.
pub const SUMMARY_HEADER: [&str; 15] = [
    "scenario",
    "planner",
    "metric",
    "n",
    "mean",
    "sd",
    "median",
    "q1",
    "q3",
    "min",
    "max",
    "ci_low",
    "ci_high",
    "ci_method",
    "over",
];

/// Summary statistics of every metric for every (scenario, planner) with trials (a planner that
/// does not run on a scenario gets no rows there); bootstrap generators are derived from
/// `master_seed`.
pub fn summarize(
    table: &TrialTable,
    scenarios: &[String],
    planners: &[String],
    master_seed: u64,
) -> Vec<SummaryRow> {
    let jobs: Vec<(usize, usize, &[TrialRecord], usize)> = (0..scenarios.len())
        .flat_map(|si| (0..planners.len()).map(move |pi| (si, pi)))
        .map(|(si, pi)| (si, pi, table.pair(si, pi)))
        .filter(|(_, _, rows)| !rows.is_empty())
        .flat_map(|(si, pi, rows)| (0..METRICS.len()).map(move |mi| (si, pi, rows, mi)))
        .collect();
    jobs.par_iter()
        .map(|&(si, pi, rows, mi)| {
            let metric = &METRICS[mi];
            let mut v = values(metric, rows);
            v.sort_by(f64::total_cmp);
            let present = !v.is_empty();
            let (mean, sd) = if present {
                mean_sd(&v)
            } else {
                (f64::NAN, f64::NAN)
            };
            let ((ci_low, ci_high), ci_method) = match metric.over {
                Over::Rate => {
                    let successes = v.iter().filter(|&&x| x == 1.0).count() as u64;
                    (wilson(successes, v.len() as u64), "wilson")
                }
                _ if v.len() > BOOTSTRAP_MAX_N => (normal_mean_ci(mean, sd, v.len()), "normal"),
                _ => {
                    let mut rng = bootstrap_rng(master_seed, si, pi, mi);
                    (
                        bootstrap_mean_ci(&v, BOOTSTRAP_RESAMPLES, &mut rng),
                        "bootstrap",
                    )
                }
            };
            let some = |x: f64| (present && !x.is_nan()).then_some(x);
            SummaryRow {
                scenario: scenarios[si].clone(),
                planner: planners[pi].clone(),
                metric: metric.name.to_string(),
                n: v.len() as u64,
                mean: some(mean),
                sd: some(sd),
                median: some(quantile(&v, 0.5)),
                q1: some(quantile(&v, 0.25)),
                q3: some(quantile(&v, 0.75)),
                min: v.first().copied(),
                max: v.last().copied(),
                ci_low: some(ci_low),
                ci_high: some(ci_high),
                ci_method,
                over: metric.over.label(),
            }
        })
        .collect()
}

/// One row of `comparisons.csv`: planner A against planner B on one metric of one scenario.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ComparisonRow {
    /// Scenario name.
    pub scenario: String,
    /// Metric name.
    pub metric: String,
    /// First planner.
    pub planner_a: String,
    /// Second planner.
    pub planner_b: String,
    /// Values of A.
    pub n_a: u64,
    /// Values of B.
    pub n_b: u64,
    /// Median of A.
    pub median_a: f64,
    /// Median of B.
    pub median_b: f64,
    /// Mann-Whitney U of A.
    pub u: f64,
    /// Two-sided p-value.
    pub p_value: f64,
    /// `p_value` adjusted by Holm's method over every test of the report as one family.
    pub p_holm: f64,
    /// `exact` or `normal`.
    pub method: String,
    /// Vargha-Delaney A12: P(A > B) + P(A = B)/2.
    pub a12: f64,
}

/// The header of `comparisons.csv`.
pub const COMPARISON_HEADER: [&str; 13] = [
    "scenario",
    "metric",
    "planner_a",
    "planner_b",
    "n_a",
    "n_b",
    "median_a",
    "median_b",
    "u",
    "p_value",
    "p_holm",
    "method",
    "a12",
];

/// Every pair of planners on every non-rate metric of every scenario (pairs with an empty side
/// are left out).
pub fn compare(
    table: &TrialTable,
    scenarios: &[String],
    planners: &[String],
) -> Vec<ComparisonRow> {
    let mut jobs = Vec::new();
    for (si, scenario) in scenarios.iter().enumerate() {
        for metric in METRICS.iter().filter(|m| m.over != Over::Rate) {
            for a in 0..planners.len() {
                for b in a + 1..planners.len() {
                    jobs.push((si, scenario, metric, a, b));
                }
            }
        }
    }
    let mut rows: Vec<ComparisonRow> = jobs
        .par_iter()
        .filter_map(|&(si, scenario, metric, a, b)| {
            let mut va = values(metric, table.pair(si, a));
            let mut vb = values(metric, table.pair(si, b));
            if va.is_empty() || vb.is_empty() {
                return None;
            }
            va.sort_by(f64::total_cmp);
            vb.sort_by(f64::total_cmp);
            let test = mann_whitney(&va, &vb);
            Some(ComparisonRow {
                scenario: scenario.clone(),
                metric: metric.name.to_string(),
                planner_a: planners[a].clone(),
                planner_b: planners[b].clone(),
                n_a: va.len() as u64,
                n_b: vb.len() as u64,
                median_a: quantile(&va, 0.5),
                median_b: quantile(&vb, 0.5),
                u: test.u,
                p_value: test.p_value,
                p_holm: f64::NAN,
                method: test.method.name().to_string(),
                a12: test.a12,
            })
        })
        .collect();
    let adjusted = holm(&rows.iter().map(|r| r.p_value).collect::<Vec<_>>());
    for (row, p) in rows.iter_mut().zip(adjusted) {
        row.p_holm = p;
    }
    rows
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `n` solved trials of one planner whose CPU times are 0, 1, 2, ... µs.
    fn trials(n: u64) -> Vec<TrialRecord> {
        let row = "s,p,0,1,solved,,solution,2,2,1.0,1,1,0,1,1,true,0.5,0,0,0,1.0,0.0,1.0,,,";
        let template: TrialRecord =
            results::record::parse_csv_lines(row, &results::record::TRIAL_HEADER)
                .expect("a valid row")
                .remove(0);
        (0..n)
            .map(|i| TrialRecord {
                trial: i,
                cpu_us: Some(i as f64),
                ..template.clone()
            })
            .collect()
    }

    fn cpu_row(n: u64) -> SummaryRow {
        let names = ["s".to_string()];
        let planners = ["p".to_string()];
        let table = TrialTable::of(trials(n), &names, &planners);
        summarize(&table, &names, &planners, 7)
            .into_iter()
            .find(|r| r.metric == "cpu_us")
            .expect("a cpu_us row")
    }

    #[test]
    fn means_past_the_bootstrap_limit_get_the_normal_interval() {
        assert_eq!(cpu_row(50).ci_method, "bootstrap");
        let n = BOOTSTRAP_MAX_N as u64 + 1;
        let large = cpu_row(n);
        assert_eq!(large.ci_method, "normal");
        // 0..n has mean (n − 1)/2 and sd √(n(n + 1)/12): the interval by hand.
        let (nf, mean) = (n as f64, (n as f64 - 1.0) / 2.0);
        let half = crate::stats::Z_95 * (nf * (nf + 1.0) / 12.0).sqrt() / nf.sqrt();
        assert!((large.ci_low.unwrap() - (mean - half)).abs() < 1e-9);
        assert!((large.ci_high.unwrap() - (mean + half)).abs() < 1e-9);
        let (names, planners) = (["s".to_string()], ["p".to_string()]);
        let table = TrialTable::of(trials(5), &names, &planners);
        let rate = summarize(&table, &names, &planners, 7);
        assert!(
            rate.iter()
                .filter(|r| r.metric.ends_with("_rate"))
                .all(|r| r.ci_method == "wilson")
        );
    }
}
