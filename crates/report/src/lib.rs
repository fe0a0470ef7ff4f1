//! `harness report DIR`: statistics, charts and a Markdown report from a results directory.
//!
//! - [`stats`]: intervals, tests and their corrections; [`summary`]: `summary.csv` and
//!   `comparisons.csv`; [`charts`]: the SVG charts; [`sweep`]: the tables and charts of swept
//!   parameters and maps; [`peer_figures`]: the peers' measured figures it quotes;
//!   [`progress`]: progress bars on a terminal (shared with the run's commands).
//!
//! Design choices: the report only reads DIR: `trials.csv`, `meta.json`, `convergence.csv`, and
//! what the run recorded for the charts (`results::figures`: the scenario files' copies, trial
//! 0's path and construction, which pieces meet an obstacle); it runs no planner and needs no
//! file outside DIR, so a copied results directory reports identically. Cargo enforces it: this
//! crate depends on `results` and the scenario format, never on a planner, the judge or
//! collision. Every number in the report's prose and tables is computed here, never typed in;
//! the only typed numbers are the paper's own Table III and the peers' figures
//! ([`crate::peer_figures`]), quoted as data. The optional sections appear because the
//! experiment asks for them (`report = ["paper", "peers"]`), never because of planner ids.
//! Timing, which differs between machines and runs, is kept to its own section and charts, so
//! the rest of the report is reproduced byte for byte.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use anyhow::Context;

use crate::summary::{COMPARISON_HEADER, METRICS, SUMMARY_HEADER, compare, summarize};
use results::directory::{Meta, TRIALS_FILE, load_complete_meta, read_traces, write_atomically};
use results::figures::read_figures;
use results::record::write_csv;
use results::trial_table::TrialTable;

use answer::answer;
use convergence::convergence_table;
use draw::draw_scenario_charts;
use format::{NOISE, num};
use inputs::{Inputs, median_time};
use tables::{planners_table, summary_tables};

pub mod charts;
pub mod cluster;
pub mod peer_figures;
pub mod progress;
pub mod stats;
pub mod summary;
pub mod sweep;

mod answer;
mod arena;
mod claim;
mod convergence;
mod draw;
mod format;
mod inputs;
mod paper;
mod peers;
mod section;
mod sections;
mod table3;
mod tables;
mod verdicts;

/// What a report wrote.
#[derive(Debug)]
pub struct ReportOutput {
    /// Files written, relative to the results directory.
    pub files: Vec<String>,
    /// Things that could not be drawn, and why.
    pub warnings: Vec<String>,
}

/// Builds `summary.csv`, `comparisons.csv`, the charts and `README.md` in `dir`.
pub fn report(dir: &Path) -> anyhow::Result<ReportOutput> {
    let bar = crate::progress::steps(4);
    bar.set_message(format!("reading {}", dir.join("trials.csv").display()));
    let meta = load_complete_meta(dir)?;
    let trials = TrialTable::read(&dir.join(TRIALS_FILE), &meta.identity)?;
    let traces = read_traces(dir)?;
    bar.inc(1);
    bar.set_message("summary.csv and comparisons.csv");
    let figures = read_figures(dir)?;
    let scenarios: Vec<String> = meta
        .identity
        .scenarios
        .iter()
        .map(|s| s.name.clone())
        .collect();
    let planners: Vec<String> = meta
        .identity
        .planners
        .iter()
        .map(|p| p.label.clone())
        .collect();
    let scenario_names = scenarios.clone();
    let summary = summarize(&trials, &scenarios, &planners, meta.identity.seed);
    let comparisons = compare(&trials, &scenarios, &planners);
    let mut files = vec!["summary.csv".to_string(), "comparisons.csv".to_string()];
    write_atomically(dir, "summary.csv", |w| {
        Ok(write_csv(&summary, &SUMMARY_HEADER, w)?)
    })?;
    write_atomically(dir, "comparisons.csv", |w| {
        Ok(write_csv(&comparisons, &COMPARISON_HEADER, w)?)
    })?;

    let cx = Inputs {
        dir,
        meta: &meta,
        trials: &trials,
        traces: &traces,
        figures: figures.as_ref(),
        scenarios,
        planners,
        summary,
        comparisons,
        in_full: results::sweep::in_full(&scenario_names),
    };
    let mut warnings = Vec::new();
    let mut charts_of: BTreeMap<String, Vec<(String, String)>> = BTreeMap::new();
    bar.inc(1);
    bar.inc_length(cx.in_full.iter().filter(|&&f| f).count() as u64);
    for (si, name) in cx.scenarios.iter().enumerate() {
        if !cx.in_full[si] {
            continue;
        }
        bar.set_message(format!("charts of {name}"));
        let drawn = draw_scenario_charts(&cx, si, &mut warnings)
            .with_context(|| format!("drawing the charts of scenario {name}"))?;
        files.extend(drawn.iter().map(|(f, _)| f.clone()));
        charts_of.insert(name.clone(), drawn);
        bar.inc(1);
    }
    bar.set_message("series curves, sweeps and README.md");
    let series_charts = arena::series_charts(&cx).context("drawing the series' arena charts")?;
    files.extend(series_charts.iter().map(|(f, _)| f.clone()));
    let sweeps = crate::sweep::section(dir, &meta.identity, &trials)?;
    files.extend(sweeps.files.iter().cloned());
    let text = markdown(&cx, (&charts_of, &series_charts), &sweeps, &warnings);
    write_atomically(dir, "README.md", |w| {
        use std::io::Write;
        Ok(w.write_all(text.as_bytes())?)
    })?;
    files.push("README.md".to_string());
    bar.finish_and_clear();
    Ok(ReportOutput { files, warnings })
}

