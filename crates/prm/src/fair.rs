//! `prm`: standard PRM (Kavraki et al. 1996) with exact edge checks, a query and a budget.
//!
//! The roadmap starts with the start and the goal and grows one collision-free sample at a time
//! (samples inside an obstacle are drawn and discarded). Every new vertex is connected to its
//! `neighbors` nearest vertices ([`planner_core::PointGrid`]: a plain scan up to 32 vertices, a
//! self-refining uniform grid beyond) by each edge that passes the exact segment test. A
//! union-find structure tracks components, so the A* query runs once, as soon as start and goal
//! share one; growing by batches of one sample makes the
//! first solution as early as possible at no extra cost. When `max_samples` draws pass without
//! that, it fails with [`Failure::Budget`].
//!
//! Guarantee: every edge of a solved path is collision-free and inside the bounds, and the path is
//! the shortest on the roadmap built so far. Probabilistically complete; not optimal (see
//! `prm-star` for the asymptotically optimal variant).

use planner_core::sampling::uniform_point;
use planner_core::{
    Aabb, Budget, ChaCha8Rng, DVec2, Edge, EdgeKind, Graph, Outcome, ParamError, PlanOptions,
    Planner, PlannerConfig, PointGrid, Pose, Probe, Problem,
};
use serde::{Deserialize, Serialize};

use crate::shortest_path;

/// Parameters of `prm`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Prm {
    /// Nearest vertices each new vertex tries to connect to (10).
    pub neighbors: u64,
    /// Draws before giving up (10 000).
    pub max_samples: u64,
}

impl Default for Prm {
    fn default() -> Self {
        Self {
            neighbors: 10,
            max_samples: 10_000,
        }
    }
}

impl PlannerConfig for Prm {
    fn check(&self) -> Result<(), ParamError> {
        ParamError::at_least_one("neighbors", self.neighbors)?;
        ParamError::at_least_one("max_samples", self.max_samples)
    }
}

/// Union-find with path halving.
pub(crate) struct Components(pub(crate) Vec<u32>);

impl Components {
    pub(crate) fn add(&mut self) {
        let n = self.0.len() as u32;
        self.0.push(n);
    }
    pub(crate) fn find(&mut self, mut v: u32) -> u32 {
        while self.0[v as usize] != v {
            let grand = self.0[self.0[v as usize] as usize];
            self.0[v as usize] = grand;
            v = grand;
        }
        v
    }
    pub(crate) fn union(&mut self, a: u32, b: u32) {
        let (ra, rb) = (self.find(a), self.find(b));
        self.0[ra.max(rb) as usize] = ra.min(rb);
    }
}

/// The roadmap under construction.
pub(crate) struct Roadmap {
    pub(crate) grid: PointGrid,
    pub(crate) adjacency: Vec<Vec<u32>>,
    pub(crate) components: Components,
    pub(crate) neighbours: Vec<(f64, u32)>,
    pub(crate) k: usize,
}

impl Roadmap {
    /// An empty roadmap over `bounds` joining each vertex to its `k` nearest.
    pub(crate) fn new(bounds: &Aabb, k: usize) -> Self {
        Self {
            grid: PointGrid::new(bounds),
            adjacency: Vec::new(),
            components: Components(Vec::new()),
            neighbours: Vec::new(),
            k,
        }
    }

    /// Adds `p` and its collision-free edges to its nearest vertices, counting and recording
    /// them in `probe`.
    pub(crate) fn insert(&mut self, p: DVec2, probe: &mut Probe) -> u32 {
        self.grid.k_nearest(p, self.k, &mut self.neighbours);
        let v = self.grid.insert(p);
        probe.vertex(v, p);
        self.adjacency.push(Vec::new());
        self.components.add();
        for &(_, u) in &self.neighbours {
            if probe.segment_free(self.grid.points()[u as usize], p) {
                self.adjacency[v as usize].push(u);
                self.adjacency[u as usize].push(v);
                self.components.union(u, v);
                probe.counters.edges += 1;
                probe.edge(u, v, EdgeKind::Connection);
            }
        }
        v
    }
}

impl Planner for Prm {
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let world = &problem.world;
        let (start, goal) = (problem.start.position, problem.goal.position);
        let mut probe = Probe::new(world, options.trace.as_ref());
        if (start - goal).length() <= problem.goal_tolerance {
            probe.vertex(0, start);
            probe.found(&[problem.start], &[]);
            let mut counters = probe.counters;
            counters.vertices = 1;
            return Outcome::solved(vec![problem.start], Vec::new(), counters);
        }
        let mut budget = Budget::samples(self.max_samples, options);
        let mut roadmap = Roadmap::new(world.bounds(), self.neighbors as usize);
        roadmap.insert(start, &mut probe);
        roadmap.insert(goal, &mut probe);

        let result = loop {
            if roadmap.components.find(0) == roadmap.components.find(1) {
                break Ok(());
            }
            if let Some(reason) = budget.exhausted(&probe.counters) {
                break Err(reason);
            }
            probe.counters.iterations += 1;
            let p = uniform_point(rng, world.bounds());
            probe.sample(p);
            if probe.point_free(p) {
                roadmap.insert(p, &mut probe);
            }
        };

        let points = roadmap.grid.points();
        let mut counters = probe.counters;
        counters.vertices = points.len() as u64;
        let route = result.map(|()| {
            let path: Vec<Pose> = shortest_path(points, |v| &roadmap.adjacency[v], 0, 1)
                .expect("start and goal share a component")
                .iter()
                .map(|&v| Pose::point(points[v as usize]))
                .collect();
            probe.found(&path, &[]);
            (path, Vec::new())
        });
        let graph = options
            .record_graph
            .then(|| roadmap_graph(points, &roadmap.adjacency));
        Outcome::of(route, counters)
            .with_graph(graph)
            .with_limit(budget.reached())
    }
}

/// The roadmap as a graph for figures, each undirected edge once.
pub(crate) fn roadmap_graph(points: &[DVec2], adjacency: &[Vec<u32>]) -> Graph {
    Graph {
        vertices: points.to_vec(),
        edges: adjacency
            .iter()
            .enumerate()
            .flat_map(|(v, ns)| {
                ns.iter()
                    .filter(move |&&u| u > v as u32)
                    .map(move |&u| Edge {
                        from: v as u32,
                        to: u,
                        kind: EdgeKind::Connection,
                    })
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn union_find_joins_components() {
        let mut c = Components(Vec::new());
        (0..5).for_each(|_| c.add());
        c.union(3, 4);
        c.union(1, 3);
        assert_eq!(c.find(4), c.find(1));
        assert_ne!(c.find(0), c.find(4));
        c.union(0, 4);
        assert_eq!(c.find(0), c.find(1));
    }
}
