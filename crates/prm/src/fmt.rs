//! `fmt-star`: FMT*, the Fast Marching Tree (Janson, Schmerling, Clark and Pavone 2015).
//!
//! It draws `samples` free points (the goal added), then grows a tree from the start over them
//! by dynamic programming in order of cost-to-come, as a wavefront: the open vertex z of lowest
//! cost is expanded; each unvisited point x within the radius r of z joins the tree through the
//! open neighbour y of x that minimises cost(y) + |y x|, if that one edge is free; z is closed.
//! The search ends when z is within the goal tolerance of the goal (`solved`, the tree's path
//! to z) or no vertex is open (`disconnected`: no path on these samples).
//!
//! Design choices, as the paper's:
//! - **Lazy checks.** Only the edge from the cheapest open neighbour is checked; when it
//!   collides, x stays unvisited and a later expansion may join it. Far fewer checks than
//!   PRM*, for paths that are asymptotically optimal all the same.
//! - **Radius.** r = (1 + η) · 2 (1/d)^(1/d) (μ / ζ_d)^(1/d) (ln n / n)^(1/d), the paper's
//!   bound, with d = 2, ζ_2 = π, μ the free area ([`planner_core::World::free_area`]), n the
//!   number of samples and η = `radius_multiplier` − 1 (OMPL's default multiplier 1.1).
//! - **Budgets.** Drawing counts samples and point checks, each expansion an iteration, each
//!   edge a check; any limit reached, in drawing or in the search, ends the run without a path.

use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::f64::consts::PI;

use planner_core::order::Cost;
use planner_core::sampling::uniform_point;
use planner_core::{
    Budget, ChaCha8Rng, DVec2, EdgeKind, Failure, Outcome, ParamError, PlanOptions, Planner,
    PlannerConfig, PointGrid, Pose, Probe, Problem,
};
use serde::{Deserialize, Serialize};

/// Parameters of `fmt-star`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FmtStar {
    /// Free samples drawn before the search (1000, as OMPL).
    pub samples: u64,
    /// 1 + η, the multiplier of the paper's radius bound (1.1, as OMPL).
    pub radius_multiplier: f64,
    /// Draws, free or not, before giving up on drawing `samples` free ones (10⁶).
    pub max_samples: u64,
}

impl Default for FmtStar {
    fn default() -> Self {
        Self {
            samples: 1000,
            radius_multiplier: 1.1,
            max_samples: 1_000_000,
        }
    }
}

impl PlannerConfig for FmtStar {
    fn check(&self) -> Result<(), ParamError> {
        ParamError::at_least_one("samples", self.samples)?;
        ParamError::positive("radius_multiplier", self.radius_multiplier)?;
        ParamError::at_least_one("max_samples", self.max_samples)
    }
}

/// The paper's radius for `n` samples on `free_area`, times `multiplier` (1 + η).
pub fn radius(multiplier: f64, free_area: f64, n: usize) -> f64 {
    let n = n.max(2) as f64;
    multiplier * 2.0 * (0.5 * free_area / PI).sqrt() * (n.ln() / n).sqrt()
}

/// Where a point stands in the wavefront.
#[derive(Clone, Copy, PartialEq)]
enum Stage {
    Unvisited,
    /// Joined in the expansion under way; open once it ends.
    Joined,
    Open,
    Closed,
}

/// The tree FMT* grows over fixed points: point 0 is the root; `at_goal` tells which end it.
pub(crate) struct Wavefront {
    pub(crate) parent: Vec<u32>,
    pub(crate) cost: Vec<f64>,
    stage: Vec<Stage>,
}

/// FMT*'s search over `points` (the root first) with neighbours within `r`, each edge tested
/// by `free` through `probe`; returns the tree and the first expanded point `at_goal` accepts,
/// or why there is none.
pub(crate) fn march(
    points: &[DVec2],
    r: f64,
    at_goal: impl Fn(DVec2) -> bool,
    (probe, budget): (&mut Probe, &mut Budget),
    bounds: &planner_core::Aabb,
) -> (Wavefront, Result<u32, Failure>) {
    let n = points.len();
    let mut grid = PointGrid::with_capacity(bounds, n);
    for &p in points {
        grid.insert(p);
    }
    let mut tree = Wavefront {
        parent: vec![u32::MAX; n],
        cost: vec![f64::INFINITY; n],
        stage: vec![Stage::Unvisited; n],
    };
    tree.cost[0] = 0.0;
    tree.stage[0] = Stage::Open;
    let mut open = BinaryHeap::from([Reverse((Cost(0.0), 0u32))]);
    let (mut near_z, mut near_x, mut joined) = (Vec::new(), Vec::new(), Vec::new());
    while let Some(Reverse((_, z))) = open.pop() {
        if tree.stage[z as usize] != Stage::Open {
            continue;
        }
        if at_goal(points[z as usize]) {
            return (tree, Ok(z));
        }
        if let Some(reason) = budget.exhausted(&probe.counters) {
            return (tree, Err(reason));
        }
        probe.counters.iterations += 1;
        near_z.clear();
        grid.within(points[z as usize], r, |v, _| near_z.push(v));
        near_z.sort_unstable();
        // Points joined now open only after z's expansion, as the paper's H_new: none of them
        // is the cheapest neighbour of another point of this expansion.
        joined.clear();
        for &x in &near_z {
            if tree.stage[x as usize] != Stage::Unvisited {
                continue;
            }
            near_x.clear();
            grid.within(points[x as usize], r, |v, _| near_x.push(v));
            near_x.sort_unstable();
            let through =
                |y: u32| tree.cost[y as usize] + points[y as usize].distance(points[x as usize]);
            let best = near_x
                .iter()
                .copied()
                .filter(|&y| tree.stage[y as usize] == Stage::Open)
                .min_by(|&a, &b| through(a).total_cmp(&through(b)).then(a.cmp(&b)));
            let Some(y) = best else { continue };
            if probe.segment_free(points[y as usize], points[x as usize]) {
                let cost = through(y);
                tree.parent[x as usize] = y;
                tree.cost[x as usize] = cost;
                tree.stage[x as usize] = Stage::Joined;
                probe.counters.edges += 1;
                probe.vertex(x, points[x as usize]);
                probe.edge(y, x, EdgeKind::Connection);
                joined.push(x);
            }
        }
        for &x in &joined {
            tree.stage[x as usize] = Stage::Open;
            open.push(Reverse((Cost(tree.cost[x as usize]), x)));
        }
        tree.stage[z as usize] = Stage::Closed;
    }
    (tree, Err(Failure::Disconnected))
}

