//! The exact Euclidean shortest path of a point robot among closed obstacles of every kind: the
//! optimum the `visibility` reference planner returns and `optimal_length` reports.
//!
//! A shortest path among obstacles is taut: it runs straight except where it wraps round an
//! obstacle, bending only at convex corners (of rectangles, polygons and blocked grid cells) and
//! following disk boundaries between tangent points. So the search runs over a graph of
//!
//! - **corners**: every convex corner, with the two directions of its obstacle's edges there;
//!   a straight edge may leave a corner only along a line tangent to it (both edges on one side),
//!   since a path that bent there otherwise could be shortened;
//! - **tangent points** on disks: the bitangents of every pair of disks, the tangents from every
//!   corner to every disk, and arcs between angularly neighbouring tangent points of one disk;
//!
//! and per query the start, the tangents from start and goal to every disk, and the goal
//! *region*: every expanded node may end the path by a straight leg toward the goal that stops at
//! `goal_tolerance` from it. The geodesic distance is 1-Lipschitz, so when the point-to-point
//! optimum's last leg is longer than the tolerance this gives exactly that optimum shortened by
//! the tolerance, and otherwise the best path whose last leg points at the goal.
//!
//! Design choice: the obstacles are closed, so the infimum touches them and is not itself a
//! valid path. Corners are moved `margin` away from their obstacle (diagonally, or along the
//! bisector of a polygon's corner) and disks grown by `margin`, and every edge is then checked
//! by the planners' exact collision test ([`World`]) against the true obstacles. Every path
//! returned is therefore valid, and within a few margins of the infimum per bend; a gap narrower
//! than about two margins counts as closed. The obstacle-only graph ([`Roadmap`]) is built once
//! per map by A*-free all-pairs tests, pruned by tangency; a query adds only what depends on the
//! start and goal and runs A* with the straight-line distance to the goal region as heuristic.
//! Cost: O(V²) line-of-sight tests to build for V corners and tangent points, so maps with tens of
//! thousands of corners take long to build (see `results/bench/`).

use std::collections::{BinaryHeap, HashMap};
use std::f64::consts::TAU;
use std::sync::{Arc as Shared, Mutex};

use geometry::arc::Arc;
use geometry::{Aabb, DVec2, Obstacle};
use planner_core::World;

use crate::queue::{Entry, walk_back};

mod nodes;
use nodes::{Node, bitangents, corners, tangents_from};

/// How far corners are moved off, and disks grown, by default: world units.
pub const DEFAULT_MARGIN: f64 = 1e-6;

/// How one leg of a path runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Leg {
    /// A straight segment.
    Straight,
    /// Along a circle round `center` of `radius` (a disk grown by the margin), turning by
    /// `sweep` radians: positive counter-clockwise.
    Arc {
        /// The disk's centre.
        center: DVec2,
        /// The grown radius.
        radius: f64,
        /// The signed angle turned.
        sweep: f64,
    },
}

/// A shortest path: its points, the legs between them, its length.
#[derive(Clone, Debug, PartialEq)]
pub struct ShortestPath {
    /// Length: straight legs plus arcs.
    pub length: f64,
    /// From the start to the end point in the goal region.
    pub points: Vec<DVec2>,
    /// `legs[i]` joins `points[i]` and `points[i + 1]`.
    pub legs: Vec<Leg>,
    /// Nodes A* expanded.
    pub expanded: u64,
    /// Line-of-sight and arc tests the query made.
    pub checks: u64,
}

/// How a bounded query or build ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Query {
    /// The shortest path.
    Found(ShortestPath),
    /// No path reaches the goal region: the work done to find that out.
    NoPath(Effort),
    /// `stop` asked the search to end first: the work done until then.
    Stopped(Effort),
}

/// What a query that found no path did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Effort {
    /// Nodes A* expanded.
    pub expanded: u64,
    /// Line-of-sight and arc tests made.
    pub checks: u64,
}

