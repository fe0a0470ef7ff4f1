//! One scenario of an experiment as loaded: its file's text and the map files it reads (which
//! a results directory copies), the scenario, the planners' problem with its collision world,
//! and its optimum, computed once.
//!
//! Design choice: the optimum is computed lazily and at most once per entry, within a time
//! limit, and shared through a [`RoadmapCache`] by the scenarios of one map, so a run computes
//! it before its first trial and never inside one.

use std::path::{Path, PathBuf};
use std::sync::{Arc, OnceLock};
use std::time::{Duration, Instant};

use planner_core::Problem;
use reference::visibility::{self, RoadmapCache};
use results::Sweep;
use results::scenarios::scenario_digest;
use scenario::{LoadError, Scenario, SourceFile};

/// One scenario of an experiment.
#[derive(Debug, Clone)]
pub struct ScenarioEntry {
    /// The scenario file, as resolved.
    pub path: PathBuf,
    /// The file's text, as read (results directories keep a copy).
    pub text: String,
    /// The files its grids were read from, relative to the scenario file's folder, with their
    /// bytes as read (copied beside the scenario's copy).
    pub files: Vec<(PathBuf, Arc<[u8]>)>,
    /// The loaded scenario.
    pub scenario: Scenario,
    /// The planners' view of its problem, with the collision world built once for every trial.
    pub problem: Problem,
    /// For a generated map of a `[[families]]` sweep: its family and swept values.
    pub sweep: Option<Sweep>,
    /// Whether its trials get an `optimal_length` (an entry's `optimum = false`, or
    /// `--no-optimum`, turns it off).
    pub optimum_wanted: bool,
    /// The `optimal_length` of its trials, computed when first asked for.
    optimum: OnceLock<Option<f64>>,
}

/// Reads the files a scenario names, relative to the folder of the scenario file at `path`.
pub fn read_scenario_files(
    path: &Path,
    scenario: &Scenario,
) -> std::io::Result<Vec<(PathBuf, Arc<[u8]>)>> {
    let dir = path.parent().unwrap_or(Path::new(""));
    scenario
        .files
        .iter()
        .map(|relative| Ok((relative.clone(), std::fs::read(dir.join(relative))?.into())))
        .collect()
}

impl ScenarioEntry {
    /// The scenario's digest ([`scenario_digest`]), in hex.
    pub fn digest(&self) -> String {
        scenario_digest(&self.text, &self.files)
    }

    /// Loads and validates a scenario file.
    pub fn load(path: &Path) -> Result<Self, LoadError> {
        let source = SourceFile::read(path)?;
        let scenario = Scenario::from_source(&source)?;
        let files = read_scenario_files(path, &scenario).map_err(|e| {
            source.invalid(vec![scenario::Diagnostic {
                location: None,
                field: None,
                message: format!("cannot read a map file it names: {e}"),
            }])
        })?;
        Ok(Self::new(
            path.to_path_buf(),
            source.text().to_string(),
            files,
            scenario,
        ))
    }

    /// An entry for a scenario already read.
    pub fn new(
        path: PathBuf,
        text: String,
        files: Vec<(PathBuf, Arc<[u8]>)>,
        scenario: Scenario,
    ) -> Self {
        Self {
            path,
            text,
            files,
            problem: Problem::new(&scenario.problem),
            scenario,
            sweep: None,
            optimum_wanted: true,
            optimum: OnceLock::new(),
        }
    }

    /// Its trials get no `optimal_length`.
    pub fn without_optimum(mut self) -> Self {
        self.optimum_wanted = false;
        self.optimum = OnceLock::from(None);
        self
    }

    /// Computes the optimum ([`Self::optimal_length`]) unless known, giving up after `limit`:
    /// then it stays empty, and the warning naming the map is returned.
    pub fn compute_optimum(&self, roadmaps: &RoadmapCache, limit: Duration) -> Option<String> {
        if self.optimum.get().is_some() {
            return None;
        }
        let until = Instant::now() + limit;
        let p = &self.problem;
        let ends = (p.start.position, p.goal.position, p.goal_tolerance);
        let found =
            visibility::optimal_length_within(roadmaps, &p.world, ends, || Instant::now() >= until);
        let _ = self.optimum.set(found.flatten());
        found.is_none().then(|| {
            format!(
                "the optimum of {} took longer than its {} ms (optimum_time_limit_ms), so its \
                 optimal_length and length_ratio are empty",
                self.scenario.name,
                limit.as_millis()
            )
        })
    }

    /// An entry for a generated map, its optimum already known from the generator's check.
    pub fn generated(path: PathBuf, map: families::Generated, sweep: Option<Sweep>) -> Self {
        let mut entry = Self::new(path, map.text, Vec::new(), map.scenario);
        entry.sweep = sweep;
        entry.optimum = OnceLock::from(Some(map.optimal_length));
        entry
    }

    /// The length of the point robot's shortest path from the start to the goal region (the
    /// `visibility` optimum, a lower bound for a car), computed once; `None` without a path.
    /// `roadmaps` lets scenarios of one map share its obstacle graph.
    pub fn optimal_length(&self, roadmaps: &RoadmapCache) -> Option<f64> {
        *self.optimum.get_or_init(|| {
            let p = &self.problem;
            visibility::optimal_length(
                roadmaps,
                &p.world,
                p.start.position,
                p.goal.position,
                p.goal_tolerance,
            )
        })
    }
}
