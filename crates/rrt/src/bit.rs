//! `bit-star`: BIT*, Batch Informed Trees (Gammell, Srinivasa and Barfoot 2015), for a point
//! robot.
//!
//! BIT* searches a random geometric graph batch by batch, in the order of the solutions its
//! edges could give. A batch adds `samples_per_batch` free points (from the informed ellipse of
//! the current solution once there is one, [`crate::informed`]). The search takes candidate
//! edges (v, x), from a tree vertex v to a sample or to another vertex, in order of
//! g(v) + |v x| + h(x) (cost-to-come in the tree, the edge, the straight line on to the goal);
//! an edge is checked for collision only when it is the most promising one left, and only if
//! it could still improve both the solution and x's cost-to-come. A vertex is expanded (its
//! edges to the points within r queued) when its g + h is no worse than the best queued edge:
//! at its first expansion to every sample and vertex near it, at later ones (in later batches)
//! only to the batch's new samples, the journal version's rule (Gammell, Barfoot and
//! Srinivasa 2020), which spares re-querying the whole graph every batch. A batch ends when no
//! queued edge can improve the solution; the next batch first prunes the samples and vertices
//! that cannot lie on a better path (|s x| + |x g| above the solution's cost; a vertex cut
//! takes its subtree, whose points within the ellipse become samples again, new to the batch).
//!
//! Design choices:
//! - **Radius**, the paper's: r = η · 2 √((1 + 1/2) λ / π) · √(ln q / q), q the vertices and
//!   samples, λ the informed set's measure (the ellipse's area, at most the free area
//!   [`planner_core::World::free_area`]), η = `rewire_factor` (1.1, as OMPL). OMPL's default is
//!   its k-nearest variant; this is the paper's r-disc graph.
//! - **Goal**: the goal's centre is a point of the graph from the start, and the solution its
//!   cost-to-come. A start within the goal tolerance is the solution.
//! - **Queues** keep each entry's value from when it was queued. Costs only fall, so a stale
//!   entry is at worst taken later than the paper's order; it is valued afresh when taken.
//! - **Budgets**: each draw counts a sample and its point check; each edge taken from the queue
//!   an iteration; each edge check a collision check. Any limit reached ends the run, `solved`
//!   with the best path by then, else a failure; `max_samples` (10⁴ draws) is its own cap.
//!   `vertices` counts the start and every point joined to the tree, a point again when it
//!   rejoins after pruning (each has its `vertex` event), `edges` the joins.

use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::f64::consts::PI;

use planner_core::order::Cost;
use planner_core::sampling::uniform_point;
use planner_core::{
    Budget, ChaCha8Rng, DVec2, EdgeKind, Event, Failure, Improvement, Outcome, ParamError,
    PlanOptions, Planner, PlannerConfig, PointGrid, Pose, Probe, Problem,
};
use serde::{Deserialize, Serialize};

use crate::costs::{Costs, NONE};
use crate::informed::Ellipse;

/// Parameters of `bit-star`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BitStar {
    /// Free points added by each batch (100, as OMPL).
    pub samples_per_batch: u64,
    /// η, the multiplier of the paper's radius bound (1.1, as OMPL).
    pub rewire_factor: f64,
    /// Draws, free or not, before the run ends (10⁴).
    pub max_samples: u64,
    /// End at the first solution instead of improving it (false).
    pub stop_at_first: bool,
}

impl Default for BitStar {
    fn default() -> Self {
        Self {
            samples_per_batch: 100,
            rewire_factor: 1.1,
            max_samples: 10_000,
            stop_at_first: false,
        }
    }
}

impl PlannerConfig for BitStar {
    fn check(&self) -> Result<(), ParamError> {
        ParamError::at_least_one("samples_per_batch", self.samples_per_batch)?;
        ParamError::positive("rewire_factor", self.rewire_factor)?;
        ParamError::at_least_one("max_samples", self.max_samples)
    }
}

