//! `cargo xtask bench-report`: results/bench/README.md from criterion's own output files and
//! from timed harness runs, every median next to its target and the peers' figure.
//!
//! Design choice: the report only reads what the tools wrote (criterion's
//! `target/criterion/**/new/{benchmark,estimates}.json`, the harness's `meta.json`), so its
//! numbers are exactly those measurements; the targets and peer figures are the and
//! `docs/peers.md`'s, quoted with their source from `xtask/bench-goals.toml`, which also holds
//! the prose on what limits a missed target.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, bail};
use serde::Deserialize;

/// A target and what the peers measured, for one criterion benchmark id (one `[[goal]]` of
/// [`GOALS_FILE`]).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Goal {
    id: String,
    what: String,
    /// Largest acceptable median, nanoseconds.
    target_ns: Option<f64>,
    /// For a relative target: the benchmark this one's median is divided by ...
    against: Option<String>,
    /// ... and the largest acceptable ratio.
    max_ratio: Option<f64>,
    peers: String,
    /// What bounds the time, said when the target is missed.
    #[serde(default)]
    limit: String,
    /// For a planner the peers timed run by run: how the harness runs it for the median over
    /// seeds, the peers' statistic.
    per_seed: Option<PerSeed>,
}

/// A planner run by the harness, one trial per seed: its scenario (a file under `scenarios/`) and
/// its id; its parameters are those its criterion benchmark gives it ([`BENCH_PARAMS`]).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PerSeed {
    scenario: String,
    planner: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Goals {
    goal: Vec<Goal>,
}

/// The targets, the peers' figures and what limits a missed target, with their prose.
const GOALS_FILE: &str = "xtask/bench-goals.toml";

/// The planner benchmarks' parameters by scenario and planner id, shared with them.
const BENCH_PARAMS: &str = "harness/benches/planners.toml";

fn read_goals(root: &Path) -> anyhow::Result<Vec<Goal>> {
    let path = root.join(GOALS_FILE);
    let text = std::fs::read_to_string(&path)
        .with_context(|| format!("cannot read {}", path.display()))?;
    let goals: Goals = toml::from_str(&text).with_context(|| format!("{}", path.display()))?;
    Ok(goals.goal)
}

struct Measured {
    id: String,
    median_ns: f64,
}

fn read_criterion(root: &Path) -> anyhow::Result<Vec<Measured>> {
    let base = crate::tools::target_dir(root)?.join("criterion");
    let mut found = Vec::new();
    let mut stack = vec![base.clone()];
    while let Some(dir) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                if path.file_name().is_some_and(|n| n == "new") {
                    if let Some(m) = read_one(&path)? {
                        found.push(m);
                    }
                } else if path
                    .file_name()
                    .is_none_or(|n| n != "base" && n != "change" && n != "report")
                {
                    stack.push(path);
                }
            }
        }
    }
    if found.is_empty() {
        bail!(
            "no criterion results under {}: run `cargo bench --workspace` first",
            base.display()
        );
    }
    found.sort_by(|a, b| a.id.cmp(&b.id));
    Ok(found)
}

fn read_one(dir: &Path) -> anyhow::Result<Option<Measured>> {
    let (Ok(bench), Ok(estimates)) = (
        std::fs::read_to_string(dir.join("benchmark.json")),
        std::fs::read_to_string(dir.join("estimates.json")),
    ) else {
        return Ok(None);
    };
    let bench: serde_json::Value =
        serde_json::from_str(&bench).with_context(|| format!("{}", dir.display()))?;
    let estimates: serde_json::Value =
        serde_json::from_str(&estimates).with_context(|| format!("{}", dir.display()))?;
    let id = bench["full_id"]
        .as_str()
        .context("benchmark.json has no full_id")?
        .to_string();
    let median_ns = estimates["median"]["point_estimate"]
        .as_f64()
        .context("estimates.json has no median")?;
    Ok(Some(Measured { id, median_ns }))
}

fn time_text(ns: f64) -> String {
    if ns < 1_000.0 {
        format!("{ns:.0} ns")
    } else if ns < 1_000_000.0 {
        format!("{:.1} µs", ns / 1e3)
    } else {
        format!("{:.2} ms", ns / 1e6)
    }
}

