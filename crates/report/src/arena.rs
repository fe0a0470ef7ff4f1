//! Planner Arena's curves, from one run: for every budget up to what the run spent, the share
//! of a planner's trials solved within it and the median cost over the optimum of those solved
//! by then, in CPU time and in collision checks (the machine-free measure).
//!
//! Design choice: a trial is solved within budget `b` when its path is valid and its first
//! solution (the first row of its progress in `convergence.csv`) came at most `b` into it; its
//! cost at `b` is the last progress row within `b`. A trial that a limit stopped (its
//! `stopped_by` a count, the CPU time or the time limit) says nothing past where it stopped, so
//! a planner's curve ends at the least effort any of its limit-stopped trials spent: past that
//! point its share is not known. A trial that stopped by its answer or its own failure is final.
//!
//! Curves are drawn per scenario and per series of problems (the maps of a family at one value,
//! the problems of one Moving AI map), a series pooling its problems' trials; a pooled figure's
//! band is the two-stage bootstrap over problems, then trials ([`crate::cluster`]), a single
//! problem's the Wilson interval (success) and the sign-test interval (median).

use std::collections::BTreeMap;

use results::StoppedBy;
use results::record::{TraceRow, TrialRecord};

use std::fmt::Write as _;

use rayon::prelude::*;

use crate::charts::{self, BudgetLine, BudgetPanel, BudgetPoint};
use crate::cluster;
use crate::format::num;
use crate::inputs::{Inputs, rows_of};
use crate::stats::{median_ci, wilson};

/// What a budget counts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Measure {
    /// CPU time of `plan`, µs (machine-dependent).
    CpuTime,
    /// Collision checks.
    Checks,
}

impl Measure {
    /// Both measures, CPU time first.
    pub(crate) const ALL: [Measure; 2] = [Measure::CpuTime, Measure::Checks];

    /// A progress row's spend.
    fn at(self, row: &TraceRow) -> Option<f64> {
        match self {
            Measure::CpuTime => row.elapsed_us,
            Measure::Checks => row.collision_checks.map(|c| c as f64),
        }
    }

    /// A whole trial's spend.
    fn of(self, trial: &TrialRecord) -> Option<f64> {
        match self {
            Measure::CpuTime => trial.cpu_us,
            Measure::Checks => trial.collision_checks.map(|c| c as f64),
        }
    }

    /// The axis text.
    pub(crate) fn axis(self) -> &'static str {
        match self {
            Measure::CpuTime => "CPU time budget (µs, log scale; machine-dependent)",
            Measure::Checks => "collision-check budget (log scale)",
        }
    }
}

/// One planner's trials on one scenario as the curves read them: each trial's progress as
/// (spend, cost) in order, whether its path is valid, its optimum, and its total spend when a
/// limit stopped it.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Trials {
    trials: Vec<TrialProgress>,
    /// How many problems the trials come from (numbered from 0).
    problems: usize,
}

#[derive(Clone, Debug, PartialEq)]
struct TrialProgress {
    /// The problem (scenario) of the trial, among the pooled ones.
    problem: usize,
    progress: Vec<(f64, f64)>,
    valid: bool,
    optimum: Option<f64>,
    censored_at: Option<f64>,
}

impl Trials {
    /// The trials of `rows` with their progress among `traces` (of the same pair), by `measure`;
    /// `None` when some progress row lacks that measure (a run from before it was recorded).
    pub(crate) fn of(rows: &[TrialRecord], traces: &[&TraceRow], measure: Measure) -> Option<Self> {
        let mut by_trial: BTreeMap<u64, Vec<(f64, f64)>> = BTreeMap::new();
        for t in traces {
            by_trial
                .entry(t.trial)
                .or_default()
                .push((measure.at(t)?, t.cost));
        }
        let trials = rows
            .iter()
            .map(|r| {
                let limited = matches!(
                    r.stopped_by,
                    Some(StoppedBy::Limit(_) | StoppedBy::TimeLimit)
                );
                TrialProgress {
                    problem: 0,
                    progress: by_trial.remove(&r.trial).unwrap_or_default(),
                    valid: r.valid,
                    optimum: r.optimal_length.filter(|&o| o > 0.0),
                    censored_at: limited.then(|| measure.of(r)).flatten(),
                }
            })
            .collect();
        Some(Self {
            trials,
            problems: 1,
        })
    }

