//! `harness report` end to end: a small run, then its report. Every SVG must parse as XML and
//! carry its title and one series per planner (the planner's legend entry and its colour);
//! `summary.csv` and `comparisons.csv` must hold one row per (scenario, planner, metric) and
//! per pair; a second report over the same results must be byte-identical outside timing.

mod common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use common::{check, harness, scenario, scratch};
use report::charts::{hex, planner_colour};

const PLANNERS: [&str; 4] = ["dccppa-code", "rrt-code", "dccppa", "prm"];

/// Runs the binary in `dir` and asserts it succeeded.
fn harness_in(args: &[&str], dir: &Path) {
    check(harness().args(args).current_dir(dir).output().unwrap());
}

/// Runs a 12-trial experiment on the two paper maps and reports it: the scratch directory (kept
/// while it is held) and the results folder in it.
fn reported(name: &str) -> (common::Scratch, PathBuf) {
    let dir = scratch(name);
    for name in ["paper-code", "paper-figure"] {
        std::fs::copy(scenario(name), dir.join(format!("{name}.toml"))).unwrap();
    }
    let planners = PLANNERS.join(",");
    harness_in(
        &[
            "run",
            "--scenario",
            "paper-code.toml",
            "--scenario",
            "paper-figure.toml",
            "--planner",
            &planners,
            "--trials",
            "12",
            "--seed",
            "3",
            "--out",
            "out",
            "--report",
            "paper",
            "--quiet",
        ],
        &dir,
    );
    harness_in(&["report", "out"], &dir);
    let out = dir.join("out");
    (dir, out)
}

fn texts(doc: &roxmltree::Document<'_>) -> Vec<String> {
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.text().unwrap_or_default().trim().to_string())
        .collect()
}

fn uses_colour(doc: &roxmltree::Document<'_>, colour: &str) -> bool {
    doc.descendants()
        .any(|n| n.attribute("fill") == Some(colour) || n.attribute("stroke") == Some(colour))
}

#[test]
fn every_chart_parses_and_shows_each_planner() {
    let (_scratch, out) = reported("charts");
    let mut expected: BTreeMap<String, (&str, bool)> = BTreeMap::new();
    for s in ["paper-code", "paper-figure"] {
        expected.insert(format!("scenario-{s}.svg"), ("Scenario", false));
        expected.insert(
            format!("dccppa-path-{s}.svg"),
            ("DCCPPA paths as constructed", false),
        );
        expected.insert(format!("paths-{s}.svg"), ("Paths of the first", true));
        expected.insert(format!("trials-{s}.svg"), ("Table III beside", true));
        expected.insert(format!("rates-{s}.svg"), ("Trials solved and with", true));
        expected.insert(format!("cpu-length-{s}.svg"), ("CPU time against", true));
        expected.insert(
            format!("box-reported_nodes-{s}.svg"),
            ("Reported count", true),
        );
        expected.insert(format!("box-path_length-{s}.svg"), ("Path length", true));
        expected.insert(format!("box-path_nodes-{s}.svg"), ("Path nodes", true));
        expected.insert(format!("box-cpu_us-{s}.svg"), ("CPU time of plan", true));
        expected.insert(format!("arena-{s}.svg"), ("Success and cost against", true));
    }
    let found: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".svg"))
        .collect();
    assert_eq!(found.len(), expected.len(), "{found:?}");
    for (file, (title, per_planner)) in &expected {
        let text =
            std::fs::read_to_string(out.join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        let doc =
            roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{file} is not XML: {e}"));
        assert_eq!(doc.root_element().tag_name().name(), "svg");
        let labels = texts(&doc);
        assert!(
            labels.iter().any(|t| t.starts_with(title)),
            "{file}: no title {title:?} in {labels:?}"
        );
        if *per_planner {
            for planner in PLANNERS {
                let entries = labels
                    .iter()
                    .filter(|t| t.split([' ', ':']).next() == Some(planner))
                    .count();
                assert!(entries >= 1, "{file}: no legend entry for {planner}");
                assert!(
                    uses_colour(&doc, &hex(planner_colour(planner))),
                    "{file}: nothing drawn in {planner}'s colour"
                );
            }
        }
    }
    // DCCPPA's construction chart has one panel per DCCPPA variant.
    let text = std::fs::read_to_string(out.join("dccppa-path-paper-code.svg")).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let panels: Vec<String> = texts(&doc)
        .into_iter()
        .filter(|t| t.contains(" points, "))
        .collect();
    assert_eq!(panels.len(), 2, "{panels:?}");
    assert!(panels[0].starts_with("dccppa-code:") && panels[1].starts_with("dccppa:"));
}

