//! Replanning: any planner among moving obstacles, by planning on the map frozen at the current
//! time, driving part of the plan, and planning again.
//!
//! Design choice: [`Replanning`] wraps a planner and asks it nothing new. Every `every` units of
//! time it gives the planner the problem as it stands (the start where the robot is, the
//! obstacles where they are now), drives the returned path at top speed for `every` units of
//! time (or to its end), and repeats until the robot is within the goal tolerance. The robot
//! sees the obstacles move while it drives: a leg that would meet one in time is not driven, and
//! the robot waits instead (as it does when a round's plan fails and nothing of the last plan is
//! left), or, when waiting would be hit too, escapes by the first safe straight move of a
//! round's reach among 16 directions from the goal's. What is left of the last plan is kept over
//! a new one when it is still free on the map as it now stands and no longer, so a random
//! planner does not wander from plan to plan. The result is a timed path, and none of this makes
//! it valid by construction (an obstacle can corner the robot): the judge decides, in space and
//! time, as for every planner. The counters add up over the rounds, and the layer's own
//! collision checks (each leg tried in time, each kept leg tried on the map as it stands, each
//! escape tried) count with them and trace as `check` events, so a replanned planner's
//! `collision_checks` is all the checking its robot needed; each round's events follow a
//! `round` event (where and when it starts), and the trace ends with the path it drove. Curved
//! plans are refused: the robot drives the straight segments between poses.

use std::cell::Cell;

use geometry::{DVec2, Pose};
use rand_chacha::ChaCha8Rng;

use crate::outcome::{Counters, Outcome, Status};
use crate::planner::{Budget, PlanOptions, Planner};
use crate::problem::Problem;
use crate::trace::{Checked, Event, Trace, xy};
use collision::{TimedWorld, World};
use results::Failure;

/// The layer's own collision checks, counted and, while tracing, recorded.
struct LayerChecks<'a> {
    moving: &'a TimedWorld,
    trace: Option<&'a Trace>,
    count: Cell<u64>,
}

impl LayerChecks<'_> {
    /// Whether the robot can drive from `a` to `b` (places and times) without meeting an
    /// obstacle in time.
    fn leg_free(&self, a: (DVec2, f64), b: (DVec2, f64)) -> bool {
        let free = self.moving.leg_free(a, b);
        self.record(a.0, b.0, free);
        free
    }

    /// Whether the segment `a`–`b` is free on `world`, the map as it stands.
    fn segment_free(&self, world: &World, a: DVec2, b: DVec2) -> bool {
        let free = world.segment_free(a, b);
        self.record(a, b, free);
        free
    }

    fn record(&self, a: DVec2, b: DVec2, free: bool) {
        self.count.set(self.count.get() + 1);
        if let Some(trace) = self.trace {
            trace.push(Event::Check {
                shape: Checked::Segment {
                    from: xy(a),
                    to: xy(b),
                },
                free,
                hit: None,
            });
        }
    }
}

/// Rounds in a row whose plan fails before replanning gives up, with that plan's reason.
pub const MAX_FAILED_ROUNDS: u32 = 20;

/// A planner replanned every `every` units of time.
pub struct Replanning {
    /// The planner asked each round.
    pub inner: Box<dyn Planner>,
    /// Time between plans (positive).
    pub every: f64,
    /// The most rounds before giving up with `budget`.
    pub max_rounds: u32,
}

/// The robot's path so far: poses and their times.
#[derive(Clone)]
struct Driven {
    poses: Vec<Pose>,
    times: Vec<f64>,
}

impl Driven {
    fn at(&self) -> (DVec2, f64) {
        let i = self.poses.len() - 1;
        (self.poses[i].position, self.times[i])
    }

    fn push(&mut self, p: DVec2, t: f64) {
        self.poses.push(Pose::point(p));
        self.times.push(t);
    }

    /// Drives `plan` from where the robot is at `speed` for at most `span` units of time: each
    /// pose reached in that time, then the point where the time ends (unless a pose ends it to
    /// within rounding), stopping before the first leg that `free` refuses. Returns what is left
    /// of the plan, from where the robot stopped (just that point when it reached the end).
    fn drive(
        &mut self,
        plan: &[Pose],
        speed: f64,
        span: f64,
        free: impl Fn((DVec2, f64), (DVec2, f64)) -> bool,
    ) -> Vec<Pose> {
        let (mut here, mut t) = self.at();
        let mut left = speed * span;
        let rounding = 1e-9 * left;
        let mut next_index = 1;
        while let Some(next) = plan.get(next_index).map(|p| p.position) {
            if left <= rounding {
                break;
            }
            let run = (next - here).length();
            let (to, dt) = if run > left {
                (here + (next - here) * (left / run), left / speed)
            } else {
                (next, run / speed)
            };
            if !free((here, t), (to, t + dt)) {
                break;
            }
            left -= run.min(left);
            t += dt;
            here = to;
            self.push(to, t);
            if to == next {
                next_index += 1;
            }
        }
        let mut rest = vec![Pose::point(here)];
        rest.extend(plan.iter().skip(next_index).copied());
        rest
    }
}