    /// The trials of several problems, pooled, each remembering its problem.
    pub(crate) fn pooled(parts: Vec<Trials>) -> Self {
        let mut out = Self::default();
        for part in parts {
            let offset = out.problems;
            out.problems += part.problems;
            out.trials
                .extend(part.trials.into_iter().map(|t| TrialProgress {
                    problem: offset + t.problem,
                    ..t
                }));
        }
        out
    }

    /// A value per trial, grouped by problem.
    fn by_problem(&self, value: impl Fn(&TrialProgress) -> Option<f64>) -> Vec<Vec<f64>> {
        let mut clusters = vec![Vec::new(); self.problems];
        for t in &self.trials {
            if let Some(v) = value(t) {
                clusters[t.problem].push(v);
            }
        }
        clusters
    }

    /// Whether the trial is solved with a valid path within `budget`.
    fn solved_by(t: &TrialProgress, budget: f64) -> bool {
        t.valid && t.progress.first().is_some_and(|p| p.0 <= budget)
    }

    /// How many trials.
    pub(crate) fn len(&self) -> usize {
        self.trials.len()
    }

    /// The budget past which the share solved is not known: the least spend of a trial a limit
    /// stopped (none: known at every budget).
    pub(crate) fn known_up_to(&self) -> Option<f64> {
        self.trials
            .iter()
            .filter_map(|t| t.censored_at)
            .min_by(f64::total_cmp)
    }

    /// The least and the most spend of any progress row: where the curves have something to
    /// show.
    pub(crate) fn spread(&self) -> Option<(f64, f64)> {
        let spends = self
            .trials
            .iter()
            .flat_map(|t| t.progress.iter().map(|p| p.0));
        spends.fold(None, |acc, s| match acc {
            None => Some((s, s)),
            Some((lo, hi)) => Some((f64::min(lo, s), f64::max(hi, s))),
        })
    }

    /// How many trials are solved within `budget`, with a valid path.
    pub(crate) fn solved_within(&self, budget: f64) -> usize {
        self.trials
            .iter()
            .filter(|t| Self::solved_by(t, budget))
            .count()
    }

    /// The share solved within `budget`, with its 95 % interval: Wilson's for one problem, the
    /// two-stage bootstrap's for several.
    pub(crate) fn success(&self, budget: f64) -> (f64, (f64, f64)) {
        let (k, n) = (self.solved_within(budget), self.len());
        let interval = if self.problems > 1 {
            let solved = |t: &TrialProgress| Some(f64::from(u8::from(Self::solved_by(t, budget))));
            cluster::pooled_ci(&self.by_problem(solved), cluster::mean)
        } else {
            wilson(k as u64, n as u64)
        };
        (k as f64 / n.max(1) as f64, interval)
    }

    /// The median over the trials solved within `budget` of their best cost by then over their
    /// optimum (the cost itself where a trial has none), with a distribution-free 95 % interval;
    /// `None` when none is solved.
    pub(crate) fn cost(&self, budget: f64) -> Option<(f64, (f64, f64))> {
        let ratio = |t: &TrialProgress| {
            let best = t.progress.iter().take_while(|p| p.0 <= budget).last()?;
            t.valid.then(|| t.optimum.map_or(best.1, |o| best.1 / o))
        };
        let clusters = self.by_problem(ratio);
        let mut ratios: Vec<f64> = clusters.concat();
        ratios.sort_by(f64::total_cmp);
        let interval = if clusters.iter().filter(|c| !c.is_empty()).count() > 1 {
            cluster::pooled_ci(&clusters, cluster::median)
        } else {
            median_ci(&ratios)?
        };
        (!ratios.is_empty()).then(|| (crate::stats::quantile(&ratios, 0.5), interval))
    }

