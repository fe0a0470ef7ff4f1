//! `cargo xtask numpy-check [DIR...]`: every row of each `summary.csv` (n, mean, median,
//! quartiles, extremes, and which trials it covers) recomputed from its `trials.csv` by numpy,
//! and every `p_holm` of its `comparisons.csv` by statsmodels' Holm adjustment
//! (`xtask/py/numpy_check.py`), in the project's virtual environment. A folder whose derived
//! tables the repository leaves out (`.gitignore`) is reported afresh into a scratch copy by
//! `harness report`, and that copy's `summary.csv` is checked.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::bail;

use crate::tools::{self, venv_python, workspace_root};

/// The numpy release the summary check pins.
const NUMPY: &str = "numpy==2.2.1";
/// The statsmodels release whose Holm adjustment the comparisons are checked against.
const STATSMODELS: &str = "statsmodels==0.14.4";

/// Checks every `summary.csv` of `dirs` (default: every committed results folder).
pub fn run(dirs: Vec<PathBuf>) -> anyhow::Result<()> {
    let root = workspace_root();
    let dirs: Vec<PathBuf> = if dirs.is_empty() {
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
        dirs
    };
    let scratch = std::env::temp_dir().join(format!("numpy-check-{}", std::process::id()));
    let checked = dirs
        .iter()
        .enumerate()
        .map(|(n, dir)| {
            let name = dir.file_name().unwrap_or_default().to_string_lossy();
            with_summary(&root, dir, &scratch.join(format!("{n}-{name}")))
        })
        .collect::<anyhow::Result<Vec<PathBuf>>>();
    let result = checked.and_then(|dirs| check(&root, &dirs));
    let _ = std::fs::remove_dir_all(&scratch);
    result
}

/// `dir`, or a copy of it in `scratch` reported afresh when its `summary.csv` is left out.
fn with_summary(root: &Path, dir: &Path, scratch: &Path) -> anyhow::Result<PathBuf> {
    if !dir.join("trials.csv").is_file() {
        bail!("{} has no trials.csv to check", dir.display());
    }
    if dir.join("summary.csv").is_file() {
        return Ok(dir.to_path_buf());
    }
    copy_files(dir, scratch)?;
    copy_files(&dir.join("scenarios"), &scratch.join("scenarios"))?;
    println!("{} leaves summary.csv out; reporting a copy", dir.display());
    tools::harness(root, &["report", &scratch.to_string_lossy()])?;
    Ok(scratch.to_path_buf())
}

/// The files (not folders) of `from`, copied into `to`.
fn copy_files(from: &Path, to: &Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(to)?;
    for entry in std::fs::read_dir(from)? {
        let path = entry?.path();
        if path.is_file() {
            std::fs::copy(&path, to.join(path.file_name().unwrap_or_default()))?;
        }
    }
    Ok(())
}

fn check(root: &Path, dirs: &[PathBuf]) -> anyhow::Result<()> {
    let python = venv_python(root, &[NUMPY, STATSMODELS])?;
    let mut check = Command::new(&python);
    check.arg(root.join("xtask/py/numpy_check.py")).args(dirs);
    tools::run(&mut check, "the numpy check of summary.csv")
}
