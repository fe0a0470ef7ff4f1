//! `harness import ompl FILE.log... --scenario FILE... --out DIR`: OMPL's benchmark logs as a
//! results directory (`crate::ompl_import` does the work).
//!
//! Design choice: each logged experiment is matched to the scenario file of its name, and a
//! log whose problem differs from that file's is refused unless `--force`.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

/// The logs, their scenarios and the directory written.
#[derive(clap::Args)]
pub(super) struct ImportArgs {
    /// The format (`ompl`).
    #[arg(value_parser = ["ompl"])]
    format: String,
    /// The logs.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// The scenario file of an experiment in the logs (repeatable): its `name` is the
    /// experiment's.
    #[arg(long, required = true)]
    scenario: Vec<PathBuf>,
    /// Output directory (empty, or not yet there).
    #[arg(long)]
    out: PathBuf,
    /// Import a log whose start, goal, bounds or goal threshold differ from its scenario
    /// file's, with a warning in meta.json and the report.
    #[arg(long)]
    force: bool,
}

/// Imports and says how much.
pub(super) fn import(args: &ImportArgs, out: &mut impl Write) -> anyhow::Result<ExitCode> {
    let command = std::env::args().collect();
    let options = crate::ompl_import::ImportOptions { force: args.force };
    let report =
        crate::ompl_import::import(&args.files, &args.scenario, &args.out, command, options)?;
    writeln!(
        out,
        "imported {} runs of {} planners on {} scenarios into {}",
        report.trials,
        report.planners,
        report.experiments,
        args.out.display()
    )?;
    Ok(ExitCode::SUCCESS)
}