/// The trials of each (scenario, planner) pair, counted in `trials.csv`: `200`, or `20–200`
/// when runs set side by side (`harness merge` of whole runs) ran different counts.
fn trials_per_pair(cx: &Inputs<'_>) -> String {
    let mut counts: BTreeMap<(&str, &str), u64> = BTreeMap::new();
    for r in cx.trials.iter() {
        *counts.entry((&r.scenario, &r.planner)).or_default() += 1;
    }
    let (lo, hi) = (counts.values().min(), counts.values().max());
    match (lo, hi) {
        (Some(lo), Some(hi)) if lo != hi => format!("{lo}–{hi}"),
        (Some(n), _) => n.to_string(),
        _ => "0".to_string(),
    }
}

/// The title, what the numbers are computed from, and the files of the directory.
fn preamble(cx: &Inputs<'_>, md: &mut String) {
    let id = &cx.meta.identity;
    let total = cx.trials.len();
    // The trial count is in the title: one experiment's 10-trial and 1000-trial runs (the
    // paper's Table III and its statistical run) are different reports.
    let per_pair = trials_per_pair(cx);
    let _ = writeln!(
        md,
        "# Report: experiment `{}`, {per_pair} trials per pair\n",
        id.name
    );
    answer(cx, md);
    let _ = writeln!(md, "## What was run\n");
    let pairs = id.pairs();
    let shape = if pairs == cx.scenarios.len() * cx.planners.len() {
        format!(
            "{} scenarios × {} planners",
            cx.scenarios.len(),
            cx.planners.len()
        )
    } else {
        format!("{pairs} (scenario, planner) pairs")
    };
    let typed: Vec<&str> = sections::active(cx).iter().map(|s| s.typed()).collect();
    let typed = if typed.is_empty() {
        "none is typed in".to_string()
    } else {
        format!("the only numbers typed in are {}", typed.join(" and "))
    };
    let _ = writeln!(
        md,
        "Generated by `harness report` from `trials.csv`: {total} trials ({shape} × {per_pair} \
         trials), master seed {}, β = {} in J. {}. Every number below is computed from \
         `trials.csv`; {typed}. `harness report DIR` writes this README, the derived tables and \
         the charts again from the run's files, byte for byte; `{}` reruns the trials \
         (`meta.json` holds every planner parameter, and `cargo xtask bench-trials` reruns \
         every committed folder). Every time below was measured on {}.\n",
        id.seed,
        id.beta,
        provenance(cx.meta),
        rerun_command(cx.meta),
        machine_of(cx.meta),
    );
    if !id.budget.is_empty() {
        let _ = writeln!(
            md,
            "Every planner shared one budget: {} per trial (`meta.json`'s `budget`), each \
             stopping at the first reached (`stopped_by`), its own caps unbounded unless its \
             parameters below set them.{}\n",
            id.budget.describe(),
            if id.budget.is_deterministic() {
                " The budget counts work, so every row is the same on any machine."
            } else {
                " The CPU-time limit makes where trials stopped machine-dependent."
            }
        );
    }

    let _ = writeln!(
        md,
        "Files: `trials.csv` (one row per trial), `meta.json` (how the trials were run), {}\
         `figures.json` (what the run's judge decided for the charts), the SVG charts shown \
         below, and two tables derived from `trials.csv` alone: `summary.csv` (statistics per \
         scenario, planner and metric) and `comparisons.csv` (Mann-Whitney U, its p-value and \
         Holm's adjustment over the whole file, and A12, for every pair of planners on every \
         metric). A repository may leave the derived tables out for their weight: `harness \
         report DIR` writes them.\n",
        if cx.traces.is_empty() {
            ""
        } else {
            "`convergence.csv` (every solved trial's progress: its first solution and each \
                improvement after it of at least 0.1 % and its last, with the iteration, \
                length, CPU time and counts by then; older runs hold an anytime planner's \
                improvements only), "
        }
    );
    planners_table(cx, md);
}

