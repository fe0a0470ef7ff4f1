//! `harness run`, `merge` and `replay` end to end, through the real binary: outputs independent
//! of the thread count, of interruption and resumption, and of sharding; replay reproduces a row.

use std::path::{Path, PathBuf};
use std::process::{Output, Stdio};

mod common;

use common::{
    check, csv_rows, flag_run, harness, rows_written, scenario, scratch, wait_while_running,
    without_timing,
};

/// An experiment over two scenarios and four planners, written into `dir`.
fn small_experiment(dir: &Path, trials: u64) -> PathBuf {
    let text = format!(
        r#"name = "small"
seed = 99
trials = {trials}
scenarios = ["{}", "{}"]

[[planners]]
id = "dccppa-code"

[[planners]]
id = "rrt"

[[planners]]
id = "prm-code"

[[planners]]
id = "rrt"
label = "rrt-long-steps"
step = 2.0
"#,
        scenario("paper-code").display(),
        scenario("paper-figure").display()
    );
    let file = dir.join("small.toml");
    std::fs::write(&file, text).unwrap();
    file
}

fn run_into(experiment: &Path, out: &Path, extra: &[&str]) -> Output {
    check(
        harness()
            .arg("run")
            .arg("--experiment")
            .arg(experiment)
            .arg("--out")
            .arg(out)
            .args(["--paths", "--quiet"])
            .args(extra)
            .output()
            .unwrap(),
    )
}

fn assert_same_results(a: &Path, b: &Path) {
    assert_eq!(
        without_timing(&a.join("trials.csv")),
        without_timing(&b.join("trials.csv"))
    );
    for file in ["paths.csv", "figures.json"] {
        let text = |dir: &Path| std::fs::read_to_string(dir.join(file)).unwrap();
        assert!(
            text(a) == text(b),
            "{file} differs:\n{}\n{}",
            text(a),
            text(b)
        );
    }
    let copies = |dir: &Path| {
        let mut names: Vec<_> = std::fs::read_dir(dir.join("scenarios"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        names.sort();
        names
            .iter()
            .map(|p| std::fs::read(p).unwrap())
            .collect::<Vec<_>>()
    };
    assert_eq!(copies(a), copies(b), "the scenario copies differ");
}

/// `experiment` run as `n` shards into `dir/shard1`, ... and merged into `dir/merged`.
fn sharded_and_merged(experiment: &Path, dir: &Path, n: u32) -> PathBuf {
    for k in 1..=n {
        let shard = ["--shard", &format!("{k}/{n}")];
        run_into(experiment, &dir.join(format!("shard{k}")), &shard);
    }
    let merged = dir.join("merged");
    check(
        harness()
            .arg("merge")
            .args((1..=n).map(|k| dir.join(format!("shard{k}"))))
            .arg("--out")
            .arg(&merged)
            .output()
            .unwrap(),
    );
    merged
}

#[test]
fn one_and_two_threads_write_identical_files() {
    let dir = scratch("threads");
    let experiment = small_experiment(&dir, 12);
    run_into(&experiment, &dir.join("one"), &["--threads", "1"]);
    run_into(&experiment, &dir.join("two"), &["--threads", "2"]);
    assert_same_results(&dir.join("one"), &dir.join("two"));
    let rows = without_timing(&dir.join("one/trials.csv"));
    assert_eq!(rows.lines().count(), 1 + 2 * 4 * 12);
    // Sorted by scenario, planner, trial in the experiment's order.
    let second = rows.lines().nth(1).unwrap();
    assert!(second.starts_with("paper-code,dccppa-code,0,"), "{second}");
    let last = rows.lines().last().unwrap();
    assert!(
        last.starts_with("paper-figure,rrt-long-steps,11,"),
        "{last}"
    );
    assert!(
        !dir.join("one/journal.jsonl").exists(),
        "the journal is removed once the run is complete"
    );
}

/// Under a shared budget of counts, a run's rows are the same on one thread, on two, and from
/// merged shards; `meta.json` records the budget and the planners' own caps as unbounded (but
/// a cap the file sets, and the as-coded planner's counts).
/// The experiment of the budgeted tests, written into `dir`.
fn budgeted_experiment(dir: &Path) -> std::path::PathBuf {
    let text = format!(
        r#"name = "budgeted"
seed = 5
trials = 6
scenarios = ["{}", "{}"]

[budget]
collision_checks = 300
samples = 200

[[planners]]
id = "rrt-star"

[[planners]]
id = "prm"

[[planners]]
id = "dccppa"
max_iterations = 50

[[planners]]
id = "rrt-code"
"#,
        scenario("walled-goal").display(),
        scenario("paper-figure").display()
    );
    let experiment = dir.join("budgeted.toml");
    std::fs::write(&experiment, text).unwrap();
    experiment
}

#[test]
fn a_budgeted_run_is_the_same_on_any_threads_and_shards() {
    let dir = scratch("budgeted");
    let experiment = budgeted_experiment(&dir);
    run_into(&experiment, &dir.join("one"), &["--threads", "1"]);
    run_into(&experiment, &dir.join("two"), &["--threads", "2"]);
    assert_same_results(&dir.join("one"), &dir.join("two"));
    let merged = sharded_and_merged(&experiment, &dir, 2);
    assert_same_results(&dir.join("one"), &merged);

    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("one/meta.json")).unwrap()).unwrap();
    let identity = &meta["identity"];
    assert_eq!(
        identity["budget"],
        serde_json::json!({"collision_checks": 300, "samples": 200})
    );
    let params = |i: usize, name: &str| identity["planners"][i]["params"][name].clone();
    assert_eq!(params(0, "max_iterations"), serde_json::json!(i64::MAX));
    assert_eq!(params(1, "max_samples"), serde_json::json!(i64::MAX));
    assert_eq!(params(2, "max_iterations"), serde_json::json!(50));
    assert_eq!(params(3, "iterations"), serde_json::json!(1000));
    // The report says what was shared, and that a count budget keeps rows machine-free.
    check(
        harness()
            .arg("report")
            .arg(dir.join("one"))
            .output()
            .unwrap(),
    );
    let readme = std::fs::read_to_string(dir.join("one/README.md")).unwrap();
    assert!(
        readme.contains(
            "Every planner shared one budget: 200 samples, 300 collision checks per trial"
        ) && readme.contains("every row is the same on any machine"),
        "{readme}"
    );
    // On the walled map nothing solves: each stops by a shared count, dccppa and rrt-code
    // perhaps by their own iterations first.
    for row in csv_rows(&dir.join("one/trials.csv")) {
        let expected: &[&str] = match (row["scenario"].as_str(), row["planner"].as_str()) {
            ("walled-goal", "dccppa" | "rrt-code") => {
                &["iterations", "samples", "collision_checks"]
            }
            ("walled-goal", _) => &["samples", "collision_checks"],
            _ => continue,
        };
        assert!(expected.contains(&row["stopped_by"].as_str()), "{row:?}");
    }
}

