//! Shared budgets, planner by planner from the registry, kind by kind: on a map whose goal is
//! walled in (so no planner can stop at a solution, and an exact one proves there is none),
//! each planner under a small limit of one kind either stops by that limit, having reached it,
//! or stops for another reason of its own before reaching it; none runs on to the wall-clock
//! safety limit, which is how a planner ignoring the budget would end.
//!
//! The external planner is the one registered planner not run here: its limits are its
//! command's to honour (`docs/external-planners.md`).

use std::path::{Path, PathBuf};
use std::time::Duration;

use harness::experiment::{OWN_CAPS, ScenarioEntry, UNBOUNDED};
use harness::registry;
use harness::trial::{TrialInput, run_trial};
use planner_core::{Limit, Limits, StoppedBy};
use results::Kind;
use results::record::TrialRecord;

mod common;
use common::scratch;

/// The walled goal of `scenarios/walled-goal.toml` for a point, a car (ρ = 0.5) and a robot of
/// top speed 1 (the planners that plan in time), and a grid whose goal cell is walled in.
fn walled_maps(dir: &Path) -> Vec<PathBuf> {
    let point = std::fs::read_to_string(common::scenario("walled-goal")).unwrap();
    let car = point
        .replace("start = [1.0, 1.0]", "start = [1.0, 1.0, 0.0]")
        .replace("goal = [8.0, 8.0]", "goal = [8.0, 8.0, 0.0]")
        .replace(
            "goal_tolerance = 0.1",
            "goal_tolerance = 0.1\nturning_radius = 0.5",
        )
        .replace("name = \"walled-goal\"", "name = \"walled-goal-car\"");
    let timed = point
        .replace("goal_tolerance = 0.1", "goal_tolerance = 0.1\nspeed = 1.0")
        .replace("name = \"walled-goal\"", "name = \"walled-goal-timed\"");
    let grid = "name = \"walled-grid\"\n\
        bounds = { min = [0.0, 0.0], max = [8.0, 8.0] }\n\
        start = [0.5, 0.5]\ngoal = [6.5, 5.5]\ngoal_tolerance = 0.1\n\
        [[obstacles]]\ntype = \"grid\"\norigin = [0.0, 0.0]\ncell = 1.0\ncells = [\n\
        \"........\",\n\
        \".....@@@\",\n\
        \".....@..\",\n\
        \".....@.@\",\n\
        \".....@@@\",\n\
        \"........\",\n\
        \"........\",\n\
        \"........\",\n]\n";
    let mut files = vec![common::scenario("walled-goal")];
    for (name, text) in [("car", car), ("timed", timed), ("grid", grid.to_string())] {
        let file = dir.join(format!("walled-{name}.toml"));
        std::fs::write(&file, text).unwrap();
        files.push(file);
    }
    files
}

/// The limit of `kind` at its test's size.
fn limit_of(kind: Limit) -> Limits {
    let mut limits = Limits::default();
    match kind {
        Limit::Iterations => limits.iterations = Some(10),
        Limit::Samples => limits.samples = Some(10),
        Limit::CollisionChecks => limits.collision_checks = Some(10),
        Limit::CpuTime => limits.time_ms = Some(20.0),
    }
    limits
}

/// What `row` counted of `kind`'s unit (CPU time in milliseconds).
fn used(row: &TrialRecord, kind: Limit) -> f64 {
    match kind {
        Limit::Iterations => row.iterations.unwrap_or(0) as f64,
        Limit::Samples => row.samples.unwrap_or(0) as f64,
        Limit::CollisionChecks => row.collision_checks.unwrap_or(0) as f64,
        Limit::CpuTime => row.cpu_us.unwrap_or(0.0) / 1000.0,
    }
}

fn cap_of(limits: &Limits, kind: Limit) -> f64 {
    match kind {
        Limit::Iterations => limits.iterations.unwrap() as f64,
        Limit::Samples => limits.samples.unwrap() as f64,
        Limit::CollisionChecks => limits.collision_checks.unwrap() as f64,
        Limit::CpuTime => limits.time_ms.unwrap(),
    }
}

/// One trial of `spec` on `entry` under `limits`, its own caps unbounded as an experiment's
/// shared budget makes them (the as-coded planners keep theirs).
fn trial(spec: &registry::PlannerSpec, entry: &ScenarioEntry, limits: Limits) -> TrialRecord {
    let mut params = toml::Table::new();
    if spec.kind != Kind::AsCoded {
        for cap in OWN_CAPS {
            if spec.defaults().contains_key(cap) {
                params.insert(cap.to_string(), toml::Value::Integer(UNBOUNDED));
            }
        }
    }
    let built = spec.build(&params).unwrap();
    let input = TrialInput {
        scenario: &entry.scenario.name,
        spec: &entry.scenario.problem,
        problem: &entry.problem,
        planner_label: spec.id,
        planner: built.planner.as_ref(),
        simplify_attempts: None,
        trial: 0,
        seed: 7,
        beta: 1.0,
        time_limit: Some(Duration::from_secs(20)),
        limits,
        keep_path: false,
        optimal_length: None,
        roadmaps: None,
    };
    run_trial(&input).record
}

#[test]
fn every_planner_stops_at_each_kind_of_shared_limit() {
    let dir = scratch("budgets");
    let maps: Vec<ScenarioEntry> = walled_maps(&dir)
        .iter()
        .map(|f| ScenarioEntry::load(f).unwrap_or_else(|e| panic!("{e}")))
        .collect();
    let kinds = [
        Limit::Iterations,
        Limit::Samples,
        Limit::CollisionChecks,
        Limit::CpuTime,
    ];
    let mut stopped_by_each = vec![0; kinds.len()];
    let mut tried = 0;
    for spec in registry::all()
        .into_iter()
        .filter(|s| s.id != registry::EXTERNAL.id)
    {
        let entry = maps
            .iter()
            .find(|m| spec.supports(&m.problem).is_ok())
            .unwrap_or_else(|| panic!("{}: no walled map it can run on", spec.id));
        tried += 1;
        for (k, &kind) in kinds.iter().enumerate() {
            let limits = limit_of(kind);
            let row = trial(spec, entry, limits);
            let (count, cap) = (used(&row, kind), cap_of(&limits, kind));
            let why = format!(
                "{} on {} under {kind:?}: {row:?}",
                spec.id, entry.scenario.name
            );
            assert_ne!(row.stopped_by, Some(StoppedBy::TimeLimit), "{why}");
            if row.stopped_by == Some(StoppedBy::Limit(kind)) {
                stopped_by_each[k] += 1;
                // A planner may stop short of the checks' cap by at most its next step's
                // checks, as PRM* does so its answer comes within the budget: a point test and
                // ⌈e · 1.5 · ln n⌉ edges.
                let next_step = match kind {
                    Limit::CollisionChecks => {
                        (std::f64::consts::E * 1.5 * (row.vertices as f64 + 1.0).ln()).ceil() + 1.0
                    }
                    _ => 0.0,
                };
                assert!(count + next_step >= cap, "stopped before the limit: {why}");
                if kind == Limit::Iterations {
                    assert_eq!(count, cap, "iterations are checked before each: {why}");
                }
            } else {
                assert!(count < cap, "passed the limit without stopping: {why}");
            }
        }
    }
    assert!(tried >= 15, "only {tried} planners");
    // Every kind stopped most planners: the sampling ones all count every kind, and the
    // exact ones need more than 10 expansions and tests to prove the goal walled in.
    for (kind, n) in kinds.iter().zip(&stopped_by_each) {
        assert!(*n >= tried / 2, "{kind:?} stopped only {n} of {tried}");
    }
}
