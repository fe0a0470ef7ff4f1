//! `cargo xtask numpy-check [DIR...]`: every row of each `summary.csv` (n, mean, median,
//! quartiles, extremes, and which trials it covers) recomputed from its `trials.csv` by numpy
//! (`xtask/py/numpy_check.py`), in the project's virtual environment.

use std::path::PathBuf;
use std::process::Command;

use anyhow::bail;

use crate::tools::{self, venv_python, workspace_root};

/// The numpy release the summary check pins.
const NUMPY: &str = "numpy==2.2.1";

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
    check.arg(root.join("xtask/py/numpy_check.py")).args(&dirs);
    tools::run(&mut check, "the numpy check of summary.csv")
}
