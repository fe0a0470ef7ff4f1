//! The anytime planners' convergence: the best path length over iterations, per trial from
//! `convergence.csv`, as quartiles over trials on a grid of iterations, and the table of it.
//!
//! Design choice: a trial not yet solved counts as infinitely long, so a quantile that leans on
//! unsolved trials is infinite rather than an optimistic mean of the solved ones.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::charts;
use crate::format::num;
use crate::inputs::{Inputs, rows_of};
use crate::stats::quantile;
use results::record::TrialRecord;

pub(super) fn convergence_table(cx: &Inputs<'_>, md: &mut String) {
    let rows: Vec<(usize, usize, charts::Convergence)> = (0..cx.scenarios.len())
        .flat_map(|si| {
            cx.planners_on(si).into_iter().filter_map(move |(pi, _)| {
                convergence_of(cx, si, pi, Axis::Iterations).map(|c| (si, pi, c))
            })
        })
        .collect();
    if rows.is_empty() {
        return;
    }
    let _ = writeln!(
        md,
        "## How the anytime planners converge
"
    );
    let _ = writeln!(
        md,
        "The median over trials of the best path length found by each iteration (from \
            `convergence.csv`; a trial \
         not yet solved counts as infinitely long), at a tenth, a quarter, half and all of the \
         planner's iterations. \
         A planner whose progress is sampled rather than recorded at each improvement (OMPL \
         samples every 50 ms, its first sample after its first solution) is \"first sampled at\" \
         where its median trial has no sample yet. \
         The charts below draw the whole curve with its quartiles.\n"
    );
    let _ = writeln!(md, "| scenario | planner | 10 % | 25 % | 50 % | 100 % |");
    let _ = writeln!(md, "| --- | --- | ---: | ---: | ---: | ---: |");
    let at = |si: usize, pi: usize, c: &charts::Convergence, share: u64| {
        let g = (CONVERGENCE_GRID * share / 100) as usize;
        let median = c.quartiles[1][g];
        if median.is_finite() {
            return format!("{} (iteration {})", num(median), c.x[g]);
        }
        match first_sampled(cx, si, pi) {
            Some(first) => format!("first sampled at iteration {first}"),
            None => format!("unsolved (iteration {})", c.x[g]),
        }
    };
    for (si, pi, c) in &rows {
        let (si, pi) = (*si, *pi);
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} |",
            cx.scenarios[si],
            c.label,
            at(si, pi, c, 10),
            at(si, pi, c, 25),
            at(si, pi, c, 50),
            at(si, pi, c, 100)
        );
    }
    md.push('\n');
}

/// For a planner whose progress is sampled (runs imported from OMPL), not recorded from its
/// first solution on: the median over its trials of the iteration of each one's first sample.
/// `None` for every planner of ours, whose first row is its first solution.
fn first_sampled(cx: &Inputs<'_>, si: usize, pi: usize) -> Option<u64> {
    if cx.meta.identity.planners[pi].id != results::IMPORTED_ID {
        return None;
    }
    let mut first: BTreeMap<u64, u64> = BTreeMap::new();
    for r in traces_of(cx, si, pi) {
        first.entry(r.trial).or_insert(r.iteration);
    }
    let mut firsts: Vec<u64> = first.into_values().collect();
    firsts.sort_unstable();
    firsts.get(firsts.len().checked_sub(1)? / 2).copied()
}

/// Points on the iteration axis of a convergence chart.
pub(super) const CONVERGENCE_GRID: u64 = 200;

/// The `q`-quantile of sorted `values` by linear interpolation (type 7, numpy's default: the
/// median of an even count is the mean of the two middle values), where infinite values (trials
/// not yet solved) are values: a quantile that leans on one is infinite.
pub(super) fn quantile_with_unsolved(sorted: &[f64], q: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * q;
    let (lo, hi) = (sorted[h.floor() as usize], sorted[h.ceil() as usize]);
    if lo == hi {
        lo
    } else if !hi.is_finite() {
        f64::INFINITY
    } else {
        quantile(sorted, q)
    }
}

/// What a convergence curve is drawn against.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Axis {
    /// The planner's iterations, on a linear grid.
    Iterations,
    /// Time, on a logarithmic grid: the wall-clock time of each improvement where
    /// `convergence.csv` records it (`elapsed_us`), else estimated from CPU time: a trial's
    /// iteration `i` taken to happen at `i / iterations × cpu_us` (even cost per iteration).
    Time,
}

