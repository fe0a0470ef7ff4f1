//! The results directory as the run leaves it, and what reads it back: its file names, the
//! experiment's identity and `meta.json`, atomic writes, the commit that made them, and the
//! rows of a complete directory.
//!
//! Design choice: this is the contract every other tool reads (the report, merge, both OMPL
//! modules), kept apart from how a run produces it.

use std::fs::{self, File};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};
use serde::{Deserialize, Serialize};

use crate::budget::Limits;
use crate::planners::PlannerEntry;
use crate::record::{PathRow, TRACE_HEADER, TraceRow, TrialRecord, read_csv, write_csv};
use crate::sweep::Sweep;

/// Names of the files a run owns in its directory.
pub const TRIALS_FILE: &str = "trials.csv";
/// Path points, with `--paths`.
pub const PATHS_FILE: &str = "paths.csv";
/// Best-cost improvements of anytime planners, written when any planner records them.
pub const CONVERGENCE_FILE: &str = "convergence.csv";
/// Run description and experiment identity.
pub const META_FILE: &str = "meta.json";
/// Finished trials of a run in progress.
pub const JOURNAL_FILE: &str = "journal.jsonl";
/// The folder holding the scenario files' copies (`crate::scenarios`).
pub const SCENARIOS_DIR: &str = "scenarios";
/// Files derived from `trials.csv` by `harness report`; a new run removes them.
pub const DERIVED_FILES: [&str; 2] = ["summary.csv", "comparisons.csv"];

/// Which part of the trials a run does: `K/N` runs trials with `i % N == K − 1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// This shard, from 1.
    pub index: u64,
    /// Number of shards.
    pub count: u64,
}

impl std::str::FromStr for Shard {
    type Err = String;
    fn from_str(text: &str) -> Result<Self, String> {
        let err = || format!("expected K/N with 1 ≤ K ≤ N, for example 2/8; got {text:?}");
        let (k, n) = text.split_once('/').ok_or_else(err)?;
        let (index, count): (u64, u64) = (
            k.trim().parse().map_err(|_| err())?,
            n.trim().parse().map_err(|_| err())?,
        );
        if index == 0 || index > count {
            return Err(err());
        }
        Ok(Self { index, count })
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl Shard {
    /// Whether trial `trial` belongs to this shard.
    pub fn holds(&self, trial: u64) -> bool {
        trial % self.count == self.index - 1
    }
}

/// What defines the results of a run; two runs with equal identities write identical files
/// (timing aside).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Identity {
    /// Experiment name.
    pub name: String,
    /// Master seed.
    pub seed: u64,
    /// Trials per (scenario, planner).
    pub trials: u64,
    /// β of the objective J.
    pub beta: f64,
    /// Per-trial time limit.
    pub time_limit_ms: Option<u64>,
    /// The limits every planner shares (absent when none: each planner's own caps bind).
    #[serde(default, skip_serializing_if = "Limits::is_empty")]
    pub budget: Limits,
    /// How long each map's optimum may take (absent in older results: the default then).
    #[serde(default = "default_optimum_limit")]
    pub optimum_time_limit_ms: u64,
    /// Whether `paths.csv` is written.
    pub paths: bool,
    /// The shard, if only part of the trials run.
    pub shard: Option<Shard>,
    /// Scenario names and digests of their files, in order.
    pub scenarios: Vec<ScenarioIdentity>,
    /// Planners with every parameter, in order.
    pub planners: Vec<PlannerEntry>,
}

impl Identity {
    /// Whether planner `planner` runs on scenario `scenario` (indices).
    pub fn runs(&self, scenario: usize, planner: usize) -> bool {
        self.planners[planner].runs_on(&self.scenarios[scenario].name)
    }

    /// How many (scenario, planner) pairs run.
    pub fn pairs(&self) -> usize {
        (0..self.scenarios.len())
            .map(|s| {
                (0..self.planners.len())
                    .filter(|&p| self.runs(s, p))
                    .count()
            })
            .sum()
    }
}

/// A scenario as far as results depend on it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ScenarioIdentity {
    /// Name.
    pub name: String,
    /// Digest of the file and the files it reads ([`crate::scenarios::scenario_digest`]).
    pub digest: String,
    /// The map files it reads, relative to its file's folder (absent when none).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub files: Vec<PathBuf>,
    /// For a generated map of a `[[families]]` sweep: its family and swept values.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sweep: Option<Sweep>,
    /// Whether its trials get an `optimal_length` (written only when they do not).
    #[serde(default = "yes", skip_serializing_if = "is_yes")]
    pub optimum: bool,
}

