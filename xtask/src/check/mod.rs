//! The checks against outside tools and data, each a module: Moving AI's published optima,
//! numpy, OMPL's own log parser, the Python example and OMPL's planners over the pipe, a real
//! SLURM, a real headless Chromium; and the tests too long for `cargo test` at full strength.
//! `check-all` runs them in that order, as CI does; each installs what it needs and none passes
//! by skipping.

pub mod external;
pub mod movingai;
pub mod numpy;
pub mod ompl;
pub mod ompl_planner;
pub mod slurm;
pub mod stress;
pub mod view;

use std::path::Path;

/// Every check on its default inputs, in order; the first that fails stops the rest.
pub fn all(root: &Path) -> anyhow::Result<()> {
    let steps: [(&str, &dyn Fn() -> anyhow::Result<()>); 8] = [
        ("movingai-check", &|| movingai::run(None)),
        ("numpy-check", &|| numpy::run(Vec::new())),
        ("ompl-check", &|| ompl::run(Vec::new())),
        ("external-check", &|| external::run(root)),
        ("ompl-planner-check", &|| ompl_planner::check(root)),
        ("slurm-check", &|| slurm::run(root)),
        ("view-check", &|| view::run(root)),
        ("stress-check", &stress::run),
    ];
    for (name, step) in steps {
        println!("== cargo xtask {name}");
        step().map_err(|e| e.context(format!("{name} failed")))?;
    }
    println!("check-all: every check passed");
    Ok(())
}
