//! `harness run`: every (scenario, planner, trial) of an experiment, in parallel, into a results
//! directory that survives interruption. The directory itself (file names, identity and
//! `meta.json`, atomic writes, reading it back) is [`directory`]'s; its lock [`lock`]'s; the
//! tables of an unfinished run [`tables`]'s.
//!
//! Design choices:
//! - The tables stream: worker threads take chunks of trials in the experiment's order
//!   (scenario, planner, trial) and encode their rows; this thread puts finished chunks back in
//!   that order and appends them to `trials.csv.partial` (and `paths.csv.partial` with
//!   `--paths`, `convergence.csv.partial` for anytime planners' best costs). Memory holds only
//!   the chunks finished ahead of the next one due ([`crate::ordered`]), whatever the number of
//!   trials, and the files do not depend on the thread count or the schedule.
//! - Every 50 ms the tables are flushed and a checkpoint (trials written, each table's length)
//!   is appended to `journal.jsonl`, which is compacted to its last line now and then, so it
//!   stays small. `--resume` cuts the tables back to the last checkpoint and runs on from there.
//! - The partial tables are renamed into place when every trial is written, and every other
//!   file is written to a temporary name and renamed: a crash never leaves a truncated
//!   `trials.csv`.
//! - `meta.json` carries the experiment's identity (names, seed, trials, β, time limit, paths flag,
//!   shard, scenario digests, every planner parameter), which decides whether a directory may be
//!   resumed, must be replaced (`--force`), or is refused.

use std::fs::{self};
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use anyhow::{Context, bail};
use indicatif::ProgressBar;
use planner_core::seed::trial_seed;
use rayon::prelude::*;

use crate::experiment::Experiment;
use crate::figures::{copy_scenarios, first_trial, later_trial, map_facts};
use crate::ordered::{Journal, OrderedChunks, PartialTables, Reorder};
use crate::registry;
use crate::trial::{TrialInput, run_trial};
use reference::visibility::RoadmapCache;
use results::directory::{
    CONVERGENCE_FILE, DERIVED_FILES, Identity, JOURNAL_FILE, META_FILE, Meta, PATHS_FILE,
    ScenarioIdentity, Shard, TRIALS_FILE, clear_temporaries, git_commit, read_meta,
    remove_if_present, write_meta,
};
use results::figures::{FIGURES_FILE, Figures, write_figures};
use results::record::{TRACE_HEADER, TrialStatus, csv_lines};
use results::scenarios::SCENARIOS_DIR;

mod order;
mod tables;

pub(crate) use order::TrialOrder;
use order::{Chosen, FigureChoice, Key};

use tables::{
    CHECKPOINT_EVERY, header_line, move_tables_into_place, partial_names, reopen_tables,
    start_tables,
};

use results::lock::DirLock;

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
    /// Write the step-through pages of trial 0 of the pairs the report draws (`views/`).
    pub views: bool,
    /// No progress bar.
    pub quiet: bool,
    /// The command line, for `meta.json`.
    pub command: Vec<String>,
}

