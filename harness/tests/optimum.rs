//! The scenarios' optimum (`optimal_length`) is computed before the first trial, each map within
//! the experiment's `optimum_time_limit_ms`: past it the column is empty and a warning names the
//! map; an entry's `optimum = false` and `--no-optimum` turn it off.

mod common;

use std::path::{Path, PathBuf};

use common::{check, harness, scenario, scratch};

/// A 100 x 100 map of 400 small squares on a lattice: 1600 corners, whose obstacle graph takes
/// far longer than a millisecond to build.
fn crowded(dir: &Path) -> PathBuf {
    let mut text = String::from(
        "name = \"crowded\"\nbounds = { min = [0.0, 0.0], max = [100.0, 100.0] }\n\
         start = [1.0, 1.0]\ngoal = [99.0, 99.0]\ngoal_tolerance = 0.5\n",
    );
    for i in 0..20 {
        for j in 0..20 {
            let (x, y) = (4.0 + 4.8 * f64::from(i), 4.0 + 4.8 * f64::from(j));
            text += &format!(
                "\n[[obstacles]]\ntype = \"rect\"\nmin = [{x}, {y}]\nmax = [{}, {}]\n",
                x + 1.5,
                y + 1.5
            );
        }
    }
    let file = dir.join("crowded.toml");
    std::fs::write(&file, text).unwrap();
    file
}

fn experiment(dir: &Path, scenarios: &str, extra: &str) -> PathBuf {
    let file = dir.join("experiment.toml");
    std::fs::write(
        &file,
        format!(
            "name = \"optima\"\nseed = 2\ntrials = 2\n{extra}scenarios = [{scenarios}]\n\n\
             [[planners]]\nid = \"rrt\"\n"
        ),
    )
    .unwrap();
    file
}

fn run(experiment: &Path, out: &Path, flags: &[&str]) -> std::process::Output {
    harness()
        .args(["run", "--quiet", "--experiment"])
        .arg(experiment)
        .arg("--out")
        .arg(out)
        .args(flags)
        .output()
        .unwrap()
}

/// `optimal_length` of every row of `scenario` in `dir/trials.csv`.
fn optima(dir: &Path, scenario: &str) -> Vec<String> {
    let mut reader = csv::Reader::from_path(dir.join("trials.csv")).unwrap();
    let header = reader.headers().unwrap().clone();
    let at = |name: &str| header.iter().position(|h| h == name).unwrap();
    reader
        .records()
        .map(Result::unwrap)
        .filter(|r| &r[at("scenario")] == scenario)
        .map(|r| r[at("optimal_length")].to_string())
        .collect()
}

#[test]
fn an_optimum_past_its_time_limit_is_left_empty_with_a_warning_naming_the_map() {
    let dir = scratch("optimum-limit");
    let map = crowded(&dir);
    let file = experiment(
        &dir,
        &format!(
            "{:?}, {:?}",
            map.display().to_string(),
            scenario("forest-12").display().to_string()
        ),
        "optimum_time_limit_ms = 1\n",
    );
    let out = dir.join("out");
    let done = check(run(&file, &out, &[]));
    let stderr = String::from_utf8_lossy(&done.stderr);
    assert!(
        stderr.contains("warning: the optimum of crowded took longer than its 1 ms"),
        "{stderr}"
    );
    assert_eq!(optima(&out, "crowded"), ["", ""]);
    let meta = std::fs::read_to_string(out.join("meta.json")).unwrap();
    assert!(meta.contains("optimum_time_limit_ms\": 1"), "{meta}");
    assert!(meta.contains("the optimum of crowded took longer"));
    check(harness().arg("report").arg(&out).output().unwrap());
    let readme = std::fs::read_to_string(out.join("README.md")).unwrap();
    assert!(readme.contains("**Warning:** the optimum of crowded took longer"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_entry_or_the_command_line_can_turn_the_optimum_off() {
    let dir = scratch("optimum-off");
    let forest = scenario("forest-12").display().to_string();
    let paper = scenario("paper-code").display().to_string();
    let file = experiment(
        &dir,
        &format!("{{ file = {forest:?}, optimum = false }}, {paper:?}"),
        "",
    );
    let out = dir.join("out");
    let done = check(run(&file, &out, &[]));
    assert!(!String::from_utf8_lossy(&done.stderr).contains("warning"));
    assert_eq!(optima(&out, "forest-12"), ["", ""]);
    assert!(
        optima(&out, "paper-code")
            .iter()
            .all(|o| o.parse::<f64>().is_ok())
    );
    let meta = std::fs::read_to_string(out.join("meta.json")).unwrap();
    assert!(meta.contains("\"optimum\": false"), "{meta}");

    let all_off = dir.join("all-off");
    check(run(&file, &all_off, &["--no-optimum"]));
    assert_eq!(optima(&all_off, "paper-code"), ["", ""]);

    let bad = experiment(
        &dir,
        &format!("{{ file = {forest:?}, optimum = \"no\" }}"),
        "",
    );
    let refused = run(&bad, &dir.join("bad"), &[]);
    assert!(!refused.status.success());
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(
        stderr.contains("scenarios[0].optimum") && stderr.contains("must be true or false"),
        "{stderr}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A path is measured against the optimum to its own end: PRM's straight line on paper-code
/// ends at the goal's centre, 8√2 from the start, so it is optimal (ratio 1) though the goal
/// region's optimum, a tolerance of 0.1 shorter, is below it. By hand: the start (1, 1), the
/// goal (9, 9), nothing between them.
#[test]
fn a_path_is_measured_against_the_optimum_to_its_own_end() {
    let out = check(
        harness()
            .args(["replay", "--planner", "prm", "--seed", "3", "--scenario"])
            .arg(scenario("paper-code"))
            .output()
            .unwrap(),
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    let column = |name: &str| -> f64 {
        let at = header.iter().position(|h| *h == name).unwrap();
        row[at]
            .parse()
            .unwrap_or_else(|e| panic!("{name} = {:?}: {e}", row[at]))
    };
    let line = 8.0 * 2f64.sqrt();
    assert!((column("path_length") - line).abs() < 1e-9);
    assert!((column("endpoint_optimal_length") - line).abs() < 1e-9);
    assert!((column("optimal_length") - (line - 0.1)).abs() < 1e-9);
    assert!((column("length_ratio") - 1.0).abs() < 1e-12);
}
