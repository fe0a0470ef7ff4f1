//! `harness import ompl FILE.log... --scenario FILE... --out DIR`: OMPL's benchmark runs as a
//! results directory of ours, to report them, or merge them with our runs of the same map.
//!
//! Design choice: a column is filled only from a property OMPL measured with the same meaning,
//! and left empty otherwise; nothing is estimated. `time` is OMPL's wall-clock time of `solve`,
//! so it goes to `wall_us` and `cpu_us` stays empty; OMPL counts no samples or collision checks,
//! so those are empty; `valid` is OMPL's own `correct solution` (we have no path to judge).
//! Planners are labelled `ompl:<name>` (`geometric_RRTConnect` is `ompl:RRTConnect`). The
//! scenario file OMPL's runs were on is required: it names the scenario, is copied beside the
//! rows as a run copies its own, gives the optimum for `length_ratio`, and its digest lets
//! `harness merge` put these runs beside ours on the same map.

use std::path::{Path, PathBuf};
use std::time::Duration;

use anyhow::{Context, bail};
use planner_core::Failure;
use reference::visibility::RoadmapCache;

use crate::experiment::{DEFAULT_BETA, ScenarioEntry};
use crate::figures::copy_scenarios;
use results::directory::{
    Identity, Meta, ScenarioIdentity, TRIALS_FILE, git_commit, write_atomically, write_meta,
    write_traces,
};
use results::ompl_log::{self, Log, LoggedPlanner};
use results::record::{TRIAL_HEADER, TraceRow, TrialRecord, TrialStatus, write_csv};
use results::{IMPORTED_ID, PlannerEntry};
use results::{Kind, SteeringKind};

/// What an import wrote.
#[derive(Debug, PartialEq, Eq)]
pub struct ImportReport {
    /// Experiments (scenarios) read.
    pub experiments: usize,
    /// Planners.
    pub planners: usize,
    /// Trial rows written.
    pub trials: usize,
}

/// The label of an OMPL planner: its name without OMPL's `geometric_` or `control_` prefix,
/// after `ompl:`.
pub fn label_of(name: &str) -> String {
    let bare = name
        .strip_prefix("geometric_")
        .or_else(|| name.strip_prefix("control_"))
        .unwrap_or(name);
    format!("ompl:{bare}")
}

/// The run properties a column of ours holds; a log's others are listed in `meta.json`
/// (`unmapped`), kept in the log only.
const MAPPED: [&str; 12] = [
    "time",
    "status",
    "solved",
    "graph states",
    "graph motions",
    "solution length",
    "solution clearance",
    "solution segments",
    "correct solution",
    "simplified solution length",
    "collision checks",
    "iterations",
];

/// How an import treats a log whose problem differs from its scenario file's.
#[derive(Clone, Copy, Debug, Default)]
pub struct ImportOptions {
    /// Import it anyway, with a warning in `meta.json` and the report's provenance.
    pub force: bool,
}