/// The paper's radius for `q` points of the graph on an informed set of measure `measure`,
/// times `rewire_factor` (η).
pub fn radius(rewire_factor: f64, measure: f64, q: usize) -> f64 {
    let q = q.max(2) as f64;
    rewire_factor * 2.0 * (1.5 * measure / PI).sqrt() * (q.ln() / q).sqrt()
}

/// What a point of the graph is now.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Role {
    Sample,
    Vertex,
    /// Pruned: it cannot lie on a better path.
    Gone,
}

/// The start's index; the goal's is [`GOAL`].
const START: u32 = 0;
const GOAL: u32 = 1;

/// BIT*'s graph, tree and queues.
struct Search {
    start: DVec2,
    goal: DVec2,
    /// Every point drawn (start and goal first), by index.
    grid: PointGrid,
    role: Vec<Role>,
    parent: Vec<u32>,
    costs: Costs,
    /// Whether a vertex has been expanded: its first expansion queues edges to every point
    /// near it, later ones (in later batches) only to the batch's new samples.
    expanded: Vec<bool>,
    /// This batch's new samples (drawn, or vertices cut by pruning), and their indices.
    fresh: PointGrid,
    fresh_ids: Vec<u32>,
    /// Points joined to the tree, a point again each time it rejoins after pruning.
    joins: u64,
    vertex_queue: BinaryHeap<Reverse<(Cost, u32)>>,
    edge_queue: BinaryHeap<Reverse<(Cost, Cost, u32, u32)>>,
    rewire_factor: f64,
    radius: f64,
    near: Vec<u32>,
}

impl Search {
    fn new(problem: &Problem, rewire_factor: f64, probe: &Probe) -> Self {
        let (start, goal) = (problem.start.position, problem.goal.position);
        let mut grid = PointGrid::new(problem.world.bounds());
        grid.insert(start);
        grid.insert(goal);
        let mut costs = Costs::new(2);
        costs.push_detached();
        probe.vertex(START, start);
        Self {
            start,
            goal,
            grid,
            role: vec![Role::Vertex, Role::Sample],
            parent: vec![NONE, NONE],
            costs,
            expanded: vec![false, false],
            fresh: PointGrid::new(problem.world.bounds()),
            fresh_ids: Vec::new(),
            joins: 0,
            vertex_queue: BinaryHeap::new(),
            edge_queue: BinaryHeap::new(),
            rewire_factor,
            radius: 0.0,
            near: Vec::new(),
        }
    }

    fn point(&self, v: u32) -> DVec2 {
        self.grid.points()[v as usize]
    }

    fn g(&self, v: u32) -> f64 {
        self.costs.cost[v as usize]
    }

    /// |s x| + |x g|: no path through x is shorter.
    fn lower_bound(&self, x: u32) -> f64 {
        let p = self.point(x);
        p.distance(self.start) + p.distance(self.goal)
    }

    fn h(&self, x: u32) -> f64 {
        self.point(x).distance(self.goal)
    }

    fn best(&self) -> f64 {
        self.g(GOAL)
    }

    fn edge_value(&self, v: u32, x: u32) -> (f64, f64) {
        let through = self.g(v) + self.point(v).distance(self.point(x));
        (through + self.h(x), through)
    }

    /// Starts a batch: prunes what cannot improve the solution (once there is one), draws
    /// `count` free points from the informed set, and queues every vertex for expansion.
    fn new_batch(
        &mut self,
        count: u64,
        (rng, problem): (&mut ChaCha8Rng, &Problem),
        (probe, budget): (&mut Probe, &mut Budget),
    ) -> Result<(), Failure> {
        let bounds = problem.world.bounds();
        self.fresh = PointGrid::new(bounds);
        self.fresh_ids.clear();
        let best = self.best();
        if best.is_finite() {
            self.prune(best);
        }
        let ellipse = best
            .is_finite()
            .then(|| Ellipse::new(self.start, self.goal, best));
        for _ in 0..count {
            if let Some(reason) = budget.exhausted(&probe.counters) {
                return Err(reason);
            }
            let p = match &ellipse {
                Some(e) => e.sample(rng, bounds),
                None => uniform_point(rng, bounds),
            };
            probe.sample(p);
            if probe.point_free(p) {
                self.add_sample(p);
            }
        }
        let measure = ellipse.map_or(f64::INFINITY, |e| e.area());
        let live = self.role.iter().filter(|&&r| r != Role::Gone).count();
        let radius = radius(
            self.rewire_factor,
            measure.min(problem.world.free_area()),
            live,
        );
        self.queue_vertices(radius);
        Ok(())
    }