/// One timed harness run: (wall seconds end to end, trial-phase seconds, peak RSS KiB).
fn timed_run(root: &Path, args: &[&str], out: &Path) -> anyhow::Result<(f64, f64, Option<u64>)> {
    let started = Instant::now();
    let mut all: Vec<&str> = args.to_vec();
    let out_text = out.to_string_lossy().into_owned();
    all.extend(["--out", &out_text, "--force", "--quiet"]);
    let status =
        std::process::Command::new(crate::tools::target_dir(root)?.join("release/harness"))
            .current_dir(root)
            .args(&all)
            .status()
            .context("cannot start target/release/harness")?;
    let wall = started.elapsed().as_secs_f64();
    if !status.success() {
        bail!("harness {} failed", all.join(" "));
    }
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("meta.json"))?)?;
    Ok((
        wall,
        meta["trials_seconds"].as_f64().unwrap_or(f64::NAN),
        meta["peak_rss_kib"].as_u64(),
    ))
}

/// Seeds each planner target runs for its median over seeds.
const PER_SEED_TRIALS: u32 = 1000;

/// Each planner target's median over seeds of one run's CPU time (the harness's `cpu_us`, one
/// thread, [`PER_SEED_TRIALS`] seeds), the median of three runs, in nanoseconds by goal id.
fn per_seed_medians<'a>(
    root: &Path,
    goals: &'a [Goal],
    scratch: &Path,
) -> anyhow::Result<BTreeMap<&'a str, f64>> {
    let timed: Vec<(&Goal, &PerSeed)> = goals
        .iter()
        .filter_map(|g| g.per_seed.as_ref().map(|p| (g, p)))
        .collect();
    let mut scenarios: Vec<&str> = timed.iter().map(|(_, p)| p.scenario.as_str()).collect();
    scenarios.sort_unstable();
    scenarios.dedup();
    let file = |name: &str| {
        root.join(format!("scenarios/{name}.toml"))
            .to_string_lossy()
            .into_owned()
    };
    let mut experiment = format!(
        "name = \"per-seed\"\nseed = 1\ntrials = {PER_SEED_TRIALS}\nscenarios = {:?}\n",
        scenarios.iter().map(|s| file(s)).collect::<Vec<_>>()
    );
    let params_file = root.join(BENCH_PARAMS);
    let params: toml::Table = std::fs::read_to_string(&params_file)
        .with_context(|| format!("{}", params_file.display()))?
        .parse()
        .with_context(|| format!("{}", params_file.display()))?;
    for (_, p) in &timed {
        let mut entry = params
            .get(&p.scenario)
            .and_then(|planners| planners.get(&p.planner))
            .and_then(|t| t.as_table().cloned())
            .unwrap_or_default();
        entry.insert("id".into(), p.planner.as_str().into());
        entry.insert("scenarios".into(), vec![file(&p.scenario)].into());
        let _ = write!(experiment, "\n[[planners]]\n{entry}");
    }
    let experiment_file = scratch.join("per-seed.toml");
    std::fs::write(&experiment_file, experiment)?;
    let exp = experiment_file.to_string_lossy().into_owned();
    let out = scratch.join("per-seed");
    let out_text = out.to_string_lossy().into_owned();
    let mut runs: BTreeMap<&str, Vec<f64>> = BTreeMap::new();
    for _ in 0..3 {
        timed_run(root, &["run", "--experiment", &exp, "--threads", "1"], &out)?;
        let report =
            std::process::Command::new(crate::tools::target_dir(root)?.join("release/harness"))
                .args(["report", &out_text])
                .output()
                .context("cannot start target/release/harness")?;
        if !report.status.success() {
            bail!(
                "harness report {out_text} failed: {}",
                String::from_utf8_lossy(&report.stderr)
            );
        }
        let summary = out.join("summary.csv");
        let text =
            std::fs::read_to_string(&summary).with_context(|| format!("{}", summary.display()))?;
        for (goal, p) in &timed {
            let planner = &p.planner;
            // scenario,planner,metric,n,mean,sd,median,...: no field here holds a comma.
            let median_us = text
                .lines()
                .map(|line| line.split(',').collect::<Vec<_>>())
                .find(|f| {
                    f.len() > 6
                        && f[0] == p.scenario
                        && f[1] == planner.as_str()
                        && f[2] == "cpu_us"
                })
                .and_then(|f| f[6].parse::<f64>().ok())
                .with_context(|| {
                    format!(
                        "{}: no cpu_us median for {planner} on {}",
                        summary.display(),
                        p.scenario
                    )
                })?;
            runs.entry(goal.id.as_str())
                .or_default()
                .push(median_us * 1e3);
        }
    }
    Ok(runs.into_iter().map(|(id, v)| (id, median(v))).collect())
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Harness measurements: 100 000 `dccppa-code` trials end to end on 2 threads, and `rrt` on
/// forest-12 with 1 and 2 threads; each the median of three runs.
fn harness_section(root: &Path, scratch: &Path, md: &mut String) -> anyhow::Result<()> {
    let (wall, peak_mb) = end_to_end(root, scratch)?;
    let per_threads = thread_scaling(root, scratch)?;
    let speedup = per_threads[0] / per_threads[1];
    let _ = writeln!(md, "## The harness\n");
    let _ = writeln!(
        md,
        "Each the median of three runs of `target/release/harness`.\n"
    );
    let _ = writeln!(md, "| measurement | median | target | met |");
    let _ = writeln!(md, "| --- | ---: | ---: | :---: |");
    let yes = |ok: bool| if ok { "yes" } else { "no" };
    let _ = writeln!(
        md,
        "| 100 000 trials of `dccppa-code` on `paper-code`, 2 threads, end to end (process start \
            to CSV written) | {wall:.2} s | < 2 s | {} |",
        yes(wall < 2.0)
    );
    let _ = match peak_mb {
        Some(mb) => writeln!(
            md,
            "| peak resident memory of that run (no `--paths`) | {mb:.0} MB | < 200 MB | {} |",
            yes(mb < 200.0)
        ),
        None => writeln!(
            md,
            "| peak resident memory of that run | not reported on this platform | < 200 MB | – |"
        ),
    };
    let _ = writeln!(
        md,
        "| `rrt` on `forest-12`, 20 000 trials: trial phase 1 thread / 2 threads | {:.2} s / \
            {:.2} s = {speedup:.2}× | ≥ 1.8× | {} |\n",
        per_threads[0],
        per_threads[1],
        yes(speedup >= 1.8)
    );
    if speedup < 1.8 {
        let _ = writeln!(
            md,
            "The speed-up is short of the target because each trial's bookkeeping (metrics, \
                validation, journal \
             line) runs on the workers while one thread writes the journal: with one worker that \
             writer has the \
             second core to itself, with two it shares them.\n"
        );
    }
    Ok(())
}

