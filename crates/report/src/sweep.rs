//! The report's sweep section: for each swept quantity, success rate, CPU time and length ratio
//! (and on moving maps the arrival ratio) against it, a line per planner, each point with its
//! 95 % interval, as charts and a table; and its series section: the same figures pooled over
//! each series of scenarios named alike but for a trailing `-N` that is not a sweep (the
//! problems of one Moving AI map).
//!
//! Design choices: a map family's sweep pools, at each swept value, every trial of every map
//! generated with that value (maps share their seeds across values, so the lines compare like
//! with like); a planner parameter's sweep pools a variant's trials over the scenarios it runs
//! on, one line per base planner. Success is the share of trials with a valid path, with the
//! Wilson interval; CPU time and length ratio are medians with the sign-test interval
//! ([`median_ci`]), the length ratio over valid paths only. Where a point pools several
//! problems, its interval is instead the two-stage bootstrap over problems, then trials
//! ([`crate::cluster`]): trials of one map share its difficulty and are not independent draws.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use crate::charts::{self, SweepLine, SweepPoint};
use crate::cluster;
use crate::stats::{median_ci, quantile, wilson};
use results::directory::Identity;
use results::record::{TrialRecord, TrialStatus};
use results::trial_table::TrialTable;

/// What is drawn against a swept value.
struct Quantity {
    /// File-name part and table heading.
    name: &'static str,
    /// The axis description.
    axis: &'static str,
    /// Column heading in the tables.
    heading: &'static str,
    /// Decimals in the tables.
    digits: usize,
    /// Whether it is a timing (machine-dependent, so shown in the report's timing section).
    timing: bool,
    /// Whether it is shown only when some trial of the run has a value (arrival times exist on
    /// moving maps only, so a static run's report keeps its three quantities).
    optional: bool,
    /// The estimate and interval over some trials, `None` when none has a value.
    estimate: fn(&[&TrialRecord]) -> Option<SweepPoint>,
}

const QUANTITIES: [Quantity; 4] = [
    Quantity {
        name: "success",
        axis: "valid paths (share of trials)",
        heading: "valid paths [95 % CI]",
        digits: 3,
        timing: false,
        optional: false,
        estimate: success,
    },
    Quantity {
        name: "cpu",
        axis: "CPU time of plan, median (µs)",
        heading: "CPU µs median [95 % CI]",
        digits: 1,
        timing: true,
        optional: false,
        estimate: cpu,
    },
    Quantity {
        name: "length-ratio",
        axis: "path length / optimum, median over valid paths",
        heading: "length ratio median [95 % CI]",
        digits: 3,
        timing: false,
        optional: false,
        estimate: length_ratio,
    },
    Quantity {
        name: "arrival-ratio",
        axis: "arrival time / straight-line time, median over valid paths",
        heading: "arrival ratio median [95 % CI]",
        digits: 3,
        timing: false,
        optional: true,
        estimate: arrival_ratio,
    },
];

/// The quantities a run's report shows: the optional ones only when some trial has a value.
fn shown_quantities(records: &TrialTable) -> Vec<&'static Quantity> {
    let has_arrival = records.iter().any(|r| r.arrival_ratio.is_some());
    QUANTITIES
        .iter()
        .filter(|q| !q.optional || has_arrival)
        .collect()
}

fn success(rows: &[&TrialRecord]) -> Option<SweepPoint> {
    let solved = |r: &&TrialRecord| f64::from(u8::from(r.status == TrialStatus::Solved && r.valid));
    let clusters: Vec<Vec<f64>> = by_problem(rows)
        .iter()
        .map(|trials| trials.iter().map(solved).collect())
        .collect();
    let n = rows.len() as u64;
    let good = clusters.iter().flatten().sum::<f64>();
    let (low, high) = match clusters.len() {
        1 => wilson(good as u64, n),
        _ => cluster::pooled_ci(&clusters, cluster::mean),
    };
    (n > 0).then(|| SweepPoint {
        x: 0.0,
        y: good / n as f64,
        low,
        high,
    })
}

/// `rows` grouped by the problem (scenario) they were run on, in name order.
fn by_problem<'a>(rows: &[&'a TrialRecord]) -> Vec<Vec<&'a TrialRecord>> {
    let mut groups: BTreeMap<&str, Vec<&TrialRecord>> = BTreeMap::new();
    for r in rows {
        groups.entry(r.scenario.as_str()).or_default().push(r);
    }
    groups.into_values().collect()
}

