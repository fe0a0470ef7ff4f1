//! What a planner returns from one call: its [`Outcome`] (status, path, curves, counters, the
//! explored graph for figures, improvements of an anytime planner) and the pieces it is built
//! from.
//!
//! Design choice: everything a planner reports is data; judging the path (validity, metrics) is
//! left to the judge (`judge`), never to the planner itself. This module depends on no other of
//! the crate, so steering, traces and the planner trait can all build outcomes.

use std::time::Duration;

use glam::DVec2;

use geometry::Curve;
use geometry::Pose;
use results::{EdgeKind, Failure, Limit};

/// Whether a planner found a path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Status {
    /// The planner claims `path` solves the problem (the validator checks the claim).
    Solved,
    /// No path; the reason says why.
    Failed(Failure),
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

/// One edge of the explored graph, between vertex indices.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Edge {
    /// Index of the first vertex.
    pub from: u32,
    /// Index of the second vertex.
    pub to: u32,
    /// What kind of move it is.
    pub kind: EdgeKind,
}

/// The explored structure, for figures: vertices and the edges between them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Graph {
    /// Vertex positions.
    pub vertices: Vec<DVec2>,
    /// Edges by vertex index.
    pub edges: Vec<Edge>,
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
    /// How consecutive path poses are joined: `curves[i]` drives from `path[i]` to `path[i + 1]`.
    /// Empty for straight segments (a polyline), which is what planners without steering return.
    pub curves: Vec<Curve>,
    /// For planners that improve a solution: every improvement of the best solution's cost (its
    /// length). Empty for planners that stop at their first solution.
    pub cost_trace: Vec<Improvement>,
    /// The path after shortcutting, when the planner was asked to simplify it
    /// ([`crate::shortcut`]); `path` and `curves` stay as the planner found them.
    pub simplified: Option<Route>,
    /// For a planner that plans in another process: that process's CPU time for this plan,
    /// which the harness reports as the trial's CPU time in place of the calling thread's.
    pub process_cpu: Option<Duration>,
    /// For a planner that plans in time: when the robot is at each pose of `path`, from 0.
    /// Empty for an untimed path, which the judge drives at the problem's top speed from t = 0.
    pub times: Vec<f64>,
    /// The limit that ended planning ([`crate::Budget::reached`]), if one did: for an anytime
    /// planner's solution as for a failure.
    pub limit: Option<Limit>,
}

/// One improvement of an anytime planner's best solution (the first solution included), with
/// the planner's counts when it happened ([`crate::Budget::progress`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Improvement {
    /// The planner's iteration when it happened.
    pub iteration: u64,
    /// The best cost (path length) from then on.
    pub cost: f64,
    /// CPU time from the start of `plan` (machine-dependent, unlike the counts).
    pub elapsed: Duration,
    /// Collision checks made by then.
    pub collision_checks: u64,
    /// Samples drawn by then.
    pub samples: u64,
}

/// A path as poses and the curves joining them (none: straight segments), as in [`Outcome`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Route {
    /// The poses, from the start.
    pub path: Vec<Pose>,
    /// `curves[i]` drives from `path[i]` to `path[i + 1]`; empty for a polyline.
    pub curves: Vec<Curve>,
}

impl Route {
    /// Total length: the curves', or the polyline's.
    pub fn length(&self) -> f64 {
        length_of(&self.path, &self.curves)
    }
}

/// The length of `path` joined by `curves`: the curves', or the polyline's when there are none.
pub fn length_of(path: &[Pose], curves: &[Curve]) -> f64 {
    if curves.is_empty() {
        path.windows(2)
            .map(|w| (w[1].position - w[0].position).length())
            .sum()
    } else {
        curves.iter().map(Curve::length).sum()
    }
}

impl Outcome {
    /// An outcome with `status` and `path` (joined by `curves`; none: straight segments),
    /// reporting the path's node count, with no graph, cost trace or shortcut path.
    pub fn new(status: Status, path: Vec<Pose>, curves: Vec<Curve>, counters: Counters) -> Self {
        Self {
            status,
            reported_nodes: path.len() as u64,
            path,
            counters,
            graph: None,
            curves,
            cost_trace: Vec::new(),
            simplified: None,
            process_cpu: None,
            times: Vec::new(),
            limit: None,
        }
    }

    /// A solution: `path` joined by `curves` (none: straight segments).
    pub fn solved(path: Vec<Pose>, curves: Vec<Curve>, counters: Counters) -> Self {
        Self::new(Status::Solved, path, curves, counters)
    }

    /// A failure with no path.
    pub fn failed(reason: Failure, counters: Counters) -> Self {
        Self::new(Status::Failed(reason), Vec::new(), Vec::new(), counters)
    }

    /// A solution when `result` holds the path and its curves, else the failure it names.
    pub fn of(result: Result<(Vec<Pose>, Vec<Curve>), Failure>, counters: Counters) -> Self {
        match result {
            Ok((path, curves)) => Self::solved(path, curves, counters),
            Err(reason) => Self::failed(reason, counters),
        }
    }

    /// The same outcome with the explored graph (when recorded).
    pub fn with_graph(self, graph: Option<Graph>) -> Self {
        Self { graph, ..self }
    }

    /// The same outcome with the time at each pose of its path.
    pub fn with_times(self, times: Vec<f64>) -> Self {
        Self { times, ..self }
    }

    /// The same outcome stopped by `limit` (none: by its answer or its own reason).
    pub fn with_limit(self, limit: Option<Limit>) -> Self {
        Self { limit, ..self }
    }

    /// The same outcome with the best cost's improvements.
    pub fn with_cost_trace(self, cost_trace: Vec<Improvement>) -> Self {
        Self { cost_trace, ..self }
    }

    /// The same outcome reporting `count` instead of the path's nodes: for a planner that
    /// reproduces a publication which counts something else.
    pub fn reporting(self, count: u64) -> Self {
        Self {
            reported_nodes: count,
            ..self
        }
    }
}
