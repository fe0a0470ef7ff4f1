//! The `harness` command line, one module per command: `run`, `replay`, `report`, `merge`,
//! `validate`, `planners`, `export`, `import`, `gen` (in `generate`), `dubins`. The command
//! line is a contract (`docs/cli.md`, held to `--help` by `harness/tests/cli_doc.rs`): keep it
//! stable.
//!
//! Design choice: the whole command line lives in the library, so a program that registers its
//! own planners ([`crate::registry::register`]) and calls [`main`] is the `harness` tool with
//! those planners in it (`examples/own-planner`); the `harness` binary is that program with none.
//! Each command module owns its arguments and its work; this one only parses and dispatches.

use std::process::ExitCode;

use clap::{CommandFactory, Parser, Subcommand, error::ErrorKind};

mod budget;
mod dubins;
mod export;
mod generate;
mod import;
mod merge;
mod planners;
mod replay;
mod report;
mod run;
mod validate;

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
    /// Run an experiment (from a file, or from --scenario/--planner/--trials/--seed) into DIR.
    Run(run::RunArgs),
    /// Rerun one trial from its scenario, planner and seed; print its row and its path.
    Replay(replay::ReplayArgs),
    /// Statistics, charts and a Markdown report from DIR/trials.csv.
    Report(report::ReportArgs),
    /// Merge shard directories into one result, as if the experiment had run whole.
    Merge(merge::MergeArgs),
    /// Check scenario and experiment files; exit 1 if any has a problem.
    Validate(validate::ValidateArgs),
    /// List the planner ids this harness can run, with every parameter's default.
    Planners,
    /// Write DIR's results in another tool's format: `harness export ompl DIR --out FILE.log`
    /// writes OMPL benchmark logs, one per scenario (FILE itself for one scenario, else
    /// FILE's stem followed by `-<scenario>.log`), for `ompl_benchmark_statistics.py`.
    Export(export::ExportArgs),
    /// Read another tool's results as a results directory: `harness import ompl FILE.log...
    /// --scenario FILE... --out DIR` reads OMPL benchmark logs, each experiment the scenario
    /// of that name among the --scenario files, planners labelled `ompl:<name>`.
    Import(import::ImportArgs),
    /// Write one map of a family (forest, passage, bugtrap, maze, rooms; moving: crossing,
    /// traffic) as a scenario file:
    /// `harness gen FAMILY [--OPTION VALUE]... --seed S [--out FILE] [--svg FILE]`;
    /// `harness gen --help` lists every family's options.
    #[command(disable_help_flag = true)]
    Gen {
        /// The family, its options, --seed, --out, --name and --svg.
        #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
        args: Vec<String>,
    },
    /// The shortest Dubins path from pose (X0, Y0, TH0) to (X1, Y1, TH1), headings in radians:
    /// its word and length, and each piece's length in world units.
    Dubins(dubins::DubinsArgs),
}

/// Parses the process's arguments and runs the command, with every built-in planner and every
/// one registered before the call; the exit code is 0 on success, 1 on an error (printed), 2 on
/// a usage error.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    match dispatch(cli) {
        Ok(code) => code,
        Err(e) if e.downcast_ref::<run::UsageError>().is_some() => Cli::command()
            .error(ErrorKind::MissingRequiredArgument, e)
            .exit(),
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

fn dispatch(cli: Cli) -> anyhow::Result<ExitCode> {
    let mut out = std::io::stdout().lock();
    match cli.command {
        Command::Run(args) => run::run(args),
        Command::Replay(args) => replay::replay(&args, &mut out),
        Command::Report(args) => report::report(&args),
        Command::Merge(args) => merge::merge(&args),
        Command::Validate(args) => validate::validate(&args, &mut out),
        Command::Planners => planners::list_planners(&mut out),
        Command::Export(args) => export::export(&args, &mut out),
        Command::Import(args) => import::import(&args, &mut out),
        Command::Gen { args } => generate::generate(&args, &mut out),
        Command::Dubins(args) => dubins::dubins(&args, &mut out),
    }
}
