//! The charts of one scenario: which ones a report draws and from which rows.
//!
//! Design choice: the drawing itself is in [`crate::charts`]; this module only chooses the data
//! (the scenario copy the run recorded, the recorded trials' paths, the metrics' values) and one
//! axis scale per metric for every scenario of the report, so the same metric reads the same
//! way in every chart.

use anyhow::Context;
use scenario::{Scenario, SourceFile};

use crate::charts::{self, Scale};
use crate::convergence::{Axis, convergence_of};
use crate::inputs::{Inputs, rows_of, summary_row};
use crate::summary::{Metric, invalid_values, metric, values};
use results::figures::FirstTrial;
use results::record::TrialStatus;
use results::scenarios::verified_copy;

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
    let path = verified_copy(cx.dir, &cx.meta.identity.scenarios[si])?;
    let source =
        SourceFile::read(&path).map_err(|e| format!("no copy of the scenario file: {e}"))?;
    Scenario::from_source(&source).map_err(|e| format!("cannot load {}: {e}", path.display()))
}

/// Draws the charts of scenario `si`; returns (file, caption) pairs.
pub(super) fn draw_scenario_charts(
    cx: &Inputs<'_>,
    si: usize,
    warnings: &mut Vec<String>,
) -> anyhow::Result<Vec<(String, String)>> {
    let name = &cx.scenarios[si];
    let mut out = Vec::new();
    let scenario = scenario_of(cx, si);
    match &scenario {
        Ok(scenario) => map_charts(cx, si, scenario, warnings, &mut out)?,
        Err(why) => warnings.push(format!("no map charts for {name}: {why}")),
    }
    for section in crate::sections::active(cx) {
        section.charts(cx, si, &mut out)?;
    }
    rates_chart(cx, si, &mut out)?;
    box_plots(cx, si, &mut out)?;
    effort_chart(cx, si, &mut out)?;
    let dubins = scenario
        .as_ref()
        .is_ok_and(|s| s.problem.turning_radius.is_some());
    convergence_charts(cx, si, dubins, &mut out)?;
    crate::arena::chart(cx, si, &mut out)?;
    Ok(out)
}

/// The convergence charts of scenario `si`, against iterations and against time (recorded, or
/// estimated for files without it), with
/// the optimum, PRM*'s median and the peers' figures as reference lines.
fn convergence_charts(
    cx: &Inputs<'_>,
    si: usize,
    dubins: bool,
    out: &mut Vec<(String, String)>,
) -> anyhow::Result<()> {
    let name = &cx.scenarios[si];
    let timed = crate::convergence::recorded_times(cx, si);
    let (time_desc, time_words) = if timed {
        (
            "time since planning began (µs, log scale; recorded at each improvement)",
            "time",
        )
    } else {
        (
            "estimated CPU time (µs, log scale; even cost per iteration assumed)",
            "estimated time",
        )
    };
    for (axis, suffix, x_desc, log) in [
        (Axis::Iterations, "", "iteration", false),
        (Axis::Time, "-time", time_desc, true),
    ] {
        let curves: Vec<charts::Convergence> = cx
            .planners_on(si)
            .into_iter()
            .filter_map(|(pi, _)| convergence_of(cx, si, pi, axis))
            .collect();
        if curves.is_empty() {
            return Ok(());
        }
        let plotted: Vec<&str> = curves.iter().map(|c| c.label.as_str()).collect();
        let references = references(cx, si, dubins, &plotted);
        let file = format!("convergence-{name}{suffix}.svg");
        let against = if log { time_words } else { "iterations" };
        let caption = format!("Best path length over {against} on {name}");
        charts::convergence(
            &cx.dir.join(&file),
            &caption,
            (x_desc, log),
            &curves,
            &references,
        )?;
        out.push((
            file,
            format!(
                "How the anytime planners' best path shortens over {against} on {name}: median \
                 and quartiles over trials, with reference lengths"
            ),
        ));
    }
    Ok(())
}

