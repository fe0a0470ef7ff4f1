//! "Does the paper's claim hold?": the paper's "DCCPPA needs fewer nodes than RRT and far fewer
//! than PRM" tested on its own Table III, on its code's counts and on the fair planners, with
//! effort (samples, collision checks, CPU time) and quality (length, clearance) beside the
//! node counts, and a verdict generated from those tests.
//!
//! Design choice: the verdict rests on one named measure, the nodes of the returned path counted
//! alike for every planner (the paper's own measure, made fair); the effort and quality lines
//! are reported beside it and quoted in the verdict, so a reader sees what the measure leaves
//! out. Every word of the verdict comes from a test in `comparisons.csv`.

use std::fmt::Write as _;

use crate::format::{Direction, direction, num, p_text, verdict, words};
use crate::inputs::{Inputs, id_of, summary_row};
use crate::stats::{mann_whitney, quantile};
use crate::summary::ComparisonRow;
use crate::table3::PAPER_TABLE3;

/// The fair planners' measures in the claim's table: (metric, how the table names it).
const FAIR_MEASURES: [(&str, &str); 6] = [
    ("path_nodes", "path nodes (the paper's measure)"),
    ("samples", "samples drawn"),
    ("collision_checks", "collision checks"),
    ("cpu_us", "CPU time, µs (machine-dependent)"),
    ("path_length", "path length (valid paths)"),
    ("min_clearance", "min clearance (valid paths)"),
];

/// The measure the verdict rests on.
const VERDICT_MEASURE: &str = "path_nodes";

/// The effort measures the verdict quotes beside it.
const EFFORT: [&str; 2] = ["samples", "cpu_us"];

/// The test of `a` against `b` on `metric` and `scenario`, if both have values there.
fn test<'a>(
    cx: &'a Inputs<'_>,
    scenario: &str,
    metric: &str,
    a: &str,
    b: &str,
) -> Option<&'a ComparisonRow> {
    cx.comparisons.iter().find(|c| {
        c.scenario == scenario && c.metric == metric && c.planner_a == a && c.planner_b == b
    })
}

/// The mean of `metric` over the values the test used, from `summary.csv`.
fn mean(cx: &Inputs<'_>, scenario: &str, planner: &str, metric: &str) -> String {
    summary_row(cx, scenario, planner, metric)
        .and_then(|r| r.mean)
        .map_or("–".into(), num)
}

