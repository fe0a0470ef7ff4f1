//! `harness run`: an experiment from a file or from flags, with the flags that override it,
//! into a results directory (`crate::run` does the work).
//!
//! Design choice: a flag that is wrong in itself (`--threads 0`) is a usage error, exit code 2,
//! reported through [`UsageError`]; a file that is wrong is reported with its line and field,
//! exit code 1.

use std::path::PathBuf;
use std::process::ExitCode;

use results::directory::Shard;

use crate::experiment::{Experiment, section_problem};
use crate::run::RunOptions;

/// A command line that asks for something impossible; the caller prints it as clap prints its
/// own usage errors and exits with code 2.
#[derive(Debug)]
pub(super) struct UsageError(pub(super) String);

impl std::fmt::Display for UsageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for UsageError {}

fn usage_error(message: &str) -> anyhow::Error {
    UsageError(message.to_string()).into()
}

#[derive(clap::Args)]
pub(super) struct RunArgs {
    /// Experiment file (--trials and --seed, if given, override its values).
    #[arg(long, conflicts_with_all = ["scenario", "planner"])]
    experiment: Option<PathBuf>,
    /// Scenario file (repeatable), when no experiment file is given.
    #[arg(long)]
    scenario: Vec<PathBuf>,
    /// Planner ids, comma-separated.
    #[arg(long, value_delimiter = ',')]
    planner: Vec<String>,
    /// Trials per (scenario, planner).
    #[arg(long)]
    trials: Option<u64>,
    /// Master seed.
    #[arg(long)]
    seed: Option<u64>,
    /// Results directory.
    #[arg(long)]
    out: PathBuf,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Also write paths.csv.
    #[arg(long)]
    paths: bool,
    /// Write no step-through pages (`views/`: trial 0 of every pair the report draws, replayed
    /// with its decisions traced).
    #[arg(long)]
    no_views: bool,
    /// Run only shard K of N: trials with i % N == K - 1.
    #[arg(long, value_name = "K/N")]
    shard: Option<Shard>,
    /// Continue an interrupted run in DIR.
    #[arg(long)]
    resume: bool,
    /// Replace another experiment's results in DIR.
    #[arg(long)]
    force: bool,
    /// Hide the progress bar.
    #[arg(long)]
    quiet: bool,
    /// Per-trial time limit in milliseconds (overrides the experiment file's).
    #[arg(long, value_name = "MS")]
    time_limit_ms: Option<u64>,
    #[command(flatten)]
    budget: super::budget::BudgetArgs,
    /// Compute no scenario's optimum: `optimal_length` and `length_ratio` stay empty.
    #[arg(long)]
    no_optimum: bool,
    /// The report's optional sections, comma-separated: paper, peers (overrides the file's).
    #[arg(long, value_delimiter = ',', value_name = "SECTIONS")]
    report: Option<Vec<String>>,
}

pub(super) fn run(args: RunArgs) -> anyhow::Result<ExitCode> {
    let mut experiment = match &args.experiment {
        Some(file) => match Experiment::load(file) {
            Ok(e) => e,
            Err(errors) => {
                for e in errors {
                    eprintln!("{e}");
                }
                return Ok(ExitCode::FAILURE);
            }
        },
        None => {
            let (Some(trials), Some(seed)) = (args.trials, args.seed) else {
                return Err(usage_error(
                    "without --experiment, give --scenario, --planner, --trials and --seed",
                ));
            };
            if args.scenario.is_empty() || args.planner.is_empty() {
                return Err(usage_error(
                    "without --experiment, give --scenario, --planner, --trials and --seed",
                ));
            }
            Experiment::from_flags(&args.scenario, &args.planner, trials, seed)?
        }
    };
    if args.time_limit_ms == Some(0) {
        return Err(usage_error("--time-limit-ms must be at least 1"));
    }
    if args.threads == Some(0) {
        return Err(usage_error("--threads must be at least 1"));
    }
    if args.time_limit_ms.is_some() {
        experiment.set_time_limit(args.time_limit_ms);
    }
    if args.budget.any() {
        let budget = args
            .budget
            .over(experiment.budget)
            .map_err(|e| usage_error(&e))?;
        experiment.set_budget(budget);
    }
    if args.no_optimum {
        experiment.without_optima();
    }
    if let Some(sections) = &args.report {
        for (i, name) in sections.iter().enumerate() {
            if let Some(problem) = section_problem(name, &sections[..i]) {
                return Err(usage_error(&format!("--report: {problem}")));
            }
        }
        experiment.report = sections.clone();
    }
    if args.experiment.is_some() {
        if args.trials == Some(0) {
            return Err(usage_error("--trials must be at least 1"));
        }
        experiment.trials = args.trials.unwrap_or(experiment.trials);
        experiment.seed = args.seed.unwrap_or(experiment.seed);
    }
    for entry in &experiment.scenarios {
        for warning in super::validate::goal_warnings(&entry.scenario.problem) {
            eprintln!("warning: {}: {warning}", entry.path.display());
        }
    }
    let options = RunOptions {
        out: args.out.clone(),
        threads: args.threads,
        paths: args.paths,
        shard: args.shard,
        resume: args.resume,
        force: args.force,
        views: !args.no_views,
        quiet: args.quiet,
        command: std::env::args().collect(),
    };
    let report = crate::run::run(&experiment, &options)?;
    let rate = report.ran as f64 / report.elapsed.as_secs_f64().max(1e-9);
    // The closing summary is printed with --quiet too: it hides the progress bar only.
    eprintln!(
        "{} trials ({} run now, {} resumed) in {:.2} s, {:.0} trials/s -> {}",
        report.total,
        report.ran,
        report.resumed,
        report.elapsed.as_secs_f64(),
        rate,
        args.out.join(results::directory::TRIALS_FILE).display()
    );
    Ok(ExitCode::SUCCESS)
}
