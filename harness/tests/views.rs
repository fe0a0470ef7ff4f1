//! The step-through pages a run writes for its report (`views/`): one per pair the report draws,
//! its counts those of the pair's trial-0 row in `trials.csv`, linked from the report; shards
//! merge to the whole run's pages byte for byte; `--no-views` writes none and clears old ones.

mod common;

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

use common::{check, flag_run, harness, scenario, scratch};

const PLANNERS: &str = "rrt,prm,dccppa,visibility";

/// A run of [`PLANNERS`] on forest-12 and paper-figure, 5 trials, into `out`.
fn run(out: &Path) -> Command {
    let mut c = flag_run("forest-12", PLANNERS, 5, 7, out);
    c.arg("--scenario").arg(scenario("paper-figure"));
    c
}

/// Trial 0's row of every pair, by (scenario, planner).
fn first_rows(dir: &Path) -> BTreeMap<(String, String), BTreeMap<String, String>> {
    let mut reader = csv::Reader::from_path(dir.join("trials.csv")).unwrap();
    let header = reader.headers().unwrap().clone();
    reader
        .records()
        .map(|r| r.unwrap())
        .filter(|r| &r[2] == "0")
        .map(|r| {
            let row: BTreeMap<String, String> = header
                .iter()
                .zip(r.iter())
                .map(|(h, v)| (h.to_string(), v.to_string()))
                .collect();
            ((r[0].to_string(), r[1].to_string()), row)
        })
        .collect()
}

/// The trial document embedded in a page.
fn document(page: &str) -> serde_json::Value {
    harness::replay_view::embedded_document(page).expect("the page embeds its trial as JSON")
}

fn report(dir: &Path) -> String {
    check(harness().arg("report").arg(dir).output().unwrap());
    std::fs::read_to_string(dir.join("README.md")).unwrap()
}

#[test]
fn every_drawn_pair_gets_a_page_with_its_rows_counts_linked_from_the_report() {
    let dir = scratch("views");
    check(run(&dir).output().unwrap());
    let rows = first_rows(&dir);
    assert_eq!(rows.len(), 8);
    let readme = report(&dir);
    for ((scenario, planner), row) in &rows {
        let file = format!("views/{scenario}--{planner}.html");
        let page = std::fs::read_to_string(dir.join(&file)).unwrap();
        let doc = document(&page);
        for name in ["samples", "vertices", "edges", "collision_checks"] {
            assert_eq!(
                doc["row"][name].as_str(),
                Some(row[name].as_str()),
                "{file}: {name}"
            );
        }
        let events = harness::replay_view::events_of(&doc);
        let samples = events.iter().filter(|e| e["event"] == "sample").count();
        assert_eq!(samples.to_string(), row["samples"], "{file}");
        let link = format!("[{planner}]({file}) ({} events)", events.len());
        assert!(readme.contains(&link), "the report lacks {link}");
    }
}

#[test]
fn shards_merge_to_the_whole_runs_pages_and_no_views_writes_none() {
    let dir = scratch("views-shards");
    let whole = dir.join("whole");
    check(run(&whole).output().unwrap());
    for k in 1..=2 {
        let shard = dir.join(format!("shard{k}"));
        check(
            run(&shard)
                .args(["--shard", &format!("{k}/2")])
                .output()
                .unwrap(),
        );
    }
    let merged = dir.join("merged");
    check(
        harness()
            .arg("merge")
            .args([dir.join("shard1"), dir.join("shard2")])
            .arg("--out")
            .arg(&merged)
            .output()
            .unwrap(),
    );
    let pages = |d: &Path| -> BTreeMap<String, Vec<u8>> {
        std::fs::read_dir(d.join("views"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .map(|p| {
                let name = p.file_name().unwrap().to_string_lossy().into_owned();
                (name, std::fs::read(&p).unwrap())
            })
            .collect()
    };
    let (of_whole, of_merged) = (pages(&whole), pages(&merged));
    assert_eq!(of_whole.len(), 8);
    assert!(
        of_whole == of_merged,
        "the merged pages differ from the whole run's"
    );

    // Run again into the whole run's directory without views: the old pages go.
    check(
        run(&whole)
            .args(["--force", "--no-views"])
            .output()
            .unwrap(),
    );
    assert!(!whole.join("views").exists());
    assert!(report(&whole).contains("No step-through views were written for this run"));
}
