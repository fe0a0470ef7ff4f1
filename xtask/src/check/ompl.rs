//! `cargo xtask ompl-check [DIR...]`: our results exported as OMPL benchmark logs (`harness
//! export ompl`), read by OMPL's own parser (the `ompl` wheel's `_benchmark_statistics.py`) into
//! its database, which `xtask/py/ompl_check.py` holds to `trials.csv` and `convergence.csv`.

use std::path::PathBuf;
use std::process::Command;

use anyhow::{Context, bail};

use crate::tools::{self, harness, target_dir, venv_python, workspace_root};

/// The OMPL release whose benchmark-log parser the export is checked with.
const OMPL: &str = "ompl==2.0.1";

/// Exports `dirs` (default: the paper and curvature results) and checks them with OMPL's parser.
pub fn run(dirs: Vec<PathBuf>) -> anyhow::Result<()> {
    let root = workspace_root();
    let dirs: Vec<PathBuf> = if dirs.is_empty() {
        ["results/paper", "results/curvature"]
            .iter()
            .map(|d| root.join(d))
            .collect()
    } else {
        dirs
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
    let scratch = target_dir(&root)?.join("xtask/ompl-check");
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
            .arg(root.join("xtask/py/ompl_check.py"))
            .arg(&parser)
            .arg(out.join("runs.db"))
            .arg(dir)
            .args(&logs);
        tools::run(&mut check, "the OMPL parser check")?;
    }
    Ok(())
}
