//! What the report draws beyond the tables, recorded into the results directory at run time, so
//! that `harness report DIR` reads DIR and nothing else.
//!
//! Two things are kept: a copy of every scenario file (`scenarios/<name>.toml`, the text the run
//! read, checked against its digest in `meta.json`), for the maps; and `figures.json`, trial 0 of
//! every (scenario, planner) pair the report draws (`sweep::in_full`: all of them up to 12
//! scenarios) as it was planned: the poses its path is drawn through (none past
//! [`MAX_DRAWN_POINTS`]) and, for a planner whose explored graph has local steps or jumps
//! (DCCPPA's walk, up to [`MAX_DRAWN_EDGES`] edges), that graph.
//!
//! Design choice: trial 0 is planned a second time at the end of the run, untimed, with the
//! explored graph recorded and the same panic isolation as every trial; planners are
//! deterministic given the seed, so this is the trial of the row, and the trials themselves keep
//! their memory low and their timing clean. A planner that panics on the replay gets no figure,
//! and the report says so.

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::Context;
use planner_core::{DVec2, Edge, EdgeKind, Graph};
use serde::{Deserialize, Serialize};

use crate::experiment::ScenarioEntry;
use crate::run::{Identity, write_atomically};
use crate::trial::{TrialInput, drawn_poses, replay_trial};
use crate::views::View;

/// The trial-0 figures of a run.
pub const FIGURES_FILE: &str = "figures.json";
/// The folder holding the scenario files' copies.
pub const SCENARIOS_DIR: &str = "scenarios";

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
}

/// How many of a pair's first trials the paths chart overlays.
pub const DRAWN_TRIALS: u64 = 10;

/// Decimals kept of a later trial's drawn points: far below a pixel on any map, and a third of
/// the file.
pub const DRAWN_DECIMALS: i32 = 3;

/// An explored graph: vertex positions and edges between vertex indices, with their kinds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Construction {
    /// Vertex positions.
    pub vertices: Vec<[f64; 2]>,
    /// `(from, to, kind)`.
    pub edges: Vec<(u32, u32, EdgeKind)>,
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
}

/// The most edges a recorded construction holds: a walk that ran its budget out (10^5 steps and
/// more) is not drawn, since its picture would be an unreadable blot of tens of megabytes.
pub const MAX_DRAWN_EDGES: usize = 5000;

impl Construction {
    /// The graph's record, when it has local steps or jumps to show and at most
    /// [`MAX_DRAWN_EDGES`] edges.
    fn of(graph: &Graph) -> Option<Self> {
        let walked = graph
            .edges
            .iter()
            .any(|e| matches!(e.kind, EdgeKind::LocalStep | EdgeKind::Jump));
        (walked && graph.edges.len() <= MAX_DRAWN_EDGES).then(|| Self {
            vertices: graph.vertices.iter().map(|v| v.to_array()).collect(),
            edges: graph.edges.iter().map(|e| (e.from, e.to, e.kind)).collect(),
        })
    }

    /// Back to a graph, checking every edge's ends.
    pub fn graph(&self) -> anyhow::Result<Graph> {
        let vertices: Vec<DVec2> = self.vertices.iter().map(|&v| DVec2::from(v)).collect();
        let edges = self
            .edges
            .iter()
            .map(|(from, to, kind)| {
                anyhow::ensure!(
                    (*from as usize) < vertices.len() && (*to as usize) < vertices.len(),
                    "edge {from}-{to} names a vertex beyond the {} recorded",
                    vertices.len()
                );
                Ok(Edge {
                    from: *from,
                    to: *to,
                    kind: *kind,
                })
            })
            .collect::<anyhow::Result<_>>()?;
        Ok(Graph { vertices, edges })
    }
}

/// The most points a recorded path holds: a walk that ran its budget out is not drawn.
pub const MAX_DRAWN_POINTS: usize = 5000;

/// Trial 0 replayed for the figure, or `None` when the planner panicked on it. A path of more
/// than [`MAX_DRAWN_POINTS`] points is recorded as none.
pub fn first_trial(input: &TrialInput<'_>) -> Option<FirstTrial> {
    let outcome = replay_trial(input)?;
    let mut drawn = drawn_poses(&outcome);
    if drawn.len() > MAX_DRAWN_POINTS {
        drawn.clear();
    }
    Some(FirstTrial {
        scenario: input.scenario.to_string(),
        planner: input.planner_label.to_string(),
        drawn: drawn.iter().map(|p| p.position.to_array()).collect(),
        construction: outcome.graph.as_ref().and_then(Construction::of),
    })
}

