//! Sweeps end to end: a `[[families]]` table and a list-valued planner parameter expand into
//! the scenarios and labelled variants they promise, each generated map is byte for byte what
//! `harness gen` writes for its seed, and the report's sweep table agrees with a computation
//! from `trials.csv` done here.

mod common;

use common::{check, harness, scratch};
use planner_core::seed::trial_seed;
use results::record::{TrialRecord, TrialStatus, read_csv};

const EXPERIMENT: &str = r#"
name = "sweep-test"
seed = 41
trials = 6

[[families]]
generator = "forest"
density = [0.05, 0.25]
gap = 0.3
maps = 2

[[planners]]
id = "rrt"
step = [1.0, 3]

[[planners]]
id = "visibility"
"#;

#[test]
fn a_sweep_runs_reports_and_agrees_with_its_trials() {
    let dir = scratch("sweep");
    std::fs::write(dir.join("exp.toml"), EXPERIMENT).unwrap();
    let out = dir.join("out");
    check(
        harness()
            .args(["run", "--quiet", "--experiment"])
            .arg(dir.join("exp.toml"))
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap(),
    );
    let rows: Vec<TrialRecord> = read_csv(&out.join("trials.csv")).unwrap();
    let mut scenarios: Vec<&str> = rows.iter().map(|r| r.scenario.as_str()).collect();
    scenarios.dedup();
    assert_eq!(
        scenarios,
        [
            "forest-density0.05-0",
            "forest-density0.05-1",
            "forest-density0.25-0",
            "forest-density0.25-1"
        ]
    );
    let mut planners: Vec<&str> = rows.iter().take(18).map(|r| r.planner.as_str()).collect();
    planners.dedup();
    assert_eq!(planners, ["rrt step=1", "rrt step=3", "visibility"]);
    assert_eq!(rows.len(), 4 * 3 * 6);

    // Map m of either density comes from the same seed, and is `harness gen`'s file for it.
    for density in ["0.05", "0.25"] {
        for m in 0..2u64 {
            let name = format!("forest-density{density}-{m}");
            let seed = trial_seed(trial_seed(41, 0), m);
            let made = check(
                harness()
                    .args(["gen", "forest", "--density", density, "--gap", "0.3"])
                    .args(["--seed", &seed.to_string(), "--name", &name])
                    .output()
                    .unwrap(),
            );
            let copy = std::fs::read(out.join("scenarios").join(format!("{name}.toml"))).unwrap();
            assert_eq!(copy, made.stdout, "{name}");
        }
    }

    check(harness().arg("report").arg(&out).output().unwrap());
    let readme = std::fs::read_to_string(out.join("README.md")).unwrap();
    assert!(
        readme.contains("### forest maps against `density`"),
        "{readme}"
    );
    assert!(readme.contains("### planner parameter against `step`"));
    for chart in [
        "success-forest-maps-density",
        "length-ratio-planner-parameter-step",
    ] {
        assert!(out.join(format!("sweep-{chart}.svg")).is_file(), "{chart}");
    }
    // The table row of `rrt step=3` at density 0.25, computed here from the trials.
    let pooled: Vec<&TrialRecord> = rows
        .iter()
        .filter(|r| r.planner == "rrt step=3" && r.scenario.starts_with("forest-density0.25-"))
        .collect();
    let valid = pooled
        .iter()
        .filter(|r| r.status == TrialStatus::Solved && r.valid)
        .count();
    let mut ratios: Vec<f64> = pooled
        .iter()
        .filter(|r| r.status == TrialStatus::Solved && r.valid)
        .filter_map(|r| r.length_ratio)
        .collect();
    ratios.sort_by(f64::total_cmp);
    let n = ratios.len();
    let median = (ratios[(n - 1) / 2] + ratios[n / 2]) / 2.0;
    let row = format!(
        "| rrt step=3 | 0.25 | 12 | {:.3} [",
        valid as f64 / pooled.len() as f64
    );
    let line = readme
        .lines()
        .find(|l| l.starts_with(&row))
        .unwrap_or_else(|| panic!("{row}"));
    assert!(
        line.contains(&format!("| {median:.3} [")),
        "{line} vs median {median}"
    );
    // Nothing moves: no arrival chart, no arrival column.
    assert!(
        !out.join("sweep-arrival-ratio-forest-maps-density.svg")
            .exists()
    );
    assert!(!readme.contains("arrival"), "{readme}");
    // The optimum's own ratio is 1 wherever it solves.
    let visibility = readme
        .lines()
        .find(|l| l.starts_with("| visibility | 0.05 | 12 |"))
        .unwrap();
    assert!(
        visibility.contains("| 1.000 [1.000, 1.000] |"),
        "{visibility}"
    );
}