/// Imports the logs `files`, whose experiments are the scenarios of `scenario_files`, into `out`.
pub fn import(
    files: &[PathBuf],
    scenario_files: &[PathBuf],
    out: &Path,
    command: Vec<String>,
    options: ImportOptions,
) -> anyhow::Result<ImportReport> {
    let mut logs = Vec::new();
    for file in files {
        let text = std::fs::read_to_string(file)
            .with_context(|| format!("cannot read {}", file.display()))?;
        logs.push((file.clone(), ompl_log::parse(file, &text)?));
    }
    let mut scenarios = Vec::new();
    for path in scenario_files {
        scenarios.push(ScenarioEntry::load(path).map_err(|e| anyhow::anyhow!("{e}"))?);
    }
    let mut used: Vec<ScenarioEntry> = Vec::new();
    let mut planners: Vec<PlannerEntry> = Vec::new();
    let mut records = Vec::new();
    let mut traces = Vec::new();
    let roadmaps = RoadmapCache::shared();
    let (mut warnings, mut unmapped) = (Vec::new(), Vec::new());
    for (file, log) in &logs {
        let Some(scenario) = scenarios.iter().find(|s| s.scenario.name == log.experiment) else {
            bail!(
                "{}: experiment {:?} has no scenario; give the scenario file OMPL's runs were on \
                    with --scenario (its `name` must be {:?})",
                file.display(),
                log.experiment,
                log.experiment
            );
        };
        if used.iter().any(|s| s.scenario.name == log.experiment) {
            bail!(
                "{}: experiment {:?} is in two logs",
                file.display(),
                log.experiment
            );
        }
        for mismatch in mismatches(&log.setup, &scenario.scenario.problem) {
            let said = format!(
                "{}: {mismatch} of {}",
                file.display(),
                scenario.path.display()
            );
            if !options.force {
                bail!("{said}; give the scenario OMPL's runs were on, or --force to import anyway");
            }
            warnings.push(format!("imported with --force: {said}"));
        }
        used.push(scenario.clone());
        let limit = results::directory::DEFAULT_OPTIMUM_TIME_LIMIT_MS;
        warnings.extend(scenario.compute_optimum(&roadmaps, Duration::from_millis(limit)));
        let optimum = scenario.optimal_length(&roadmaps);
        let clearance_known = clearance_measured(log);
        for planner in &log.planners {
            let label = unique_label(&planners, &log.experiment, &label_of(&planner.name));
            add_planner(&mut planners, &label, planner, &log.experiment);
            for (name, _) in &planner.properties {
                if !MAPPED.contains(&name.as_str()) && !unmapped.contains(name) {
                    unmapped.push(name.clone());
                }
            }
            for run in 0..planner.runs.len() {
                let mut record = record_of(log, planner, run, &label, optimum)
                    .with_context(|| format!("{}: {} run {run}", file.display(), planner.name))?;
                if !clearance_known {
                    record.min_clearance = None;
                }
                records.push(record);
                traces.extend(progress_of(planner, run, &log.experiment, &label));
            }
        }
    }
    let identity = identity_of(&logs, &used, planners);
    let notes = Notes { warnings, unmapped };
    write_results(
        out,
        &identity,
        (&records, &traces),
        &used,
        &logs,
        command,
        notes,
    )?;
    Ok(ImportReport {
        experiments: logs.len(),
        planners: identity.planners.len(),
        trials: records.len(),
    })
}

/// Where the log's problem, as its setup block prints it, is not the scenario's: each as "the
/// log's start (5, 5) is not the scenario's (1, 1)". OMPL prints six significant digits, so
/// values agree to 1e-5 of their size.
fn mismatches(setup: &ompl_log::Setup, problem: &scenario::Problem) -> Vec<String> {
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-5 * a.abs().max(b.abs()).max(1.0);
    let point = |p: [f64; 2]| format!("({}, {})", p[0], p[1]);
    let xy = |v: planner_core::DVec2| [v.x, v.y];
    let mut found = Vec::new();
    let mut compare = |what: &str, logged: Option<[f64; 2]>, ours: [f64; 2]| {
        if let Some(l) = logged.filter(|l| !(close(l[0], ours[0]) && close(l[1], ours[1]))) {
            found.push(format!(
                "the log's {what} {} is not the scenario's {}",
                point(l),
                point(ours)
            ));
        }
    };
    compare("start", setup.start, xy(problem.start.position));
    compare("goal", setup.goal, xy(problem.goal.position));
    compare("bounds' low corner", setup.min, xy(problem.bounds.min));
    compare("bounds' high corner", setup.max, xy(problem.bounds.max));
    if let Some(t) = setup
        .threshold
        .filter(|&t| !close(t, problem.goal_tolerance))
    {
        found.push(format!(
            "the log's goal threshold {t} is not the scenario's goal_tolerance {}",
            problem.goal_tolerance
        ));
    }
    found
}

/// Whether the log's `solution clearance` measures anything: without a clearance function OMPL
/// writes 0 for every run, which would read as touching an obstacle, so a log whose every
/// solved run says exactly 0 has none (the column is left empty).
fn clearance_measured(log: &Log) -> bool {
    log.planners.iter().any(|p| {
        (0..p.runs.len()).any(|run| {
            p.value(run, "solution clearance")
                .and_then(|v| v.parse::<f64>().ok())
                .is_some_and(|c| c != 0.0)
        })
    })
}

/// `label`, or `label-2`, `label-3`... when a planner of the same name already runs on
/// `scenario` (OMPL logs may hold one planner in several configurations).
fn unique_label(planners: &[PlannerEntry], scenario: &str, label: &str) -> String {
    let taken = |l: &str| {
        planners
            .iter()
            .any(|p| p.label == l && p.scenarios.iter().any(|s| s == scenario))
    };
    (1..)
        .map(|k| {
            if k == 1 {
                label.to_string()
            } else {
                format!("{label}-{k}")
            }
        })
        .find(|l| !taken(l))
        .expect("some suffix is free")
}