/// The lengths a convergence chart of the `plotted` planners is read against on scenario `si`:
/// the optimum, PRM*'s median, and the peers' figures for the plotted planners.
fn references(
    cx: &Inputs<'_>,
    si: usize,
    dubins: bool,
    plotted: &[&str],
) -> Vec<charts::Reference> {
    let name = &cx.scenarios[si];
    let mut out = Vec::new();
    let optimum = (0..cx.planners.len())
        .find_map(|pi| cx.trials.pair(si, pi).first())
        .and_then(|r| r.optimal_length);
    if let Some(value) = optimum {
        let label = if dubins {
            "point-robot optimum (a lower bound)"
        } else {
            "optimum (exact)"
        };
        out.push(charts::Reference {
            label: label.to_string(),
            value,
            planner: None,
        });
    }
    for (pi, label) in cx.planners_on(si) {
        let id = &cx.meta.identity.planners[pi].id;
        if id.starts_with("prm-star")
            && let Some(value) = summary_row(cx, name, label, "path_length").and_then(|r| r.median)
        {
            out.push(charts::Reference {
                label: format!("{label} median"),
                value,
                planner: Some(label.to_string()),
            });
        }
    }
    for section in crate::sections::active(cx) {
        section.references(cx, si, plotted, &mut out);
    }
    out
}

/// Whether planner `label`'s rows were imported from another tool (`harness import`).
fn imported(cx: &Inputs<'_>, label: &str) -> bool {
    cx.meta
        .identity
        .planners
        .iter()
        .any(|p| p.label == label && p.id == results::IMPORTED_ID)
}

/// The map, DCCPPA's construction and the recorded trials' paths of every planner on scenario
/// `si`, from what the run recorded.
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
    for (_, label) in cx.planners_on(si) {
        let Some(first) = cx.first_trial(name, label) else {
            // Runs imported from another tool have no paths to draw; our own always do.
            if !imported(cx, label) {
                warnings.push(format!("no recorded trial 0 of {label} on {name}"));
            }
            continue;
        };
        paths.push(drawn_paths(cx, name, label, first));
        if let Some(construction) = &first.construction {
            panels.push((label, construction));
        }
    }
    if !panels.is_empty() {
        let file = format!("dccppa-path-{name}.svg");
        charts::dccppa_construction(&cx.dir.join(&file), name, &scenario.problem, &panels)
            .with_context(|| format!("the recorded constructions on {name}"))?;
        out.push((file, format!("DCCPPA's trial 0 on {name} as constructed")));
    }
    let file = format!("paths-{name}.svg");
    charts::paths_overlay(&cx.dir.join(&file), name, &scenario.problem, &paths)?;
    out.push((
        file,
        format!("The first trials' paths of every planner on {name}, rejected ones marked"),
    ));
    Ok(())
}

/// Trial 0's path and the later recorded ones of a pair, each with the judge's verdict.
fn drawn_paths(
    cx: &Inputs<'_>,
    scenario: &str,
    label: &str,
    first: &FirstTrial,
) -> charts::PlannerPaths {
    let rows = rows_of(cx, scenario, label);
    let record = |trial: u64| rows.iter().find(|r| r.trial == trial);
    let mut paths = Vec::new();
    // A failed trial's partial path is no answer: only solved trials are drawn.
    let mut push = |trial: u64, points: &[[f64; 2]], crossing: &[u32]| {
        if let Some(r) = record(trial).filter(|r| r.status == TrialStatus::Solved)
            && !points.is_empty()
        {
            paths.push(charts::DrawnPath {
                points: points.iter().map(|&p| p.into()).collect(),
                valid: r.valid,
                crossing: crossing.to_vec(),
            });
        }
    };
    push(0, &first.drawn, &first.crossing);
    for later in cx.figures.iter().flat_map(|f| &f.later_trials) {
        if later.scenario == scenario && later.planner == label {
            push(later.trial, &later.drawn, &later.crossing);
        }
    }
    charts::PlannerPaths {
        label: label.to_string(),
        paths,
    }
}

/// The success and validity rates of every planner on scenario `si`, with Wilson intervals.
fn rates_chart(cx: &Inputs<'_>, si: usize, out: &mut Vec<(String, String)>) -> anyhow::Result<()> {
    let name = &cx.scenarios[si];
    let estimate = |label: &str, m: &str| {
        let r = summary_row(cx, name, label, m)?;
        Some(charts::Estimate {
            value: r.mean?,
            low: r.ci_low?,
            high: r.ci_high?,
        })
    };
    let series: Vec<charts::RateSeries> = cx
        .planners_on(si)
        .into_iter()
        .filter_map(|(_, label)| {
            Some(charts::RateSeries {
                label: label.to_string(),
                solved: estimate(label, "success_rate")?,
                valid: estimate(label, "valid_rate")?,
            })
        })
        .collect();
    let file = format!("rates-{name}.svg");
    charts::rates(
        &cx.dir.join(&file),
        &format!("Trials solved and with a valid path on {name}"),
        &series,
    )?;
    out.push((
        file,
        format!("Share of trials solved and with a valid path per planner on {name} (Wilson 95 %)"),
    ));
    Ok(())
}

