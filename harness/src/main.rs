//! The `harness` command-line tool: validate inputs, list planners (running trials, reports,
//! replays and merges arrive with the harness issue).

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
    /// List the planner ids this harness can run.
    Planners,
}

fn main() -> anyhow::Result<ExitCode> {
    let cli = Cli::parse();
    match cli.command {
        Command::Validate { files } => {
            let valid = harness::validate::run(&files, &mut std::io::stdout(), &mut std::io::stderr())?;
            Ok(if valid {
                ExitCode::SUCCESS
            } else {
                ExitCode::FAILURE
            })
        }
        Command::Planners => {
            if harness::registry::PLANNERS.is_empty() {
                println!("No planners are registered yet.");
            }
            for p in harness::registry::PLANNERS {
                println!("{:<16} {}", p.id, p.summary);
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}