/// Whether `text` names the planner `label`: the label alone, or followed by what a legend or
/// panel adds (` (n = 20)`, `: 10 paths`, ` median`).
fn names_planner(text: &str, label: &str) -> bool {
    text.strip_prefix(label).is_some_and(|rest| {
        rest.is_empty()
            || [" (", ":", " median", " quartiles"]
                .iter()
                .any(|p| rest.starts_with(p))
    })
}

/// The planner labels a results folder's charts may name: its run's (from `meta.json`), or every
/// registered planner for a folder without one (`results/bench/`).
fn labels_of(dir: &Path) -> Vec<String> {
    let Ok(text) = std::fs::read_to_string(dir.join("meta.json")) else {
        return harness::registry::PLANNERS
            .iter()
            .map(|p| p.id.to_string())
            .collect();
    };
    let meta: serde_json::Value = serde_json::from_str(&text).unwrap();
    meta["identity"]["planners"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["label"].as_str().unwrap().to_string())
        .collect()
}

/// Every chart committed under `results/` draws each planner it names in that planner's colour,
/// which is a function of the label alone: one colour per label in every SVG of every folder.
#[test]
fn committed_charts_colour_every_planner_by_its_label() {
    let results = Path::new(env!("CARGO_MANIFEST_DIR")).join("../results");
    let mut checked = 0;
    for svg in walk(&results)
        .into_iter()
        .filter(|p| p.extension().is_some_and(|e| e == "svg"))
    {
        let labels = labels_of(svg.parent().unwrap());
        let text = std::fs::read_to_string(&svg).unwrap();
        let doc = roxmltree::Document::parse(&text).unwrap();
        let shown = texts(&doc);
        for label in &labels {
            if shown.iter().any(|t| names_planner(t, label)) {
                assert!(
                    uses_colour(&doc, &hex(planner_colour(label))),
                    "{}: names {label} but draws nothing in its colour",
                    svg.display()
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 100, "only {checked} (chart, planner) pairs found");
}

/// Every file under `dir`, recursively.
fn walk(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()) {
        if entry.is_dir() {
            out.extend(walk(&entry));
        } else {
            out.push(entry);
        }
    }
    out
}

#[test]
fn tables_have_every_row_and_reports_are_reproducible() {
    let (_scratch, out) = reported("tables");
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    let metrics = report::summary::METRICS.len();
    assert_eq!(summary.lines().count(), 1 + 2 * PLANNERS.len() * metrics);
    assert!(summary.starts_with(
        "scenario,planner,metric,n,mean,sd,median,q1,q3,min,max,ci_low,ci_high,ci_method,over\n"
    ));
    // Every planner solves the original code's map: its success rate row is 12 of 12.
    assert!(
        summary.contains("paper-code,prm,success_rate,12,1.0,0.0,1.0,1.0,1.0,1.0,1.0,"),
        "{summary}"
    );

    // Path metrics are over valid paths: n is each planner's count of valid paths, counted here.
    let valid = |scenario: &str, planner: &str| {
        let mut reader = csv::Reader::from_path(out.join("trials.csv")).unwrap();
        let headers = reader.headers().unwrap().clone();
        let at = |name: &str| headers.iter().position(|h| h == name).unwrap();
        let (s, p, v) = (at("scenario"), at("planner"), at("valid"));
        reader
            .records()
            .map(Result::unwrap)
            .filter(|r| &r[s] == scenario && &r[p] == planner && &r[v] == "true")
            .count()
    };
    let mut checked = 0;
    for line in summary.lines().skip(1) {
        let cells: Vec<&str> = line.split(',').collect();
        if ["path_length", "path_nodes", "min_clearance", "max_turn_deg"].contains(&cells[2]) {
            assert_eq!(
                cells[3].parse::<usize>().unwrap(),
                valid(cells[0], cells[1]),
                "{line}"
            );
            checked += 1;
        }
    }
    assert_eq!(checked, 2 * PLANNERS.len() * 4);

    let comparisons = std::fs::read_to_string(out.join("comparisons.csv")).unwrap();
    let pairs = PLANNERS.len() * (PLANNERS.len() - 1) / 2;
    // Without `simplify` no trial has a simplified length, on static maps none an arrival time,
    // and empty groups are not compared.
    let empty = ["path_length_simplified", "arrival_time", "arrival_ratio"];
    let non_rate = report::summary::METRICS
        .iter()
        .filter(|m| m.over != report::summary::Over::Rate && !empty.contains(&m.name))
        .count();
    assert_eq!(comparisons.lines().count(), 1 + 2 * pairs * non_rate);

    let report = std::fs::read_to_string(out.join("README.md")).unwrap();
    // The report opens with its answer, the paper's verdict first, resting on a named measure.
    let headings: Vec<&str> = report.lines().filter(|l| l.starts_with("## ")).collect();
    assert_eq!(headings[0], "## Answer", "{headings:?}");
    let answer = report.split("## What was run").next().unwrap();
    assert!(answer.contains("**Verdict.**") && answer.contains("rests on path nodes"));
    assert!(answer.contains("- **paper-code**: ") && answer.contains("- **paper-figure**: "));
    for heading in [
        "## The paper's Table III and ours",
        "## Does the paper's claim hold?",
        "## Summary",
        "## Charts",
    ] {
        assert!(report.contains(heading), "missing {heading}");
    }
    // Each planner's kind and steering, as meta.json records them from the registry.
    for listed in [
        "| dccppa-code | `dccppa-code` | as-coded | point |",
        "| dccppa | `dccppa` | fair | point |",
    ] {
        assert!(report.contains(listed), "missing {listed}");
    }

    // A second report over the same trials: identical, except the timing section and charts.
    let first = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    let readme = report.split("## Timing").next().unwrap().to_string();
    let charts = [
        "paths-paper-code.svg",
        "box-path_length-paper-figure.svg",
        "trials-paper-code.svg",
    ];
    let before: Vec<Vec<u8>> = charts
        .iter()
        .map(|c| std::fs::read(out.join(c)).unwrap())
        .collect();
    harness_in(&["report", "out"], out.parent().unwrap());
    assert_eq!(
        std::fs::read_to_string(out.join("summary.csv")).unwrap(),
        first
    );
    let again = std::fs::read_to_string(out.join("README.md")).unwrap();
    assert_eq!(again.split("## Timing").next().unwrap(), readme);
    for (chart, bytes) in charts.iter().zip(before) {
        assert_eq!(
            std::fs::read(out.join(chart)).unwrap(),
            bytes,
            "{chart} changed"
        );
    }
}

/// The median of `column` over the rows of `planner` in `dir/trials.csv` with a valid path,
/// computed here independently of the harness's statistics.
fn valid_median(dir: &Path, planner: &str, column: &str) -> f64 {
    let mut reader = csv::Reader::from_path(dir.join("trials.csv")).unwrap();
    let headers = reader.headers().unwrap().clone();
    let at = |name: &str| headers.iter().position(|h| h == name).unwrap();
    let (p, s, ok, c) = (at("planner"), at("status"), at("valid"), at(column));
    let mut v: Vec<f64> = reader
        .records()
        .map(Result::unwrap)
        .filter(|r| &r[p] == planner && &r[s] == "solved" && &r[ok] == "true")
        .map(|r| r[c].parse().unwrap())
        .collect();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}

/// An experiment without `-code` planners on the peers' maps gets no paper sections, and its
/// planners that peers measured are set beside their figures, ours computed from its rows.
#[test]
fn a_report_beside_the_peers_without_the_papers_sections() {
    let dir = scratch("report-peers");
    let (plain, car) = (scenario("forest-12"), scenario("forest-12-dubins"));
    let text = format!(
        r#"name = "peers"
seed = 8
trials = 9
scenarios = ["{plain}", "{car}"]
report = ["peers"]

[[planners]]
id = "rrt-connect"
scenarios = ["{plain}"]
step = 5.0
simplify = true

[[planners]]
id = "rrt-connect-dubins"
scenarios = ["{car}"]
step = 5.0

[[planners]]
id = "rrt-star"
scenarios = ["{plain}"]
step = 5.0
max_iterations = 400
"#,
        plain = plain.display(),
        car = car.display()
    );
    std::fs::write(dir.join("peers.toml"), text).unwrap();
    harness_in(
        &[
            "run",
            "--experiment",
            "peers.toml",
            "--out",
            "out",
            "--quiet",
        ],
        &dir,
    );
    harness_in(&["report", "out"], &dir);
    let out = dir.join("out");
    let md = std::fs::read_to_string(out.join("README.md")).unwrap();
    assert!(!md.contains("Table III"), "{md}");
    assert!(!md.contains("Does the paper's claim hold"));
    assert!(md.contains("27 trials (3 (scenario, planner) pairs × 9 trials)"));
    assert!(md.contains("## Beside the planners people use"));
    assert!(
        md.contains("| | OMPL RRTConnect | | 46 | 157.4 | 132.7 | |  |"),
        "{md}"
    );
    assert!(
        md.contains("| | OMPL RRTConnect, Dubins | | 120 | – | – | |  |"),
        "{md}"
    );

    // Our row: the medians of its own trials.
    let row = md
        .lines()
        .find(|l| l.starts_with("| forest-12 | **rrt-connect** (ours)"))
        .unwrap_or_else(|| panic!("no row for rrt-connect in\n{md}"));
    let cells: Vec<&str> = row.split('|').map(str::trim).collect();
    let as_shown = |x: f64| {
        if x.fract() == 0.0 {
            format!("{x:.0}")
        } else if x >= 100.0 {
            format!("{x:.1}")
        } else {
            format!("{x:.2}")
        }
    };
    assert_eq!(
        cells[5],
        as_shown(valid_median(&out, "rrt-connect", "path_length"))
    );
    assert_eq!(
        cells[6],
        as_shown(valid_median(&out, "rrt-connect", "path_length_simplified"))
    );
    assert!(!md.contains("| forest-12-dubins | **rrt-connect** (ours)"));
    assert!(md.contains("| | OMPL RRT* (1 s) | | – | 130.9 | – | | after a 1 s budget |"));

    // The anytime planner's convergence: its file is named and its chart drawn, only where it ran.
    assert!(md.contains("`convergence.csv` (every solved trial's progress"));
    assert!(
        md.contains("![How the anytime planners' best path shortens over iterations on forest-12")
    );
    assert!(md.contains("![How the anytime planners' best path shortens over time on forest-12"));
    let svg = std::fs::read_to_string(out.join("convergence-forest-12.svg")).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let shown = texts(&doc);
    assert!(shown.iter().any(|t| t == "rrt-star median"), "{shown:?}");
    assert!(!shown.iter().any(|t| t.starts_with("rrt-connect")));
    assert!(!out.join("convergence-forest-12-dubins.svg").exists());

    // Its table's last column: the median (nearest rank) of each trial's final best length, a
    // trial without a solution counting as infinite, computed here from convergence.csv.
    let mut last: BTreeMap<u64, f64> = (0..9).map(|t| (t, f64::INFINITY)).collect();
    let mut reader = csv::Reader::from_path(out.join("convergence.csv")).unwrap();
    // Every planner records its first solution there; the table is of the anytime one.
    for row in reader.records().map(Result::unwrap) {
        if (&row[0], &row[1]) == ("forest-12", "rrt-star") {
            last.insert(row[2].parse().unwrap(), row[4].parse().unwrap());
        }
    }
    let mut finals: Vec<f64> = last.into_values().collect();
    finals.sort_by(f64::total_cmp);
    let median = finals[finals.len().div_ceil(2) - 1];
    let row = md
        .lines()
        .find(|l| l.starts_with("| forest-12 | rrt-star |"))
        .unwrap_or_else(|| panic!("no convergence row in\n{md}"));
    let full = row.split('|').map(str::trim).nth(6).unwrap();
    assert_eq!(
        full,
        format!("{} (iteration 400)", as_shown(median)),
        "{row}"
    );
}

/// The report reads its directory and nothing else: a results directory copied to where no
/// scenario file is, with the originals gone, reports byte for byte as it did in place (timing
/// aside).
#[test]
fn a_copied_results_directory_reports_identically() {
    let (_scratch, out) = reported("copied");
    let far_scratch = scratch("copied-far");
    let far = far_scratch.join("results");
    std::fs::create_dir_all(&far).unwrap();
    for entry in std::fs::read_dir(&out).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            let into = far.join(path.file_name().unwrap());
            std::fs::create_dir_all(&into).unwrap();
            for inner in std::fs::read_dir(&path).unwrap() {
                let inner = inner.unwrap().path();
                std::fs::copy(&inner, into.join(inner.file_name().unwrap())).unwrap();
            }
        } else {
            std::fs::copy(&path, far.join(path.file_name().unwrap())).unwrap();
        }
    }
    let origin = out.parent().unwrap();
    for name in ["paper-code", "paper-figure"] {
        std::fs::remove_file(origin.join(format!("{name}.toml"))).unwrap();
    }
    check(harness().args(["report"]).arg(&far).output().unwrap());
    let untimed = |dir: &Path| {
        let text = std::fs::read_to_string(dir.join("README.md")).unwrap();
        text.split("## Timing").next().unwrap().to_string()
    };
    assert_eq!(untimed(&out), untimed(&far));
    assert!(!untimed(&far).contains("Not drawn"), "{}", untimed(&far));
    for entry in std::fs::read_dir(&out).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        if name.ends_with(".svg") && !name.contains("cpu_us") {
            assert_eq!(
                std::fs::read(out.join(&name)).unwrap(),
                std::fs::read(far.join(&name)).unwrap(),
                "{name} differs"
            );
        }
    }
    assert_eq!(
        std::fs::read(out.join("summary.csv")).unwrap().len(),
        std::fs::read(far.join("summary.csv")).unwrap().len()
    );
}

