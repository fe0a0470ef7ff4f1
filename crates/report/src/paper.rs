//! The paper's sections of a report: its Table III beside ours, the test of its claim, and what
//! differs from it.
//!
//! Design choice: the paper's own numbers are data ([`PAPER_TABLE3`]), tested like ours; every
//! other number here comes from `trials.csv`. It is the `paper` [`Section`]: its table and the
//! claim's test after the preamble, the claim's verdict in the answer, a Table III chart per
//! scenario, and the differences after the definitions.

use std::fmt::Write as _;

use crate::charts;
use crate::claim::{claim, claim_verdict};
use crate::format::{BOOTSTRAP_MIN_N, mean_ci, num};
use crate::inputs::{Inputs, id_of, rows_of, summary_row};
use crate::section::Section;
use crate::table3::PAPER_TABLE3;
use results::Kind;
use results::record::TrialStatus;

/// The `paper` section.
pub(crate) struct Paper;

impl Section for Paper {
    fn active(&self, cx: &Inputs<'_>) -> bool {
        cx.asks_for("paper")
    }

    fn typed(&self) -> &'static str {
        "the paper's own Table III"
    }

    fn answer(&self, cx: &Inputs<'_>) -> Option<String> {
        claim_verdict(cx)
    }

    fn results(&self, cx: &Inputs<'_>, md: &mut String) {
        table3(cx, md);
        claim(cx, md);
    }

    fn charts(
        &self,
        cx: &Inputs<'_>,
        si: usize,
        out: &mut Vec<(String, String)>,
    ) -> anyhow::Result<()> {
        table3_chart(cx, si, out)
    }

    fn after_definitions(&self, md: &mut String) {
        differences(md);
    }
}

fn table3(cx: &Inputs<'_>, md: &mut String) {
    let code = [
        id_of(cx, "dccppa-code"),
        id_of(cx, "prm-code"),
        id_of(cx, "rrt-code"),
    ];
    let shown = cx.meta.identity.trials.min(10);
    let _ = writeln!(md, "## The paper's Table III and ours\n");
    let _ = writeln!(
        md,
        "The paper counts \"nodes to reach the goal\", but its code prints three different \
            things: DCCPPA the points of \
         one path, PRM every directed edge of its roadmap (self-loops included), RRT every edge \
         of its tree. The \
         `-code` planners reproduce that code and report the same counts. Trials 0-{} of this \
         run:\n",
        shown.saturating_sub(1)
    );
    let paper_means: Vec<f64> = (0..3)
        .map(|k| PAPER_TABLE3.iter().map(|r| r[k]).sum::<f64>() / 10.0)
        .collect();
    for scenario in &cx.scenarios {
        code_counts_table(cx, scenario, &code, shown, &paper_means, md);
    }
    what_table3_is(cx, &paper_means, md);
    path_nodes_tables(cx, shown, md);
}

/// What the shipped code can and cannot print, from this run: its RRT's and PRM's counts against
/// the paper's means, whether its DCCPPA can start with a local step, and which maps are
/// degenerate (the straight line from start to goal is free).
fn what_table3_is(cx: &Inputs<'_>, paper_means: &[f64], md: &mut String) {
    let mut facts = Vec::new();
    for (id, k, what) in [
        ("rrt-code", 2, "tree edges"),
        ("prm-code", 1, "roadmap edges"),
    ] {
        let Some(label) = id_of(cx, id) else { continue };
        let means: Vec<String> = cx
            .scenarios
            .iter()
            .filter_map(|s| {
                let m = summary_row(cx, s, label, "reported_nodes")?.mean?;
                Some(format!(
                    "{} on {s} ({:.1}× the paper's {})",
                    num(m),
                    m / paper_means[k],
                    num(paper_means[k])
                ))
            })
            .collect();
        if !means.is_empty() {
            facts.push(format!(
                "its {} counts a mean of {} {what} per trial",
                id.trim_end_matches("-code").to_uppercase(),
                means.join(" and ")
            ));
        }
    }
    let threshold = cx
        .meta
        .identity
        .planners
        .iter()
        .find(|p| p.id == "dccppa-code")
        .and_then(|p| p.params.get("threshold")?.as_float());
    let mut degenerate = Vec::new();
    let mut jumps = Vec::new();
    for name in &cx.scenarios {
        let Some(facts) = cx.map_facts(name) else {
            continue;
        };
        if threshold.is_some_and(|t| facts.start_kappa > t) {
            jumps.push(format!("{} on {name}", num(facts.start_kappa)));
        }
        if facts.straight_line_free {
            degenerate.push(name.as_str());
        }
    }
    if let (Some(threshold), false) = (threshold, jumps.is_empty()) {
        facts.push(format!(
            "κ at the start is {}, above its DCCPPA's threshold {}, so that DCCPPA's first move \
             is always a global-search jump, never the local steps the paper's Fig. 3 begins \
             with",
            jumps.join(" and "),
            num(threshold)
        ));
    }
    if !facts.is_empty() {
        let _ = writeln!(
            md,
            "**What Table III is.** The shipped code cannot print the paper's numbers: {}.\n",
            facts.join("; ")
        );
    }
    if !degenerate.is_empty() {
        let _ = writeln!(
            md,
            "**Degenerate maps.** On {} the straight line from start to goal is free, so a \
             planner that tries it first (fair PRM joins start and goal before it samples) \
             answers with 2 path nodes and no samples; node counts there say little about \
             planning.\n",
            degenerate.join(" and ")
        );
    }
}