/// The description of a run of `experiment` that has not finished its `trials` yet.
fn unfinished_meta(
    experiment: &Experiment,
    options: &RunOptions,
    identity: Identity,
    threads: usize,
    trials: u64,
) -> Meta {
    Meta {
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
        trials_total: trials,
        complete: false,
        trials_seconds: 0.0,
        peak_rss_kib: None,
        started: Some(now_utc()),
        machine: Some(crate::machine::this_machine()),
        warnings: Vec::new(),
        unmapped: Vec::new(),
        imported: Vec::new(),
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

/// This moment, UTC, to the second, in RFC 3339 (`2026-12-23T19:03:13Z`).
pub fn now_utc() -> String {
    humantime::format_rfc3339_seconds(std::time::SystemTime::now()).to_string()
}

/// The identity of `experiment` run with `options`.
pub fn identity_of(experiment: &Experiment, options: &RunOptions) -> Identity {
    Identity {
        name: experiment.name.clone(),
        seed: experiment.seed,
        trials: experiment.trials,
        beta: experiment.beta,
        time_limit_ms: experiment.time_limit_ms,
        budget: experiment.budget,
        optimum_time_limit_ms: experiment.optimum_time_limit_ms,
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
                optimum: s.optimum_wanted,
            })
            .collect(),
        planners: experiment.planners.clone(),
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
    for partial in partial_names(dir) {
        remove_if_present(&partial)?;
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
    let identity = identity_of(experiment, options);
    let start = prepare_directory(dir, &identity, options)?;
    let threads = options
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let order = TrialOrder::of(&identity);
    let total = order.len();
    let mut meta = unfinished_meta(experiment, options, identity, threads, total);
    if start == Start::Continue {
        // A resumed run began when its first invocation did.
        meta.started = read_meta(dir)?.and_then(|m| m.started).or(meta.started);
    }
    if start == Start::AlreadyComplete {
        return Ok(RunReport {
            total: total as usize,
            resumed: total as usize,
            ran: 0,
            elapsed: Duration::ZERO,
        });
    }

    let choice = FigureChoice::of(experiment);
    let mut chosen = Chosen::default();
    let journal_path = dir.join(JOURNAL_FILE);
    let resumable = match start {
        Start::Continue => reopen_tables(dir, &order, &choice, &mut chosen)?,
        _ => None,
    };
    let (mut tables, resumed) = match resumable {
        Some(resumed) => resumed,
        None => {
            remove_if_present(&journal_path)?;
            (start_tables(dir, options.paths)?, 0)
        }
    };
    // A fresh start's first checkpoint, so the run is resumable at once (a resume repeats its
    // last one); the tables are flushed before the journal exists.
    let first = tables.checkpoint(resumed)?;
    let mut journal = Journal::open(&journal_path)?;
    journal.record(&first)?;
    let roadmaps = RoadmapCache::shared();
    meta.warnings = compute_optima(experiment, &roadmaps, options.quiet);
    write_meta(dir, &meta)?;
    copy_scenarios(dir, &experiment.scenarios)?;

    let planners = build_planners(experiment, dir)?;
    let bar = report::progress::trials(total, resumed, options.quiet);
    let started = Instant::now();
    let work = Work {
        experiment,
        planners: &planners,
        keep_paths: options.paths,
        roadmaps,
    };
    let stream = Stream {
        work: &work,
        order: &order,
        choice: &choice,
        threads,
    };
    let written = stream.run(resumed, &mut tables, &mut journal, &bar, &mut chosen)?;
    let elapsed = started.elapsed();
    bar.finish_and_clear();
    anyhow::ensure!(
        written == total,
        "internal error: {written} of {total} trials written"
    );

    let keep = [
        true,
        options.paths,
        tables.has_rows(2, &header_line(&TRACE_HEADER)),
    ];
    let end = tables.checkpoint(total)?;
    tables.finish()?;
    journal.record(&end)?;
    let figures = record_figures(&work, &chosen, threads, (dir, options.views))?;
    write_figures(dir, &figures)?;
    move_tables_into_place(dir, keep)?;
    meta.complete = true;
    meta.trials_seconds = elapsed.as_secs_f64();
    meta.peak_rss_kib = peak_rss_kib();
    write_meta(dir, &meta)?;
    remove_if_present(&journal_path)?;
    Ok(RunReport {
        total: total as usize,
        resumed: resumed as usize,
        ran: (total - resumed) as usize,
        elapsed,
    })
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

/// Every scenario's optimum, before the first trial, each within the experiment's
/// `optimum_time_limit_ms`, with a progress bar: the warnings, one per map whose optimum took
/// longer (its `optimal_length` is then empty), also printed on stderr.
fn compute_optima(experiment: &Experiment, roadmaps: &RoadmapCache, quiet: bool) -> Vec<String> {
    let limit = Duration::from_millis(experiment.optimum_time_limit_ms);
    let bar = report::progress::optima(experiment.scenarios.len() as u64, quiet);
    let mut warnings = Vec::new();
    for scenario in &experiment.scenarios {
        bar.set_message(scenario.scenario.name.clone());
        if let Some(warning) = scenario.compute_optimum(roadmaps, limit) {
            bar.suspend(|| eprintln!("warning: {warning}"));
            warnings.push(warning);
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    warnings
}

/// The file an external planner's stderr is appended to: `external-<label>.log`, with every
/// character other than letters, digits, `.`, `-` and `_` written as `_`.
pub fn external_log(label: &str) -> String {
    format!("external-{}.log", results::views::file_safe(label))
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
            limits: self.experiment.budget,
            keep_path: self.keep_paths,
            optimal_length: scenario.optimal_length(&self.roadmaps),
            roadmaps: Some(&self.roadmaps),
        }
    }
}

/// The chosen trials replayed for the report's figures on `threads` threads (replaying costs
/// what the trials did), with the step-through pages of the first ones written into `dir`'s
/// `views/` when `views` says so (the folder is emptied either way).
fn record_figures(
    work: &Work<'_>,
    chosen: &Chosen,
    threads: usize,
    (dir, views): (&Path, bool),
) -> anyhow::Result<Figures> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .context("cannot start the figure threads")?;
    results::views::clear(dir)?;
    let inputs = |keys: &[Key]| keys.iter().map(|&key| work.input(key)).collect::<Vec<_>>();
    let (firsts, laters) = (inputs(&chosen.firsts), inputs(&chosen.laters));
    let views = match views {
        false => Vec::new(),
        true => {
            let names =
                results::views::file_names(firsts.iter().map(|i| (i.scenario, i.planner_label)));
            pool.install(|| {
                firsts
                    .par_iter()
                    .zip(&names)
                    .map(|(input, name)| crate::replay_view::write_view(dir, name, input))
                    .collect::<anyhow::Result<Vec<_>>>()
            })?
        }
    };
    Ok(pool.install(|| Figures {
        first_trials: firsts.par_iter().filter_map(first_trial).collect(),
        later_trials: laters.par_iter().filter_map(later_trial).collect(),
        views,
        maps: map_facts(&work.experiment.scenarios),
    }))
}

/// The trials of one chunk, encoded as the tables' CSV text.
struct ChunkRows {
    chunk: usize,
    trials: u64,
    texts: [String; 3],
    drawn: Vec<(Key, bool)>,
}

/// A run's trials on worker threads, written in order as they finish.
struct Stream<'a> {
    work: &'a Work<'a>,
    order: &'a TrialOrder,
    choice: &'a FigureChoice,
    threads: usize,
}

impl Stream<'_> {
    /// Runs the trials from position `first` on, appending them to `tables` in order with a
    /// checkpoint every [`CHECKPOINT_EVERY`]; returns the trials the tables then hold.
    fn run(
        &self,
        first: u64,
        tables: &mut PartialTables,
        journal: &mut Journal,
        bar: &ProgressBar,
        chosen: &mut Chosen,
    ) -> anyhow::Result<u64> {
        let remaining = self.order.len() - first;
        // Chunks small enough to keep every worker busy on short runs, large enough that the
        // channel and the writer wake once per chunk rather than once per trial.
        let size = (remaining / (self.threads as u64 * 64)).clamp(1, 64);
        let chunks = OrderedChunks::new(remaining.div_ceil(size) as usize, self.threads * 32);
        let (sender, receiver) = mpsc::channel::<ChunkRows>();
        std::thread::scope(|scope| {
            for _ in 0..self.threads {
                let (sender, chunks) = (sender.clone(), &chunks);
                scope.spawn(move || {
                    let _stop_all_if_this_panics = CancelOnPanic(chunks);
                    while let Some(chunk) = chunks.take() {
                        let from = first + chunk as u64 * size;
                        let to = (from + size).min(self.order.len());
                        if sender.send(self.run_chunk(chunk, from..to)).is_err() {
                            chunks.cancel();
                        }
                    }
                });
            }
            drop(sender);
            let written = Writer {
                tables,
                journal,
                bar,
                chosen,
                chunks: &chunks,
            }
            .write(receiver, first);
            if written.is_err() {
                chunks.cancel();
            }
            written
        })
    }

    fn run_chunk(&self, chunk: usize, positions: std::ops::Range<u64>) -> ChunkRows {
        let (mut records, mut path, mut trace) = (Vec::new(), Vec::new(), Vec::new());
        let mut drawn = Vec::new();
        for index in positions.clone() {
            let key = self.order.key(index);
            let result = run_trial(&self.work.input(key));
            if self.choice.draws(key) {
                drawn.push((key, result.record.status == TrialStatus::Solved));
            }
            records.push(result.record);
            path.extend(result.path);
            trace.extend(result.trace);
        }
        ChunkRows {
            chunk,
            trials: positions.end - positions.start,
            texts: [csv_lines(&records), csv_lines(&path), csv_lines(&trace)],
            drawn,
        }
    }
}