    /// Whether every solved trial has an optimum, so costs are ratios to it.
    pub(crate) fn against_optimum(&self) -> bool {
        self.trials
            .iter()
            .filter(|t| t.valid && !t.progress.is_empty())
            .all(|t| t.optimum.is_some())
    }
}

/// `points` budgets spaced evenly on a log scale from `lo` to `hi` (both included).
pub(crate) fn log_grid(lo: f64, hi: f64, points: usize) -> Vec<f64> {
    if !(lo > 0.0 && hi > lo) || points < 2 {
        return vec![lo.max(hi)];
    }
    let step = (hi / lo).ln() / (points - 1) as f64;
    (0..points)
        .map(|i| {
            if i + 1 == points {
                hi
            } else {
                lo * (step * i as f64).exp()
            }
        })
        .collect()
}

/// The trials of planner `pi` on scenario `si` by `measure` (`None`: a run from before every
/// planner recorded its progress with its counts).
pub(crate) fn pair(cx: &Inputs<'_>, si: usize, pi: usize, measure: Measure) -> Option<Trials> {
    let (scenario, label) = (&cx.scenarios[si], &cx.planners[pi]);
    let traces: Vec<&TraceRow> = cx
        .traces
        .iter()
        .filter(|r| &r.scenario == scenario && &r.planner == label)
        .collect();
    Trials::of(rows_of(cx, scenario, label), &traces, measure)
}

/// What one arena chart and table is drawn for: a scenario, or a series of problems pooled.
pub(crate) struct Group {
    /// The scenario's name, or the series'.
    pub(crate) name: String,
    /// Its scenarios' indices.
    pub(crate) members: Vec<usize>,
}

/// The groups a report draws curves for: each scenario drawn in full, except one that stands
/// first for a series of several problems in a run too large to draw every scenario, and each
/// series of several problems ([`results::sweep::series_of`]) after its first member.
pub(crate) fn groups(cx: &Inputs<'_>) -> Vec<Group> {
    let mut series: BTreeMap<&str, Vec<usize>> = BTreeMap::new();
    for (si, name) in cx.scenarios.iter().enumerate() {
        series
            .entry(results::sweep::series_of(name))
            .or_default()
            .push(si);
    }
    let every = cx.in_full.iter().all(|&f| f);
    let mut out = Vec::new();
    for (si, name) in cx.scenarios.iter().enumerate() {
        let members = &series[results::sweep::series_of(name)];
        if cx.in_full[si] && (every || members.len() == 1) {
            out.push(Group {
                name: name.clone(),
                members: vec![si],
            });
        }
        if members.len() > 1 && members[0] == si {
            out.push(Group {
                name: results::sweep::series_of(name).to_string(),
                members: members.clone(),
            });
        }
    }
    out
}

/// Each planner on `group`'s scenarios with its trials by `measure`, pooled over the ones it
/// ran on, or `None` when the run lacks the progress the curves read (every solved trial's,
/// with its counts).
pub(crate) fn planners_by(
    cx: &Inputs<'_>,
    group: &Group,
    measure: Measure,
) -> Option<Vec<(String, Trials)>> {
    let mut all: Vec<(usize, String, Vec<Trials>)> = Vec::new();
    for &si in &group.members {
        for (pi, label) in cx.planners_on(si) {
            let trials = pair(cx, si, pi, measure)?;
            match all.iter_mut().find(|(p, ..)| *p == pi) {
                Some((.., parts)) => parts.push(trials),
                None => all.push((pi, label.to_string(), vec![trials])),
            }
        }
    }
    all.sort_by_key(|(pi, ..)| *pi);
    // A run from before every planner recorded its progress has solved trials without any.
    let solved_without_progress = group.members.iter().any(|&si| {
        let scenario = &cx.scenarios[si];
        cx.planners_on(si).iter().any(|&(_, label)| {
            rows_of(cx, scenario, label).iter().any(|r| {
                let recorded = |t: &&TraceRow| {
                    &t.scenario == scenario && t.planner == label && t.trial == r.trial
                };
                r.valid && !cx.traces.iter().any(|t| recorded(&t))
            })
        })
    });
    let all: Vec<(String, Trials)> = all
        .into_iter()
        .map(|(_, label, parts)| (label, Trials::pooled(parts)))
        .collect();
    (!solved_without_progress && all.iter().any(|(_, t)| t.spread().is_some())).then_some(all)
}

