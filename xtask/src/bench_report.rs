//! `cargo xtask bench-report`: results/bench/README.md from criterion's own output files and
//! from timed harness runs, every median next to its target and the peers' figure.
//!
//! Design choice: the report only reads what the tools wrote (criterion's
//! `target/criterion/**/new/{benchmark,estimates}.json`, the harness's `meta.json`), so its
//! numbers are exactly those measurements; the targets and peer figures are the and
//! `docs/peers.md`'s, quoted with their source.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, bail};

/// A target and what the peers measured, for one criterion benchmark id.
struct Goal {
    id: &'static str,
    what: &'static str,
    /// Largest acceptable median, nanoseconds.
    target_ns: Option<f64>,
    peers: &'static str,
    /// What bounds the time, said when the target is missed.
    limit: &'static str,
    /// For a planner the peers timed run by run: how the harness runs it for the median over
    /// seeds, the peers' statistic.
    per_seed: Option<PerSeed>,
}

/// A planner run by the harness, one trial per seed: its scenario (a file under `scenarios/`) and
/// its id; its parameters are those its criterion benchmark gives it ([`BENCH_PARAMS`]).
struct PerSeed {
    scenario: &'static str,
    planner: &'static str,
}

/// The planner benchmarks' parameters by scenario and planner id, shared with them.
const BENCH_PARAMS: &str = "harness/benches/planners.toml";

