//! `harness export ompl DIR --out FILE.log`: a results directory as OMPL benchmark logs, one
//! per scenario (`results::ompl_export` writes the format).
//!
//! Design choice: the format is an argument, so another tool's format is one more value.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

/// The format, the directory read and the log written.
#[derive(clap::Args)]
pub(super) struct ExportArgs {
    /// The format (`ompl`).
    #[arg(value_parser = ["ompl"])]
    format: String,
    /// Results directory.
    dir: PathBuf,
    /// Output file.
    #[arg(long)]
    out: PathBuf,
}

/// Writes the logs and names each.
pub(super) fn export(args: &ExportArgs, out: &mut impl Write) -> anyhow::Result<ExitCode> {
    for written in results::ompl_export::export(&args.dir, &args.out)? {
        writeln!(out, "wrote {}", written.display())?;
    }
    Ok(ExitCode::SUCCESS)
}
