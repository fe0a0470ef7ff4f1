//! One trial: seed the generator, plan, time it, validate and measure the path.
//!
//! Design choice: the generator is created inside the trial from the trial's seed
//! (`trial_seed(master, trial)` in an experiment), so a trial's result depends on nothing but its
//! inputs: not on the thread, the order, or what ran before. Timing wraps the `plan` call alone
//! (CPU time of this thread, or of the planner's own process when it reports one: an external
//! command); shortcutting (`simplify = true`, continuing the planner's generator), validation
//! and metrics come after, outside it. A panic in a planner or in shortcutting is caught and
//! becomes a failed row, so one bad trial cannot end a run.

use std::cell::Cell;
use std::panic::{self, AssertUnwindSafe};
use std::sync::Once;
use std::time::{Duration, Instant};

use judge::{PathMetrics, validate_untimed};
use planner_core::seed::trial_rng;
use planner_core::{
    ChaCha8Rng, Failure, Outcome, PlanOptions, Planner, Pose, Problem, Status, StoppedBy,
};
use reference::visibility::{self, RoadmapCache};

use crate::registry::simplify;
use results::record::{PathRow, TraceRow, TrialRecord, TrialStatus};

/// Everything that identifies one trial and what it needs to run.
pub struct TrialInput<'a> {
    /// Scenario name (for the row).
    pub scenario: &'a str,
    /// The problem as its scenario file states it, which the judge checks paths against.
    pub spec: &'a scenario::Problem,
    /// The planners' view of the same problem, with its collision world.
    pub problem: &'a Problem,
    /// Planner label (for the row).
    pub planner_label: &'a str,
    /// The planner.
    pub planner: &'a dyn Planner,
    /// Shortcut attempts after a solve, outside the timed planning (`simplify = true`).
    pub simplify_attempts: Option<u64>,
    /// Trial index.
    pub trial: u64,
    /// The trial's seed (`trial_seed(master, trial)` in an experiment).
    pub seed: u64,
    /// β of the objective J.
    pub beta: f64,
    /// Per-trial time limit.
    pub time_limit: Option<Duration>,
    /// The limits every planner of the experiment shares.
    pub limits: planner_core::Limits,
    /// Whether to keep the path rows.
    pub keep_path: bool,
    /// The scenario's optimum, for the `optimal_length` column.
    pub optimal_length: Option<f64>,
    /// The obstacle graphs the optimum came from, for the optimum to each path's own end
    /// (`endpoint_optimal_length`, `length_ratio`); none: those columns stay empty.
    pub roadmaps: Option<&'a RoadmapCache>,
}

/// A finished trial: its row and, when asked for, its path rows.
#[derive(Clone, Debug, PartialEq)]
pub struct TrialResult {
    /// The `trials.csv` row.
    pub record: TrialRecord,
    /// The `paths.csv` rows (empty unless asked for).
    pub path: Vec<PathRow>,
    /// The `convergence.csv` rows: every improvement of an anytime planner's best cost.
    pub trace: Vec<TraceRow>,
}

thread_local! {
    static IN_TRIAL: Cell<bool> = const { Cell::new(false) };
}

/// Installs (once) a panic hook that stays silent for panics inside trials, which become rows,
/// and reports every other panic as before.
fn quiet_trial_panics() {
    static INSTALL: Once = Once::new();
    INSTALL.call_once(|| {
        let default = panic::take_hook();
        panic::set_hook(Box::new(move |info| {
            if !IN_TRIAL.with(Cell::get) {
                default(info);
            }
        }));
    });
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "non-string panic payload".to_string())
}

fn thread_cpu_now() -> Option<Duration> {
    cpu_time::ThreadTime::try_now()
        .ok()
        .map(|t| t.as_duration())
}

/// Runs one trial.
pub fn run_trial(input: &TrialInput<'_>) -> TrialResult {
    run_recorded_trial(input, None).0
}

