//! What the report draws beyond the tables, as the run records it in `figures.json`, so that
//! a report reads the results directory and nothing else.
//!
//! Trial 0 of every (scenario, planner) pair the report draws ([`crate::sweep::in_full`]: all
//! of them up to 12 scenarios) as it was planned: the points its path is drawn through (none
//! past [`MAX_DRAWN_POINTS`]), and, for a planner whose explored graph has local steps or jumps
//! (DCCPPA's walk, up to [`MAX_DRAWN_EDGES`] edges), that graph; the next solved trials' paths;
//! the step-through pages written ([`crate::views`]); and, per scenario, the facts about its map
//! that only a planner or the judge can tell (DCCPPA's κ at the start, whether the straight line
//! is free). For a path the judge rejects, and for every explored edge, the run records which
//! pieces meet an obstacle by the judge's exact test, so the report marks them without judging.
//!
//! Design choice: these are plain records; what computes them (replaying a trial, the judge)
//! belongs to the run, so a report cannot re-decide anything the run decided.

use std::fs;
use std::path::Path;

use anyhow::Context;
use serde::{Deserialize, Serialize};

use crate::directory::write_atomically;
use crate::views::View;

/// The trial-0 figures of a run.
pub const FIGURES_FILE: &str = "figures.json";

/// Trial 0 of one (scenario, planner) pair, as the charts need it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FirstTrial {
    /// Scenario name.
    pub scenario: String,
    /// Planner label.
    pub planner: String,
    /// The points its path is drawn through (along the curves, for a curved path).
    pub drawn: Vec<[f64; 2]>,
    /// The explored graph, when it holds local steps or jumps.
    pub construction: Option<Construction>,
    /// For a path the judge rejects: the drawn pieces (`i`: from `drawn[i]` to `drawn[i + 1]`)
    /// that meet an obstacle.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub crossing: Vec<u32>,
}

/// A solved trial among trials 1 to [`DRAWN_TRIALS`] − 1 of a pair, for the chart that overlays
/// many trials: its path's drawn points, rounded to [`DRAWN_DECIMALS`] decimals.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LaterTrial {
    /// Scenario name.
    pub scenario: String,
    /// Planner label.
    pub planner: String,
    /// Trial index.
    pub trial: u64,
    /// The points its path is drawn through.
    pub drawn: Vec<[f64; 2]>,
    /// For a path the judge rejects: the drawn pieces that meet an obstacle, as in
    /// [`FirstTrial::crossing`].
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub crossing: Vec<u32>,
}

/// How many of a pair's first trials the paths chart overlays.
pub const DRAWN_TRIALS: u64 = 10;

/// Decimals kept of a later trial's drawn points: far below a pixel on any map, and a third of
/// the file.
pub const DRAWN_DECIMALS: i32 = 3;

/// What an edge of the explored graph is, for drawing; written `connection`, `local_step` or
/// `jump`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EdgeKind {
    /// A tree or roadmap connection.
    Connection,
    /// A DCCPPA local step toward the goal.
    LocalStep,
    /// A DCCPPA global-search jump.
    Jump,
}

/// An explored graph: vertex positions and edges between vertex indices, with their kinds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Construction {
    /// Vertex positions.
    pub vertices: Vec<[f64; 2]>,
    /// `(from, to, kind)`.
    pub edges: Vec<(u32, u32, EdgeKind)>,
    /// The edges (by index) that meet an obstacle.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub crossing: Vec<u32>,
}

/// One edge of a [`Construction`] as drawn: its two ends and its kind.
pub type DrawnEdge = ([f64; 2], [f64; 2], EdgeKind);

impl Construction {
    /// The two ends of every edge, checking that each names a recorded vertex.
    pub fn segments(&self) -> anyhow::Result<Vec<DrawnEdge>> {
        self.edges
            .iter()
            .map(|&(from, to, kind)| {
                let end = |v: u32| {
                    self.vertices.get(v as usize).copied().with_context(|| {
                        format!(
                            "edge {from}-{to} names a vertex beyond the {} recorded",
                            self.vertices.len()
                        )
                    })
                };
                Ok((end(from)?, end(to)?, kind))
            })
            .collect()
    }
}

/// What a scenario's map is, in the terms of a planner or the judge.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MapFacts {
    /// Scenario name.
    pub scenario: String,
    /// DCCPPA's κ field at the start (the paper's Eq. 1).
    pub start_kappa: f64,
    /// Whether the straight segment from start to goal meets no obstacle.
    pub straight_line_free: bool,
}

/// Every pair's trial 0 and its next solved trials, in the experiment's order.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Figures {
    /// One entry per pair whose trial 0 this run (or shard) holds and could replay.
    pub first_trials: Vec<FirstTrial>,
    /// The solved trials 1 to [`DRAWN_TRIALS`] − 1 this run (or shard) holds and could replay.
    #[serde(default)]
    pub later_trials: Vec<LaterTrial>,
    /// The step-through pages of the first trials ([`crate::views`]); none when the run wrote
    /// none.
    #[serde(default)]
    pub views: Vec<View>,
    /// Every scenario's [`MapFacts`], in the experiment's order.
    #[serde(default)]
    pub maps: Vec<MapFacts>,
}

/// The most edges a recorded construction holds: a walk that ran its budget out (10^5 steps and
/// more) is not drawn, since its picture would be an unreadable blot of tens of megabytes.
pub const MAX_DRAWN_EDGES: usize = 5000;

/// The most points a recorded path holds: a walk that ran its budget out is not drawn.
pub const MAX_DRAWN_POINTS: usize = 5000;

/// Writes `figures.json`.
pub fn write_figures(dir: &Path, figures: &Figures) -> anyhow::Result<()> {
    write_atomically(dir, FIGURES_FILE, |out| {
        serde_json::to_writer(&mut *out, figures)?;
        Ok(())
    })
}

/// Reads `figures.json`, or nothing when the directory has none.
pub fn read_figures(dir: &Path) -> anyhow::Result<Option<Figures>> {
    let path = dir.join(FIGURES_FILE);
    match fs::read_to_string(&path) {
        Ok(text) => serde_json::from_str(&text)
            .map(Some)
            .with_context(|| format!("{} is not a harness figures.json", path.display())),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(e).with_context(|| format!("cannot read {}", path.display())),
    }
}
