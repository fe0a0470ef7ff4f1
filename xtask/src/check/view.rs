//! `cargo xtask view-check`: every registered planner's step-through page (`harness replay
//! --html`) opened in a real headless Chromium, stepped to its end (`#end`): it must load
//! without a script error and show exactly the counts of the trial's `trials.csv` row; one
//! screenshot per planner family goes to `results/views/`. On the moving crossing the page's
//! clock is held to the judge: where it draws the disks and the robot at an instant is checked
//! against the disks' motion read from the scenario file here.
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

/// One planner of each family photographed at its last step (seed 1), and a static planner met
/// by a moving disk, at the judge's contact: planner, scenario, seed, file.
const SCREENSHOTS: [(&str, &str, u64, &str); 8] = [
    ("dccppa", "paper-figure", 1, "dccppa.png"),
    ("rrt-star", "forest-12", 1, "rrt-star.png"),
    ("prm", "forest-12", 1, "prm.png"),
    ("rrt-dubins", "forest-12-dubins", 1, "rrt-dubins.png"),
    ("visibility", "forest-12", 1, "visibility.png"),
    ("grid-astar", "grid-rooms", 1, "grid-astar.png"),
    ("external", "forest-12", 1, "external.png"),
    (
        "rrt-connect",
        "moving-crossing",
        CROSSING_SEED,
        "moving.png",
    ),
];

/// The seed whose `rrt-connect` trial on the moving crossing a disk meets (its step the
/// default share of the map).
const CROSSING_SEED: u64 = 0;

