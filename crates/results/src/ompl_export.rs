//! `harness export ompl DIR --out FILE`: a results directory as OMPL benchmark logs, one log per
//! scenario, for OMPL's `ompl_benchmark_statistics.py` and Planner Arena.
//!
//! Design choices: the format is what OMPL's parser (`ompl/_benchmark_statistics.py`) reads, rule
//! for rule: a header of fixed lines, OMPL's own `status` enum (so our runs and OMPL's can share
//! one database), each planner's parameters as its common properties, every run value followed
//! by "; ", property names that are SQL identifiers once their words are joined with `_`, `nan`
//! for a missing value. Time is our `cpu_us` in seconds; `correct solution` is the judge's
//! verdict; our own measures (samples, collision checks, length ratio, the failure's reason) are
//! extra run properties, which the parser adds as columns.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::Failure;

use crate::directory::{Results, load_results};
use crate::record::{TraceRow, TrialRecord, TrialStatus};

/// OMPL's `ompl::base::PlannerStatus` values, in its order: the parser stores them in its
/// `enums` table by position.
const STATUS_ENUM: [&str; 10] = [
    "Unknown status",
    "Invalid start",
    "Invalid goal",
    "Unrecognized goal type",
    "Timeout",
    "Approximate solution",
    "Exact solution",
    "Crash",
    "Abort",
    "Infeasible",
];

/// The OMPL status of one of our trials: solved is an exact solution; running out of budget or
/// time is OMPL's timeout (its planners stop on time); a proof that no path exists is
/// infeasible, a panic a crash, an unsupported problem an abort; an external planner's own
/// reason is an unknown status, any other fault of its process a crash.
fn status_of(r: &TrialRecord) -> usize {
    let name = match (&r.status, &r.failure) {
        (TrialStatus::Solved, _) => "Exact solution",
        (_, Some(Failure::NoPath)) => "Infeasible",
        (_, Some(Failure::Panic(_))) => "Crash",
        (_, Some(Failure::Unsupported(_))) => "Abort",
        (_, Some(Failure::External(why))) if why.starts_with("reported: ") => "Unknown status",
        (_, Some(Failure::External(_))) => "Crash",
        _ => "Timeout",
    };
    STATUS_ENUM
        .iter()
        .position(|s| *s == name)
        .expect("a listed status")
}

/// A run property: its name (words), its SQL type and its value in a trial.
struct Property {
    name: &'static str,
    kind: &'static str,
    value: fn(&TrialRecord) -> String,
}

fn real(v: Option<f64>) -> String {
    v.filter(|x| x.is_finite())
        .map_or("nan".to_string(), |x| x.to_string())
}

fn count(v: Option<u64>) -> String {
    v.map_or("nan".to_string(), |n| n.to_string())
}

fn boolean(b: bool) -> String {
    u8::from(b).to_string()
}

/// The run properties, OMPL's names first, then ours.
const PROPERTIES: [Property; 15] = [
    Property {
        name: "time",
        kind: "REAL",
        // CPU time where we measured it; a run imported from OMPL has only its wall time.
        value: |r| real(Some(r.cpu_us.unwrap_or(r.wall_us) / 1e6)),
    },
    Property {
        name: "memory",
        kind: "REAL",
        value: |_| "nan".to_string(),
    },
    Property {
        name: "status",
        kind: "ENUM",
        value: |r| status_of(r).to_string(),
    },
    Property {
        name: "solved",
        kind: "BOOLEAN",
        value: |r| boolean(r.status == TrialStatus::Solved),
    },
    Property {
        name: "graph states",
        kind: "INTEGER",
        value: |r| r.vertices.to_string(),
    },
    Property {
        name: "graph motions",
        kind: "INTEGER",
        value: |r| r.edges.to_string(),
    },
    Property {
        name: "solution length",
        kind: "REAL",
        value: |r| solved(r, r.path_length),
    },
    Property {
        name: "solution clearance",
        kind: "REAL",
        value: |r| solved(r, r.min_clearance),
    },
    Property {
        name: "solution segments",
        kind: "INTEGER",
        value: |r| solved(r, r.path_nodes.map(|n| n.saturating_sub(1) as f64)),
    },
    Property {
        name: "correct solution",
        kind: "BOOLEAN",
        value: |r| boolean(r.valid),
    },
    Property {
        name: "simplified solution length",
        kind: "REAL",
        value: |r| real(r.path_length_simplified),
    },
    Property {
        name: "collision checks",
        kind: "INTEGER",
        value: |r| count(r.collision_checks),
    },
    Property {
        name: "samples",
        kind: "INTEGER",
        value: |r| count(r.samples),
    },
    Property {
        name: "length ratio",
        kind: "REAL",
        value: |r| solved(r, r.length_ratio),
    },
    Property {
        name: "failure",
        kind: "VARCHAR(128)",
        value: |r| failure_text(r),
    },
];