#[test]
fn bad_sweeps_name_the_field() {
    let dir = scratch("sweep-bad");
    for (text, says) in [
        (
            "[[families]]\ngenerator = \"swamp\"\n",
            "families[0].generator",
        ),
        (
            "[[families]]\ngenerator = \"forest\"\ndensity = [0.1, \"x\"]\n",
            "families[0].density",
        ),
        (
            "[[families]]\ngenerator = \"forest\"\nmaps = 0\n",
            "families[0].maps",
        ),
        (
            "[[families]]\ngenerator = \"forest\"\ndensty = 0.1\n",
            "no option \"densty\"",
        ),
        (
            "scenarios = []\n",
            "names no scenario file and no [[families]]",
        ),
    ] {
        let file = dir.join("bad.toml");
        let body = format!("seed = 1\ntrials = 1\n{text}\n[[planners]]\nid = \"rrt\"\nstep = []\n");
        std::fs::write(&file, body).unwrap();
        let out = harness().arg("validate").arg(&file).output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success());
        assert!(stderr.contains(says), "{says}: {stderr}");
        assert!(
            stderr.contains("planners[0].step") && stderr.contains("empty list"),
            "{stderr}"
        );
    }
}

#[test]
fn the_problems_of_a_moving_ai_map_are_pooled_as_a_series() {
    let dir = scratch("series");
    let fixtures = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/maps");
    let experiment = format!(
        "name = \"series\"\nseed = 3\ntrials = 4\nscenarios = [{:?}]\n\n[[planners]]\n\
         id = \"grid-astar\"\n\n[[planners]]\nid = \"rrt\"\n",
        fixtures.join("rooms.map.scen").to_str().unwrap()
    );
    let (rows, readme) = run_and_report(&dir, &experiment, &[]);
    let scenarios = rows
        .iter()
        .map(|r| r.scenario.as_str())
        .filter(|s| s.starts_with("rooms-"));
    let problems = scenarios.collect::<std::collections::BTreeSet<_>>().len();
    assert_eq!(problems, 6);
    for planner in ["grid-astar", "rrt"] {
        let pooled: Vec<&TrialRecord> = rows.iter().filter(|r| r.planner == planner).collect();
        let valid = pooled
            .iter()
            .filter(|r| r.status == TrialStatus::Solved && r.valid)
            .count();
        let row = format!(
            "| rooms | 6 | {planner} | 24 | {:.3} [",
            valid as f64 / pooled.len() as f64
        );
        assert!(readme.contains(&row), "{row}\n{readme}");
    }
}

const MOVING: &str = r#"
name = "moving-sweep-test"
seed = 5
trials = 4
time_limit_ms = 300

[[families]]
generator = "crossing"
obstacle_speed = [0.25, 1.0]
maps = 2

[[planners]]
id = "rrt"
label = "rrt replanned"
replan_every = 0.5

[[planners]]
id = "rrt-connect"

[[planners]]
id = "rrt-st"
"#;

/// `harness run` of `experiment` (written to `dir/exp.toml`, with `flags`) into `dir/out` and
/// its report: the trials and the report's text.
fn run_and_report(
    dir: &std::path::Path,
    experiment: &str,
    flags: &[&str],
) -> (Vec<TrialRecord>, String) {
    std::fs::write(dir.join("exp.toml"), experiment).unwrap();
    let out = dir.join("out");
    check(
        harness()
            .args(["run", "--quiet", "--experiment"])
            .arg(dir.join("exp.toml"))
            .args(flags)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap(),
    );
    check(harness().arg("report").arg(&out).output().unwrap());
    let rows = read_csv(&out.join("trials.csv")).unwrap();
    (
        rows,
        std::fs::read_to_string(out.join("README.md")).unwrap(),
    )
}

