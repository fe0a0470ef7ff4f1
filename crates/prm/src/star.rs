//! `prm-star`: PRM* (Karaman and Frazzoli 2011), the asymptotically optimal roadmap.
//!
//! As `prm`, the roadmap starts with the start and the goal and grows one collision-free sample
//! at a time, each new vertex joined by every exactly checked edge to its nearest vertices; but
//! the number of neighbours grows with the roadmap, k(n) = ⌈`k_factor` · e (1 + 1/2) ln n⌉ (the
//! paper's k-nearest PRM* for the plane; `k_factor` 1 is its bound), and it does not stop at the
//! first connection: it draws all `max_samples` (or until the trial's time limit, or while the
//! next sample's checks fit in a shared budget of checks), then answers the query with A* over
//! the roadmap. With start and goal connected that is `solved` with the
//! shortest roadmap path; without, a `budget` failure. Cost: O(k log n) per sample for the
//! neighbour query and k exact edge tests.

use std::f64::consts::E;

use planner_core::sampling::uniform_point;
use planner_core::{
    Budget, ChaCha8Rng, Failure, Outcome, ParamError, PlanOptions, Planner, PlannerConfig, Pose,
    Probe, Problem,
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

impl Planner for PrmStar {
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let world = &problem.world;
        let (start, goal) = (problem.start.position, problem.goal.position);
        let mut probe = Probe::new(world, options.trace.as_ref());
        let mut budget = Budget::samples(self.max_samples, options);
        let mut roadmap = Roadmap::new(world.bounds(), 1);
        let k_of = |n: usize| (self.k_factor * E * 1.5 * (n.max(2) as f64).ln()).ceil() as usize;
        roadmap.insert(start, &mut probe);
        roadmap.k = k_of(2);
        roadmap.insert(goal, &mut probe);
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
            }
        }

        let points = roadmap.grid.points();
        let mut counters = probe.counters;
        counters.vertices = points.len() as u64;
        let at_goal = (start - goal).length() <= problem.goal_tolerance;
        let found = if at_goal {
            Some(vec![0])
        } else {
            shortest_path(points, |v| &roadmap.adjacency[v], 0, 1)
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
            .with_limit(budget.reached())
    }
}
