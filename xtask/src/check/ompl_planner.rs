//! `cargo xtask ompl-planner` builds `examples/ompl-planner/` (OMPL's planners over the
//! external-planner pipe) against Debian's `libompl-dev`. `cargo xtask ompl-planner-check` runs
//! it through the harness as contestants.
//!
//! The check holds the adapter to what a user relies on:
//! - every request gets a reply: no trial fails as a protocol fault;
//! - each of the anytime suite's OMPL planners solves forest-12 in at least one of its seeds
//!   with a path our judge accepts;
//! - RRTConnect, which stops at its first solution, writes the same rows on a rerun (timing
//!   aside), since each trial runs in a child seeded from the request;
//! - an unknown planner or parameter fails its trial, naming it.
//!
//! Design choice: the build uses `pkg-config --cflags ompl` for the include paths but links
//! `-lompl` alone. Debian's `ompl.pc` names boost's development links, which `libompl-dev` does
//! not install, while the shared library carries its own dependencies.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, bail, ensure};

use crate::tools::{harness, run, without_timing};

const SOURCE: &str = "examples/ompl-planner/ompl_planner.cpp";
const PACKAGES: [&str; 4] = ["libompl-dev", "nlohmann-json3-dev", "pkg-config", "g++"];
/// The OMPL planners of the anytime suite, each run on forest-12 by the check.
const PLANNERS: [&str; 6] = [
    "RRTConnect",
    "RRTstar",
    "InformedRRTstar",
    "BITstar",
    "FMT",
    "PRMstar",
];

/// Builds the adapter (installing its packages with apt when they are missing) and prints the
/// binary's path as the last line.
pub fn build_and_print(root: &Path) -> anyhow::Result<()> {
    let binary = build(root)?;
    println!("{}", binary.display());
    Ok(())
}

fn build(root: &Path) -> anyhow::Result<PathBuf> {
    install()?;
    let out = crate::tools::target_dir(root)?.join("xtask/ompl-planner");
    std::fs::create_dir_all(&out)?;
    let binary = out.join("ompl-planner");
    let cflags = crate::tools::command_output("pkg-config", &["--cflags", "ompl"])
        .context("pkg-config --cflags ompl gave nothing: is libompl-dev installed?")?;
    let mut compile = Command::new("g++");
    compile
        .args(["-O2", "-std=c++17", "-Wall", "-o"])
        .arg(&binary)
        .arg(root.join(SOURCE))
        .args(
            cflags
                .split_whitespace()
                .filter(|f| !f.starts_with("-std=")),
        )
        .args(["-lompl", "-lpthread"]);
    run(&mut compile, "g++ ompl_planner.cpp")?;
    Ok(binary)
}

/// Installs the packages when OMPL's or nlohmann's headers or the compiler are missing.
fn install() -> anyhow::Result<()> {
    let headers = [
        "/usr/include/ompl-1.5/ompl/base/Planner.h",
        "/usr/include/nlohmann/json.hpp",
    ];
    let have = headers.iter().all(|h| Path::new(h).is_file())
        && crate::tools::found("g++")
        && crate::tools::found("pkg-config");
    if have {
        Ok(())
    } else {
        crate::tools::apt_install(&PACKAGES)
    }
}

type Row = BTreeMap<String, String>;

pub fn check(root: &Path) -> anyhow::Result<()> {
    let binary = build(root)?;
    let scratch = crate::tools::target_dir(root)?.join("xtask/ompl-planner-check");
    let _ = std::fs::remove_dir_all(&scratch);
    std::fs::create_dir_all(&scratch)?;
    let experiment = write_experiment(root, &scratch, &binary)?;
    let (first, again) = (scratch.join("run"), scratch.join("rerun"));
    for dir in [&first, &again] {
        let dir = dir.to_string_lossy();
        let exp = experiment.to_string_lossy();
        harness(
            root,
            &[
                "run",
                "--quiet",
                "--no-views",
                "--experiment",
                &exp,
                "--out",
                &dir,
            ],
        )?;
    }
    let rows = crate::tools::read_rows(&first.join("trials.csv"))?;
    check_rows(&rows)?;
    let rrt_connect = |dir: &Path| -> anyhow::Result<Vec<String>> {
        let text = without_timing(&dir.join("trials.csv"))?;
        Ok(text
            .lines()
            .filter(|l| l.contains("ompl RRTConnect"))
            .map(str::to_string)
            .collect())
    };
    ensure!(
        rrt_connect(&first)? == rrt_connect(&again)?,
        "OMPL's RRTConnect wrote different rows on a rerun (timing aside)"
    );
    println!(
        "ompl-planner-check: {} OMPL trials over the pipe, judged, in {}",
        rows.iter()
            .filter(|r| r["planner"].starts_with("ompl"))
            .count(),
        first.display()
    );
    Ok(())
}

/// forest-12 with every planner of [`PLANNERS`] (5 seeds, 1 s each), and one trial each of an
/// unknown planner and an unknown parameter.
fn write_experiment(root: &Path, dir: &Path, binary: &Path) -> anyhow::Result<PathBuf> {
    let forest = root.join("scenarios/forest-12.toml");
    let mut text = format!(
        "name = \"ompl-planner-check\"\nseed = 11\ntrials = 5\ntime_limit_ms = 1000\n\
         scenarios = [{:?}]\n",
        forest.to_string_lossy()
    );
    let command = format!("[{:?}]", binary.to_string_lossy());
    let mut entry = |label: &str, params: &str| {
        text += &format!(
            "\n[[planners]]\nid = \"external\"\nlabel = \"{label}\"\ncommand = {command}\n\
             params = {{ {params} }}\n"
        );
    };
    for planner in PLANNERS {
        entry(
            &format!("ompl {planner}"),
            &format!("planner = \"{planner}\", resolution = 0.002"),
        );
    }
    entry("unknown planner", "planner = \"NoSuchPlanner\"");
    entry(
        "unknown parameter",
        "planner = \"RRTConnect\", no_such_param = 1",
    );
    let file = dir.join("experiment.toml");
    std::fs::write(&file, text)?;
    Ok(file)
}

fn check_rows(rows: &[Row]) -> anyhow::Result<()> {
    for planner in PLANNERS {
        let label = format!("ompl {planner}");
        let ours: Vec<&Row> = rows.iter().filter(|r| r["planner"] == label).collect();
        ensure!(!ours.is_empty(), "{label} has no trials");
        if let Some(fault) = ours.iter().find(|r| {
            r["failure"].starts_with("external:") && !r["failure"].starts_with("external: reported")
        }) {
            bail!("{label} trial {}: {}", fault["trial"], fault["failure"]);
        }
        ensure!(
            ours.iter().any(|r| r["valid"] == "true"),
            "{label} found no path the judge accepts in {} trials",
            ours.len()
        );
    }
    for (label, said) in [
        ("unknown planner", "unknown OMPL planner NoSuchPlanner"),
        ("unknown parameter", "has no parameter no_such_param"),
    ] {
        let row = rows
            .iter()
            .find(|r| r["planner"] == label)
            .context(label.to_string())?;
        ensure!(
            row["status"] == "failed" && row["failure"].contains(said),
            "{label}: {:?}, expected a failure saying {said:?}",
            row["failure"]
        );
    }
    Ok(())
}