/// A budgeted run killed part way and resumed gives the rows of an uninterrupted one.
#[test]
fn a_budgeted_run_killed_and_resumed_matches_an_uninterrupted_one() {
    let dir = scratch("budgeted-resume");
    let experiment = budgeted_experiment(&dir);
    let many = ["--trials", "600"];
    run_into(&experiment, &dir.join("whole"), &many);
    let cut = dir.join("cut");
    let run = |resume: bool| {
        let mut c = harness();
        c.arg("run")
            .arg("--experiment")
            .arg(&experiment)
            .arg("--out")
            .arg(&cut);
        c.args(["--paths", "--quiet"]).args(many);
        if resume {
            c.arg("--resume");
        }
        c
    };
    let mut child = run(false)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    wait_while_running(&mut child, "it could be interrupted", || {
        rows_written(&cut) >= 100
    });
    child.kill().unwrap();
    child.wait().unwrap();
    check(run(true).output().unwrap());
    assert_same_results(&dir.join("whole"), &cut);
}

#[test]
fn a_killed_run_resumed_matches_an_uninterrupted_one() {
    let dir = scratch("resume");
    let args = |out: &Path| {
        let mut c = flag_run("paper-code", "rrt-code,dccppa-code", 1500, 5, out);
        c.arg("--paths");
        c
    };
    let whole = dir.join("whole");
    check(args(&whole).output().unwrap());

    let cut = dir.join("cut");
    let mut child = args(&cut)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    wait_while_running(&mut child, "it could be interrupted", || {
        rows_written(&cut) >= 100
    });
    child.kill().unwrap(); // SIGKILL: no chance to clean up
    child.wait().unwrap();
    assert!(
        !cut.join("trials.csv").exists(),
        "an interrupted run writes no table"
    );

    // Without --resume the interrupted directory is refused, not silently restarted.
    let refused = args(&cut).output().unwrap();
    assert_eq!(refused.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("--resume"));

    let resumed = check(args(&cut).arg("--resume").output().unwrap());
    assert!(resumed.status.success());
    assert_same_results(&whole, &cut);
    assert!(!cut.join("journal.jsonl").exists());
}

