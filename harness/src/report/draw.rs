//! The charts of one scenario: which ones a report draws and from which rows.
//!
//! Design choice: the drawing itself is in [`crate::charts`]; this module only chooses the data
//! (the scenario copy the run recorded, trial 0's path, the metrics' values).

use anyhow::Context;
use scenario::{Scenario, SourceFile};

use super::convergence::convergence_of;
use super::{Inputs, rows_of};
use crate::charts;
use crate::experiment::{read_scenario_files, scenario_digest};
use crate::figures::scenario_copy;
use crate::summary::{metric, values};

/// Metrics that get a box plot, with their titles and axis descriptions.
pub(super) const BOXES: [(&str, &str, &str); 4] = [
    (
        "reported_nodes",
        "Reported count",
        "reported count (each planner's own definition)",
    ),
    (
        "path_length",
        "Path length (valid paths)",
        "path length (world units)",
    ),
    (
        "path_nodes",
        "Path nodes (valid paths)",
        "path nodes (count)",
    ),
    ("cpu_us", "CPU time of plan", "CPU time (µs)"),
];

/// The scenario of the run, from the copy in the results directory, if it is there and is the
/// file the run read (its digest is the one in `meta.json`).
pub(super) fn scenario_of(cx: &Inputs<'_>, si: usize) -> Result<Scenario, String> {
    let recorded = &cx.meta.identity.scenarios[si];
    let path = scenario_copy(cx.dir, &recorded.name);
    let source =
        SourceFile::read(&path).map_err(|e| format!("no copy of the scenario file: {e}"))?;
    let scenario = Scenario::from_source(&source)
        .map_err(|e| format!("cannot load {}: {e}", path.display()))?;
    let files = read_scenario_files(&path, &scenario)
        .map_err(|e| format!("no copy of a map file it reads: {e}"))?;
    if scenario_digest(source.text(), &files) != recorded.digest {
        return Err(format!("{} is not the file the run read", path.display()));
    }
    Ok(scenario)
}

/// Draws the charts of scenario `si`; returns (file, caption) pairs.
pub(super) fn draw_scenario_charts(
    cx: &Inputs<'_>,
    si: usize,
    warnings: &mut Vec<String>,
) -> anyhow::Result<Vec<(String, String)>> {
    let name = &cx.scenarios[si];
    let mut out = Vec::new();
    match scenario_of(cx, si) {
        Ok(scenario) => map_charts(cx, si, &scenario, warnings, &mut out)?,
        Err(why) => warnings.push(format!("no map charts for {name}: {why}")),
    }
    if cx.asks_for("paper") {
        trial_bars(cx, si, &mut out)?;
    }
    box_plots(cx, si, &mut out)?;
    let curves: Vec<charts::Convergence> = cx
        .planners_on(si)
        .into_iter()
        .filter_map(|(pi, _)| convergence_of(cx, si, pi))
        .collect();
    if !curves.is_empty() {
        let file = format!("convergence-{name}.svg");
        let caption = format!("Best path length over the iterations on {name}");
        charts::convergence(&cx.dir.join(&file), &caption, &curves)?;
        out.push((
            file,
            format!(
                "How the anytime planners' best path shortens on {name}: median and quartiles \
                    over trials"
            ),
        ));
    }
    Ok(out)
}