/// Grid points per curve.
const CURVE_POINTS: usize = 48;

/// Where `trials`' curve ends: where a limit cut one of its trials off; a planner whose trials
/// all ended by their answer or their own failure is known at every budget.
pub(crate) fn end_of(trials: &Trials) -> f64 {
    trials.known_up_to().unwrap_or(f64::INFINITY)
}

/// The most any trial of `group` spent by `measure`: where the curves' axis ends.
fn most_spent(cx: &Inputs<'_>, group: &Group, measure: Measure) -> f64 {
    group
        .members
        .iter()
        .flat_map(|&si| {
            cx.planners_on(si)
                .into_iter()
                .flat_map(move |(_, label)| rows_of(cx, &cx.scenarios[si], label))
        })
        .filter_map(|r| measure.of(r))
        .fold(0.0, f64::max)
}

/// The success and cost panels of `measure` on `group`.
fn panels(cx: &Inputs<'_>, group: &Group, measure: Measure) -> Option<[BudgetPanel; 2]> {
    let planners = planners_by(cx, group, measure)?;
    let ends: Vec<f64> = planners.iter().map(|(_, t)| end_of(t)).collect();
    let lo = planners
        .iter()
        .filter_map(|(_, t)| t.spread().map(|s| s.0))
        .filter(|&s| s > 0.0)
        .fold(f64::INFINITY, f64::min);
    let hi = most_spent(cx, group, measure);
    let lo = if lo.is_finite() { lo.min(hi) } else { 1.0 };
    let grid = log_grid(lo, hi.max(lo * 10.0), CURVE_POINTS);
    let line = |f: &(dyn Fn(&Trials, f64) -> Option<BudgetPoint> + Sync)| -> Vec<BudgetLine> {
        planners
            .par_iter()
            .zip(&ends)
            .map(|((label, t), &end)| BudgetLine {
                label: label.clone(),
                points: grid
                    .iter()
                    .filter(|&&b| b <= end)
                    .filter_map(|&b| f(t, b))
                    .collect(),
            })
            .collect()
    };
    let success = line(&|t, b| {
        let (share, (low, high)) = t.success(b);
        Some(BudgetPoint {
            budget: b,
            value: share,
            low,
            high,
        })
    });
    let cost = line(&|t, b| {
        let (median, (low, high)) = t.cost(b)?;
        Some(BudgetPoint {
            budget: b,
            value: median,
            low,
            high,
        })
    });
    let ratio = planners.iter().all(|(_, t)| t.against_optimum());
    let unit = match measure {
        Measure::CpuTime => "CPU time",
        Measure::Checks => "collision checks",
    };
    let band = if group.members.len() > 1 {
        "two-stage bootstrap 95 % band"
    } else {
        "Wilson 95 % band"
    };
    Some([
        BudgetPanel {
            title: format!("Solved within a budget of {unit} ({band})"),
            x_desc: measure.axis().into(),
            y_desc: "share of trials solved, valid path".into(),
            share: true,
            lines: success,
        },
        BudgetPanel {
            title: format!("Median cost of those solved, by {unit} (95 % band of the median)"),
            x_desc: measure.axis().into(),
            y_desc: if ratio {
                "path length over the optimum".into()
            } else {
                "path length (world units)".into()
            },
            share: false,
            lines: cost,
        },
    ])
}

