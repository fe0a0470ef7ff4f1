//! `prm-code`: the paper's original PRM script, reproduced exactly, defects included.
//!
//! It draws `samples` (200) uniform points (x, then y), drops those inside an obstacle, and takes
//! the vertices `[start, goal, kept samples...]`. For every vertex `v` and every vertex `n` with
//! `|v − n| ≤ radius` (2.0), `n = v` included, it stores the directed edge `(v, n)`: so each pair
//! is stored twice and every vertex has a self-loop. No edge is collision-checked and no query
//! is run. The reported count is the number of stored edges.
//!
//! Afterwards, without touching the counters or the reported count, this runs the shortest-path
//! query the script never ran, on that same unchecked roadmap, for validation and plotting; no
//! path is [`Failure::Disconnected`].
//!
//! Cost: O(samples · obstacles + vertices²).

use planner_core::sampling::uniform_point;
use planner_core::{
    Budget, ChaCha8Rng, Edge, EdgeKind, Failure, Graph, Outcome, ParamError, PlanOptions, Planner,
    PlannerConfig, Pose, Probe, Problem,
};
use serde::{Deserialize, Serialize};

use crate::shortest_path;

/// Parameters of `prm-code`; the defaults are the original script's constants.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PrmCode {
    /// Points drawn (200).
    pub samples: u64,
    /// Connection radius, inclusive (2.0).
    pub radius: f64,
}

impl Default for PrmCode {
    fn default() -> Self {
        Self {
            samples: 200,
            radius: 2.0,
        }
    }
}

impl PlannerConfig for PrmCode {
    fn check(&self) -> Result<(), ParamError> {
        ParamError::at_least_one("samples", self.samples)?;
        ParamError::positive("radius", self.radius)
    }
}

impl Planner for PrmCode {
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let world = &problem.world;
        // The script draws all its samples; only a shared budget or the deadline ends it sooner.
        let mut budget = Budget::shared(options);
        let mut probe = Probe::new(world, options.trace.as_ref());
        let mut points = vec![problem.start.position, problem.goal.position];
        for _ in 0..self.samples {
            if let Some(reason) = budget.exhausted(&probe.counters) {
                return Outcome::failed(reason, probe.counters).with_limit(budget.reached());
            }
            probe.counters.iterations += 1;
            let p = uniform_point(rng, world.bounds());
            probe.sample(p);
            // The script's own test: inside an obstacle, so a sample may sit on its boundary.
            let free = !world.obstacles().iter().any(|o| o.contains(p));
            probe.own_point_check(p, free);
            if free {
                points.push(p);
            }
        }
        for (v, &p) in points.iter().enumerate() {
            probe.vertex(v as u32, p);
        }

        // The roadmap in compressed rows: the neighbours of v are
        // `targets[starts[v]..starts[v + 1]]`, in index order, as the script's double loop
        // stores them.
        let radius2 = self.radius * self.radius;
        let mut starts = Vec::with_capacity(points.len() + 1);
        let mut targets: Vec<u32> = Vec::with_capacity(points.len() * 24);
        for &p in &points {
            starts.push(targets.len());
            targets.extend(
                points
                    .iter()
                    .enumerate()
                    .filter(|(_, q)| (p - **q).length_squared() <= radius2)
                    .map(|(n, _)| n as u32),
            );
        }
        starts.push(targets.len());
        let mut counters = probe.counters;
        counters.vertices = points.len() as u64;
        counters.edges = targets.len() as u64;
        let neighbours = |v: usize| &targets[starts[v]..starts[v + 1]];
        if probe.tracing() {
            // The script's double loop: every directed pair within the radius, self-loops too.
            for v in 0..points.len() {
                for &n in neighbours(v) {
                    probe.edge(v as u32, n, EdgeKind::Connection);
                }
            }
        }

        let route = match shortest_path(&points, neighbours, 0, 1) {
            Some(route) => Ok((
                route
                    .iter()
                    .map(|&v| Pose::point(points[v as usize]))
                    .collect::<Vec<Pose>>(),
                Vec::new(),
            )),
            None => Err(Failure::Disconnected),
        };
        if let Ok((path, curves)) = &route {
            probe.found(path, curves);
        }
        let graph = options.record_graph.then(|| Graph {
            edges: (0..points.len())
                .flat_map(|v| {
                    neighbours(v).iter().map(move |&n| Edge {
                        from: v as u32,
                        to: n,
                        kind: EdgeKind::Connection,
                    })
                })
                .collect(),
            vertices: points,
        });
        let edges = counters.edges;
        Outcome::of(route, counters)
            .reporting(edges)
            .with_graph(graph)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use planner_core::seed::trial_rng;
    use planner_core::{Aabb, DVec2, Status, World};

    #[test]
    fn connection_rule_counts_self_loops_and_both_directions() {
        // No obstacles, one sample: vertices start (0,0), goal (1,0) and the sample. Every pair
        // is within radius 100, so 3 × 3 = 9 directed edges, self-loops included.
        let problem = Problem {
            world: World::new(Aabb::new(DVec2::ZERO, DVec2::splat(2.0)), Vec::new()),
            start: Pose::point(DVec2::ZERO),
            goal: Pose::point(DVec2::new(1.0, 0.0)),
            goal_tolerance: 0.1,
            turning_radius: None,
            speed: None,
            moving: None,
        };
        let planner = PrmCode {
            samples: 1,
            radius: 100.0,
        };
        let mut rng = trial_rng(1);
        let out = planner.plan(&problem, &mut rng, &PlanOptions::default());
        assert_eq!(out.counters.vertices, 3);
        assert_eq!(out.reported_nodes, 9);
        // No samples and a radius of exactly |start − goal| = 1, which is inclusive: two
        // self-loops and both directions of the one pair.
        let tight = PrmCode {
            samples: 0,
            radius: 1.0,
        };
        let out = tight.plan(&problem, &mut trial_rng(1), &PlanOptions::default());
        assert_eq!(out.reported_nodes, 4);
        assert_eq!(out.status, Status::Solved);
        assert_eq!(out.path.len(), 2);
    }
}
