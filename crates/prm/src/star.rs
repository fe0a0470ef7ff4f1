//! `prm-star`: PRM* (Karaman and Frazzoli 2011), the asymptotically optimal roadmap.
//!
//! As `prm`, the roadmap starts with the start and the goal and grows one collision-free sample
//! at a time, each new vertex joined by every exactly checked edge to its nearest vertices; but
//! the number of neighbours grows with the roadmap, k(n) = ⌈`k_factor` · e (1 + 1/2) ln n⌉ (the
//! paper's k-nearest PRM* for the plane; `k_factor` 1 is its bound), and it does not stop at the
//! first connection: it draws all `max_samples` (or until the trial's time limit, or while the
//! next sample's checks fit in a shared budget of checks), then answers the query with A* over
//! the roadmap. With start and goal connected that is `solved` with the shortest roadmap path;
//! without, a `budget` failure. Its progress is that query's length when start and goal first
//! connect, each time the roadmap doubles after, and the answer's. Cost: O(k log n) per sample
//! for the neighbour query and k exact edge tests.

use std::f64::consts::E;

use planner_core::sampling::uniform_point;
use planner_core::{
    Budget, ChaCha8Rng, Failure, Improvement, Outcome, ParamError, PlanOptions, Planner,
    PlannerConfig, Pose, Probe, Problem,
};
use serde::{Deserialize, Serialize};

use crate::fair::{Roadmap, roadmap_graph};
use crate::shortest_path;

/// Parameters of `prm-star`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PrmStar {
    /// Draws in all (1000).
    pub max_samples: u64,
    /// Multiplier of the neighbour count's constant e (1 + 1/d) (1.0).
    pub k_factor: f64,
}

impl Default for PrmStar {
    fn default() -> Self {
        Self {
            max_samples: 1000,
            k_factor: 1.0,
        }
    }
}

impl PlannerConfig for PrmStar {
    fn check(&self) -> Result<(), ParamError> {
        ParamError::at_least_one("max_samples", self.max_samples)?;
        ParamError::positive("k_factor", self.k_factor)
    }
}

/// The roadmap's shortest path from the start (vertex 0) to the goal (vertex 1) and its length,
/// when they are connected.
fn query(roadmap: &Roadmap) -> Option<(Vec<u32>, f64)> {
    let points = roadmap.grid.points();
    let path = shortest_path(points, |v| &roadmap.adjacency[v], 0, 1)?;
    let length = path
        .windows(2)
        .map(|w| points[w[0] as usize].distance(points[w[1] as usize]))
        .sum();
    Some((path, length))
}

impl Planner for PrmStar {
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let world = &problem.world;
        let (start, goal) = (problem.start.position, problem.goal.position);
        let mut probe = Probe::new(world, options.trace.as_ref());
        let mut budget = Budget::samples(self.max_samples, options).recording_progress();
        let mut roadmap = Roadmap::new(world.bounds(), 1);
        let k_of = |n: usize| (self.k_factor * E * 1.5 * (n.max(2) as f64).ln()).ceil() as usize;
        roadmap.insert(start, &mut probe);
        roadmap.k = k_of(2);
        roadmap.insert(goal, &mut probe);
        let at_goal = (start - goal).length() <= problem.goal_tolerance;
        let mut trace: Vec<Improvement> = Vec::new();
        if at_goal {
            trace.push(budget.progress(&probe.counters, 0.0));
        }
        // The roadmap is queried when start and goal first connect and again each time it
        // doubles, so the progress shows when a solution came and how it improved; the answer
        // is the query after the last sample.
        let mut next_query = 0;
        let mut improve = |roadmap: &Roadmap, probe: &Probe, budget: &Budget| {
            if let Some((_, length)) = query(roadmap)
                && trace.last().is_none_or(|best| length < best.cost)
            {
                trace.push(budget.progress(&probe.counters, length));
            }
        };
        // A sample costs a point check and at most k edge checks; stopping short of passing the
        // checks' cap keeps the answer, which comes after the last sample, within the budget.
        while budget
            .exhausted_before(&probe.counters, k_of(roadmap.grid.len() + 1) as u64 + 1)
            .is_none()
        {
            probe.counters.iterations += 1;
            let p = uniform_point(rng, world.bounds());
            probe.sample(p);
            if probe.point_free(p) {
                roadmap.k = k_of(roadmap.grid.len() + 1);
                roadmap.insert(p, &mut probe);
                let connected = roadmap.components.find(0) == roadmap.components.find(1);
                if !at_goal && connected && roadmap.grid.len() >= next_query {
                    improve(&roadmap, &probe, &budget);
                    next_query = 2 * roadmap.grid.len();
                }
            }
        }
        if !at_goal {
            improve(&roadmap, &probe, &budget);
        }

        let points = roadmap.grid.points();
        let mut counters = probe.counters;
        counters.vertices = points.len() as u64;
        let found = if at_goal {
            Some(vec![0])
        } else {
            query(&roadmap).map(|(path, _)| path)
        };
        let path: Vec<Pose> = found
            .iter()
            .flatten()
            .map(|&v| Pose::point(points[v as usize]))
            .collect();
        let graph = options
            .record_graph
            .then(|| roadmap_graph(points, &roadmap.adjacency));
        let route = if path.is_empty() {
            Err(Failure::Budget)
        } else {
            probe.found(&path, &[]);
            Ok((path, Vec::new()))
        };
        Outcome::of(route, counters)
            .with_graph(graph)
            .with_cost_trace(trace)
            .with_limit(budget.reached())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use planner_core::seed::trial_rng;
    use planner_core::{Aabb, DVec2, Obstacle, World};

    /// Round a disk between start and goal, PRM*'s recorded lengths fall strictly, the last is
    /// the answer's, and the first came before the budget ended (when the two connected).
    #[test]
    fn progress_falls_to_the_answer() {
        let world = World::new(
            Aabb::new(DVec2::ZERO, DVec2::splat(10.0)),
            vec![Obstacle::circle(DVec2::splat(5.0), 2.0)],
        );
        let problem = Problem {
            world,
            start: Pose::point(DVec2::splat(1.0)),
            goal: Pose::point(DVec2::splat(9.0)),
            goal_tolerance: 0.1,
            turning_radius: None,
            speed: None,
            moving: None,
        };
        for seed in 0..5 {
            let out =
                PrmStar::default().plan(&problem, &mut trial_rng(seed), &PlanOptions::default());
            let trace = &out.cost_trace;
            assert!(trace.len() >= 2, "seed {seed}: {trace:?}");
            assert!(
                trace
                    .windows(2)
                    .all(|w| w[1].cost < w[0].cost && w[1].samples > w[0].samples)
            );
            let length: f64 = out
                .path
                .windows(2)
                .map(|w| w[0].position.distance(w[1].position))
                .sum();
            assert!(
                (trace.last().unwrap().cost - length).abs() < 1e-12,
                "seed {seed}"
            );
            assert!(trace[0].samples < out.counters.samples, "seed {seed}");
        }
    }
}
