//! Project chores as a plain Rust binary (`cargo xtask <command>`), no shell scripts.
//!
//! The xtask drives the `harness` binary through `cargo run --release`, so it has no dependency on
//! the workspace's libraries and stays quick to build; everything it does, a user can do with the
//! harness directly.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use anyhow::{Context, bail};

mod bench_charts;
mod bench_report;
mod bench_scale;
mod external_check;
mod maps_suite;
mod slurm_check;
mod view_check;

const HELP: &str = "\
cargo xtask <command> [options]

Commands:
  bench-trials [--suite paper|curvature|maps|moving] [--trials N] [--out DIR] [--movingai DIR]
        paper (the default): regenerate the paper's experiment (scenarios/paper.toml): its
        10 trials, as in the paper's Table III, into DIR/table3/ (with paths), and a
        statistical run of N trials (default 1000) into DIR/ (default results/paper).
        curvature: run scenarios/curvature.toml (forest-12 and forest-12-dubins, every fair
        planner that applies, N trials, default the file's 200) into DIR/ (default
        results/curvature), beside the peers' figures.
        maps: run scenarios/maps.toml (generated families swept over density, gap width and
        trap depth; every point-robot planner and the references; N trials, default 20) into
        DIR/ (default results/maps); with --movingai DIR, also selected problems of each
        Moving AI map there (the shared test data; its map files are never committed).
        moving: run scenarios/moving.toml (crossing and traffic maps swept over the obstacles'
        speed; static, replanned and space-time planners; N trials, default 10) into DIR/
        (default results/moving), with the step-through pages, which play the obstacles and
        the robot in time.
        Each directory gets its report (README.md, summary.csv, comparisons.csv, SVG charts).
  bench-report [--skip-harness]
        Write results/bench/README.md from criterion's output (run `cargo bench --workspace`
        first) and from harness runs it times itself (100 000 trials; the 1- and 2-thread
        speed-up), each median beside its target and the peers' figure; then bench-scale.
  bench-scale
        Write results/bench/scale.md: harness run, merge and report at 10^5 to 4·10^6 trials,
        each process's wall time and peak memory under GNU time, beside the targets.
  movingai-check [DIR]
        Check that the octile grid A* (crates/reference) reproduces the published optimum of
        every problem of every Moving AI .scen file in DIR (default ../shared/data/movingai,
        beside the repository): the files are test data this repository may not ship.
  numpy-check [DIR...]
        Recompute every row of DIR/summary.csv (n, mean, median, quartiles, extremes) from
        DIR/trials.csv with numpy, in a virtual environment under target/xtask/venv (made with
        python3 -m venv and pip on first use); default: every results folder with a summary.
  ompl-check [DIR...]
        Export DIR's results as OMPL benchmark logs (`harness export ompl`), read them with
        OMPL's own parser (the `ompl` wheel's _benchmark_statistics.py, installed from PyPI into
        target/xtask/venv) and check its database holds every trial with our numbers; default:
        results/paper and results/curvature.
  external-check
        Run the Python example planner (examples/external/rrt.py, needs python3) through the
        harness over the pipe, beside the harness's RRT, and report it; check every path it
        calls solved passes the judge, it solves nothing on walled-goal and >= 90 % elsewhere,
        and a rerun on one thread gives the same rows.
  slurm-check
        The README's SLURM array job through a real SLURM: install slurm-wlm and munge when
        missing (root), start munged, slurmctld and slurmd for a one-node cluster of this
        machine, sbatch the README's job script, wait with squeue, run the README's merge,
        check it equals the experiment run whole, stop the daemons it started.
  view-check
        Every tracing planner's step-through page (harness replay --html) in a real headless
        Chromium (installed with apt when missing, as root): it loads without a script error
        and its last step shows the trial's trials.csv counts; screenshots of one planner per
        family into results/views/.
  help  Print this help.
