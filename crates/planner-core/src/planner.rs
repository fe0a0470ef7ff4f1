//! The contract between planners and the harness: the [`Planner`] trait, its parameters
//! ([`PlannerConfig`]), the options of one call ([`PlanOptions`]) and a planner's hard
//! [`Budget`]; what it returns is [`crate::outcome`]'s.
//!
//! Design choice: the trait has one method and takes the random generator as a concrete
//! `ChaCha8Rng`, so it stays object-safe (the harness holds `Box<dyn Planner>`) without dynamic
//! dispatch on every random draw, and a trial is fully determined by (problem, planner parameters,
//! seed). Everything a planner reports is data in [`Outcome`]; judging the path (validity,
//! metrics) is left to the judge (`judge`), never to the planner itself.

use std::time::{Duration, Instant};

use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::outcome::{Counters, Improvement, Outcome};
use crate::problem::Problem;
use crate::trace::Trace;
use results::{Failure, Limit, Limits};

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
    /// The limits every planner of the experiment shares ([`Budget`] checks them).
    pub limits: Limits,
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

/// The CPU time this thread has used since the clock was made.
#[derive(Clone, Debug)]
struct CpuClock(Option<Duration>);

impl CpuClock {
    fn start() -> Self {
        Self(thread_cpu())
    }

    fn elapsed(&self) -> Duration {
        self.0
            .zip(thread_cpu())
            .map_or(Duration::ZERO, |(start, now)| now.saturating_sub(start))
    }
}

fn thread_cpu() -> Option<Duration> {
    cpu_time::ThreadTime::try_now()
        .ok()
        .map(|t| t.as_duration())
}

/// A planner's hard budget: its own caps on counts it keeps (iterations, samples), the
/// experiment's shared [`Limits`] and the trial's deadline, checked together at the top of its
/// main loop. Planning stops at the first reached, and the budget remembers which
/// ([`Budget::reached`]) for the `stopped_by` column. It also stamps the planner's progress
/// ([`Budget::progress`]) with the CPU time since it was made.
#[derive(Clone, Debug)]
pub struct Budget {
    /// Each count's cap: the lower of the planner's own and the shared one.
    caps: [(Limit, Option<u64>); 3],
    cpu_limit: Option<Duration>,
    deadline: Deadline,
    /// Started only for a CPU limit or a planner that records its progress: reading a thread's
    /// CPU clock is a system call, which a fast planner's every plan should not pay for.
    clock: Option<CpuClock>,
    calls: u32,
    reached: Option<Limit>,
}

impl Budget {
    /// The limits and deadline of `options` alone: for a planner without a cap of its own.
    pub fn shared(options: &PlanOptions) -> Self {
        let limits = options.limits;
        Self {
            caps: [
                (Limit::Iterations, limits.iterations),
                (Limit::Samples, limits.samples),
                (Limit::CollisionChecks, limits.collision_checks),
            ],
            cpu_limit: limits
                .time_ms
                .map(|ms| Duration::from_secs_f64(ms / 1000.0)),
            deadline: Deadline::new(options),
            clock: limits.time_ms.map(|_| CpuClock::start()),
            calls: 0,
            reached: None,
        }
    }

    /// At most `cap` iterations of the planner's own, the limits and deadline of `options`.
    pub fn iterations(cap: u64, options: &PlanOptions) -> Self {
        Self::shared(options).capped(Limit::Iterations, cap)
    }

    /// At most `cap` samples of the planner's own, the limits and deadline of `options`.
    pub fn samples(cap: u64, options: &PlanOptions) -> Self {
        Self::shared(options).capped(Limit::Samples, cap)
    }

    /// The same budget keeping the CPU time from now, for [`Budget::progress`]: an anytime
    /// planner's (one that stops at its first solution has its progress stamped by the harness).
    pub fn recording_progress(mut self) -> Self {
        self.clock.get_or_insert_with(CpuClock::start);
        self
    }

    /// The same budget with at most `cap` of `limit`'s count, besides its other caps.
    pub fn capped(mut self, limit: Limit, cap: u64) -> Self {
        for (kind, current) in &mut self.caps {
            if *kind == limit {
                *current = Some(current.map_or(cap, |c| c.min(cap)));
            }
        }
        self
    }

    /// Why the planner must stop having done `used`, if it must: [`Failure::Budget`] once a
    /// count reaches its cap (iterations, then samples, then collision checks, when several
    /// are reached at once) or the CPU time its limit, else [`Failure::Timeout`] once the
    /// deadline has passed. The clocks are read on every 64th call.
    #[inline]
    pub fn exhausted(&mut self, used: &Counters) -> Option<Failure> {
        let count = |limit| match limit {
            Limit::Iterations => used.iterations,
            Limit::Samples => used.samples,
            Limit::CollisionChecks => used.collision_checks,
            Limit::CpuTime => 0,
        };
        let reached = self
            .caps
            .iter()
            .find(|&&(limit, cap)| cap.is_some_and(|cap| count(limit) >= cap))
            .map(|&(limit, _)| limit);
        if let Some(limit) = reached.or_else(|| self.out_of_cpu()) {
            self.reached = Some(limit);
            return Some(Failure::Budget);
        }
        self.deadline.passed().then_some(Failure::Timeout)
    }

