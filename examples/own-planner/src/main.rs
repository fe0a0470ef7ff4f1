//! Benchmark your own planner: this file is a whole planner and the program that benchmarks it.
//!
//! `one-waypoint` tries the straight line from start to goal; when an obstacle blocks it, it
//! draws random waypoints and returns start → waypoint → goal for the first one whose two
//! segments are free, failing with `budget` after `attempts` draws. Registered with the harness,
//! it gets the whole command line: `cargo run -p own-planner -- planners` lists it beside every
//! built-in planner, and `run`, `replay`, `report` and experiment files take `one-waypoint` like
//! any other id. It reports through a [`Probe`], so its decisions play in the step-through view.

use std::process::ExitCode;

use harness::registry::{Kind, PlannerSpec, SteeringKind, register};
use planner_core::sampling::uniform_point;
use planner_core::{
    Budget, ChaCha8Rng, DVec2, Outcome, ParamError, PlanOptions, Planner, PlannerConfig, Pose,
    Probe, Problem,
};
use serde::{Deserialize, Serialize};

/// The planner, whose fields are its parameters (serde gives them their names in experiment
/// files, `Default` their defaults).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct OneWaypoint {
    /// Random waypoints drawn before giving up.
    attempts: u64,
}

impl Default for OneWaypoint {
    fn default() -> Self {
        Self { attempts: 1000 }
    }
}

impl PlannerConfig for OneWaypoint {
    fn check(&self) -> Result<(), ParamError> {
        ParamError::positive("attempts", self.attempts as f64)
    }
}

impl Planner for OneWaypoint {
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let (start, goal) = (problem.start.position, problem.goal.position);
        // The probe counts samples and collision checks and, when the step-through view asks
        // (`harness replay --html`, the run's `views/`), records each as an event.
        let mut probe = Probe::new(&problem.world, options.trace.as_ref());
        probe.counters.vertices = 2;
        probe.vertex(0, start);
        probe.vertex(1, goal);
        let solved = |probe: Probe, via: &[DVec2]| {
            let path: Vec<Pose> = via.iter().map(|&p| Pose::point(p)).collect();
            probe.found(&path, &[]);
            Outcome::solved(path, Vec::new(), probe.counters)
        };
        if probe.segment_free(start, goal) {
            return solved(probe, &[start, goal]);
        }
        // Its own cap on samples, and the limits an experiment shares among its planners.
        let mut budget = Budget::samples(self.attempts, options);
        loop {
            if let Some(failure) = budget.exhausted(&probe.counters) {
                return Outcome::failed(failure, probe.counters).with_limit(budget.reached());
            }
            let waypoint = uniform_point(rng, problem.world.bounds());
            probe.sample(waypoint);
            probe.counters.iterations += 1;
            if probe.segment_free(start, waypoint) && probe.segment_free(waypoint, goal) {
                probe.counters.vertices = 3;
                probe.vertex(2, waypoint);
                return solved(probe, &[start, waypoint, goal]);
            }
        }
    }
}

fn main() -> ExitCode {
    let spec = PlannerSpec::of::<OneWaypoint>(
        "one-waypoint",
        Kind::Standard,
        SteeringKind::Point,
        "the straight line, or through the first random waypoint that clears both segments",
    );
    if let Err(e) = register(spec) {
        eprintln!("error: {e}");
        return ExitCode::FAILURE;
    }
    harness::cli::main()
}