/// A collision test a query made: what it tested and the verdict.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Look {
    /// A line-of-sight test of a segment.
    Segment {
        /// One end.
        from: DVec2,
        /// The other end.
        to: DVec2,
        /// Whether it was free.
        free: bool,
    },
    /// A test of an arc round a (grown) disk.
    Arc {
        /// The arc.
        arc: Arc,
        /// Whether it was free.
        free: bool,
    },
}

/// What watches a query: asked whether to stop before each expansion and, when it is
/// [`looking`](Watch::looking), told every collision test the query makes. A closure
/// `FnMut(u64) -> bool` is a watch that only stops.
pub trait Watch {
    /// Whether to end the query, with the nodes expanded and the tests made so far.
    fn stop(&mut self, effort: Effort) -> bool;
    /// Whether to report tests to [`look`](Watch::look).
    fn looking(&self) -> bool {
        false
    }
    /// A test the query made.
    fn look(&mut self, _look: Look) {}
}

impl<F: FnMut(Effort) -> bool> Watch for F {
    fn stop(&mut self, effort: Effort) -> bool {
        self(effort)
    }
}

/// A directed edge: its head, its length and, for an arc, its sweep.
#[derive(Clone, Copy, Debug)]
struct Edge {
    to: usize,
    cost: f64,
    sweep: Option<f64>,
}

/// The obstacle-only part of the graph, built once per map and margin.
#[derive(Debug)]
pub struct Roadmap {
    margin: f64,
    /// Disk centres and grown radii.
    circles: Vec<(DVec2, f64)>,
    nodes: Vec<Node>,
    out: Vec<Vec<Edge>>,
    corners: Vec<usize>,
    checks: u64,
}

/// The count of line-of-sight tests between two calls of `stop`.
const STOP_EVERY: u64 = 256;

/// The graph under construction: nodes, edges and the test counter, with `stop` polled.
struct Builder<'a, S: FnMut() -> bool> {
    world: &'a World,
    nodes: Vec<Node>,
    out: Vec<Vec<Edge>>,
    checks: u64,
    stop: S,
    stopped: bool,
    /// The tests made, when they are being recorded.
    looks: Option<Vec<Look>>,
}

