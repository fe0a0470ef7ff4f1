//! The `harness` command-line tool: validate inputs, list planners and their parameters
//! (running trials, reports, replays and merges arrive with the harness issue).

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "harness",
    version,
    about = "Seeded, reproducible benchmarks of curvature-constrained path planners"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Check scenario and experiment files; exit 1 if any has a problem.
    Validate {
        /// Scenario or experiment files (TOML).
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
    /// List the planner ids this harness can run, with every parameter's default.
    Planners,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(code) => code,
        // A closed pipe (`harness planners | head`) is the reader's choice, not an error.
        Err(e)
            if e.downcast_ref::<std::io::Error>()
                .is_some_and(|e| e.kind() == std::io::ErrorKind::BrokenPipe) =>
        {
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> anyhow::Result<ExitCode> {
    let mut out = std::io::stdout().lock();
    match cli.command {
        Command::Validate { files } => {
            let valid = harness::validate::run(&files, &mut out, &mut std::io::stderr())?;
            Ok(if valid {
                ExitCode::SUCCESS
            } else {
                ExitCode::FAILURE
            })
        }
        Command::Planners => {
            for p in harness::registry::PLANNERS {
                writeln!(out, "{}\n    {}", p.id, p.summary)?;
                for (name, default) in p.defaults() {
                    writeln!(out, "    {name} = {default}")?;
                }
                writeln!(out)?;
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}