/// The paper's Table III beside the `-code` planners' own counts on one scenario, trials 0-9,
/// with their means over all trials.
pub(super) fn code_counts_table(
    cx: &Inputs<'_>,
    scenario: &str,
    code: &[Option<&str>; 3],
    shown: u64,
    paper_means: &[f64],
    md: &mut String,
) {
    let cols: Vec<(&str, Vec<f64>)> = code
        .iter()
        .flatten()
        .map(|&label| {
            let v = (0..shown)
                .map(|t| {
                    crate::inputs::rows_of(cx, scenario, label)
                        .iter()
                        .find(|r| r.trial == t)
                        .map_or(f64::NAN, |r| r.reported_nodes as f64)
                })
                .collect();
            (label, v)
        })
        .collect();
    if cols.is_empty() {
        return;
    }
    let _ = writeln!(md, "**{scenario}**\n");
    let mut header = "| trial | paper DCCPPA | paper PRM | paper RRT |".to_string();
    let mut rule = "| ---: | ---: | ---: | ---: |".to_string();
    for (label, _) in &cols {
        let _ = write!(header, " {label} |");
        rule.push_str(" ---: |");
    }
    let _ = writeln!(md, "{header}\n{rule}");
    for t in 0..shown as usize {
        let paper = PAPER_TABLE3
            .get(t)
            .map_or(["–".to_string(), "–".into(), "–".into()], |r| {
                r.map(|v| format!("{v}"))
            });
        let mut line = format!("| {t} | {} | {} | {} |", paper[0], paper[1], paper[2]);
        for (_, v) in &cols {
            let _ = write!(line, " {} |", num(v[t]));
        }
        let _ = writeln!(md, "{line}");
    }
    let mut line = format!(
        "| **mean** | **{}** | **{}** | **{}** |",
        num(paper_means[0]),
        num(paper_means[1]),
        num(paper_means[2])
    );
    for (_, v) in &cols {
        let _ = write!(
            line,
            " **{}** |",
            num(v.iter().sum::<f64>() / v.len() as f64)
        );
    }
    let _ = writeln!(md, "{line}\n");
    let mut over_all = String::new();
    for (label, _) in &cols {
        let row = summary_row(cx, scenario, label, "reported_nodes");
        let _ = write!(over_all, "{label} {}, ", mean_ci(row));
    }
    let _ = writeln!(
        md,
        "Over all {} trials the means [95 % interval, bootstrap up to {} values and normal \
         past; † from fewer than {BOOTSTRAP_MIN_N} values, unreliable] are: {}.\n",
        cx.meta.identity.trials,
        crate::stats::BOOTSTRAP_MAX_N,
        over_all.trim_end_matches(", ")
    );
}

/// Trials 0-9 of every planner with one definition for all: the returned path's nodes.
pub(super) fn path_nodes_tables(cx: &Inputs<'_>, shown: u64, md: &mut String) {
    let fair: Vec<&str> = cx.planners.iter().map(String::as_str).collect();
    let _ = writeln!(
        md,
        "With one definition for every planner, the nodes of the returned path (`path_nodes`, \
            every returned path, valid or not), trials \
         0-{}:\n",
        shown.saturating_sub(1)
    );
    for scenario in &cx.scenarios {
        let _ = writeln!(md, "**{scenario}**\n");
        let mut header = "| trial |".to_string();
        let mut rule = "| ---: |".to_string();
        for label in &fair {
            let _ = write!(header, " {label} |");
            rule.push_str(" ---: |");
        }
        let _ = writeln!(md, "{header}\n{rule}");
        for t in 0..shown {
            let mut line = format!("| {t} |");
            for label in &fair {
                let cell = crate::inputs::rows_of(cx, scenario, label)
                    .iter()
                    .find(|r| r.trial == t)
                    .map_or("–".to_string(), |r| {
                        let mark = if r.valid { "" } else { "×" };
                        match r.path_nodes {
                            Some(nodes) if r.status == TrialStatus::Solved => {
                                format!("{nodes}{mark}")
                            }
                            _ => "failed".to_string(),
                        }
                    });
                let _ = write!(line, " {cell} |");
            }
            let _ = writeln!(md, "{line}");
        }
        md.push('\n');
    }
    let _ = writeln!(
        md,
        "× marks a path the independent validator rejects (it crosses an obstacle or misses the \
            goal).\n"
    );
}