/// The median of the values pooled over problems, with the sign-test interval for one problem
/// and the two-stage bootstrap's for several.
fn median_point(mut clusters: Vec<Vec<f64>>) -> Option<SweepPoint> {
    for values in &mut clusters {
        values.retain(|v| v.is_finite());
    }
    clusters.retain(|values| !values.is_empty());
    let mut values: Vec<f64> = clusters.concat();
    values.sort_by(f64::total_cmp);
    let (low, high) = match clusters.len() {
        1 => median_ci(&values)?,
        _ => cluster::pooled_ci(&clusters, cluster::median),
    };
    (!values.is_empty()).then(|| SweepPoint {
        x: 0.0,
        y: quantile(&values, 0.5),
        low,
        high,
    })
}

fn cpu(rows: &[&TrialRecord]) -> Option<SweepPoint> {
    median_point(
        by_problem(rows)
            .iter()
            .map(|trials| trials.iter().filter_map(|r| r.cpu_us).collect())
            .collect(),
    )
}

fn length_ratio(rows: &[&TrialRecord]) -> Option<SweepPoint> {
    summarized_median("length_ratio", rows)
}

fn arrival_ratio(rows: &[&TrialRecord]) -> Option<SweepPoint> {
    summarized_median("arrival_ratio", rows)
}

/// The median of a `summary.csv` metric over the trials it is defined on among `rows` (valid
/// paths, for a path metric), as `summary.csv` counts them, pooled over problems.
fn summarized_median(name: &str, rows: &[&TrialRecord]) -> Option<SweepPoint> {
    let metric = crate::summary::metric(name)?;
    median_point(
        by_problem(rows)
            .iter()
            .map(|trials| crate::summary::values(metric, trials.iter().copied()))
            .collect(),
    )
}

/// A line's trials at each swept value.
type Points<'a> = BTreeMap<Value, Vec<&'a TrialRecord>>;

/// A line: its label, its planner's index in the experiment (its place) and its points.
type Line<'a> = (String, usize, Points<'a>);

/// One swept quantity: its title, its key, and for each line its trials at each swept value.
struct Axis<'a> {
    title: String,
    key: String,
    lines: Vec<Line<'a>>,
}

/// A swept value as a map key (finite numbers, ordered by `total_cmp`).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Value(f64);

impl Eq for Value {}

impl PartialOrd for Value {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Value {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}

/// The axes of a run: each family key that takes several values (lines: planners), then each
/// planner key (lines: base planners).
fn axes<'a>(identity: &Identity, records: &'a TrialTable) -> Vec<Axis<'a>> {
    let scenario_value: Vec<Option<&results::sweep::Sweep>> = identity
        .scenarios
        .iter()
        .map(|s| s.sweep.as_ref())
        .collect();
    let planner_value: Vec<Option<&results::sweep::Sweep>> =
        identity.planners.iter().map(|p| p.sweep.as_ref()).collect();
    let scenario_index: BTreeMap<&str, usize> = identity
        .scenarios
        .iter()
        .enumerate()
        .map(|(i, s)| (s.name.as_str(), i))
        .collect();
    let planner_index: BTreeMap<&str, usize> = identity
        .planners
        .iter()
        .enumerate()
        .map(|(i, p)| (p.label.as_str(), i))
        .collect();
    let mut found = Vec::new();
    for ((family, key), members) in results::sweep::axes(&scenario_value) {
        let value_of: BTreeMap<usize, f64> = members.into_iter().collect();
        let mut lines: BTreeMap<usize, Points<'_>> = BTreeMap::new();
        for r in records.iter() {
            let (Some(&si), Some(&pi)) = (
                scenario_index.get(r.scenario.as_str()),
                planner_index.get(r.planner.as_str()),
            ) else {
                continue;
            };
            if let Some(&x) = value_of.get(&si) {
                lines
                    .entry(pi)
                    .or_default()
                    .entry(Value(x))
                    .or_default()
                    .push(r);
            }
        }
        found.push(Axis {
            title: format!("{family} maps"),
            key,
            lines: lines
                .into_iter()
                .map(|(pi, points)| (identity.planners[pi].label.clone(), pi, points))
                .collect(),
        });
    }
    let mut by_key: BTreeMap<String, Vec<Line<'_>>> = BTreeMap::new();
    for ((base, key), members) in results::sweep::axes(&planner_value) {
        let mut points: Points<'_> = BTreeMap::new();
        let value_of: BTreeMap<usize, f64> = members.iter().copied().collect();
        for r in records.iter() {
            if let Some(x) = planner_index
                .get(r.planner.as_str())
                .and_then(|pi| value_of.get(pi))
            {
                points.entry(Value(*x)).or_default().push(r);
            }
        }
        by_key
            .entry(key)
            .or_default()
            .push((base, members[0].0, points));
    }
    for (key, lines) in by_key {
        found.push(Axis {
            title: "planner parameter".to_string(),
            key,
            lines,
        });
    }
    found
}

