//! Benchmark your own planner: this file is a whole planner and the program that benchmarks it.
//!
//! `one-waypoint` tries the straight line from start to goal; when an obstacle blocks it, it
//! draws random waypoints and returns start → waypoint → goal for the first one whose two
//! segments are free, failing with `budget` after `attempts` draws. Registered with the harness,
//! it gets the whole command line: `cargo run -p own-planner -- planners` lists it beside every
//! built-in planner, and `run`, `replay`, `report` and experiment files take `one-waypoint` like
//! any other id.

use std::process::ExitCode;

use harness::registry::{Kind, PlannerSpec, SteeringKind, register};
use planner_core::sampling::uniform_point;
use planner_core::{
    Budget, ChaCha8Rng, Counters, Outcome, ParamError, PlanOptions, Planner, PlannerConfig, Pose,
    Problem,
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
        let world = &problem.world;
        let mut counters = Counters {
            vertices: 2,
            ..Counters::default()
        };
        let path = |via: &[_]| via.iter().map(|&p| Pose::point(p)).collect();
        counters.collision_checks += 1;
        if world.segment_free(start, goal) {
            return Outcome::solved(path(&[start, goal]), Vec::new(), counters);
        }
        let mut budget = Budget::new(self.attempts, options);
        loop {
            if let Some(failure) = budget.exhausted(counters.samples) {
                return Outcome::failed(failure, counters);
            }
            let waypoint = uniform_point(rng, world.bounds());
            counters.samples += 1;
            counters.iterations += 1;
            counters.collision_checks += 2;
            if world.segment_free(start, waypoint) && world.segment_free(waypoint, goal) {
                counters.vertices = 3;
                return Outcome::solved(path(&[start, waypoint, goal]), Vec::new(), counters);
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