impl<S: FnMut() -> bool> Builder<'_, S> {
    fn add(&mut self, node: Node) -> usize {
        self.nodes.push(node);
        self.out.push(Vec::new());
        self.nodes.len() - 1
    }

    /// Whether the segment is free, counting the test and polling `stop`.
    fn sees(&mut self, a: DVec2, b: DVec2) -> bool {
        self.checks += 1;
        if self.checks.is_multiple_of(STOP_EVERY) && (self.stop)() {
            self.stopped = true;
        }
        let free = !self.stopped && self.world.segment_free(a, b);
        if let Some(looks) = &mut self.looks {
            looks.push(Look::Segment {
                from: a,
                to: b,
                free,
            });
        }
        free
    }

    fn join(&mut self, a: usize, b: usize) {
        let cost = (self.nodes[a].at - self.nodes[b].at).length();
        self.out[a].push(Edge {
            to: b,
            cost,
            sweep: None,
        });
        self.out[b].push(Edge {
            to: a,
            cost,
            sweep: None,
        });
    }

    /// Adds a tangent point on disk `circle` if it is free, returning its node.
    fn tangent_point(
        &mut self,
        circles: &[(DVec2, f64)],
        circle: usize,
        at: DVec2,
    ) -> Option<usize> {
        let (center, _) = circles[circle];
        let d = at - center;
        self.world.point_free(at).then(|| {
            self.add(Node {
                at,
                circle: Some((circle, d.y.atan2(d.x).rem_euclid(TAU))),
                edges: None,
            })
        })
    }

    /// Straight edges from node `from` to its tangent points on every disk.
    fn tangents_to_disks(&mut self, circles: &[(DVec2, f64)], from: usize) -> Vec<usize> {
        let mut added = Vec::new();
        let p = self.nodes[from];
        for (k, &(c, r)) in circles.iter().enumerate() {
            for t in tangents_from(p.at, c, r).into_iter().flatten() {
                if !p.tangent_along(t - p.at) || !self.sees(p.at, t) {
                    continue;
                }
                if let Some(n) = self.tangent_point(circles, k, t) {
                    self.join(from, n);
                    added.push(n);
                }
            }
        }
        added
    }

    /// Arc edges between angularly neighbouring nodes of each disk, for every neighbouring pair
    /// with at least one node in `fresh` (every pair when `fresh` is `None`).
    fn arcs(&mut self, circles: &[(DVec2, f64)], fresh: Option<&[usize]>) {
        let mut by_circle: HashMap<usize, Vec<usize>> = HashMap::new();
        for (i, node) in self.nodes.iter().enumerate() {
            if let Some((k, _)) = node.circle {
                by_circle.entry(k).or_default().push(i);
            }
        }
        let mut keys: Vec<usize> = by_circle.keys().copied().collect();
        keys.sort_unstable();
        for k in keys {
            let mut ring = by_circle.remove(&k).unwrap_or_default();
            let angle = |n: &Node| n.circle.map_or(0.0, |(_, a)| a);
            ring.sort_by(|&a, &b| {
                angle(&self.nodes[a])
                    .total_cmp(&angle(&self.nodes[b]))
                    .then(a.cmp(&b))
            });
            if ring.len() < 2 {
                continue;
            }
            for i in 0..ring.len() {
                let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
                if fresh.is_some_and(|f| !f.contains(&a) && !f.contains(&b)) {
                    continue;
                }
                let (center, radius) = circles[k];
                let start = angle(&self.nodes[a]);
                let sweep = (angle(&self.nodes[b]) - start).rem_euclid(TAU);
                let arc = Arc {
                    center,
                    radius,
                    start_angle: start,
                    sweep,
                };
                self.checks += 1;
                let free = self.world.arc_free(&arc);
                if let Some(looks) = &mut self.looks {
                    looks.push(Look::Arc { arc, free });
                }
                if !free {
                    continue;
                }
                let cost = radius * sweep;
                self.out[a].push(Edge {
                    to: b,
                    cost,
                    sweep: Some(sweep),
                });
                self.out[b].push(Edge {
                    to: a,
                    cost,
                    sweep: Some(-sweep),
                });
            }
        }
    }
}

impl Roadmap {
    /// The obstacle graph of `world` with corners moved off by `margin`; `None` when `stop` asked
    /// to end first (polled every few hundred line-of-sight tests).
    pub fn build(world: &World, margin: f64, stop: impl FnMut() -> bool) -> Option<Self> {
        let circles: Vec<(DVec2, f64)> = world
            .obstacles()
            .iter()
            .filter_map(|o| match o {
                Obstacle::Circle(c) => Some((c.center, c.radius + margin)),
                _ => None,
            })
            .collect();
        let mut b = Builder {
            world,
            nodes: Vec::new(),
            out: Vec::new(),
            checks: 0,
            stop,
            stopped: false,
            looks: None,
        };
        for node in world.obstacles().iter().flat_map(|o| corners(o, margin)) {
            if world.point_free(node.at) {
                b.add(node);
            }
        }
        let corners: Vec<usize> = (0..b.nodes.len()).collect();
        for (i, &u) in corners.iter().enumerate() {
            for &w in &corners[i + 1..] {
                let (p, q) = (b.nodes[u], b.nodes[w]);
                let d = q.at - p.at;
                if p.tangent_along(d) && q.tangent_along(d) && b.sees(p.at, q.at) {
                    b.join(u, w);
                }
            }
        }
        for &u in &corners {
            b.tangents_to_disks(&circles, u);
        }
        for i in 0..circles.len() {
            for j in i + 1..circles.len() {
                for (pi, pj) in bitangents(circles[i], circles[j]) {
                    if !b.sees(pi, pj) {
                        continue;
                    }
                    if let (Some(ni), Some(nj)) = (
                        b.tangent_point(&circles, i, pi),
                        b.tangent_point(&circles, j, pj),
                    ) {
                        b.join(ni, nj);
                    }
                }
            }
        }
        b.arcs(&circles, None);
        (!b.stopped).then_some(Self {
            margin,
            circles,
            nodes: b.nodes,
            out: b.out,
            corners,
            checks: b.checks,
        })
    }