/// Directions an escape tries, evenly spaced from the goal's.
const ESCAPE_DIRECTIONS: u32 = 16;

/// The end of the first straight move from `here` of length `reach` (arriving at `end`) that
/// `free` accepts, trying directions from the goal's outward in both turns.
fn escape(
    here: DVec2,
    now: f64,
    reach: f64,
    end: f64,
    goal: DVec2,
    free: &impl Fn((DVec2, f64), (DVec2, f64)) -> bool,
) -> Option<DVec2> {
    let toward = (goal - here).try_normalize().unwrap_or(DVec2::X);
    let turn = std::f64::consts::TAU / f64::from(ESCAPE_DIRECTIONS);
    (0..ESCAPE_DIRECTIONS)
        .map(|k| {
            let half = f64::from(k.div_ceil(2));
            let angle = if k % 2 == 1 { half } else { -half } * turn;
            here + DVec2::from_angle(angle).rotate(toward) * reach
        })
        .find(|&away| free((here, now), (away, end)))
}

/// The length of a polyline.
fn length(path: &[Pose]) -> f64 {
    path.windows(2)
        .map(|w| (w[1].position - w[0].position).length())
        .sum()
}

fn add(total: &mut Counters, round: &Counters) {
    total.samples += round.samples;
    total.vertices += round.vertices;
    total.edges += round.edges;
    total.collision_checks += round.collision_checks;
    total.iterations += round.iterations;
}

impl Replanning {
    /// One round's driving: the first of `plans` that can be driven for the whole round (or to
    /// its end) without meeting an obstacle in time; else a wait, when waiting is safe; else an
    /// escape, a straight move of a round's reach that is safe ([`escape`]); else as far along
    /// the first plan as is free, then a wait (which the judge may find unsafe).
    /// Returns what is left of the plan driven.
    fn step(
        &self,
        driven: &mut Driven,
        plans: &[Vec<Pose>],
        (speed, goal): (f64, DVec2),
        checks: &LayerChecks<'_>,
    ) -> Vec<Pose> {
        let (here, now) = driven.at();
        let end = now + self.every;
        let free = |a, b| checks.leg_free(a, b);
        for plan in plans {
            let mut trial = driven.clone();
            let rest = trial.drive(plan, speed, self.every, free);
            if rest.len() == 1 || trial.at().1 >= end - 1e-9 * self.every {
                *driven = trial;
                return rest;
            }
        }
        if free((here, now), (here, end)) {
            driven.push(here, end);
            return Vec::new();
        }
        if let Some(away) = escape(here, now, self.every * speed, end, goal, &free) {
            driven.push(away, end);
            return Vec::new();
        }
        let rest = match plans.first() {
            Some(plan) => driven.drive(plan, speed, self.every, free),
            None => Vec::new(),
        };
        let (there, then) = driven.at();
        driven.push(there, end.max(then));
        rest
    }
}

impl Planner for Replanning {
    fn prepare(&self, problem: &Problem, options: &PlanOptions) {
        self.inner.prepare(problem, options);
    }

    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let (Some(speed), Some(moving)) = (problem.speed, problem.moving.as_ref()) else {
            // Nothing moves: one plan is the plan.
            return self.inner.plan(problem, rng, options);
        };
        let checks = LayerChecks {
            moving,
            trace: options.trace.as_ref(),
            count: Cell::new(0),
        };
        let mut outcome = self.drive_rounds(problem, speed, &checks, rng, options);
        outcome.counters.collision_checks += checks.count.get();
        if let (Some(trace), Status::Solved) = (&options.trace, &outcome.status) {
            let points = outcome.path.iter().map(|p| xy(p.position)).collect();
            trace.push(Event::Path {
                points,
                cost: length(&outcome.path),
            });
        }
        outcome
    }
}