/// A trial run with its planner's decisions recorded: the row, the planner's outcome and the
/// events ([`planner_core::trace`]).
pub struct TracedTrial {
    /// What [`run_trial`] returns: the same row.
    pub result: TrialResult,
    /// The planner's outcome, its path as planned.
    pub outcome: Outcome,
    /// Its decisions, in order.
    pub events: Vec<planner_core::Event>,
}

/// [`run_trial`] with the planner's decisions recorded.
pub fn run_traced_trial(input: &TrialInput<'_>) -> TracedTrial {
    let trace = planner_core::Trace::new();
    let (result, outcome) = run_recorded_trial(input, Some(trace.clone()));
    TracedTrial {
        result,
        outcome,
        events: trace.take(),
    }
}

fn run_recorded_trial(
    input: &TrialInput<'_>,
    trace: Option<planner_core::Trace>,
) -> (TrialResult, Outcome) {
    // Shortcutting draws from the generator where planning left it.
    let mut rng = trial_rng(input.seed);
    let (planned, cpu, wall) = plan_isolated(input, &mut rng, false, trace);
    let mut outcome = planned
        .unwrap_or_else(|message| Outcome::failed(Failure::Panic(message), Default::default()));
    // A shortcut is checked against the map at one instant, so none is made where obstacles move.
    if input.simplify_attempts.is_some() && !input.spec.has_motion() {
        IN_TRIAL.with(|f| f.set(true));
        let shortcut = panic::catch_unwind(AssertUnwindSafe(|| {
            simplify(
                input.problem,
                &mut outcome,
                &mut rng,
                input.simplify_attempts,
            );
        }));
        IN_TRIAL.with(|f| f.set(false));
        if let Err(payload) = shortcut {
            let reason = format!("in shortcutting: {}", panic_message(payload.as_ref()));
            outcome = Outcome::failed(Failure::Panic(reason), outcome.counters);
        }
    }
    let micros = |d: Duration| d.as_nanos() as f64 / 1000.0;
    // A planner in another process reports that process's CPU time; this thread only waited.
    let cpu = outcome.process_cpu.or(cpu);
    let result = measure(input, input.seed, &outcome, cpu.map(micros), micros(wall));
    (result, outcome)
}

/// Plans the trial again, untimed, with the explored graph recorded: the outcome of the trial's
/// row (planners are deterministic given the seed), or `None` when the planner panicked.
pub fn replay_trial(input: &TrialInput<'_>) -> Option<Outcome> {
    plan_isolated(input, &mut trial_rng(input.seed), true, None)
        .0
        .ok()
}

/// The planner's outcome on the trial, or its panic's message, with the planning thread's CPU
/// time and the wall time of `plan` alone.
fn plan_isolated(
    input: &TrialInput<'_>,
    rng: &mut ChaCha8Rng,
    record_graph: bool,
    trace: Option<planner_core::Trace>,
) -> (Result<Outcome, String>, Option<Duration>, Duration) {
    quiet_trial_panics();
    let options = |trace| PlanOptions {
        deadline: input.time_limit.map(|limit| Instant::now() + limit),
        limits: input.limits,
        record_graph,
        trial: input.trial,
        seed: input.seed,
        trace,
    };
    IN_TRIAL.with(|f| f.set(true));
    // The map's own work (a reference planner's obstacle graph) is done before the clock starts.
    let prepared = panic::catch_unwind(AssertUnwindSafe(|| {
        input.planner.prepare(input.problem, &options(None));
    }));
    let options = options(trace);
    let cpu_start = thread_cpu_now();
    let wall_start = Instant::now();
    let planned = prepared.and_then(|()| {
        panic::catch_unwind(AssertUnwindSafe(|| {
            input.planner.plan(input.problem, rng, &options)
        }))
    });
    let wall = wall_start.elapsed();
    let cpu = cpu_start
        .zip(thread_cpu_now())
        .map(|(a, b)| b.saturating_sub(a));
    IN_TRIAL.with(|f| f.set(false));
    (
        planned.map_err(|payload| panic_message(payload.as_ref())),
        cpu,
        wall,
    )
}