/// Records `planner` as running on `scenario`: a new entry, or one more scenario of the entry of
/// the same label.
fn add_planner(
    planners: &mut Vec<PlannerEntry>,
    label: &str,
    planner: &LoggedPlanner,
    scenario: &str,
) {
    if let Some(entry) = planners.iter_mut().find(|p| p.label == label) {
        entry.scenarios.push(scenario.to_string());
        return;
    }
    let params = planner
        .settings
        .iter()
        .map(|(k, v)| (k.clone(), setting(v)))
        .collect();
    planners.push(PlannerEntry {
        id: IMPORTED_ID.to_string(),
        label: label.to_string(),
        kind: Kind::Standard,
        steering: SteeringKind::Point,
        params,
        scenarios: vec![scenario.to_string()],
        sweep: None,
    });
}

/// A setting's value: a number when it reads as one, else its text.
fn setting(text: &str) -> toml::Value {
    if let Ok(n) = text.parse::<i64>() {
        toml::Value::Integer(n)
    } else if let Some(x) = text.parse::<f64>().ok().filter(|x| x.is_finite()) {
        toml::Value::Float(x)
    } else {
        toml::Value::String(text.to_string())
    }
}

fn number(planner: &LoggedPlanner, run: usize, name: &str) -> anyhow::Result<Option<f64>> {
    planner
        .value(run, name)
        .map(|v| {
            v.parse::<f64>()
                .with_context(|| format!("`{name}` is not a number: {v:?}"))
        })
        .transpose()
}

fn count(planner: &LoggedPlanner, run: usize, name: &str) -> anyhow::Result<Option<u64>> {
    Ok(number(planner, run, name)?.map(|x| x.max(0.0).round() as u64))
}

fn flag(planner: &LoggedPlanner, run: usize, name: &str) -> anyhow::Result<Option<bool>> {
    Ok(number(planner, run, name)?.map(|x| x != 0.0))
}

/// The run's status: solved for an exact solution; OMPL's timeout and infeasible as ours; any
/// other status (an approximate solution, a crash, ...) as `external: ompl: <status>`.
fn status_of(log: &Log, planner: &LoggedPlanner, run: usize) -> anyhow::Result<Option<Failure>> {
    let Some(index) = count(planner, run, "status")? else {
        return Ok(match flag(planner, run, "solved")? {
            Some(true) => None,
            _ => Some(Failure::External("ompl: not solved".into())),
        });
    };
    let name = log
        .enum_values("status")
        .and_then(|values| values.get(index as usize))
        .map_or("Unknown status", String::as_str);
    Ok(match name {
        "Exact solution" => None,
        "Timeout" => Some(Failure::Timeout),
        "Infeasible" => Some(Failure::NoPath),
        other => Some(Failure::External(format!("ompl: {other}"))),
    })
}

fn record_of(
    log: &Log,
    planner: &LoggedPlanner,
    run: usize,
    label: &str,
    optimum: Option<f64>,
) -> anyhow::Result<TrialRecord> {
    let failure = status_of(log, planner, run)?;
    let solved = failure.is_none();
    let path = |v: Option<f64>| v.filter(|_| solved);
    let length = path(number(planner, run, "solution length")?);
    let segments = count(planner, run, "solution segments")?.filter(|_| solved);
    let nodes = segments.map(|s| s + 1);
    Ok(TrialRecord {
        scenario: log.experiment.clone(),
        planner: label.to_string(),
        trial: run as u64,
        seed: log.seed.parse().unwrap_or(0),
        status: if solved {
            TrialStatus::Solved
        } else {
            TrialStatus::Failed
        },
        failure,
        stopped_by: None,
        reported_nodes: nodes.unwrap_or(0),
        path_nodes: nodes,
        path_length: length,
        samples: count(planner, run, "samples")?,
        vertices: count(planner, run, "graph states")?.unwrap_or(0),
        edges: count(planner, run, "graph motions")?.unwrap_or(0),
        collision_checks: count(planner, run, "collision checks")?,
        iterations: count(planner, run, "iterations")?,
        valid: solved && flag(planner, run, "correct solution")?.unwrap_or(true),
        min_clearance: path(number(planner, run, "solution clearance")?),
        max_turn_deg: None,
        max_curvature: None,
        paper_kappa_max: None,
        objective_j: None,
        cpu_us: None,
        // Rounded to the nanosecond: OMPL writes seconds with six significant digits.
        wall_us: number(planner, run, "time")?.map_or(0.0, |s| (s * 1e9).round() / 1e3),
        path_length_simplified: path(number(planner, run, "simplified solution length")?),
        optimal_length: optimum,
        // OMPL's logs hold no path, so no end point: the ratio is to the goal region's optimum.
        endpoint_optimal_length: None,
        length_ratio: length.zip(optimum.filter(|&o| o > 0.0)).map(|(l, o)| l / o),
        arrival_time: None,
        arrival_ratio: None,
    })
}