    /// The margin it was built with.
    pub fn margin(&self) -> f64 {
        self.margin
    }

    /// Nodes in the obstacle graph.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Directed edges in the obstacle graph.
    pub fn edge_count(&self) -> usize {
        self.out.iter().map(Vec::len).sum()
    }

    /// Line-of-sight and arc tests the build made.
    pub fn checks(&self) -> u64 {
        self.checks
    }

    /// Where each node of the obstacle graph is, by index.
    pub fn node_positions(&self) -> impl Iterator<Item = DVec2> + '_ {
        self.nodes.iter().map(|n| n.at)
    }

    /// The obstacle graph's directed edges: from, to and, for one round a disk, its arc.
    pub fn directed_edges(&self) -> impl Iterator<Item = (usize, usize, Option<Arc>)> + '_ {
        self.out.iter().enumerate().flat_map(move |(from, edges)| {
            edges.iter().map(move |e| {
                let arc = e
                    .sweep
                    .zip(self.nodes[from].circle)
                    .map(|(sweep, (k, angle))| {
                        let (center, radius) = self.circles[k];
                        Arc {
                            center,
                            radius,
                            start_angle: angle,
                            sweep,
                        }
                    });
                (from, e.to, arc)
            })
        })
    }

    /// The shortest path in `world` (the world the roadmap was built from) from `start` to
    /// within `tolerance` of `goal`. `watch` is asked whether to stop with the nodes expanded so
    /// far, and told the collision tests made when it is looking.
    pub fn query(
        &self,
        world: &World,
        start: DVec2,
        goal: DVec2,
        tolerance: f64,
        mut watch: impl Watch,
    ) -> Query {
        if !world.point_free(start) {
            return Query::NoPath(Effort::default());
        }
        let Overlay {
            nodes,
            out,
            start,
            mut checks,
            looks,
        } = self.overlay(world, start, goal, watch.looking());
        for look in looks {
            watch.look(look);
        }
        let edges_of = |v: usize| -> &[Edge] {
            if v < self.nodes.len() {
                &self.out[v]
            } else {
                &[]
            }
        };
        let extra = |v: usize| out.get(&v).map_or(&[][..], Vec::as_slice);
        let node = |v: usize| {
            if v < self.nodes.len() {
                self.nodes[v]
            } else {
                nodes[v - self.nodes.len()]
            }
        };
        let at = |v: usize| node(v).at;
        let total = self.nodes.len() + nodes.len();
        let target = total;
        let heuristic = |p: DVec2| ((p - goal).length() - tolerance).max(0.0);
        let mut cost = vec![f64::INFINITY; total + 1];
        let mut parent = vec![usize::MAX; total + 1];
        let mut sweep: Vec<Option<f64>> = vec![None; total + 1];
        let mut closed = vec![false; total + 1];
        let mut end = None;
        let mut queue = BinaryHeap::new();
        cost[start] = 0.0;
        queue.push(Entry {
            estimate: heuristic(at(start)),
            item: start,
        });
        let mut expanded = 0u64;
        while let Some(Entry { item: v, .. }) = queue.pop() {
            if closed[v] {
                continue;
            }
            closed[v] = true;
            if v == target {
                let (from, last) = end.expect("the target is reached only through an end point");
                let route = walk_back(&parent, from);
                let mut path = self.path(&node, &route, &sweep, last, cost[target]);
                (path.expanded, path.checks) = (expanded, checks);
                return Query::Found(path);
            }
            if watch.stop(Effort { expanded, checks }) {
                return Query::Stopped(Effort { expanded, checks });
            }
            expanded += 1;
            let here = at(v);
            checks += 1;
            let last = end_point(here, goal, tolerance);
            let free = last == here || world.segment_free(here, last);
            if watch.looking() {
                watch.look(Look::Segment {
                    from: here,
                    to: last,
                    free,
                });
            }
            if free {
                let through = cost[v] + (last - here).length();
                if through < cost[target] {
                    cost[target] = through;
                    end = Some((v, last));
                    queue.push(Entry {
                        estimate: through,
                        item: target,
                    });
                }
            }
            for e in edges_of(v).iter().chain(extra(v)) {
                let through = cost[v] + e.cost;
                if !closed[e.to] && through < cost[e.to] {
                    cost[e.to] = through;
                    parent[e.to] = v;
                    sweep[e.to] = e.sweep;
                    queue.push(Entry {
                        estimate: through + heuristic(at(e.to)),
                        item: e.to,
                    });
                }
            }
        }
        Query::NoPath(Effort { expanded, checks })
    }

    /// The path through `nodes`, then to `last`.
    fn path(
        &self,
        node: &impl Fn(usize) -> Node,
        nodes: &[usize],
        sweep: &[Option<f64>],
        last: DVec2,
        length: f64,
    ) -> ShortestPath {
        let mut points: Vec<DVec2> = nodes.iter().map(|&v| node(v).at).collect();
        let mut legs: Vec<Leg> = nodes[1..]
            .iter()
            .map(|&v| match (sweep[v], node(v).circle) {
                (Some(sweep), Some((k, _))) => {
                    let (center, radius) = self.circles[k];
                    Leg::Arc {
                        center,
                        radius,
                        sweep,
                    }
                }
                _ => Leg::Straight,
            })
            .collect();
        if last != *points.last().expect("a path has its start") {
            points.push(last);
            legs.push(Leg::Straight);
        }
        ShortestPath {
            length,
            points,
            legs,
            expanded: 0,
            checks: 0,
        }
    }

    /// The query's own nodes and edges: the start with its straight edges to corners and disks,
    /// the goal's tangent points on disks, and arcs joining them to the disks' other nodes.
    fn overlay(&self, world: &World, start: DVec2, goal: DVec2, looking: bool) -> Overlay {
        let base = self.nodes.len();
        let mut b = Builder {
            world,
            nodes: self.nodes.clone(),
            out: vec![Vec::new(); base],
            checks: 0,
            stop: || false,
            stopped: false,
            looks: looking.then(Vec::new),
        };
        let s = b.add(Node::point(start));
        for &c in &self.corners {
            let corner = self.nodes[c];
            if corner.tangent_along(corner.at - start) && b.sees(start, corner.at) {
                b.join(s, c);
            }
        }
        let mut fresh = b.tangents_to_disks(&self.circles, s);
        for (k, &(c, r)) in self.circles.iter().enumerate() {
            for t in tangents_from(goal, c, r).into_iter().flatten() {
                fresh.extend(b.tangent_point(&self.circles, k, t));
            }
        }
        b.arcs(&self.circles, Some(&fresh));
        let out = b
            .out
            .into_iter()
            .enumerate()
            .filter(|(_, edges)| !edges.is_empty())
            .collect();
        Overlay {
            nodes: b.nodes.split_off(base),
            out,
            start: s,
            checks: b.checks,
            looks: b.looks.unwrap_or_default(),
        }
    }
}

