//! `cargo xtask bench-trials --suite maps [--movingai DIR]`: `scenarios/maps.toml` (generated
//! families) and, with a folder of Moving AI maps, selected problems of each, into
//! `results/maps/`.
//!
//! Design choice: the Moving AI part is not in `scenarios/maps.toml`, whose maps must run on a
//! fresh clone; the xtask writes a derived experiment (`target/xtask/maps.toml`: the file's text
//! with the `.scen` selections prepended and their planners appended) and runs that. The map
//! files the run copies beside its scenario copies are test data this repository may not ship:
//! `.gitignore` keeps them out of `results/maps/scenarios/`.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context, bail};

use crate::tools::{harness, workspace_root};

/// The problems taken from each shared `.scen` file: its name and the selection table's keys.
/// Spread over difficulty where the file is short (a problem per bucket), a run of 8 problems of
/// middle length where it is long.
const SELECTIONS: [(&str, &str); 6] = [
    ("arena.map.scen", "per_bucket = 1"),
    ("den312d.map.scen", "first = 160, count = 8"),
    ("lak303d.map.scen", "first = 500, count = 8"),
    ("Denver_1_256.map.scen", "first = 400, count = 8"),
    ("32room_004.map.scen", "first = 900, count = 8"),
    ("maze-32-32-2-random-1.scen", "first = 0, count = 8"),
];

/// Runs the suite into `out`, with the Moving AI problems when `movingai` names their folder.
pub fn run(trials: Option<&str>, out: &str, movingai: Option<&str>) -> anyhow::Result<()> {
    let root = workspace_root();
    let experiment = match movingai {
        None => "scenarios/maps.toml".to_string(),
        Some(dir) => derived_experiment(&root, Path::new(dir))?,
    };
    // No step-through pages: the report draws about 20 series × 11 planners, many on Moving AI
    // maps whose traces (visibility graphs, RRT* on 512² grids) run to megabytes each; the
    // smaller suites keep theirs, and `harness replay --html` writes any trial's.
    let mut args = vec![
        "run",
        "--experiment",
        &experiment,
        "--out",
        out,
        "--force",
        "--no-views",
    ];
    if let Some(n) = trials {
        args.extend(["--trials", n]);
    }
    println!(
        "Maps experiment ({}): {} trials per map -> {out}/",
        movingai.map_or("generated families".to_string(), |d| format!(
            "families and {d}"
        )),
        trials.unwrap_or("the file's 20")
    );
    harness(&root, &args)?;
    harness(&root, &["report", out])?;
    println!("\nResults:\n  {out}/README.md  (the report: sweeps, series, statistics, charts)");
    println!("  {out}/trials.csv, summary.csv, comparisons.csv");
    Ok(())
}

/// Writes `target/xtask/maps.toml`: the suite with the Moving AI selections of `dir`.
fn derived_experiment(root: &Path, dir: &Path) -> anyhow::Result<String> {
    let dir = dir
        .canonicalize()
        .with_context(|| format!("--movingai {}: no such folder", dir.display()))?;
    let mut entries = Vec::new();
    for (file, selection) in SELECTIONS {
        let path = dir.join(file);
        if !path.is_file() {
            bail!("--movingai {}: no {file} there", dir.display());
        }
        let path = path
            .to_str()
            .context("the Moving AI folder's path is not UTF-8")?;
        entries.push((format!("{path:?}"), selection));
    }
    let base = std::fs::read_to_string(root.join("scenarios/maps.toml"))?;
    let mut text =
        String::from("# Derived by `cargo xtask bench-trials --suite maps --movingai`.\n");
    writeln!(text, "scenarios = [")?;
    for (path, selection) in &entries {
        writeln!(text, "    {{ scen = {path}, {selection} }},")?;
    }
    writeln!(text, "]\n\n{base}")?;
    let listed: Vec<&str> = entries.iter().map(|(p, _)| p.as_str()).collect();
    let listed = listed.join(", ");
    writeln!(
        text,
        "\n[[planners]]\nid = \"grid-astar\"\nscenarios = [{listed}]"
    )?;
    writeln!(
        text,
        "\n[[planners]]\nid = \"dccppa\"\nlabel = \"dccppa budget=2000\"\nmax_samples = 2000\n\
         scenarios = [{listed}]"
    )?;
    let target = crate::tools::target_dir(root)?.join("xtask");
    std::fs::create_dir_all(&target)?;
    let file = target.join("maps.toml");
    std::fs::write(&file, text)?;
    Ok(file.to_string_lossy().into_owned())
}
