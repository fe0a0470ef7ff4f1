//! `cargo xtask movingai-check [DIR]`: the tests `cargo test` ignores for want of the `.map` and
//! `.scen` files in DIR (the shared test data this repository may not ship): grid A* reproduces
//! every published optimum, `visibility` lies between the straight line and the octile optimum,
//! and `results/maps/`, given the maps its scenarios read, reports as committed.

use std::path::PathBuf;

use anyhow::bail;

use crate::tools::{self, cargo, workspace_root};

/// Runs the tests `cargo test` ignores for want of the Moving AI files in `DIR`.
pub fn run(dir: Option<PathBuf>) -> anyhow::Result<()> {
    let root = workspace_root();
    let dir = dir.unwrap_or_else(|| root.join("../shared/data/movingai"));
    if !dir.is_dir() {
        bail!(
            "{} is not a folder of Moving AI .map and .scen files",
            dir.display()
        );
    }
    let dir = dir.canonicalize()?;
    for (package, test, what) in [
        ("reference", "movingai_optima", "the Moving AI optima check"),
        (
            "report",
            "committed",
            "results/maps/ reported with the Moving AI maps",
        ),
    ] {
        let mut command = cargo(&root);
        command
            .env("MOVINGAI_DIR", &dir)
            .args(["test", "--release", "--package", package, "--test", test])
            .args(["--", "--ignored", "--nocapture"]);
        tools::run(&mut command, what)?;
    }
    Ok(())
}
