//! `cargo xtask view-check`: every registered planner's step-through page (`harness replay
//! --html`) opened in a real headless Chromium, stepped to its end (`#end`): it must load
//! without a script error and show exactly the counts of the trial's `trials.csv` row; one
//! screenshot per planner family goes to `results/views/`.
//!
//! Design choice: the browser is Debian's `chromium`, driven only by its command line
//! (`--dump-dom` prints the page after its scripts ran, `--screenshot` draws it), so the check
//! needs no driver crate; it (and `python3`, for the external example) is installed with apt
//! when missing (root), never skipped.

use std::path::Path;
use std::process::Command;

use anyhow::{Context, bail, ensure};

/// The external planner's page is that of the Python example (`examples/external/rrt.py`),
/// which sends its decisions when asked.
const EXTERNAL_EXAMPLE: [&str; 4] = [
    "--param",
    r#"command=["python3", "examples/external/rrt.py"]"#,
    "--param",
    "params={step = 5.0}",
];

/// One planner of each family photographed at its last step: planner, scenario, file.
const SCREENSHOTS: [(&str, &str, &str); 7] = [
    ("dccppa", "paper-figure", "dccppa.png"),
    ("rrt-star", "forest-12", "rrt-star.png"),
    ("prm", "forest-12", "prm.png"),
    ("rrt-dubins", "forest-12-dubins", "rrt-dubins.png"),
    ("visibility", "forest-12", "visibility.png"),
    ("grid-astar", "grid-rooms", "grid-astar.png"),
    ("external", "forest-12", "external.png"),
];

pub fn run(root: &Path) -> anyhow::Result<()> {
    crate::apt_install_missing(&["chromium", "python3"], &["chromium", "python3"])?;
    let mut build = crate::cargo(root);
    build.args(["build", "--quiet", "--release", "--package", "harness"]);
    crate::run(&mut build, "cargo build --release -p harness")?;
    let harness = root.join("target/release/harness");
    let dir = root.join("target/xtask/view-check");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir)?;
    let shots = root.join("results/views");
    std::fs::create_dir_all(&shots)?;
    let mut checked = Vec::new();
    for (id, steering) in planners(&harness)? {
        let scenario = match (steering.as_str(), id.as_str()) {
            ("dubins", _) => "forest-12-dubins",
            (_, "grid-astar") => "grid-rooms",
            (_, "rrt-st") => "moving-crossing",
            (_, code) if code.ends_with("-code") => "paper-code",
            _ => "forest-12",
        };
        check(&harness, root, &dir, &id, scenario)?;
        checked.push(id);
    }
    for (id, scenario, file) in SCREENSHOTS {
        let page = check(&harness, root, &dir, id, scenario)?;
        screenshot(&dir, &page, &shots.join(file))?;
    }
    ensure!(
        checked.len() >= 18,
        "only {} planners checked",
        checked.len()
    );
    println!(
        "view-check: {} planners' pages checked in headless Chromium",
        checked.len()
    );
    Ok(())
}

/// Replays `id` on `scenario` into a page and checks it in the browser; returns the page.
fn check(
    harness: &Path,
    root: &Path,
    dir: &Path,
    id: &str,
    scenario: &str,
) -> anyhow::Result<std::path::PathBuf> {
    let page = dir.join(format!("{id}-{scenario}.html"));
    let row = replay(harness, root, id, scenario, &page)?;
    let dom = dump_dom(dir, &page)?;
    check_page(&dom, &row).with_context(|| format!("the page of {id} on {scenario}"))?;
    println!("view-check: {id} on {scenario}: loads, counts equal its row");
    Ok(page)
}