/// Every peer figure the report quotes names a registered planner, so none can silently never
/// match.
#[test]
fn every_peer_figure_names_a_registered_planner() {
    for f in report::peer_figures::PEERS {
        assert!(
            harness::registry::find(f.planner).is_some(),
            "{}",
            f.planner
        );
    }
}

/// The table at equal budgets, counted here from the files: at 10³ collision checks, a
/// planner's share is its trials with a valid path whose first progress row in
/// `convergence.csv` came within 10³ checks, with that planner's every trial stopped by its
/// answer or its own failure (so known at every budget) or the cell a dash.
#[test]
fn the_equal_budget_table_counts_first_solutions_within_the_budget() {
    let (_scratch, out) = reported("arena");
    let md = std::fs::read_to_string(out.join("README.md")).unwrap();
    let section = &md[md.find("## At equal budgets").expect("the section")..];
    let trials = common::csv_rows(&out.join("trials.csv"));
    let progress = common::csv_rows(&out.join("convergence.csv"));
    let mut checked = 0;
    for scenario in ["paper-code", "paper-figure"] {
        let table = &section[section.find(&format!("### {scenario}\n")).unwrap()..];
        for planner in PLANNERS {
            let rows: Vec<_> = trials
                .iter()
                .filter(|r| r["scenario"] == scenario && r["planner"] == planner)
                .collect();
            let solved = rows
                .iter()
                .filter(|r| {
                    r["valid"] == "true"
                        && progress.iter().any(|p| {
                            (&p["scenario"], &p["planner"], &p["trial"])
                                == (&r["scenario"], &r["planner"], &r["trial"])
                                && p["collision_checks"].parse::<f64>().unwrap() <= 1e3
                        })
                })
                .count();
            let limited = rows
                .iter()
                .any(|r| !["solution", "failure"].contains(&r["stopped_by"].as_str()));
            let line = table
                .lines()
                .find(|l| l.starts_with(&format!("| {planner} |")))
                .unwrap_or_else(|| panic!("{scenario}: no row for {planner}"));
            let cell = line.split('|').map(str::trim).nth(5).unwrap();
            if limited {
                continue;
            }
            let share = format!("{:.2}", solved as f64 / rows.len() as f64);
            assert!(
                cell.starts_with(&share),
                "{scenario} {planner}: {cell} vs {share}"
            );
            checked += 1;
        }
    }
    assert!(checked >= 4, "only {checked} cells known at 10³ checks");
}
