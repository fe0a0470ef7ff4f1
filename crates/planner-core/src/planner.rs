//! The contract between planners and the harness: the [`Planner`] trait and the [`Outcome`] every
//! planner returns.
//!
//! Design choice: the trait has one method and takes the random generator as a concrete
//! `ChaCha8Rng`, so it stays object-safe (the harness holds `Box<dyn Planner>`) without dynamic
//! dispatch on every random draw, and a trial is fully determined by (problem, planner parameters,
//! seed). Everything a planner reports is data in [`Outcome`]; judging the path (validity,
//! metrics) is left to the judge (`judge`), never to the planner itself.

use std::time::{Duration, Instant};

use glam::DVec2;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::problem::Problem;
use geometry::Curve;
use geometry::Pose;
use results::{EdgeKind, Failure};

/// A path planner. Implementations must be deterministic given the generator's state.
pub trait Planner: Send + Sync {
    /// Plans on `problem`, drawing every random number from `rng`.
    ///
    /// Must return within the planner's own budget (iterations, samples) and soon after
    /// `options.deadline`, if set; running out is a [`Status::Failed`] with its reason, never a
    /// panic or a hang.
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome;

    /// Work that depends on the problem's map alone, done before a trial's `plan` and outside
    /// its timing (the harness calls it before starting the clock): a reference planner builds
    /// its obstacle graph here, once per map, so no trial pays for it. It must not change what
    /// `plan` returns, only how long `plan` takes; it stops soon after `options.deadline`. By
    /// default there is none.
    fn prepare(&self, problem: &Problem, options: &PlanOptions) {
        let _ = (problem, options);
    }
}

/// A planner that is its own parameter set, read from experiment files.
///
/// `Default` gives the documented defaults; serde reads and writes the parameters by name (the
/// type should use `#[serde(default, deny_unknown_fields)]`), so the harness can list them, merge
/// a file's values over the defaults and record the full set it ran with.
pub trait PlannerConfig: Planner + Default + Serialize + DeserializeOwned + 'static {
    /// Checks the parameter values (types are checked by serde already).
    fn check(&self) -> Result<(), ParamError>;

    /// Whether the planner can run on `problem` at all, or what the problem lacks (a Dubins
    /// planner needs a turning radius and headings). Planners without needs accept every problem.
    fn supports(problem: &Problem) -> Result<(), &'static str> {
        let _ = problem;
        Ok(())
    }
}

/// A parameter value a planner cannot run with.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("parameter `{param}` {message}")]
pub struct ParamError {
    /// The parameter's name.
    pub param: &'static str,
    /// What is wrong with its value ("must be positive, got -1").
    pub message: String,
}

impl ParamError {
    /// Fails unless `value` is finite and positive.
    pub fn positive(param: &'static str, value: f64) -> Result<(), Self> {
        if value.is_finite() && value > 0.0 {
            Ok(())
        } else {
            Err(Self {
                param,
                message: format!("must be a positive number, got {value}"),
            })
        }
    }

    /// Fails unless `value` lies in `[lo, hi]`.
    pub fn within(param: &'static str, value: f64, lo: f64, hi: f64) -> Result<(), Self> {
        if (lo..=hi).contains(&value) {
            Ok(())
        } else {
            Err(Self {
                param,
                message: format!("must lie in [{lo}, {hi}], got {value}"),
            })
        }
    }

    /// Fails unless `value` is at least 1.
    pub fn at_least_one(param: &'static str, value: u64) -> Result<(), Self> {
        if value >= 1 {
            Ok(())
        } else {
            Err(Self {
                param,
                message: "must be at least 1, got 0".to_string(),
            })
        }
    }
}

/// A per-trial time limit that is cheap to poll in an inner loop: it reads the clock only every
/// 64th call.
#[derive(Clone, Debug)]
pub struct Deadline {
    at: Option<Instant>,
    calls: u32,
}

impl Deadline {
    /// The deadline of `options` (none: never passes).
    pub fn new(options: &PlanOptions) -> Self {
        Self {
            at: options.deadline,
            calls: 0,
        }
    }