/// What a query adds to the roadmap: nodes numbered after its own, and edges out of any node.
struct Overlay {
    nodes: Vec<Node>,
    out: HashMap<usize, Vec<Edge>>,
    start: usize,
    checks: u64,
    looks: Vec<Look>,
}

/// Where a path at `p` may end: `p` itself inside the goal region, or else the point at the
/// tolerance from the goal on the way to it, if the leg there is free.
fn end_point(p: DVec2, goal: DVec2, tolerance: f64) -> DVec2 {
    let d = p - goal;
    let length = d.length();
    if length <= tolerance {
        return p;
    }
    // Rounding may put the point a hair beyond the tolerance; pull it in until it is inside.
    let mut shrink = 1e-12;
    loop {
        let q = goal + d * (tolerance * (1.0 - shrink) / length);
        if (q - goal).length() <= tolerance || shrink >= 1.0 {
            return q;
        }
        shrink *= 16.0;
    }
}

/// How many maps' roadmaps are kept.
const KEPT_ROADMAPS: usize = 8;

/// A roadmap with the map (bounds and obstacles) it was built for.
type KeptRoadmap = (Aabb, Vec<Obstacle>, Shared<Roadmap>);

/// Roadmaps built so far, by the map and margin they were built for: a planner or a harness
/// keeps one so that the trials and problems of one map share its roadmap.
/// Copies share their roadmaps.
#[derive(Clone, Default)]
pub struct RoadmapCache(Shared<Kept>);