/// 100 000 `dccppa-code` trials on 2 threads, end to end: the median wall time of three runs and
/// the largest peak memory, MB.
fn end_to_end(root: &Path, scratch: &Path) -> anyhow::Result<(f64, Option<f64>)> {
    let mut dccppa = super::scale::DCCPPA_CODE_RUN.to_vec();
    dccppa.extend(["--trials", "100000"]);
    let mut walls = Vec::new();
    let mut rss = Vec::new();
    for _ in 0..3 {
        let (wall, _, peak) = timed_run(root, &dccppa, &scratch.join("dccppa"))?;
        walls.push(wall);
        rss.extend(peak);
    }
    let peak_mb = rss.iter().copied().max().map(|k| k as f64 / 1024.0);
    Ok((median(walls), peak_mb))
}

/// `rrt` on forest-12, 20 000 trials: the median trial-phase time of three runs on 1 and on 2
/// threads, seconds.
fn thread_scaling(root: &Path, scratch: &Path) -> anyhow::Result<[f64; 2]> {
    let experiment = scratch.join("rrt-forest.toml");
    let forest = root.join("scenarios/forest-12.toml");
    std::fs::write(
        &experiment,
        format!(
            "name = \"rrt-forest\"\nseed = 1\ntrials = 20000\nscenarios = \
                [{:?}]\n\n[[planners]]\nid = \"rrt\"\nstep = 5.0\ngoal_bias = 0.05\n",
            forest.to_string_lossy()
        ),
    )?;
    let exp = experiment.to_string_lossy().into_owned();
    let mut per_threads = [0.0; 2];
    for (slot, threads) in per_threads.iter_mut().zip(["1", "2"]) {
        let mut t = Vec::new();
        for _ in 0..3 {
            let args = ["run", "--experiment", &exp, "--threads", threads];
            t.push(timed_run(root, &args, &scratch.join("rrt"))?.1);
        }
        *slot = median(t);
    }
    Ok(per_threads)
}

