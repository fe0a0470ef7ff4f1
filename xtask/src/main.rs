//! Project chores as a plain Rust binary (`cargo xtask <command>`), no shell scripts. This file
//! only reads the command line and dispatches: the suites that regenerate `results/` are in
//! `suites`, the checks against outside tools in `check`, the benchmark reports in `bench`, what
//! they share in `tools`, and their Python helpers in `xtask/py/`.
//!
//! The xtask drives the `harness` binary through `cargo run --release`, so it has no dependency on
//! the workspace's libraries and stays quick to build; everything it does, a user can do with the
//! harness directly.

use std::num::NonZeroU64;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod bench;
mod check;
mod suites;
mod tools;

/// Project chores: regenerate results/, benchmark reports, and every outside check.
#[derive(Parser)]
#[command(
    name = "cargo xtask",
    bin_name = "cargo xtask",
    arg_required_else_help = true
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Regenerate a suite's results folder and its report.
    ///
    /// Each folder gets README.md, summary.csv, comparisons.csv and SVG charts.
    /// paper (the default): scenarios/paper.toml's 10 trials, as in the paper's Table III, into
    /// DIR/table3/ (with paths), and a statistical run of N trials (default 1000) into DIR/
    /// (default results/paper). curvature: scenarios/curvature.toml (forest-12 and
    /// forest-12-dubins, every fair planner that applies, N trials, default the file's 200) into
    /// DIR/ (default results/curvature), beside the peers' figures. maps: scenarios/maps.toml
    /// (generated families swept over density, gap width and trap depth; every point-robot
    /// planner and the references; N trials, default 20) into DIR/ (default results/maps); with
    /// --movingai DIR, also selected problems of each Moving AI map there (the shared test
    /// data; its map files are never committed). moving: scenarios/moving.toml (crossing and
    /// traffic maps swept over the obstacles' speed; static, replanned and space-time planners;
    /// N trials, default 10) into DIR/ (default results/moving), with the step-through pages,
    /// which play the obstacles and the robot in time.
    BenchTrials {
        /// Which experiment.
        #[arg(long, value_enum, default_value = "paper")]
        suite: suites::Suite,
        /// Trials per (scenario, planner), over the suite's own count.
        #[arg(long, value_name = "N")]
        trials: Option<NonZeroU64>,
        /// The results folder, over the suite's own.
        #[arg(long, value_name = "DIR")]
        out: Option<String>,
        /// With --suite maps: a folder of Moving AI .map and .scen files.
        #[arg(long, value_name = "DIR")]
        movingai: Option<String>,
    },
    /// Write results/bench/README.md: benchmark medians beside their targets.
    ///
    /// From criterion's output (run `cargo bench --workspace` first) and from harness runs it
    /// times itself (100 000 trials; the 1- and 2-thread
    /// speed-up), each median beside its target and the peers' figure; then bench-scale.
    BenchReport {
        /// Leave out the harness's own timed runs.
        #[arg(long)]
        skip_harness: bool,
    },
    /// Write results/bench/scale.md: the harness at 10^5 to 4·10^6 trials.
    ///
    /// harness run, merge and report, each process's wall time and peak memory under GNU time,
    /// beside the targets.
    BenchScale,
    /// Grid A* and visibility against Moving AI's published optima.
    ///
    /// Checks that the octile grid A* (crates/reference) reproduces the published optimum of
    /// every problem of every Moving AI .scen file in DIR (default ../shared/data/movingai,
    /// beside the repository), and that results/maps, given the maps its scenarios read,
    /// reports as committed: the files are test data this repository may not ship.
    MovingaiCheck {
        /// The folder of .map and .scen files.
        dir: Option<PathBuf>,
    },
    /// Every summary.csv recomputed from its trials.csv with numpy.
    ///
    /// Recomputes every row of DIR/summary.csv (n, mean, median, quartiles, extremes, which
    /// trials it covers) from DIR/trials.csv with numpy, in a virtual environment under the
    /// target directory's xtask/venv (made with python3 -m venv and pip on first use); default:
    /// every results folder with a summary.
    NumpyCheck {
        /// Results folders.
        dirs: Vec<PathBuf>,
    },
    /// Our OMPL benchmark logs read by OMPL's own parser.
    ///
    /// Exports DIR's results as OMPL benchmark logs (`harness export ompl`), reads them with
    /// OMPL's own parser (the `ompl` wheel's _benchmark_statistics.py, installed from PyPI into
    /// the same virtual environment) and check its database holds every trial with our numbers;
    /// default: results/paper and results/curvature.
    OmplCheck {
        /// Results folders.
        dirs: Vec<PathBuf>,
    },
    /// The Python example planner over the pipe, judged and reported.
    ///
    /// Runs the Python example planner (examples/external/rrt.py, needs python3) through the
    /// harness over the pipe, beside the harness's RRT, and report it; check every path it calls
    /// solved passes the judge, it solves nothing on walled-goal and >= 90 % elsewhere, and a
    /// rerun on one thread gives the same rows.
    ExternalCheck,
    /// Build examples/ompl-planner against Debian's libompl-dev; print the binary's path.
    ///
    /// Installs libompl-dev, nlohmann-json3-dev, pkg-config and g++ with apt when missing (as
    /// root), compiles OMPL's planners behind the external-planner protocol, and prints the
    /// built binary's path as the last line, for an experiment's `command`.
    OmplPlanner,
    /// OMPL's planners as contestants over the pipe, judged by our judge.
    ///
    /// Builds the adapter (as ompl-planner) and runs RRTConnect, RRTstar, InformedRRTstar,
    /// BITstar, FMT and PRMstar on forest-12 through the harness: every request answered, each
    /// planner with a path our judge accepts, RRTConnect's rows the same on a rerun, and an
    /// unknown planner or parameter failing its trial with the name.
    OmplPlannerCheck,
    /// The SLURM array job of docs/cluster.md through a real one-node SLURM.
    ///
    /// Installs slurm-wlm and munge when missing (root), starts munged, slurmctld and slurmd
    /// for a one-node cluster of this machine, submits that page's job script with sbatch,
    /// waits with squeue, runs its merge, checks it equals the experiment run whole,
    /// and stops the daemons it started.
    SlurmCheck,
    /// Every planner's step-through page in a real headless Chromium.
    ///
    /// Every tracing planner's step-through page (harness replay --html) in a real headless
    /// Chromium (installed with apt when missing, as root): it loads without a script error and
    /// its last step shows the trial's trials.csv counts; screenshots of one planner per family
    /// into results/views/.
    ViewCheck,
    /// The tests too long for `cargo test`, at full strength.
    ///
    /// 10 000 seeded mutations each of experiment and scenario files, and a million trials
    /// killed four times and resumed, which must end byte-identical to an uninterrupted run.
    StressCheck,
    /// Every check above on its defaults, in order, as CI runs them.
    CheckAll,
}

fn main() -> ExitCode {
    let root = tools::workspace_root();
    let result = match Cli::parse().command {
        Command::BenchTrials {
            suite,
            trials,
            out,
            movingai,
        } => suites::run(suite, trials, out.as_deref(), movingai.as_deref()),
        Command::BenchReport { skip_harness } => bench::report::run(&root, skip_harness),
        Command::BenchScale => bench::scale::run(&root),
        Command::MovingaiCheck { dir } => check::movingai::run(dir),
        Command::NumpyCheck { dirs } => check::numpy::run(dirs),
        Command::OmplCheck { dirs } => check::ompl::run(dirs),
        Command::ExternalCheck => check::external::run(&root),
        Command::OmplPlanner => check::ompl_planner::build_and_print(&root),
        Command::OmplPlannerCheck => check::ompl_planner::check(&root),
        Command::SlurmCheck => check::slurm::run(&root),
        Command::ViewCheck => check::view::run(&root),
        Command::StressCheck => check::stress::run(),
        Command::CheckAll => check::all(&root),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
