//! `harness import ompl` on a log written by real OMPL (`tests/fixtures/ompl/forest-12.log`):
//! every run becomes a row with OMPL's numbers, progress becomes convergence rows, the result
//! merges with our own run on the same map and reports; our own export imports back to our
//! numbers; bad input is an error naming the file and line.

mod common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use common::{check, csv_rows, harness, scenario, scratch};

fn fixture() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/ompl/forest-12.log")
}

fn import(logs: &[&Path], scenario_file: &Path, out: &Path) -> std::process::Output {
    let mut c = harness();
    c.args(["import", "ompl"]).args(logs);
    c.arg("--scenario").arg(scenario_file).arg("--out").arg(out);
    c.output().unwrap()
}

/// The log's run lines of `planner`, each split into its property values by name, read here by
/// hand from the log's text.
fn logged_runs(planner: &str) -> Vec<BTreeMap<String, String>> {
    let text = std::fs::read_to_string(fixture()).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let at = lines.iter().position(|l| *l == planner).unwrap();
    let common: usize = lines[at + 1].split(' ').next().unwrap().parse().unwrap();
    let names_at = at + 2 + common;
    let count: usize = lines[names_at].split(' ').next().unwrap().parse().unwrap();
    let names: Vec<String> = lines[names_at + 1..=names_at + count]
        .iter()
        .map(|l| l.rsplit_once(' ').unwrap().0.to_string())
        .collect();
    let runs: usize = lines[names_at + count + 1]
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    lines[names_at + count + 2..names_at + count + 2 + runs]
        .iter()
        .map(|l| {
            names
                .iter()
                .cloned()
                .zip(l.split("; ").map(str::to_string))
                .collect()
        })
        .collect()
}

#[test]
fn every_run_of_a_real_ompl_log_becomes_a_row_with_omples_numbers() {
    let dir = scratch("ompl-import");
    let out = dir.join("ompl");
    check(import(&[&fixture()], &scenario("forest-12"), &out));
    let rows = csv_rows(&out.join("trials.csv"));
    assert_eq!(rows.len(), 80);
    for (name, label) in [
        ("geometric_RRTConnect", "ompl:RRTConnect"),
        ("geometric_RRT", "ompl:RRT"),
        ("geometric_RRTstar", "ompl:RRTstar"),
        ("geometric_PRM", "ompl:PRM"),
    ] {
        let ours: Vec<_> = rows.iter().filter(|r| r["planner"] == label).collect();
        let logged = logged_runs(name);
        assert_eq!(ours.len(), logged.len(), "{label}");
        for (trial, (row, run)) in ours.iter().zip(&logged).enumerate() {
            assert_eq!(row["trial"], trial.to_string());
            assert_eq!(row["scenario"], "forest-12");
            // Status 6 is OMPL's "Exact solution" in the log's enum line.
            let exact = run["status"] == "6";
            assert_eq!(row["status"] == "solved", exact, "{label} {trial}");
            let length: f64 = run["solution length"].parse().unwrap();
            if exact {
                assert_eq!(row["path_length"].parse::<f64>().unwrap(), length);
                let segments: u64 = run["solution segments"].parse().unwrap();
                assert_eq!(row["path_nodes"], (segments + 1).to_string());
                assert_eq!(row["valid"], (run["correct solution"] == "1").to_string());
            }
            let seconds: f64 = run["time"].parse().unwrap();
            let wall: f64 = row["wall_us"].parse().unwrap();
            assert!(
                (wall - seconds * 1e6).abs() < 1e-6,
                "{wall} µs for {seconds} s"
            );
            assert_eq!(row["vertices"], run["graph states"]);
            assert_eq!(row["edges"], run["graph motions"]);
            // OMPL measures neither; the columns stay empty rather than zero.
            for empty in ["cpu_us", "samples", "collision_checks"] {
                assert_eq!(row[empty], "", "{label} {empty}");
            }
            // The optimum is computed from the scenario file, as for our own runs.
            let ratio: f64 = row["length_ratio"].parse().unwrap_or(f64::NAN);
            if exact {
                let optimum: f64 = row["optimal_length"].parse().unwrap();
                assert!((ratio - length / optimum).abs() < 1e-12);
            }
        }
    }
    // RRTstar and PRM report their best cost as progress; the others do not.
    let convergence = csv_rows(&out.join("convergence.csv"));
    let planners: std::collections::BTreeSet<&str> =
        convergence.iter().map(|r| r["planner"].as_str()).collect();
    assert_eq!(
        planners.into_iter().collect::<Vec<_>>(),
        ["ompl:PRM", "ompl:RRTstar"]
    );
    for (label, trial) in ["ompl:PRM", "ompl:RRTstar"]
        .iter()
        .flat_map(|l| (0..20).map(move |t| (l, t)))
    {
        let costs: Vec<f64> = convergence
            .iter()
            .filter(|r| r["planner"] == *label && r["trial"] == trial.to_string())
            .map(|r| r["cost"].parse().unwrap())
            .collect();
        assert!(
            costs.windows(2).all(|w| w[1] < w[0]),
            "{label} {trial}: {costs:?}"
        );
        if *label == "ompl:RRTstar" {
            assert!(!costs.is_empty(), "RRTstar trial {trial} found a solution");
        }
    }
    let meta = std::fs::read_to_string(out.join("meta.json")).unwrap();
    assert!(meta.contains("(OMPL 2.0.1)"), "{meta}");
}