    fn add_sample(&mut self, p: DVec2) {
        let x = self.grid.insert(p);
        self.role.push(Role::Sample);
        self.parent.push(NONE);
        self.costs.push_detached();
        self.expanded.push(false);
        self.fresh.insert(p);
        self.fresh_ids.push(x);
    }

    /// Queues every vertex for expansion with neighbours within `radius`.
    fn queue_vertices(&mut self, radius: f64) {
        self.radius = radius;
        for v in 0..self.role.len() as u32 {
            if self.role[v as usize] == Role::Vertex {
                let key = self.g(v) + self.h(v);
                self.vertex_queue.push(Reverse((Cost(key), v)));
            }
        }
    }

    /// Cuts the vertices whose lower bound is above `best` (with their subtrees) and drops the
    /// samples whose bound is not below it; a cut vertex within the bound is a sample again.
    fn prune(&mut self, best: f64) {
        let bounds: Vec<f64> = (0..self.role.len() as u32)
            .map(|x| self.lower_bound(x))
            .collect();
        for cut in self.costs.prune(|v| bounds[v as usize] <= best) {
            self.role[cut as usize] = Role::Sample;
            self.parent[cut as usize] = NONE;
            self.expanded[cut as usize] = false;
            if bounds[cut as usize] < best || cut == GOAL {
                self.fresh.insert(self.grid.points()[cut as usize]);
                self.fresh_ids.push(cut);
            }
        }
        for (x, role) in self.role.iter_mut().enumerate() {
            if *role == Role::Sample && x != GOAL as usize && bounds[x] >= best {
                *role = Role::Gone;
            }
        }
    }

    /// Whether the batch is over: nothing queued.
    fn exhausted(&self) -> bool {
        self.vertex_queue.is_empty() && self.edge_queue.is_empty()
    }

    /// Expands vertices while the best of them is no worse than the best queued edge; a vertex
    /// whose g + h cannot beat the solution ends the expansions (the rest are no better).
    fn expand_vertices(&mut self) {
        while let Some(&Reverse((Cost(key), v))) = self.vertex_queue.peek() {
            let edge = self
                .edge_queue
                .peek()
                .map_or(f64::INFINITY, |Reverse((Cost(k), ..))| *k);
            if key > edge {
                return;
            }
            if key >= self.best() {
                self.vertex_queue.clear();
                return;
            }
            self.vertex_queue.pop();
            if self.role[v as usize] == Role::Vertex {
                self.expand(v);
            }
        }
    }

    /// Queues v's edges to the samples within r that could improve the solution, and at its
    /// first expansion those to vertices it would reach more cheaply.
    fn expand(&mut self, v: u32) {
        let best = self.best();
        let mut near = std::mem::take(&mut self.near);
        near.clear();
        // The order of `near` does not matter: the queues order ties by index.
        let rewiring = !self.expanded[v as usize];
        if rewiring {
            self.grid
                .within(self.point(v), self.radius, |x, _| near.push(x));
        } else {
            let ids = &self.fresh_ids;
            let at = self.grid.points()[v as usize];
            self.fresh
                .within(at, self.radius, |i, _| near.push(ids[i as usize]));
        }
        self.expanded[v as usize] = true;
        let from_start = self.point(v).distance(self.start);
        for &x in &near {
            let length = self.point(v).distance(self.point(x));
            let promising = from_start + length + self.h(x) < best;
            let queue = match self.role[x as usize] {
                Role::Sample => promising,
                Role::Vertex => rewiring && x != v && promising && self.g(v) + length < self.g(x),
                Role::Gone => false,
            };
            if queue {
                let (value, through) = self.edge_value(v, x);
                self.edge_queue
                    .push(Reverse((Cost(value), Cost(through), v, x)));
            }
        }
        self.near = near;
    }