/// `arena-<name>.svg`, when the run recorded every planner's progress: Planner Arena's curves
/// of `group`, with its caption.
fn group_chart(cx: &Inputs<'_>, group: &Group) -> anyhow::Result<Option<(String, String)>> {
    let Some(by_cpu) = panels(cx, group, Measure::CpuTime) else {
        return Ok(None);
    };
    let Some(by_checks) = panels(cx, group, Measure::Checks) else {
        return Ok(None);
    };
    let name = &group.name;
    let file = format!("arena-{name}.svg");
    let [a, b] = by_cpu;
    let [c, d] = by_checks;
    let pooled = match group.members.len() {
        1 => String::new(),
        n => format!(", its {n} problems pooled"),
    };
    charts::arena(
        &cx.dir.join(&file),
        &format!("Success and cost against budget on {name}{pooled}, from one run"),
        &[a, b, c, d],
    )?;
    let caption = format!(
        "Planner Arena's curves on {name}{pooled}: the share of trials solved within each budget \
         of CPU time and of collision checks, and the median path length over the optimum of \
         those solved by then; a line ends where a limit cut one of its trials off"
    );
    Ok(Some((file, caption)))
}

/// Scenario `si`'s arena chart, among its charts, when it is a group of its own.
pub(crate) fn chart(
    cx: &Inputs<'_>,
    si: usize,
    out: &mut Vec<(String, String)>,
) -> anyhow::Result<()> {
    let group = groups(cx)
        .into_iter()
        .find(|g| g.members == [si] && g.name == cx.scenarios[si]);
    if let Some(group) = group {
        out.extend(group_chart(cx, &group)?);
    }
    Ok(())
}

/// The arena charts of every series of several problems, with their captions.
pub(crate) fn series_charts(cx: &Inputs<'_>) -> anyhow::Result<Vec<(String, String)>> {
    let mut out = Vec::new();
    for group in groups(cx).iter().filter(|g| g.members.len() > 1) {
        out.extend(group_chart(cx, group)?);
    }
    Ok(out)
}

/// `## At equal budgets`: every group, every planner at the [`NAMED`] budgets, each series with
/// its chart; nothing for a run from before every planner recorded its progress.
pub(crate) fn section(cx: &Inputs<'_>, series_charts: &[(String, String)], md: &mut String) {
    let tables: Vec<(Group, String)> = groups(cx)
        .into_iter()
        .filter_map(|g| {
            let table = table(cx, &g)?;
            Some((g, table))
        })
        .collect();
    if tables.is_empty() {
        return;
    }
    let _ = writeln!(md, "## At equal budgets\n");
    let _ = writeln!(
        md,
        "Every planner read at the same budgets, as Planner Arena reads them, from this one run: \
         each cell is the share of trials solved with a valid path within the budget [95 % \
         interval] · the median path length over the optimum of those solved by then. A \
         trial counts from its first solution in `convergence.csv`, its cost at a budget is its \
         best by then. `–`: past where the run tells, because a limit (the planner's own cap, the \
         shared budget or the time limit) stopped one of its trials sooner. CPU budgets are \
         machine-dependent (this run's machine is named under What was run); collision checks \
         are not. A scenario's interval is Wilson's; a series pools its problems' trials, and its \
         interval is the two-stage bootstrap over problems, then trials (1000 resamples), since \
         trials of one problem share its difficulty. The charts `arena-*.svg` draw the whole \
         curves.\n"
    );
    for (group, table) in tables {
        let _ = match group.members.len() {
            1 => writeln!(md, "### {}\n\n{table}", group.name),
            n => writeln!(md, "### Series {} ({n} problems)\n\n{table}", group.name),
        };
        let file = format!("arena-{}.svg", group.name);
        if let Some((_, caption)) = series_charts.iter().find(|(f, _)| *f == file) {
            let _ = writeln!(md, "![{caption}]({file})\n");
        }
    }
}