#[test]
fn merged_shards_match_the_whole_run_and_gaps_are_named() {
    let dir = scratch("shards");
    let experiment = small_experiment(&dir, 7);
    run_into(&experiment, &dir.join("whole"), &[]);
    let merged = sharded_and_merged(&experiment, &dir, 3);
    assert_same_results(&dir.join("whole"), &merged);

    let gap = harness()
        .arg("merge")
        .arg(dir.join("shard1"))
        .arg(dir.join("shard3"))
        .arg("--out")
        .arg(dir.join("gap"))
        .output()
        .unwrap();
    assert_eq!(gap.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&gap.stderr);
    assert!(
        stderr.contains("missing shard 2/3 (trials 1, 4)"),
        "{stderr}"
    );

    let doubled = harness()
        .arg("merge")
        .arg(dir.join("shard1"))
        .arg(dir.join("shard1"))
        .arg(dir.join("shard2"))
        .arg("--out")
        .arg(dir.join("doubled"))
        .output()
        .unwrap();
    assert_eq!(doubled.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&doubled.stderr).contains("shard 1/3 is given twice"));
}

/// A shard whose table lost a row, or had two rows swapped, is refused with the trial named;
/// the merge writes no table.
#[test]
fn a_shard_with_a_row_lost_or_moved_is_refused_naming_it() {
    let dir = scratch("shard-rows");
    let experiment = small_experiment(&dir, 6);
    for k in 1..=2 {
        run_into(
            &experiment,
            &dir.join(format!("shard{k}")),
            &["--shard", &format!("{k}/2")],
        );
    }
    let table = dir.join("shard2/trials.csv");
    let original = std::fs::read_to_string(&table).unwrap();
    let lines: Vec<&str> = original.lines().collect();
    // Shard 2/2 holds trials 1, 3, 5 of each pair; its fourth line is trial 5 of the first pair.
    assert!(
        lines[3].starts_with("paper-code,dccppa-code,5,"),
        "{}",
        lines[3]
    );
    let merge = |out: &str| {
        harness()
            .arg("merge")
            .arg(dir.join("shard1"))
            .arg(dir.join("shard2"))
            .arg("--out")
            .arg(dir.join(out))
            .output()
            .unwrap()
    };
    let refused = |out: &str, expected: &str| {
        let result = merge(out);
        assert_eq!(result.status.code(), Some(1));
        let stderr = String::from_utf8_lossy(&result.stderr);
        assert!(stderr.contains(expected), "{stderr}");
        assert!(!dir.join(out).join("trials.csv").exists(), "{out}");
    };

    let mut lost = lines.clone();
    lost.remove(3);
    std::fs::write(&table, lost.join("\n") + "\n").unwrap();
    refused(
        "lost",
        "the shards hold 47 of 48 trial rows; missing trials 5",
    );

    let mut swapped = lines.clone();
    swapped.swap(2, 3);
    std::fs::write(&table, swapped.join("\n") + "\n").unwrap();
    refused(
        "swapped",
        "shard2/trials.csv: row 4 is out of the run's order",
    );

    std::fs::write(&table, original).unwrap();
    check(merge("restored"));
}

