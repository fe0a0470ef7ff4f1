//! What every chore shares: the workspace root and cargo's target directory, running a command
//! (the harness, cargo, apt, Python in a virtual environment) with an error naming it, what the
//! machine is, and a results table without its timing columns.
//!
//! Design choice: the target directory is cargo's answer (`cargo metadata`), never `target/`
//! assumed, so `CARGO_TARGET_DIR` and `build.target-dir` are honoured everywhere.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, bail};

/// The workspace's root folder.
pub(crate) fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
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
    apt_install(packages)
}

/// Installs `packages` with apt (as root; else an error naming them).
pub(crate) fn apt_install(packages: &[&str]) -> anyhow::Result<()> {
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

/// The rows of the CSV file `file`, each a map from its header's names to the row's values.
pub(crate) fn read_rows(
    file: &Path,
) -> anyhow::Result<Vec<std::collections::BTreeMap<String, String>>> {
    let mut reader = csv::Reader::from_path(file)
        .map_err(|e| anyhow::anyhow!("cannot read {}: {e}", file.display()))?;
    let headers = reader.headers()?.clone();
    reader
        .records()
        .map(|r| {
            Ok(headers
                .iter()
                .zip(r?.iter())
                .map(|(h, v)| (h.into(), v.into()))
                .collect())
        })
        .collect()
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
pub(crate) fn ask_target_dir(mut command: Command) -> anyhow::Result<PathBuf> {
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

/// The project's Python: a virtual environment under target/xtask/venv with `packages`.
pub(crate) fn venv_python(root: &Path, packages: &[&str]) -> anyhow::Result<PathBuf> {
    let venv = target_dir(root)?.join("xtask/venv");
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

/// The standard output of `program args`, trimmed, when it ran and succeeded.
pub(crate) fn command_output(program: &str, args: &[&str]) -> Option<String> {
    let out = std::process::Command::new(program)
        .args(args)
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

/// The machine's CPU model (`/proc/cpuinfo`), or `unknown`.
pub(crate) fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown".to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn root() -> PathBuf {
        workspace_root()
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
        let mut files = vec![root().join("xtask/src")];
        while let Some(path) = files.pop() {
            if path.is_dir() {
                files.extend(std::fs::read_dir(&path).unwrap().map(|e| e.unwrap().path()));
                continue;
            }
            let text = std::fs::read_to_string(&path).unwrap();
            assert!(
                !text.contains(&format!("join(\"{}/", "target")),
                "{} joins a fixed target folder",
                path.display()
            );
        }
    }
}
