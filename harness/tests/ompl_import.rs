//! `harness import ompl` on a log written by real OMPL (`tests/fixtures/ompl/forest-12.log`):
//! every run becomes a row with OMPL's numbers, progress becomes convergence rows, the result
//! merges with our own run on the same map and reports; our own export imports back to our
//! numbers; bad input is an error naming the file and line.

mod common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use common::{check, harness, scenario, scratch};

fn fixture() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/ompl/forest-12.log")
}

fn import(logs: &[&Path], scenario_file: &Path, out: &Path) -> std::process::Output {
    let mut c = harness();
    c.args(["import", "ompl"]).args(logs);
    c.arg("--scenario").arg(scenario_file).arg("--out").arg(out);
    c.output().unwrap()
}

fn csv_rows(file: &Path) -> Vec<BTreeMap<String, String>> {
    let mut reader = csv::Reader::from_path(file).unwrap();
    let headers = reader.headers().unwrap().clone();
    reader
        .records()
        .map(|r| {
            let r = r.unwrap();
            headers
                .iter()
                .zip(r.iter())
                .map(|(h, v)| (h.to_string(), v.to_string()))
                .collect()
        })
        .collect()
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