/// The best cost of planner `pi` on scenario `si` over `axis`, from `convergence.csv`: at each
/// grid point the quartiles over all its trials of the best cost reached by then (infinite for a
/// trial not yet solved). `None` unless it improves a path after its first solution in some
/// trial (a planner stopping at its first solution has nothing to show).
pub(super) fn convergence_of(
    cx: &Inputs<'_>,
    si: usize,
    pi: usize,
    axis: Axis,
) -> Option<charts::Convergence> {
    let (scenario, label) = (&cx.scenarios[si], &cx.planners[pi]);
    let timed = axis == Axis::Time && recorded_times(cx, si);
    // Each trial's improvements at their place on the axis: iteration, or recorded time.
    let mut per_trial: BTreeMap<u64, Vec<(f64, f64)>> = BTreeMap::new();
    for r in traces_of(cx, si, pi) {
        let at = match (timed, r.elapsed_us) {
            (true, Some(us)) => us,
            _ => r.iteration as f64,
        };
        per_trial.entry(r.trial).or_default().push((at, r.cost));
    }
    if !per_trial.values().any(|t| t.len() > 1) {
        return None;
    }
    let trials = rows_of(cx, scenario, label);
    let best_by = |trial: u64, at: f64| {
        per_trial
            .get(&trial)
            .and_then(|t| t.iter().take_while(|(i, _)| *i <= at).last())
            .map_or(f64::INFINITY, |&(_, cost)| cost)
    };
    // Where a trial has reached at grid point x: x itself, or for an estimated time the
    // iteration reached by then.
    let reached = |r: &TrialRecord, x: f64| match axis {
        Axis::Iterations => x,
        Axis::Time if timed => x,
        Axis::Time => {
            let iterations = r.iterations.unwrap_or(0) as f64;
            match r.cpu_us {
                Some(cpu) if cpu > 0.0 => ((x / cpu).min(1.0) * iterations).floor(),
                _ => iterations,
            }
        }
    };
    let grid = grid(axis, timed, trials)?;
    let mut quartiles: [Vec<f64>; 3] = Default::default();
    for &x in &grid {
        let mut costs: Vec<f64> = trials
            .iter()
            .map(|r| best_by(r.trial, reached(r, x)))
            .collect();
        costs.sort_by(f64::total_cmp);
        for (line, q) in quartiles.iter_mut().zip([0.25, 0.5, 0.75]) {
            line.push(quantile_with_unsolved(&costs, q));
        }
    }
    Some(charts::Convergence {
        label: label.clone(),
        x: grid,
        quartiles,
    })
}

fn traces_of<'a>(
    cx: &'a Inputs<'_>,
    si: usize,
    pi: usize,
) -> impl Iterator<Item = &'a results::record::TraceRow> {
    let (scenario, label) = (&cx.scenarios[si], &cx.planners[pi]);
    cx.traces
        .iter()
        .filter(move |r| &r.scenario == scenario && &r.planner == label)
}

/// Whether every improvement on scenario `si` carries its recorded time (`elapsed_us`: runs
/// since it was recorded, and OMPL's progress samples), so one time axis serves every planner.
pub(super) fn recorded_times(cx: &Inputs<'_>, si: usize) -> bool {
    let scenario = &cx.scenarios[si];
    cx.traces
        .iter()
        .filter(|r| &r.scenario == scenario)
        .all(|r| r.elapsed_us.is_some())
}

/// The grid of a curve: [`CONVERGENCE_GRID`] + 1 iterations from 0 to the last, or as many
/// times spread evenly on a log scale from the shortest to the longest trial's time (its wall
/// time when improvements carry recorded times, else its CPU time).
fn grid(axis: Axis, timed: bool, trials: &[TrialRecord]) -> Option<Vec<f64>> {
    let n = CONVERGENCE_GRID;
    match axis {
        Axis::Iterations => {
            let last = trials.iter().filter_map(|r| r.iterations).max()?;
            Some((0..=n).map(|g| (last * g / n) as f64).collect())
        }
        Axis::Time => {
            let time = |r: &TrialRecord| if timed { Some(r.wall_us) } else { r.cpu_us };
            let times = || trials.iter().filter_map(time).filter(|t| *t > 0.0);
            let (lo, hi) = (times().reduce(f64::min)?, times().reduce(f64::max)?);
            // A tenth of the shortest trial: early improvements show.
            let lo = lo / 10.0;
            let ratio = (hi / lo).max(1.0 + 1e-9);
            Some(
                (0..=n)
                    .map(|g| lo * ratio.powf(g as f64 / n as f64))
                    .collect(),
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_interpolate_like_numpy_and_lean_on_unsolved_trials() {
        let inf = f64::INFINITY;
        // numpy.median([1, 2, 3, 4]) = 2.5; numpy.quantile([1, 2, 3, 4], 0.25) = 1.75.
        assert_eq!(quantile_with_unsolved(&[1.0, 2.0, 3.0, 4.0], 0.5), 2.5);
        assert_eq!(quantile_with_unsolved(&[1.0, 2.0, 3.0, 4.0], 0.25), 1.75);
        assert_eq!(quantile_with_unsolved(&[1.0, 2.0, 3.0, inf], 0.5), 2.5);
        assert_eq!(quantile_with_unsolved(&[1.0, 2.0, inf, inf], 0.5), inf);
        assert_eq!(quantile_with_unsolved(&[1.0, inf, inf], 0.5), inf);
        assert_eq!(quantile_with_unsolved(&[1.0, inf], 0.0), 1.0);
        assert_eq!(quantile_with_unsolved(&[inf, inf], 0.5), inf);
    }
}
