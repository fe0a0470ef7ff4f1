//! The `harness` command line: run experiments, replay one trial, merge shards, validate inputs
//! and list planners. The command line is a contract (`docs/cli.md`): keep it stable.
//!
//! Design choice: the whole command line lives in the library, so a program that registers its
//! own planners ([`crate::registry::register`]) and calls [`main`] is the `harness` tool with
//! those planners in it (`examples/own-planner`); the `harness` binary is that program with none.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use crate::experiment::{DEFAULT_BETA, Experiment, ScenarioEntry, section_problem};
use crate::registry;
use crate::run::RunOptions;
use crate::trial::{TrialInput, run_traced_trial, run_trial};
use anyhow::Context;
use clap::{CommandFactory, Parser, Subcommand, error::ErrorKind};
use reference::visibility::RoadmapCache;
use results::directory::Shard;
use results::record::{PATH_HEADER, TRIAL_HEADER, write_csv};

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
    Run(RunArgs),
    /// Rerun one trial from its scenario, planner and seed; print its row and its path.
    Replay(ReplayArgs),
    /// Statistics, charts and a Markdown report from DIR/trials.csv.
    Report {
        /// Results directory.
        dir: PathBuf,
    },
    /// Merge shard directories into one result, as if the experiment had run whole.
    Merge {
        /// Shard directories.
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Output directory.
        #[arg(long)]
        out: PathBuf,
    },
    /// Check scenario and experiment files; exit 1 if any has a problem.
    Validate {
        /// Scenario or experiment files (TOML).
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
    /// List the planner ids this harness can run, with every parameter's default.
    Planners,
    /// Write DIR's results in another tool's format: `harness export ompl DIR --out FILE.log`
    /// writes OMPL benchmark logs, one per scenario (FILE itself for one scenario, else
    /// FILE's stem followed by `-<scenario>.log`), for `ompl_benchmark_statistics.py`.
    Export {
        /// The format (`ompl`).
        #[arg(value_parser = ["ompl"])]
        format: String,
        /// Results directory.
        dir: PathBuf,
        /// Output file.
        #[arg(long)]
        out: PathBuf,
    },
    /// Read another tool's results as a results directory: `harness import ompl FILE.log...
    /// --scenario FILE... --out DIR` reads OMPL benchmark logs, each experiment the scenario
    /// of that name among the --scenario files, planners labelled `ompl:<name>`.
    Import {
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
    },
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
    Dubins {
        #[arg(allow_negative_numbers = true)]
        x0: f64,
        #[arg(allow_negative_numbers = true)]
        y0: f64,
        #[arg(allow_negative_numbers = true)]
        th0: f64,
        #[arg(allow_negative_numbers = true)]
        x1: f64,
        #[arg(allow_negative_numbers = true)]
        y1: f64,
        #[arg(allow_negative_numbers = true)]
        th1: f64,
        /// Minimum turning radius (positive).
        #[arg(long, allow_negative_numbers = true)]
        radius: f64,
        /// Print `word,length,seg1,seg2,seg3` (a header line, then the row).
        #[arg(long)]
        csv: bool,
    },
}

#[derive(clap::Args)]
struct ReplayArgs {
    /// Scenario file.
    #[arg(long)]
    scenario: PathBuf,
    /// Planner id.
    #[arg(long)]
    planner: String,
    /// The trial's seed (the `seed` column of trials.csv).
    #[arg(long)]
    seed: u64,
    /// The trial index to print in the row (the seed alone decides the result).
    #[arg(long, default_value_t = 0)]
    trial: u64,
    /// A planner parameter as NAME=VALUE (TOML value), repeatable.
    #[arg(long = "param", value_name = "NAME=VALUE")]
    params: Vec<String>,
    /// β of the objective J.
    #[arg(long, default_value_t = DEFAULT_BETA)]
    beta: f64,
    /// Also write a page that plays the trial back, decision by decision (open FILE#end for its
    /// last step).
    #[arg(long, value_name = "FILE")]
    html: Option<PathBuf>,
}

#[derive(clap::Args)]
struct RunArgs {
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
    /// Compute no scenario's optimum: `optimal_length` and `length_ratio` stay empty.
    #[arg(long)]
    no_optimum: bool,
    /// The report's optional sections, comma-separated: paper, peers (overrides the file's).
    #[arg(long, value_delimiter = ',', value_name = "SECTIONS")]
    report: Option<Vec<String>>,
}

