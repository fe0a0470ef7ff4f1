//! `dccppa-dubins`: [`Dccppa`] for a car that turns no tighter than the scenario's
//! `turning_radius`, so the paper's promise of a curvature constraint becomes a real one.
//!
//! The walk is `dccppa`'s, with poses instead of points and Dubins curves instead of segments:
//! - *Local step*: the first `min(step, L)` of the shortest Dubins curve from the current pose to
//!   the goal pose (length `L`), accepted when its end has κ ≤ threshold (the goal is exempt)
//!   and the exact arc-and-segment check passes. A step of the whole remaining curve lands on
//!   the goal pose itself, heading included, which is the only way a run ends.
//! - *Global search*: candidate positions drawn exactly as `dccppa` draws them (a widening cone
//!   around the goal direction, distance within the goal's), each facing the goal from where it
//!   stands (the goal's own heading if it stands on the goal), joined by the shortest Dubins
//!   curve from the current pose; the first inside the bounds, with κ ≤ threshold and a free
//!   curve, is the next node.
//! - *Dead ends* backtrack, and budgets end a run, as in `dccppa`, with one difference: after
//!   backtracking, the next move from the node backed up to is a global search, not the local
//!   step. A car can drive into a pose from which every forward curve is blocked (facing an
//!   obstacle closer than its turning radius); retaking the step would lead straight back into
//!   it, so the walk backs up, a search at a time, until a jump gets it out.
//!
//! Design choice: the local step follows the shortest curve to the goal and recomputes it from
//! each new pose. A suffix of a shortest Dubins path is itself a shortest path, so unobstructed
//! steps trace one curve, and the path from any pose reached by a jump is again the shortest.
//! Jump candidates face the goal so that the steps after a jump head for it.
//!
//! Guarantee: every curve of a solved path turns at the scenario's radius, is collision-free and
//! inside the bounds; every node but the start and the goal has κ ≤ threshold; the path ends at
//! the goal pose. Not complete, like `dccppa`.

use crate::kappa::KappaField;
use planner_core::steer::steering_for;
use planner_core::trace::xy;
use planner_core::{
    Budget, ChaCha8Rng, Curve, DVec2, Dubins, EdgeKind, Event, Failure, Limit, Outcome, ParamError,
    PlanOptions, Planner, PlannerConfig, Probe, Problem, State, Steering, World,
};
use serde::{Deserialize, Serialize};

use crate::{Dccppa, walk_edge, walk_outcome};

/// Parameters of `dccppa-dubins`: exactly `dccppa`'s, with the same defaults.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct DccppaDubins(pub Dccppa);

impl PlannerConfig for DccppaDubins {
    fn check(&self) -> Result<(), ParamError> {
        self.0.check()
    }

    fn supports(problem: &Problem) -> Result<(), &'static str> {
        Dubins::for_problem(problem).map(|_| ())
    }
}

impl Planner for DccppaDubins {
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let steering: Dubins = match steering_for(problem) {
            Ok(s) => s,
            Err(failed) => return *failed,
        };
        let params = &self.0;
        let world = &problem.world;
        let step = params.step.on(world, crate::fair::STEP_SHARE);
        let goal = State::of(problem.goal);
        let kappa = KappaField::new(world.obstacles());
        let acceptable = |p: DVec2| p == goal.position || kappa.at(p) <= params.threshold;
        let mut budget = Budget::iterations(params.max_iterations, options)
            .capped(Limit::Samples, params.max_samples);
        let mut probe = Probe::new(world, options.trace.as_ref());
        let mut states = Vec::with_capacity(128);
        states.push(State::of(problem.start));
        probe.vertex(0, problem.start.position);
        let mut curves: Vec<Curve> = Vec::with_capacity(128);
        let mut jumps = Vec::with_capacity(128);
        let mut backed_up = false;

        let failure = 'search: loop {
            let current = *states.last().expect("the start stays");
            let to_goal = steering.connect(current, goal);
            let remaining = to_goal.length();
            if remaining == 0.0 {
                break None;
            }
            if let Some(reason) = budget.exhausted(&probe.counters) {
                break Some(reason);
            }
            probe.counters.iterations += 1;

            let (step, step_end) = if remaining <= step {
                (to_goal, goal)
            } else {
                let step = to_goal.truncated(step);
                (step, step.end())
            };
            if !backed_up {
                probe.emit(|| Event::LocalStep {
                    from: xy(current.position),
                    to: xy(step_end.position),
                    kappa: kappa.at(step_end.position),
                    threshold: params.threshold,
                });
            }
            if !backed_up && acceptable(step_end.position) && probe.curve_free(&step) {
                states.push(step_end);
                curves.push(step);
                jumps.push(false);
                let curve = curves.last();
                walk_edge(
                    &probe,
                    states.len(),
                    step_end.position,
                    EdgeKind::LocalStep,
                    curve,
                );
                continue;
            }