/// The judge's verdict on the outcome's path: in space and time when the planner gave times,
/// else as [`validate_untimed`] decides.
pub fn verdict(problem: &scenario::Problem, outcome: &Outcome) -> Result<(), judge::Violation> {
    if outcome.times.is_empty() {
        validate_untimed(problem, &outcome.path, &outcome.curves)
    } else if !outcome.curves.is_empty() {
        Err(judge::Violation::TimedCurves)
    } else {
        judge::validate_timed(problem, &outcome.path, &outcome.times)
    }
}

/// The time at each pose of the outcome's path: its own, or at top speed from t = 0; `None`
/// for an untimed path on a problem without a speed.
fn pose_times(problem: &scenario::Problem, outcome: &Outcome) -> Option<Vec<f64>> {
    if !outcome.times.is_empty() {
        return Some(outcome.times.clone());
    }
    let speed = problem.timing.as_ref()?.speed;
    Some(judge::times_at_speed(&outcome.path, speed))
}

/// When the robot reaches the path's end (its last time), if the path has times: a curved
/// path's length along its curves over the top speed, which is [`drawn_times`]'s last without
/// sampling the curves (every trial on a map with a speed asks).
fn arrival_time(problem: &scenario::Problem, outcome: &Outcome) -> Option<f64> {
    if outcome.path.is_empty() {
        return None;
    }
    if outcome.curves.is_empty() {
        return pose_times(problem, outcome)?.last().copied();
    }
    let speed = problem.timing.as_ref()?.speed;
    let length: f64 = outcome.curves.iter().map(planner_core::Curve::length).sum();
    Some(length / speed)
}

/// The least time any path could arrive in: the straight-line distance from the start to the
/// goal region over the top speed.
/// The least time to the path's own last point: the straight line to it at the top speed.
fn arrival_bound(problem: &scenario::Problem, outcome: &Outcome) -> Option<f64> {
    let speed = problem.timing.as_ref()?.speed;
    let end = outcome.path.last()?.position;
    Some((end - problem.start.position).length() / speed)
}

/// The point robot's shortest path from the start to the path's own last point, where the
/// map's optimum is known (its obstacle graph is then kept in `input.roadmaps`).
fn endpoint_optimum(input: &TrialInput<'_>, outcome: &Outcome) -> Option<f64> {
    input.optimal_length?;
    let end = outcome.path.last()?.position;
    let start = input.problem.start.position;
    visibility::optimal_length(input.roadmaps?, &input.problem.world, start, end, 0.0)
}

/// The time at each drawn point of the path ([`drawn_poses`]) as the judge drives it: a
/// polyline's own times, or at top speed from t = 0; for a curved path, the length along its
/// curves over the top speed.
pub(crate) fn drawn_times(problem: &scenario::Problem, outcome: &Outcome) -> Option<Vec<f64>> {
    if outcome.curves.is_empty() {
        return pose_times(problem, outcome);
    }
    let speed = problem.timing.as_ref()?.speed;
    let drawn = drawn_along(&outcome.curves);
    Some(drawn.iter().map(|&(_, along)| along / speed).collect())
}

/// The path's clearance: `fixed`, the metrics' distance to the obstacles where they are drawn,
/// or for a timed path or on a problem whose obstacles move, the least distance over time (a
/// curved path driven at top speed; none for one with its own times, which is not judged).
fn clearance(problem: &scenario::Problem, outcome: &Outcome, fixed: f64) -> Option<f64> {
    let timed = problem.has_motion() || !outcome.times.is_empty();
    if !timed {
        return Some(fixed);
    }
    if outcome.curves.is_empty() {
        let times = pose_times(problem, outcome)?;
        return Some(judge::clearance_over_time(problem, &outcome.path, &times));
    }
    let speed = problem.timing.as_ref()?.speed;
    outcome
        .times
        .is_empty()
        .then(|| judge::curve_clearance_over_time(problem, &outcome.curves, speed))
}