/// Every registered planner's id and steering, from `harness planners`.
fn planners(harness: &Path) -> anyhow::Result<Vec<(String, String)>> {
    let out = Command::new(harness)
        .arg("planners")
        .output()
        .context("cannot run harness planners")?;
    ensure!(out.status.success(), "harness planners failed");
    let text = String::from_utf8_lossy(&out.stdout);
    // Each planner's block starts with a line "ID (KIND, STEERING)".
    Ok(text
        .lines()
        .filter(|l| !l.starts_with(' ') && !l.is_empty())
        .filter_map(|l| {
            let (id, rest) = l.split_once(" (")?;
            let steering = rest.trim_end_matches(')').split(", ").nth(1)?;
            Some((id.to_string(), steering.to_string()))
        })
        .collect())
}

/// The trial's counts as `harness replay` prints its row, writing its page to `page`.
fn replay(
    harness: &Path,
    root: &Path,
    id: &str,
    scenario: &str,
    page: &Path,
) -> anyhow::Result<Vec<(String, String)>> {
    let params: &[&str] = if id == "external" {
        &EXTERNAL_EXAMPLE
    } else {
        &[]
    };
    let out = Command::new(harness)
        .current_dir(root)
        .args(["replay", "--planner", id, "--seed", "1", "--scenario"])
        .arg(root.join(format!("scenarios/{scenario}.toml")))
        .args(params)
        .arg("--html")
        .arg(page)
        .output()
        .with_context(|| format!("cannot replay {id}"))?;
    ensure!(
        out.status.success(),
        "harness replay of {id} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let mut lines = text.lines();
    let (header, row) = (lines.next().unwrap_or(""), lines.next().unwrap_or(""));
    Ok(header
        .split(',')
        .map(str::to_string)
        .zip(row.split(',').map(str::to_string))
        .collect())
}

fn chromium(dir: &Path) -> Command {
    let mut c = Command::new("chromium");
    c.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--hide-scrollbars",
    ])
    .arg(format!("--user-data-dir={}", dir.join("profile").display()));
    c
}

fn url(page: &Path) -> String {
    format!("file://{}#end", page.display())
}

/// The page as the browser holds it after its scripts ran.
fn dump_dom(dir: &Path, page: &Path) -> anyhow::Result<String> {
    let out = chromium(dir)
        .arg("--dump-dom")
        .arg(url(page))
        .output()
        .context("cannot start chromium")?;
    ensure!(
        out.status.success(),
        "chromium --dump-dom failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// The page ran without a script error, reached its last step, and shows the row's counts.
fn check_page(dom: &str, row: &[(String, String)]) -> anyhow::Result<()> {
    if dom.contains("data-errors=\"yes\"") {
        let errors = text_of(dom, "errors").unwrap_or_default();
        bail!("script errors: {errors}");
    }
    ensure!(
        dom.contains("data-agree=\"yes\""),
        "its last step does not show the row's counts"
    );
    for name in ["samples", "vertices", "edges", "collision_checks"] {
        let shown = text_of(dom, &format!("count-{name}"))
            .with_context(|| format!("no count-{name} cell"))?;
        let expected = row
            .iter()
            .find(|(column, _)| column == name)
            .map(|(_, v)| v.as_str())
            .with_context(|| format!("the row has no {name}"))?;
        ensure!(
            shown == expected,
            "{name}: the page shows {shown}, the row says {expected}"
        );
    }
    Ok(())
}

/// The text inside the element with id `id`.
fn text_of(dom: &str, id: &str) -> Option<String> {
    let at = dom.find(&format!("id=\"{id}\""))?;
    let start = at + dom[at..].find('>')? + 1;
    let end = start + dom[start..].find('<')?;
    Some(dom[start..end].trim().to_string())
}

fn screenshot(dir: &Path, page: &Path, file: &Path) -> anyhow::Result<()> {
    let out = chromium(dir)
        .arg(format!("--screenshot={}", file.display()))
        .arg("--window-size=1180,820")
        .arg(url(page))
        .output()
        .context("cannot start chromium")?;
    ensure!(
        out.status.success() && file.is_file(),
        "chromium --screenshot failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    Ok(())
}
