//! The tree the steered planners grow: states joined to their parents by steering curves, with an
//! exact nearest-vertex query under the steering's distance.
//!
//! Design choice: the Dubins distance is not symmetric, so "nearest" always means the vertex
//! from which the vehicle drives the shortest way *to* the query, D(v → q), the direction a tree
//! rooted at the start grows. A tree rooted at the goal grows in the goal's mirror frame (every
//! state faces the other way), where driving forward is driving the real vehicle backward; its
//! curves are reversed when the path is assembled ([`Curve::reversed`]). Both frames use the same
//! query.
//!
//! The nearest vertex is exact, not a Euclidean approximation: D(v → q) is never less than the
//! straight distance |v − q|, so after one Euclidean-nearest candidate sets a bound, only the
//! vertices within that bound's Euclidean disk can beat it, and they are all checked (ties to the
//! earlier vertex). With straight steering the Euclidean nearest is the answer.

use crate::tree::{INITIAL_CAPACITY, with_root};
use planner_core::{
    Aabb, Curve, DVec2, Edge, EdgeKind, Event, Graph, PointGrid, Pose, Probe, State, Steering,
    SteeringCurve,
};

/// A tree of states; vertex 0 is the root.
pub(crate) struct SteeredTree<S: Steering> {
    steering: S,
    /// Each vertex's state, prepared for distance queries.
    prepared: Vec<S::Prepared>,
    parents: Vec<u32>,
    /// The curve from each vertex's parent to it (the root's is empty), kept only when paths
    /// carry curves ([`Steering::NEEDS_HEADINGS`]): a polyline needs none.
    curves: Vec<S::Curve>,
    grid: PointGrid,
    /// How a trace numbers vertex `v`: `offset + stride · v` (RRT-Connect interleaves its two
    /// trees' vertices).
    trace_ids: (u32, u32),
}

impl<S: Steering> SteeredTree<S> {
    /// A tree of `root` alone; its heading is taken in [0, 2π), as every curve's end is.
    pub(crate) fn new(root: State, steering: S, bounds: &Aabb) -> Self {
        let root = root.wrapped();
        let mut grid = PointGrid::with_capacity(bounds, INITIAL_CAPACITY);
        grid.insert(root.position);
        Self {
            prepared: with_root(steering.prepare(root), INITIAL_CAPACITY),
            curves: if S::NEEDS_HEADINGS {
                with_root(steering.connect(root, root), INITIAL_CAPACITY)
            } else {
                Vec::new()
            },
            steering,
            parents: with_root(0, INITIAL_CAPACITY),
            grid,
            trace_ids: (0, 1),
        }
    }

    /// The same tree numbering its vertices `offset + stride · v` in traces.
    pub(crate) fn numbered(self, offset: u32, stride: u32) -> Self {
        Self {
            trace_ids: (offset, stride),
            ..self
        }
    }

    /// Vertex `v`'s number in traces.
    pub(crate) fn trace_id(&self, v: u32) -> u32 {
        self.trace_ids.0 + self.trace_ids.1 * v
    }

    /// Records the root in `probe`'s trace.
    pub(crate) fn record_root(&self, probe: &Probe) {
        probe.vertex(self.trace_id(0), self.state(0).position);
    }

    /// [`Self::add`], recording the vertex and the edge from its parent in `probe`'s trace.
    pub(crate) fn add_recorded(&mut self, curve: S::Curve, parent: u32, probe: &Probe) -> u32 {
        let v = self.add(curve, parent);
        probe.vertex(self.trace_id(v), self.state(v).position);
        let (from, to) = (self.trace_id(parent), self.trace_id(v));
        if S::NEEDS_HEADINGS {
            probe.curved_edge(from, to, EdgeKind::Connection, || curve.to_curve());
        } else {
            probe.edge(from, to, EdgeKind::Connection);
        }
        v
    }

    pub(crate) fn len(&self) -> usize {
        self.prepared.len()
    }

    /// Vertices the tree has room for before its storage grows.
    pub(crate) fn capacity(&self) -> usize {
        self.prepared.capacity()
    }

    /// Vertex `v`'s state.
    pub(crate) fn state(&self, v: u32) -> State {
        S::state_of(&self.prepared[v as usize])
    }