pub(super) fn claim(cx: &Inputs<'_>, md: &mut String) {
    let _ = writeln!(md, "## Does the paper's claim hold?\n");
    if let Some(text) = claim_verdict(cx) {
        let _ = writeln!(md, "{text}\n");
    }
    let _ = writeln!(
        md,
        "The paper claims DCCPPA needs fewer nodes than RRT and far fewer than PRM. Each line \
         tests \"DCCPPA against the other\" with a two-sided Mann-Whitney U test at the 5 % \
         level, its p adjusted by Holm's method over every test of this report as one family \
         (`comparisons.csv`'s `p_holm`; the paper's own lines are tested alone), and reads \
         \"DCCPPA is ... than the other\". The test compares whole \
         distributions, not means: \"fewer\" says a DCCPPA trial tends to need fewer than the \
         other's (stochastic order), and A12 is the probability that a DCCPPA trial is above \
         the other's (0.5: no difference; ≤ 0.29 or ≥ 0.71: a large effect). So the medians \
         and means are given with it, and a verdict can point against the means. p is exact \
         (the permutation distribution of U) when neither sample has ties and n_a × n_b ≤ \
         2500, and otherwise from the normal approximation with tie and continuity \
         corrections; each line says which.\n"
    );
    let _ = writeln!(
        md,
        "| data | measure | comparison | n | median DCCPPA | median other | mean DCCPPA | mean \
         other | A12 | p · Holm | verdict |"
    );
    let _ = writeln!(
        md,
        "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |"
    );
    paper_lines(md);
    let mut pairs = vec![
        (
            "dccppa-code",
            "rrt-code",
            "reported_nodes",
            "their code's counts",
        ),
        (
            "dccppa-code",
            "prm-code",
            "reported_nodes",
            "their code's counts",
        ),
    ];
    for other in ["rrt", "prm"] {
        for (metric, measure) in FAIR_MEASURES {
            pairs.push(("dccppa", other, metric, measure));
        }
    }
    for scenario in &cx.scenarios {
        for &(a, b, metric, measure) in &pairs {
            let (Some(la), Some(lb)) = (id_of(cx, a), id_of(cx, b)) else {
                continue;
            };
            let Some(c) = test(cx, scenario, metric, la, lb) else {
                continue;
            };
            let kind = if a.ends_with("-code") {
                "as coded"
            } else {
                "fair"
            };
            let _ = writeln!(
                md,
                "| {scenario}, {kind} | {measure} | {la} vs {lb} | {} / {} | {} | {} | {} | {} | \
                 {:.3} | {} · {} ({}) | {} |",
                c.n_a,
                c.n_b,
                num(c.median_a),
                num(c.median_b),
                mean(cx, scenario, la, metric),
                mean(cx, scenario, lb, metric),
                c.a12,
                p_text(c.p_value),
                p_text(c.p_holm),
                c.method,
                verdict(c.p_holm, c.a12, metric)
            );
        }
    }
    md.push('\n');
    let _ = writeln!(
        md,
        "The `-code` lines set one path's points against a whole tree's or roadmap's edges, so \
         they measure the definitions, not the planners; the fair lines compare like with \
         like. Path length and clearance are over valid paths only. Every pair of planners, on \
         every metric, is in `comparisons.csv`.\n"
    );
}

/// The two lines of the paper's own Table III.
fn paper_lines(md: &mut String) {
    let column = |k: usize| -> Vec<f64> {
        let mut v: Vec<f64> = PAPER_TABLE3.iter().map(|r| r[k]).collect();
        v.sort_by(f64::total_cmp);
        v
    };
    let dccppa = column(0);
    let mean = |v: &[f64]| num(v.iter().sum::<f64>() / v.len() as f64);
    for (other, values) in [("RRT", column(2)), ("PRM", column(1))] {
        let t = mann_whitney(&dccppa, &values);
        let _ = writeln!(
            md,
            "| the paper's Table III | nodes as printed | DCCPPA vs {other} | 10 | {} | {} | {} | \
             {} | {:.3} | {} ({}) | {} |",
            num(quantile(&dccppa, 0.5)),
            num(quantile(&values, 0.5)),
            mean(&dccppa),
            mean(&values),
            t.a12,
            p_text(t.p_value),
            t.method.name(),
            verdict(t.p_value, t.a12, "path_nodes")
        );
    }
}

/// "fewer than rrt on paper-code and paper-figure", or with the scenarios split by direction:
/// how fair DCCPPA compares with `other` on `metric` over every scenario both ran on.
fn by_direction(cx: &Inputs<'_>, dccppa: &str, other: &str, metric: &str) -> Option<String> {
    let (lower, higher) = words(metric);
    let mut groups: Vec<(Direction, Vec<&str>)> = Vec::new();
    for scenario in &cx.scenarios {
        let Some(c) = test(cx, scenario, metric, dccppa, other) else {
            continue;
        };
        let d = direction(c.p_holm, c.a12);
        match groups.iter_mut().find(|(g, _)| *g == d) {
            Some((_, list)) => list.push(scenario),
            None => groups.push((d, vec![scenario])),
        }
    }
    if groups.is_empty() {
        return None;
    }
    let parts: Vec<String> = groups
        .iter()
        .enumerate()
        .map(|(k, (d, list))| {
            let word = match d {
                Direction::Lower => lower,
                Direction::Higher => higher,
                Direction::Neither => "no different",
            };
            let than = if k == 0 {
                format!(" than {other}")
            } else {
                String::new()
            };
            format!("{word}{than} on {}", list.join(" and "))
        })
        .collect();
    Some(parts.join(", "))
}

