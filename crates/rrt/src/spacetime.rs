//! `rrt-st`: RRT over space and time, (x, y, t), among obstacles that move.
//!
//! Each iteration draws a sample (the goal's position with probability `goal_bias`, else uniform
//! over the bounds) at a time uniform over [0, horizon], where the horizon is `horizon` times the
//! straight-line time from start to goal at top speed. Its nearest vertex is the one closest in
//! space among those that could reach it in time (earlier, and no farther than `speed` times the
//! time between). The tree extends from there along the straight space-time line toward the
//! sample by at most `step` in space (so never faster than `speed`; a sample straight above a
//! vertex is a wait), and keeps the new vertex when the leg is free at every instant
//! ([`planner_core::TimedWorld::leg_free`]). It stops at the first vertex within the goal
//! tolerance; the path carries the time of each pose, from 0.
//!
//! Guarantee: every leg of a solved path is free in space and time and no faster than `speed`.
//! Probabilistically complete within the horizon; not optimal. Cost per iteration: a scan of
//! the tree (O(n), so O(n²) a plan: keep `max_iterations` in the thousands) and one leg test.

use planner_core::sampling::{chance, uniform, uniform_point};
use planner_core::trace::{Checked, Event, xy};
use planner_core::{
    Budget, ChaCha8Rng, DVec2, EdgeKind, Failure, Outcome, ParamError, PlanOptions, Planner,
    PlannerConfig, Pose, Probe, Problem, Step, TimedWorld,
};
use serde::{Deserialize, Serialize};

/// Parameters of `rrt-st`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RrtSpaceTime {
    /// Largest extension in space (`"auto"`, as `rrt`).
    pub step: Step,
    /// Probability of drawing the goal's position as the sample (0.1).
    pub goal_bias: f64,
    /// Iterations before giving up (5000).
    pub max_iterations: u64,
    /// The latest time sampled, in straight-line times from start to goal at top speed (4).
    pub horizon: f64,
}

impl Default for RrtSpaceTime {
    fn default() -> Self {
        Self {
            step: Step::Auto,
            goal_bias: 0.1,
            max_iterations: 5000,
            horizon: 4.0,
        }
    }
}

const NEEDS_SPEED: &str = "rrt-st plans in time: the scenario needs the robot's top `speed`";

impl PlannerConfig for RrtSpaceTime {
    fn check(&self) -> Result<(), ParamError> {
        self.step.check("step")?;
        ParamError::within("goal_bias", self.goal_bias, 0.0, 1.0)?;
        ParamError::at_least_one("max_iterations", self.max_iterations)?;
        ParamError::positive("horizon", self.horizon)
    }

    fn supports(problem: &Problem) -> Result<(), &'static str> {
        match (problem.speed, problem.turning_radius) {
            (None, _) => Err(NEEDS_SPEED),
            (_, Some(_)) => Err("rrt-st is a point robot's planner"),
            _ => Ok(()),
        }
    }
}

/// The tree: each vertex's position, time and parent.
struct SpaceTimeTree {
    at: Vec<(DVec2, f64)>,
    parent: Vec<u32>,
}

impl SpaceTimeTree {
    /// The vertex that can reach `(p, t)` closest in space, if any can.
    fn nearest_reaching(&self, (p, t): (DVec2, f64), speed: f64) -> Option<usize> {
        self.at
            .iter()
            .enumerate()
            .filter(|(_, (q, tq))| *tq < t && (p - *q).length() <= speed * (t - tq))
            .min_by(|(_, (a, _)), (_, (b, _))| (p - *a).length().total_cmp(&(p - *b).length()))
            .map(|(i, _)| i)
    }

    /// The path from the root to vertex `end`, with its times.
    fn path_to(&self, end: usize) -> (Vec<Pose>, Vec<f64>) {
        let mut chain = vec![end];
        while let Some(&v) = chain.last() {
            if v == 0 {
                break;
            }
            chain.push(self.parent[v] as usize);
        }
        chain.reverse();
        chain
            .iter()
            .map(|&v| (Pose::point(self.at[v].0), self.at[v].1))
            .unzip()
    }
}

/// Along the space-time line from `(from, t0)` toward `(to, t1)`, at most `step` in space.
fn extend((from, t0): (DVec2, f64), (to, t1): (DVec2, f64), step: f64) -> (DVec2, f64) {
    let d = (to - from).length();
    if d <= step {
        // Within a step (straight above the vertex: a wait) the sample is taken whole.
        (to, t1)
    } else {
        let s = step / d;
        (from + (to - from) * s, t0 + (t1 - t0) * s)
    }
}

impl Planner for RrtSpaceTime {
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let mut probe = Probe::new(&problem.world, options.trace.as_ref());
        let step = self.step.on(&problem.world, crate::STEP_SHARE);
        let Some(speed) = problem.speed else {
            return Outcome::failed(Failure::Unsupported(NEEDS_SPEED.into()), probe.counters);
        };
        let fixed;
        let world = match &problem.moving {
            Some(moving) => moving,
            None => {
                let w = &problem.world;
                fixed = TimedWorld::new(*w.bounds(), w.obstacles(), &[]);
                &fixed
            }
        };
        let (start, goal) = (problem.start.position, problem.goal.position);
        let horizon = self.horizon * ((goal - start).length() / speed).max(f64::MIN_POSITIVE);
        let mut budget = Budget::iterations(self.max_iterations, options);
        let mut tree = SpaceTimeTree {
            at: vec![(start, 0.0)],
            parent: vec![0],
        };
        probe.vertex_in_time(0, start, 0.0);
        let result = if (start - goal).length() <= problem.goal_tolerance {
            Ok(0)
        } else {
            loop {
                if let Some(reason) = budget.exhausted(&probe.counters) {
                    break Err(reason);
                }
                probe.counters.iterations += 1;
                let place = if chance(rng, self.goal_bias) {
                    goal
                } else {
                    uniform_point(rng, problem.world.bounds())
                };
                let sample = (place, uniform(rng, 0.0, horizon));
                probe.sample(place);
                let Some(near) = tree.nearest_reaching(sample, speed) else {
                    continue;
                };
                let from = tree.at[near];
                let new = extend(from, sample, step);
                probe.counters.collision_checks += 1;
                let free = world.leg_free(from, new);
                probe.emit(|| Event::Check {
                    shape: Checked::Segment {
                        from: xy(from.0),
                        to: xy(new.0),
                    },
                    free,
                    hit: None,
                });
                if !free {
                    continue;
                }
                let v = tree.at.len();
                tree.at.push(new);
                tree.parent.push(near as u32);
                probe.vertex_in_time(v as u32, new.0, new.1);
                probe.edge(near as u32, v as u32, EdgeKind::Connection);
                if (new.0 - goal).length() <= problem.goal_tolerance {
                    break Ok(v);
                }
            }
        };
        let mut counters = probe.counters;
        counters.vertices = tree.at.len() as u64;
        counters.edges = tree.at.len() as u64 - 1;
        match result {
            Ok(end) => {
                let (path, times) = tree.path_to(end);
                probe.found(&path, &[]);
                Outcome::solved(path, Vec::new(), counters).with_times(times)
            }
            Err(reason) => Outcome::failed(reason, counters).with_limit(budget.reached()),
        }
    }
}