/// CPU time against path quality on scenario `si`: length over the optimum when the run knows
/// one, else path length, both over valid paths.
fn effort_chart(cx: &Inputs<'_>, si: usize, out: &mut Vec<(String, String)>) -> anyhow::Result<()> {
    let name = &cx.scenarios[si];
    let quartiles = |m: &Metric, label: &str| {
        let mut v = values(m, rows_of(cx, name, label));
        v.retain(|x| x.is_finite());
        v.sort_by(f64::total_cmp);
        (!v.is_empty()).then(|| charts::Quartiles {
            q1: crate::stats::quantile(&v, 0.25),
            median: crate::stats::quantile(&v, 0.5),
            q3: crate::stats::quantile(&v, 0.75),
        })
    };
    let ratio = metric("length_ratio").expect("length_ratio is summarized");
    let length = metric("path_length").expect("path_length is summarized");
    let cpu = metric("cpu_us").expect("cpu_us is summarized");
    let with_ratio = cx
        .planners_on(si)
        .iter()
        .any(|(_, l)| quartiles(ratio, l).is_some());
    let (quality, y_desc) = if with_ratio {
        (ratio, "path length / optimum, valid paths")
    } else {
        (length, "path length (world units), valid paths")
    };
    let points: Vec<charts::EffortPoint> = cx
        .planners_on(si)
        .into_iter()
        .filter_map(|(_, label)| {
            Some(charts::EffortPoint {
                label: label.to_string(),
                cpu: quartiles(cpu, label)?,
                quality: quartiles(quality, label)?,
            })
        })
        .collect();
    if points.is_empty() {
        return Ok(());
    }
    let file = format!("cpu-length-{name}.svg");
    charts::effort_quality(
        &cx.dir.join(&file),
        &format!("CPU time against path quality on {name} (medians, quartile whiskers)"),
        y_desc,
        &points,
    )?;
    out.push((
        file,
        format!("CPU time against path quality per planner on {name}: lower left is better"),
    ));
    Ok(())
}

/// Metrics whose values are counts.
const COUNTS: [&str; 6] = [
    "reported_nodes",
    "path_nodes",
    "samples",
    "vertices",
    "edges",
    "collision_checks",
];

/// The axis of `metric` for every chart of the report: logarithmic when its values over every
/// drawn scenario span more than [`charts::needs_log`] allows.
fn scale_of(cx: &Inputs<'_>, metric: &Metric) -> Scale {
    let all = cx
        .scenarios
        .iter()
        .enumerate()
        .filter(|(si, _)| cx.in_full[*si])
        .flat_map(|(si, name)| {
            cx.planners_on(si)
                .into_iter()
                .flat_map(move |(_, label)| values(metric, rows_of(cx, name, label)))
        });
    Scale {
        log: charts::needs_log(all),
        counts: COUNTS.contains(&metric.name),
    }
}

/// A box plot per metric of [`BOXES`] over the planners that ran on scenario `si`, rejected
/// paths apart.
pub(super) fn box_plots(
    cx: &Inputs<'_>,
    si: usize,
    out: &mut Vec<(String, String)>,
) -> anyhow::Result<()> {
    let name = &cx.scenarios[si];
    for (metric_name, title, axis) in BOXES {
        let metric = metric(metric_name).expect("box metrics are summarized metrics");
        let series: Vec<charts::BoxSeries> = cx
            .planners_on(si)
            .into_iter()
            .map(|(_, label)| {
                let rows = rows_of(cx, name, label);
                let finite_sorted = |mut v: Vec<f64>| {
                    v.retain(|x| x.is_finite());
                    v.sort_by(f64::total_cmp);
                    v
                };
                charts::BoxSeries {
                    label: label.to_string(),
                    values: finite_sorted(values(metric, rows)),
                    rejected: finite_sorted(invalid_values(metric, rows)),
                }
            })
            .collect();
        let file = format!("box-{metric_name}-{name}.svg");
        charts::box_plot(
            &cx.dir.join(&file),
            &format!("{title} on {name}"),
            axis,
            &series,
            scale_of(cx, metric),
        )?;
        out.push((file, format!("{title} per planner on {name}")));
    }
    Ok(())
}
