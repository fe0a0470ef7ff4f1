//! The example's binary is the harness with one more planner: it lists it beside the built-in
//! ones, runs it in an experiment whose every solved path the judge accepts, replays a trial to
//! its row, and reports the run.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn own_planner(args: &[&str]) -> Output {
    let out = Command::new(env!("CARGO_BIN_EXE_own-planner"))
        .args(args)
        .output()
        .expect("the example's binary starts");
    assert!(
        out.status.success(),
        "own-planner {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn scenario(name: &str) -> String {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../scenarios/{name}.toml"));
    file.to_string_lossy().into_owned()
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn lists_its_planner_beside_every_built_in_one() {
    let text = String::from_utf8(own_planner(&["planners"]).stdout).unwrap();
    for id in ["dccppa-code", "rrt", "visibility", "one-waypoint"] {
        assert!(
            text.lines().any(|l| l.starts_with(&format!("{id} ("))),
            "{id}: {text}"
        );
    }
    assert!(text.contains("one-waypoint (standard, point)"));
    assert!(text.contains("    attempts = 1000"));
}

#[test]
fn runs_replays_and_reports_its_planner() {
    let dir = scratch("run");
    let out = dir.join("out");
    let figure = scenario("paper-figure");
    own_planner(&[
        "run",
        "--scenario",
        &figure,
        "--planner",
        "one-waypoint,rrt",
        "--trials",
        "30",
        "--seed",
        "7",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    let mut reader = csv::Reader::from_path(out.join("trials.csv")).unwrap();
    let headers = reader.headers().unwrap().clone();
    let at = |name: &str| headers.iter().position(|h| h == name).unwrap();
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    let own: Vec<&csv::StringRecord> = rows
        .iter()
        .filter(|r| &r[at("planner")] == "one-waypoint")
        .collect();
    assert_eq!(own.len(), 30);
    // The straight line is blocked on paper-figure: each solved path has one waypoint, and the
    // independent judge accepts every one.
    let solved: Vec<_> = own
        .iter()
        .filter(|r| &r[at("status")] == "solved")
        .collect();
    assert!(solved.len() >= 25, "{} of 30 solved", solved.len());
    for r in &solved {
        assert_eq!(&r[at("path_nodes")], "3");
        assert_eq!(
            &r[at("valid")],
            "true",
            "trial {} rejected",
            &r[at("trial")]
        );
    }

    // Replaying a trial from its seed reproduces its row (timing aside).
    let first = own[0];
    let replayed = own_planner(&[
        "replay",
        "--scenario",
        &figure,
        "--planner",
        "one-waypoint",
        "--seed",
        &first[at("seed")],
    ]);
    let text = String::from_utf8(replayed.stdout).unwrap();
    let row = text.lines().nth(1).expect("a header and a row");
    let cells: Vec<&str> = row.split(',').collect();
    for column in ["status", "path_nodes", "path_length", "samples", "valid"] {
        assert_eq!(cells[at(column)], &first[at(column)], "{column}");
    }

    own_planner(&["report", out.to_str().unwrap()]);
    let report = std::fs::read_to_string(out.join("README.md")).unwrap();
    assert!(report.contains("| one-waypoint | `one-waypoint` | standard | point | attempts 1000"));
    // It records its decisions through a probe, so trial 0 has a step-through page: the start
    // is its first vertex, and its sample events number the row's samples.
    let page = std::fs::read_to_string(out.join("views/paper-figure--one-waypoint.html")).unwrap();
    let document = harness::replay_view::embedded_document(&page).expect("a trial document");
    let events = harness::replay_view::events_of(&document);
    assert_eq!(
        events[0],
        serde_json::json!({"at": [1.0, 1.0], "event": "vertex", "id": 0})
    );
    let samples = events.iter().filter(|e| e["event"] == "sample").count();
    assert_eq!(samples.to_string(), own[0][at("samples")]);
    assert!(report.contains("[one-waypoint](views/paper-figure--one-waypoint.html)"));
}
