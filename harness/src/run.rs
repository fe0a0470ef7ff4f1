//! `harness run`: every (scenario, planner, trial) of an experiment, in parallel, into a results
//! directory that survives interruption.
//!
//! Design choices:
//! - Trials run on a rayon pool in any order; workers send finished trials, with their journal
//!   lines already encoded, in small batches through a channel to this thread, which appends them
//!   to `journal.jsonl` and keeps them. At the end the rows are sorted by
//!   (scenario, planner, trial) in the experiment's order and written, so the files do not depend
//!   on the thread count or the schedule.
//! - Every final file is written to a temporary name and renamed into place: a crash never
//!   leaves a truncated `trials.csv`. Beside it go `paths.csv` (with `--paths`) and
//!   `convergence.csv` (when an anytime planner recorded its best cost), ordered the same way.
//! - The journal holds one JSON line per finished trial, whose payload is the trial's CSV text.
//!   JSON makes a line torn by a kill unparseable (so it is dropped, and that trial rerun), and
//!   CSV keeps every number exactly as `trials.csv` writes it (JSON has no infinity).
//! - `meta.json` carries the experiment's identity (names, seed, trials, β, time limit, paths flag,
//!   shard, scenario digests, every planner parameter), which decides whether a directory may be
//!   resumed, must be replaced (`--force`), or is refused.

use std::collections::HashSet;
use std::fs::{self, File, OpenOptions};
use std::io::{BufRead, BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use anyhow::{Context, bail};
use indicatif::ProgressBar;
use planner_core::seed::trial_seed;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::experiment::{Experiment, PlannerEntry};
use crate::figures::{
    DRAWN_TRIALS, FIGURES_FILE, Figures, SCENARIOS_DIR, copy_scenarios, first_trial, later_trial,
    write_figures,
};
use crate::record::{
    PATH_HEADER, PathRow, TRACE_HEADER, TRIAL_HEADER, TraceRow, TrialRecord, TrialStatus,
    csv_lines, parse_csv_lines, read_csv, write_csv,
};
use crate::registry;
use crate::trial::{TrialInput, TrialResult, run_trial};
use reference::visibility::RoadmapCache;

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

/// How to run.
#[derive(Clone, Debug, Default)]
pub struct RunOptions {
    /// Results directory.
    pub out: PathBuf,
    /// Worker threads (default: all cores).
    pub threads: Option<usize>,
    /// Write `paths.csv`.
    pub paths: bool,
    /// Run one shard only.
    pub shard: Option<Shard>,
    /// Continue an interrupted run.
    pub resume: bool,
    /// Replace another experiment's results.
    pub force: bool,
    /// No progress bar.
    pub quiet: bool,
    /// The command line, for `meta.json`.
    pub command: Vec<String>,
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
    /// Whether `paths.csv` is written.
    pub paths: bool,
    /// The shard, if only part of the trials run.
    pub shard: Option<Shard>,
    /// Scenario names and digests of their files, in order.
    pub scenarios: Vec<ScenarioIdentity>,
    /// Planners with every parameter, in order.
    pub planners: Vec<PlannerEntry>,
}

/// A scenario as far as results depend on it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ScenarioIdentity {
    /// Name.
    pub name: String,
    /// Digest of the file and the files it reads (`experiment::scenario_digest`).
    pub digest: String,
    /// The map files it reads, relative to its file's folder (absent when none).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub files: Vec<PathBuf>,
    /// For a generated map of a `[[families]]` sweep: its family and swept values.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sweep: Option<crate::sweep::Sweep>,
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
    /// For rows imported from another tool: each file read, with the tool and version that
    /// wrote it (`forest-12.log (OMPL 2.0.1)`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub imported: Vec<String>,
}

impl Meta {
    /// The description of a run of `experiment` that has not finished its `trials` yet.
    fn unfinished(
        experiment: &Experiment,
        options: &RunOptions,
        identity: Identity,
        threads: usize,
        trials: usize,
    ) -> Self {
        Self {
            identity,
            command: options.command.clone(),
            threads,
            harness_version: env!("CARGO_PKG_VERSION").to_string(),
            git_commit: git_commit(),
            scenario_files: experiment
                .scenarios
                .iter()
                .map(|s| s.path.clone())
                .collect(),
            report: experiment.report.clone(),
            trials_total: trials as u64,
            complete: false,
            trials_seconds: 0.0,
            peak_rss_kib: None,
            imported: Vec::new(),
        }
    }
}