/// What a cache and its copies share: the roadmaps kept, and how many were built.
#[derive(Default)]
struct Kept {
    roadmaps: Mutex<Vec<KeptRoadmap>>,
    built: std::sync::atomic::AtomicU64,
}

impl RoadmapCache {
    /// The process's one cache, which the `visibility` planner and the harness's optimum share,
    /// so a map's roadmap is built once for both.
    pub fn shared() -> Self {
        static SHARED: std::sync::OnceLock<RoadmapCache> = std::sync::OnceLock::new();
        SHARED.get_or_init(Self::default).clone()
    }

    /// The roadmap of `world` at `margin`, built now unless kept; `None` when `stop` ended the
    /// build.
    pub fn get(
        &self,
        world: &World,
        margin: f64,
        stop: impl FnMut() -> bool,
    ) -> Option<Shared<Roadmap>> {
        let same = |(bounds, obstacles, map): &KeptRoadmap| {
            bounds == world.bounds() && obstacles == world.obstacles() && map.margin() == margin
        };
        if let Some(kept) = self.lock().iter().find(|k| same(k)) {
            return Some(kept.2.clone());
        }
        let built = Shared::new(Roadmap::build(world, margin, stop)?);
        self.0
            .built
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let mut kept = self.lock();
        if kept.len() == KEPT_ROADMAPS {
            kept.remove(0);
        }
        kept.push((*world.bounds(), world.obstacles().to_vec(), built.clone()));
        Some(built)
    }

    /// How many roadmaps this cache (and its copies) built: a map found kept builds none.
    pub fn built(&self) -> u64 {
        self.0.built.load(std::sync::atomic::Ordering::Relaxed)
    }

    /// Whether `other` is this cache or a copy of it.
    pub fn same_as(&self, other: &Self) -> bool {
        Shared::ptr_eq(&self.0, &other.0)
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Vec<KeptRoadmap>> {
        self.0
            .roadmaps
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }
}

impl std::fmt::Debug for RoadmapCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "RoadmapCache({} kept)", self.lock().len())
    }
}

/// The length of the shortest path in `world` from `start` to within `tolerance` of `goal`, the
/// roadmap taken from (or added to) `cache`; `None` when no path exists.
pub fn optimal_length(
    cache: &RoadmapCache,
    world: &World,
    start: DVec2,
    goal: DVec2,
    tolerance: f64,
) -> Option<f64> {
    optimal_length_within(cache, world, (start, goal, tolerance), || false).flatten()
}

/// [`optimal_length`] of `(start, goal, tolerance)` until `stop` says so: `None` when it
/// stopped first (building the roadmap or searching it), else the optimum, `None` inside when
/// no path exists.
pub fn optimal_length_within(
    cache: &RoadmapCache,
    world: &World,
    (start, goal, tolerance): (DVec2, DVec2, f64),
    mut stop: impl FnMut() -> bool,
) -> Option<Option<f64>> {
    let roadmap = cache.get(world, DEFAULT_MARGIN, &mut stop)?;
    match roadmap.query(world, start, goal, tolerance, |_: Effort| stop()) {
        Query::Found(path) => Some(Some(path.length)),
        Query::NoPath(_) => Some(None),
        Query::Stopped(_) => None,
    }
}
