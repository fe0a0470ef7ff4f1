//! `cargo xtask bench-trials [--suite paper|curvature|maps|moving|sensitivity]`: each suite's
//! experiment run by the harness into its results folder, with its report.
//!
//! Design choice: a suite is only the harness's command line (`run --force`, then `report`), so
//! everything it does a user can do with the harness directly.

pub mod maps;

use std::num::NonZeroU64;

use anyhow::bail;

use crate::tools::{harness, workspace_root};

/// The experiments `bench-trials` regenerates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Suite {
    /// The paper's experiment, its Table III and a statistical run.
    Paper,
    /// Forest-12 for a point robot and for a car, beside the peers.
    Curvature,
    /// Generated families and, with `--movingai`, the Moving AI maps.
    Maps,
    /// Crossing and traffic maps swept over the obstacles' speed.
    Moving,
    /// RRT, RRT-Connect and RRT* swept over step and goal bias on three maps.
    Sensitivity,
}

/// Runs `suite` with `trials` (else its own count) into `out` (else its results folder).
pub fn run(
    suite: Suite,
    trials: Option<NonZeroU64>,
    out: Option<&str>,
    movingai: Option<&str>,
) -> anyhow::Result<()> {
    if movingai.is_some() && suite != Suite::Maps {
        bail!("--movingai belongs to --suite maps");
    }
    let trials = trials.map(|n| n.to_string());
    let trials = trials.as_deref();
    match suite {
        Suite::Paper => paper(trials, out.unwrap_or("results/paper")),
        Suite::Curvature => curvature(trials, out.unwrap_or("results/curvature")),
        Suite::Maps => maps::run(trials, out.unwrap_or("results/maps"), movingai),
        Suite::Moving => moving(trials, out.unwrap_or("results/moving")),
        Suite::Sensitivity => sensitivity(trials, out.unwrap_or("results/sensitivity")),
    }
}

/// The paper's experiment: its 10 trials as in Table III into `out/table3` (with paths), a
/// statistical run of `trials` (default 1000) into `out`, and its maps with every planner on one
/// shared budget into `out/budget` (`scenarios/paper-budget.toml`), each with its report.
fn paper(trials: Option<&str>, out: &str) -> anyhow::Result<()> {
    let trials = trials.unwrap_or("1000");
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
            // Its trials 0 are the statistical run's (the same seeds): their pages are there.
            "--no-views",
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
    let budget = format!("{out}/budget");
    println!("Shared budget: scenarios/paper-budget.toml -> {budget}/");
    harness(
        &root,
        &[
            "run",
            "--experiment",
            "scenarios/paper-budget.toml",
            "--out",
            &budget,
            "--force",
        ],
    )?;
    for dir in [table3.as_str(), out, budget.as_str()] {
        harness(&root, &["report", dir])?;
    }
    println!(
        "\nResults:\n  {out}/README.md  (the report: Table III, the claim, statistics, charts)"
    );
    println!("  {out}/trials.csv, summary.csv, comparisons.csv  ({trials} trials)");
    println!("  {table3}/  (the paper's 10 trials, with paths.csv and its own report)");
    println!("  {budget}/  (every planner on one budget of collision checks)");
    println!("Each directory's meta.json records the command, seed, parameters and commit.");
    Ok(())
}

/// The curvature experiment: one run of `scenarios/curvature.toml` and its report.
fn curvature(trials: Option<&str>, out: &str) -> anyhow::Result<()> {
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
fn moving(trials: Option<&str>, out: &str) -> anyhow::Result<()> {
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

/// The sensitivity sweep: one run of `scenarios/sensitivity.toml` and its report, without
/// step-through pages (84 settings would write 84 of them).
fn sensitivity(trials: Option<&str>, out: &str) -> anyhow::Result<()> {
    run_and_report(
        ("Sensitivity sweep", "scenarios/sensitivity.toml", "20"),
        trials,
        out,
        &["--no-views"],
    )?;
    println!(
        "\nResults:\n  {out}/README.md  (the report: each verdict against step and goal bias)"
    );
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