/// The median of a path quantity over the valid paths among `rows`, as numpy's default.
fn valid_median(rows: &[&TrialRecord], value: fn(&TrialRecord) -> Option<f64>) -> Option<f64> {
    let mut v: Vec<f64> = rows
        .iter()
        .filter(|r| r.status == TrialStatus::Solved && r.valid)
        .filter_map(|r| value(r))
        .collect();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    (n > 0).then(|| (v[(n - 1) / 2] + v[n / 2]) / 2.0)
}

#[test]
fn a_moving_sweep_reports_arrival_against_obstacle_speed() {
    let dir = scratch("sweep-moving");
    let (rows, readme) = run_and_report(&dir, MOVING, &["--no-views"]);
    assert!(
        dir.join("out/sweep-arrival-ratio-crossing-maps-obstacle_speed.svg")
            .is_file()
    );
    // Each line's arrival-ratio cell (the table's last) at each speed, computed here.
    let mut cells = 0;
    for planner in ["rrt replanned", "rrt-connect", "rrt-st"] {
        for speed in ["0.25", "1"] {
            let prefix = format!("crossing-obstacle_speed{speed}-");
            let pooled: Vec<&TrialRecord> = rows
                .iter()
                .filter(|r| r.planner == planner && r.scenario.starts_with(&prefix))
                .collect();
            let line = readme
                .lines()
                .find(|l| l.starts_with(&format!("| {planner} | {speed} | 8 |")))
                .unwrap_or_else(|| panic!("{planner} at {speed}\n{readme}"));
            let last = line.trim_end_matches(" |").rsplit(" | ").next().unwrap();
            match valid_median(&pooled, |r| r.arrival_ratio) {
                Some(median) => {
                    assert!(median >= 1.0 - 1e-12, "{planner}: {median}");
                    assert!(last.starts_with(&format!("{median:.3} [")), "{line}");
                    cells += 1;
                }
                None => assert_eq!(last, "–", "{line}"),
            }
        }
    }
    assert!(cells >= 4, "rrt-st and the replanned rrt arrive: {cells}");
    // The answer names, per map, the reliable planner with the lowest median arrival time.
    for scenario in rows.iter().map(|r| r.scenario.as_str()) {
        let line = readme
            .lines()
            .find(|l| l.starts_with(&format!("- **{scenario}**:")))
            .unwrap_or_else(|| panic!("{scenario}\n{readme}"));
        let earliest = ["rrt replanned", "rrt-connect", "rrt-st"]
            .into_iter()
            .filter_map(|p| {
                let own: Vec<&TrialRecord> = rows
                    .iter()
                    .filter(|r| r.planner == p && r.scenario == scenario)
                    .collect();
                let valid = own.iter().filter(|r| r.valid).count() as f64;
                (valid >= 0.9 * own.len() as f64)
                    .then(|| Some((p, valid_median(&own, |r| r.arrival_time)?)))
                    .flatten()
            })
            .min_by(|a, b| a.1.total_cmp(&b.1));
        match earliest {
            Some((p, _)) => assert!(
                line.contains(&format!("earliest arrival {p} (")),
                "{p}: {line}"
            ),
            None => assert!(!line.contains("earliest"), "{line}"),
        }
    }
}

/// The answer counts problems (a start and goal on a map) and maps apart: the six problems of
/// one Moving AI map and forest-12 are seven problems on two maps.
#[test]
fn the_answer_counts_problems_and_maps_apart() {
    let dir = scratch("problems-and-maps");
    let fixtures = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/maps");
    let experiment = format!(
        "name = \"problems\"\nseed = 3\ntrials = 3\nscenarios = [{:?}, {:?}]\n\n[[planners]]\n\
         id = \"rrt\"\n",
        fixtures.join("rooms.map.scen").to_str().unwrap(),
        common::scenario("forest-12").to_str().unwrap()
    );
    let (rows, readme) = run_and_report(&dir, &experiment, &[]);
    assert_eq!(rows.len(), 7 * 3);
    let answer = &readme[readme.find("## Answer").unwrap()..];
    // Every verdict names its budget; rrt solves every trial of all seven within 10⁵ checks.
    let most = answer
        .lines()
        .find(|l| l.starts_with("- **At 10⁵ checks**"))
        .unwrap_or_else(|| panic!("{answer}"));
    assert!(!answer.contains("maps it ran on"), "{most}");
    assert!(
        most.contains("most solved rrt on 7 of the 7 problems it ran on (on 2 of its 2 maps; "),
        "{most}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