/// The process's peak resident set size (`VmHWM` in `/proc/self/status`), where the platform
/// reports it.
fn peak_rss_kib() -> Option<u64> {
    let status = fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// What a run did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RunReport {
    /// Trials this run or shard holds.
    pub total: usize,
    /// Trials taken from the journal of an interrupted run.
    pub resumed: usize,
    /// Trials run now.
    pub ran: usize,
    /// Wall time of the trials.
    pub elapsed: Duration,
}

impl Identity {
    /// The identity of `experiment` run with `options`.
    pub fn of(experiment: &Experiment, options: &RunOptions) -> Self {
        Self {
            name: experiment.name.clone(),
            seed: experiment.seed,
            trials: experiment.trials,
            beta: experiment.beta,
            time_limit_ms: experiment.time_limit_ms,
            paths: options.paths,
            shard: options.shard,
            scenarios: experiment
                .scenarios
                .iter()
                .map(|s| ScenarioIdentity {
                    name: s.scenario.name.clone(),
                    digest: s.digest(),
                    files: s
                        .files
                        .iter()
                        .map(|(relative, _)| relative.clone())
                        .collect(),
                    sweep: s.sweep.clone(),
                })
                .collect(),
            planners: experiment.planners.clone(),
        }
    }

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

/// The (scenario, planner, trial) coordinates of a trial, as indices into the experiment.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
struct Key {
    scenario: usize,
    planner: usize,
    trial: u64,
}

/// One journal line.
#[derive(Serialize, Deserialize)]
struct JournalLine {
    key: Key,
    /// The trial's `trials.csv` row, as CSV text.
    row: String,
    /// Its `paths.csv` rows, as CSV text.
    path: String,
    /// Its `convergence.csv` rows, as CSV text.
    #[serde(default)]
    trace: String,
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

fn read_meta(dir: &Path) -> anyhow::Result<Option<Meta>> {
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

/// Reads the journal's complete lines, truncating a torn last line so appends start clean.
fn read_journal(path: &Path) -> anyhow::Result<Vec<JournalLine>> {
    let file = match File::open(path) {
        Ok(f) => f,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(e).with_context(|| format!("cannot read {}", path.display())),
    };
    let mut reader = BufReader::new(file);
    let mut lines = Vec::new();
    let mut good_bytes = 0u64;
    let mut buffer = String::new();
    loop {
        buffer.clear();
        let n = reader.read_line(&mut buffer)?;
        if n == 0 || !buffer.ends_with('\n') {
            break;
        }
        match serde_json::from_str::<JournalLine>(&buffer) {
            Ok(line) => {
                lines.push(line);
                good_bytes += n as u64;
            }
            Err(_) => break,
        }
    }
    let file = OpenOptions::new().write(true).open(path)?;
    if file.metadata()?.len() != good_bytes {
        file.set_len(good_bytes)?;
    }
    Ok(lines)
}

fn remove_if_present(path: &Path) -> anyhow::Result<()> {
    match fs::remove_file(path) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
            Err(e).with_context(|| format!("cannot remove {}", path.display()))
        }
        _ => Ok(()),
    }
}

/// Removes every file a run owns, leaving other files in the directory alone.
fn clear_results(dir: &Path) -> anyhow::Result<()> {
    for name in [
        TRIALS_FILE,
        PATHS_FILE,
        CONVERGENCE_FILE,
        META_FILE,
        JOURNAL_FILE,
        FIGURES_FILE,
    ]
    .into_iter()
    .chain(DERIVED_FILES)
    {
        remove_if_present(&dir.join(name))?;
    }
    for entry in fs::read_dir(dir)? {
        let path = entry?.path();
        let name = path.file_name().map(|n| n.to_string_lossy().into_owned());
        if name.is_some_and(|n| n.starts_with("external-") && n.ends_with(".log")) {
            remove_if_present(&path)?;
        }
    }
    match fs::remove_dir_all(dir.join(SCENARIOS_DIR)) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
            Err(e).with_context(|| format!("cannot remove {}", dir.join(SCENARIOS_DIR).display()))
        }
        _ => Ok(()),
    }
}

