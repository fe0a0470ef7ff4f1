//! `dccppa`: DCCPPA as the paper describes it, with the original code's defects fixed.
//!
//! From the current point it takes a local step of `min(step, d)` toward the goal when that step
//! is acceptable: its end has κ ≤ threshold (the goal itself is exempt) and the segment is
//! collision-free by the exact test. Otherwise it runs a directional global search: up to
//! `attempts` candidates `current + r · (cos θ, sin θ)`, with θ uniform within a cone around the
//! direction to the goal and r uniform in `[min(step, d), d]` (so a jump never overshoots the
//! goal's distance). The cone's half-angle starts at `cone_deg` and widens linearly to 180° over
//! the attempts, so a blocked planner looks sideways and then backwards only after failing
//! ahead. The first candidate inside the bounds, with κ ≤ threshold and a collision-free segment
//! from the current point, becomes the next node.
//!
//! Choices where the paper is silent, and why:
//! - *When to jump.* The paper jumps when κ(current) > threshold. Since every node this planner
//!   adds satisfies κ ≤ threshold, that rule could only fire at the start; it is applied to the
//!   step's end instead, which is what the rule protects against.
//! - *Start and goal are exempt* from the threshold: they are given, not chosen.
//! - *Cone, widening, jump length* stand in for the paper's "directional" global search, which it
//!   describes in words only.
//! - *No orientation, graph, perimeter nodes or adaptive density*: the paper describes them but
//!   neither defines them precisely nor do they appear in its code; they are left out rather
//!   than invented. A real curvature constraint belongs to the Dubins variant.
//! - *Dead ends*: when every candidate of a search is rejected (the original code crashes
//!   there), the planner backtracks: it drops the current node and searches again from the one
//!   before it (from the start, it simply searches again). Only running out of iterations or
//!   samples ends a run, with [`Failure::Budget`].
//!
//! Guarantee: every edge of a solved path is collision-free and inside the bounds, and every
//! node but the start and the goal has κ ≤ threshold. It is not complete: the threshold can close
//! every way to the goal, and the search is random.

use std::f64::consts::PI;

use crate::kappa::KappaField;
use planner_core::sampling::uniform;
use planner_core::{
    Budget, ChaCha8Rng, DVec2, EdgeKind, Event, Limit, Outcome, ParamError, PlanOptions, Planner,
    PlannerConfig, Pose, Probe, Problem, Step, World,
};
use serde::{Deserialize, Serialize};

use crate::{step_toward, walk_edge, walk_outcome};

/// Parameters of `dccppa`; threshold, step and attempts default to the original code's values.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Dccppa {
    /// Largest κ allowed at a node other than start and goal (0.5).
    pub threshold: f64,
    /// Local step length: a length, or `"auto"` for [`STEP_SHARE`] of the map's longest side
    /// (`"auto"`: 0.1 on the paper's 10 × 10 map, the original code's value).
    pub step: Step,
    /// Candidates per global search (100).
    pub attempts: u64,
    /// Initial half-angle of the search cone around the goal direction, degrees (30).
    pub cone_deg: f64,
    /// Loop passes before giving up (100 000).
    pub max_iterations: u64,
    /// Global-search candidates drawn before giving up (1 000 000).
    pub max_samples: u64,
}

impl Default for Dccppa {
    fn default() -> Self {
        Self {
            threshold: 0.5,
            step: Step::Auto,
            attempts: 100,
            cone_deg: 30.0,
            max_iterations: 100_000,
            max_samples: 1_000_000,
        }
    }
}

impl PlannerConfig for Dccppa {
    fn check(&self) -> Result<(), ParamError> {
        ParamError::positive("threshold", self.threshold)?;
        self.step.check("step")?;
        ParamError::at_least_one("attempts", self.attempts)?;
        ParamError::within("cone_deg", self.cone_deg, 0.0, 180.0)?;
        ParamError::at_least_one("max_iterations", self.max_iterations)?;
        ParamError::at_least_one("max_samples", self.max_samples)
    }
}

/// The share of the map's longest side a step of `"auto"` is: the original code's 0.1 on the
/// paper's 10 × 10 map.
pub const STEP_SHARE: f64 = 0.01;