fn differences(md: &mut String) {
    let _ = writeln!(md, "## What differs from the paper\n");
    for line in [
        "The map: the original code's map (`paper-code`: three unit circles, the straight line \
            from start to goal is free) is not the one the paper's figures show. `paper-figure` \
        estimates the figure's map from the marker sizes; its true radii cannot be recovered.",
        "The counts: the paper's table compares one path's points (DCCPPA) with a whole roadmap's \
            directed edges (PRM) and a whole tree's edges (RRT). The `-code` planners reproduce \
        those definitions; the fair planners all report path nodes.",
        "Collision checks: the original code checks no DCCPPA edge, no PRM edge and only the new \
            points of RRT; the fair planners check every edge exactly, and the validator judges \
        every path the same way.",
        "Trials: the paper ran 10; the statistical run uses the same master seed, so its first 10 \
            trials are the 10-trial table's.",
        "DCCPPA's fair version adds what the paper describes but does not define (a directional \
            search cone that widens, backtracking at dead ends, budgets); see the `dccppa` \
        crate's documentation.",
    ] {
        let _ = writeln!(md, "- {line}");
    }
    md.push('\n');
}

/// The Table III chart: a panel per count definition, the paper's column beside the `-code`
/// planner that prints that count, and a panel of the fair planners' path nodes.
fn table3_chart(cx: &Inputs<'_>, si: usize, out: &mut Vec<(String, String)>) -> anyhow::Result<()> {
    let name = &cx.scenarios[si];
    let shown = cx.meta.identity.trials.min(10);
    let counts = |label: &str| -> Vec<Option<f64>> {
        let rows = rows_of(cx, name, label);
        (0..shown)
            .map(|t| {
                rows.iter()
                    .find(|r| r.trial == t && r.status == TrialStatus::Solved)
                    .map(|r| r.reported_nodes as f64)
            })
            .collect()
    };
    let mut panels = Vec::new();
    for (id, column, title) in [
        ("dccppa-code", 0, "DCCPPA: the points of its path"),
        ("rrt-code", 2, "RRT: the edges of its tree"),
        (
            "prm-code",
            1,
            "PRM: the directed edges of its roadmap, self-loops included",
        ),
    ] {
        let Some(label) = id_of(cx, id) else { continue };
        let paper = PAPER_TABLE3
            .iter()
            .take(shown as usize)
            .map(|r| Some(r[column]));
        panels.push(charts::Table3Panel {
            title: title.to_string(),
            bars: vec![
                charts::Bars {
                    label: "the paper's Table III".to_string(),
                    paper: true,
                    values: paper.collect(),
                },
                charts::Bars {
                    label: label.to_string(),
                    paper: false,
                    values: counts(label),
                },
            ],
        });
    }
    let fair: Vec<charts::Bars> = cx
        .planners_on(si)
        .into_iter()
        .filter(|&(pi, _)| cx.meta.identity.planners[pi].kind == Kind::Fair)
        .map(|(_, label)| charts::Bars {
            label: label.to_string(),
            paper: false,
            values: counts(label),
        })
        .collect();
    if !fair.is_empty() {
        panels.push(charts::Table3Panel {
            title: "Fair planners: the points of the returned path".to_string(),
            bars: fair,
        });
    }
    if panels.is_empty() {
        return Ok(());
    }
    let file = format!("trials-{name}.svg");
    let last = shown.saturating_sub(1);
    charts::table3_panels(
        &cx.dir.join(&file),
        &format!("Table III beside our counts on {name}, trials 0-{last}, one panel per count"),
        &panels,
    )?;
    out.push((
        file,
        format!("Table III as bars on {name}: the paper's counts beside ours, trials 0-{last}"),
    ));
    Ok(())
}