/// The machine the run's timings come from, as one phrase.
fn machine_of(meta: &Meta) -> String {
    meta.machine.as_ref().map_or_else(
        || "a machine this run did not record".to_string(),
        |m| m.describe(),
    )
}

/// The command that ran the trials, as `meta.json` records it, with the binary as `harness`.
fn rerun_command(meta: &Meta) -> String {
    rerun_of(&meta.command)
}

/// The command that runs `command`'s trials again from scratch: the binary by its name, and a
/// resumed run's `--resume` as `--force` (a rerun replaces the folder; it has nothing to resume).
fn rerun_of(command: &[String]) -> String {
    let mut words: Vec<&str> = command.iter().map(String::as_str).collect();
    if let Some(binary) = words.first_mut()
        && binary.ends_with("harness")
    {
        *binary = "harness";
    }
    if let Some(at) = words.iter().position(|&w| w == "--resume") {
        if words.contains(&"--force") {
            words.remove(at);
        } else {
            words[at] = "--force";
        }
    }
    words.join(" ")
}

/// Which commit ran the trials and which wrote this report: one sentence when they are the same.
fn provenance(meta: &Meta) -> String {
    let ran = meta.git_commit.as_deref().unwrap_or("unknown");
    let reported = results::directory::git_commit();
    let reported = reported.as_deref().unwrap_or("unknown");
    let imported = if meta.imported.is_empty() {
        String::new()
    } else {
        format!(
            "Rows of `{}` planners imported by `harness import` from {} (their wall-clock `time` \
             as `wall_us`; no CPU time, samples or collision checks). ",
            results::IMPORTED_ID,
            meta.imported.join(", ")
        )
    };
    let warnings: String = meta
        .warnings
        .iter()
        .map(|w| format!("**Warning:** {w}. "))
        .collect();
    imported
        + &warnings
        + &if ran == reported {
            format!(
                "Trials and report produced by harness {} at commit `{ran}`",
                meta.harness_version
            )
        } else {
            format!(
                "Trials run by harness {} at commit `{ran}` (`meta.json`); this report written \
                 at commit `{reported}`",
                meta.harness_version
            )
        }
}

/// Whether a chart draws CPU time, which changes from run to run (it goes in the timing section).
fn machine_dependent(file: &str) -> bool {
    file.contains("cpu") || file.ends_with("-time.svg")
}

/// A chart's file and its caption.
type Chart = (String, String);

