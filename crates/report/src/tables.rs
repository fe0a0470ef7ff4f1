//! The report's planner table and its summary tables: effort and quality side by side, each
//! planner with the parameters that shape its figures.
//!
//! Design choice: effort (samples, collision checks, CPU time) and quality over valid paths
//! (length, clearance, turn) are separate tables with one row per planner, and every row names
//! the planner's shaping parameters, so a number is never read apart from the settings that
//! made it. Solved-but-invalid paths get their own column, never mixed into path metrics.

use std::fmt::Write as _;

use crate::format::{BOOTSTRAP_MIN_N, mean_ci, num, rate};
use crate::inputs::{Inputs, summary_row};
use crate::stats::BOOTSTRAP_MAX_N;
use crate::summary::{invalid_values, metric};
use results::PlannerEntry;

/// Parameters that shape a planner's figures (step, goal bias, threshold, budgets, neighbours,
/// anytime or first solution, shortcutting), in the order they are shown.
const SHAPING: [&str; 13] = [
    "step",
    "goal_bias",
    "threshold",
    "iterations",
    "max_iterations",
    "samples",
    "max_samples",
    "radius",
    "neighbors",
    "k_factor",
    "turning_radius",
    "stop_at_first",
    "simplify",
];

/// `step 0.1, threshold 0.5, max_iterations 100000`: the shaping parameters of `entry`, its own
/// or, for an external planner, those it passes through to its command (`params`).
pub(super) fn key_params(entry: &PlannerEntry) -> String {
    let passed = entry.params.get("params").and_then(toml::Value::as_table);
    let shown: Vec<String> = SHAPING
        .iter()
        .filter_map(|&name| {
            let found = entry
                .params
                .get(name)
                .or_else(|| passed.and_then(|t| t.get(name)))?;
            Some(format!("{name} {}", value(found)))
        })
        .collect();
    if shown.is_empty() {
        "–".to_string()
    } else {
        shown.join(", ")
    }
}

/// A parameter's value as a table shows it; an own cap a shared budget lifted (`i64::MAX`, as
/// `meta.json` records it) reads `unbounded`.
fn value(v: &toml::Value) -> String {
    match v {
        toml::Value::Integer(i64::MAX) => "unbounded".to_string(),
        toml::Value::String(s) => s.clone(),
        toml::Value::Float(f) => f.to_string(),
        other => other.to_string(),
    }
}

/// The parameters of a planner label, for a table's row.
pub(super) fn params_of(cx: &Inputs<'_>, label: &str) -> String {
    cx.meta
        .identity
        .planners
        .iter()
        .find(|p| p.label == label)
        .map_or("–".to_string(), key_params)
}

/// Every planner of the run: label, registry id, kind, steering and every parameter.
pub(super) fn planners_table(cx: &Inputs<'_>, md: &mut String) {
    let _ = writeln!(
        md,
        "Planners, with their kind (as-coded: the paper's original code, defects included; fair: \
         the paper's planners with exact checks, a goal test and a budget; standard: the \
         planners the field uses; reference: exact oracles, whose answers are the optima the \
         others are measured against), steering and parameters (every one is in `meta.json`; \
         `simplify_attempts` counts only with `simplify true`):\n"
    );
    let _ = writeln!(md, "| planner | id | kind | steering | parameters |");
    let _ = writeln!(md, "| --- | --- | --- | --- | --- |");
    for p in &cx.meta.identity.planners {
        let all: Vec<String> = p
            .params
            .iter()
            .filter(|(k, _)| {
                *k != "simplify_attempts" || p.params.get("simplify") == Some(&true.into())
            })
            .map(|(k, v)| format!("{k} {}", value(v)))
            .collect();
        let _ = writeln!(
            md,
            "| {} | `{}` | {} | {} | {} |",
            p.label,
            p.id,
            p.kind.name(),
            p.steering.name(),
            all.join(", ")
        );
    }
    md.push('\n');
}

fn median(cx: &Inputs<'_>, scenario: &str, planner: &str, metric: &str) -> String {
    summary_row(cx, scenario, planner, metric)
        .and_then(|r| r.median)
        .map_or("–".into(), num)
}