#[test]
fn replay_reproduces_a_row_and_its_path() {
    let dir = scratch("replay");
    let experiment = small_experiment(&dir, 4);
    let out = dir.join("run");
    run_into(&experiment, &out, &[]);
    let mut reader = csv::Reader::from_path(out.join("trials.csv")).unwrap();
    let headers = reader.headers().unwrap().clone();
    let row = reader
        .records()
        .map(|r| r.unwrap())
        .find(|r| &r[0] == "paper-figure" && &r[1] == "rrt-long-steps" && &r[2] == "3")
        .unwrap();
    let replay = check(
        harness()
            .arg("replay")
            .arg("--scenario")
            .arg(scenario("paper-figure"))
            .args([
                "--planner",
                "rrt",
                "--param",
                "step=2.0",
                "--trial",
                "3",
                "--seed",
                &row[3],
            ])
            .output()
            .unwrap(),
    );
    let text = String::from_utf8(replay.stdout).unwrap();
    let (row_part, path_part) = text.split_once("\n\n").unwrap();
    let mut replayed = csv::Reader::from_reader(row_part.as_bytes());
    let again = replayed.records().next().unwrap().unwrap();
    for (i, name) in headers.iter().enumerate() {
        if !["planner", "cpu_us", "wall_us"].contains(&name) {
            assert_eq!(&row[i], &again[i], "column {name}");
        }
    }
    // The path equals this trial's rows of paths.csv (planner column aside).
    let paths = std::fs::read_to_string(out.join("paths.csv")).unwrap();
    let expected: Vec<String> = paths
        .lines()
        .filter(|l| l.starts_with("paper-figure,rrt-long-steps,3,"))
        .map(|l| l.replacen("rrt-long-steps", "rrt", 1))
        .collect();
    let got: Vec<&str> = path_part.lines().skip(1).collect();
    assert!(!expected.is_empty());
    assert_eq!(got, expected);
}

#[test]
fn a_different_experiment_is_refused_without_force() {
    let dir = scratch("force");
    let experiment = small_experiment(&dir, 2);
    let out = dir.join("run");
    run_into(&experiment, &out, &[]);
    let other = small_experiment(&dir, 3);
    let refused = harness()
        .arg("run")
        .arg("--experiment")
        .arg(&other)
        .arg("--out")
        .arg(&out)
        .arg("--quiet")
        .output()
        .unwrap();
    assert_eq!(refused.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("different experiment"));
    assert_eq!(
        without_timing(&out.join("trials.csv")).lines().count(),
        1 + 2 * 4 * 2,
        "old results intact"
    );
    run_into(&other, &out, &["--force"]);
    assert_eq!(
        without_timing(&out.join("trials.csv")).lines().count(),
        1 + 2 * 4 * 3
    );
}

#[test]
fn a_live_run_locks_its_directory_and_a_dead_ones_lock_is_taken_over() {
    let dir = scratch("lock");
    let args = |out: &Path| flag_run("paper-code", "rrt-code", 4000, 2, out);
    let out = dir.join("run");
    let mut first = args(&out)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    wait_while_running(&mut first, "its lock could be seen", || {
        out.join(".lock").exists()
    });
    let second = args(&out).output().unwrap();
    let running = first.try_wait().unwrap().is_none();
    first.kill().unwrap();
    first.wait().unwrap();
    assert!(
        running,
        "the first run finished before the second started; make it longer"
    );
    assert_eq!(second.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&second.stderr);
    assert!(stderr.contains("in use by another harness run"), "{stderr}");

    // The killed run's lock is stale: resuming takes it over with a warning, and finishes.
    assert!(out.join(".lock").exists(), "SIGKILL leaves the lock behind");
    let resumed = check(args(&out).arg("--resume").output().unwrap());
    assert!(String::from_utf8_lossy(&resumed.stderr).contains("no longer running"));
    assert!(
        !out.join(".lock").exists(),
        "a finished run removes its lock"
    );
    assert!(out.join("trials.csv").exists());
}

/// An experiment whose planners name their own scenarios: a point planner on the paper's map
/// only, a car's planner on the car's map only, and one on both.
fn assigned_experiment(dir: &Path, trials: u64) -> PathBuf {
    let (paper, car) = (scenario("paper-code"), scenario("forest-12-dubins"));
    let text = format!(
        r#"name = "assigned"
seed = 5
trials = {trials}
scenarios = ["{paper}", "{car}"]

[[planners]]
id = "rrt"
scenarios = ["{paper}"]

[[planners]]
id = "rrt-connect-dubins"
scenarios = ["{car}"]
step = 5.0

[[planners]]
id = "prm"

[[planners]]
id = "rrt-star"
scenarios = ["{paper}"]
max_iterations = 300
"#,
        paper = paper.display(),
        car = car.display()
    );
    let file = dir.join("assigned.toml");
    std::fs::write(&file, text).unwrap();
    file
}