    /// Adds the end of `curve`, driven from vertex `parent`.
    pub(crate) fn add(&mut self, curve: S::Curve, parent: u32) -> u32 {
        let prepared = self.steering.end(&curve);
        self.grid.insert(S::state_of(&prepared).position);
        self.prepared.push(prepared);
        self.parents.push(parent);
        if S::NEEDS_HEADINGS {
            self.curves.push(curve);
        }
        self.prepared.len() as u32 - 1
    }

    /// The vertex the steering reaches `to` from soonest.
    #[cfg(test)]
    pub(crate) fn nearest(&mut self, to: State) -> u32 {
        let to_prepared = self.steering.prepare(to);
        self.nearest_prepared(to.position, &to_prepared)
    }

    /// The vertex the steering reaches the prepared state `to`, at `position`, from soonest.
    fn nearest_prepared(&mut self, position: DVec2, to: &S::Prepared) -> u32 {
        let (first, _) = self.grid.nearest(position).expect("the tree has its root");
        if S::EUCLIDEAN {
            return first;
        }
        let Self {
            steering,
            prepared,
            grid,
            ..
        } = self;
        let distance = |i: u32| steering.prepared_distance(&prepared[i as usize], to);
        let mut best = (distance(first), first);
        grid.within(position, best.0, |i, _| {
            let d = distance(i);
            if d < best.0 || (d == best.0 && i < best.1) {
                best = (d, i);
            }
        });
        best.1
    }

    /// The nearest vertex to `to` and the steering's curve from it to `to`.
    pub(crate) fn curve_from_nearest(&mut self, to: State) -> (u32, S::Curve) {
        let to_prepared = self.steering.prepare(to);
        let near = self.nearest_prepared(to.position, &to_prepared);
        (near, self.curve_to(near, &to_prepared))
    }

    /// The steering's curve from vertex `v` to the prepared state `to`.
    fn curve_to(&self, v: u32, to: &S::Prepared) -> S::Curve {
        self.steering
            .prepared_connect(&self.prepared[v as usize], to)
    }

    /// [`Self::curve_from_nearest`], with a clearance: every other vertex is at least that far
    /// (Euclidean) from `to`. For straight steering it is the grid's
    /// ([`PointGrid::nearest_with_clearance`]: the runner-up's distance in a small tree); for
    /// others it is 0, a bound that says nothing (their nearest is not the Euclidean one).
    pub(crate) fn curve_from_nearest_with_clearance(&mut self, to: State) -> (u32, S::Curve, f64) {
        if !S::EUCLIDEAN {
            let (near, curve) = self.curve_from_nearest(to);
            return (near, curve, 0.0);
        }
        let (near, _, clearance) = self
            .grid
            .nearest_with_clearance(to.position)
            .expect("the tree has its root");
        (
            near,
            self.curve_to(near, &self.steering.prepare(to)),
            clearance,
        )
    }

    /// Grows toward `target` by at most `step` along the steering curve from the nearest vertex,
    /// if that piece is free: `Some((vertex, reached))`, where `reached` says the new vertex is
    /// `target` itself (to rounding). One collision check, counted and recorded in `probe`.
    pub(crate) fn extend(
        &mut self,
        probe: &mut Probe,
        target: State,
        step: f64,
    ) -> Option<(u32, bool)> {
        let (near, curve) = self.curve_from_nearest(target);
        let reached = curve.length() <= step;
        let piece = if reached {
            curve
        } else {
            curve.truncated(step)
        };
        probe
            .curve_free(&piece)
            .then(|| (self.add_recorded(piece, near, probe), reached))
    }

    /// The vertices from the root to `v`.
    pub(crate) fn chain(&self, v: u32) -> Vec<u32> {
        // Room for the longest chain the tree can hold, so it is allocated once, in one pass.
        let mut chain = Vec::with_capacity(self.len());
        chain.push(v);
        let mut at = v;
        while at != 0 {
            at = self.parents[at as usize];
            chain.push(at);
        }
        chain.reverse();
        chain
    }