/// Removes temporary files left by a crash during a final write, in the directory and in its
/// scenario copies' folder.
fn clear_temporaries(dir: &Path) -> anyhow::Result<()> {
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

/// The lock file a run holds in its directory.
pub const LOCK_FILE: &str = ".lock";

/// Exclusive use of a results directory by one live run: a lock file holding the run's process
/// id, created atomically, removed when the run ends. A lock left by a process that no longer
/// runs (killed, crashed) is taken over with a warning.
struct DirLock {
    path: PathBuf,
}

impl DirLock {
    fn acquire(dir: &Path) -> anyhow::Result<Self> {
        let path = dir.join(LOCK_FILE);
        for _ in 0..2 {
            match OpenOptions::new().write(true).create_new(true).open(&path) {
                Ok(mut file) => {
                    write!(file, "{}", std::process::id())?;
                    return Ok(Self { path });
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    let holder = fs::read_to_string(&path)
                        .ok()
                        .and_then(|t| t.trim().parse::<u32>().ok());
                    match holder {
                        Some(pid) if process_is_harness(pid) => bail!(
                            "{} is in use by another harness run (process {pid}); wait for it, or \
                                choose another --out",
                            dir.display()
                        ),
                        _ => {
                            eprintln!(
                                "warning: {} was locked by a run that is no longer running ({}); \
                                    taking it over",
                                dir.display(),
                                holder.map_or("unreadable lock".to_string(), |p| format!(
                                    "process {p}"
                                ))
                            );
                            remove_if_present(&path)?;
                        }
                    }
                }
                Err(e) => {
                    return Err(e).with_context(|| format!("cannot create {}", path.display()));
                }
            }
        }
        bail!(
            "{} keeps being locked; is another run starting there?",
            dir.display()
        )
    }
}

impl Drop for DirLock {
    fn drop(&mut self) {
        let _ = fs::remove_file(&self.path);
    }
}

/// Whether process `pid` is alive and is a harness (so a reused pid is not mistaken for one).
/// Where `/proc` is missing, any lock is taken as live.
fn process_is_harness(pid: u32) -> bool {
    if !Path::new("/proc/self").exists() {
        return true;
    }
    fs::read(format!("/proc/{pid}/cmdline"))
        .is_ok_and(|cmd| String::from_utf8_lossy(&cmd).contains("harness"))
}

/// How a run starts, given what its directory holds.
#[derive(Debug, PartialEq, Eq)]
enum Start {
    /// From nothing (any earlier results of this run's files are gone).
    Fresh,
    /// From the journal of an interrupted run of the same experiment.
    Continue,
    /// Not at all: the same experiment is already complete and `--resume` asked only to finish.
    AlreadyComplete,
}

/// Decides, from what the directory holds and the flags, how the run starts.
fn prepare_directory(
    dir: &Path,
    identity: &Identity,
    options: &RunOptions,
) -> anyhow::Result<Start> {
    // With --force, a meta.json this version cannot read (another version's, a broken one) is
    // replaced like any other experiment's.
    let meta = match read_meta(dir) {
        Err(_) if options.force => {
            clear_results(dir)?;
            return Ok(Start::Fresh);
        }
        Err(e) => return Err(e.context("use --force to replace it, or choose another --out")),
        Ok(None) => return Ok(Start::Fresh),
        Ok(Some(meta)) => meta,
    };
    if meta.identity != *identity && !options.force {
        bail!(
            "{} holds the results of a different experiment ({:?}, seed {}, {} trials); \
             use --force to replace them, or choose another --out",
            dir.display(),
            meta.identity.name,
            meta.identity.seed,
            meta.identity.trials
        );
    }
    let interrupted = !meta.complete && dir.join(JOURNAL_FILE).exists();
    if options.force || meta.identity != *identity {
        clear_results(dir)?;
        return Ok(Start::Fresh);
    }
    match (meta.complete, interrupted, options.resume) {
        (true, _, true) => Ok(Start::AlreadyComplete),
        (false, true, true) => Ok(Start::Continue),
        (false, true, false) => bail!(
            "{} holds an interrupted run of this experiment; continue it with --resume, or start \
                over with --force",
            dir.display()
        ),
        _ => Ok(Start::Fresh),
    }
}

/// Runs the experiment into `options.out`.
pub fn run(experiment: &Experiment, options: &RunOptions) -> anyhow::Result<RunReport> {
    let dir = &options.out;
    fs::create_dir_all(dir)
        .with_context(|| format!("cannot create the results directory {}", dir.display()))?;
    let _lock = DirLock::acquire(dir)?;
    clear_temporaries(dir)?;
    let identity = Identity::of(experiment, options);
    let start = prepare_directory(dir, &identity, options)?;
    let threads = options
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let keys = trial_keys(experiment, options);
    let mut meta = Meta::unfinished(experiment, options, identity, threads, keys.len());
    if start == Start::AlreadyComplete {
        return Ok(RunReport {
            total: keys.len(),
            resumed: keys.len(),
            ran: 0,
            elapsed: Duration::ZERO,
        });
    }

    let journal_path = dir.join(JOURNAL_FILE);
    let mut finished = if start == Start::Continue {
        load_journal(&journal_path)?
    } else {
        remove_if_present(&journal_path)?;
        Vec::new()
    };
    write_meta(dir, &meta)?;
    copy_scenarios(dir, &experiment.scenarios)?;

    let done: HashSet<Key> = finished.iter().map(|(k, _)| *k).collect();
    let todo: Vec<Key> = keys.iter().copied().filter(|k| !done.contains(k)).collect();
    let resumed = keys.len() - todo.len();
    let planners = build_planners(experiment, dir)?;
    let bar = crate::progress::trials(keys.len() as u64, resumed as u64, options.quiet);
    let started = Instant::now();
    let work = Work {
        experiment,
        planners: &planners,
        keep_paths: options.paths,
        roadmaps: RoadmapCache::default(),
    };
    let fresh = run_parallel(&work, &todo, threads, &journal_path, &bar)?;
    let elapsed = started.elapsed();
    bar.finish_and_clear();
    let ran = fresh.len();
    finished.extend(fresh);
    finished.sort_by_key(|(k, _)| *k);
    anyhow::ensure!(
        finished.len() == keys.len(),
        "internal error: {} of {} trials finished",
        finished.len(),
        keys.len()
    );

    write_tables(dir, &finished, options.paths)?;
    write_figures(dir, &record_figures(&work, &finished, threads)?)?;
    meta.complete = true;
    meta.trials_seconds = elapsed.as_secs_f64();
    meta.peak_rss_kib = peak_rss_kib();
    write_meta(dir, &meta)?;
    remove_if_present(&journal_path)?;
    Ok(RunReport {
        total: keys.len(),
        resumed,
        ran,
        elapsed,
    })
}

/// Every trial of the experiment this run (or shard) holds, in the experiment's order.
fn trial_keys(experiment: &Experiment, options: &RunOptions) -> Vec<Key> {
    (0..experiment.scenarios.len())
        .flat_map(|scenario| {
            (0..experiment.planners.len()).flat_map(move |planner| {
                (0..experiment.trials).map(move |trial| Key {
                    scenario,
                    planner,
                    trial,
                })
            })
        })
        .filter(|k| {
            experiment.planners[k.planner].runs_on(&experiment.scenarios[k.scenario].scenario.name)
        })
        .filter(|k| options.shard.is_none_or(|s| s.holds(k.trial)))
        .collect()
}

/// The trials an interrupted run finished, from its journal (a trial journaled twice once).
fn load_journal(journal_path: &Path) -> anyhow::Result<Vec<(Key, TrialResult)>> {
    let mut finished = Vec::new();
    for line in read_journal(journal_path)? {
        let record: TrialRecord = parse_csv_lines(&line.row, &TRIAL_HEADER)
            .ok()
            .and_then(|mut rows| rows.pop())
            .with_context(|| {
                format!(
                    "{} has a malformed row; start over with --force",
                    journal_path.display()
                )
            })?;
        let path: Vec<PathRow> = parse_csv_lines(&line.path, &PATH_HEADER)
            .with_context(|| format!("{} has malformed path rows", journal_path.display()))?;
        let trace: Vec<TraceRow> =
            parse_csv_lines(&line.trace, &TRACE_HEADER).with_context(|| {
                format!("{} has malformed convergence rows", journal_path.display())
            })?;
        finished.push((
            line.key,
            TrialResult {
                record,
                path,
                trace,
            },
        ));
    }
    let mut seen = HashSet::new();
    finished.retain(|(k, _)| seen.insert(*k));
    Ok(finished)
}

/// Every planner of the experiment, built with its recorded parameters, an external planner's
/// stderr going to its log in `dir` ([`external_log`]).
fn build_planners(experiment: &Experiment, dir: &Path) -> anyhow::Result<Vec<registry::Built>> {
    experiment
        .planners
        .iter()
        .map(|p| {
            let spec =
                registry::find(&p.id).with_context(|| format!("unknown planner {:?}", p.id))?;
            let context = registry::BuildContext {
                log_file: Some(dir.join(external_log(&p.label))),
            };
            spec.build_in(&p.params, &context)
                .map_err(|e| anyhow::anyhow!("planner {:?}: {e}", p.label))
        })
        .collect()
}

/// The file an external planner's stderr is appended to: `external-<label>.log`, with every
/// character other than letters, digits, `.`, `-` and `_` written as `_`.
pub fn external_log(label: &str) -> String {
    let safe: String = label
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '.' | '-' | '_') {
                c
            } else {
                '_'
            }
        })
        .collect();
    format!("external-{safe}.log")
}