#[test]
fn planners_run_only_on_their_own_scenarios_and_such_shards_merge() {
    let dir = scratch("assigned");
    let experiment = assigned_experiment(&dir, 5);
    let validated = check(harness().arg("validate").arg(&experiment).output().unwrap());
    assert!(
        String::from_utf8_lossy(&validated.stdout)
            .contains("2 scenarios x 4 planners (5 pairs) x 5 trials"),
        "{}",
        String::from_utf8_lossy(&validated.stdout)
    );
    let whole = dir.join("whole");
    run_into(&experiment, &whole, &[]);
    let mut reader = csv::Reader::from_path(whole.join("trials.csv")).unwrap();
    let mut pairs = std::collections::BTreeMap::new();
    for row in reader.records() {
        let row = row.unwrap();
        *pairs
            .entry((row[0].to_string(), row[1].to_string()))
            .or_insert(0) += 1;
    }
    let expected: std::collections::BTreeMap<(String, String), i32> = [
        ("forest-12-dubins", "prm"),
        ("forest-12-dubins", "rrt-connect-dubins"),
        ("paper-code", "prm"),
        ("paper-code", "rrt"),
        ("paper-code", "rrt-star"),
    ]
    .into_iter()
    .map(|(s, p)| ((s.to_string(), p.to_string()), 5))
    .collect();
    assert_eq!(pairs, expected);

    for k in 1..=2 {
        run_into(
            &experiment,
            &dir.join(format!("shard{k}")),
            &["--shard", &format!("{k}/2")],
        );
    }
    let merged = dir.join("merged");
    check(
        harness()
            .arg("merge")
            .args((1..=2).map(|k| dir.join(format!("shard{k}"))))
            .arg("--out")
            .arg(&merged)
            .output()
            .unwrap(),
    );
    assert_same_results(&whole, &merged);
    assert_eq!(
        without_timing(&whole.join("convergence.csv")),
        without_timing(&merged.join("convergence.csv")),
        "convergence.csv differs"
    );
    assert_traces_end_at_the_paths(&whole);

    check(harness().arg("report").arg(&whole).output().unwrap());
    let summary = std::fs::read_to_string(whole.join("summary.csv")).unwrap();
    assert!(summary.contains("paper-code,rrt,"));
    assert!(
        !summary.contains("forest-12-dubins,rrt,"),
        "a pair that never ran is summarized"
    );
    assert!(!summary.contains("paper-code,rrt-connect-dubins,"));
}

/// Every solved trial has its progress in `dir/convergence.csv` and no failed one does: its
/// cost falls strictly while its iterations, checks and samples never fall, and it ends at the
/// length of the path its `trials.csv` row reports (to rounding); a planner that stops at its
/// first solution has that one row.
fn assert_traces_end_at_the_paths(dir: &Path) {
    let mut lengths = std::collections::BTreeMap::new();
    let mut trials = csv::Reader::from_path(dir.join("trials.csv")).unwrap();
    for row in trials.records().map(Result::unwrap) {
        if &row[4] == "solved" {
            lengths.insert(
                (row[0].to_string(), row[1].to_string(), row[2].to_string()),
                row[9].to_string(),
            );
        }
    }
    type Progress = (u64, f64, u64, u64);
    let mut traces: std::collections::BTreeMap<_, Vec<Progress>> = Default::default();
    let mut reader = csv::Reader::from_path(dir.join("convergence.csv")).unwrap();
    for row in reader.records().map(Result::unwrap) {
        let number = |i: usize| row[i].parse::<u64>().unwrap();
        traces
            .entry((row[0].to_string(), row[1].to_string(), row[2].to_string()))
            .or_default()
            .push((number(3), row[4].parse().unwrap(), number(6), number(7)));
    }
    assert_eq!(
        traces.keys().collect::<Vec<_>>(),
        lengths.keys().collect::<Vec<_>>(),
        "the trials with progress are the solved ones"
    );
    for (key, trace) in &traces {
        let rises = |w: &[Progress]| w[0].0 < w[1].0 && w[0].2 <= w[1].2 && w[0].3 <= w[1].3;
        assert!(
            trace.windows(2).all(|w| rises(w) && w[0].1 > w[1].1),
            "{key:?}: {trace:?}"
        );
        if key.1 != "rrt-star" {
            assert_eq!(trace.len(), 1, "{key:?} stops at its first solution");
        }
        // The planner sums its edges' lengths, the row its path's segments: equal to rounding.
        let length: f64 = lengths[key].parse().unwrap();
        assert!(
            (trace.last().unwrap().1 - length).abs() <= 1e-9 * length,
            "{key:?}"
        );
    }
}