    /// The vertices within Euclidean distance `r` of `p`, in `out` (cleared first), by index.
    #[cfg(test)]
    pub(crate) fn within(&mut self, p: planner_core::DVec2, r: f64, out: &mut Vec<u32>) {
        out.clear();
        self.grid.within(p, r, |i, _| out.push(i));
        out.sort_unstable();
    }

    /// [`Self::within`], knowing from a nearest query at `q` that every vertex but `nearest` lies
    /// at least `clearance` from `q`: when the disk lies inside that clearance, only `nearest`
    /// can be in it, and the grid is not searched; otherwise that query's distances pick the
    /// candidates ([`PointGrid::within_after_nearest`]).
    #[inline]
    pub(crate) fn within_beside_nearest(
        &mut self,
        p: DVec2,
        r: f64,
        (q, nearest, clearance): (DVec2, u32, f64),
        out: &mut Vec<u32>,
    ) {
        out.clear();
        if !only_nearest_can_be_within(p, r, q, clearance) {
            self.grid.within_after_nearest(q, p, r, |i, _| out.push(i));
            return out.sort_unstable();
        }
        // The grid's own test, so the answer is the one `within` gives.
        if (self.grid.points()[nearest as usize] - p).length_squared() <= r * r {
            out.push(nearest);
        }
    }

    /// Makes `parent` the parent of `v`, reached by `curve` (which must end at `v`'s state),
    /// recording the rewire in `probe`'s trace.
    pub(crate) fn reparent(&mut self, v: u32, parent: u32, curve: S::Curve, probe: &Probe) {
        probe.emit(|| Event::Rewire {
            vertex: self.trace_id(v),
            old: self.trace_id(self.parents[v as usize]),
            new: self.trace_id(parent),
            curve: S::NEEDS_HEADINGS.then(|| {
                let points = planner_core::trace::curve_points(&curve.to_curve());
                points.into_iter().map(planner_core::trace::xy).collect()
            }),
        });
        self.parents[v as usize] = parent;
        if S::NEEDS_HEADINGS {
            self.curves[v as usize] = curve;
        }
    }

    /// Vertex `v`'s state, prepared for the steering.
    pub(crate) fn prepared(&self, v: u32) -> &S::Prepared {
        &self.prepared[v as usize]
    }

    /// The parent of vertex `v` (the root is its own).
    pub(crate) fn parent(&self, v: u32) -> u32 {
        self.parents[v as usize]
    }

    /// The curve into vertex `v` from its parent (kept only when paths carry curves).
    pub(crate) fn curve_into(&self, v: u32) -> &S::Curve {
        debug_assert!(S::NEEDS_HEADINGS, "a polyline tree keeps no curves");
        &self.curves[v as usize]
    }
}

/// Whether the disk of radius `r` around `p` lies inside the clearance around `q` (a vertex at
/// least `clearance` from `q` is at least `clearance − |q − p|` from `p`, by the triangle
/// inequality), with a relative margin of 10⁻¹²: the computed distances err by a few ulps
/// (about 10⁻¹⁶ relatively), so a vertex this excludes is one the grid's own test of
/// `|v − p|² ≤ r²` excludes too.
fn only_nearest_can_be_within(p: DVec2, r: f64, q: DVec2, clearance: f64) -> bool {
    // |q − p| < room, compared squared: no square root on the way to the branch.
    let room = clearance * (1.0 - 1e-12) - r;
    room > 0.0 && (q - p).length_squared() < room * room
}

/// The path through the states of the start tree's chain to `v` as poses (with headings only when
/// the steering uses them) and the curves joining them (none for straight steering, whose path is
/// the polyline through its poses).
pub(crate) fn forward_path<S: Steering>(tree: &SteeredTree<S>, v: u32) -> (Vec<Pose>, Vec<Curve>) {
    let chain = tree.chain(v);
    let poses = chain.iter().map(|&i| pose_of::<S>(tree.state(i))).collect();
    let curves = if S::NEEDS_HEADINGS {
        chain[1..]
            .iter()
            .map(|&i| tree.curve_into(i).to_curve())
            .collect()
    } else {
        Vec::new()
    };
    (poses, curves)
}