/// The named budgets the tables read planners at: CPU µs, and collision checks.
pub(crate) const NAMED: [(Measure, f64, &str); 6] = [
    (Measure::CpuTime, 1e3, "1 ms"),
    (Measure::CpuTime, 1e4, "10 ms"),
    (Measure::CpuTime, 1e5, "100 ms"),
    (Measure::Checks, 1e3, "10³ checks"),
    (Measure::Checks, 1e4, "10⁴ checks"),
    (Measure::Checks, 1e5, "10⁵ checks"),
];

/// One planner at a named budget: `share solved [interval] · median cost`, or `–` past where
/// its run tells.
fn at_budget(trials: &Trials, end: f64, budget: f64) -> String {
    if budget > end {
        return "–".into();
    }
    let (share, (low, high)) = trials.success(budget);
    let cost = trials
        .cost(budget)
        .map_or(String::new(), |(median, _)| format!(" · {}", num(median)));
    format!("{share:.2} [{low:.2}, {high:.2}]{cost}")
}

/// The table of every planner on `group` at the [`NAMED`] budgets, or `None` when the run
/// lacks the progress it reads.
pub(crate) fn table(cx: &Inputs<'_>, group: &Group) -> Option<String> {
    let by: Vec<Vec<(String, Trials)>> = Measure::ALL
        .iter()
        .map(|&m| planners_by(cx, group, m))
        .collect::<Option<_>>()?;
    let mut md = String::new();
    let _ = write!(md, "| planner |");
    for (_, _, name) in NAMED {
        let _ = write!(md, " {name} |");
    }
    let _ = writeln!(md, "\n| --- |{}", " --- |".repeat(NAMED.len()));
    for (k, (label, _)) in by[0].iter().enumerate() {
        let _ = write!(md, "| {label} |");
        for (measure, budget, _) in NAMED {
            let trials = &by[Measure::ALL.iter().position(|&m| m == measure).unwrap_or(0)][k].1;
            let _ = write!(md, " {} |", at_budget(trials, end_of(trials), budget));
        }
        let _ = writeln!(md);
    }
    Some(md)
}

#[cfg(test)]
mod tests {
    use super::*;
    use results::Limit;
    use results::record::TrialStatus;

    fn row(trial: u64, valid: bool, stopped: StoppedBy, cpu: f64, checks: u64) -> TrialRecord {
        let line = "s,p,0,1,failed,,,0,,,0,0,0,0,0,false,,,,,,1.0,1.0,,2.0,,,";
        let mut r: TrialRecord =
            results::record::parse_csv_lines(line, &results::record::TRIAL_HEADER)
                .expect("a valid row")
                .remove(0);
        r.trial = trial;
        r.valid = valid;
        r.status = if valid {
            TrialStatus::Solved
        } else {
            TrialStatus::Failed
        };
        r.stopped_by = Some(stopped);
        (r.cpu_us, r.collision_checks) = (Some(cpu), Some(checks));
        r
    }

    fn progress(trial: u64, us: f64, checks: u64, cost: f64) -> TraceRow {
        TraceRow {
            scenario: "s".into(),
            planner: "p".into(),
            trial,
            iteration: checks,
            cost,
            elapsed_us: Some(us),
            collision_checks: Some(checks),
            samples: Some(checks),
        }
    }

    /// Four trials by hand: solved at 10 checks (cost 3, then 2.5 at 40), at 30 (cost 2.2), one
    /// whose path the judge rejects (solved at 5), and one a limit stopped at 60 unsolved.
    fn four() -> (Vec<TrialRecord>, Vec<TraceRow>) {
        let rows = vec![
            row(0, true, StoppedBy::Limit(Limit::CollisionChecks), 100.0, 80),
            row(1, true, StoppedBy::Solution, 30.0, 30),
            row(2, false, StoppedBy::Solution, 5.0, 5),
            row(3, false, StoppedBy::Limit(Limit::CollisionChecks), 60.0, 60),
        ];
        let traces = vec![
            progress(0, 10.0, 10, 3.0),
            progress(0, 40.0, 40, 2.5),
            progress(1, 30.0, 30, 2.2),
            progress(2, 5.0, 5, 2.0),
        ];
        (rows, traces)
    }