#[test]
fn imported_runs_merge_with_ours_on_the_same_map_and_report_side_by_side() {
    let dir = scratch("ompl-merge");
    let imported = dir.join("ompl");
    check(import(&[&fixture()], &scenario("forest-12"), &imported));
    let ours = dir.join("ours");
    check(
        common::flag_run("forest-12", "rrt-connect,rrt", 20, 5, &ours)
            .output()
            .unwrap(),
    );
    let both = dir.join("both");
    let merged = harness()
        .arg("merge")
        .args([&ours, &imported])
        .arg("--out")
        .arg(&both)
        .output()
        .unwrap();
    check(merged);
    let rows = csv_rows(&both.join("trials.csv"));
    assert_eq!(rows.len(), 80 + 40);
    let labels: Vec<&str> = rows.iter().map(|r| r["planner"].as_str()).collect();
    assert_eq!(labels.first(), Some(&"rrt-connect"));
    assert_eq!(labels.last(), Some(&"ompl:PRM"));
    check(harness().arg("report").arg(&both).output().unwrap());
    let readme = std::fs::read_to_string(both.join("README.md")).unwrap();
    for label in [
        "| rrt-connect |",
        "| rrt |",
        "| ompl:RRTConnect |",
        "| ompl:RRTstar |",
    ] {
        assert!(readme.contains(label), "{label} in the report");
    }
    assert!(readme.contains("imported by `harness import`"));
    // The same planner twice is refused rather than silently doubled.
    let again = harness()
        .arg("merge")
        .args([&both, &imported])
        .arg("--out")
        .arg(dir.join("twice"))
        .output()
        .unwrap();
    assert!(!again.status.success());
    let stderr = String::from_utf8_lossy(&again.stderr);
    assert!(
        stderr.contains("\"ompl:RRTConnect\"") && stderr.contains("another `label`"),
        "{stderr}"
    );
}

#[test]
fn our_export_imports_back_to_our_numbers() {
    let dir = scratch("ompl-roundtrip");
    let ours = dir.join("ours");
    check(
        common::flag_run("forest-12", "rrt,prm", 10, 9, &ours)
            .output()
            .unwrap(),
    );
    let log = dir.join("forest-12.log");
    check(
        harness()
            .args(["export", "ompl"])
            .arg(&ours)
            .arg("--out")
            .arg(&log)
            .output()
            .unwrap(),
    );
    let back = dir.join("back");
    check(import(&[&log], &scenario("forest-12"), &back));
    let before = csv_rows(&ours.join("trials.csv"));
    let after = csv_rows(&back.join("trials.csv"));
    assert_eq!(before.len(), after.len());
    for (b, a) in before.iter().zip(&after) {
        assert_eq!(a["planner"], format!("ompl:{}", b["planner"]));
        for same in [
            "trial",
            "status",
            "valid",
            "samples",
            "collision_checks",
            "vertices",
            "edges",
        ] {
            assert_eq!(a[same], b[same], "{same}");
        }
        let number = |r: &BTreeMap<String, String>, k: &str| r[k].parse::<f64>().unwrap();
        assert_eq!(number(a, "path_length"), number(b, "path_length"));
        // Our export writes CPU time as OMPL's `time`, which OMPL means as wall-clock time.
        assert!((number(a, "wall_us") - number(b, "cpu_us")).abs() < 1e-3);
    }
}