/// The map, DCCPPA's construction and the overlay of every planner's trial 0 on scenario `si`,
/// from what the run recorded.
pub(super) fn map_charts(
    cx: &Inputs<'_>,
    si: usize,
    scenario: &Scenario,
    warnings: &mut Vec<String>,
    out: &mut Vec<(String, String)>,
) -> anyhow::Result<()> {
    let name = &cx.scenarios[si];
    let file = format!("scenario-{name}.svg");
    charts::scenario_map(&cx.dir.join(&file), name, &scenario.problem)?;
    out.push((file, format!("The map of {name}")));
    let mut panels = Vec::new();
    let mut paths = Vec::new();
    for (pi, label) in cx.planners_on(si) {
        let Some(first) = cx.first_trial(name, label) else {
            warnings.push(format!("no recorded trial 0 of {label} on {name}"));
            continue;
        };
        if !first.drawn.is_empty() {
            let valid = cx
                .records
                .iter()
                .find(|r| &r.scenario == name && r.planner == label && r.trial == 0)
                .is_some_and(|r| r.valid);
            let drawn = first.drawn.iter().map(|&p| p.into()).collect();
            paths.push((label.to_string(), pi, drawn, valid));
        }
        if let Some(construction) = &first.construction {
            let graph = construction
                .graph()
                .with_context(|| format!("the recorded construction of {label} on {name}"))?;
            panels.push((label.to_string(), graph));
        }
    }
    if !panels.is_empty() {
        let file = format!("dccppa-path-{name}.svg");
        let refs: Vec<(&str, &planner_core::Graph)> =
            panels.iter().map(|(l, g)| (l.as_str(), g)).collect();
        charts::dccppa_construction(&cx.dir.join(&file), name, &scenario.problem, &refs)?;
        out.push((file, format!("DCCPPA's trial 0 on {name} as constructed")));
    }
    let file = format!("paths-{name}.svg");
    charts::paths_overlay(&cx.dir.join(&file), name, &scenario.problem, &paths)?;
    out.push((file, format!("Trial 0 of every planner on {name}")));
    Ok(())
}

/// Table III as bars: each planner's reported count in trials 0-9.
pub(super) fn trial_bars(
    cx: &Inputs<'_>,
    si: usize,
    out: &mut Vec<(String, String)>,
) -> anyhow::Result<()> {
    let name = &cx.scenarios[si];
    let shown = cx.meta.identity.trials.min(10) as usize;
    let bars: Vec<(String, usize, Vec<f64>)> = cx
        .planners_on(si)
        .into_iter()
        .map(|(pi, label)| {
            let rows = rows_of(cx, name, label);
            let v = (0..shown as u64)
                .map(|t| {
                    rows.iter()
                        .find(|r| r.trial == t)
                        .map_or(0.0, |r| r.reported_nodes as f64)
                })
                .collect();
            (label.to_string(), pi, v)
        })
        .collect();
    let file = format!("trials-{name}.svg");
    charts::trial_bars(
        &cx.dir.join(&file),
        &format!(
            "Reported count per trial on {name} (trials 0-{}, log scale)",
            shown - 1
        ),
        "reported count (each planner's own definition)",
        &bars,
    )?;
    out.push((
        file,
        format!(
            "Table III as bars: each planner's reported count, trials 0-{} on {name}",
            shown - 1
        ),
    ));
    Ok(())
}

/// A box plot per metric of [`BOXES`] over the planners that ran on scenario `si`.
pub(super) fn box_plots(
    cx: &Inputs<'_>,
    si: usize,
    out: &mut Vec<(String, String)>,
) -> anyhow::Result<()> {
    let name = &cx.scenarios[si];
    for (metric_name, title, axis) in BOXES {
        let metric = metric(metric_name).expect("box metrics are summarized metrics");
        let series: Vec<(String, usize, Vec<f64>)> = cx
            .planners_on(si)
            .into_iter()
            .map(|(pi, label)| {
                let mut v: Vec<f64> = values(metric, &rows_of(cx, name, label))
                    .into_iter()
                    .filter(|x| x.is_finite())
                    .collect();
                v.sort_by(f64::total_cmp);
                (label.to_string(), pi, v)
            })
            .collect();
        let file = format!("box-{metric_name}-{name}.svg");
        charts::box_plot(
            &cx.dir.join(&file),
            &format!("{title} on {name}"),
            axis,
            &series,
        )?;
        out.push((file, format!("{title} per planner on {name}")));
    }
    Ok(())
}