/// How long the optimum of one map may take by default, ms (an experiment's
/// `optimum_time_limit_ms`).
pub const DEFAULT_OPTIMUM_TIME_LIMIT_MS: u64 = 10_000;

fn default_optimum_limit() -> u64 {
    DEFAULT_OPTIMUM_TIME_LIMIT_MS
}

fn yes() -> bool {
    true
}

#[allow(clippy::trivially_copy_pass_by_ref)] // serde's skip_serializing_if passes a reference
fn is_yes(b: &bool) -> bool {
    *b
}

/// The contents of `meta.json`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Meta {
    /// What the results depend on.
    pub identity: Identity,
    /// The command line that made them.
    pub command: Vec<String>,
    /// Worker threads.
    pub threads: usize,
    /// `harness` version.
    pub harness_version: String,
    /// The source tree's git commit, when it could be read (with `-dirty` for local changes
    /// outside `results/` and Markdown files).
    pub git_commit: Option<String>,
    /// Scenario files as given.
    pub scenario_files: Vec<PathBuf>,
    /// The report's optional sections the experiment asks for (`paper`, `peers`).
    #[serde(default)]
    pub report: Vec<String>,
    /// Trials this run (or shard) holds in all.
    pub trials_total: u64,
    /// Whether every trial is done and the tables are written.
    pub complete: bool,
    /// Wall time of this invocation's trials, seconds (not of resumed ones).
    #[serde(default)]
    pub trials_seconds: f64,
    /// The process's peak resident memory when the run finished, KiB (Linux only).
    #[serde(default)]
    pub peak_rss_kib: Option<u64>,
    /// When the run began (its first invocation, for a resumed run), UTC, RFC 3339; for rows
    /// imported from OMPL, the log's own date as it writes it. Absent in older results.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub started: Option<String>,
    /// The machine the timings were measured on (absent in older results, in imported ones,
    /// and where merged shards ran on different machines).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub machine: Option<crate::machine::Machine>,
    /// What was accepted against the rules, to be said wherever the results are shown (a log
    /// imported with `--force` though its problem is not its scenario's).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<String>,
    /// For rows imported from another tool: the run properties its files hold that no column
    /// does (they stay in those files).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub unmapped: Vec<String>,
    /// For rows imported from another tool: each file read, with the tool and version that
    /// wrote it (`forest-12.log (OMPL 2.0.1)`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub imported: Vec<String>,
}