#[test]
fn a_log_without_its_scenario_or_cut_short_is_an_error_naming_it() {
    let dir = scratch("ompl-errors");
    let wrong = import(&[&fixture()], &scenario("paper-code"), &dir.join("a"));
    assert!(!wrong.status.success());
    let stderr = String::from_utf8_lossy(&wrong.stderr);
    assert!(
        stderr.contains("experiment \"forest-12\" has no scenario"),
        "{stderr}"
    );

    let text = std::fs::read_to_string(fixture()).unwrap();
    let cut: String = text.lines().take(150).map(|l| format!("{l}\n")).collect();
    let short = dir.join("short.log");
    std::fs::write(&short, cut).unwrap();
    let out = import(&[&short], &scenario("forest-12"), &dir.join("b"));
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("short.log: ends before"), "{stderr}");

    let mut broken: Vec<&str> = text.lines().collect();
    broken[157] = "1; 2; 3; ";
    let bad = dir.join("bad.log");
    std::fs::write(&bad, broken.join("\n") + "\n").unwrap();
    let out = import(&[&bad], &scenario("forest-12"), &dir.join("c"));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("bad.log:158: a run of geometric_RRTConnect has 3 values"),
        "{stderr}"
    );
}

/// The fixture's text with `edit` applied to its lines, written to `name` in `dir`.
fn edited_fixture(dir: &Path, name: &str, edit: impl Fn(&mut Vec<String>)) -> PathBuf {
    let mut lines: Vec<String> = std::fs::read_to_string(fixture())
        .unwrap()
        .lines()
        .map(str::to_string)
        .collect();
    edit(&mut lines);
    let file = dir.join(name);
    std::fs::write(&file, lines.join("\n") + "\n").unwrap();
    file
}

fn export(dir: &Path, log: &Path) -> std::process::Output {
    harness()
        .args(["export", "ompl"])
        .arg(dir)
        .arg("--out")
        .arg(log)
        .output()
        .unwrap()
}

fn meta_of(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("meta.json")).unwrap()).unwrap()
}