fn measure(
    input: &TrialInput<'_>,
    seed: u64,
    outcome: &Outcome,
    cpu_us: Option<f64>,
    wall_us: f64,
) -> TrialResult {
    let (status, failure) = match &outcome.status {
        Status::Solved => (TrialStatus::Solved, None),
        Status::Failed(reason) => (TrialStatus::Failed, Some(reason.clone())),
    };
    // A failed trial has no path, whatever poses the planner left behind: every path column is
    // empty and `paths.csv` has no rows for it.
    let solved = status == TrialStatus::Solved;
    let metrics = PathMetrics::of_route(
        &outcome.path,
        &outcome.curves,
        &input.spec.obstacles,
        input.beta,
    )
    .filter(|_| solved);
    let c = &outcome.counters;
    let arrival_time = arrival_time(input.spec, outcome).filter(|_| solved);
    let endpoint_optimum = endpoint_optimum(input, outcome).filter(|_| solved);
    let record = TrialRecord {
        scenario: input.scenario.to_string(),
        planner: input.planner_label.to_string(),
        trial: input.trial,
        seed,
        status,
        failure,
        stopped_by: Some(stopped_by(outcome)),
        reported_nodes: outcome.reported_nodes,
        path_nodes: solved.then_some(outcome.path.len() as u64),
        path_length: metrics.map(|m| m.length),
        samples: Some(c.samples),
        vertices: c.vertices,
        edges: c.edges,
        collision_checks: Some(c.collision_checks),
        iterations: Some(c.iterations),
        valid: solved && verdict(input.spec, outcome).is_ok(),
        min_clearance: metrics.and_then(|m| clearance(input.spec, outcome, m.min_clearance)),
        max_turn_deg: metrics.map(|m| m.max_turn_deg),
        max_curvature: metrics.map(|m| m.max_curvature),
        paper_kappa_max: metrics.map(|m| m.paper_kappa_max),
        objective_j: metrics.map(|m| m.objective_j),
        cpu_us,
        wall_us,
        path_length_simplified: outcome
            .simplified
            .as_ref()
            .filter(|_| solved)
            .map(|r| r.length()),
        optimal_length: input.optimal_length,
        endpoint_optimal_length: endpoint_optimum,
        length_ratio: metrics
            .zip(endpoint_optimum.filter(|&o| o > 0.0))
            .map(|(m, optimum)| m.length / optimum),
        arrival_time,
        arrival_ratio: arrival_time
            .zip(arrival_bound(input.spec, outcome).filter(|&b| b > 0.0))
            .map(|(t, bound)| t / bound),
    };
    let path = if input.keep_path && solved {
        let drawn = drawn_poses(outcome);
        let times = drawn_times(input.spec, outcome);
        drawn
            .iter()
            .enumerate()
            .map(|(i, pose)| PathRow {
                scenario: input.scenario.to_string(),
                planner: input.planner_label.to_string(),
                trial: input.trial,
                index: i as u64,
                x: pose.position.x,
                y: pose.position.y,
                heading: pose.heading,
                time: times.as_ref().map(|t| t[i]),
            })
            .collect()
    } else {
        Vec::new()
    };
    let trace = thinned(progress(outcome, cpu_us))
        .iter()
        .map(|improvement| TraceRow {
            scenario: input.scenario.to_string(),
            planner: input.planner_label.to_string(),
            trial: input.trial,
            iteration: improvement.iteration,
            cost: improvement.cost,
            elapsed_us: Some(improvement.elapsed.as_nanos() as f64 / 1000.0),
            collision_checks: Some(improvement.collision_checks),
            samples: Some(improvement.samples),
        })
        .collect();
    TrialResult {
        record,
        path,
        trace,
    }
}

