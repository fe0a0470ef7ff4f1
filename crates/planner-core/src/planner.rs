//! The contract between planners and the harness: the [`Planner`] trait and the [`Outcome`] every
//! planner returns.
//!
//! Design choice: the trait has one method and takes the random generator as a concrete
//! `ChaCha8Rng`, so it stays object-safe (the harness holds `Box<dyn Planner>`) without dynamic
//! dispatch on every random draw, and a trial is fully determined by (problem, planner parameters,
//! seed). Everything a planner reports is data in [`Outcome`]; judging the path (validity,
//! metrics) is left to the core's validator and metrics, never to the planner itself.

use std::fmt;
use std::time::Instant;

use glam::DVec2;
use rand_chacha::ChaCha8Rng;

use crate::geometry::Pose;
use crate::scenario::Problem;

/// A path planner. Implementations must be deterministic given the generator's state.
pub trait Planner: Send + Sync {
    /// Plans on `problem`, drawing every random number from `rng`.
    ///
    /// Must return within the planner's own budget (iterations, samples) and soon after
    /// `options.deadline`, if set; running out is a [`Status::Failed`] with its reason, never a
    /// panic or a hang.
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome;
}

/// Requests that hold for every planner, set by the harness per trial.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PlanOptions {
    /// Give up with [`Failure::Timeout`] once this instant has passed.
    pub deadline: Option<Instant>,
    /// Fill [`Outcome::graph`] with the explored vertices and edges (costs memory).
    pub record_graph: bool,
}

/// Whether a planner found a path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Status {
    /// The planner claims `path` solves the problem (the validator checks the claim).
    Solved,
    /// No path; the reason says why.
    Failed(Failure),
}

/// Why a planner gave up.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Failure {
    /// The iteration or sample budget ran out.
    Budget,
    /// A sampler exhausted its attempts without an acceptable sample.
    NoSample,
    /// The explored graph holds no path from start to goal and cannot grow further.
    Disconnected,
    /// The per-trial time limit passed.
    Timeout,
    /// The planner panicked; the harness records the message.
    Panic(String),
}

impl fmt::Display for Failure {
    /// The `failure` column of `trials.csv`: `budget`, `no_sample`, `disconnected`, `timeout` or
    /// `panic: <message>`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Budget => f.write_str("budget"),
            Self::NoSample => f.write_str("no_sample"),
            Self::Disconnected => f.write_str("disconnected"),
            Self::Timeout => f.write_str("timeout"),
            Self::Panic(message) => write!(f, "panic: {message}"),
        }
    }
}

/// The planner's own work counters. Each counts events of the planner's run, not of any
/// post-processing the harness does.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counters {
    /// Random configurations drawn, accepted or rejected.
    pub samples: u64,
    /// Vertices in the planner's final tree, roadmap or path structure.
    pub vertices: u64,
    /// Edges stored.
    pub edges: u64,
    /// Point and segment collision queries made.
    pub collision_checks: u64,
    /// Iterations of the planner's main loop.
    pub iterations: u64,
}

/// The explored structure, for figures: vertices and the edges between them (by index).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Graph {
    /// Vertex positions.
    pub vertices: Vec<DVec2>,
    /// Edges as pairs of vertex indices.
    pub edges: Vec<(u32, u32)>,
}

/// Everything a planner returns from one trial.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// Solved or failed with a reason.
    pub status: Status,
    /// The path from start toward goal (may be empty or partial on failure).
    pub path: Vec<Pose>,
    /// Work counters.
    pub counters: Counters,
    /// The count the planner's own publication reports; for fair planners, the path's node count.
    pub reported_nodes: u64,
    /// The explored graph, only when [`PlanOptions::record_graph`] asked for it.
    pub graph: Option<Graph>,
}

impl Outcome {
    /// A failure with no path.
    pub fn failed(reason: Failure, counters: Counters) -> Self {
        Self {
            status: Status::Failed(reason),
            path: Vec::new(),
            counters,
            reported_nodes: 0,
            graph: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn failure_reasons_print_as_the_csv_column() {
        assert_eq!(Failure::Budget.to_string(), "budget");
        assert_eq!(Failure::NoSample.to_string(), "no_sample");
        assert_eq!(Failure::Disconnected.to_string(), "disconnected");
        assert_eq!(Failure::Timeout.to_string(), "timeout");
        assert_eq!(
            Failure::Panic("index out of bounds".into()).to_string(),
            "panic: index out of bounds"
        );
    }

    #[test]
    fn planner_is_object_safe() {
        struct Straight;
        impl Planner for Straight {
            fn plan(&self, problem: &Problem, _: &mut ChaCha8Rng, _: &PlanOptions) -> Outcome {
                Outcome {
                    status: Status::Solved,
                    path: vec![problem.start, problem.goal],
                    counters: Counters::default(),
                    reported_nodes: 2,
                    graph: None,
                }
            }
        }
        let planners: Vec<Box<dyn Planner>> = vec![Box::new(Straight)];
        assert_eq!(planners.len(), 1);
    }
}