    /// Takes the best queued edge: ends the batch when even it cannot improve the solution,
    /// else checks it and adds or rewires its end when it lowers that end's cost-to-come.
    fn process_edge(&mut self, probe: &mut Probe) {
        let Some(Reverse((_, _, v, x))) = self.edge_queue.pop() else {
            return;
        };
        probe.counters.iterations += 1;
        let best = self.best();
        let (value, through) = self.edge_value(v, x);
        if value >= best {
            self.edge_queue.clear();
            self.vertex_queue.clear();
            return;
        }
        let length = self.point(v).distance(self.point(x));
        let cannot = self.point(v).distance(self.start) + length + self.h(x) >= best;
        if self.role[v as usize] != Role::Vertex || through >= self.g(x) || cannot {
            return;
        }
        if !probe.segment_free(self.point(v), self.point(x)) {
            return;
        }
        match self.role[x as usize] {
            Role::Vertex => {
                let old = self.parent[x as usize];
                self.costs.reparent((x, old, v), through, |_, _| {});
                probe.emit(|| Event::Rewire {
                    vertex: x,
                    old,
                    new: v,
                    curve: None,
                });
            }
            _ => {
                self.role[x as usize] = Role::Vertex;
                self.joins += 1;
                self.costs.attach(x, v, through);
                probe.vertex(x, self.point(x));
                probe.edge(v, x, EdgeKind::Connection);
                let key = through + self.h(x);
                self.vertex_queue.push(Reverse((Cost(key), x)));
            }
        }
        self.parent[x as usize] = v;
    }

    /// The tree's path from the start to `end`.
    fn path_to(&self, end: u32) -> Vec<Pose> {
        let mut path = vec![Pose::point(self.point(end))];
        let mut at = end;
        while at != START {
            at = self.parent[at as usize];
            path.push(Pose::point(self.point(at)));
        }
        path.reverse();
        path
    }
}

impl Planner for BitStar {
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let mut probe = Probe::new(&problem.world, options.trace.as_ref());
        let mut budget = Budget::samples(self.max_samples, options).recording_progress();
        let mut search = Search::new(problem, self.rewire_factor, &probe);
        let at_start =
            problem.start.position.distance(problem.goal.position) <= problem.goal_tolerance;
        let mut trace: Vec<Improvement> = Vec::new();
        let mut best = f64::INFINITY;
        let ended = loop {
            if at_start {
                break None;
            }
            if search.best() < best {
                best = search.best();
                trace.push(budget.progress(&probe.counters, best));
                probe.found(&search.path_to(GOAL), &[]);
                if self.stop_at_first {
                    break None;
                }
            }
            if let Some(reason) = budget.exhausted(&probe.counters) {
                break Some(reason);
            }
            if search.exhausted() {
                let batch = search.new_batch(
                    self.samples_per_batch,
                    (rng, problem),
                    (&mut probe, &mut budget),
                );
                if let Err(reason) = batch {
                    break Some(reason);
                }
                continue;
            }
            search.expand_vertices();
            search.process_edge(&mut probe);
        };
        let mut counters = probe.counters;
        counters.vertices = search.joins + 1;
        counters.edges = search.joins;
        let route = if at_start {
            Ok(vec![Pose::point(problem.start.position)])
        } else if best.is_finite() {
            Ok(search.path_to(GOAL))
        } else {
            Err(ended.unwrap_or(Failure::Budget))
        };
        Outcome::of(route.map(|path| (path, Vec::new())), counters)
            .with_cost_trace(trace)
            .with_limit(budget.reached())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use planner_core::{Aabb, Counters, Obstacle, World};

