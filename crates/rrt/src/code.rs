//! `rrt-code`: the paper's original RRT script, reproduced exactly, defects included.
//!
//! It runs all `iterations` (1000) with no goal test and no early stop, so the goal, drawn with
//! probability `goal_bias` (0.1), is added again and again. The nearest vertex is found by a
//! linear scan (ties to the earliest vertex). Only the new point is collision-tested, against the
//! obstacles alone, never the edge to it. The reported count is the number of stored edges.
//!
//! The script extracts no path; afterwards, without touching the counters or the reported count,
//! this takes the tree path to the first vertex within the goal tolerance, for validation and
//! plotting. No such vertex: [`Failure::Budget`] (the iterations ran out).
//!
//! Cost: O(iterations² + iterations · obstacles), the quadratic term from the linear scan.

use planner_core::sampling::{chance, uniform_point};
use planner_core::{
    Budget, ChaCha8Rng, DVec2, Failure, Outcome, ParamError, PlanOptions, Planner, PlannerConfig,
    Probe, Problem,
};
use serde::{Deserialize, Serialize};

use crate::steer;
use crate::tree::Tree;

/// Parameters of `rrt-code`; the defaults are the original script's constants.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RrtCode {
    /// Iterations, all of which run (1000).
    pub iterations: u64,
    /// Largest extension (0.5).
    pub step: f64,
    /// Probability of drawing the goal as the sample (0.1).
    pub goal_bias: f64,
}

impl Default for RrtCode {
    fn default() -> Self {
        Self {
            iterations: 1000,
            step: 0.5,
            goal_bias: 0.1,
        }
    }
}

impl PlannerConfig for RrtCode {
    fn check(&self) -> Result<(), ParamError> {
        ParamError::at_least_one("iterations", self.iterations)?;
        ParamError::positive("step", self.step)?;
        ParamError::within("goal_bias", self.goal_bias, 0.0, 1.0)
    }
}

/// Index of the nearest point, scanning in order and keeping the earliest of equals.
fn linear_nearest(points: &[DVec2], q: DVec2) -> u32 {
    let mut best = (f64::INFINITY, 0);
    for (i, p) in points.iter().enumerate() {
        let d2 = (*p - q).length_squared();
        if d2 < best.0 {
            best = (d2, i as u32);
        }
    }
    best.1
}

impl Planner for RrtCode {
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let world = &problem.world;
        let goal = problem.goal.position;
        // The code runs all its iterations; only a shared budget or the deadline ends it sooner.
        let mut budget = Budget::shared(options);
        let mut probe = Probe::new(world, options.trace.as_ref());
        let mut tree = Tree::new(problem.start.position, &probe);
        let mut stopped = None;

        for _ in 0..self.iterations {
            if let Some(reason) = budget.exhausted(&probe.counters) {
                stopped = Some(reason);
                break;
            }
            probe.counters.iterations += 1;
            let sample = if chance(rng, self.goal_bias) {
                goal
            } else {
                uniform_point(rng, world.bounds())
            };
            probe.sample(sample);
            let nearest = linear_nearest(&tree.points, sample);
            let new = steer(tree.points[nearest as usize], sample, self.step);
            // The code's own test: inside an obstacle, so a vertex may sit on its boundary.
            let free = !world.obstacles().iter().any(|o| o.contains(new));
            probe.own_point_check(new, free);
            if !free {
                continue;
            }
            tree.add(new, nearest, &probe);
        }

        let mut counters = probe.counters;
        counters.vertices = tree.len() as u64;
        counters.edges = tree.len() as u64 - 1;
        let reached = tree
            .points
            .iter()
            .position(|p| (*p - goal).length() <= problem.goal_tolerance);
        let route = match (reached, stopped) {
            (_, Some(reason)) => Err(reason),
            (Some(end), None) => Ok((tree.path_to(end as u32), Vec::new())),
            (None, None) => Err(Failure::Budget),
        };
        if let Ok((path, curves)) = &route {
            probe.found(path, curves);
        }
        let edges = counters.edges;
        Outcome::of(route, counters)
            .reporting(edges)
            .with_graph(options.record_graph.then(|| tree.graph()))
            .with_limit(budget.reached())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_nearest_keeps_the_earliest_tie() {
        let points = [
            DVec2::new(2.0, 0.0),
            DVec2::new(0.0, 2.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(0.0, 1.0),
        ];
        assert_eq!(linear_nearest(&points, DVec2::ZERO), 2);
        assert_eq!(linear_nearest(&points, DVec2::new(1.0, 1.0)), 2);
    }
}