";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("bench-trials") => bench_trials(&args[1..]),
        Some("bench-report") => bench_report::run(&workspace_root(), &args[1..]),
        Some("bench-scale") if args.len() == 1 => bench_scale::run(&workspace_root()),
        Some("movingai-check") => movingai_check(&args[1..]),
        Some("numpy-check") => numpy_check(&args[1..]),
        Some("ompl-check") => ompl_check(&args[1..]),
        Some("external-check") if args.len() == 1 => external_check::run(&workspace_root()),
        Some("slurm-check") if args.len() == 1 => slurm_check::run(&workspace_root()),
        Some("view-check") if args.len() == 1 => view_check::run(&workspace_root()),
        None | Some("help" | "--help" | "-h") => {
            print!("{HELP}");
            return ExitCode::SUCCESS;
        }
        Some(other) => {
            eprint!("unknown command {other:?}\n\n{HELP}");
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// Parses `--name VALUE` pairs; anything else is an error.
fn options<'a>(args: &'a [String], known: &[&str]) -> anyhow::Result<Vec<(&'a str, &'a str)>> {
    let mut pairs = Vec::new();
    let mut rest = args.iter();
    while let Some(flag) = rest.next() {
        let name = flag.strip_prefix("--").filter(|n| known.contains(n));
        let Some(name) = name else {
            bail!(
                "unknown option {flag:?}; options: {}",
                known
                    .iter()
                    .map(|k| format!("--{k}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
        };
        let value = rest
            .next()
            .with_context(|| format!("{flag} needs a value"))?;
        pairs.push((name, value.as_str()));
    }
    Ok(pairs)
}

/// Runs the harness (release build) with `args` in the workspace root.
pub(crate) fn harness(root: &Path, args: &[&str]) -> anyhow::Result<()> {
    let mut command = cargo(root);
    command.args(["run", "--quiet", "--release", "--package", "harness", "--"]);
    run(command.args(args), &format!("harness {}", args.join(" ")))
}

/// Whether `program` is on the `PATH`.
pub(crate) fn found(program: &str) -> bool {
    Command::new("sh")
        .args(["-c", &format!("command -v {program}")])
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Whether this process runs as root.
pub(crate) fn is_root() -> bool {
    Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0")
}

/// Installs Debian's `packages` with apt when any of `programs` is missing (root required then).
pub(crate) fn apt_install_missing(programs: &[&str], packages: &[&str]) -> anyhow::Result<()> {
    if programs.iter().all(|p| found(p)) {
        return Ok(());
    }
    let names = packages.join(" ");
    anyhow::ensure!(
        is_root(),
        "{names} missing, and installing them needs root: run as root, or install {names}"
    );
    let mut update = Command::new("apt-get");
    update.args(["update", "-q"]);
    run(&mut update, "apt-get update")?;
    let mut install = Command::new("apt-get");
    install
        .args(["install", "-y", "-q"])
        .args(packages)
        .env("DEBIAN_FRONTEND", "noninteractive");
    run(&mut install, &format!("apt-get install {names}"))
}

/// `cargo` (the one running this xtask) in the workspace root.
pub(crate) fn cargo(root: &Path) -> Command {
    let mut command = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    command.current_dir(root);
    command
}

/// Cargo's target directory for the workspace at `root`, as cargo itself resolves it
/// (`CARGO_TARGET_DIR`, `build.target-dir`, or `target/`), asked once.
pub(crate) fn target_dir(root: &Path) -> anyhow::Result<PathBuf> {
    static TARGET: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    if let Some(dir) = TARGET.get() {
        return Ok(dir.clone());
    }
    let dir = ask_target_dir(cargo(root))?;
    Ok(TARGET.get_or_init(|| dir).clone())
}

/// The `target_directory` that `cargo metadata` reports when run as `command`.
fn ask_target_dir(mut command: Command) -> anyhow::Result<PathBuf> {
    let out = command
        .args([
            "metadata",
            "--format-version",
            "1",
            "--no-deps",
            "--offline",
        ])
        .output()
        .context("cannot run cargo metadata")?;
    if !out.status.success() {
        bail!(
            "cargo metadata failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let metadata: serde_json::Value = serde_json::from_slice(&out.stdout)?;
    metadata["target_directory"]
        .as_str()
        .map(PathBuf::from)
        .context("cargo metadata names no target_directory")
}

/// Runs `command`, an error naming `what` unless it succeeds.
pub(crate) fn run(command: &mut Command, what: &str) -> anyhow::Result<()> {
    let status = command
        .status()
        .with_context(|| format!("cannot start {what}"))?;
    if !status.success() {
        bail!("{what} failed");
    }
    Ok(())
}

/// Runs the reference crate's Moving AI test, which `cargo test` ignores, on the files in `DIR`.
fn movingai_check(args: &[String]) -> anyhow::Result<()> {
    let root = workspace_root();
    let dir = match args {
        [] => root.join("../shared/data/movingai"),
        [dir] => PathBuf::from(dir),
        _ => bail!("usage: cargo xtask movingai-check [DIR]"),
    };
    if !dir.is_dir() {
        bail!(
            "{} is not a folder of Moving AI .map and .scen files",
            dir.display()
        );
    }
    let mut command = cargo(&root);
    command
        .env("MOVINGAI_DIR", dir.canonicalize()?)
        .args(["test", "--release", "--package", "reference"])
        .args([
            "--test",
            "movingai_optima",
            "--",
            "--ignored",
            "--nocapture",
        ]);
    run(&mut command, "the Moving AI optima check")
}

/// The numpy release the summary check pins.
const NUMPY: &str = "numpy==2.2.1";

/// The OMPL release whose benchmark-log parser the export is checked with.
const OMPL: &str = "ompl==2.0.1";

/// The project's Python: a virtual environment under target/xtask/venv with `packages`.
fn venv_python(root: &Path, packages: &[&str]) -> anyhow::Result<PathBuf> {
    let venv = crate::target_dir(root)?.join("xtask/venv");
    let python = venv.join("bin/python");
    if !python.is_file() {
        let mut make = Command::new("python3");
        make.args(["-m", "venv"]).arg(&venv);
        run(&mut make, "python3 -m venv")?;
    }
    let mut install = Command::new(&python);
    install
        .args(["-m", "pip", "install", "--quiet"])
        .args(packages);
    run(&mut install, &format!("pip install {}", packages.join(" ")))?;
    Ok(python)
}

fn ompl_check(args: &[String]) -> anyhow::Result<()> {
    let root = workspace_root();
    let dirs: Vec<PathBuf> = if args.is_empty() {
        ["results/paper", "results/curvature"]
            .iter()
            .map(|d| root.join(d))
            .collect()
    } else {
        args.iter().map(PathBuf::from).collect()
    };
    let python = venv_python(&root, &[OMPL])?;
    let site = Command::new(&python)
        .args([
            "-c",
            "import sysconfig; print(sysconfig.get_paths()['purelib'])",
        ])
        .output()
        .context("cannot ask the venv's python for its site-packages")?;
    let parser = PathBuf::from(String::from_utf8_lossy(&site.stdout).trim())
        .join("ompl/_benchmark_statistics.py");
    if !parser.is_file() {
        bail!("{} is missing: the ompl wheel changed", parser.display());
    }
    let scratch = crate::target_dir(&root)?.join("xtask/ompl-check");
    for (k, dir) in dirs.iter().enumerate() {
        let out = scratch.join(format!("{k}"));
        let _ = std::fs::remove_dir_all(&out);
        std::fs::create_dir_all(&out)?;
        let log = out.join("run.log");
        harness(
            &root,
            &[
                "export",
                "ompl",
                &dir.to_string_lossy(),
                "--out",
                &log.to_string_lossy(),
            ],
        )?;
        let mut logs: Vec<PathBuf> = std::fs::read_dir(&out)?
            .map(|e| e.map(|e| e.path()))
            .collect::<Result<_, _>>()?;
        logs.sort();
        let mut check = Command::new(&python);
        check
            .arg(root.join("xtask/ompl_check.py"))
            .arg(&parser)
            .arg(out.join("runs.db"))
            .arg(dir)
            .args(&logs);
        run(&mut check, "the OMPL parser check")?;
    }
    Ok(())
}

fn numpy_check(args: &[String]) -> anyhow::Result<()> {
    let root = workspace_root();
    let dirs: Vec<PathBuf> = if args.is_empty() {
        [
            "results/paper",
            "results/paper/table3",
            "results/curvature",
            "results/maps",
            "results/moving",
        ]
        .iter()
        .map(|d| root.join(d))
        .collect()
    } else {
        args.iter().map(PathBuf::from).collect()
    };
    for dir in &dirs {
        if !dir.join("summary.csv").is_file() || !dir.join("trials.csv").is_file() {
            bail!(
                "{} has no summary.csv and trials.csv to check",
                dir.display()
            );
        }
    }
    let python = venv_python(&root, &[NUMPY])?;
    let mut check = Command::new(&python);
    check.arg(root.join("xtask/numpy_check.py")).args(&dirs);
    run(&mut check, "the numpy check of summary.csv")
}

fn bench_trials(args: &[String]) -> anyhow::Result<()> {
    let mut suite = "paper";
    let mut trials = None;
    let mut out = None;
    let mut movingai = None;
    for (name, value) in options(args, &["suite", "trials", "out", "movingai"])? {
        match name {
            "suite" => {
                if !["paper", "curvature", "maps", "moving"].contains(&value) {
                    bail!("--suite {value}: expected paper, curvature, maps or moving");
                }
                suite = value;
            }
            "movingai" => movingai = Some(value),
            "trials" => {
                value
                    .parse::<u64>()
                    .ok()
                    .filter(|&n| n > 0)
                    .with_context(|| {
                        format!("--trials {value}: expected a positive whole number")
                    })?;
                trials = Some(value);
            }
            _ => out = Some(value),
        }
    }
    if movingai.is_some() && suite != "maps" {
        bail!("--movingai belongs to --suite maps");
    }
    if suite == "maps" {
        return maps_suite::run(trials, out.unwrap_or("results/maps"), movingai);
    }
    if suite == "curvature" {
        return curvature_suite(trials, out.unwrap_or("results/curvature"));
    }
    if suite == "moving" {
        return moving_suite(trials, out.unwrap_or("results/moving"));
    }
    let trials = trials.unwrap_or("1000");
    let out = out.unwrap_or("results/paper");
    let root = workspace_root();
    let experiment = "scenarios/paper.toml";
    let table3 = format!("{out}/table3");
    println!("Paper's Table III: 10 trials -> {table3}/");
    harness(
        &root,
        &[
            "run",
            "--experiment",
            experiment,
            "--out",
            &table3,
            "--paths",
            "--force",
        ],
    )?;
    println!("Statistical run: {trials} trials -> {out}/");
    harness(
        &root,
        &[
            "run",
            "--experiment",
            experiment,
            "--trials",
            trials,
            "--out",
            out,
            "--force",
        ],
    )?;
    for dir in [table3.as_str(), out] {
        harness(&root, &["report", dir])?;
    }
    println!(
        "\nResults:\n  {out}/README.md  (the report: Table III, the claim, statistics, charts)"
    );
    println!("  {out}/trials.csv, summary.csv, comparisons.csv  ({trials} trials)");
    println!("  {table3}/  (the paper's 10 trials, with paths.csv and its own report)");
    println!("Each directory's meta.json records the command, seed, parameters and commit.");
    Ok(())
}

/// The curvature experiment: one run of `scenarios/curvature.toml` and its report.
fn curvature_suite(trials: Option<&str>, out: &str) -> anyhow::Result<()> {
    run_and_report(
        ("Curvature experiment", "scenarios/curvature.toml", "200"),
        trials,
        out,
        &[],
    )?;
    println!("\nResults:\n  {out}/README.md  (the report: beside the peers, statistics, charts)");
    println!("  {out}/trials.csv, summary.csv, comparisons.csv");
    println!("Its meta.json records the command, seed, parameters and commit.");
    Ok(())
}

/// The moving-obstacle experiment: one run of `scenarios/moving.toml` and its report, with the
/// step-through pages that play its trials in time.
fn moving_suite(trials: Option<&str>, out: &str) -> anyhow::Result<()> {
    run_and_report(
        ("Moving-obstacle experiment", "scenarios/moving.toml", "10"),
        trials,
        out,
        &[],
    )?;
    println!(
        "\nResults:\n  {out}/README.md  (the report: validity and arrival against obstacle speed)"
    );
    println!("  {out}/trials.csv, summary.csv, comparisons.csv");
    Ok(())
}

/// Runs the experiment file into `out` (`--force`, with `extra` flags and the trial count when
/// given) and reports it; `what` names it, its file and its own trial count.
fn run_and_report(
    (what, experiment, file_trials): (&str, &str, &str),
    trials: Option<&str>,
    out: &str,
    extra: &[&str],
) -> anyhow::Result<()> {
    let root = workspace_root();
    let mut args = vec!["run", "--experiment", experiment, "--out", out, "--force"];
    args.extend(extra);
    if let Some(n) = trials {
        args.extend(["--trials", n]);
    }
    println!(
        "{what}: {} trials -> {out}/",
        trials.map_or(format!("the file's {file_trials}"), str::to_string)
    );
    harness(&root, &args)?;
    harness(&root, &["report", out])
}

/// The columns of a results table that depend on the machine (as `harness::record` has them).
const TIMING_COLUMNS: [&str; 3] = ["cpu_us", "wall_us", "elapsed_us"];

/// A results table (`trials.csv`, `convergence.csv`) without its timing columns, as text.
pub(crate) fn without_timing(file: &Path) -> anyhow::Result<String> {
    let mut reader =
        csv::Reader::from_path(file).with_context(|| format!("cannot read {}", file.display()))?;
    let headers = reader.headers()?.clone();
    let keep: Vec<usize> = (0..headers.len())
        .filter(|&i| !TIMING_COLUMNS.contains(&&headers[i]))
        .collect();
    let mut text = String::new();
    for row in std::iter::once(Ok(headers)).chain(reader.records()) {
        let row = row?;
        let kept: Vec<&str> = keep.iter().map(|&i| &row[i]).collect();
        text += &kept.join(",");
        text.push('\n');
    }
    Ok(text)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn root() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .parent()
            .unwrap()
            .to_path_buf()
    }

    /// Cargo, not a guess, says where the harness binary and the scratch folders are: with
    /// `CARGO_TARGET_DIR` set, they are there (a SLURM task looking under `target/` found no
    /// harness).
    #[test]
    fn the_target_directory_is_cargos_answer() {
        let elsewhere = std::env::temp_dir().join("xtask-target-elsewhere");
        let mut command = cargo(&root());
        command.env("CARGO_TARGET_DIR", &elsewhere);
        assert_eq!(ask_target_dir(command).unwrap(), elsewhere);
        let mut command = cargo(&root());
        command.env_remove("CARGO_TARGET_DIR");
        command.env("CARGO_BUILD_TARGET_DIR", &elsewhere);
        assert_eq!(ask_target_dir(command).unwrap(), elsewhere);
    }

    /// No chore names `target/` itself.
    #[test]
    fn no_chore_joins_a_fixed_target_folder() {
        for entry in std::fs::read_dir(root().join("xtask/src")).unwrap() {
            let path = entry.unwrap().path();
            let text = std::fs::read_to_string(&path).unwrap();
            assert!(
                !text.contains(&format!("join(\"{}/", "target")),
                "{} joins a fixed target folder",
                path.display()
            );
        }
    }
}
