//! `cargo xtask external-check`: the Python example planner (`examples/external/rrt.py`) run by
//! the harness over the pipe, beside the harness's own RRT, and reported.
//!
//! It checks what a user of an external planner relies on: the command is started and answered
//! for every trial; every path it calls solved passes the judge; on a map with no path
//! (walled-goal) it solves nothing; it solves nearly every trial of the two open maps; and a rerun
//! on one thread gives the same rows, timing aside (the example seeds its generator from each
//! request's seed); and under a shared budget of collision checks it stops there and says so. It
//! needs `python3` (standard library only).

use std::collections::BTreeMap;
use std::path::Path;

use anyhow::{Context, bail, ensure};

use crate::tools::harness;

const EXPERIMENT: &str = "examples/external/experiment.toml";
const LABEL: &str = "python-rrt";

pub fn run(root: &Path) -> anyhow::Result<()> {
    let scratch = crate::tools::target_dir(root)?.join("xtask/external-check");
    let _ = std::fs::remove_dir_all(&scratch);
    let (two, one) = (scratch.join("threads-2"), scratch.join("threads-1"));
    for (dir, threads) in [(&two, "2"), (&one, "1")] {
        let dir = dir.to_string_lossy();
        let args = ["run", "--quiet", "--experiment", EXPERIMENT, "--out", &dir];
        harness(root, &[&args[..], &["--threads", threads]].concat())?;
    }
    harness(root, &["report", &two.to_string_lossy()])?;
    let rows = crate::tools::read_rows(&two.join("trials.csv"))?;
    check_rows(&rows)?;
    check_budget(root, &scratch.join("budget"))?;
    ensure!(
        crate::tools::without_timing(&two.join("trials.csv"))?
            == crate::tools::without_timing(&one.join("trials.csv"))?,
        "the rerun on one thread differs from the run on two (timing aside)"
    );
    let log =
        std::fs::read_to_string(two.join(format!("external-{LABEL}.log"))).unwrap_or_default();
    ensure!(log.is_empty(), "the Python planner wrote to stderr:\n{log}");
    println!(
        "external-check: {} trials of {LABEL} over the pipe, reported in {}",
        rows.iter().filter(|r| r["planner"] == LABEL).count(),
        two.display()
    );
    Ok(())
}

type Row = BTreeMap<String, String>;

fn check_rows(rows: &[Row]) -> anyhow::Result<()> {
    for scenario in ["forest-12", "paper-figure", "walled-goal"] {
        let ours: Vec<&Row> = rows
            .iter()
            .filter(|r| r["planner"] == LABEL && r["scenario"] == scenario)
            .collect();
        ensure!(!ours.is_empty(), "{LABEL} has no trials on {scenario}");
        let solved: Vec<&&Row> = ours.iter().filter(|r| r["status"] == "solved").collect();
        if let Some(bad) = solved.iter().find(|r| r["valid"] != "true") {
            bail!(
                "{LABEL} trial {} on {scenario}: the judge rejects its path",
                bad["trial"]
            );
        }
        if let Some(odd) = ours.iter().find(|r| {
            r["status"] == "failed" && !["budget", "timeout"].contains(&r["failure"].as_str())
        }) {
            bail!(
                "{LABEL} trial {} on {scenario} failed: {}",
                odd["trial"],
                odd["failure"]
            );
        }
        let share = solved.len() as f64 / ours.len() as f64;
        let expected = if scenario == "walled-goal" { 0.0 } else { 0.9 };
        ensure!(
            if expected == 0.0 {
                share == 0.0
            } else {
                share >= expected
            },
            "{LABEL} solved {} of {} trials on {scenario}",
            solved.len(),
            ours.len()
        );
    }
    Ok(())
}

/// Checks a shared budget reaches the Python planner: with `--budget-collision-checks`, on the
/// walled map (no path, so every trial runs to a limit) each of its trials stops at exactly that
/// many checks with `stopped_by` `collision_checks`, and no trial anywhere passes it.
fn check_budget(root: &Path, dir: &Path) -> anyhow::Result<()> {
    const CHECKS: u64 = 40;
    let out = dir.to_string_lossy();
    let checks = CHECKS.to_string();
    let args = ["run", "--quiet", "--experiment", EXPERIMENT, "--out", &out];
    harness(
        root,
        &[&args[..], &["--budget-collision-checks", &checks]].concat(),
    )?;
    let rows = crate::tools::read_rows(&dir.join("trials.csv"))?;
    let ours: Vec<&Row> = rows.iter().filter(|r| r["planner"] == LABEL).collect();
    ensure!(!ours.is_empty(), "{LABEL} has no trials under the budget");
    for r in &ours {
        let used: u64 = r["collision_checks"].parse().context("collision_checks")?;
        ensure!(
            used <= CHECKS,
            "{LABEL} trial {} on {} made {used} checks under a budget of {CHECKS}",
            r["trial"],
            r["scenario"]
        );
        if r["scenario"] == "walled-goal" {
            ensure!(
                used == CHECKS && r["stopped_by"] == "collision_checks",
                "{LABEL} trial {} on walled-goal: {used} checks, stopped by {:?}",
                r["trial"],
                r["stopped_by"]
            );
        }
    }
    Ok(())
}