/// Writes `trials.csv`, `paths.csv` (or removes a stale one) and `convergence.csv` from the
/// finished trials in order, and removes the report's files of an earlier run.
fn write_tables(dir: &Path, finished: &[(Key, TrialResult)], paths: bool) -> anyhow::Result<()> {
    let records: Vec<TrialRecord> = finished.iter().map(|(_, r)| r.record.clone()).collect();
    write_atomically(dir, TRIALS_FILE, |out| {
        Ok(write_csv(&records, &TRIAL_HEADER, out)?)
    })?;
    if paths {
        let rows: Vec<PathRow> = finished
            .iter()
            .flat_map(|(_, r)| r.path.iter().cloned())
            .collect();
        write_atomically(dir, PATHS_FILE, |out| {
            Ok(write_csv(&rows, &PATH_HEADER, out)?)
        })?;
    } else {
        remove_if_present(&dir.join(PATHS_FILE))?;
    }
    let traces: Vec<TraceRow> = finished
        .iter()
        .flat_map(|(_, r)| r.trace.iter().cloned())
        .collect();
    write_traces(dir, &traces)?;
    for name in DERIVED_FILES {
        remove_if_present(&dir.join(name))?;
    }
    Ok(())
}

/// What every trial of a run shares: the experiment, its built planners, whether paths are kept.
struct Work<'a> {
    experiment: &'a Experiment,
    planners: &'a [registry::Built],
    keep_paths: bool,
    /// Obstacle graphs for the scenarios' optima, shared by scenarios of one map.
    roadmaps: RoadmapCache,
}