/// Entry point: the report, with the harness's own timed runs unless `skip_harness`.
pub fn run(root: &Path, skip_harness: bool) -> anyhow::Result<()> {
    let goals = read_goals(root)?;
    let measured = read_criterion(root)?;
    let by_id: BTreeMap<&str, f64> = measured
        .iter()
        .map(|m| (m.id.as_str(), m.median_ns))
        .collect();
    // The harness's runs write their results here, removed when the report is written.
    let scratch = std::env::temp_dir().join(format!("bench-report-{}", std::process::id()));
    let per_seed = if skip_harness {
        BTreeMap::new()
    } else {
        crate::tools::harness(root, &["--version"])?; // builds target/release/harness
        std::fs::create_dir_all(&scratch)?;
        per_seed_medians(root, &goals, &scratch)?
    };
    let mut md = String::new();
    header(&mut md);
    targets(&goals, &by_id, &per_seed, &mut md);
    if skip_harness {
        let _ = writeln!(
            md,
            "## The harness\n\nNot measured in this run (`--skip-harness`).\n"
        );
    } else {
        harness_section(root, &scratch, &mut md)?;
        let _ = std::fs::remove_dir_all(&scratch);
        super::scale::run(root)?;
        let _ = writeln!(
            md,
            "Run, merge and report at 10^5 to 4·10^6 trials, with peak memory: \
             [`scale.md`](scale.md).\n"
        );
    }
    settings(root, &measured, &mut md)?;
    every_benchmark(&measured, &mut md);
    let out: PathBuf = root.join("results/bench");
    std::fs::create_dir_all(&out)?;
    scaling(&measured, &by_id, &mut md);
    scaling_charts(&by_id, &out, &mut md)?;
    std::fs::write(out.join("README.md"), md)?;
    println!("wrote {}", out.join("README.md").display());
    Ok(())
}

/// The title, the machine and commit, and how to rerun.
fn header(md: &mut String) {
    let commit = crate::tools::command_output("git", &["rev-parse", "HEAD"])
        .unwrap_or_else(|| "unknown".into());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let _ = writeln!(md, "# Benchmarks\n");
    let _ = writeln!(
        md,
        "Generated by `cargo xtask bench-report` from criterion's output files and timed harness \
            runs. Machine: {} \
         ({cores} cores). Commit `{commit}`. Criterion's medians, single thread unless stated, \
         release build. These \
         machines are noisy: compare figures measured in one run.\n",
        crate::tools::cpu_model()
    );
    let _ = writeln!(
        md,
        "Rerun: `cargo bench --workspace` (about ten minutes on 2 cores; `-- --quick` for a rough \
            pass), then `cargo xtask bench-report`. One crate: `cargo bench -p rrt`.\n"
    );
}

/// Every goal beside its criterion figure, its median over seeds and the peers', then what limits
/// each target missed.
fn targets(
    goals: &[Goal],
    by_id: &BTreeMap<&str, f64>,
    per_seed: &BTreeMap<&str, f64>,
    md: &mut String,
) {
    let _ = writeln!(md, "## Targets\n");
    let _ = writeln!(
        md,
        "A planner benchmark's criterion figure is the median of criterion's samples, each the \
            mean time of runs \
         cycling over 256 seeds: it estimates the mean run over seeds, long runs included. The \
         peers' figures are \
         medians over seeds, run by run, so for the planners the report also gives that \
         statistic, measured by the \
         harness ({PER_SEED_TRIALS} seeds, one thread, the CPU time of each `plan` call, the \
         median of three runs). \
         It is no kinder: each run is timed alone, with the harness's two reads of the thread's \
         CPU clock and \
         whatever its work between trials left in the caches. `met` compares the criterion figure \
         with the \
         target.\n"
    );
    let _ = writeln!(
        md,
        "| benchmark | what | criterion | median over seeds | target | met | peers \
            (docs/peers.md, same kind of machine) |"
    );
    let _ = writeln!(md, "| --- | --- | ---: | ---: | ---: | :---: | --- |");
    for goal in goals {
        let (median, met) = match (by_id.get(goal.id.as_str()), goal_met(goal, by_id)) {
            (Some(&ns), met) => (
                time_text(ns),
                met.map_or("–", |ok| if ok { "yes" } else { "no" }),
            ),
            (None, _) => ("not run".to_string(), "–"),
        };
        let target = match (&goal.against, goal.max_ratio, goal.target_ns) {
            (Some(other), Some(r), _) => {
                let ratio = by_id
                    .get(goal.id.as_str())
                    .zip(by_id.get(other.as_str()))
                    .map_or("not run".to_string(), |(a, b)| format!("{:.2}", a / b));
                format!("≤ {r} × `{other}` (ratio {ratio})")
            }
            (_, _, Some(t)) => format!("≤ {}", time_text(t)),
            _ => "–".to_string(),
        };
        let over_seeds = match (&goal.per_seed, per_seed.get(goal.id.as_str())) {
            (Some(_), Some(&ns)) => time_text(ns),
            (Some(_), None) => "not run".to_string(),
            (None, _) => "–".to_string(),
        };
        let _ = writeln!(
            md,
            "| `{}` | {} | {median} | {over_seeds} | {target} | {met} | {} |",
            goal.id, goal.what, goal.peers
        );
    }
    md.push('\n');
    let missed: Vec<&Goal> = goals
        .iter()
        .filter(|g| goal_met(g, by_id) == Some(false))
        .collect();
    if !missed.is_empty() {
        let _ = writeln!(md, "Targets not met, and what limits them:\n");
        for g in missed {
            let _ = writeln!(md, "- `{}`: {}.", g.id, g.limit);
        }
        md.push('\n');
    }
}

