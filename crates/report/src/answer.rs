//! The answer paragraph a report opens with: which planner is fastest, which finds the shortest
//! valid paths, which arrives first where obstacles move, and which fails, on which maps; for
//! the paper's experiment, the verdict on its claim first.
//!
//! Design choice: the criteria are fixed and stated in the paragraph (fastest, shortest and
//! earliest among the planners with a valid path in at least [`RELIABLE`] of the trials; failing
//! below [`FAILING`]), reference planners are left out (they are the yardstick), and every name and
//! number comes from `summary.csv`'s rows, so the paragraph is reproduced with the report.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::arena::{Group, Measure, NAMED as NAMED_BUDGETS};
use crate::format::num;
use crate::inputs::{Inputs, summary_row};
use crate::verdicts::{self, Verdicts};
use results::Kind;

/// A planner counts for "fastest" and "shortest" with valid paths in at least this share of
/// trials.
const RELIABLE: f64 = 0.9;

/// A planner "fails" on a map with valid paths in fewer than this share of its trials.
const FAILING: f64 = 0.5;

/// Up to this many scenarios, the paragraph names each; past it, it counts them.
const NAMED: usize = 4;

/// Per scenario: the fastest, the shortest, the earliest to arrive (on maps whose obstacles
/// move), and the failing planners with their valid shares.
struct Standing<'a> {
    scenario: &'a str,
    /// The planner, its median time, and whether that is wall time (runs with no CPU time).
    fastest: Option<(&'a str, f64, bool)>,
    shortest: Option<(&'a str, f64)>,
    earliest: Option<(&'a str, f64)>,
    failing: Vec<(&'a str, f64)>,
}

fn standing<'a>(cx: &'a Inputs<'_>, si: usize) -> Standing<'a> {
    let scenario = cx.scenarios[si].as_str();
    let median = |p: &str, m: &str| summary_row(cx, scenario, p, m).and_then(|r| r.median);
    let mut out = Standing {
        scenario,
        fastest: None,
        shortest: None,
        earliest: None,
        failing: Vec::new(),
    };
    for (pi, label) in cx.planners_on(si) {
        if cx.meta.identity.planners[pi].kind == Kind::Reference {
            continue;
        }
        let Some(valid) = summary_row(cx, scenario, label, "valid_rate").and_then(|r| r.mean)
        else {
            continue;
        };
        if valid < FAILING {
            out.failing.push((label, valid));
        }
        if valid < RELIABLE {
            continue;
        }
        let better = |best: Option<(&str, f64)>, x: f64| best.is_none_or(|(_, b)| x < b);
        if let Some((time, wall)) = crate::inputs::median_time(cx, scenario, label)
            && out.fastest.is_none_or(|(_, best, _)| time < best)
        {
            out.fastest = Some((label, time, wall));
        }
        if let Some(length) = median(label, "path_length")
            && better(out.shortest, length)
        {
            out.shortest = Some((label, length));
        }
        if let Some(arrival) = median(label, "arrival_time")
            && better(out.earliest, arrival)
        {
            out.earliest = Some((label, arrival));
        }
    }
    out
}

/// The map a scenario's problem is on: the map files it reads (the problems of one Moving AI
/// map share them), else the scenario itself (a map of its own).
fn map_of(cx: &Inputs<'_>, scenario: &str) -> String {
    cx.meta
        .identity
        .scenarios
        .iter()
        .find(|s| s.name == scenario)
        .filter(|s| !s.files.is_empty())
        .map_or_else(|| scenario.to_string(), |s| format!("{:?}", s.files))
}

/// Whether two of the scenarios are problems on one map.
fn shares_maps(cx: &Inputs<'_>) -> bool {
    let maps: std::collections::BTreeSet<String> =
        cx.scenarios.iter().map(|s| map_of(cx, s)).collect();
    maps.len() < cx.scenarios.len()
}

/// Per planner, the problems (scenarios) it ran on and their maps.
struct RanOn<'a> {
    problems: BTreeMap<&'a str, usize>,
    maps: BTreeMap<&'a str, std::collections::BTreeSet<String>>,
}

impl<'a> RanOn<'a> {
    fn of(cx: &'a Inputs<'_>) -> Self {
        let mut ran = Self {
            problems: BTreeMap::new(),
            maps: BTreeMap::new(),
        };
        for si in 0..cx.scenarios.len() {
            for (_, label) in cx.planners_on(si) {
                *ran.problems.entry(label).or_default() += 1;
                let map = map_of(cx, &cx.scenarios[si]);
                ran.maps.entry(label).or_default().insert(map);
            }
        }
        ran
    }
}

/// `label on 3 of the 20 problems it ran on (on 2 of its 4 maps; a, b, c, ...)` for each
/// label, most problems first. A problem is a start and goal on a map, and a Moving AI map
/// holds many, so maps are counted apart.
fn tally(cx: &Inputs<'_>, scenarios: Vec<(&str, &str)>, ran_on: &RanOn<'_>) -> String {
    let mut by: BTreeMap<&str, Vec<&str>> = BTreeMap::new();
    for (label, scenario) in scenarios {
        by.entry(label).or_default().push(scenario);
    }
    let mut rows: Vec<(&str, Vec<&str>)> = by.into_iter().collect();
    rows.sort_by(|a, b| b.1.len().cmp(&a.1.len()).then(a.0.cmp(b.0)));
    rows.iter()
        .map(|(label, list)| {
            let examples: Vec<&str> = list.iter().take(3).copied().collect();
            let more = if list.len() > 3 { ", ..." } else { "" };
            let maps: std::collections::BTreeSet<String> =
                list.iter().map(|s| map_of(cx, s)).collect();
            format!(
                "{label} on {} of the {} problems it ran on (on {} of its {} maps; {}{more})",
                list.len(),
                ran_on.problems.get(label).copied().unwrap_or(0),
                maps.len(),
                ran_on
                    .maps
                    .get(label)
                    .map_or(0, std::collections::BTreeSet::len),
                examples.join(", ")
            )
        })
        .collect::<Vec<_>>()
        .join("; ")
}

pub(super) fn answer(cx: &Inputs<'_>, md: &mut String) {
    let standings: Vec<Standing<'_>> = (0..cx.scenarios.len()).map(|si| standing(cx, si)).collect();
    let _ = writeln!(md, "## Answer\n");
    for section in crate::sections::active(cx) {
        if let Some(sentence) = section.answer(cx) {
            let _ = writeln!(md, "{sentence}\n");
        }
    }
    let at_budgets: Option<Vec<Verdicts>> = (0..cx.scenarios.len())
        .map(|si| {
            let group = Group {
                name: cx.scenarios[si].clone(),
                members: vec![si],
            };
            verdicts::of(cx, &group)
        })
        .collect();
    if let Some(at_budgets) = at_budgets {
        answer_at_budgets(cx, &standings, &at_budgets, md);
        return;
    }
    let mut lines = Vec::new();
    if standings.len() <= NAMED {
        for s in &standings {
            let mut parts = Vec::new();
            if let Some((p, time, wall)) = s.fastest {
                let clock = if wall { "wall time" } else { "CPU" };
                parts.push(format!("fastest {p} ({} µs median {clock})", num(time)));
            }
            if let Some((p, length)) = s.shortest {
                parts.push(format!(
                    "shortest valid paths {p} (median length {})",
                    num(length)
                ));
            }
            if let Some((p, arrival)) = s.earliest {
                parts.push(format!(
                    "earliest arrival {p} (median arrival time {})",
                    num(arrival)
                ));
            }
            if !s.failing.is_empty() {
                let list: Vec<String> = s
                    .failing
                    .iter()
                    .map(|(p, v)| format!("{p} ({:.1} % valid)", v * 100.0))
                    .collect();
                parts.push(format!("failing {}", list.join(", ")));
            }
            if parts.is_empty() {
                parts.push("no planner has valid paths in 90 % of its trials".to_string());
            }
            lines.push(format!("- **{}**: {}.", s.scenario, parts.join("; ")));
        }
    } else {
        let ran_on = RanOn::of(cx);
        let fastest = standings
            .iter()
            .filter_map(|s| Some((s.fastest?.0, s.scenario)));
        let shortest = standings
            .iter()
            .filter_map(|s| Some((s.shortest?.0, s.scenario)));
        lines.push(format!(
            "- **Fastest**: {}.",
            tally(cx, fastest.collect(), &ran_on)
        ));
        lines.push(format!(
            "- **Shortest valid paths**: {}.",
            tally(cx, shortest.collect(), &ran_on)
        ));
        let earliest: Vec<(&str, &str)> = standings
            .iter()
            .filter_map(|s| Some((s.earliest?.0, s.scenario)))
            .collect();
        if !earliest.is_empty() {
            lines.push(format!(
                "- **Earliest arrival**: {}.",
                tally(cx, earliest, &ran_on)
            ));
        }
        let failing: Vec<(&str, &str)> = standings
            .iter()
            .flat_map(|s| s.failing.iter().map(|(p, _)| (*p, s.scenario)))
            .collect();
        lines.push(format!(
            "- **Failing**: {}.",
            if failing.is_empty() {
                "none".to_string()
            } else {
                tally(cx, failing, &ran_on)
            }
        ));
    }
    let _ = writeln!(
        md,
        "Fastest is the lowest median CPU time of `plan` (machine-dependent) and shortest the \
         lowest median length of valid paths, both among the planners with a valid path in at \
         least {:.0} % of their trials; failing means a valid path in fewer than {:.0} %. \
         Reference planners, the yardstick, are left out.{}{}\n",
        RELIABLE * 100.0,
        FAILING * 100.0,
        if shares_maps(cx) {
            " Each scenario is a problem, a start and goal on a map, and a Moving AI map holds \
             many, so maps are counted apart."
        } else {
            ""
        },
        if standings.iter().any(|s| s.earliest.is_some()) {
            " Where obstacles move, earliest is the lowest median arrival time of valid paths \
             among the same planners."
        } else {
            ""
        }
    );
    for line in lines {
        let _ = writeln!(md, "{line}");
    }
    md.push('\n');
}

/// The paragraph of a run whose every planner recorded its progress: verdicts at named budgets
/// only ([`verdicts`]), per scenario when there are few, else tallied over the scenarios at the
/// budgets of collision checks (the CPU budgets are in the tables).
fn answer_at_budgets(
    cx: &Inputs<'_>,
    standings: &[Standing<'_>],
    at_budgets: &[Verdicts],
    md: &mut String,
) {
    let earliest = standings.iter().any(|s| s.earliest.is_some());
    let _ = writeln!(
        md,
        "{}{}{}\n",
        verdicts::criteria(),
        if shares_maps(cx) {
            " Each scenario is a problem, a start and goal on a map, and a Moving AI map holds \
             many, so maps are counted apart."
        } else {
            ""
        },
        if earliest {
            " Where obstacles move, earliest is the lowest median arrival time of valid paths \
             among the planners with a valid path in at least 90 % of their trials, whatever \
             they spent."
        } else {
            ""
        }
    );
    if standings.len() <= NAMED {
        for (s, v) in standings.iter().zip(at_budgets) {
            let mut sentence = v.sentence();
            if let Some((p, arrival)) = s.earliest {
                let _ = write!(
                    sentence,
                    "; earliest arrival {p} (median arrival time {})",
                    num(arrival)
                );
            }
            if sentence.is_empty() {
                sentence = "no planner's run tells of a named budget".into();
            }
            let _ = writeln!(md, "- **{}**: {sentence}.", s.scenario);
        }
        md.push('\n');
        return;
    }
    let ran_on = RanOn::of(cx);
    let checks = NAMED_BUDGETS
        .iter()
        .filter(|(m, ..)| *m == Measure::Checks)
        .map(|(_, _, name)| *name);
    for budget in checks {
        let mut most = Vec::new();
        let mut cheapest = Vec::new();
        for (s, v) in standings.iter().zip(at_budgets) {
            let Some(a) = v.at.iter().find(|a| a.budget == budget) else {
                continue;
            };
            most.extend(a.most_solved.0.iter().map(|p| (p.as_str(), s.scenario)));
            cheapest.extend(a.cheapest.iter().map(|(p, _)| (p.as_str(), s.scenario)));
        }
        let _ = writeln!(
            md,
            "- **At {budget}**: most solved {}; cheapest {}.",
            tally_or_none(cx, most, &ran_on),
            tally_or_none(cx, cheapest, &ran_on)
        );
    }
    let failing: Vec<(&str, &str)> = standings
        .iter()
        .zip(at_budgets)
        .flat_map(|(s, v)| v.failing.iter().map(|(p, ..)| (p.as_str(), s.scenario)))
        .collect();
    let _ = writeln!(
        md,
        "- **Failing**: {}.",
        tally_or_none(cx, failing, &ran_on)
    );
    let arrivals: Vec<(&str, &str)> = standings
        .iter()
        .filter_map(|s| Some((s.earliest?.0, s.scenario)))
        .collect();
    if !arrivals.is_empty() {
        let _ = writeln!(
            md,
            "- **Earliest arrival**: {}.",
            tally(cx, arrivals, &ran_on)
        );
    }
    md.push('\n');
}

fn tally_or_none(cx: &Inputs<'_>, list: Vec<(&str, &str)>, ran_on: &RanOn<'_>) -> String {
    if list.is_empty() {
        "none".into()
    } else {
        tally(cx, list, ran_on)
    }
}
