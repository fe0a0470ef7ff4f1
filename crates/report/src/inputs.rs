//! What every part of a report reads: the results directory's rows, summary and figures
//! ([`Inputs`]), and the lookups the sections share (a pair's rows, a summary row, a planner's
//! label by id, a median).
//!
//! Design choice: the report's sections are functions of one `Inputs`, read once by
//! [`crate::report`]; none reads a file of its own.

use std::path::Path;

use results::Meta;
use results::figures::{Figures, FirstTrial, MapFacts};
use results::record::{TraceRow, TrialRecord};
use results::trial_table::TrialTable;

use crate::format::num;
use crate::summary::{ComparisonRow, SummaryRow};

/// One results directory as the report holds it.
pub(crate) struct Inputs<'a> {
    pub(crate) dir: &'a Path,
    pub(crate) meta: &'a Meta,
    pub(crate) trials: &'a TrialTable,
    pub(crate) traces: &'a [TraceRow],
    pub(crate) figures: Option<&'a Figures>,
    pub(crate) scenarios: Vec<String>,
    pub(crate) planners: Vec<String>,
    pub(crate) summary: Vec<SummaryRow>,
    pub(crate) comparisons: Vec<ComparisonRow>,
    /// Whether each scenario gets its own charts and tables ([`results::sweep::in_full`]).
    pub(crate) in_full: Vec<bool>,
}

impl Inputs<'_> {
    /// The note on which scenarios the per-scenario parts show, when not all.
    pub(crate) fn in_full_note(&self) -> Option<String> {
        let shown = self.in_full.iter().filter(|&&f| f).count();
        (shown < self.scenarios.len()).then(|| {
            format!(
                "This run has {} scenarios; per-scenario charts and tables show the first of each \
                 series ({shown} scenarios: a series is the scenarios named alike but for a \
                 trailing `-N`, such as the maps of one swept value or the problems of one Moving \
                 AI map). `summary.csv` and `comparisons.csv` hold every scenario.\n",
                self.scenarios.len()
            )
        })
    }

    /// The planners that run on scenario `si`, as (index, label).
    pub(crate) fn planners_on(&self, si: usize) -> Vec<(usize, &str)> {
        self.planners
            .iter()
            .enumerate()
            .filter(|&(pi, _)| self.meta.identity.runs(si, pi))
            .map(|(pi, label)| (pi, label.as_str()))
            .collect()
    }

    /// Whether the experiment asks for the optional section `name`.
    pub(crate) fn asks_for(&self, name: &str) -> bool {
        self.meta.report.iter().any(|s| s == name)
    }

    /// What the run recorded about scenario `name`'s map.
    pub(crate) fn map_facts(&self, name: &str) -> Option<&MapFacts> {
        self.figures?.maps.iter().find(|m| m.scenario == name)
    }

    /// Trial 0 of a pair as the run recorded it for the charts.
    pub(crate) fn first_trial(&self, scenario: &str, planner: &str) -> Option<&FirstTrial> {
        self.figures?
            .first_trials
            .iter()
            .find(|f| f.scenario == scenario && f.planner == planner)
    }
}

/// The rows of `planner` on `scenario` (none for names the run does not have).
pub(crate) fn rows_of<'a>(cx: &Inputs<'a>, scenario: &str, planner: &str) -> &'a [TrialRecord] {
    let si = cx.scenarios.iter().position(|s| s == scenario);
    let pi = cx.planners.iter().position(|p| p == planner);
    match (si, pi) {
        (Some(si), Some(pi)) => cx.trials.pair(si, pi),
        _ => &[],
    }
}

pub(crate) fn summary_row<'a>(
    cx: &'a Inputs<'_>,
    scenario: &str,
    planner: &str,
    metric: &str,
) -> Option<&'a SummaryRow> {
    cx.summary
        .iter()
        .find(|r| r.scenario == scenario && r.planner == planner && r.metric == metric)
}

pub(crate) fn id_of<'a>(cx: &'a Inputs<'_>, id: &str) -> Option<&'a str> {
    cx.meta
        .identity
        .planners
        .iter()
        .find(|p| p.id == id)
        .map(|p| p.label.as_str())
}

/// A planner's median time of `plan` on `scenario`, µs: its CPU time, or, for runs that have
/// none (imported from OMPL, which records wall-clock time), its wall time, `true` then.
pub(crate) fn median_time(cx: &Inputs<'_>, scenario: &str, planner: &str) -> Option<(f64, bool)> {
    let median = |metric| summary_row(cx, scenario, planner, metric).and_then(|r| r.median);
    median("cpu_us")
        .map(|cpu| (cpu, false))
        .or_else(|| median("wall_us").map(|wall| (wall, true)))
}

pub(crate) fn median_of(cx: &Inputs<'_>, scenario: &str, planner: &str, metric: &str) -> String {
    summary_row(cx, scenario, planner, metric)
        .and_then(|r| r.median)
        .map_or("–".into(), num)
}