pub(super) fn summary_tables(cx: &Inputs<'_>, md: &mut String) {
    let _ = writeln!(md, "## Summary\n");
    let _ = writeln!(
        md,
        "Two tables per scenario. *Effort*, over every trial: the share solved and the share \
         with a valid path (Wilson 95 % intervals), the solved paths the validator rejects, and \
         the medians of samples drawn, collision checks and CPU time (machine-dependent), with \
         the planner's own reported count (mean [95 % interval: bootstrap, or normal past \
         {BOOTSTRAP_MAX_N} values]). *Quality*, over valid paths only (a path through an \
         obstacle is no answer, and would look short): means [95 % interval] of path nodes, \
         length, length over the optimum, clearance and largest turn, and beside them the \
         rejected paths' median length, shown on their own. Every metric, with sd, median, \
         quartiles and extremes, is in \
         `summary.csv`. † marks a bootstrap interval from fewer than {BOOTSTRAP_MIN_N} values: \
         it cannot reach past the few values drawn and understates the uncertainty.\n"
    );
    if let Some(note) = cx.in_full_note() {
        let _ = writeln!(md, "{note}");
    }
    for (si, scenario) in cx.scenarios.iter().enumerate() {
        if cx.in_full[si] {
            let _ = writeln!(md, "**{scenario}**\n");
            effort_table(cx, si, md);
            quality_table(cx, si, md);
        }
    }
}

fn effort_table(cx: &Inputs<'_>, si: usize, md: &mut String) {
    let scenario = &cx.scenarios[si];
    let _ = writeln!(
        md,
        "| planner | parameters | solved | valid | rejected paths | samples | collision checks | \
         CPU (µs) | reported count |"
    );
    let _ = writeln!(
        md,
        "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
    );
    for (_, planner) in cx.planners_on(si) {
        let get = |m: &str| summary_row(cx, scenario, planner, m);
        let rejected = get("invalid_rate")
            .and_then(|r| Some((r.mean? * r.n as f64).round() as u64))
            .map_or("–".into(), |n| n.to_string());
        let _ = writeln!(
            md,
            "| {planner} | {} | {} | {} | {rejected} | {} | {} | {} | {} |",
            params_of(cx, planner),
            rate(get("success_rate")),
            rate(get("valid_rate")),
            median(cx, scenario, planner, "samples"),
            median(cx, scenario, planner, "collision_checks"),
            median(cx, scenario, planner, "cpu_us"),
            mean_ci(get("reported_nodes")),
        );
    }
    md.push('\n');
}

fn quality_table(cx: &Inputs<'_>, si: usize, md: &mut String) {
    let scenario = &cx.scenarios[si];
    let with_ratio = cx
        .planners_on(si)
        .iter()
        .any(|(_, p)| summary_row(cx, scenario, p, "length_ratio").is_some_and(|r| r.n > 0));
    let ratio_head = if with_ratio {
        " length / optimum |"
    } else {
        ""
    };
    let _ = writeln!(
        md,
        "| planner | valid paths | path nodes | path length |{ratio_head} min clearance | max \
         turn (°) | rejected paths: median length |"
    );
    let _ = writeln!(
        md,
        "| --- | ---: | ---: | ---: |{} ---: | ---: | ---: |",
        if with_ratio { " ---: |" } else { "" }
    );
    let length = metric("path_length").expect("path_length is summarized");
    for (_, planner) in cx.planners_on(si) {
        let get = |m: &str| summary_row(cx, scenario, planner, m);
        let mut rejected = invalid_values(length, crate::inputs::rows_of(cx, scenario, planner));
        rejected.sort_by(f64::total_cmp);
        let rejected = if rejected.is_empty() {
            "–".to_string()
        } else {
            format!(
                "{} ({} paths)",
                num(crate::stats::quantile(&rejected, 0.5)),
                rejected.len()
            )
        };
        let ratio = if with_ratio {
            format!(" {} |", mean_ci(get("length_ratio")))
        } else {
            String::new()
        };
        let _ = writeln!(
            md,
            "| {planner} | {} | {} | {} |{ratio} {} | {} | {rejected} |",
            get("path_length").map_or(0, |r| r.n),
            mean_ci(get("path_nodes")),
            mean_ci(get("path_length")),
            mean_ci(get("min_clearance")),
            mean_ci(get("max_turn_deg")),
        );
    }
    md.push('\n');
}