/// What ended the planning of `outcome`: the limit it names, else its answer or its failure.
fn stopped_by(outcome: &Outcome) -> StoppedBy {
    match (&outcome.status, outcome.limit) {
        (_, Some(limit)) => StoppedBy::Limit(limit),
        (Status::Solved, None) => StoppedBy::Solution,
        (Status::Failed(Failure::Timeout), None) => StoppedBy::TimeLimit,
        (Status::Failed(_), None) => StoppedBy::Failure,
    }
}

/// The least relative fall in cost for which `convergence.csv` keeps an improvement: 0.1 %.
/// An anytime planner improves its path thousands of times by less (RRT* on a Moving AI map),
/// rows a reader's curves cannot tell apart, which made up most of the committed results.
pub const PROGRESS_RESOLUTION: f64 = 1e-3;

/// `improvements` with only the first, each at least [`PROGRESS_RESOLUTION`] cheaper than the
/// last one kept, and the last (the trial's own cost): a pure function of the sequence, so a
/// rerun writes the same rows.
fn thinned(improvements: Vec<planner_core::Improvement>) -> Vec<planner_core::Improvement> {
    let n = improvements.len();
    let mut kept: Vec<planner_core::Improvement> = Vec::with_capacity(n.min(64));
    for (i, row) in improvements.into_iter().enumerate() {
        let lower = kept
            .last()
            .is_none_or(|last| row.cost <= last.cost * (1.0 - PROGRESS_RESOLUTION));
        if lower || i + 1 == n {
            kept.push(row);
        }
    }
    kept
}

/// The planner's progress for `convergence.csv`: its own improvements, or for a planner that
/// stops at its first solution that solution, with the counts and CPU time `plan` ended with.
fn progress(outcome: &Outcome, cpu_us: Option<f64>) -> Vec<planner_core::Improvement> {
    if !outcome.cost_trace.is_empty() || outcome.status != Status::Solved {
        return outcome.cost_trace.clone();
    }
    let c = &outcome.counters;
    vec![planner_core::Improvement {
        iteration: c.iterations,
        cost: planner_core::outcome::length_of(&outcome.path, &outcome.curves),
        elapsed: Duration::from_secs_f64(cpu_us.unwrap_or(0.0).max(0.0) / 1e6),
        collision_checks: c.collision_checks,
        samples: c.samples,
    }]
}

/// Path points per turning radius along a curved path in `paths.csv`.
pub const DRAWN_POINTS_PER_RADIUS: f64 = 8.0;

/// The poses `paths.csv` lists: the path's own for a polyline; for a curved path, points along
/// its curves no further apart than the turning radius over [`DRAWN_POINTS_PER_RADIUS`] (every
/// piece's ends among them), with their headings, so a drawing through them is smooth.
pub fn drawn_poses(outcome: &Outcome) -> Vec<Pose> {
    if outcome.curves.is_empty() {
        return outcome.path.clone();
    }
    drawn_along(&outcome.curves)
        .into_iter()
        .map(|(pose, _)| pose)
        .collect()
}

/// The drawn points of a curved path ([`drawn_poses`]), each with its length along the curves
/// from the path's start.
fn drawn_along(curves: &[planner_core::Curve]) -> Vec<(Pose, f64)> {
    let mut drawn = Vec::new();
    let (mut along, mut before) = (Vec::new(), 0.0);
    for (i, curve) in curves.iter().enumerate() {
        along.clear();
        curve.sample_along(curve.radius() / DRAWN_POINTS_PER_RADIUS, &mut along);
        // Each curve starts where the previous one ended.
        let skip = usize::from(i > 0);
        drawn.extend(along.iter().skip(skip).map(|&(pose, s)| (pose, before + s)));
        before += curve.length();
    }
    drawn
}