    /// As [`Budget::exhausted`], and also when the next step, which may make up to
    /// `next_checks` collision checks, could pass the checks' cap: for a planner whose only
    /// answer comes after its last step (PRM*), so that the answer comes within the budget.
    pub fn exhausted_before(&mut self, used: &Counters, next_checks: u64) -> Option<Failure> {
        let cap = self
            .caps
            .iter()
            .find(|c| c.0 == Limit::CollisionChecks)
            .and_then(|c| c.1);
        if cap.is_some_and(|cap| used.collision_checks.saturating_add(next_checks) > cap) {
            self.reached = Some(Limit::CollisionChecks);
            return Some(Failure::Budget);
        }
        self.exhausted(used)
    }

    fn out_of_cpu(&mut self) -> Option<Limit> {
        let limit = self.cpu_limit?;
        self.calls = self.calls.wrapping_add(1);
        (self.calls.is_multiple_of(64) && self.spent() >= limit).then_some(Limit::CpuTime)
    }

    /// The shared limits left after `used` (and the CPU time spent so far): what a planner
    /// called within this one (a replanning round) may still use.
    pub fn remaining(&self, used: &Counters) -> Limits {
        let left = |limit: Limit, count: u64| {
            let cap = self.caps.iter().find(|c| c.0 == limit).and_then(|c| c.1)?;
            Some(cap.saturating_sub(count))
        };
        Limits {
            time_ms: self
                .cpu_limit
                .map(|l| l.saturating_sub(self.spent()).as_secs_f64() * 1000.0),
            collision_checks: left(Limit::CollisionChecks, used.collision_checks),
            samples: left(Limit::Samples, used.samples),
            iterations: left(Limit::Iterations, used.iterations),
        }
    }

    /// The limit that stopped the planner, if one did.
    pub fn reached(&self) -> Option<Limit> {
        self.reached
    }

    /// The CPU time since the budget was made (zero unless it keeps it: a CPU limit, or
    /// [`Budget::recording_progress`]).
    fn spent(&self) -> Duration {
        self.clock
            .as_ref()
            .map_or(Duration::ZERO, CpuClock::elapsed)
    }

    /// The planner's progress now: its best cost `cost`, its counts and the CPU time since
    /// the budget was made ([`Budget::recording_progress`]).
    pub fn progress(&self, used: &Counters, cost: f64) -> Improvement {
        Improvement {
            iteration: used.iterations,
            cost,
            elapsed: self.spent(),
            collision_checks: used.collision_checks,
            samples: used.samples,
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
        let mut budget = Budget::iterations(3, &PlanOptions::default());
        let used = |iterations| Counters {
            iterations,
            ..Counters::default()
        };
        assert_eq!((0..3).filter_map(|n| budget.exhausted(&used(n))).count(), 0);
        assert_eq!(budget.reached(), None);
        assert_eq!(budget.exhausted(&used(3)), Some(Failure::Budget));
        assert_eq!(budget.reached(), Some(Limit::Iterations));
        let past = PlanOptions {
            deadline: Some(Instant::now()),
            ..PlanOptions::default()
        };
        let mut late = Budget::iterations(u64::MAX, &past);
        let first = (0..1000).find_map(|n| late.exhausted(&used(n)));
        assert_eq!((first, late.reached()), (Some(Failure::Timeout), None));
    }

    /// A shared limit stops a planner whose own cap is far off, and names its kind; with two
    /// reached at once, iterations are named before samples and samples before checks.
    #[test]
    fn shared_limits_stop_at_the_first_reached_and_say_which() {
        let options = PlanOptions {
            limits: Limits {
                collision_checks: Some(10),
                samples: Some(100),
                ..Limits::default()
            },
            ..PlanOptions::default()
        };
        let mut budget = Budget::iterations(1000, &options);
        let mut used = Counters::default();
        while budget.exhausted(&used).is_none() {
            used.iterations += 1;
            used.collision_checks += 2;
            used.samples += 1;
        }
        assert_eq!(
            (used.iterations, budget.reached()),
            (5, Some(Limit::CollisionChecks))
        );
        let mut both = Budget::samples(5, &options);
        let at_once = Counters {
            samples: 100,
            collision_checks: 10,
            ..Counters::default()
        };
        assert_eq!(both.exhausted(&at_once), Some(Failure::Budget));
        assert_eq!(both.reached(), Some(Limit::Samples));
    }

    /// A CPU-time limit stops a busy loop once the thread has spent it.
    #[test]
    fn a_cpu_limit_stops_a_busy_loop() {
        let options = PlanOptions {
            limits: Limits {
                time_ms: Some(5.0),
                ..Limits::default()
            },
            ..PlanOptions::default()
        };
        let mut budget = Budget::shared(&options);
        let mut used = Counters::default();
        let mut spin = 0u64;
        while budget.exhausted(&used).is_none() {
            used.iterations += 1;
            for k in 0..1000u64 {
                spin = spin.wrapping_mul(31).wrapping_add(k);
            }
        }
        assert_eq!(budget.reached(), Some(Limit::CpuTime), "{spin}");
        assert!(budget.progress(&used, 1.0).elapsed >= Duration::from_millis(5));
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