/// The report's sweep parts (empty without sweeps), drawing their charts into `dir`.
pub struct SweepSection {
    /// Success and length ratio against each swept quantity.
    pub results: String,
    /// CPU time against each swept quantity, for the timing section.
    pub timing: String,
    /// The chart files written.
    pub files: Vec<String>,
}

/// Draws every sweep chart into `dir` and writes the two parts of the section.
pub fn section(
    dir: &Path,
    identity: &Identity,
    records: &TrialTable,
) -> anyhow::Result<SweepSection> {
    let axes = axes(identity, records);
    let quantities = shown_quantities(records);
    let (results, timing) = series_tables(identity, records, &quantities);
    let mut out = SweepSection {
        results,
        timing,
        files: Vec::new(),
    };
    if axes.is_empty() {
        return Ok(out);
    }
    out.results.push_str(
        "## Sweeps\n\nEach swept quantity against the planners: success is the share of trials \
         with a valid path (bars: Wilson 95 % interval); length ratio (path length over the \
         point robot's optimum, valid paths only; for a Dubins planner the optimum is a lower \
         bound) is a median with a distribution-free 95 % interval (sign-test ranks). A map \
         family's value pools every map generated with it; maps share their seeds across \
         values. Where a point pools several problems (the maps of a family at one value, a \
         parameter's setting over its maps), its interval is instead a two-stage bootstrap: \
         problems resampled with replacement, then trials within each (1000 resamples, \
         percentile interval), because trials of one map share its difficulty. CPU time \
         against the same quantities is in the timing section.\n\n",
    );
    if quantities.iter().any(|q| q.optional) {
        out.results.push_str(
            "Obstacles move on these maps. Arrival ratio is a valid path's arrival time over its \
             lower bound, the straight-line distance to the goal region at top speed (median, \
             interval as for length); the length ratio is over the optimum of the map frozen at \
             t = 0, which a path through the space the obstacles leave can beat.\n\n",
        );
    }
    out.timing.push_str(
        "### CPU time in the sweeps\n\nMedians with a distribution-free 95 % interval.\n\n",
    );
    for axis in &axes {
        let heading = format!("### {} against `{}`\n\n", axis.title, axis.key);
        out.results.push_str(&heading);
        out.timing.push_str(&heading.replacen("###", "####", 1));
        for timing in [false, true] {
            let md = if timing {
                &mut out.timing
            } else {
                &mut out.results
            };
            for q in quantities.iter().filter(|q| q.timing == timing) {
                let file = chart(dir, axis, q)?;
                writeln!(
                    md,
                    "![{}: {} against {}]({file})\n",
                    axis.title, q.name, axis.key
                )?;
                out.files.push(file);
            }
            table(axis, &quantities, timing, md)?;
            trends(axis, &quantities, timing, md)?;
        }
    }
    Ok(out)
}

/// One sentence per line: each quantity at the smallest and the largest swept value.
fn trends(
    axis: &Axis<'_>,
    quantities: &[&Quantity],
    timing: bool,
    md: &mut String,
) -> std::fmt::Result {
    for (label, _, points) in &axis.lines {
        let (Some((first, a)), Some((last, b))) = (points.iter().next(), points.iter().last())
        else {
            continue;
        };
        if first == last {
            continue;
        }
        let changes: Vec<String> = quantities
            .iter()
            .filter(|q| q.timing == timing)
            .filter_map(|q| {
                let (from, to) = ((q.estimate)(a)?, (q.estimate)(b)?);
                let d = q.digits;
                Some(format!(
                    "{} {:.d$} → {:.d$}",
                    q.heading.split(" [").next()?,
                    from.y,
                    to.y
                ))
            })
            .collect();
        if !changes.is_empty() {
            writeln!(
                md,
                "- {label}, from {} = {} to {}: {}.",
                axis.key,
                first.0,
                last.0,
                changes.join("; ")
            )?;
        }
    }
    md.push('\n');
    Ok(())
}