            let found = match self.jump(
                &steering,
                world,
                rng,
                (current, goal),
                (&acceptable, &kappa),
                (&mut probe, &mut budget),
            ) {
                Ok(found) => found,
                Err(reason) => break 'search Some(reason),
            };
            match found {
                Some((next, jump)) => {
                    probe.emit(|| Event::Jump {
                        from: xy(current.position),
                        to: xy(next.position),
                    });
                    states.push(next);
                    curves.push(jump);
                    jumps.push(true);
                    let curve = curves.last();
                    walk_edge(&probe, states.len(), next.position, EdgeKind::Jump, curve);
                    backed_up = false;
                }
                None if states.len() > 1 => {
                    states.pop();
                    curves.pop();
                    jumps.pop();
                    let back = states.last().expect("the start stays").position;
                    probe.emit(|| Event::Backtrack { to: xy(back) });
                    backed_up = true;
                }
                None => backed_up = false,
            }
        };

        let path = states.iter().map(|s| s.pose()).collect();
        walk_outcome(path, curves, &jumps, failure, &probe, options).with_limit(budget.reached())
    }
}

impl DccppaDubins {
    /// The global search from `current`: up to `attempts` candidates facing the goal, the first
    /// acceptable one joined by a free Dubins curve; `Err` when the budget runs out.
    fn jump(
        &self,
        steering: &Dubins,
        world: &World,
        rng: &mut ChaCha8Rng,
        (current, goal): (State, State),
        (acceptable, kappa): (&impl Fn(DVec2) -> bool, &KappaField),
        (probe, budget): (&mut Probe, &mut Budget),
    ) -> Result<Option<(State, Curve)>, Failure> {
        let params = &self.0;
        let toward_goal = goal.position - current.position;
        let d = toward_goal.length();
        let direction = geometry::trig::atan2(toward_goal.y, toward_goal.x);
        for attempt in 0..params.attempts {
            if let Some(reason) = budget.exhausted(&probe.counters) {
                return Err(reason);
            }
            let position =
                params.jump_candidate(rng, world, current.position, direction, d, attempt);
            probe.sample(position);
            let verdict = |accepted: bool, why: &str| Event::Candidate {
                at: xy(position),
                kappa: kappa.at(position),
                accepted,
                why: why.to_string(),
            };
            if !world.bounds().contains(position) {
                probe.emit(|| verdict(false, "outside the bounds"));
                continue;
            }
            if !acceptable(position) {
                probe.emit(|| verdict(false, "kappa above threshold"));
                continue;
            }
            let candidate = facing_goal(position, goal);
            let jump = steering.connect(current, candidate);
            if probe.curve_free(&jump) {
                probe.emit(|| verdict(true, "free"));
                return Ok(Some((candidate, jump)));
            }
            probe.emit(|| verdict(false, "blocked"));
        }
        Ok(None)
    }
}

/// The pose at `position` facing the goal; the goal pose itself when it stands on the goal.
fn facing_goal(position: DVec2, goal: State) -> State {
    let toward = goal.position - position;
    if toward == DVec2::ZERO {
        goal
    } else {
        State {
            position,
            heading: geometry::trig::atan2(toward.y, toward.x),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use planner_core::seed::trial_rng;
    use planner_core::{Aabb, Pose, World};

    fn open_problem(start: Pose, goal: Pose, radius: f64) -> Problem {
        Problem {
            world: World::new(
                Aabb::new(DVec2::splat(-20.0), DVec2::splat(20.0)),
                Vec::new(),
            ),
            start,
            goal,
            goal_tolerance: 0.1,
            turning_radius: Some(radius),
            speed: None,
            moving: None,
        }
    }

    /// With no obstacles (κ = 0 everywhere) every move is a local step, and the steps trace the
    /// shortest Dubins curve: their lengths add up to the Dubins distance, and the walk takes
    /// ⌈L / step⌉ of them, the step being 0.01 of the 40-wide map.
    #[test]
    fn on_an_open_map_the_steps_trace_the_shortest_curve() {
        let start = Pose::with_heading(DVec2::new(-3.0, -3.0), -0.78);
        let goal = Pose::with_heading(DVec2::new(1.0, 1.0), 0.78);
        let problem = open_problem(start, goal, 1.0);
        let out =
            DccppaDubins::default().plan(&problem, &mut trial_rng(1), &PlanOptions::default());
        assert_eq!(out.status, planner_core::Status::Solved);
        let distance = Dubins { radius: 1.0 }.distance(State::of(start), State::of(goal));
        let total: f64 = out.curves.iter().map(Curve::length).sum();
        assert!((total - distance).abs() < 1e-9, "{total} vs {distance}");
        assert_eq!(out.curves.len(), (distance / 0.4).ceil() as usize);
        assert_eq!(out.counters.samples, 0, "no global search was needed");
        assert_eq!(*out.path.last().unwrap(), goal);
    }

    #[test]
    fn start_at_the_goal_pose_is_solved_at_once() {
        let pose = Pose::with_heading(DVec2::new(2.0, 3.0), 1.0);
        let out = DccppaDubins::default().plan(
            &open_problem(pose, pose, 1.0),
            &mut trial_rng(0),
            &PlanOptions::default(),
        );
        assert_eq!(out.status, planner_core::Status::Solved);
        assert_eq!(out.path, vec![pose]);
        assert!(out.curves.is_empty());
    }

    #[test]
    fn a_candidate_faces_the_goal() {
        let goal = State {
            position: DVec2::new(1.0, 1.0),
            heading: 2.0,
        };
        let c = facing_goal(DVec2::new(0.0, 2.0), goal);
        assert!((c.heading + std::f64::consts::FRAC_PI_4).abs() < 1e-15);
        assert_eq!(facing_goal(goal.position, goal), goal);
    }
}