/// Trees as one graph for figures (positions joined straight, parent to child).
pub(crate) fn graph_of<S: Steering>(trees: &[SteeredTree<S>]) -> Graph {
    let mut graph = Graph::default();
    for tree in trees {
        let offset = graph.vertices.len() as u32;
        for v in 0..tree.len() {
            graph.vertices.push(tree.state(v as u32).position);
            if v > 0 {
                graph.edges.push(Edge {
                    from: offset + tree.parent(v as u32),
                    to: offset + v as u32,
                    kind: EdgeKind::Connection,
                });
            }
        }
    }
    graph
}

/// A state as the pose a path reports: with its heading only when the steering uses headings.
pub(crate) fn pose_of<S: Steering>(state: State) -> Pose {
    if S::NEEDS_HEADINGS {
        state.pose()
    } else {
        Pose::point(state.position)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use planner_core::sampling::{uniform, uniform_point};
    use planner_core::seed::trial_rng;
    use planner_core::steer::random_state;
    use planner_core::{Dubins, Problem, Straight};
    use scenario::Scenario;

    /// The pruned search returns exactly the brute-force nearest under the Dubins distance
    /// (ties to the earlier vertex), on trees small (plain scans) and large (the grid).
    #[test]
    fn nearest_is_exact_under_the_dubins_distance() {
        let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../scenarios/forest-12-dubins.toml");
        let problem = Problem::new(&Scenario::load(&file).unwrap().problem);
        let steering = Dubins { radius: 1.0 };
        let mut rng = trial_rng(3);
        let root = random_state::<Dubins>(&mut rng, &problem);
        let mut tree = SteeredTree::new(root, steering, problem.world.bounds());
        for n in 1..700u32 {
            let q = random_state::<Dubins>(&mut rng, &problem);
            if n % 7 == 0 {
                let brute = (0..tree.len() as u32)
                    .map(|i| (steering.distance(tree.state(i), q), i))
                    .fold(
                        (f64::INFINITY, u32::MAX),
                        |b, c| if c.0 < b.0 { c } else { b },
                    );
                assert_eq!(tree.nearest(q), brute.1, "n {n}");
            }
            let parent = n / 2;
            let curve = Curve::segment(tree.state(parent).position, q.position);
            tree.add(curve, parent);
            assert!(tree.state(n).position.distance(q.position) < 1e-9);
        }
    }

    /// Knowing the nearest vertex and its clearance, the radius query gives what the
    /// grid gives, on RRT*'s queries (a disk at most `r` beyond the nearest vertex, toward the
    /// query point) and on disks anywhere near the query, in trees small (the runner-up's
    /// clearance) and large (the nearest's); and in a small tree it skips the grid for most of
    /// the former.
    #[test]
    fn radius_query_beside_the_nearest_is_the_grids() {
        let bounds = Aabb::new(DVec2::ZERO, DVec2::splat(100.0));
        let mut rng = trial_rng(5);
        let root = State::of(Pose::point(uniform_point(&mut rng, &bounds)));
        let mut tree = SteeredTree::new(root, Straight, &bounds);
        let (mut fast, mut grid) = (Vec::new(), Vec::new());
        let (mut queries, mut small_toward, mut skipped) = (0, 0, 0);
        for _ in 0..600 {
            // Within the grid's scan limit, where the clearance is the runner-up's.
            let small = tree.len() <= 256;
            let q = uniform_point(&mut rng, &bounds);
            let (nearest, curve, clearance) =
                tree.curve_from_nearest_with_clearance(State::of(Pose::point(q)));
            let r = uniform(&mut rng, 0.5, 8.0);
            let toward = tree.state(nearest).position.move_towards(q, r);
            let anywhere =
                q + DVec2::new(uniform(&mut rng, -1.0, 1.0), uniform(&mut rng, -1.0, 1.0)) * r;
            if small {
                small_toward += 1;
                skipped += usize::from(only_nearest_can_be_within(toward, r, q, clearance));
            }
            for p in [toward, anywhere] {
                queries += 1;
                tree.within_beside_nearest(p, r, (q, nearest, clearance), &mut fast);
                tree.within(p, r, &mut grid);
                assert_eq!(fast, grid, "query {queries}");
            }
            tree.add(curve, nearest);
        }
        assert!(
            skipped * 2 > small_toward,
            "skipped {skipped} of {small_toward}"
        );
    }
}