/// Whether a goal's target is met: its median against `target_ns`, or its ratio to the
/// `against` benchmark against `max_ratio`; `None` when it has no target or was not run.
fn goal_met(goal: &Goal, by_id: &BTreeMap<&str, f64>) -> Option<bool> {
    let ns = *by_id.get(goal.id.as_str())?;
    match (&goal.against, goal.max_ratio, goal.target_ns) {
        (Some(other), Some(r), _) => Some(ns / by_id.get(other.as_str())? <= r),
        (_, _, Some(t)) => Some(ns <= t),
        _ => None,
    }
}

/// Every criterion median.
fn every_benchmark(measured: &[Measured], md: &mut String) {
    let _ = writeln!(md, "## Every benchmark\n");
    let _ = writeln!(md, "| benchmark | median |");
    let _ = writeln!(md, "| --- | ---: |");
    for m in measured {
        let _ = writeln!(md, "| `{}` | {} |", m.id, time_text(m.median_ns));
    }
    md.push('\n');
}

/// The criterion groups of `harness/benches/planners.rs`: one per map, named by it.
const PLANNER_GROUPS: [&str; 3] = ["paper-code", "forest-12", "forest-12-dubins"];

/// The experiment whose planners the settings table compares with the benchmarks'.
const CURVATURE: &str = "scenarios/curvature.toml";

/// `step 5, goal_bias 0.05` from a table of parameters (`defaults` when empty), `simplify`
/// left out: it runs outside the timed `plan` call.
fn params_text(params: &toml::Table) -> String {
    let shown: Vec<String> = params
        .iter()
        .filter(|(k, _)| !["id", "label", "scenarios", "simplify"].contains(&k.as_str()))
        .map(|(k, v)| format!("{k} {v}"))
        .collect();
    if shown.is_empty() {
        "defaults".to_string()
    } else {
        shown.join(", ")
    }
}