#[test]
fn export_makes_its_folder_and_writes_the_limits_the_date_and_imported_times() {
    let dir = scratch("ompl-export-limits");
    let ours = dir.join("ours");
    let mut run = common::flag_run("forest-12", "rrt", 4, 9, &ours);
    check(run.args(["--time-limit-ms", "2000"]).output().unwrap());
    let log = dir.join("logs/not-yet/f.log");
    check(export(&ours, &log));
    let text = std::fs::read_to_string(&log).unwrap();
    let started = meta_of(&ours)["started"].as_str().unwrap().to_string();
    assert!(
        started.starts_with("20") && started.ends_with('Z'),
        "{started}"
    );
    for line in [
        "2 seconds per run".to_string(),
        "inf MB per run".to_string(),
        format!("Starting at {started}"),
    ] {
        assert!(text.lines().any(|l| l == line), "no line {line:?}");
    }
    // Without a time limit each planner stops at its own budget: no limit, not 0 s.
    let free = dir.join("free");
    check(
        common::flag_run("forest-12", "rrt", 2, 9, &free)
            .output()
            .unwrap(),
    );
    check(export(&free, &dir.join("free.log")));
    let text = std::fs::read_to_string(dir.join("free.log")).unwrap();
    assert!(text.lines().any(|l| l == "inf seconds per run"));

    // Imported OMPL runs merged with ours export their wall time as `time`, not NULL.
    let imported = dir.join("ompl");
    check(import(&[&fixture()], &scenario("forest-12"), &imported));
    let both = dir.join("both");
    let mut merge = harness();
    merge
        .arg("merge")
        .args([&free, &imported])
        .arg("--out")
        .arg(&both);
    check(merge.output().unwrap());
    check(export(&both, &dir.join("both.log")));
    let back = dir.join("back");
    check(import(
        &[&dir.join("both.log")],
        &scenario("forest-12"),
        &back,
    ));
    let before = csv_rows(&both.join("trials.csv"));
    let after = csv_rows(&back.join("trials.csv"));
    for (b, a) in before.iter().zip(&after) {
        let wall: f64 = a["wall_us"].parse().unwrap();
        let expected: f64 = b[if b["cpu_us"].is_empty() {
            "wall_us"
        } else {
            "cpu_us"
        }]
        .parse()
        .unwrap();
        assert!(
            (wall - expected).abs() < 1e-3,
            "{}: {wall} for {expected}",
            b["planner"]
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_log_naming_no_version_or_measuring_no_clearance_says_so() {
    let dir = scratch("ompl-unrecorded");
    // OMPL 1.5.2 (Debian's libompl-dev) writes its first line with no number.
    let old = edited_fixture(&dir, "old.log", |lines| lines[0] = "OMPL version ".into());
    let out = dir.join("old");
    check(import(&[&old], &scenario("forest-12"), &out));
    let meta = meta_of(&out);
    assert_eq!(
        meta["imported"][0].as_str().unwrap(),
        format!("{} (OMPL, version not recorded)", old.display())
    );
    // Without a clearance function OMPL writes 0 for every run: unknown, not touching.
    let rows = csv_rows(&out.join("trials.csv"));
    assert!(rows.iter().all(|r| r["min_clearance"].is_empty()));
    // Its other properties are listed as kept in the log but in no column.
    let unmapped: Vec<&str> = meta["unmapped"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    for name in ["correct solution strict", "approx goal distance"] {
        assert!(unmapped.contains(&name), "{name} not listed: {unmapped:?}");
    }
    // One run that measured a clearance makes the log's clearances real, zeros included.
    let measured = edited_fixture(&dir, "measured.log", |lines| {
        let first_run = lines.iter().position(|l| l == "20 runs").unwrap() + 1;
        // `solution clearance` is the 15th of the 23 properties.
        let mut values: Vec<String> = lines[first_run].split("; ").map(String::from).collect();
        values[14] = "1.5".into();
        lines[first_run] = values.join("; ");
    });
    let out = dir.join("measured");
    check(import(&[&measured], &scenario("forest-12"), &out));
    let rows = csv_rows(&out.join("trials.csv"));
    assert_eq!(rows[0]["min_clearance"], "1.5");
    assert_eq!(rows[1]["min_clearance"], "0.0");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn imported_planners_are_timed_by_wall_time_and_sampled_progress_is_not_unsolved() {
    let dir = scratch("ompl-report-times");
    let out = dir.join("ompl");
    check(import(&[&fixture()], &scenario("forest-12"), &out));
    check(harness().arg("report").arg(&out).output().unwrap());
    let readme = std::fs::read_to_string(out.join("README.md")).unwrap();
    let timing = &readme[readme.find("## Timing").unwrap()..];
    let row = timing
        .lines()
        .find(|l| l.starts_with("| forest-12 |"))
        .unwrap();
    assert!(!row.contains('–'), "{row}");
    assert_eq!(row.matches("*(wall)*").count(), 4, "{row}");
    assert!(
        readme.contains("µs median wall time)"),
        "no fastest by wall time"
    );
    let convergence = &readme[readme.find("## How the anytime planners converge").unwrap()..];
    let table: Vec<&str> = convergence
        .lines()
        .filter(|l| l.starts_with("| forest-12 | ompl:"))
        .collect();
    assert!(!table.is_empty());
    for line in table {
        assert!(!line.contains("unsolved"), "{line}");
    }
    assert!(convergence.contains("first sampled at iteration"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_log_of_another_problem_is_refused_naming_both_values_unless_forced() {
    let dir = scratch("ompl-other-problem");
    let text = std::fs::read_to_string(scenario("forest-12")).unwrap();
    let moved = text.replacen("start = [5.0, 5.0]", "start = [6.0, 5.0]", 1);
    assert_ne!(moved, text, "the scenario's start line changed");
    let other = dir.join("forest-12.toml");
    std::fs::write(&other, moved).unwrap();
    let refused = import(&[&fixture()], &other, &dir.join("a"));
    assert!(!refused.status.success());
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(
        stderr.contains("the log's start (5, 5) is not the scenario's (6, 5)"),
        "{stderr}"
    );
    let forced = dir.join("b");
    let mut c = harness();
    c.args(["import", "ompl"])
        .arg(fixture())
        .arg("--scenario")
        .arg(&other);
    check(c.arg("--out").arg(&forced).arg("--force").output().unwrap());
    let warnings = meta_of(&forced)["warnings"].to_string();
    assert!(warnings.contains("start (5, 5)"), "{warnings}");
    check(harness().arg("report").arg(&forced).output().unwrap());
    let readme = std::fs::read_to_string(forced.join("README.md")).unwrap();
    assert!(
        readme.contains("**Warning:** imported with --force"),
        "no warning"
    );
    // The log's own goal threshold against the scenario's tolerance.
    let loose = text.replacen("goal_tolerance = 0.5", "goal_tolerance = 1.0", 1);
    assert_ne!(loose, text);
    std::fs::write(&other, loose).unwrap();
    let stderr =
        String::from_utf8_lossy(&import(&[&fixture()], &other, &dir.join("c")).stderr).into_owned();
    assert!(
        stderr.contains("goal threshold 0.5 is not the scenario's goal_tolerance 1"),
        "{stderr}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