impl Replanning {
    /// Plans, drives and plans again until the goal, the budget or the deadline.
    fn drive_rounds(
        &self,
        problem: &Problem,
        speed: f64,
        checks: &LayerChecks<'_>,
        rng: &mut ChaCha8Rng,
        options: &PlanOptions,
    ) -> Outcome {
        let mut counters = Counters::default();
        let moving = checks.moving;
        // The shared limits hold for the trial as a whole: each round gets what is left.
        let mut budget = Budget::shared(options);
        let mut driven = Driven {
            poses: vec![problem.start],
            times: vec![0.0],
        };
        let mut failed_rounds = 0;
        let mut kept: Vec<Pose> = Vec::new();
        for _ in 0..self.max_rounds {
            let (here, now) = driven.at();
            if (here - problem.goal.position).length() <= problem.goal_tolerance {
                return Outcome::solved(driven.poses, Vec::new(), counters)
                    .with_times(driven.times);
            }
            if let Some(reason) = budget.exhausted(&counters) {
                return Outcome::failed(reason, counters).with_limit(budget.reached());
            }
            if let Some(trace) = checks.trace {
                trace.push(Event::Round {
                    at: xy(here),
                    t: now,
                });
            }
            // The map as it stands: static to the planner asked (no time, no copy of the
            // moving world). Its free area is taken as the map's at t = 0, measured once, since
            // moving obstacles keep their shapes.
            let frozen = Problem {
                world: moving
                    .frozen_at(now)
                    .with_free_area(problem.world.free_area()),
                start: Pose::point(here),
                goal: problem.goal,
                goal_tolerance: problem.goal_tolerance,
                turning_radius: problem.turning_radius,
                speed: problem.speed,
                moving: None,
            };
            let left = PlanOptions {
                limits: budget.remaining(&counters),
                ..options.clone()
            };
            let round = self.inner.plan(&frozen, rng, &left);
            add(&mut counters, &round.counters);
            // What is left of the last plan stands when it is still free and no longer.
            let kept_free = kept.len() > 1
                && kept
                    .windows(2)
                    .all(|w| checks.segment_free(&frozen.world, w[0].position, w[1].position));
            let plans = match round.status {
                Status::Solved if !round.curves.is_empty() => {
                    let why = "replanning drives straight segments; this planner returned curves";
                    return Outcome::failed(Failure::Unsupported(why.into()), counters);
                }
                Status::Solved if kept_free && length(&kept) <= length(&round.path) => {
                    vec![std::mem::take(&mut kept), round.path]
                }
                Status::Solved if kept_free => vec![round.path, std::mem::take(&mut kept)],
                Status::Solved => vec![round.path],
                Status::Failed(_) if kept_free => vec![std::mem::take(&mut kept)],
                Status::Failed(reason) => {
                    failed_rounds += 1;
                    if failed_rounds >= MAX_FAILED_ROUNDS {
                        return Outcome::failed(reason, counters).with_limit(round.limit);
                    }
                    Vec::new()
                }
            };
            if !plans.is_empty() {
                failed_rounds = 0;
            }
            kept = self.step(&mut driven, &plans, (speed, problem.goal.position), checks);
        }
        Outcome::failed(Failure::Budget, counters)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn driving_cuts_a_plan_at_the_span_and_keeps_its_corners() {
        let mut driven = Driven {
            poses: vec![Pose::point(DVec2::ZERO)],
            times: vec![0.0],
        };
        let plan: Vec<Pose> = [(0.0, 0.0), (3.0, 0.0), (3.0, 4.0)]
            .into_iter()
            .map(|(x, y)| Pose::point(DVec2::new(x, y)))
            .collect();
        // At speed 2 for 2 units of time: 4 along the plan, past the corner at 3 by 1.
        let rest = driven.drive(&plan, 2.0, 2.0, |_, _| true);
        assert_eq!(rest, [Pose::point(DVec2::new(3.0, 1.0)), plan[2]]);
        let points: Vec<(f64, f64)> = driven
            .poses
            .iter()
            .map(|p| (p.position.x, p.position.y))
            .collect();
        assert_eq!(points, [(0.0, 0.0), (3.0, 0.0), (3.0, 1.0)]);
        assert_eq!(driven.times, [0.0, 1.5, 2.0]);
        // A refused second leg stops the robot at the corner; a refused first, where it is.
        let mut stopped = Driven {
            poses: vec![Pose::point(DVec2::ZERO)],
            times: vec![0.0],
        };
        let rest = stopped.drive(&plan, 2.0, 2.0, |(a, _), _| a == DVec2::ZERO);
        assert_eq!(stopped.times, [0.0, 1.5]);
        assert_eq!(rest, plan[1..]);
        assert_eq!(stopped.drive(&plan[1..], 2.0, 2.0, |_, _| false), plan[1..]);
        assert_eq!(stopped.times, [0.0, 1.5]);
    }
}