/// A path metric of a solved trial; `nan` for a failed one (its partial path is no solution).
fn solved(r: &TrialRecord, v: Option<f64>) -> String {
    if r.status == TrialStatus::Solved {
        real(v)
    } else {
        "nan".to_string()
    }
}

/// The failure reason, with the separators OMPL's parser splits on taken out.
fn failure_text(r: &TrialRecord) -> String {
    r.failure.as_ref().map_or(String::new(), |f| {
        f.to_string().replace([';', '\n', ','], " ")
    })
}

/// A planner's name in OMPL's logs: its label with anything but letters, digits, `-` and `_`
/// made `_` (OMPL names planners `geometric_RRTConnect`).
fn planner_name(label: &str) -> String {
    label
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// The log of scenario `scenario` of `results`.
pub fn log_of(results: &Results, scenario: &str) -> String {
    let meta = &results.meta;
    let id = &meta.identity;
    let mut log = String::new();
    let rows = |label: &str| -> Vec<&TrialRecord> {
        results
            .records
            .iter()
            .filter(|r| r.scenario == scenario && r.planner == label)
            .collect()
    };
    let planners: Vec<&crate::PlannerEntry> = id
        .planners
        .iter()
        .filter(|p| !rows(&p.label).is_empty())
        .collect();
    let total: f64 = results
        .records
        .iter()
        .filter(|r| r.scenario == scenario)
        .map(|r| r.cpu_us.unwrap_or(r.wall_us))
        .sum::<f64>()
        / 1e6;
    let _ = writeln!(log, "harness version {}", meta.harness_version);
    let _ = writeln!(log, "Experiment {}", planner_name(scenario));
    let _ = writeln!(log, "3 experiment properties");
    let _ = writeln!(
        log,
        "experiment name VARCHAR(128) = {}",
        planner_name(&id.name)
    );
    let _ = writeln!(log, "trials INTEGER = {}", id.trials);
    let _ = writeln!(
        log,
        "git commit VARCHAR(64) = {}",
        meta.git_commit.as_deref().unwrap_or("unknown")
    );
    let _ = writeln!(log, "Running on {}", hostname());
    let _ = writeln!(
        log,
        "Starting at {}",
        meta.started.as_deref().unwrap_or("unknown")
    );
    let _ = writeln!(log, "<<<|");
    let _ = writeln!(
        log,
        "Scenario {scenario} of experiment {} (results of the harness; command: {})",
        id.name,
        meta.command.join(" ")
    );
    let _ = writeln!(log, "|>>>");
    let _ = writeln!(log, "{} is the random seed", id.seed);
    // Without a time limit (each planner then stops at its own budget) and with no memory
    // limit, the limits are infinite, which OMPL's parser reads as such.
    let limit = id
        .time_limit_ms
        .map_or("inf".to_string(), |ms| (ms as f64 / 1000.0).to_string());
    let _ = writeln!(log, "{limit} seconds per run");
    let _ = writeln!(log, "inf MB per run");
    let _ = writeln!(log, "{} runs per planner", id.trials);
    let _ = writeln!(log, "{total} seconds spent to collect the data");
    let _ = writeln!(log, "1 enum types");
    let _ = writeln!(log, "status|{}", STATUS_ENUM.join("|"));
    let _ = writeln!(log, "{} planners", planners.len());
    for p in planners {
        let _ = writeln!(log, "{}", planner_name(&p.label));
        let _ = writeln!(log, "{} common properties", p.params.len());
        for (key, value) in &p.params {
            let _ = writeln!(log, "{key} VARCHAR(128) = {value}");
        }
        let _ = writeln!(log, "{} properties for each run", PROPERTIES.len());
        for prop in &PROPERTIES {
            let _ = writeln!(log, "{} {}", prop.name, prop.kind);
        }
        let runs = rows(&p.label);
        let _ = writeln!(log, "{} runs", runs.len());
        for r in &runs {
            for prop in &PROPERTIES {
                let _ = write!(log, "{}; ", (prop.value)(r));
            }
            log.push('\n');
        }
        write_progress(&mut log, results, scenario, &p.label, &runs);
        let _ = writeln!(log, ".");
    }
    log
}

/// The progress properties of an anytime planner (one that recorded improvements of its best
/// cost): per run, a sample `best cost,iterations,time,` at each improvement, each followed by
/// `;` (time in seconds from the start of planning; `nan` where not recorded).
fn write_progress(
    log: &mut String,
    results: &Results,
    scenario: &str,
    label: &str,
    runs: &[&TrialRecord],
) {
    let traces: Vec<&TraceRow> = results
        .traces
        .iter()
        .filter(|t| t.scenario == scenario && t.planner == label)
        .collect();
    if traces.is_empty() {
        return;
    }
    let _ = writeln!(log, "3 progress properties for each run");
    let _ = writeln!(log, "best cost REAL\niterations INTEGER\ntime REAL");
    let _ = writeln!(log, "{} runs", runs.len());
    for run in runs {
        for t in traces.iter().filter(|t| t.trial == run.trial) {
            // Rounded to the nanosecond, as recorded.
            let seconds = real(t.elapsed_us.map(|us| (us * 1e3).round() / 1e9));
            let _ = write!(log, "{},{},{seconds},;", real(Some(t.cost)), t.iteration);
        }
        log.push('\n');
    }
}

fn hostname() -> String {
    std::fs::read_to_string("/etc/hostname")
        .map(|h| h.trim().to_string())
        .ok()
        .filter(|h| !h.is_empty())
        .unwrap_or_else(|| "unknown".to_string())
}

/// Writes one log per scenario of the results in `dir`: `out` itself for a single scenario,
/// else `out`'s stem followed by `-<scenario>.log` beside it. Returns the files written.
pub fn export(dir: &Path, out: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let results = load_results(dir)?;
    let scenarios: Vec<String> = results
        .meta
        .identity
        .scenarios
        .iter()
        .map(|s| s.name.clone())
        .collect();
    let mut written = Vec::new();
    for scenario in &scenarios {
        if let Some(folder) = out.parent().filter(|f| !f.as_os_str().is_empty()) {
            std::fs::create_dir_all(folder)
                .map_err(|e| anyhow::anyhow!("cannot create {}: {e}", folder.display()))?;
        }
        let file = if scenarios.len() == 1 {
            out.to_path_buf()
        } else {
            let stem = out
                .file_stem()
                .map_or("ompl".into(), |s| s.to_string_lossy());
            out.with_file_name(format!("{stem}-{scenario}.log"))
        };
        std::fs::write(&file, log_of(&results, scenario))
            .map_err(|e| anyhow::anyhow!("cannot write {}: {e}", file.display()))?;
        written.push(file);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn failed(failure: Failure) -> TrialRecord {
        TrialRecord {
            scenario: "paper-code".into(),
            planner: "rrt".into(),
            trial: 0,
            seed: 1,
            status: TrialStatus::Failed,
            failure: Some(failure),
            stopped_by: None,
            reported_nodes: 0,
            path_nodes: None,
            path_length: None,
            samples: Some(10),
            vertices: 1,
            edges: 0,
            collision_checks: Some(7),
            iterations: Some(10),
            valid: false,
            min_clearance: Some(1.0),
            max_turn_deg: None,
            max_curvature: None,
            paper_kappa_max: None,
            objective_j: None,
            cpu_us: Some(12.5),
            wall_us: 13.0,
            path_length_simplified: None,
            optimal_length: Some(9.5),
            endpoint_optimal_length: None,
            length_ratio: Some(0.0),
            arrival_time: None,
            arrival_ratio: None,
        }
    }

    #[test]
    fn statuses_map_to_ompls_enum_and_a_failed_trial_has_no_solution() {
        let status = |f| STATUS_ENUM[status_of(&failed(f))];
        assert_eq!(status(Failure::Budget), "Timeout");
        assert_eq!(status(Failure::Timeout), "Timeout");
        assert_eq!(status(Failure::NoPath), "Infeasible");
        assert_eq!(status(Failure::Panic("x".into())), "Crash");
        assert_eq!(status(Failure::Unsupported("x".into())), "Abort");
        assert_eq!(status(Failure::External("exited".into())), "Crash");
        assert_eq!(
            status(Failure::External("reported: no".into())),
            "Unknown status"
        );
        let mut solved = failed(Failure::Budget);
        (solved.status, solved.failure) = (TrialStatus::Solved, None);
        assert_eq!(STATUS_ENUM[status_of(&solved)], "Exact solution");
        // A failed trial's partial path is no solution: its length and ratio are nan.
        let r = failed(Failure::Budget);
        let value = |name: &str| (PROPERTIES.iter().find(|p| p.name == name).unwrap().value)(&r);
        assert_eq!(value("solution length"), "nan");
        assert_eq!(value("length ratio"), "nan");
        assert_eq!(value("time"), "0.0000125");
        assert_eq!(value("failure"), "budget");
    }

    #[test]
    fn names_become_identifiers() {
        assert_eq!(planner_name("rrt step=0.5"), "rrt_step_0_5");
        assert_eq!(planner_name("rrt-star-first"), "rrt-star-first");
        assert_eq!(real(None), "nan");
        assert_eq!(real(Some(f64::INFINITY)), "nan");
        for p in &PROPERTIES {
            let joined = p.name.replace(' ', "_");
            assert!(
                joined
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_'),
                "{joined}"
            );
        }
    }
}
