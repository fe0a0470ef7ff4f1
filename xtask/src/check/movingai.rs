//! `cargo xtask movingai-check [DIR]`: the reference crate's Moving AI tests, which `cargo test`
//! ignores, on the `.map` and `.scen` files in DIR (the shared test data this repository may not
//! ship): grid A* reproduces every published optimum, and `visibility` lies between the
//! straight line and the octile optimum.

use std::path::PathBuf;

use anyhow::bail;

use crate::tools::{self, cargo, workspace_root};

/// Runs the reference crate's Moving AI test, which `cargo test` ignores, on the files in `DIR`.
pub fn run(dir: Option<PathBuf>) -> anyhow::Result<()> {
    let root = workspace_root();
    let dir = dir.unwrap_or_else(|| root.join("../shared/data/movingai"));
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
    tools::run(&mut command, "the Moving AI optima check")
}