impl Planner for FmtStar {
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let world = &problem.world;
        let (start, goal) = (problem.start.position, problem.goal.position);
        let mut probe = Probe::new(world, options.trace.as_ref());
        let mut budget = Budget::samples(self.max_samples, options);
        probe.vertex(0, start);
        let mut points = vec![start, goal];
        while points.len() < self.samples as usize + 2 {
            if let Some(reason) = budget.exhausted(&probe.counters) {
                return Outcome::failed(reason, probe.counters).with_limit(budget.reached());
            }
            let p = uniform_point(rng, world.bounds());
            probe.sample(p);
            if probe.point_free(p) {
                points.push(p);
            }
        }
        let r = radius(self.radius_multiplier, world.free_area(), points.len());
        let reaches = |p: DVec2| p.distance(goal) <= problem.goal_tolerance;
        let (tree, found) = march(
            &points,
            r,
            reaches,
            (&mut probe, &mut budget),
            world.bounds(),
        );
        let mut counters = probe.counters;
        counters.vertices = tree.parent.iter().filter(|&&p| p != u32::MAX).count() as u64 + 1;
        let route = found.map(|end| {
            let mut path = vec![Pose::point(points[end as usize])];
            let mut at = end;
            while at != 0 {
                at = tree.parent[at as usize];
                path.push(Pose::point(points[at as usize]));
            }
            path.reverse();
            probe.found(&path, &[]);
            (path, Vec::new())
        });
        Outcome::of(route, counters).with_limit(budget.reached())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use planner_core::{Aabb, Obstacle, PlanOptions, World};

    fn hand_case(obstacles: Vec<Obstacle>) -> (Wavefront, Result<u32, Failure>) {
        let bounds = Aabb::new(DVec2::splat(-1.0), DVec2::splat(4.0));
        let world = World::new(bounds, obstacles);
        let mut probe = Probe::new(&world, None);
        let mut budget = Budget::samples(u64::MAX, &PlanOptions::default());
        // s, a, b, g along y = 0 one apart, c above a.
        let points = [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (3.0, 0.0), (1.0, 1.0)]
            .map(|(x, y)| DVec2::new(x, y));
        let at_goal = |p: DVec2| p == DVec2::new(3.0, 0.0);
        march(&points, 1.5, at_goal, (&mut probe, &mut budget), &bounds)
    }

    /// Radius 1.5 by hand: s opens a (cost 1) and c (√2); a, the cheapest open, joins b at 2
    /// (through a, not c: √2 + √2 > 2); c joins nothing new; b joins g at 3: s-a-b-g.
    #[test]
    fn the_wavefront_joins_each_point_through_its_cheapest_open_neighbour() {
        let (tree, found) = hand_case(Vec::new());
        assert_eq!(found, Ok(3));
        assert_eq!(tree.parent[1..], [0, 1, 2, 0]);
        assert_eq!(tree.cost[..4], [0.0, 1.0, 2.0, 3.0]);
        assert!((tree.cost[4] - 2f64.sqrt()).abs() < 1e-15);
    }

    /// A disk on the segment a-b: from a, b's cheapest open neighbour is a and that edge
    /// collides, so b waits (no other edge is tried); c, expanded next, joins b through itself
    /// at 2√2, and g follows at 2√2 + 1.
    #[test]
    fn a_blocked_cheapest_edge_leaves_the_point_for_a_later_expansion() {
        let (tree, found) = hand_case(vec![Obstacle::circle(DVec2::new(1.5, 0.0), 0.1)]);
        assert_eq!(found, Ok(3));
        assert_eq!((tree.parent[2], tree.parent[3]), (4, 2));
        assert!((tree.cost[2] - 2.0 * 2f64.sqrt()).abs() < 1e-12);
        assert!((tree.cost[3] - (2.0 * 2f64.sqrt() + 1.0)).abs() < 1e-12);
    }

    /// The paper's bound by hand: 100 units² free, 100 samples, multiplier 1:
    /// 2 √(1/2 · 100 / π) √(ln 100 / 100) = 1.71224.
    #[test]
    fn the_radius_is_the_papers_bound() {
        assert!((radius(1.0, 100.0, 100) - 1.71224).abs() < 1e-5);
    }
}
