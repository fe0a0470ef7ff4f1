//! The answer paragraph's verdicts at equal budgets: at each named budget, which planner solves
//! the most trials and which, of those that solve nearly all, has the cheapest paths; and which
//! planners fail even at the largest budget the run tells of.
//!
//! Design choice: every verdict names its budget. A first-solution planner and an anytime one
//! are only comparable at the same budget, so "fastest" becomes "most solved at 1 ms" and
//! "shortest" becomes "cheapest at 10⁵ checks", read from the same trials as the tables of
//! `## At equal budgets` ([`crate::arena`]). Reference planners, the yardstick, are left out.

use crate::arena::{self, Group, Measure, NAMED, Trials};
use crate::format::num;
use crate::inputs::Inputs;
use results::Kind;

/// "Cheapest" is among the planners solving at least this share of trials within the budget.
pub(crate) const RELIABLE: f64 = 0.9;

/// A planner "fails" when it solves fewer than this share at the largest named budget of
/// collision checks the run tells of.
pub(crate) const FAILING: f64 = 0.5;

/// At most this many tied planners are named; the rest are counted.
const TIED_NAMED: usize = 3;

/// One named budget's verdict on a group.
pub(crate) struct AtBudget {
    /// The budget's name (`10 ms`, `10⁴ checks`).
    pub(crate) budget: &'static str,
    /// The planners with the largest share solved, and that share.
    pub(crate) most_solved: (Vec<String>, f64),
    /// The lowest median cost ratio among the reliable planners, when one is.
    pub(crate) cheapest: Option<(String, f64)>,
}

/// A group's verdicts: at each named budget, and the failing planners with their share and the
/// budget it was read at.
pub(crate) struct Verdicts {
    pub(crate) at: Vec<AtBudget>,
    pub(crate) failing: Vec<(String, f64, &'static str)>,
}

/// The contestants of `group` by `measure` (reference planners left out), or `None` for a run
/// without the progress the curves read.
fn contestants(cx: &Inputs<'_>, group: &Group, measure: Measure) -> Option<Vec<(String, Trials)>> {
    let reference = |label: &str| {
        cx.meta
            .identity
            .planners
            .iter()
            .any(|p| p.label == label && p.kind == Kind::Reference)
    };
    let mut all = arena::planners_by(cx, group, measure)?;
    all.retain(|(label, _)| !reference(label));
    Some(all)
}

/// `group`'s verdicts, or `None` for a run without progress rows (the old paragraph stands).
pub(crate) fn of(cx: &Inputs<'_>, group: &Group) -> Option<Verdicts> {
    let by_cpu = contestants(cx, group, Measure::CpuTime)?;
    let by_checks = contestants(cx, group, Measure::Checks)?;
    let mut at = Vec::new();
    for (measure, budget, name) in NAMED {
        let planners = if measure == Measure::CpuTime {
            &by_cpu
        } else {
            &by_checks
        };
        let told: Vec<&(String, Trials)> = planners
            .iter()
            .filter(|(_, t)| budget <= arena::end_of(t))
            .collect();
        if let Some(verdict) = at_budget(&told, budget, name) {
            at.push(verdict);
        }
    }
    let failing = by_checks
        .iter()
        .filter_map(|(label, t)| {
            let (_, budget, name) = NAMED
                .iter()
                .rev()
                .find(|(m, b, _)| *m == Measure::Checks && *b <= arena::end_of(t))?;
            let share = t.success(*budget).0;
            (share < FAILING).then(|| (label.clone(), share, *name))
        })
        .collect();
    Some(Verdicts { at, failing })
}

/// The verdict at `budget` among the planners whose run tells of it (`None`: none does).
fn at_budget(told: &[&(String, Trials)], budget: f64, name: &'static str) -> Option<AtBudget> {
    let shares: Vec<f64> = told.iter().map(|(_, t)| t.success(budget).0).collect();
    let best = shares.iter().copied().fold(f64::NAN, f64::max);
    if best.is_nan() {
        return None;
    }
    let most: Vec<String> = told
        .iter()
        .zip(&shares)
        .filter(|&(_, &s)| s == best)
        .map(|((label, _), _)| label.clone())
        .collect();
    let cheapest = told
        .iter()
        .zip(&shares)
        .filter(|&(_, &s)| s >= RELIABLE)
        .filter_map(|((label, t), _)| Some((label.clone(), t.cost(budget)?.0)))
        .min_by(|a, b| a.1.total_cmp(&b.1));
    Some(AtBudget {
        budget: name,
        most_solved: (most, best),
        cheapest,
    })
}

/// `a, b, c and 2 more`.
fn names(list: &[String]) -> String {
    let shown = list[..list.len().min(TIED_NAMED)].join(", ");
    match list.len().saturating_sub(TIED_NAMED) {
        0 => shown,
        more => format!("{shown} and {more} more"),
    }
}

impl Verdicts {
    /// The group's sentence: each budget's verdict, then the failing planners.
    pub(crate) fn sentence(&self) -> String {
        let mut parts: Vec<String> = self
            .at
            .iter()
            .map(|a| {
                let (most, share) = &a.most_solved;
                let cheapest = a.cheapest.as_ref().map_or_else(
                    || format!("none solves {:.0} %", RELIABLE * 100.0),
                    |(p, c)| format!("cheapest {p} ({})", num(*c)),
                );
                format!(
                    "at {} most solved {} ({share:.2}), {cheapest}",
                    a.budget,
                    names(most)
                )
            })
            .collect();
        if !self.failing.is_empty() {
            let list: Vec<String> = self
                .failing
                .iter()
                .map(|(p, share, at)| format!("{p} ({share:.2} at {at})"))
                .collect();
            parts.push(format!("failing {}", list.join(", ")));
        }
        parts.join("; ")
    }
}

/// The criteria, stated before the verdicts.
pub(crate) fn criteria() -> String {
    format!(
        "Planners are compared at equal budgets, read from each trial's progress as in the \
         tables under At equal budgets: at each named budget, *most solved* is the largest \
         share of trials solved with a valid path within it, and *cheapest* the lowest median \
         path length over the optimum among the planners solving at least {:.0} % within it \
         (a planner whose run stopped before a budget is not read there). *Failing* means \
         under {:.0} % solved at the largest named budget of collision checks its run tells \
         of. CPU budgets are machine-dependent; collision checks are not. Reference planners, \
         the yardstick, are left out.",
        RELIABLE * 100.0,
        FAILING * 100.0
    )
}