/// `--report` takes the sections an experiment file may name, each once, and says what is wrong
/// otherwise, with the usage exit code.
#[test]
fn report_sections_on_the_command_line_are_checked() {
    let out = scratch("report-flag");
    for (sections, message) in [
        ("papers", "unknown report section \"papers\""),
        ("paper,paper", "the section \"paper\" is named twice"),
    ] {
        let refused = flag_run("paper-code", "rrt", 1, 1, &out)
            .args(["--report", sections])
            .output()
            .unwrap();
        assert_eq!(refused.status.code(), Some(2), "{sections}");
        assert!(
            String::from_utf8_lossy(&refused.stderr).contains(message),
            "{sections}"
        );
    }
}

/// A failed trial has no path, whatever poses its planner left behind: DCCPPA out of samples
/// stops where it stands, and its row once read `path_nodes = 1, path_length = 0.0`.
#[test]
fn a_failed_trials_path_columns_are_empty_and_its_metrics_say_whom_they_cover() {
    let dir = scratch("failed-path-columns");
    let experiment = dir.join("starved.toml");
    std::fs::write(
        &experiment,
        format!(
            "name = \"starved\"\nseed = 5\ntrials = 6\nscenarios = [\"{}\"]\n\n\
             [[planners]]\nid = \"dccppa\"\nmax_samples = 40\n\n[[planners]]\nid = \"rrt\"\n",
            scenario("paper-figure").display()
        ),
    )
    .unwrap();
    let out = dir.join("out");
    run_into(&experiment, &out, &[]);
    check(harness().arg("report").arg(&out).output().unwrap());
    let rows = csv_rows(&out.join("trials.csv"));
    let failed: Vec<_> = rows.iter().filter(|r| r["status"] == "failed").collect();
    assert!(!failed.is_empty(), "no trial ran out of samples");
    let path_columns = [
        "path_nodes",
        "path_length",
        "min_clearance",
        "max_turn_deg",
        "max_curvature",
        "paper_kappa_max",
        "objective_j",
        "path_length_simplified",
        "length_ratio",
        "arrival_time",
        "arrival_ratio",
    ];
    for row in &failed {
        for column in path_columns {
            assert_eq!(row[column], "", "trial {}: {column}", row["trial"]);
        }
        assert_eq!(row["valid"], "false");
    }
    let paths = csv_rows(&out.join("paths.csv"));
    for row in &failed {
        assert!(
            !paths
                .iter()
                .any(|p| p["planner"] == row["planner"] && p["trial"] == row["trial"]),
            "paths.csv has points of failed trial {}",
            row["trial"]
        );
    }
    let summary = csv_rows(&out.join("summary.csv"));
    let over = |metric: &str| {
        summary
            .iter()
            .find(|r| r["planner"] == "dccppa" && r["metric"] == metric)
            .map(|r| (r["over"].clone(), r["n"].clone()))
            .unwrap()
    };
    let valid = rows
        .iter()
        .filter(|r| r["planner"] == "dccppa" && r["valid"] == "true")
        .count();
    assert_eq!(
        over("path_length"),
        ("valid_paths".into(), valid.to_string())
    );
    assert_eq!(over("cpu_us"), ("all_trials".into(), "6".into()));
    assert_eq!(over("success_rate"), ("all_trials_rate".into(), "6".into()));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `--quiet` hides the progress bar, not the closing summary (docs/cli.md).
#[test]
fn quiet_keeps_the_closing_summary() {
    let dir = scratch("quiet-summary");
    let out = check(flag_run("paper-code", "rrt", 2, 1, &dir).output().unwrap());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("2 trials (2 run now, 0 resumed) in "),
        "{stderr}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