fn markdown(
    cx: &Inputs<'_>,
    (charts_of, series_charts): (&BTreeMap<String, Vec<Chart>>, &[Chart]),
    sweeps: &crate::sweep::SweepSection,
    warnings: &[String],
) -> String {
    let mut md = String::new();
    preamble(cx, &mut md);
    for section in sections::active(cx) {
        section.results(cx, &mut md);
    }
    convergence_table(cx, &mut md);
    arena::section(cx, series_charts, &mut md);
    md.push_str(&sweeps.results);
    summary_tables(cx, &mut md);
    definitions(&mut md);
    for section in sections::active(cx) {
        section.after_definitions(&mut md);
    }

    let _ = writeln!(md, "## Charts\n");
    let _ = writeln!(
        md,
        "A planner's colour follows its label, the same in every chart of every results \
         folder. Box plots: the box spans the quartiles, the bar is the median, whiskers reach \
         the furthest values within 1.5 IQR of the box (Tukey), dots are values beyond them; \
         below {} values every value is a dot, with the median as a bar. Red crosses beside a \
         box are the solved paths the validator rejects, kept out of the box. A metric has one \
         axis kind (linear or log) in every scenario's chart. The charts against CPU time are \
         in the timing section.\n",
        charts::DOT_PLOT_BELOW
    );
    let has_views = cx.figures.is_some_and(|f| !f.views.is_empty());
    if !has_views {
        let _ = writeln!(
            md,
            "No step-through views were written for this run (`harness run --no-views`, or a \
             harness from before they existed); `harness replay ... --html FILE` writes any \
             trial's.\n"
        );
    }
    for (scenario, list) in charts_of {
        let _ = writeln!(md, "### {scenario}\n");
        if has_views {
            let _ = writeln!(md, "{}\n", views_line(cx, scenario));
        }
        for (file, caption) in list.iter().filter(|(f, _)| !machine_dependent(f)) {
            let _ = writeln!(md, "![{caption}]({file})\n");
        }
    }
    if !warnings.is_empty() {
        let _ = writeln!(md, "Not drawn:\n");
        for w in warnings {
            let _ = writeln!(md, "- {w}");
        }
        md.push('\n');
    }
    timing(cx, charts_of, &mut md);
    md.push_str(&sweeps.timing);
    md
}

/// The links to the step-through pages of `scenario`'s trial 0, planner by planner, and the
/// planners without one and why.
fn views_line(cx: &Inputs<'_>, scenario: &str) -> String {
    let views = cx.figures.map_or(&[][..], |f| &f.views[..]);
    let (mut linked, mut silent, mut long) = (Vec::new(), Vec::new(), Vec::new());
    for view in views.iter().filter(|v| v.scenario == scenario) {
        let (planner, events) = (&view.planner, view.events);
        match &view.file {
            Some(file) => linked.push(format!("[{planner}]({file}) ({events} events)")),
            None if events == 0 => silent.push(planner.as_str()),
            None => long.push(format!(
                "{planner} ({events} events, over the {} a page holds)",
                results::views::MAX_VIEW_EVENTS
            )),
        }
    }
    let mut line = format!(
        "Step-through views of trial 0 (open in a browser; `#end` shows the last step): {}.",
        if linked.is_empty() {
            "none".to_string()
        } else {
            linked.join(", ")
        }
    );
    if !long.is_empty() {
        let _ = write!(
            line,
            " No page for {}; `harness replay ... --html FILE` writes one on request.",
            long.join(", ")
        );
    }
    if !silent.is_empty() {
        // Replay cannot make a page of decisions never recorded: say what would record them.
        let _ = write!(
            line,
            " No page for {}: it recorded no decisions. An external planner's command sends them \
             as `events` in its reply when a request carries `\"trace\": true` \
             (docs/external-planners.md); a planner in Rust records them through \
             `PlanOptions::trace`.",
            silent.join(", ")
        );
    }
    line
}

