//! `harness merge DIR... --out DIR`: shards into one result, as if run whole, or whole runs set
//! side by side (`crate::merge` does the work).
//!
//! Design choice: the command line that made the merge is recorded in the merged `meta.json`.

use std::path::PathBuf;
use std::process::ExitCode;

/// The directories `harness merge` reads and the one it writes.
#[derive(clap::Args)]
pub(super) struct MergeArgs {
    /// Shard directories.
    #[arg(required = true)]
    dirs: Vec<PathBuf>,
    /// Output directory.
    #[arg(long)]
    out: PathBuf,
}

/// Merges and says how many trials went where.
pub(super) fn merge(args: &MergeArgs) -> anyhow::Result<ExitCode> {
    let report = crate::merge::merge(&args.dirs, &args.out, std::env::args().collect())?;
    eprintln!(
        "merged {} {}, {} trials -> {}",
        report.shards,
        if report.combined { "runs" } else { "shards" },
        report.trials,
        args.out.join(results::directory::TRIALS_FILE).display()
    );
    Ok(ExitCode::SUCCESS)
}