pub fn run(root: &Path) -> anyhow::Result<()> {
    crate::tools::apt_install_missing(&["chromium", "python3"], &["chromium", "python3"])?;
    let mut build = crate::tools::cargo(root);
    build.args(["build", "--quiet", "--release", "--package", "harness"]);
    crate::tools::run(&mut build, "cargo build --release -p harness")?;
    let harness = crate::tools::target_dir(root)?.join("release/harness");
    let dir = crate::tools::target_dir(root)?.join("xtask/view-check");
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
    check_in_time(&harness, root, &dir)?;
    check_seeded(&harness, root, &dir, ("rrt", "forest-12"), WIDE_SEED)?;
    check_before_the_end(
        &dir,
        &check(&harness, root, &dir, "dccppa", "paper-figure")?,
    )?;
    for (id, scenario, seed, file) in SCREENSHOTS {
        let page = check_seeded(&harness, root, &dir, (id, scenario), seed)?;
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
    check_seeded(harness, root, dir, (id, scenario), 1)
}

/// A seed above 2^53, which a JavaScript number would show as 15824617304438903000.
const WIDE_SEED: u64 = 15_824_617_304_438_902_051;

/// [`check`] of the trial with `seed`.
fn check_seeded(
    harness: &Path,
    root: &Path,
    dir: &Path,
    (id, scenario): (&str, &str),
    seed: u64,
) -> anyhow::Result<std::path::PathBuf> {
    let page = dir.join(format!("{id}-{scenario}-{seed}.html"));
    let row = replay(harness, root, (id, scenario), seed, &page)?;
    let dom = dump_dom(dir, &page)?;
    check_page(&dom, &row).with_context(|| format!("the page of {id} on {scenario}"))?;
    println!("view-check: {id} on {scenario}: loads, counts equal its row");
    Ok(page)
}

/// A disk of the moving crossing as its scenario file gives it: centre, radius, velocity.
type MovingDisk = ([f64; 2], f64, [f64; 2]);

/// The shipped crossing's disks, read from its file (circles with a velocity only).
fn crossing_disks(root: &Path) -> anyhow::Result<Vec<MovingDisk>> {
    let file = root.join("scenarios/moving-crossing.toml");
    let table: toml::Table = toml::from_str(&std::fs::read_to_string(&file)?)?;
    let pair = |v: &toml::Value| -> Option<[f64; 2]> {
        let a = v.as_array()?;
        Some([a.first()?.as_float()?, a.get(1)?.as_float()?])
    };
    let obstacles = table["obstacles"].as_array().context("no obstacles")?;
    obstacles
        .iter()
        .map(|o| {
            Some((
                pair(o.get("center")?)?,
                o.get("radius")?.as_float()?,
                pair(o.get("velocity")?)?,
            ))
        })
        .collect::<Option<Vec<_>>>()
        .context("moving-crossing.toml: every obstacle is a circle with a velocity")
}

/// What the page shows at one instant: its clock, the robot, and the disks it draws.
struct Instant {
    time: f64,
    robot: Option<[f64; 2]>,
    disks: Vec<[f64; 3]>,
}

/// The page opened at `hash`, as its body's data attributes publish it.
fn instant(dir: &Path, page: &Path, hash: &str) -> anyhow::Result<Instant> {
    let dom = dump_dom_at(dir, page, hash)?;
    let body = &dom[dom.find("<body").context("no body")?..];
    let body = &body[..body.find('>').context("no body tag end")?];
    let attribute = |name: &str| -> Option<&str> {
        let at = body.find(&format!("data-{name}=\""))? + name.len() + 7;
        Some(&body[at..at + body[at..].find('"')?])
    };
    let numbers = |text: &str| -> anyhow::Result<Vec<f64>> {
        text.split_whitespace()
            .map(|x| x.parse::<f64>().context("a number"))
            .collect()
    };
    ensure!(
        !dom.contains("data-errors=\"yes\""),
        "script errors at {hash}"
    );
    let robot = attribute("robot").map(numbers).transpose()?;
    let disks = attribute("circles")
        .context("no data-circles")?
        .split(';')
        .map(|d| numbers(d).map(|v| [v[0], v[1], v[2]]))
        .collect::<anyhow::Result<_>>()?;
    Ok(Instant {
        time: attribute("time").context("no data-time")?.parse()?,
        robot: robot.map(|r| [r[0], r[1]]),
        disks,
    })
}

/// The page's disks are where the file's motion has them at the page's time; returns the
/// robot's least gap to them (negative inside).
fn gap_at(seen: &Instant, disks: &[MovingDisk]) -> anyhow::Result<f64> {
    ensure!(
        seen.disks.len() == disks.len(),
        "{} disks drawn",
        seen.disks.len()
    );
    for (drawn, (c, r, v)) in seen.disks.iter().zip(disks) {
        let at = [c[0] + v[0] * seen.time, c[1] + v[1] * seen.time];
        let off = (drawn[0] - at[0]).hypot(drawn[1] - at[1]);
        ensure!(
            off < 1e-4 && (drawn[2] - r).abs() < 1e-9,
            "at t = {} a disk is drawn at {drawn:?}, its motion has it at {at:?}",
            seen.time
        );
    }
    let robot = seen.robot.context("no robot drawn")?;
    Ok(disks
        .iter()
        .map(|(c, r, v)| {
            let at = [c[0] + v[0] * seen.time, c[1] + v[1] * seen.time];
            (robot[0] - at[0]).hypot(robot[1] - at[1]) - r
        })
        .fold(f64::INFINITY, f64::min))
}

/// The trial document a page embeds.
fn page_document(page: &Path) -> anyhow::Result<serde_json::Value> {
    let text = std::fs::read_to_string(page)?;
    let open = r#"<script type="application/json" id="trial">"#;
    let start = text.find(open).context("no trial document")? + open.len();
    let end = start + text[start..].find("</script>").context("no document end")?;
    Ok(serde_json::from_str(&text[start..end])?)
}

/// The moving crossing in time: `rrt-connect` ([`CROSSING_SEED`]) plans at t = 0 and is met by a
/// disk, so at `#end` the page's clock stands at the judge's contact time with its robot on a
/// disk's boundary; `rrt-st` (seed 1) arrives, and at nine instants up to its arrival the page's
/// robot is clear of both disks, drawn where they are then.
fn check_in_time(harness: &Path, root: &Path, dir: &Path) -> anyhow::Result<()> {
    let disks = crossing_disks(root)?;
    let page = check_seeded(
        harness,
        root,
        dir,
        ("rrt-connect", "moving-crossing"),
        CROSSING_SEED,
    )?;
    let contact = page_document(&page)?["verdict"]["time"]
        .as_f64()
        .context("rrt-connect's path is not met in time on the crossing")?;
    let seen = instant(dir, &page, "#end")?;
    ensure!(
        seen.time == contact,
        "#end shows t = {}, the judge's contact is {contact}",
        seen.time
    );
    let gap = gap_at(&seen, &disks)?;
    ensure!(
        gap.abs() < 1e-3,
        "at the judge's contact the page's robot is {gap} from a disk"
    );
    println!(
        "view-check: rrt-connect on moving-crossing: at the contact t = {contact:.4} the robot \
         is {gap:.1e} from a disk"
    );

    let page = check(harness, root, dir, "rrt-st", "moving-crossing")?;
    let document = page_document(&page)?;
    let times = document["times"].as_array().context("no times")?;
    let arrival = times
        .last()
        .and_then(serde_json::Value::as_f64)
        .context("no arrival")?;
    ensure!(
        instant(dir, &page, "#end")?.time == arrival,
        "#end is not at the arrival"
    );
    let mut least = f64::INFINITY;
    for j in 0..=8 {
        let t = arrival * f64::from(j) / 8.0;
        let seen = instant(dir, &page, &format!("#time={t}"))?;
        ensure!(
            (seen.time - t).abs() < 1e-9,
            "#time={t} shows t = {}",
            seen.time
        );
        least = least.min(gap_at(&seen, &disks)?);
    }
    ensure!(
        least > 0.0,
        "rrt-st's robot, accepted by the judge, is drawn inside a disk ({least})"
    );
    println!(
        "view-check: rrt-st on moving-crossing: its robot clear of both disks at 9 instants \
         (least gap {least:.3})"
    );
    Ok(())
}

/// Before its last step a page shows no verdict (there is no path yet); at the end, the
/// judge's. Every obstacle is numbered as the judge names it, and DCCPPA's candidates have a
/// legend entry.
fn check_before_the_end(dir: &Path, page: &Path) -> anyhow::Result<()> {
    let start = dump_dom_at(dir, page, "#step=0")?;
    let end = dump_dom(dir, page)?;
    let verdict = |dom: &str| text_of(dom, "verdict").unwrap_or_default();
    ensure!(
        verdict(&start).starts_with("No path yet"),
        "at step 0 the page says {:?}",
        verdict(&start)
    );
    ensure!(
        verdict(&end).starts_with("The judge"),
        "at the end the page says {:?}",
        verdict(&end)
    );
    let obstacles = page_document(page)?["problem"]["obstacles"]
        .as_array()
        .map_or(0, Vec::len);
    ensure!(
        end.contains(&format!("data-numbered=\"{obstacles}\"")),
        "not all {obstacles} obstacles are numbered"
    );
    ensure!(
        end.contains("global-search candidate"),
        "DCCPPA's candidates have no legend entry"
    );
    println!(
        "view-check: dccppa's page: no verdict before the end, {obstacles} obstacles numbered"
    );
    Ok(())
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
    (id, scenario): (&str, &str),
    seed: u64,
    page: &Path,
) -> anyhow::Result<Vec<(String, String)>> {
    let params: &[&str] = if id == "external" {
        &EXTERNAL_EXAMPLE
    } else {
        &[]
    };
    let out = Command::new(harness)
        .current_dir(root)
        .args([
            "replay",
            "--planner",
            id,
            "--seed",
            &seed.to_string(),
            "--scenario",
        ])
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
    dump_dom_at(dir, page, "#end")
}

/// The page opened at `hash`, as the browser holds it after its scripts ran.
fn dump_dom_at(dir: &Path, page: &Path, hash: &str) -> anyhow::Result<String> {
    let out = chromium(dir)
        .arg("--dump-dom")
        .arg(format!("file://{}{hash}", page.display()))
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
    let cell = |name: &str| {
        row.iter()
            .find(|(column, _)| column == name)
            .map(|(_, v)| v.as_str())
            .with_context(|| format!("the row has no {name}"))
    };
    let heading = text_of(dom, "title").context("no heading")?;
    ensure!(
        heading.contains(&format!("(seed {})", cell("seed")?)),
        "the heading {heading:?} does not show the row's seed {}",
        cell("seed")?
    );
    for name in ["samples", "vertices", "edges", "collision_checks"] {
        let shown = text_of(dom, &format!("count-{name}"))
            .with_context(|| format!("no count-{name} cell"))?;
        let expected = cell(name)?;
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
