//! `dccppa-code`: the paper's original DCCPPA script, reproduced exactly, defects included.
//!
//! Each pass of its loop, while the current point is farther than the goal tolerance from the
//! goal: if κ(current) > threshold, a "global search" draws up to `attempts` uniform points over
//! the whole map (x, then y) and jumps to the first with κ ≤ threshold, ignoring where the
//! current point is and where the goal lies; otherwise one local step of `min(step, d)` toward
//! the goal. Every new point is appended without any collision test, so jumps and steps may cross
//! obstacles. The reported count is the number of points in the path, start included (the goal is
//! not appended: the last point is within the tolerance of it).
//!
//! Where the script would crash (all draws of one search rejected) this returns
//! [`Failure::NoSample`]; where it would loop forever, it stops after `max_iterations` passes with
//! [`Failure::Budget`]. It makes no collision checks, so `collision_checks` is 0.
//!
//! Cost: O(iterations · obstacles + draws · obstacles).

use crate::kappa::KappaField;
use planner_core::sampling::uniform_point;
use planner_core::{
    Budget, ChaCha8Rng, EdgeKind, Event, Failure, Outcome, ParamError, PlanOptions, Planner,
    PlannerConfig, Pose, Probe, Problem,
};
use serde::{Deserialize, Serialize};

use crate::{step_toward, walk_edge, walk_outcome};

/// Parameters of `dccppa-code`; the defaults are the original script's constants.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DccppaCode {
    /// κ above which the script jumps (0.5).
    pub threshold: f64,
    /// Local step length (0.1).
    pub step: f64,
    /// Draws per global search before the script would crash (100).
    pub attempts: u64,
    /// Loop passes before giving up (the script has no cap; 100 000).
    pub max_iterations: u64,
}

impl Default for DccppaCode {
    fn default() -> Self {
        Self {
            threshold: 0.5,
            step: 0.1,
            attempts: 100,
            max_iterations: 100_000,
        }
    }
}

impl PlannerConfig for DccppaCode {
    fn check(&self) -> Result<(), ParamError> {
        ParamError::positive("threshold", self.threshold)?;
        ParamError::positive("step", self.step)?;
        ParamError::at_least_one("attempts", self.attempts)?;
        ParamError::at_least_one("max_iterations", self.max_iterations)
    }
}

impl Planner for DccppaCode {
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let kappa = KappaField::new(problem.world.obstacles());
        let goal = problem.goal.position;
        let mut budget = Budget::iterations(self.max_iterations, options);
        let mut probe = Probe::new(&problem.world, options.trace.as_ref());
        let mut current = problem.start.position;
        let mut path = Vec::with_capacity(128);
        path.push(Pose::point(current));
        probe.vertex(0, current);
        let mut jumps = Vec::with_capacity(128);

        let failure = loop {
            let to_goal = goal - current;
            let d = to_goal.length();
            if d <= problem.goal_tolerance {
                break None;
            }
            if let Some(reason) = budget.exhausted(&probe.counters) {
                break Some(reason);
            }
            probe.counters.iterations += 1;
            let here = kappa.at(current);
            if here > self.threshold {
                // The script's global search: any point of the map whose κ is low, unchecked.
                let found = (0..self.attempts).find_map(|_| {
                    let p = uniform_point(rng, problem.world.bounds());
                    probe.sample(p);
                    let k = kappa.at(p);
                    let accepted = k <= self.threshold;
                    probe.emit(|| Event::Candidate {
                        at: [p.x, p.y],
                        kappa: k,
                        accepted,
                        why: if accepted {
                            "kappa within threshold"
                        } else {
                            "kappa above threshold"
                        }
                        .to_string(),
                    });
                    accepted.then_some(p)
                });
                let Some(p) = found else {
                    break Some(Failure::NoSample);
                };
                probe.emit(|| Event::Jump {
                    from: [current.x, current.y],
                    to: [p.x, p.y],
                });
                jumps.push(true);
                current = p;
                path.push(Pose::point(current));
                walk_edge(&probe, path.len(), current, EdgeKind::Jump, None);
            } else {
                let next = step_toward(current, goal, to_goal, d, self.step);
                probe.emit(|| Event::LocalStep {
                    from: [current.x, current.y],
                    to: [next.x, next.y],
                    kappa: here,
                    threshold: self.threshold,
                });
                jumps.push(false);
                current = next;
                path.push(Pose::point(current));
                walk_edge(&probe, path.len(), current, EdgeKind::LocalStep, None);
            }
        };

        walk_outcome(path, Vec::new(), &jumps, failure, &probe, options)
            .with_limit(budget.reached())
    }
}