/// Whether every scenario's test points `wanted`.
fn everywhere(cx: &Inputs<'_>, a: &str, b: &str, metric: &str, wanted: Direction) -> bool {
    let tests: Vec<&ComparisonRow> = cx
        .scenarios
        .iter()
        .filter_map(|s| test(cx, s, metric, a, b))
        .collect();
    !tests.is_empty() && tests.iter().all(|c| direction(c.p_holm, c.a12) == wanted)
}

/// The verdict on the paper's claim, from the fair planners' tests: which way it goes against
/// RRT and PRM on the measure it rests on, and what the effort measures say beside it. `None`
/// when the experiment has no fair DCCPPA with a fair RRT or PRM.
pub(super) fn claim_verdict(cx: &Inputs<'_>) -> Option<String> {
    let dccppa = id_of(cx, "dccppa")?;
    let others: Vec<&str> = ["rrt", "prm"]
        .iter()
        .filter_map(|id| id_of(cx, id))
        .collect();
    let mut found = Vec::new();
    let mut holds = Vec::new();
    for &other in &others {
        let Some(text) = by_direction(cx, dccppa, other, VERDICT_MEASURE) else {
            continue;
        };
        found.push(text);
        let outcome = if everywhere(cx, dccppa, other, VERDICT_MEASURE, Direction::Lower) {
            "holds"
        } else if everywhere(cx, dccppa, other, VERDICT_MEASURE, Direction::Higher) {
            "is reversed"
        } else {
            "is not shown"
        };
        holds.push(format!("{outcome} against {other}"));
    }
    if found.is_empty() {
        return None;
    }
    let mut text = format!(
        "**Verdict.** On the paper's own measure, the nodes of the returned path counted alike \
         for every planner (`path_nodes`, valid paths), fair DCCPPA needs {}: the claim {}. The \
         verdict rests on path nodes alone, which measure how a path is written down, not how \
         hard the planner worked.",
        found.join("; "),
        holds.join(" and ")
    );
    for metric in EFFORT {
        let parts: Vec<String> = others
            .iter()
            .filter_map(|other| by_direction(cx, dccppa, other, metric))
            .collect();
        if !parts.is_empty() {
            let _ = write!(text, " In {}: {}.", effort_name(metric), parts.join("; "));
        }
    }
    if let Some(against) = against_the_means(cx, dccppa, &others) {
        let _ = write!(text, " {against}");
    }
    Some(text)
}

fn effort_name(metric: &str) -> &'static str {
    match metric {
        "samples" => "samples drawn",
        "cpu_us" => "CPU time (machine-dependent)",
        _ => "effort",
    }
}

/// The first fair test on path nodes whose verdict points against the means, said as an
/// example of what a rank test measures.
fn against_the_means(cx: &Inputs<'_>, dccppa: &str, others: &[&str]) -> Option<String> {
    for scenario in &cx.scenarios {
        for &other in others {
            let Some(c) = test(cx, scenario, VERDICT_MEASURE, dccppa, other) else {
                continue;
            };
            let mean_of =
                |p: &str| summary_row(cx, scenario, p, VERDICT_MEASURE).and_then(|r| r.mean);
            let (Some(ma), Some(mb)) = (mean_of(dccppa), mean_of(other)) else {
                continue;
            };
            let against = match direction(c.p_holm, c.a12) {
                Direction::Lower => ma > mb,
                Direction::Higher => ma < mb,
                Direction::Neither => false,
            };
            if against {
                return Some(format!(
                    "A rank test compares distributions, not means: on {scenario} DCCPPA is \
                     \"{}\" than {other} in path nodes with medians {} against {} but means {} \
                     against {}.",
                    verdict(c.p_holm, c.a12, VERDICT_MEASURE),
                    num(c.median_a),
                    num(c.median_b),
                    num(ma),
                    num(mb)
                ));
            }
        }
    }
    None
}
