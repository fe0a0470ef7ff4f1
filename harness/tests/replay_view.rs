//! `harness replay --html`: the page stands alone (nothing fetched), carries the trial's row and
//! every event of its trace, and stays small (at most 200 bytes an event, so a trial of 10⁴
//! events is under 2 MB). That it plays correctly in a browser is `cargo xtask view-check`'s.

mod common;

use std::path::Path;
use std::process::Output;

use common::{check, harness, scenario, scratch};

/// `harness replay --html PAGE` of `planner` on shipped scenario `name` with `seed`.
fn replay_html(planner: &str, seed: u32, name: &str, page: &Path) -> Output {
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
        assert_eq!(doc["row"][name].to_string(), column(name), "{name}");
    }
    let events = doc["events"].as_array().unwrap();
    let samples = events.iter().filter(|e| e["event"] == "sample").count();
    assert_eq!(samples.to_string(), column("samples"));
    assert!(events.len() >= 10_000, "{} events", events.len());
    assert!(
        page.len() <= 200 * events.len(),
        "{} bytes for {} events",
        page.len(),
        events.len()
    );
    assert!(doc["kappa"]["values"].as_array().unwrap().len() == 120 * 120);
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