/// A later trial's path replayed for the overlay chart, its points rounded to
/// [`DRAWN_DECIMALS`] decimals; `None` when it panicked, has no path or too many points.
pub fn later_trial(input: &TrialInput<'_>) -> Option<LaterTrial> {
    let drawn = drawn_poses(&replay_trial(input)?);
    let scale = 10f64.powi(DRAWN_DECIMALS);
    let round = |v: f64| (v * scale).round() / scale;
    (!drawn.is_empty() && drawn.len() <= MAX_DRAWN_POINTS).then(|| LaterTrial {
        scenario: input.scenario.to_string(),
        planner: input.planner_label.to_string(),
        trial: input.trial,
        drawn: drawn
            .iter()
            .map(|p| [round(p.position.x), round(p.position.y)])
            .collect(),
    })
}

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

/// The copy of scenario `name` in a results directory.
pub fn scenario_copy(dir: &Path, name: &str) -> PathBuf {
    dir.join(SCENARIOS_DIR).join(format!("{name}.toml"))
}

/// Copies every scenario file's text, as the run read it, into `dir/scenarios/`, with the map
/// files it reads beside it at the same relative paths. A map file whose relative path leaves
/// the results directory is not copied (the report then draws no map for that scenario and
/// says why); two scenarios whose map files share a path must share their bytes too.
pub fn copy_scenarios(dir: &Path, scenarios: &[ScenarioEntry]) -> anyhow::Result<()> {
    for entry in scenarios {
        write_scenario_copy(
            dir,
            &entry.scenario.name,
            entry.text.as_bytes(),
            &entry.files,
        )?;
    }
    Ok(())
}

/// Copies the scenario copies of one results directory into another.
pub fn copy_scenario_copies(from: &Path, to: &Path, identity: &Identity) -> anyhow::Result<()> {
    for scenario in &identity.scenarios {
        let source = scenario_copy(from, &scenario.name);
        let text =
            fs::read(&source).with_context(|| format!("cannot read {}", source.display()))?;
        let files: Vec<(PathBuf, std::sync::Arc<[u8]>)> = scenario
            .files
            .iter()
            .filter_map(|relative| {
                let copy = from.join(SCENARIOS_DIR).join(relative);
                fs::read(copy)
                    .ok()
                    .map(|bytes| (relative.clone(), bytes.into()))
            })
            .collect();
        write_scenario_copy(to, &scenario.name, &text, &files)?;
    }
    Ok(())
}

fn write_scenario_copy(
    dir: &Path,
    name: &str,
    text: &[u8],
    files: &[(PathBuf, std::sync::Arc<[u8]>)],
) -> anyhow::Result<()> {
    let folder = dir.join(SCENARIOS_DIR);
    fs::create_dir_all(&folder).with_context(|| format!("cannot create {}", folder.display()))?;
    write_atomically(&folder, &format!("{name}.toml"), |out| {
        use std::io::Write;
        Ok(out.write_all(text)?)
    })?;
    for (relative, bytes) in files {
        let Some(target) = inside(dir, &folder.join(relative)) else {
            continue;
        };
        if let Ok(existing) = fs::read(&target) {
            anyhow::ensure!(
                existing[..] == bytes[..],
                "{} is the copy of another scenario's map file of the same name and different \
                    bytes; give the map files distinct names",
                target.display()
            );
            continue;
        }
        let parent = target.parent().unwrap_or(dir);
        fs::create_dir_all(parent)
            .with_context(|| format!("cannot create {}", parent.display()))?;
        let file = target.file_name().unwrap_or_default().to_string_lossy();
        write_atomically(parent, &file, |out| {
            use std::io::Write;
            Ok(out.write_all(bytes)?)
        })?;
    }
    Ok(())
}

/// `path` with `..` folded, when it stays inside `dir`.
fn inside(dir: &Path, path: &Path) -> Option<PathBuf> {
    let folded = scenario::file::normalized(path);
    let within = folded.strip_prefix(scenario::file::normalized(dir)).ok()?;
    let escapes = within
        .components()
        .any(|c| matches!(c, std::path::Component::ParentDir));
    (!escapes).then_some(folded)
}