/// Cancels the run's chunks when the worker holding it panics, so the other workers stop
/// instead of waiting for its chunk forever (the panic then ends the run).
struct CancelOnPanic<'a>(&'a OrderedChunks);

impl Drop for CancelOnPanic<'_> {
    fn drop(&mut self) {
        if std::thread::panicking() {
            self.0.cancel();
        }
    }
}

/// The thread that puts finished chunks in order and appends them to the tables.
struct Writer<'a> {
    tables: &'a mut PartialTables,
    journal: &'a mut Journal,
    bar: &'a ProgressBar,
    chosen: &'a mut Chosen,
    chunks: &'a OrderedChunks,
}

impl Writer<'_> {
    /// Writes every chunk `receiver` brings, returning the trials written (from `written`).
    fn write(self, receiver: mpsc::Receiver<ChunkRows>, mut written: u64) -> anyhow::Result<u64> {
        let mut reorder = Reorder::new(0);
        let mut last_checkpoint = Instant::now();
        for rows in receiver {
            for due in reorder.push(rows.chunk, rows) {
                self.tables
                    .append(due.texts.each_ref().map(String::as_str))?;
                written += due.trials;
                self.bar.inc(due.trials);
                for (key, solved) in due.drawn {
                    self.chosen.note(key, solved);
                }
            }
            self.chunks.set_written(reorder.next());
            if last_checkpoint.elapsed() >= CHECKPOINT_EVERY {
                let checkpoint = self.tables.checkpoint(written)?;
                self.journal.record(&checkpoint)?;
                last_checkpoint = Instant::now();
            }
        }
        Ok(written)
    }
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
}