    /// s = (0, 0), g = (3, 0) and the samples a = (1, 0), b = (2, 0), c = (1, 1), radius 1.5,
    /// searched as one batch on `obstacles`; returns the search and its probe's counts.
    fn hand_case(obstacles: Vec<Obstacle>) -> (Search, Counters) {
        let problem = Problem {
            world: World::new(Aabb::new(DVec2::splat(-1.0), DVec2::splat(4.0)), obstacles),
            start: Pose::point(DVec2::ZERO),
            goal: Pose::point(DVec2::new(3.0, 0.0)),
            goal_tolerance: 0.1,
            turning_radius: None,
            speed: None,
            moving: None,
        };
        let mut probe = Probe::new(&problem.world, None);
        let mut search = Search::new(&problem, 1.0, &probe);
        for (x, y) in [(1.0, 0.0), (2.0, 0.0), (1.0, 1.0)] {
            search.add_sample(DVec2::new(x, y));
        }
        search.queue_vertices(1.5);
        while !search.exhausted() {
            search.expand_vertices();
            search.process_edge(&mut probe);
        }
        (search, probe.counters)
    }

    /// The paper's bound by hand: λ = 100, q = 100, η = 1:
    /// 2 √(1.5 · 100 / π) √(ln 100 / 100) = 2.96567.
    #[test]
    fn the_radius_is_the_papers_bound() {
        assert!((radius(1.0, 100.0, 100) - 2.96567).abs() < 1e-5);
    }

    /// By hand: s expands (edges s-a of value 0 + 1 + 2 = 3, s-c of √2 + √5 = 3.65; b and g are
    /// beyond 1.5); s-a is taken and checked, a joins at 1 and, its value 3 no worse than s-c's,
    /// is expanded (a-b of value 3, a-c of 1 + 1 + √5); a-b is taken, b joins and expands (b-g
    /// of value 3, b-c); b-g is taken: g at 3, the straight line. The next edge, s-c, cannot beat
    /// 3, so the batch ends: four edges taken, three checked, c never joined (lazy).
    #[test]
    fn edges_are_taken_in_order_of_the_solution_they_could_give() {
        let (search, counters) = hand_case(Vec::new());
        assert_eq!(search.best(), 3.0);
        assert_eq!(search.path_to(GOAL).len(), 4);
        assert_eq!((counters.iterations, counters.collision_checks), (4, 3));
        assert_eq!(search.role[4], Role::Sample);
    }

    /// A disk on a-b: a-b fails its check, so b joins through c (√2 + √2, the cheapest way left
    /// to it within 1.5) and g through b: 2√2 + 1. Pruning at that cost drops nothing that could
    /// be on a shorter path: every point here lies in the ellipse |s x| + |x g| ≤ 2√2 + 1.
    /// (Points: s 0, g 1, a 2, b 3, c 4.)
    #[test]
    fn a_blocked_edge_leaves_the_next_best_way() {
        let (mut search, _) = hand_case(vec![Obstacle::circle(DVec2::new(1.5, 0.0), 0.1)]);
        let best = 2.0 * 2f64.sqrt() + 1.0;
        assert!((search.best() - best).abs() < 1e-12);
        assert_eq!((search.parent[3], search.parent[GOAL as usize]), (4, 3));
        search.prune(search.best());
        assert!(search.role.iter().all(|&r| r != Role::Gone));
        // At 3.2, c (3.65) is cut and gone, its subtree b and g (both 3) samples again.
        search.prune(3.2);
        assert_eq!(
            search.role,
            [
                Role::Vertex,
                Role::Sample,
                Role::Vertex,
                Role::Sample,
                Role::Gone
            ]
        );
        assert!(search.g(3).is_infinite() && search.best().is_infinite());
    }
}