impl Work<'_> {
    /// The input of the trial `key`.
    fn input(&self, key: Key) -> TrialInput<'_> {
        let scenario = &self.experiment.scenarios[key.scenario];
        let built = &self.planners[key.planner];
        TrialInput {
            scenario: &scenario.scenario.name,
            spec: &scenario.scenario.problem,
            problem: &scenario.problem,
            planner_label: &self.experiment.planners[key.planner].label,
            planner: built.planner.as_ref(),
            simplify_attempts: built.simplify_attempts,
            trial: key.trial,
            seed: trial_seed(self.experiment.seed, key.trial),
            beta: self.experiment.beta,
            time_limit: self.experiment.time_limit_ms.map(Duration::from_millis),
            keep_path: self.keep_paths,
            optimal_length: scenario.optimal_length(&self.roadmaps),
        }
    }
}

/// Trial 0 of every pair among `finished` whose scenario the report draws
/// ([`crate::sweep::in_full`]), and its solved trials below [`DRAWN_TRIALS`], replayed for the
/// report's figures on `threads` threads (replaying costs what the trials did).
fn record_figures(
    work: &Work<'_>,
    finished: &[(Key, TrialResult)],
    threads: usize,
) -> anyhow::Result<Figures> {
    let names: Vec<String> = work
        .experiment
        .scenarios
        .iter()
        .map(|s| s.scenario.name.clone())
        .collect();
    let drawn = crate::sweep::in_full(&names);
    let chosen = |later: bool| -> Vec<Key> {
        finished
            .iter()
            .filter(|(k, r)| {
                drawn[k.scenario]
                    && if later {
                        k.trial > 0
                            && k.trial < DRAWN_TRIALS
                            && r.record.status == TrialStatus::Solved
                    } else {
                        k.trial == 0
                    }
            })
            .map(|(k, _)| *k)
            .collect()
    };
    let (firsts, laters) = (chosen(false), chosen(true));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .context("cannot start the figure threads")?;
    Ok(pool.install(|| Figures {
        first_trials: firsts
            .par_iter()
            .filter_map(|&key| first_trial(&work.input(key)))
            .collect(),
        later_trials: laters
            .par_iter()
            .filter_map(|&key| later_trial(&work.input(key)))
            .collect(),
    }))
}