/// Writes `bytes` to `dir/name` through a temporary file and a rename.
pub fn write_atomically(
    dir: &Path,
    name: &str,
    write: impl FnOnce(&mut BufWriter<File>) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    let tmp = dir.join(format!(".{name}.tmp"));
    let target = dir.join(name);
    let result = (|| {
        let mut out = BufWriter::new(
            File::create(&tmp).with_context(|| format!("cannot create {}", tmp.display()))?,
        );
        write(&mut out)?;
        let file = out.into_inner().map_err(|e| e.into_error())?;
        file.sync_all()?;
        fs::rename(&tmp, &target)
            .with_context(|| format!("cannot move {} into place", target.display()))
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result.with_context(|| format!("writing {}", target.display()))
}

/// `meta.json` of `dir`, `None` when there is none.
pub fn read_meta(dir: &Path) -> anyhow::Result<Option<Meta>> {
    let path = dir.join(META_FILE);
    match fs::read_to_string(&path) {
        Ok(text) => serde_json::from_str(&text)
            .map(Some)
            .with_context(|| format!("{} is not a harness meta.json", path.display())),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(e).with_context(|| format!("cannot read {}", path.display())),
    }
}

/// Reads `meta.json` of a results directory.
pub fn load_meta(dir: &Path) -> anyhow::Result<Meta> {
    read_meta(dir)?.with_context(|| {
        format!(
            "{} has no {META_FILE}: it is not a harness results directory",
            dir.display()
        )
    })
}

/// Writes `meta.json` atomically.
pub fn write_meta(dir: &Path, meta: &Meta) -> anyhow::Result<()> {
    write_atomically(dir, META_FILE, |out| {
        serde_json::to_writer_pretty(&mut *out, meta)?;
        writeln!(out)?;
        Ok(())
    })
}

/// The commit the harness was built from (its source tree's `HEAD`), `-dirty` when code outside
/// `results/` has uncommitted changes; `None` outside a git checkout.
pub fn git_commit() -> Option<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let git = |args: &[&str]| {
        std::process::Command::new("git")
            .args(args)
            .current_dir(dir)
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
    };
    let commit = git(&["rev-parse", "HEAD"])?;
    // Regenerated results are tracked too; rewriting them does not make the code dirty.
    let dirty = git(&[
        "status",
        "--porcelain",
        "--untracked-files=no",
        "--",
        ":(top)",
        ":(top,exclude)results",
    ])
    .is_some_and(|s| !s.is_empty());
    Some(if dirty {
        format!("{commit}-dirty")
    } else {
        commit
    })
}

/// Removes `path`; a file that is not there is no error.
pub fn remove_if_present(path: &Path) -> anyhow::Result<()> {
    match fs::remove_file(path) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
            Err(e).with_context(|| format!("cannot remove {}", path.display()))
        }
        _ => Ok(()),
    }
}

/// The rows of a complete results directory.
pub struct Results {
    /// `meta.json`.
    pub meta: Meta,
    /// `trials.csv`.
    pub records: Vec<TrialRecord>,
    /// `paths.csv`, when the run wrote paths.
    pub paths: Option<Vec<PathRow>>,
    /// `convergence.csv`, empty when no planner recorded its best cost.
    pub traces: Vec<TraceRow>,
}

/// The rows of `convergence.csv` in `dir`, none when it has none.
pub fn read_traces(dir: &Path) -> anyhow::Result<Vec<TraceRow>> {
    let file = dir.join(CONVERGENCE_FILE);
    if file.is_file() {
        read_csv(&file)
    } else {
        Ok(Vec::new())
    }
}

/// Reads `meta.json` of a results directory whose run is complete.
pub fn load_complete_meta(dir: &Path) -> anyhow::Result<Meta> {
    let meta = load_meta(dir)?;
    if !meta.complete {
        bail!(
            "{} holds an unfinished run; finish it with `harness run ... --resume`",
            dir.display()
        );
    }
    Ok(meta)
}

/// Loads the rows of a complete results directory.
pub fn load_results(dir: &Path) -> anyhow::Result<Results> {
    let meta = load_complete_meta(dir)?;
    let records = read_csv(&dir.join(TRIALS_FILE))?;
    let paths = if meta.identity.paths {
        Some(read_csv(&dir.join(PATHS_FILE))?)
    } else {
        None
    };
    let traces = read_traces(dir)?;
    Ok(Results {
        meta,
        records,
        paths,
        traces,
    })
}

/// Writes `convergence.csv` when there are rows, and removes a stale one when there are none.
pub fn write_traces(dir: &Path, traces: &[TraceRow]) -> anyhow::Result<()> {
    if traces.is_empty() {
        remove_if_present(&dir.join(CONVERGENCE_FILE))
    } else {
        write_atomically(dir, CONVERGENCE_FILE, |out| {
            Ok(write_csv(traces, &TRACE_HEADER, out)?)
        })
    }
}

/// Removes temporary files left by a crash during a final write, in the directory and in its
/// scenario copies' folder.
pub fn clear_temporaries(dir: &Path) -> anyhow::Result<()> {
    let copies = dir.join(SCENARIOS_DIR);
    if copies.is_dir() {
        clear_temporaries_in(&copies)?;
    }
    clear_temporaries_in(dir)
}

fn clear_temporaries_in(dir: &Path) -> anyhow::Result<()> {
    for entry in fs::read_dir(dir)? {
        let path = entry?.path();
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        if name.starts_with('.') && name.ends_with(".tmp") {
            remove_if_present(&path)?;
        }
    }
    Ok(())
}