/// Each planner benchmark's settings beside those `results/curvature/` runs the same planner on
/// the same map with, so a reader sees when one name was measured two ways.
fn settings(root: &Path, measured: &[Measured], md: &mut String) -> anyhow::Result<()> {
    let read = |file: &str| -> anyhow::Result<toml::Table> {
        let path = root.join(file);
        std::fs::read_to_string(&path)
            .with_context(|| format!("{}", path.display()))?
            .parse()
            .with_context(|| format!("{}", path.display()))
    };
    let bench = read(BENCH_PARAMS)?;
    let curvature = read(CURVATURE)?;
    let runs: Vec<&toml::Table> = curvature
        .get("planners")
        .and_then(|p| p.as_array())
        .map(|a| a.iter().filter_map(|p| p.as_table()).collect())
        .unwrap_or_default();
    let _ = writeln!(
        md,
        "## Settings
"
    );
    let _ = writeln!(
        md,
        "Each planner benchmark runs its registry defaults with `{BENCH_PARAMS}` over them; \
         beside it, every run of the same planner on the same map in `results/curvature/` \
         (`{CURVATURE}`), \"differs\" where the settings that shape the timed run are not the \
         same (`simplify` runs outside it). A planner stopped at its first solution is named \
         `<id>-first` in both.\n"
    );
    let _ = writeln!(md, "| benchmark | settings here | in results/curvature/ |");
    let _ = writeln!(md, "| --- | --- | --- |");
    for m in measured {
        let Some((map, label)) = m.id.split_once('/') else {
            continue;
        };
        if !PLANNER_GROUPS.contains(&map) {
            continue;
        }
        let id = label.trim_end_matches("-first");
        let here = bench
            .get(map)
            .and_then(|t| t.get(id))
            .and_then(|t| t.as_table().cloned())
            .unwrap_or_default();
        let there: Vec<String> = runs
            .iter()
            .filter(|p| {
                p.get("id").and_then(|v| v.as_str()) == Some(id)
                    && p.get("scenarios")
                        .and_then(|v| v.as_array())
                        .is_some_and(|s| {
                            s.iter().any(|f| f.as_str() == Some(&format!("{map}.toml")))
                        })
            })
            .map(|p| {
                let name = p.get("label").and_then(|v| v.as_str()).unwrap_or(id);
                let same = params_text(p) == params_text(&here);
                let mark = if same { "" } else { " (differs)" };
                format!("`{name}`: {}{mark}", params_text(p))
            })
            .collect();
        let there = if there.is_empty() {
            "–".to_string()
        } else {
            there.join("; ")
        };
        let _ = writeln!(md, "| `{}` | {} | {there} |", m.id, params_text(&here));
    }
    md.push('\n');
    Ok(())
}

/// The scaling charts, written into `out` and shown in the report.
fn scaling_charts(by_id: &BTreeMap<&str, f64>, out: &Path, md: &mut String) -> anyhow::Result<()> {
    for (family, file, caption, x_desc) in [
        (
            "scaling",
            "scaling-obstacles.svg",
            "Median time against the number of obstacles (log-log)",
            "obstacles in the forest (log scale)",
        ),
        (
            "nearest",
            "scaling-nearest.svg",
            "Median nearest-vertex query time against the points held (log-log)",
            "points in the structure (log scale)",
        ),
    ] {
        let lines = super::charts::lines(by_id, family);
        if lines.is_empty() {
            continue;
        }
        super::charts::draw(&out.join(file), caption, x_desc, &lines)?;
        let _ = writeln!(md, "![{caption}]({file})\n");
    }
    Ok(())
}

/// The obstacle-scaling benchmarks as a table by obstacle count.
fn scaling(measured: &[Measured], by_id: &BTreeMap<&str, f64>, md: &mut String) {
    if !measured.iter().any(|m| m.id.starts_with("scaling/")) {
        return;
    }
    let _ = writeln!(md, "## Scaling with the number of obstacles\n");
    let _ = writeln!(
        md,
        "Forests of equal circles covering 10 % of [0, 100]² \
            (`scenario::generate::forest_problem`). From 32 \
         obstacles on (`collision::world::BROAD_PHASE_MIN`), queries go through the broad-phase \
         grid.\n"
    );
    let _ = writeln!(md, "| obstacles | segment_free | rrt | prm |");
    let _ = writeln!(md, "| ---: | ---: | ---: | ---: |");
    for n in ["10", "100", "1000", "10000"] {
        let cell = |kind: &str| {
            by_id
                .get(format!("scaling/{kind}/{n}").as_str())
                .map_or("–".to_string(), |&ns| time_text(ns))
        };
        let _ = writeln!(
            md,
            "| {n} | {} | {} | {} |",
            cell("segment_free"),
            cell("rrt"),
            cell("prm")
        );
    }
    md.push('\n');
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The goals file reads, names each benchmark once, and every scenario it times a planner
    /// on is a shipped scenario file.
    #[test]
    fn the_goals_file_reads_and_names_shipped_scenarios() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
        let goals = read_goals(root).unwrap();
        let mut ids: Vec<&str> = goals.iter().map(|g| g.id.as_str()).collect();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), goals.len(), "a benchmark named twice");
        for (goal, p) in goals
            .iter()
            .filter_map(|g| g.per_seed.as_ref().map(|p| (g, p)))
        {
            let file = root.join(format!("scenarios/{}.toml", p.scenario));
            assert!(file.is_file(), "{}: no {}", goal.id, file.display());
        }
    }
}