/// Runs `todo` on a pool of `threads`, journaling each batch of results as it arrives.
fn run_parallel(
    work: &Work<'_>,
    todo: &[Key],
    threads: usize,
    journal_path: &Path,
    bar: &ProgressBar,
) -> anyhow::Result<Vec<(Key, TrialResult)>> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .context("cannot start the worker threads")?;
    let journal_file = OpenOptions::new()
        .create(true)
        .append(true)
        .open(journal_path)
        .with_context(|| format!("cannot open {}", journal_path.display()))?;
    let mut journal = BufWriter::with_capacity(1 << 16, journal_file);
    let cancel = AtomicBool::new(false);
    // Workers encode their own journal lines, so the writing thread only copies bytes and the
    // run scales with the worker count.
    let (sender, receiver) = mpsc::sync_channel::<Vec<(Key, TrialResult, String)>>(256);

    std::thread::scope(|scope| {
        let cancel = &cancel;
        scope.spawn(move || {
            pool.install(|| {
                // Trials travel in small batches, so the channel and the writer wake up once per
                // batch rather than once per trial; batches stay small enough to keep both cores
                // busy on short experiments.
                let batch = (todo.len() / (threads * 64)).clamp(1, 64);
                todo.par_chunks(batch)
                    .for_each_with(sender, |sender, keys| {
                        if cancel.load(Ordering::Relaxed) {
                            return;
                        }
                        let done: Vec<(Key, TrialResult, String)> = keys
                            .iter()
                            .map(|&key| {
                                let result = run_trial(&work.input(key));
                                let line = serde_json::to_string(&JournalLine {
                                    key,
                                    row: csv_lines(std::slice::from_ref(&result.record)),
                                    path: csv_lines(&result.path),
                                    trace: csv_lines(&result.trace),
                                })
                                .expect("journal lines serialize");
                                (key, result, line)
                            })
                            .collect();
                        if sender.send(done).is_err() {
                            cancel.store(true, Ordering::Relaxed);
                        }
                    });
            });
        });

        let mut results = Vec::with_capacity(todo.len());
        let mut last_flush = Instant::now();
        let outcome = (|| -> anyhow::Result<()> {
            for (key, result, line) in receiver.iter().flatten() {
                journal.write_all(line.as_bytes())?;
                journal.write_all(b"\n")?;
                if last_flush.elapsed() > Duration::from_millis(50) {
                    journal.flush()?;
                    last_flush = Instant::now();
                }
                bar.inc(1);
                results.push((key, result));
            }
            journal.flush()?;
            Ok(())
        })();
        if outcome.is_err() {
            cancel.store(true, Ordering::Relaxed);
        }
        outcome
            .with_context(|| format!("writing {}", journal_path.display()))
            .map(|()| results)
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

/// Loads the rows of a complete results directory.
pub fn load_results(dir: &Path) -> anyhow::Result<Results> {
    let meta = load_meta(dir)?;
    if !meta.complete {
        bail!(
            "{} holds an unfinished run; finish it with `harness run ... --resume`",
            dir.display()
        );
    }
    let records = read_csv(&dir.join(TRIALS_FILE))?;
    let paths = if meta.identity.paths {
        Some(read_csv(&dir.join(PATHS_FILE))?)
    } else {
        None
    };
    let traces_file = dir.join(CONVERGENCE_FILE);
    let traces = if traces_file.is_file() {
        read_csv(&traces_file)?
    } else {
        Vec::new()
    };
    Ok(Results {
        meta,
        records,
        paths,
        traces,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_parse_and_partition() {
        let s: Shard = "2/3".parse().unwrap();
        assert_eq!(s, Shard { index: 2, count: 3 });
        assert!(s.holds(1) && s.holds(4) && !s.holds(0) && !s.holds(2));
        for bad in ["0/3", "4/3", "3", "a/b", "1/0"] {
            assert!(bad.parse::<Shard>().is_err(), "{bad}");
        }
    }

    #[test]
    fn torn_journal_lines_are_dropped_and_truncated() {
        let dir = std::env::temp_dir().join(format!("journal-test-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let path = dir.join(JOURNAL_FILE);
        let good = serde_json::to_string(&JournalLine {
            key: Key {
                scenario: 0,
                planner: 1,
                trial: 2,
            },
            row: "a,b\n".into(),
            path: String::new(),
            trace: String::new(),
        })
        .unwrap();
        fs::write(&path, format!("{good}\n{}", &good[..good.len() / 2])).unwrap();
        let lines = read_journal(&path).unwrap();
        assert_eq!(lines.len(), 1);
        assert_eq!(fs::read_to_string(&path).unwrap(), format!("{good}\n"));
        fs::remove_dir_all(dir).unwrap();
    }
}