fn definitions(md: &mut String) {
    let _ = writeln!(md, "## Metric definitions\n");
    for (name, text) in [
        (
            "reported_nodes",
            "the count the planner's own publication or code reports: for `-code` planners what \
                the original code printed (DCCPPA: the points of its path, start included; RRT: \
            stored tree edges; PRM: stored directed roadmap edges, self-loops included), for fair \
            planners the path's node count",
        ),
        ("path_nodes", "points in the returned path"),
        (
            "path_length",
            "length of the path as driven: its segments, or for a curved path its segments and \
                arcs",
        ),
        (
            "valid",
            "the independent validator's verdict: starts at the start, ends within the goal \
                tolerance (a curved path: at the goal pose, heading included), stays in the \
            bounds, no segment or arc touches an obstacle, and a curved path's pieces join and \
            turn no tighter than the turning radius (exact tests)",
        ),
        (
            "min_clearance",
            "smallest distance from the path's segments and arcs to an obstacle (0 when the path \
                touches or crosses one)",
        ),
        (
            "max_turn_deg",
            "largest heading change between consecutive segments or pieces, degrees (180: the \
                path doubles back; about 0 for a curved path, whose pieces join smoothly)",
        ),
        (
            "max_curvature",
            "for a polyline, the largest discrete (Menger) curvature over consecutive point \
                triples; for a curved path, the largest curvature of its arcs (1/ρ when it turns \
            at all)",
        ),
        (
            "paper_kappa_max",
            "largest value of the paper's proximity score κ(p) = Σ 1/(r_j + d_j) over the path's \
                points; κ is not a curvature of the path",
        ),
        (
            "objective_j",
            "the paper's J(p) = length + β Σ κ(p_i), κ summed over the path's points",
        ),
        (
            "cpu_us, wall_us",
            "CPU time of the planning thread and wall time of the `plan` call, µs",
        ),
        (
            "path_length_simplified",
            "length after random shortcutting with the planner's own steering (`simplify = \
                true`); empty otherwise",
        ),
    ] {
        let _ = writeln!(md, "- `{name}`: {text}.");
    }
    let count = METRICS.len();
    let _ = writeln!(
        md,
        "\n`summary.csv` covers {count} metrics, including `success_rate` and `valid_rate`. In \
         the tables a value below {NOISE:e} in magnitude is floating-point noise and prints as 0; \
         `summary.csv` keeps it as computed.\n"
    );
}

fn timing(cx: &Inputs<'_>, charts_of: &BTreeMap<String, Vec<(String, String)>>, md: &mut String) {
    let _ = writeln!(md, "## Timing (machine-dependent)\n");
    let _ = writeln!(
        md,
        "Median CPU time of `plan` per trial, µs, on the machine that ran the experiment ({}; \
         {} threads); this section and the CPU-time charts change from run to run.{}\n",
        machine_of(cx.meta),
        cx.meta.threads,
        if cx.meta.imported.is_empty() {
            ""
        } else {
            " A time marked *(wall)* is the wall-clock time of runs that have no CPU time \
             (imported from OMPL, which records wall time); for a single-threaded planner the \
             two differ by what the machine's other work took from it."
        }
    );
    let median_cpu = |scenario: &str, planner: &str| match median_time(cx, scenario, planner) {
        Some((us, false)) => num(us),
        Some((us, true)) => format!("{} *(wall)*", num(us)),
        None => "–".into(),
    };
    if cx.meta.identity.pairs() == cx.scenarios.len() * cx.planners.len() {
        let _ = writeln!(md, "| scenario | {} |", cx.planners.join(" | "));
        let _ = writeln!(md, "| --- |{}", " ---: |".repeat(cx.planners.len()));
        for (_, scenario) in cx
            .scenarios
            .iter()
            .enumerate()
            .filter(|(si, _)| cx.in_full[*si])
        {
            let cells: Vec<String> = cx
                .planners
                .iter()
                .map(|p| median_cpu(scenario, p))
                .collect();
            let _ = writeln!(md, "| {scenario} | {} |", cells.join(" | "));
        }
    } else {
        let _ = writeln!(md, "| scenario | planner | median CPU (µs) |");
        let _ = writeln!(md, "| --- | --- | ---: |");
        for (si, scenario) in cx
            .scenarios
            .iter()
            .enumerate()
            .filter(|(si, _)| cx.in_full[*si])
        {
            for (_, planner) in cx.planners_on(si) {
                let _ = writeln!(
                    md,
                    "| {scenario} | {planner} | {} |",
                    median_cpu(scenario, planner)
                );
            }
        }
    }
    md.push('\n');
    for section in crate::sections::active(cx) {
        section.timing(cx, md);
    }
    for list in charts_of.values() {
        for (file, caption) in list.iter().filter(|(f, _)| machine_dependent(f)) {
            let _ = writeln!(md, "![{caption}]({file})\n");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::rerun_of;

    fn words(line: &str) -> Vec<String> {
        line.split(' ').map(str::to_string).collect()
    }

    #[test]
    fn a_resumed_run_is_rerun_from_scratch() {
        let resumed = words("target/release/harness run --out r --no-views --resume");
        assert_eq!(rerun_of(&resumed), "harness run --out r --no-views --force");
        let both = words("harness run --out r --force --resume");
        assert_eq!(rerun_of(&both), "harness run --out r --force");
        let plain = words("./my-harness run --out r");
        assert_eq!(rerun_of(&plain), "harness run --out r");
    }
}
