//! `harness replay --html`: the page stands alone (nothing fetched), carries the trial's row and
//! every event of its trace, and stays small (at most 200 bytes an event, so a trial of 10⁴
//! events is under 2 MB). That it plays correctly in a browser is `cargo xtask view-check`'s.

mod common;

use std::path::Path;
use std::process::Output;

use common::{check, harness, scenario, scratch};

/// `harness replay --html PAGE` of `planner` on shipped scenario `name` with `seed`.
fn replay_html(planner: &str, seed: u64, name: &str, page: &Path) -> Output {
    harness()
        .args([
            "replay",
            "--planner",
            planner,
            "--seed",
            &seed.to_string(),
            "--scenario",
        ])
        .arg(scenario(name))
        .arg("--html")
        .arg(page)
        .output()
        .unwrap()
}

/// The trial document embedded in a page.
fn document(page: &str) -> serde_json::Value {
    harness::replay_view::embedded_document(page).expect("the page embeds its trial as JSON")
}

/// A seed above 2^53, which a JavaScript number would round (to 15824617304438903000).
const WIDE_SEED: u64 = 15_824_617_304_438_902_051;

#[test]
fn a_seed_above_2_53_is_shown_and_kept_exactly() {
    let dir = scratch("replay-view-seed");
    let page_file = dir.join("rrt.html");
    let out = check(replay_html("rrt", WIDE_SEED, "forest-12", &page_file));
    let printed = String::from_utf8_lossy(&out.stdout);
    let mut lines = printed.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    let seed = row[header.iter().position(|h| *h == "seed").unwrap()];
    assert_eq!(seed, WIDE_SEED.to_string());
    let page = std::fs::read_to_string(&page_file).unwrap();
    // The heading is the page's text as written, not computed by its script from a number.
    let heading = &page[page.find(r#"<h1 id="title">"#).unwrap()..];
    let heading = &heading[..heading.find("</h1>").unwrap()];
    assert!(
        heading.contains(&format!("(seed {seed})")),
        "the heading {heading:?} does not show seed {seed}"
    );
    let doc = document(&page);
    assert_eq!(doc["seed"].as_str(), Some(seed));
    for name in ["trial", "seed"] {
        assert!(doc[name].is_string(), "{name} is not held exactly");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_page_stands_alone_with_the_rows_counts_and_every_event() {
    let dir = scratch("replay-view");
    let page_file = dir.join("dccppa.html");
    let out = check(replay_html("dccppa", 3, "paper-figure", &page_file));
    let printed = String::from_utf8_lossy(&out.stdout);
    let mut lines = printed.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    let column = |name: &str| row[header.iter().position(|h| *h == name).unwrap()];

    let page = std::fs::read_to_string(&page_file).unwrap();
    for outside in ["http://", "https://", "<link", " src="] {
        assert!(
            !page.contains(outside),
            "the page refers outside itself: {outside}"
        );
    }
    let doc = document(&page);
    for name in ["samples", "vertices", "edges", "collision_checks"] {
        assert_eq!(doc["row"][name].as_str(), Some(column(name)), "{name}");
    }
    let events = harness::replay_view::events_of(&doc);
    let samples = events.iter().filter(|e| e["event"] == "sample").count();
    assert_eq!(samples.to_string(), column("samples"));
    assert!(events.len() >= 10_000, "{} events", events.len());
    assert!(
        page.len() <= 200 * events.len(),
        "{} bytes for {} events",
        page.len(),
        events.len()
    );
    assert_eq!(
        doc["kappa"]["levels"].as_str().unwrap().chars().count(),
        120 * 120
    );
}

#[test]
fn a_rejected_path_is_named_on_its_page() {
    // The paper's PRM code never checks its edges: on paper-figure, seed 1, its path crosses a
    // circle (the row says solved, not valid).
    let dir = scratch("replay-view-rejected");
    let page_file = dir.join("prm-code.html");
    check(
        harness()
            .args([
                "replay",
                "--planner",
                "prm-code",
                "--seed",
                "1",
                "--scenario",
            ])
            .arg(scenario("paper-figure"))
            .arg("--html")
            .arg(&page_file)
            .output()
            .unwrap(),
    );
    let doc = document(&std::fs::read_to_string(&page_file).unwrap());
    assert_eq!(doc["row"]["status"], "solved");
    assert_eq!(doc["row"]["valid"], false);
    assert_eq!(doc["verdict"]["message"], "segment 2 touches obstacle 2");
    assert_eq!(doc["verdict"]["segment"], 2);
}

/// The shipped crossing's two disks (hand-made): centres (5, 1) rising and (7, 9) falling at
/// speed 1, radius 1.
fn crossing_disks(t: f64) -> [(f64, f64); 2] {
    [(5.0, 1.0 + t), (7.0, 9.0 - t)]
}

#[test]
fn a_page_on_a_moving_map_carries_motion_and_times() {
    // rrt-connect plans on the map at t = 0 and drives at top speed: seed 0 is met by a disk.
    let dir = scratch("replay-view-moving");
    let page_file = dir.join("rrt-connect.html");
    check(replay_html("rrt-connect", 0, "moving-crossing", &page_file));
    let doc = document(&std::fs::read_to_string(&page_file).unwrap());
    assert_eq!(doc["problem"]["speed"], 1.0);
    let obstacles = doc["problem"]["obstacles"].as_array().unwrap();
    assert_eq!(
        obstacles[0]["motion"]["velocity"],
        serde_json::json!([0.0, 1.0])
    );
    assert_eq!(
        obstacles[1]["motion"]["velocity"],
        serde_json::json!([0.0, -1.0])
    );
    // Each leg takes its length at speed 1 (to the page's 5 decimals).
    let xy = |v: &serde_json::Value| (v[0].as_f64().unwrap(), v[1].as_f64().unwrap());
    let path: Vec<(f64, f64)> = doc["path"].as_array().unwrap().iter().map(xy).collect();
    let times: Vec<f64> = doc["times"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t.as_f64().unwrap())
        .collect();
    assert_eq!(times.len(), path.len());
    assert_eq!(times[0], 0.0);
    for i in 1..path.len() {
        let leg = (path[i].0 - path[i - 1].0).hypot(path[i].1 - path[i - 1].1);
        assert!((times[i] - times[i - 1] - leg).abs() < 3e-5, "leg {i}");
    }
    // At the judge's contact time the robot, on its path, is on a disk's boundary.
    assert_eq!(doc["row"]["valid"], false);
    let contact = doc["verdict"]["time"].as_f64().expect("a contact time");
    let i = times.partition_point(|&t| t <= contact).min(path.len() - 1);
    let u = (contact - times[i - 1]) / (times[i] - times[i - 1]);
    let robot = (
        path[i - 1].0 + u * (path[i].0 - path[i - 1].0),
        path[i - 1].1 + u * (path[i].1 - path[i - 1].1),
    );
    let gap = crossing_disks(contact)
        .iter()
        .map(|c| (robot.0 - c.0).hypot(robot.1 - c.1) - 1.0)
        .fold(f64::INFINITY, f64::min);
    assert!(gap.abs() < 1e-3, "gap {gap} at t = {contact}");
}

#[test]
fn waypoint_motion_is_given_from_where_the_map_draws_the_obstacle() {
    // A disk drawn at (5, 1) whose first waypoint is (5, 2) at t = 1: the map draws it at
    // (5, 2), where it is at t = 0, so its knots are offsets from there.
    let dir = scratch("replay-view-knots");
    let file = dir.join("knots.toml");
    std::fs::write(
        &file,
        "name = \"knots\"\nspeed = 1.0\nbounds = { min = [0, 0], max = [10, 10] }\n\
         start = [1, 5]\ngoal = [9, 5]\ngoal_tolerance = 0.25\n[[obstacles]]\n\
         type = \"circle\"\ncenter = [5, 1]\nradius = 0.5\n\
         waypoints = [[1, 5, 2], [3, 5, 6]]\n",
    )
    .unwrap();
    let page_file = dir.join("rrt-st.html");
    check(
        harness()
            .args(["replay", "--planner", "rrt-st", "--seed", "2", "--scenario"])
            .arg(&file)
            .arg("--html")
            .arg(&page_file)
            .output()
            .unwrap(),
    );
    let doc = document(&std::fs::read_to_string(&page_file).unwrap());
    assert_eq!(
        doc["problem"]["obstacles"][0]["center"],
        serde_json::json!([5.0, 2.0])
    );
    assert_eq!(
        doc["problem"]["obstacles"][0]["motion"]["knots"],
        serde_json::json!([[1.0, 0.0, 0.0], [3.0, 0.0, 4.0]])
    );
    // rrt-st places its vertices in time, from t = 0.
    let events = harness::replay_view::events_of(&doc);
    let timed: Vec<f64> = events
        .iter()
        .filter(|e| e["event"] == "vertex")
        .map(|e| e["t"].as_f64().expect("a vertex time"))
        .collect();
    assert_eq!(timed[0], 0.0);
    assert!(timed.iter().all(|&t| t >= 0.0) && timed.len() > 1);
}

#[test]
fn a_page_on_a_static_map_carries_no_time() {
    let dir = scratch("replay-view-static");
    let page_file = dir.join("rrt.html");
    check(replay_html("rrt", 1, "forest-12", &page_file));
    let doc = document(&std::fs::read_to_string(&page_file).unwrap());
    assert!(doc["problem"].get("speed").is_none() && doc["times"].is_null());
    let obstacles = doc["problem"]["obstacles"].as_array().unwrap();
    assert!(obstacles.iter().all(|o| o.get("motion").is_none()));
}
