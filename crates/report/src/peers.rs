//! The report's section beside the peers: our medians on a map a peer measured, with the peers'
//! figures from `docs/peers.md` under them.
//!
//! Design choice: a peer's figure is shown only beside a planner of ours that ran the same map
//! with the parameters the figure was measured with ([`crate::peer_figures::figures_for`]). It
//! is the `peers` [`Section`]: its table after the preamble, the peers' lengths as reference
//! lines on the convergence charts, and their times in the timing section.

use std::fmt::Write as _;

use crate::charts;
use crate::format::{given, rate};
use crate::inputs::{Inputs, median_of, summary_row};
use crate::peer_figures::{OMPL_CONDITIONS, PeerFigure, figures_for};
use crate::section::Section;

/// The `peers` section.
pub(crate) struct Peers;

impl Section for Peers {
    fn active(&self, cx: &Inputs<'_>) -> bool {
        !peer_pairs(cx).is_empty()
    }

    fn typed(&self) -> &'static str {
        "the peers' figures (from `docs/peers.md`)"
    }

    fn results(&self, cx: &Inputs<'_>, md: &mut String) {
        beside_peers(cx, md);
    }

    fn references(
        &self,
        cx: &Inputs<'_>,
        si: usize,
        plotted: &[&str],
        out: &mut Vec<charts::Reference>,
    ) {
        peer_references(cx, si, plotted, out);
    }

    fn timing(&self, cx: &Inputs<'_>, md: &mut String) {
        peer_timing(cx, md);
    }
}

/// Our planners that peers measured, per scenario: (scenario index, planner index, figures);
/// none unless the experiment asks for the `peers` section.
fn peer_pairs(cx: &Inputs<'_>) -> Vec<(usize, usize, Vec<&'static PeerFigure>)> {
    let mut out = Vec::new();
    if !cx.asks_for("peers") {
        return out;
    }
    for (si, scenario) in cx.scenarios.iter().enumerate() {
        for (pi, _) in cx.planners_on(si) {
            let entry = &cx.meta.identity.planners[pi];
            let figures: Vec<_> = figures_for(scenario, &entry.id, &entry.params).collect();
            if !figures.is_empty() {
                out.push((si, pi, figures));
            }
        }
    }
    out
}

fn beside_peers(cx: &Inputs<'_>, md: &mut String) {
    let _ = writeln!(
        md,
        "## Beside the planners people use
"
    );
    let _ = writeln!(
        md,
        "Each of our planners that a peer measured on the same map, its medians (vertices over \
            all trials, path \
         metrics over valid paths) and, under it, the peers' figures as `docs/peers.md` gives \
         them: {OMPL_CONDITIONS}. \
         A peer's simplified length is after its own simplifier, ours after `simplify = true` \
         (random shortcuts with \
         the planner's steering). Times are in the timing section.\n"
    );
    let _ = writeln!(
        md,
        "| scenario | planner | solved | vertices | path length | simplified | max curvature | \
            note |"
    );
    let _ = writeln!(md, "| --- | --- | ---: | ---: | ---: | ---: | ---: | --- |");
    for (si, pi, figures) in peer_pairs(cx) {
        let (scenario, label) = (&cx.scenarios[si], &cx.planners[pi]);
        let get = |m: &str| median_of(cx, scenario, label, m);
        let _ = writeln!(
            md,
            "| {scenario} | **{label}** (ours) | {} | {} | {} | {} | {} | |",
            rate(summary_row(cx, scenario, label, "success_rate")),
            get("vertices"),
            get("path_length"),
            get("path_length_simplified"),
            get("max_curvature"),
        );
        let about_paths = |f: &&&PeerFigure| {
            f.vertices
                .or(f.path_length)
                .or(f.path_length_simplified)
                .is_some()
                || !f.note.is_empty()
        };
        for f in figures.iter().filter(about_paths) {
            let _ = writeln!(
                md,
                "| | {} | | {} | {} | {} | | {} |",
                f.peer,
                given(f.vertices),
                given(f.path_length),
                given(f.path_length_simplified),
                f.note
            );
        }
    }
    md.push('\n');
}

fn peer_references(cx: &Inputs<'_>, si: usize, plotted: &[&str], out: &mut Vec<charts::Reference>) {
    for (psi, pi, figures) in peer_pairs(cx) {
        if psi != si || !plotted.contains(&cx.planners[pi].as_str()) {
            continue;
        }
        for f in figures {
            if let Some(value) = f.path_length {
                out.push(charts::Reference {
                    label: format!("{} ({})", f.peer, cx.planners[pi]),
                    value,
                    planner: None,
                });
            }
        }
    }
}

fn peer_timing(cx: &Inputs<'_>, md: &mut String) {
    let pairs = peer_pairs(cx);
    if !pairs.is_empty() {
        let _ = writeln!(
            md,
            "Beside the peers (their medians as `docs/peers.md` gives them, measured on another \
             run of a machine of the same kind; ratio = peer's time / ours, above 1 when ours is \
             faster). The ratios are not like-for-like: ours is this run's CPU time of `plan`, \
             theirs what `docs/peers.md` says each peer measured (its note says how), on another \
             run, and each planner does its own work to solve the map (the vertices each built \
             are in the table beside the peers).\n"
        );
        let _ = writeln!(
            md,
            "| scenario | planner | ours (ms) | peer | peer (ms) | ratio (not like-for-like) | \
             note |"
        );
        let _ = writeln!(md, "| --- | --- | ---: | --- | ---: | ---: | --- |");
        for (si, pi, figures) in pairs {
            let (scenario, label) = (&cx.scenarios[si], &cx.planners[pi]);
            let ours = summary_row(cx, scenario, label, "cpu_us")
                .and_then(|r| r.median)
                .map(|us| us / 1000.0);
            for f in figures.iter().filter(|f| f.time_ms.is_some()) {
                let ratio = ours.zip(f.time_ms).map(|(o, p)| p / o);
                let _ = writeln!(
                    md,
                    "| {scenario} | {label} | {} | {} | {} | {} | {} |",
                    given(ours),
                    f.peer,
                    given(f.time_ms),
                    ratio.map_or("–".into(), |r| format!("{r:.2}")),
                    f.time_note
                );
            }
        }
        md.push('\n');
    }
}