#[cfg(test)]
mod tests {
    use super::*;
    use planner_core::ChaCha8Rng;

    /// Costs 100, 99.95 (less than 0.1 % lower: dropped), 99.9 (0.1 % below 100: kept),
    /// 99.85, 99.82 (both within 0.1 % of 99.9: the first dropped, the last kept as the last).
    #[test]
    fn progress_keeps_falls_of_a_tenth_of_a_percent_and_the_last() {
        let row = |iteration: u64, cost: f64| planner_core::Improvement {
            iteration,
            cost,
            elapsed: Duration::ZERO,
            collision_checks: iteration,
            samples: iteration,
        };
        let costs = [100.0, 99.95, 99.9, 99.85, 99.82];
        let rows: Vec<_> = costs
            .iter()
            .enumerate()
            .map(|(i, &c)| row(i as u64, c))
            .collect();
        let kept: Vec<u64> = thinned(rows).iter().map(|r| r.iteration).collect();
        assert_eq!(kept, [0, 2, 4]);
        assert!(thinned(Vec::new()).is_empty());
        assert_eq!(thinned(vec![row(7, 3.0)]).len(), 1);
    }

    struct Panicky;
    impl Planner for Panicky {
        fn plan(&self, _: &Problem, _: &mut ChaCha8Rng, _: &PlanOptions) -> Outcome {
            panic!("planner bug at step {}", 7)
        }
    }

    /// Spends `PREPARE_CPU` of its thread's CPU time preparing, then plans nothing.
    struct SlowToPrepare;
    const PREPARE_CPU: Duration = Duration::from_millis(300);
    impl Planner for SlowToPrepare {
        fn prepare(&self, _: &Problem, _: &PlanOptions) {
            let start = thread_cpu_now().unwrap();
            while thread_cpu_now().unwrap() - start < PREPARE_CPU {
                std::hint::black_box(0u64);
            }
        }
        fn plan(&self, _: &Problem, _: &mut ChaCha8Rng, _: &PlanOptions) -> Outcome {
            Outcome::failed(Failure::NoPath, Default::default())
        }
    }

    /// Trial 0 (seed 1) of `planner` on the original code's map, run with its path kept.
    fn run_on_paper_code(planner: &dyn Planner, simplify_attempts: Option<u64>) -> TrialResult {
        let scenario = scenario::Scenario::load(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/paper-code.toml"),
        )
        .unwrap();
        run_trial(&TrialInput {
            scenario: "paper-code",
            spec: &scenario.problem,
            problem: &Problem::new(&scenario.problem),
            planner_label: "test",
            planner,
            simplify_attempts,
            trial: 0,
            seed: 1,
            beta: 1.0,
            time_limit: None,
            limits: Default::default(),
            keep_path: true,
            optimal_length: Some(100.0),
            roadmaps: None,
        })
    }

    /// `cpu_us` is `plan`'s alone: the 300 ms of CPU that `prepare` spends are outside it (a
    /// `plan` that does nothing cannot take them).
    #[test]
    fn a_planners_preparation_is_outside_its_trials_timing() {
        let cpu = run_on_paper_code(&SlowToPrepare, None)
            .record
            .cpu_us
            .unwrap();
        assert!(
            cpu < PREPARE_CPU.as_secs_f64() * 1e6,
            "cpu_us {cpu} holds the preparation"
        );
    }

    #[test]
    fn a_panicking_planner_becomes_a_failed_row() {
        let r = run_on_paper_code(&Panicky, Some(10));
        assert_eq!(r.record.status, TrialStatus::Failed);
        assert_eq!(
            r.record.failure,
            Some(Failure::Panic("planner bug at step 7".into()))
        );
        assert!(!r.record.valid);
        assert_eq!(r.record.path_length, None);
        assert_eq!(r.record.length_ratio, None);
        assert!(r.path.is_empty());
    }
}
