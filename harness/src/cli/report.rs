//! `harness report DIR`: statistics, charts and a Markdown report from a results directory
//! (the `report` crate does the work, reading DIR alone).
//!
//! Design choice: what could not be drawn is a warning on stderr, never a failure: the tables
//! and the text are written whatever the figures hold.

use std::path::PathBuf;
use std::process::ExitCode;

/// The directory `harness report` reads.
#[derive(clap::Args)]
pub(super) struct ReportArgs {
    /// Results directory.
    dir: PathBuf,
}

/// Writes DIR's report and says where.
pub(super) fn report(args: &ReportArgs) -> anyhow::Result<ExitCode> {
    let output = ::report::report(&args.dir)?;
    for warning in &output.warnings {
        eprintln!("warning: {warning}");
    }
    eprintln!(
        "report: {} files -> {}",
        output.files.len(),
        args.dir.join("README.md").display()
    );
    Ok(ExitCode::SUCCESS)
}