/// Series of scenarios that are not a swept family (the problems of one Moving AI map, the maps
/// of a family with nothing swept): each planner's trials pooled per series, as one table for
/// the results part and one for timing.
fn series_tables(
    identity: &Identity,
    records: &TrialTable,
    quantities: &[&Quantity],
) -> (String, String) {
    let mut series: Vec<(&str, Vec<&str>)> = Vec::new();
    for s in identity.scenarios.iter().filter(|s| s.sweep.is_none()) {
        let key = results::sweep::series_of(&s.name);
        match series.iter_mut().find(|(k, _)| *k == key) {
            Some((_, names)) => names.push(&s.name),
            None => series.push((key, vec![&s.name])),
        }
    }
    series.retain(|(_, names)| names.len() > 1);
    if series.is_empty() {
        return (String::new(), String::new());
    }
    let mut parts = [String::new(), String::new()];
    for (part, timing) in parts.iter_mut().zip([false, true]) {
        let shown: Vec<&Quantity> = quantities
            .iter()
            .copied()
            .filter(|q| q.timing == timing)
            .collect();
        let headings: Vec<&str> = shown.iter().map(|q| q.heading).collect();
        part.push_str(if timing {
            "### CPU time by series\n\n"
        } else {
            "## Series\n\nScenarios named alike but for a trailing `-N` (the problems of one \
             Moving AI map, the maps of one family), each planner's trials pooled over them; \
             intervals from the two-stage bootstrap over problems, then trials, as in the \
             sweeps.\n\n"
        });
        let _ = writeln!(
            part,
            "| series | scenarios | planner | trials | {} |\n|---|---:|---|---:|{}",
            headings.join(" | "),
            "---|".repeat(shown.len())
        );
        for (key, names) in &series {
            for p in &identity.planners {
                let rows: Vec<&TrialRecord> = records
                    .iter()
                    .filter(|r| r.planner == p.label && names.contains(&r.scenario.as_str()))
                    .collect();
                if rows.is_empty() {
                    continue;
                }
                let cells: Vec<String> = shown.iter().map(|q| cell(q, &rows)).collect();
                let _ = writeln!(
                    part,
                    "| {key} | {} | {} | {} | {} |",
                    names.len(),
                    p.label,
                    rows.len(),
                    cells.join(" | ")
                );
            }
        }
        part.push('\n');
    }
    let [results, timing] = parts;
    (results, timing)
}

/// A quantity's estimate and interval over `rows`, or a dash.
fn cell(q: &Quantity, rows: &[&TrialRecord]) -> String {
    match (q.estimate)(rows) {
        Some(p) => {
            let d = q.digits;
            format!("{:.d$} [{:.d$}, {:.d$}]", p.y, p.low, p.high)
        }
        None => "–".to_string(),
    }
}

/// Draws one quantity of one axis, returning the file's name.
fn chart(dir: &Path, axis: &Axis<'_>, q: &Quantity) -> anyhow::Result<String> {
    let lines: Vec<SweepLine> = axis
        .lines
        .iter()
        .map(|(label, _, points)| SweepLine {
            label: label.clone(),
            points: points
                .iter()
                .filter_map(|(x, rows)| (q.estimate)(rows).map(|p| SweepPoint { x: x.0, ..p }))
                .collect(),
        })
        .collect();
    let file = format!("sweep-{}-{}-{}.svg", q.name, slug(&axis.title), axis.key);
    let caption = format!("{}: {} against {}", axis.title, q.name, axis.key);
    charts::sweep(&dir.join(&file), &caption, (&axis.key, q.axis), &lines)?;
    Ok(file)
}

/// Each line's estimates (the timing ones or the others) at each swept value, with trial counts.
fn table(
    axis: &Axis<'_>,
    quantities: &[&Quantity],
    timing: bool,
    md: &mut String,
) -> std::fmt::Result {
    let shown: Vec<&Quantity> = quantities
        .iter()
        .copied()
        .filter(|q| q.timing == timing)
        .collect();
    let headings: Vec<&str> = shown.iter().map(|q| q.heading).collect();
    writeln!(
        md,
        "| line | {} | trials | {} |\n|---|---:|---:|{}",
        axis.key,
        headings.join(" | "),
        "---|".repeat(shown.len())
    )?;
    for (label, _, points) in &axis.lines {
        for (x, rows) in points {
            let cells: Vec<String> = shown.iter().map(|q| cell(q, rows)).collect();
            writeln!(
                md,
                "| {label} | {} | {} | {} |",
                x.0,
                rows.len(),
                cells.join(" | ")
            )?;
        }
    }
    md.push('\n');
    Ok(())
}

fn slug(title: &str) -> String {
    title.replace(' ', "-")
}