const GOALS: &[Goal] = &[
    Goal {
        id: "forest-12/rrt",
        what: "RRT to the first solution (range 5, goal bias 0.05)",
        target_ns: Some(40_000.0),
        peers: "oxmpl 0.10 ms, OMPL 0.22 ms",
        limit: "about 205 iterations (median) of roughly 140 ns each (the machine runs at 2.0 GHz). Once the tree has 64 vertices the nearest query is screened in `f32` (`nearest/screen.rs`: two vectors of four through glam's `Vec4`, a proven tolerance, the few points it cannot rule out measured again in `f64`): about 0.35 ns a vertex and 40 ns a query fixed, against 1 ns a vertex for the exact scan, which smaller trees keep (in two interleaved chains); the world's segment test about 28 ns on forest-12's steps in a one-off micro-benchmark (the twelve disks screened by their boxes in `f32`, four to a vector, the exact test run only on the one disk in thirty whose box the segment's box meets; grouped by place and evaluated whole without branches they took about 40 ns; `scaling/segment_free/10` went from 30 to 19 ns, rrt from 32.0 to 28.2 µs in one A/B run). Starting the tree and its grid with room for 256 vertices took off the reallocations (42.4 → 40.3 µs in one run), inlining the small functions the planners call across crates 1.8 µs more, the screen 38.1 → 33.2 µs. Earlier tries the screen supersedes: scans keeping several `f64` minima (eight lanes and two passes: 42.3 → 52.2 µs), and an `f32` first pass written for the compiler to vectorise (53 ns fixed: rrt 38.0 → 39.5 µs; the compiler vectorised across each point's x and y, not across points). Wider vectors do not help as the code stands: built for AVX2 (x86-64-v3) rrt measured 37.9 µs, and 16 lanes a block instead of 8 gave no clear change (rrt 32.1 to 33.0, rrt-star 50.9 to 53.7 µs in four runs)",
        per_seed: Some(PerSeed {
            scenario: "forest-12",
            planner: "rrt",
        }),
    },
    Goal {
        id: "forest-12/prm",
        what: "PRM to the first solution",
        target_ns: Some(100_000.0),
        peers: "oxmpl 0.115 ms (tuned budget), OMPL 2.5 ms",
        limit: "",
        per_seed: Some(PerSeed {
            scenario: "forest-12",
            planner: "prm",
        }),
    },
    Goal {
        id: "dubins/distance",
        what: "the length of the shortest Dubins path between two states (every word considered; the Dubins distance a nearest-vertex search asks for), radius 1, random poses in [0, 100]²",
        target_ns: Some(150.0),
        peers: "a well-known Rust crate about 283 ns",
        limit: "from two states, the two sine-cosine pairs come first (ours, fdlibm's algorithm: about 40 ns of the query; glibc's `sincos` took 25 ns each). The rest, about 108 ns measured on prepared states: LSL's and RSR's outer arcs add up to the heading change or a full turn more, decided by signs of cross products, so they take no arctangent; LSR and RSL are pruned first by the straight run and the least turn, then by the quarter turn their first arc lies in (signs again), leaving 0.66 arctangents a query (ours, 21 ns; from 2.14 of glibc's at 29–39 ns); no three-arc word beyond 6.5 radii. Tried and dropped, measured: a rough polynomial arctangent as a second bound (worse once the quarter bound ran), all four two-arc words evaluated without branches (168 ns prepared), LSL and RSR from the circle centres in world coordinates (144 ns prepared), the two sine-cosine pairs in one two-lane pass (no gain), selects hinted unpredictable (no gain), inlining the per-word functions (slower each time it was tried)",
        per_seed: None,
    },
    Goal {
        id: "dubins/distance-prepared",
        what: "the same between prepared states (headings' sines and cosines at hand, as a tree keeps its vertices)",
        target_ns: Some(150.0),
        peers: "–",
        limit: "as `dubins/distance`, without its two sine-cosine pairs",
        per_seed: None,
    },
    Goal {
        id: "forest-12/rrt-connect",
        what: "RRT-Connect to the first solution (range 5)",
        target_ns: Some(10_000.0),
        peers: "oxmpl 0.021 ms, OMPL 0.043 ms",
        limit: "about 86 extensions (median) of roughly 110 ns each: the nearest-vertex scan (24 % of the run) and the extension's own arithmetic, the segment's square root and division (19 %), the twelve disk tests of a piece (29 %, since they are screened by their boxes in `f32`: 9.64 → 9.26 µs in one A/B run), sampling (7 %). Straight steering drives a `Segment` (start, direction, length) instead of the general three-piece curve, so an extension takes no arctangent and no walk over pieces (21.4 → 12.2 µs); trees start with room for 128 vertices (12.2 → 11.8; 256 since, for RRT*'s trees); the small functions called across crates are inlined, a polyline tree keeps no curves and a path is allocated once (11.8 → 9.7). Trees this small are scanned exactly, in two interleaved chains (10.0 → 9.6 µs in one run; screening them in `f32` cost 10.2). Tried and dropped: per-cell bit masks of the disks (tried again with the `f32` screen in place: rrt-connect 9.6 → 11.3 µs, and masks choosing the groups instead 13.3), testing only a segment's candidates (12.2 → 13.3 µs: their loops branch where the batch does not; the box screen that has since replaced the batch also tests only candidates, but finds them with one vector comparison per four disks and leaves about one disk in thirty), disks in groups of two instead of four (3 % faster here, but rrt-star 5 % and prm 13 % slower), and whole-program optimisation (fat LTO, one codegen unit: mixed, rrt and rrt-star slower)",
        per_seed: Some(PerSeed {
            scenario: "forest-12",
            planner: "rrt-connect",
        }),
    },
    Goal {
        id: "forest-12/rrt-star",
        what: "RRT* to its first solution (range 5, goal bias 0.05)",
        target_ns: Some(50_000.0),
        peers: "cu-rrt-star 0.08 ms, OMPL about 1.9 ms",
        limit: "about 210 iterations (median) of roughly 0.23 µs over a tree growing to ~150 vertices, 1.7 times RRT's 28 µs on the same iterations (the vertices are the same; only parents differ). The nearest query, screened in `f32` with its runner-up kept (30 % of the run, about 0.35 ns a vertex and 40 ns a query fixed), the disk tests (16 %; 20 % before they were screened by their boxes in `f32`, which took the run from 52.3 to 48.4 µs in one A/B run), RRT*'s own work the rest: timed without radius queries (wrong answers, timing only) the run takes 39.9 µs, so the ~34 radius queries a run the runner-up cannot settle, with their parent choices and rewiring, cost about 11 µs, some 330 ns each (their filter over the nearest scan's distances, about 110 ns, 1.7 candidates' distances, 32 extra collision checks a run, subtree cost updates). Steps: straight steering's `Segment` (108 → 87 µs); child lists linked through the vertices (87.9 → 79.1); inlining across crates (→ 76.5); the runner-up's clearance settling 77 % of radius queries (77 → 69.9, every truncated step being one); the radius without its logarithm while it is surely `step` (→ 67.8); radius queries scanning up to 256 vertices (71.5 → 66.6 in one A/B run). Then, one run each: the `f32` screen, and radius queries filtered by the nearest scan's distances (66.7 → 56.5); the skip test without a square root (→ 56.1); the index search over whole blocks (→ 54.3); cost lists and screen columns allocated once (→ 52.1); trees with room for 256 vertices (→ 51.0); the radius passed whole (→ 50.3). Tried and dropped: recomputing the screen's distances instead of keeping them (56.8 against 54.6), a fast path for a lone candidate, cost lists inlined, the goal's distance measured once (no change beyond noise), per-cell bit masks of the disks (rrt-star 51.0 → 54.0 µs, rrt-connect 9.6 → 11.3). Changes that should not matter (a sort skipped when already sorted) moved it by up to 1.5 µs, so differences below that are layout, not cause. Later ablations (timing only, wrong answers, base 51.3 µs in that run): without the unsettled radius queries 43.3 µs, of which their filter is 3.5 µs and parent choice with rewiring 4.6 µs (per run about 22 parent-choice and 9 rewiring checks, 9 subtree updates); cut down to RRT's own steps on the steered tree 39.4 µs against RRT's 32.1, and no one part of that gap stands out (the plain nearest query for the clearance one, the goal's distance once, `Screen::nearest` inlined, segments that keep their exact end: each under 0.5 µs). Also dropped, no gain: the radius query's squared distances reused for both directions (51.9), candidates and rewiring pre-filtered by cost (52.5), the rare many-neighbour path out of line (51.1), an exact runner-up scan below 64 vertices (45 against 40 ns at 16 points), scans up to 384 or 512 vertices (51.1, 51.5), one codegen unit (58.7)",
        per_seed: Some(PerSeed {
            scenario: "forest-12",
            planner: "rrt-star",
        }),
    },
    Goal {
        id: "forest-12-dubins/rrt-connect-dubins",
        what: "RRT-Connect with Dubins curves (ρ = 1) to the first solution (range 5)",
        target_ns: Some(250_000.0),
        peers: "OMPL 1.26 ms (with assertion aborts in some runs)",
        limit: "",
        per_seed: Some(PerSeed {
            scenario: "forest-12-dubins",
            planner: "rrt-connect-dubins",
        }),
    },
    Goal {
        id: "paper-code/dccppa-code",
        what: "the original DCCPPA script, 100× faster than Python",
        target_ns: Some(900.0),
        peers: "Python original 0.09 ms",
        limit: "every pass depends on the point before: its κ (three square roots and divisions) and its step (one of each) form a chain of roughly 90 cycles, so the ~38 passes take about 1.3 µs; 0.9 µs needs the straight runs between jumps evaluated ahead, several points at once",
        per_seed: None,
    },
    Goal {
        id: "paper-code/prm-code",
        what: "the original PRM script, 100× faster than Python",
        target_ns: Some(137_000.0),
        peers: "Python original 13.7 ms",
        limit: "",
        per_seed: None,
    },
    Goal {
        id: "paper-code/rrt-code",
        what: "the original RRT script, 100× faster than Python",
        target_ns: Some(910_000.0),
        peers: "Python original 91 ms",
        limit: "",
        per_seed: None,
    },
];