/// Parses the process's arguments and runs the command, with every built-in planner and every
/// one registered before the call; the exit code is 0 on success, 1 on an error (printed), 2 on
/// a usage error.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    match dispatch(cli) {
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

fn usage_error(message: &str) -> ! {
    Cli::command()
        .error(ErrorKind::MissingRequiredArgument, message)
        .exit()
}

fn dispatch(cli: Cli) -> anyhow::Result<ExitCode> {
    let mut out = std::io::stdout().lock();
    match cli.command {
        Command::Run(args) => run(args),
        Command::Replay(args) => replay(&args, &mut out),
        Command::Dubins {
            x0,
            y0,
            th0,
            x1,
            y1,
            th1,
            radius,
            csv,
        } => {
            let curve = crate::dubins_cli::shortest([x0, y0, th0], [x1, y1, th1], radius)?;
            write!(out, "{}", crate::dubins_cli::render(&curve, csv))?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Report { dir } => {
            let output = report::report(&dir)?;
            for warning in &output.warnings {
                eprintln!("warning: {warning}");
            }
            eprintln!(
                "report: {} files -> {}",
                output.files.len(),
                dir.join("README.md").display()
            );
            Ok(ExitCode::SUCCESS)
        }
        Command::Merge { dirs, out: target } => {
            let report = crate::merge::merge(&dirs, &target, std::env::args().collect())?;
            eprintln!(
                "merged {} {}, {} trials -> {}",
                report.shards,
                if report.combined { "runs" } else { "shards" },
                report.trials,
                target.join(results::directory::TRIALS_FILE).display()
            );
            Ok(ExitCode::SUCCESS)
        }
        Command::Validate { files } => {
            let valid = crate::input_check::run(&files, &mut out, &mut std::io::stderr())?;
            Ok(if valid {
                ExitCode::SUCCESS
            } else {
                ExitCode::FAILURE
            })
        }
        Command::Planners => list_planners(&mut out),
        Command::Export { dir, out: file, .. } => {
            for written in results::ompl_export::export(&dir, &file)? {
                writeln!(out, "wrote {}", written.display())?;
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Import {
            files,
            scenario,
            out: dir,
            force,
            ..
        } => {
            let command = std::env::args().collect();
            let options = crate::ompl_import::ImportOptions { force };
            let report = crate::ompl_import::import(&files, &scenario, &dir, command, options)?;
            writeln!(
                out,
                "imported {} runs of {} planners on {} scenarios into {}",
                report.trials,
                report.planners,
                report.experiments,
                dir.display()
            )?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Gen { args } => generate(&args, &mut out),
    }
}

/// `harness gen`: a family's map to `--out` or stdout; `--help` anywhere prints the families.
fn generate(args: &[String], out: &mut impl Write) -> anyhow::Result<ExitCode> {
    if args.is_empty() || args.iter().any(|a| a == "--help" || a == "-h") {
        let help = match args.first().map(|f| families::find(f)) {
            Some(Ok(family)) => crate::gen_cli::family_help(family),
            _ => crate::gen_cli::help(),
        };
        write!(out, "{help}")?;
        return Ok(if args.is_empty() {
            ExitCode::FAILURE
        } else {
            ExitCode::SUCCESS
        });
    }
    let request = crate::gen_cli::parse(args)?;
    let map = crate::gen_cli::generate(&request)?;
    if let Some(svg) = &request.svg {
        report::charts::scenario_map(svg, &map.scenario.name, &map.scenario.problem)?;
    }
    let text = map.text;
    match &request.out {
        Some(path) => std::fs::write(path, &text)
            .with_context(|| format!("cannot write {}", path.display()))?,
        None => write!(out, "{text}")?,
    }
    Ok(ExitCode::SUCCESS)
}

/// `harness replay`: the trial's row and its path, as `trials.csv` and `paths.csv` write them.
fn replay(args: &ReplayArgs, out: &mut impl Write) -> anyhow::Result<ExitCode> {
    let entry = ScenarioEntry::load(&args.scenario).map_err(|e| anyhow::anyhow!("{e}"))?;
    let planner = &args.planner;
    let spec = registry::find(planner).with_context(|| {
        format!(
            "unknown planner {planner:?}; known planners: {}",
            registry::known_ids()
        )
    })?;
    let built = spec
        .build(&param_table(&args.params)?)
        .map_err(|e| anyhow::anyhow!("planner {planner:?}: {e}"))?;
    let input = TrialInput {
        scenario: &entry.scenario.name,
        spec: &entry.scenario.problem,
        problem: &entry.problem,
        planner_label: planner,
        planner: built.planner.as_ref(),
        simplify_attempts: built.simplify_attempts,
        trial: args.trial,
        seed: args.seed,
        beta: args.beta,
        time_limit: None,
        keep_path: true,
        optimal_length: {
            let limit = Duration::from_millis(results::directory::DEFAULT_OPTIMUM_TIME_LIMIT_MS);
            if let Some(warning) = entry.compute_optimum(&RoadmapCache::shared(), limit) {
                eprintln!("warning: {warning}");
            }
            entry.optimal_length(&RoadmapCache::shared())
        },
    };
    let result = match &args.html {
        None => run_trial(&input),
        Some(file) => {
            let traced = run_traced_trial(&input);
            if traced.events.is_empty() {
                let why = match &traced.result.record.failure {
                    Some(failure) => format!("its trial failed: {failure}"),
                    None => "a planner records them through `PlanOptions::trace`; an external \
                        one sends them as `events` when a request says `\"trace\": true`"
                        .to_string(),
                };
                anyhow::bail!(
                    "{planner} recorded no decisions to play back, so --html has nothing to \
                        show ({why})"
                );
            }
            let page = crate::replay_view::trial_page(&input, &traced)?;
            std::fs::write(file, page)
                .with_context(|| format!("cannot write {}", file.display()))?;
            traced.result
        }
    };
    write_csv(
        std::slice::from_ref(&result.record),
        &TRIAL_HEADER,
        &mut *out,
    )?;
    writeln!(out)?;
    write_csv(&result.path, &PATH_HEADER, &mut *out)?;
    Ok(ExitCode::SUCCESS)
}

/// `--param NAME=VALUE` arguments as a parameter table; a value that is not TOML is a string.
fn param_table(params: &[String]) -> anyhow::Result<toml::Table> {
    let mut table = toml::Table::new();
    for param in params {
        let (name, value) = param
            .split_once('=')
            .with_context(|| format!("--param {param:?}: expected NAME=VALUE"))?;
        let value: toml::Value = toml::from_str::<toml::Table>(&format!("v = {value}"))
            .ok()
            .and_then(|mut t| t.remove("v"))
            .unwrap_or_else(|| toml::Value::String(value.to_string()));
        table.insert(name.trim().to_string(), value);
    }
    Ok(table)
}

/// `harness planners`: every id with its kind, steering, summary and parameter defaults.
fn list_planners(out: &mut impl Write) -> anyhow::Result<ExitCode> {
    for p in registry::all() {
        writeln!(
            out,
            "{} ({}, {})\n    {}",
            p.id,
            p.kind.name(),
            p.steering.name(),
            p.summary
        )?;
        for (name, default) in p.defaults() {
            writeln!(out, "    {name} = {default}")?;
        }
        writeln!(out)?;
    }
    Ok(ExitCode::SUCCESS)
}

fn run(args: RunArgs) -> anyhow::Result<ExitCode> {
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
                usage_error(
                    "without --experiment, give --scenario, --planner, --trials and --seed",
                );
            };
            if args.scenario.is_empty() || args.planner.is_empty() {
                usage_error(
                    "without --experiment, give --scenario, --planner, --trials and --seed",
                );
            }
            Experiment::from_flags(&args.scenario, &args.planner, trials, seed)?
        }
    };
    if args.time_limit_ms == Some(0) {
        usage_error("--time-limit-ms must be at least 1");
    }
    if args.threads == Some(0) {
        usage_error("--threads must be at least 1");
    }
    if args.time_limit_ms.is_some() {
        experiment.set_time_limit(args.time_limit_ms);
    }
    if args.no_optimum {
        experiment.without_optima();
    }
    if let Some(sections) = &args.report {
        for (i, name) in sections.iter().enumerate() {
            if let Some(problem) = section_problem(name, &sections[..i]) {
                usage_error(&format!("--report: {problem}"));
            }
        }
        experiment.report = sections.clone();
    }
    if args.experiment.is_some() {
        if args.trials == Some(0) {
            usage_error("--trials must be at least 1");
        }
        experiment.trials = args.trials.unwrap_or(experiment.trials);
        experiment.seed = args.seed.unwrap_or(experiment.seed);
    }
    for entry in &experiment.scenarios {
        for warning in crate::input_check::goal_warnings(&entry.scenario.problem) {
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
