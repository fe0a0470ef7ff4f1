//! `prm-dubins`: PRM (Kavraki et al. 1996) for a car-like vehicle, generic over the steering.
//!
//! The roadmap's vertices are states (a collision-free position and a uniform heading). Each new
//! vertex tries its `neighbors` Euclidean-nearest vertices in both directions: the curve from the
//! neighbour to it and the curve from it to the neighbour are different (a car cannot reverse),
//! so each is checked exactly and, when free, stored as its own directed edge weighted by its
//! length. After every vertex that the start can leave and the goal can be entered by, A* runs
//! over the directed roadmap with the Euclidean distance to the goal as heuristic (admissible:
//! no curve is shorter than the straight line); the first path found ends the run. When
//! `max_samples` draws pass without one, it fails with `budget`.

use std::marker::PhantomData;

use planner_core::steer::{at_goal, random_state, steering_for};
use planner_core::{
    Budget, ChaCha8Rng, Curve, Edge, EdgeKind, Graph, Outcome, ParamError, PlanOptions, Planner,
    PlannerConfig, PointGrid, Pose, Probe, Problem, State, Steering, SteeringCurve,
};
use serde::{Deserialize, Serialize};

use crate::search::shortest_path_by;

/// Parameters of `prm-dubins`.
#[derive(Serialize, Deserialize)]
#[serde(default, deny_unknown_fields, bound = "")]
pub struct SteeredPrm<S> {
    /// Nearest vertices each new vertex tries to connect with, both ways (10).
    pub neighbors: u64,
    /// Draws before giving up (10 000).
    pub max_samples: u64,
    #[serde(skip)]
    steering: PhantomData<fn() -> S>,
}

impl<S> Default for SteeredPrm<S> {
    fn default() -> Self {
        Self {
            neighbors: 10,
            max_samples: 10_000,
            steering: PhantomData,
        }
    }
}

impl<S: Steering> PlannerConfig for SteeredPrm<S> {
    fn check(&self) -> Result<(), ParamError> {
        ParamError::at_least_one("neighbors", self.neighbors)?;
        ParamError::at_least_one("max_samples", self.max_samples)
    }

    fn supports(problem: &Problem) -> Result<(), &'static str> {
        S::for_problem(problem).map(|_| ())
    }
}

/// States, a grid over their positions, and directed edges with their curves.
struct Roadmap<S: Steering> {
    steering: S,
    states: Vec<State>,
    grid: PointGrid,
    out: Vec<Vec<(u32, S::Curve)>>,
    edges_into: Vec<usize>,
    neighbours: Vec<(f64, u32)>,
}

impl<S: Steering> Roadmap<S> {
    /// Adds `s` and its collision-free edges both ways to its `k` nearest vertices, counting and
    /// recording them in `probe`.
    fn insert(&mut self, s: State, k: usize, probe: &mut Probe) -> u32 {
        self.grid.k_nearest(s.position, k, &mut self.neighbours);
        let v = self.grid.insert(s.position);
        probe.vertex(v, s.position);
        self.states.push(s);
        self.out.push(Vec::new());
        self.edges_into.push(0);
        for &(_, u) in &self.neighbours {
            let from_u = self.steering.connect(self.states[u as usize], s);
            let to_u = self.steering.connect(s, self.states[u as usize]);
            for (a, b, curve) in [(u, v, from_u), (v, u, to_u)] {
                if probe.curve_free(&curve) {
                    probe.curved_edge(a, b, EdgeKind::Connection, || curve.to_curve());
                    self.out[a as usize].push((b, curve));
                    self.edges_into[b as usize] += 1;
                    probe.counters.edges += 1;
                }
            }
        }
        v
    }

    /// The cheapest path from vertex 0 to vertex 1, as vertex indices.
    fn query(&self) -> Option<Vec<u32>> {
        let target = self.states[1].position;
        shortest_path_by(
            self.states.len(),
            |v, edge| {
                for (u, curve) in &self.out[v] {
                    edge(*u, curve.length());
                }
            },
            |u| (self.states[u as usize].position - target).length(),
            0,
            1,
        )
    }
}

impl<S: Steering> Planner for SteeredPrm<S> {
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let steering: S = match steering_for(problem) {
            Ok(s) => s,
            Err(failed) => return *failed,
        };
        let world = &problem.world;
        let (start, goal) = (State::of(problem.start), State::of(problem.goal));
        let mut probe = Probe::new(world, options.trace.as_ref());
        let mut budget = Budget::samples(self.max_samples, options);
        let mut roadmap = Roadmap {
            steering: steering.clone(),
            states: Vec::new(),
            grid: PointGrid::new(world.bounds()),
            out: Vec::new(),
            edges_into: Vec::new(),
            neighbours: Vec::new(),
        };
        let k = self.neighbors as usize;
        roadmap.insert(start, k, &mut probe);
        roadmap.insert(goal, k, &mut probe);

        let result = if at_goal(&steering, problem, start) {
            Ok(vec![0])
        } else {
            loop {
                if !roadmap.out[0].is_empty()
                    && roadmap.edges_into[1] > 0
                    && let Some(found) = roadmap.query()
                {
                    break Ok(found);
                }
                if let Some(reason) = budget.exhausted(&probe.counters) {
                    break Err(reason);
                }
                probe.counters.iterations += 1;
                let s = random_state::<S>(rng, problem);
                probe.sample(s.position);
                if probe.point_free(s.position) {
                    roadmap.insert(s, k, &mut probe);
                }
            }
        };

        let mut counters = probe.counters;
        counters.vertices = roadmap.states.len() as u64;
        let route = result.map(|vertices| {
            let path: Vec<Pose> = vertices
                .iter()
                .map(|&v| roadmap.states[v as usize].pose())
                .collect();
            let curves = vertices
                .windows(2)
                .map(|w| {
                    roadmap.out[w[0] as usize]
                        .iter()
                        .find(|(to, _)| *to == w[1])
                        .map(|(_, c)| c.to_curve())
                        .expect("the path follows stored edges")
                })
                .collect::<Vec<Curve>>();
            probe.found(&path, &curves);
            (path, curves)
        });
        let graph = options.record_graph.then(|| Graph {
            vertices: roadmap.states.iter().map(|s| s.position).collect(),
            edges: roadmap
                .out
                .iter()
                .enumerate()
                .flat_map(|(v, out)| {
                    out.iter().map(move |(u, _)| Edge {
                        from: v as u32,
                        to: *u,
                        kind: EdgeKind::Connection,
                    })
                })
                .collect(),
        });
        Outcome::of(route, counters)
            .with_graph(graph)
            .with_limit(budget.reached())
    }
}
