//! The contract between planners and the harness: the [`Planner`] trait, its parameters
//! ([`PlannerConfig`]), the options of one call ([`PlanOptions`]) and a planner's hard
//! [`Budget`]; what it returns is [`crate::outcome`]'s.
//!
//! Design choice: the trait has one method and takes the random generator as a concrete
//! `ChaCha8Rng`, so it stays object-safe (the harness holds `Box<dyn Planner>`) without dynamic
//! dispatch on every random draw, and a trial is fully determined by (problem, planner parameters,
//! seed). Everything a planner reports is data in [`Outcome`]; judging the path (validity,
//! metrics) is left to the judge (`judge`), never to the planner itself.

use std::time::Instant;

use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::outcome::Outcome;
use crate::problem::Problem;
use crate::trace::Trace;
use results::Failure;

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
    pub trace: Option<Trace>,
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
    use crate::outcome::{Counters, Status};
    use geometry::{DVec2, Pose};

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