/// The run's improvements of its best cost, from OMPL's progress samples (`best cost` and
/// `iterations`, with `time` as `elapsed_us`, taken at OMPL's sampling times): a row each time a
/// finite best cost first appears or falls.
fn progress_of(planner: &LoggedPlanner, run: usize, scenario: &str, label: &str) -> Vec<TraceRow> {
    let column = |name: &str| {
        planner
            .progress_properties
            .iter()
            .position(|(n, _)| n == name)
    };
    let (Some(cost), Some(iteration)) = (column("best cost"), column("iterations")) else {
        return Vec::new();
    };
    let time = column("time");
    let mut best = f64::INFINITY;
    let mut rows = Vec::new();
    for sample in planner.progress.get(run).into_iter().flatten() {
        let read = |k: usize| sample.get(k)?.as_deref()?.parse::<f64>().ok();
        let (Some(c), Some(i)) = (read(cost), read(iteration)) else {
            continue;
        };
        if c < best {
            best = c;
            rows.push(TraceRow {
                scenario: scenario.to_string(),
                planner: label.to_string(),
                trial: run as u64,
                iteration: i.max(0.0) as u64,
                cost: c,
                elapsed_us: time.and_then(read).map(|s| (s * 1e9).round() / 1e3),
                collision_checks: None,
                samples: None,
            });
        }
    }
    rows
}

fn identity_of(
    logs: &[(PathBuf, Log)],
    used: &[ScenarioEntry],
    planners: Vec<PlannerEntry>,
) -> Identity {
    let first = &logs[0].1;
    Identity {
        name: format!("ompl-{}", first.experiment),
        seed: first.seed.parse().unwrap_or(0),
        trials: logs
            .iter()
            .flat_map(|(_, l)| l.planners.iter().map(|p| p.runs.len() as u64))
            .max()
            .unwrap_or(0),
        beta: DEFAULT_BETA,
        optimum_time_limit_ms: results::directory::DEFAULT_OPTIMUM_TIME_LIMIT_MS,
        budget: results::Limits::default(),
        time_limit_ms: Some(first.time_limit_s * 1000.0)
            .filter(|ms| ms.is_finite() && *ms > 0.0)
            .map(|ms| ms.round() as u64),
        paths: false,
        shard: None,
        scenarios: used
            .iter()
            .map(|s| ScenarioIdentity {
                name: s.scenario.name.clone(),
                digest: s.digest(),
                files: s.files.iter().map(|(f, _)| f.clone()).collect(),
                sweep: None,
                optimum: true,
            })
            .collect(),
        planners,
    }
}

/// What an import says of its logs beside the rows, in `meta.json`.
struct Notes {
    /// Mismatches imported with `--force`.
    warnings: Vec<String>,
    /// Run properties no column holds.
    unmapped: Vec<String>,
}

fn write_results(
    out: &Path,
    identity: &Identity,
    (records, traces): (&[TrialRecord], &[TraceRow]),
    scenarios: &[ScenarioEntry],
    logs: &[(PathBuf, Log)],
    command: Vec<String>,
    notes: Notes,
) -> anyhow::Result<()> {
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    if out.join(TRIALS_FILE).exists() {
        bail!(
            "{} already holds results; import into an empty directory",
            out.display()
        );
    }
    write_atomically(out, TRIALS_FILE, |w| {
        Ok(write_csv(records, &TRIAL_HEADER, w)?)
    })?;
    write_traces(out, traces)?;
    copy_scenarios(out, scenarios)?;
    let meta = Meta {
        identity: identity.clone(),
        command,
        threads: 1,
        harness_version: env!("CARGO_PKG_VERSION").to_string(),
        git_commit: git_commit(),
        scenario_files: scenarios.iter().map(|s| s.path.clone()).collect(),
        report: Vec::new(),
        trials_total: records.len() as u64,
        complete: true,
        trials_seconds: records.iter().map(|r| r.wall_us).sum::<f64>() / 1e6,
        peak_rss_kib: None,
        started: logs.first().map(|(_, log)| log.started.clone()),
        machine: None,
        warnings: notes.warnings,
        unmapped: notes.unmapped,
        imported: logs
            .iter()
            .map(|(file, log)| format!("{} ({})", file.display(), log.version))
            .collect(),
    };
    write_meta(out, &meta)
}
