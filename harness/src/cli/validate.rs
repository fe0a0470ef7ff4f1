//! `harness validate FILE...`: checks scenario and experiment files and reports every problem.
//!
//! A file with a top-level `planners`, `scenarios` or `trials` key is read as an experiment, any
//! other as a scenario.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use scenario::{LoadError, Scenario, SourceFile};

use crate::experiment::{Experiment, is_experiment};

/// What one file turned out to be.
#[derive(Debug)]
pub enum Checked {
    /// A valid scenario.
    Scenario(Box<Scenario>),
    /// A valid experiment.
    Experiment(Box<Experiment>),
}

/// Loads one file as whichever kind it is.
pub fn check_file(path: &Path) -> Result<Checked, Vec<LoadError>> {
    let source = SourceFile::read(path).map_err(|e| vec![e])?;
    if is_experiment(source.text()) {
        Experiment::load(path).map(|e| Checked::Experiment(Box::new(e)))
    } else {
        Scenario::from_source(&source)
            .map(|s| Checked::Scenario(Box::new(s)))
            .map_err(|e| vec![e])
    }
}

/// What is allowed but likely a mistake in a problem: a moving obstacle that covers the goal
/// later (the goal must be free at t = 0, so a path can still arrive before).
pub fn goal_warnings(problem: &scenario::Problem) -> Vec<String> {
    judge::goal_covered(problem)
        .into_iter()
        .map(|(i, t)| {
            format!("obstacles[{i}] moves over the goal at t = {t:.4}; a path must arrive before")
        })
        .collect()
}

/// Checks every file, writing one line per valid file to `out` and one per problem to `err`.
/// Returns whether all were valid.
pub fn run(paths: &[PathBuf], out: &mut impl Write, err: &mut impl Write) -> std::io::Result<bool> {
    let mut all_valid = true;
    for path in paths {
        match check_file(path) {
            Ok(Checked::Scenario(s)) => {
                writeln!(
                    out,
                    "ok  {}: scenario {:?}, {} obstacles",
                    path.display(),
                    s.name,
                    s.problem.obstacles.len()
                )?;
                for warning in goal_warnings(&s.problem) {
                    writeln!(err, "warning: {}: {warning}", path.display())?;
                }
            }
            Ok(Checked::Experiment(e)) => {
                let restricted = if e.pairs() < e.scenarios.len() * e.planners.len() {
                    format!(" ({} pairs)", e.pairs())
                } else {
                    String::new()
                };
                writeln!(
                    out,
                    "ok  {}: experiment {:?}, {} scenarios x {} planners{restricted} x {} trials",
                    path.display(),
                    e.name,
                    e.scenarios.len(),
                    e.planners.len(),
                    e.trials
                )?
            }
            Err(errors) => {
                all_valid = false;
                for e in errors {
                    writeln!(err, "{e}")?;
                }
            }
        }
    }
    Ok(all_valid)
}

/// The files `harness validate` checks.
#[derive(clap::Args)]
pub(super) struct ValidateArgs {
    /// Scenario or experiment files (TOML).
    #[arg(required = true)]
    files: Vec<PathBuf>,
}

/// `harness validate`: exit code 0 when every file is valid, 1 otherwise.
pub(super) fn validate(args: &ValidateArgs, out: &mut impl Write) -> anyhow::Result<ExitCode> {
    let valid = run(&args.files, out, &mut std::io::stderr())?;
    Ok(if valid {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}
