//! The report's section beside the peers: our medians on a map a peer measured, with the peers'
//! figures from `docs/peers.md` under them.
//!
//! Design choice: a peer's figure is shown only beside a planner of ours that ran the same map
//! with the parameters the figure was measured with ([`crate::peer_figures::figures_for`]).

use std::fmt::Write as _;

use crate::format::{given, rate};
use crate::inputs::{Inputs, median_of, summary_row};
use crate::peer_figures::{OMPL_CONDITIONS, PeerFigure, figures_for};

/// Our planners that peers measured, per scenario: (scenario index, planner index, figures);
/// none unless the experiment asks for the `peers` section.
pub(super) fn peer_pairs(cx: &Inputs<'_>) -> Vec<(usize, usize, Vec<&'static PeerFigure>)> {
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

pub(super) fn beside_peers(cx: &Inputs<'_>, md: &mut String) {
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