    /// Whether the deadline has passed (checked on every 64th call).
    #[inline]
    pub fn passed(&mut self) -> bool {
        let Some(at) = self.at else {
            return false;
        };
        self.calls = self.calls.wrapping_add(1);
        self.calls.is_multiple_of(64) && Instant::now() >= at
    }
}

/// Requests that hold for every planner, set by the harness per trial.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PlanOptions {
    /// Give up with [`Failure::Timeout`] once this instant has passed.
    pub deadline: Option<Instant>,
    /// Fill [`Outcome::graph`] with the explored vertices and edges (costs memory).
    pub record_graph: bool,
    /// The trial's index in its experiment, for planners that pass it on (an external process).
    pub trial: u64,
    /// The seed the trial's generator was made from, for planners that pass it on; in-process
    /// planners draw from the generator instead.
    pub seed: u64,
    /// Record the planner's decisions here ([`crate::trace`]); `None`, the default, records
    /// nothing.
    pub trace: Option<crate::trace::Trace>,
}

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
}

/// One improvement of an anytime planner's best solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Improvement {
    /// The planner's iteration when it happened.
    pub iteration: u64,
    /// The best cost (path length) from then on.
    pub cost: f64,
    /// Wall-clock time from the start of `plan` (machine-dependent, unlike the other two).
    pub elapsed: Duration,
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
        if self.curves.is_empty() {
            self.path
                .windows(2)
                .map(|w| (w[1].position - w[0].position).length())
                .sum()
        } else {
            self.curves.iter().map(Curve::length).sum()
        }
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

/// A planner's hard budget: a cap on a count it keeps (iterations or samples) and the trial's
/// deadline, checked together at the top of its main loop.
#[derive(Clone, Debug)]
pub struct Budget {
    limit: u64,
    deadline: Deadline,
}

impl Budget {
    /// At most `limit` of the counted units, and the deadline of `options`.
    pub fn new(limit: u64, options: &PlanOptions) -> Self {
        Self {
            limit,
            deadline: Deadline::new(options),
        }
    }

    /// Why the planner must stop having used `used` units, if it must: [`Failure::Budget`] once
    /// `used` reaches the limit, else [`Failure::Timeout`] once the deadline has passed.
    #[inline]
    pub fn exhausted(&mut self, used: u64) -> Option<Failure> {
        if used >= self.limit {
            Some(Failure::Budget)
        } else if self.deadline.passed() {
            Some(Failure::Timeout)
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_budget_runs_out_at_its_limit_and_never_without_a_deadline() {
        let mut budget = Budget::new(3, &PlanOptions::default());
        assert_eq!((0..3).filter_map(|used| budget.exhausted(used)).count(), 0);
        assert_eq!(budget.exhausted(3), Some(Failure::Budget));
        let past = PlanOptions {
            deadline: Some(Instant::now()),
            ..PlanOptions::default()
        };
        let mut late = Budget::new(u64::MAX, &past);
        let first = (0..1000).find_map(|used| late.exhausted(used));
        assert_eq!(first, Some(Failure::Timeout));
    }

    #[test]
    fn planner_is_object_safe() {
        struct Straight;
        impl Planner for Straight {
            fn plan(&self, problem: &Problem, _: &mut ChaCha8Rng, _: &PlanOptions) -> Outcome {
                Outcome::solved(
                    vec![problem.start, problem.goal],
                    Vec::new(),
                    Counters::default(),
                )
            }
        }
        let planners: Vec<Box<dyn Planner>> = vec![Box::new(Straight)];
        let problem = Problem::new(&scenario::Problem {
            bounds: geometry::Aabb::new(DVec2::ZERO, DVec2::ONE),
            obstacles: Vec::new(),
            start: Pose::point(DVec2::ZERO),
            goal: Pose::point(DVec2::ONE),
            goal_tolerance: 0.1,
            turning_radius: None,
            timing: None,
        });
        let out = planners[0].plan(
            &problem,
            &mut geometry::seed::trial_rng(1),
            &PlanOptions::default(),
        );
        assert_eq!((out.status, out.reported_nodes), (Status::Solved, 2));
    }
}