struct Measured {
    id: String,
    median_ns: f64,
}

fn read_criterion(root: &Path) -> anyhow::Result<Vec<Measured>> {
    let base = root.join("target/criterion");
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

fn command_output(program: &str, args: &[&str]) -> Option<String> {
    let out = std::process::Command::new(program).args(args).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown".to_string())
}

/// One timed harness run: (wall seconds end to end, trial-phase seconds, peak RSS KiB).
fn timed_run(root: &Path, args: &[&str], out: &Path) -> anyhow::Result<(f64, f64, Option<u64>)> {
    let started = Instant::now();
    let mut all: Vec<&str> = args.to_vec();
    let out_text = out.to_string_lossy().into_owned();
    all.extend(["--out", &out_text, "--force", "--quiet"]);
    let status = std::process::Command::new(root.join("target/release/harness"))
        .current_dir(root)
        .args(&all)
        .status()
        .context("cannot start target/release/harness")?;
    let wall = started.elapsed().as_secs_f64();
    if !status.success() {
        bail!("harness {} failed", all.join(" "));
    }
    let meta: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("meta.json"))?)?;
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
fn per_seed_medians(root: &Path, scratch: &Path) -> anyhow::Result<BTreeMap<&'static str, f64>> {
    let timed: Vec<(&Goal, &PerSeed)> = GOALS
        .iter()
        .filter_map(|g| g.per_seed.as_ref().map(|p| (g, p)))
        .collect();
    let mut scenarios: Vec<&str> = timed.iter().map(|(_, p)| p.scenario).collect();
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
            .get(p.scenario)
            .and_then(|planners| planners.get(p.planner))
            .and_then(|t| t.as_table().cloned())
            .unwrap_or_default();
        entry.insert("id".into(), p.planner.into());
        entry.insert("scenarios".into(), vec![file(p.scenario)].into());
        let _ = write!(experiment, "\n[[planners]]\n{entry}");
    }
    let experiment_file = scratch.join("per-seed.toml");
    std::fs::write(&experiment_file, experiment)?;
    let exp = experiment_file.to_string_lossy().into_owned();
    let out = scratch.join("per-seed");
    let out_text = out.to_string_lossy().into_owned();
    let mut runs: BTreeMap<&'static str, Vec<f64>> = BTreeMap::new();
    for _ in 0..3 {
        timed_run(root, &["run", "--experiment", &exp, "--threads", "1"], &out)?;
        let report = std::process::Command::new(root.join("target/release/harness"))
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
        let text = std::fs::read_to_string(&summary).with_context(|| format!("{}", summary.display()))?;
        for (goal, p) in &timed {
            let planner = p.planner;
            // scenario,planner,metric,n,mean,sd,median,...: no field here holds a comma.
            let median_us = text
                .lines()
                .map(|line| line.split(',').collect::<Vec<_>>())
                .find(|f| f.len() > 6 && f[0] == p.scenario && f[1] == planner && f[2] == "cpu_us")
                .and_then(|f| f[6].parse::<f64>().ok())
                .with_context(|| {
                    format!(
                        "{}: no cpu_us median for {planner} on {}",
                        summary.display(),
                        p.scenario
                    )
                })?;
            runs.entry(goal.id).or_default().push(median_us * 1e3);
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
    let dccppa = [
        "run",
        "--scenario",
        "scenarios/paper-code.toml",
        "--planner",
        "dccppa-code",
        "--trials",
        "100000",
        "--seed",
        "1",
        "--threads",
        "2",
    ];
    let mut walls = Vec::new();
    let mut rss = Vec::new();
    for _ in 0..3 {
        let (wall, _, peak) = timed_run(root, &dccppa, &scratch.join("dccppa"))?;
        walls.push(wall);
        rss.extend(peak);
    }
    let experiment = scratch.join("rrt-forest.toml");
    let forest = root.join("scenarios/forest-12.toml");
    std::fs::write(
        &experiment,
        format!(
            "name = \"rrt-forest\"\nseed = 1\ntrials = 20000\nscenarios = [{:?}]\n\n[[planners]]\nid = \"rrt\"\nstep = 5.0\ngoal_bias = 0.05\n",
            forest.to_string_lossy()
        ),
    )?;
    let exp = experiment.to_string_lossy().into_owned();
    let mut per_threads = BTreeMap::new();
    for threads in ["1", "2"] {
        let mut t = Vec::new();
        for _ in 0..3 {
            t.push(
                timed_run(
                    root,
                    &["run", "--experiment", &exp, "--threads", threads],
                    &scratch.join("rrt"),
                )?
                .1,
            );
        }
        per_threads.insert(threads, median(t));
    }
    let wall = median(walls);
    let peak_mb = rss.iter().copied().max().map(|k| k as f64 / 1024.0);
    let speedup = per_threads["1"] / per_threads["2"];
    let _ = writeln!(md, "## The harness\n");
    let _ = writeln!(md, "Each the median of three runs of `target/release/harness`.\n");
    let _ = writeln!(md, "| measurement | median | target | met |");
    let _ = writeln!(md, "| --- | ---: | ---: | :---: |");
    let _ = writeln!(
        md,
        "| 100 000 trials of `dccppa-code` on `paper-code`, 2 threads, end to end (process start to CSV written) | {wall:.2} s | < 2 s | {} |",
        if wall < 2.0 { "yes" } else { "no" }
    );
    match peak_mb {
        Some(mb) => {
            let _ = writeln!(
                md,
                "| peak resident memory of that run (no `--paths`) | {mb:.0} MB | < 200 MB | {} |",
                if mb < 200.0 { "yes" } else { "no" }
            );
        }
        None => {
            let _ = writeln!(
                md,
                "| peak resident memory of that run | not reported on this platform | < 200 MB | – |"
            );
        }
    }
    let _ = writeln!(
        md,
        "| `rrt` on `forest-12`, 20 000 trials: trial phase 1 thread / 2 threads | {:.2} s / {:.2} s = {speedup:.2}× | ≥ 1.8× | {} |\n",
        per_threads["1"],
        per_threads["2"],
        if speedup >= 1.8 { "yes" } else { "no" }
    );
    if speedup < 1.8 {
        let _ = writeln!(
            md,
            "The speed-up is short of the target because each trial's bookkeeping (metrics, validation, journal \
             line) runs on the workers while one thread writes the journal: with one worker that writer has the \
             second core to itself, with two it shares them.\n"
        );
    }
    Ok(())
}

/// Entry point.
pub fn run(root: &Path, args: &[String]) -> anyhow::Result<()> {
    let skip_harness = match args {
        [] => false,
        [flag] if flag == "--skip-harness" => true,
        _ => bail!("usage: cargo xtask bench-report [--skip-harness]"),
    };
    let measured = read_criterion(root)?;
    let by_id: BTreeMap<&str, f64> = measured.iter().map(|m| (m.id.as_str(), m.median_ns)).collect();
    // The harness's runs write their results here, removed when the report is written.
    let scratch = std::env::temp_dir().join(format!("bench-report-{}", std::process::id()));
    let per_seed = if skip_harness {
        BTreeMap::new()
    } else {
        super::harness(root, &["--version"])?; // builds target/release/harness
        std::fs::create_dir_all(&scratch)?;
        per_seed_medians(root, &scratch)?
    };
    let commit = command_output("git", &["rev-parse", "HEAD"]).unwrap_or_else(|| "unknown".into());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut md = String::new();
    let _ = writeln!(md, "# Benchmarks\n");
    let _ = writeln!(
        md,
        "Generated by `cargo xtask bench-report` from criterion's output files and timed harness runs. Machine: {} \
         ({cores} cores). Commit `{commit}`. Criterion's medians, single thread unless stated, release build. These \
         machines are noisy: compare figures measured in one run.\n",
        cpu_model()
    );
    let _ = writeln!(
        md,
        "Rerun: `cargo bench --workspace` (about ten minutes on 2 cores; `-- --quick` for a rough pass), then `cargo xtask bench-report`. One crate: `cargo bench -p rrt`.\n"
    );
    let _ = writeln!(md, "## Targets\n");
    let _ = writeln!(
        md,
        "A planner benchmark's criterion figure is the median of criterion's samples, each the mean time of runs \
         cycling over 256 seeds: it estimates the mean run over seeds, long runs included. The peers' figures are \
         medians over seeds, run by run, so for the planners the report also gives that statistic, measured by the \
         harness ({PER_SEED_TRIALS} seeds, one thread, the CPU time of each `plan` call, the median of three runs). \
         It is no kinder: each run is timed alone, with the harness's two reads of the thread's CPU clock and \
         whatever its work between trials left in the caches. `met` compares the criterion figure with the \
         target.\n"
    );
    let _ = writeln!(
        md,
        "| benchmark | what | criterion | median over seeds | target | met | peers (docs/peers.md, same kind of machine) |"
    );
    let _ = writeln!(md, "| --- | --- | ---: | ---: | ---: | :---: | --- |");
    for goal in GOALS {
        let (median, met) = match by_id.get(goal.id) {
            Some(&ns) => (
                time_text(ns),
                goal.target_ns.map_or("–", |t| if ns <= t { "yes" } else { "no" }),
            ),
            None => ("not run".to_string(), "–"),
        };
        let target = goal
            .target_ns
            .map_or("–".to_string(), |t| format!("≤ {}", time_text(t)));
        let over_seeds = match (&goal.per_seed, per_seed.get(goal.id)) {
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
    let missed: Vec<&Goal> = GOALS
        .iter()
        .filter(|g| matches!((by_id.get(g.id), g.target_ns), (Some(&ns), Some(t)) if ns > t))
        .collect();
    if !missed.is_empty() {
        let _ = writeln!(md, "Targets not met, and what limits them:\n");
        for g in missed {
            let _ = writeln!(md, "- `{}`: {}.", g.id, g.limit);
        }
        md.push('\n');
    }
    if skip_harness {
        let _ = writeln!(
            md,
            "## The harness\n\nNot measured in this run (`--skip-harness`).\n"
        );
    } else {
        harness_section(root, &scratch, &mut md)?;
        let _ = std::fs::remove_dir_all(&scratch);
    }
    let _ = writeln!(md, "## Every benchmark\n");
    let _ = writeln!(md, "| benchmark | median |");
    let _ = writeln!(md, "| --- | ---: |");
    for m in &measured {
        let _ = writeln!(md, "| `{}` | {} |", m.id, time_text(m.median_ns));
    }
    md.push('\n');
    let scaling: Vec<&Measured> = measured.iter().filter(|m| m.id.starts_with("scaling/")).collect();
    if !scaling.is_empty() {
        let _ = writeln!(md, "## Scaling with the number of obstacles\n");
        let _ = writeln!(
            md,
            "Forests of equal circles covering 10 % of [0, 100]² (`planner_core::generate::forest_problem`). From 32 \
             obstacles on (`planner_core::world::BROAD_PHASE_MIN`), queries go through the broad-phase grid.\n"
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
    let out: PathBuf = root.join("results/bench");
    std::fs::create_dir_all(&out)?;
    std::fs::write(out.join("README.md"), md)?;
    println!("wrote {}", out.join("README.md").display());
    Ok(())
}