    #[test]
    fn success_and_cost_follow_the_hand_count() {
        let (rows, traces) = four();
        let refs: Vec<&TraceRow> = traces.iter().collect();
        let t = Trials::of(&rows, &refs, Measure::Checks).unwrap();
        // The rejected path never counts; the unsolved trial stopped at 60 ends the curve.
        assert_eq!(t.known_up_to(), Some(60.0));
        let solved: Vec<usize> = [4.0, 5.0, 10.0, 29.0, 30.0, 60.0]
            .iter()
            .map(|&b| t.solved_within(b))
            .collect();
        assert_eq!(solved, [0, 0, 1, 1, 2, 2]);
        assert_eq!(t.success(30.0).0, 0.5);
        assert_eq!(t.success(30.0).1, wilson(2, 4));
        // Costs over the optimum of 2: at 10 only trial 0 (3 / 2); at 40 both, 2.5 and 2.2.
        assert_eq!(t.cost(5.0), None);
        assert_eq!(t.cost(10.0).unwrap().0, 1.5);
        let (median, _) = t.cost(40.0).unwrap();
        assert_eq!(median, crate::stats::quantile(&[1.1, 1.25], 0.5));
        assert!(t.against_optimum());
    }

    #[test]
    fn the_cpu_measure_reads_elapsed_time_and_a_run_without_counts_has_no_curves() {
        let (rows, traces) = four();
        let refs: Vec<&TraceRow> = traces.iter().collect();
        let t = Trials::of(&rows, &refs, Measure::CpuTime).unwrap();
        assert_eq!(t.solved_within(29.9), 1);
        assert_eq!(t.spread(), Some((5.0, 40.0)));
        let mut old = traces[0].clone();
        old.collision_checks = None;
        assert_eq!(Trials::of(&rows, &[&old], Measure::Checks), None);
    }

    /// A series of two problems, one whose 40 trials are all solved at 10 checks and one whose
    /// 40 never are: pooled, half are solved. Resampling the problems draws both solved, one of
    /// each, or both unsolved (probabilities 1/4, 1/2, 1/4), so the two-stage interval is
    /// [0, 1] exactly, where Wilson's over 80 independent trials would claim [0.39, 0.61].
    #[test]
    fn a_series_interval_resamples_its_problems() {
        let problem = |solved: bool| {
            let rows: Vec<TrialRecord> = (0..40)
                .map(|i| row(i, solved, StoppedBy::Solution, 10.0, 10))
                .collect();
            let traces: Vec<TraceRow> = (0..40)
                .filter(|_| solved)
                .map(|i| progress(i, 10.0, 10, 2.0))
                .collect();
            let refs: Vec<&TraceRow> = traces.iter().collect();
            Trials::of(&rows, &refs, Measure::Checks).unwrap()
        };
        let one = problem(true);
        assert_eq!(Trials::pooled(vec![one.clone()]), one);
        let series = Trials::pooled(vec![problem(true), problem(false)]);
        assert_eq!((series.len(), series.solved_within(10.0)), (80, 40));
        let (share, interval) = series.success(10.0);
        assert_eq!((share, interval), (0.5, (0.0, 1.0)));
        let (low, high) = wilson(40, 80);
        assert!((low - 0.39).abs() < 0.01 && (high - 0.61).abs() < 0.01);
        // Costs come from the solved problem alone: one problem's sign-test interval.
        assert_eq!(series.cost(10.0).unwrap().0, 1.0);
    }

    #[test]
    fn log_grids_run_from_one_end_to_the_other() {
        let g = log_grid(10.0, 1e4, 4);
        assert_eq!(g.len(), 4);
        assert_eq!((g[0], g[3]), (10.0, 1e4));
        assert!((g[1] - 100.0).abs() < 1e-9 && (g[2] - 1000.0).abs() < 1e-9);
    }
}