impl Dccppa {
    /// The `attempt`-th candidate of a global search from `from`, whose goal lies `d` away in
    /// direction `toward` (radians): a direction within the cone around it, then a distance
    /// uniform in `[min(step, d), d]`, the step being the one on `world`.
    pub(crate) fn jump_candidate(
        &self,
        rng: &mut ChaCha8Rng,
        world: &World,
        from: DVec2,
        toward: f64,
        d: f64,
        attempt: u64,
    ) -> DVec2 {
        let half = self.cone_half_angle(attempt);
        let angle = toward + uniform(rng, -half, half);
        let r = uniform(rng, self.step.on(world, STEP_SHARE).min(d), d);
        from + r * DVec2::from_angle(angle)
    }

    /// The half-angle (radians) of the cone for the `attempt`-th candidate of a search.
    fn cone_half_angle(&self, attempt: u64) -> f64 {
        let start = self.cone_deg.to_radians();
        if self.attempts <= 1 {
            return start;
        }
        start + (PI - start) * attempt as f64 / (self.attempts - 1) as f64
    }
}

impl Planner for Dccppa {
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let world = &problem.world;
        let step = self.step.on(world, STEP_SHARE);
        let goal = problem.goal.position;
        let kappa = KappaField::new(world.obstacles());
        let acceptable = |p: DVec2| p == goal || kappa.at(p) <= self.threshold;
        let mut budget = Budget::iterations(self.max_iterations, options)
            .capped(Limit::Samples, self.max_samples);
        let mut probe = Probe::new(world, options.trace.as_ref());
        let mut current = problem.start.position;
        let mut path = Vec::with_capacity(128);
        path.push(Pose::point(current));
        probe.vertex(0, current);
        let mut jumps = Vec::with_capacity(128);
        let candidate_event = |at: DVec2, accepted: bool, why: &str| Event::Candidate {
            at: [at.x, at.y],
            kappa: kappa.at(at),
            accepted,
            why: why.to_string(),
        };

        let failure = 'search: loop {
            let to_goal = goal - current;
            let d = to_goal.length();
            if d <= problem.goal_tolerance {
                break None;
            }
            if let Some(reason) = budget.exhausted(&probe.counters) {
                break Some(reason);
            }
            probe.counters.iterations += 1;

            let step_end = step_toward(current, goal, to_goal, d, step);
            probe.emit(|| Event::LocalStep {
                from: [current.x, current.y],
                to: [step_end.x, step_end.y],
                kappa: kappa.at(step_end),
                threshold: self.threshold,
            });
            if acceptable(step_end) && probe.segment_free(current, step_end) {
                jumps.push(false);
                current = step_end;
                path.push(Pose::point(current));
                walk_edge(&probe, path.len(), current, EdgeKind::LocalStep, None);
                continue;
            }

            let heading = geometry::trig::atan2(to_goal.y, to_goal.x);
            let mut found = None;
            for attempt in 0..self.attempts {
                if let Some(reason) = budget.exhausted(&probe.counters) {
                    break 'search Some(reason);
                }
                let candidate = self.jump_candidate(rng, world, current, heading, d, attempt);
                probe.sample(candidate);
                if !world.bounds().contains(candidate) {
                    probe.emit(|| candidate_event(candidate, false, "outside the bounds"));
                    continue;
                }
                if !acceptable(candidate) {
                    probe.emit(|| candidate_event(candidate, false, "kappa above threshold"));
                    continue;
                }
                let free = probe.segment_free(current, candidate);
                probe.emit(|| {
                    candidate_event(candidate, free, if free { "free" } else { "blocked" })
                });
                if free {
                    found = Some(candidate);
                    break;
                }
            }
            match found {
                Some(next) => {
                    probe.emit(|| Event::Jump {
                        from: [current.x, current.y],
                        to: [next.x, next.y],
                    });
                    jumps.push(true);
                    current = next;
                    path.push(Pose::point(current));
                    walk_edge(&probe, path.len(), current, EdgeKind::Jump, None);
                }
                None if path.len() > 1 => {
                    path.pop();
                    jumps.pop();
                    current = path.last().expect("the start stays").position;
                    probe.emit(|| Event::Backtrack {
                        to: [current.x, current.y],
                    });
                }
                None => {}
            }
        };

        walk_outcome(path, Vec::new(), &jumps, failure, &probe, options)
            .with_limit(budget.reached())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cone_widens_from_its_start_to_a_half_turn() {
        let p = Dccppa::default();
        assert!((p.cone_half_angle(0) - 30f64.to_radians()).abs() < 1e-15);
        assert!((p.cone_half_angle(99) - PI).abs() < 1e-15);
        let single = Dccppa {
            attempts: 1,
            ..Dccppa::default()
        };
        assert_eq!(single.cone_half_angle(0), 30f64.to_radians());
    }
}
