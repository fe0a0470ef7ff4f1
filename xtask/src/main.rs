//! Project chores as a plain Rust binary (`cargo xtask <command>`), no shell scripts.
//!
//! The xtask drives the `harness` binary through `cargo run`, so it has no dependency on the
//! workspace's libraries and stays quick to build.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use anyhow::{Context, bail};

const HELP: &str = "\
cargo xtask <command>

Commands:
  bench-trials   Regenerate the paper's table and figures into results/.
                 (For now: validates every scenario in scenarios/; running trials
                 arrives with the harness.)
  help           Print this help.
";

fn main() -> anyhow::Result<ExitCode> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("bench-trials") => bench_trials(),
        None | Some("help" | "--help" | "-h") => {
            print!("{HELP}");
            Ok(ExitCode::SUCCESS)
        }
        Some(other) => {
            eprint!("unknown command {other:?}\n\n{HELP}");
            Ok(ExitCode::from(2))
        }
    }
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

fn bench_trials() -> anyhow::Result<ExitCode> {
    let root = workspace_root();
    let mut scenarios: Vec<PathBuf> = std::fs::read_dir(root.join("scenarios"))
        .context("reading scenarios/")?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    scenarios.sort();
    let status = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
        .current_dir(&root)
        .args([
            "run",
            "--quiet",
            "--release",
            "--package",
            "harness",
            "--",
            "validate",
        ])
        .args(scenarios.iter().map(|p| p.strip_prefix(&root).unwrap_or(p)))
        .status()
        .context("running the harness")?;
    if !status.success() {
        bail!("some scenario files are invalid (see above)");
    }
    println!(
        "\nRunning trials is not built yet: the harness's `run` command arrives with the harness issue.\n\
         Until then `bench-trials` only validates the scenarios; results/ is not regenerated."
    );
    Ok(ExitCode::SUCCESS)
}
