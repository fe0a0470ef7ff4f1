//! `rrt-star` and `rrt-star-dubins`: RRT* (Karaman and Frazzoli 2011), generic over the steering.
//!
//! Each iteration grows the tree as RRT does (a draw, the goal with probability `goal_bias`; the
//! nearest vertex; at most `step` along the steering curve; an exact check), then:
//! - **chooses the parent**: among the vertices whose steering distance to the new state is
//!   within the radius r, the one giving the cheapest cost-to-come through a free curve;
//! - **rewires**: every such vertex that the new one reaches more cheaply (by a free curve of
//!   length at most r, driving *from* the new vertex, since the Dubins distance is not symmetric)
//!   takes the new vertex as its parent, and its subtree's costs drop with it.
//!
//! r = γ √(ln n / n) with γ = `rewire_factor` · √(3 μ / π), Karaman and Frazzoli's bound for the
//! plane (2011, Theorem 38; `rewire_factor` 1.1 as in OMPL), μ the free area
//! ([`planner_core::World::free_area`]); no step caps it. A step of `"auto"` is
//! [`crate::STEP_SHARE`] of the map's longest side. Candidate
//! vertices come from a Euclidean query of radius r (the steering distance is never shorter).
//! With straight steering the nearest query also bounds every other vertex's distance from the
//! sample (in a small tree, by the runner-up's), and when the disk around the new vertex lies
//! inside that bound, the nearest vertex is the only candidate and the radius query is skipped:
//! most iterations, since a new vertex cut short at `step` lies on the way from the nearest
//! vertex to the sample. Otherwise the nearest query's distances pick the radius query's
//! candidates.
//!
//! A vertex joins the goal when its free curve to the goal is at most `step` long (or, for a
//! point robot, when it lies within the goal tolerance). The best solution is tracked as costs
//! fall, and every improvement is recorded in [`Outcome::cost_trace`] with its iteration. The run
//! ends at the first solution when `stop_at_first` is set, else when `max_iterations` pass or the
//! trial's time limit does: with a solution that is `solved` (RRT* is an anytime planner), without
//! one a failure. Asymptotically optimal; every piece is checked exactly.

use std::f64::consts::PI;
use std::marker::PhantomData;

use planner_core::sampling::{chance, uniform};
use planner_core::steer::{self, random_state, steering_for};
use planner_core::{
    Budget, ChaCha8Rng, Curve, Failure, Improvement, Outcome, ParamError, PlanOptions, Planner,
    PlannerConfig, Probe, Problem, State, Steering, SteeringCurve, Step,
};
use serde::{Deserialize, Serialize};

use crate::costs::{Costs, NONE};
use crate::informed::Ellipse;
use crate::steered::{SteeredTree, forward_path, graph_of, pose_of};
use crate::tree::with_root;

/// How RRT* draws its samples.
pub trait Sampling: Send + Sync + 'static {
    /// Whether, once a solution exists, samples come from its informed ellipse
    /// ([`crate::informed`]) instead of the whole map.
    const INFORMED: bool;
}

/// Samples uniform over the map: RRT*.
pub struct Uniform;

impl Sampling for Uniform {
    const INFORMED: bool = false;
}

/// Samples from the informed ellipse once a solution exists: Informed RRT* (Gammell,
/// Srinivasa and Barfoot 2014).
pub struct Informed;

impl Sampling for Informed {
    const INFORMED: bool = true;
}

/// Informed RRT*: RRT* whose samples after its first solution can only improve it.
pub type InformedRrtStar<S> = RrtStar<S, Informed>;

/// Parameters of `rrt-star`, `rrt-star-dubins`, `informed-rrt-star` and
/// `informed-rrt-star-dubins`.
#[derive(Serialize, Deserialize)]
#[serde(default, deny_unknown_fields, bound = "")]
pub struct RrtStar<S, M = Uniform> {
    /// Largest extension along the steering curve (`"auto"`, as `rrt`).
    pub step: Step,
    /// Probability of drawing the goal (0.05, as OMPL).
    pub goal_bias: f64,
    /// Iterations before the run ends (5000).
    pub max_iterations: u64,
    /// Multiplier of the theoretical radius constant γ (1.1, as OMPL).
    pub rewire_factor: f64,
    /// End at the first solution instead of improving it (false).
    pub stop_at_first: bool,
    #[serde(skip)]
    steering: PhantomData<fn() -> (S, M)>,
}

impl<S, M> Default for RrtStar<S, M> {
    fn default() -> Self {
        Self {
            step: Step::Auto,
            goal_bias: 0.05,
            max_iterations: 5000,
            rewire_factor: 1.1,
            stop_at_first: false,
            steering: PhantomData,
        }
    }
}

impl<S: Steering, M: Sampling> PlannerConfig for RrtStar<S, M> {
    fn check(&self) -> Result<(), ParamError> {
        self.step.check("step")?;
        ParamError::within("goal_bias", self.goal_bias, 0.0, 1.0)?;
        ParamError::at_least_one("max_iterations", self.max_iterations)?;
        ParamError::positive("rewire_factor", self.rewire_factor)
    }

    fn supports(problem: &Problem) -> Result<(), &'static str> {
        S::for_problem(problem).map(|_| ())
    }
}

/// The rewiring radius r(n) = γ √(ln n / n) of a tree of n vertices (n ≥ 2), with
/// γ = `rewire_factor` · (2 (1 + 1/d) μ / ζ_d)^(1/d) for the plane (d = 2, ζ_2 = π): the bound of
/// Karaman and Frazzoli (2011, Theorem 38), μ the free area, as OMPL computes it. No step caps it,
/// so the neighbourhood does not depend on how far one extension goes.
struct RewireRadius {
    gamma: f64,
}

impl RewireRadius {
    fn new(rewire_factor: f64, free_area: f64) -> Self {
        Self {
            gamma: rewire_factor * (3.0 * free_area / PI).sqrt(),
        }
    }

    #[inline]
    fn at(&self, n: f64) -> f64 {
        self.gamma * (n.ln() / n).sqrt()
    }
}

/// The cheapest way to the goal so far, kept as it changes: costs only fall, so comparing each
/// new goal connection and each lowered cost with it keeps it the minimum over every vertex that
/// reaches the goal without scanning them (thousands, when the step is long).
#[derive(Clone, Copy)]
struct Best {
    /// Cost-to-come plus the curve on to the goal (infinite while there is none).
    cost: f64,
    vertex: u32,
}

impl Best {
    const NONE: Self = Self {
        cost: f64::INFINITY,
        vertex: NONE,
    };

    /// Takes `vertex` at `cost` when cheaper, ties to the earlier vertex.
    #[inline]
    fn offer(&mut self, vertex: u32, cost: f64) {
        if cost < self.cost || (cost == self.cost && vertex < self.vertex) {
            *self = Self { cost, vertex };
        }
    }
}

/// The tree as RRT* grows it: its vertices with their costs-to-come, the goal's connections, and
/// the scratch lists one iteration reuses.
struct Growth<S: Steering> {
    steering: S,
    tree: SteeredTree<S>,
    costs: Costs,
    /// Vertices that reach the goal, with the curve that does it (none: within tolerance).
    at_goal: Vec<(u32, Option<S::Curve>)>,
    /// Per vertex, the length of its curve on to the goal (0 within tolerance, infinite when
    /// it does not reach the goal).
    goal_tail: Vec<f64>,
    best: Best,
    near: Vec<u32>,
    candidates: Vec<(f64, u32)>,
}

impl<S: Steering> Growth<S> {
    /// Adds the state at the end of `piece` (a free curve from `nearest`, found for `sample` at
    /// `clearance`) with the cheapest free parent among its neighbours within `radius`: cheapest
    /// cost-to-come first, the first free one wins; lengths come from distances, and a curve is
    /// built only for a candidate that is checked. Returns the vertex and its cost-to-come.
    #[inline]
    fn add_with_cheapest_parent(
        &mut self,
        (sample, nearest, clearance): (State, u32, f64),
        piece: S::Curve,
        new: &S::Prepared,
        radius: f64,
        probe: &mut Probe,
    ) -> (u32, u32, f64) {
        self.near.clear();
        self.tree.within_beside_nearest(
            S::state_of(new).position,
            radius,
            (sample.position, nearest, clearance),
            &mut self.near,
        );
        self.candidates.clear();
        self.candidates
            .push((self.costs.cost[nearest as usize] + piece.length(), nearest));
        for &u in &self.near {
            if u == nearest {
                continue;
            }
            let length = self.steering.prepared_distance(self.tree.prepared(u), new);
            if length <= radius {
                self.candidates
                    .push((self.costs.cost[u as usize] + length, u));
            }
        }
        self.candidates
            .sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let mut chosen = None;
        for &(cost, u) in &self.candidates {
            if u == nearest {
                chosen = Some((cost, u, piece));
                break;
            }
            let c = self.steering.prepared_connect(self.tree.prepared(u), new);
            if probe.curve_free(&c) {
                chosen = Some((cost, u, c));
                break;
            }
        }
        let (cost, parent, into) = chosen.expect("the nearest vertex's piece is free");
        let v = self.tree.add_recorded(into, parent, probe);
        self.costs.push(parent, cost);
        self.goal_tail.push(f64::INFINITY);
        (v, parent, cost)
    }

    /// Rewires the neighbours that the new vertex `v` (of cost-to-come `cost`, child of
    /// `parent`) reaches more cheaply by a free curve within `radius`.
    #[inline]
    fn rewire(
        &mut self,
        (v, parent, cost): (u32, u32, f64),
        new: &S::Prepared,
        radius: f64,
        probe: &mut Probe,
    ) {
        for &u in &self.near {
            if u == parent {
                continue;
            }
            let length = self.steering.prepared_distance(new, self.tree.prepared(u));
            let through = cost + length;
            if length <= radius && through < self.costs.cost[u as usize] {
                let c = self.steering.prepared_connect(new, self.tree.prepared(u));
                if probe.curve_free(&c) {
                    let old = self.tree.parent(u);
                    self.tree.reparent(u, v, c, probe);
                    let (tails, best) = (&self.goal_tail, &mut self.best);
                    self.costs.reparent((u, old, v), through, |w, cost| {
                        best.offer(w, cost + tails[w as usize]);
                    });
                }
            }
        }
    }

    /// One RRT* extension toward `sample`: at most `step` from the nearest vertex, checked; the
    /// new vertex with its cheapest free parent; its neighbours rewired through it. Returns the
    /// vertex (with its parent and cost-to-come) and its prepared state, or `None` when the
    /// extension collides or the sample is a vertex already.
    #[inline]
    fn grow(
        &mut self,
        sample: State,
        step: f64,
        rewire_radius: &RewireRadius,
        probe: &mut Probe,
    ) -> Option<((u32, u32, f64), S::Prepared)> {
        let (nearest, curve, clearance) = self.tree.curve_from_nearest_with_clearance(sample);
        if curve.length() == 0.0 {
            // The sample is a vertex already (the goal, drawn again): a copy of it would add
            // nothing but a neighbour to every later query near it.
            return None;
        }
        let piece = if curve.length() <= step {
            curve
        } else {
            curve.truncated(step)
        };
        if !probe.curve_free(&piece) {
            return None;
        }
        let new = self.steering.end(&piece);
        let radius = rewire_radius.at(self.tree.len() as f64 + 1.0);
        let added =
            self.add_with_cheapest_parent((sample, nearest, clearance), piece, &new, radius, probe);
        self.rewire(added, &new, radius, probe);
        Some((added, new))
    }

    /// The cost of the best solution so far.
    #[inline]
    fn best_cost(&self) -> Option<f64> {
        self.best.cost.is_finite().then_some(self.best.cost)
    }

    /// Records that `v` reaches the goal, by `curve` (none: within tolerance).
    fn reach_goal(&mut self, v: u32, curve: Option<S::Curve>) {
        let tail = curve.map_or(0.0, |c| c.length());
        self.goal_tail[v as usize] = tail;
        self.at_goal.push((v, curve));
        self.best.offer(v, self.costs.cost[v as usize] + tail);
    }

    /// Joins `v` to the goal when its curve there is at most `step` long and free.
    #[inline]
    fn join_goal(
        &mut self,
        v: u32,
        new: &S::Prepared,
        goal: &S::Prepared,
        step: f64,
        probe: &mut Probe,
    ) {
        if self.steering.prepared_distance(new, goal) <= step {
            let to_goal = self.steering.prepared_connect(new, goal);
            if probe.curve_free(&to_goal) {
                self.reach_goal(v, Some(to_goal));
            }
        }
    }

    /// The best solution as a route, or the reason there is none.
    fn route(
        &self,
        goal: State,
        ended: Option<Failure>,
    ) -> Result<(Vec<planner_core::Pose>, Vec<Curve>), Failure> {
        if self.best_cost().is_none() {
            return Err(ended.unwrap_or(Failure::Budget));
        }
        let v = self.best.vertex;
        let last = self
            .at_goal
            .iter()
            .find(|(u, _)| *u == v)
            .and_then(|(_, curve)| *curve);
        let (mut path, mut curves) = forward_path(&self.tree, v);
        if let Some(last) = last {
            path.push(pose_of::<S>(goal));
            if S::NEEDS_HEADINGS {
                curves.push(last.to_curve());
            }
        }
        Ok((path, curves))
    }
}

/// A uniform state whose position lies in the informed ellipse of paths no longer than `cost`
/// into the goal region (its tolerance added, so the set holds every such path), with a
/// uniform heading for a steering that needs one.
fn informed_state<S: Steering>(rng: &mut ChaCha8Rng, problem: &Problem, cost: f64) -> State {
    let (start, goal) = (problem.start.position, problem.goal.position);
    let ellipse = Ellipse::new(start, goal, cost + problem.goal_tolerance);
    let position = ellipse.sample(rng, problem.world.bounds());
    let heading = if S::NEEDS_HEADINGS {
        uniform(rng, 0.0, std::f64::consts::TAU)
    } else {
        0.0
    };
    State { position, heading }
}

impl<S: Steering, M: Sampling> Planner for RrtStar<S, M> {
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let steering: S = match steering_for(problem) {
            Ok(s) => s,
            Err(failed) => return *failed,
        };
        let world = &problem.world;
        let step = self.step.on(world, crate::STEP_SHARE);
        let (start, goal) = (State::of(problem.start), State::of(problem.goal));
        let mut budget = Budget::iterations(self.max_iterations, options).recording_progress();
        let mut probe = Probe::new(world, options.trace.as_ref());
        let tree = SteeredTree::new(start, steering.clone(), world.bounds());
        tree.record_root(&probe);
        let rewire_radius = RewireRadius::new(self.rewire_factor, world.free_area());
        let reaches = |s: State| steer::at_goal(&steering, problem, s);
        let goal_prepared = steering.prepare(goal);
        let mut g = Growth {
            costs: Costs::new(tree.capacity()),
            at_goal: Vec::new(),
            goal_tail: with_root(f64::INFINITY, tree.capacity()),
            best: Best::NONE,
            steering: steering.clone(),
            tree,
            near: Vec::new(),
            candidates: Vec::new(),
        };
        if reaches(start) {
            g.reach_goal(0, None);
        }
        let mut trace: Vec<Improvement> = Vec::new();
        let mut best_cost = f64::INFINITY;

        let ended = loop {
            if let Some(cost) = g.best_cost()
                && cost < best_cost
            {
                best_cost = cost;
                trace.push(budget.progress(&probe.counters, cost));
                if probe.tracing()
                    && let Ok((path, curves)) = g.route(goal, None)
                {
                    probe.found(&path, &curves);
                }
            }
            if best_cost.is_finite() && (self.stop_at_first || g.goal_tail[0] == 0.0) {
                break None;
            }
            if let Some(reason) = budget.exhausted(&probe.counters) {
                break Some(reason);
            }
            probe.counters.iterations += 1;
            let sample = if chance(rng, self.goal_bias) {
                goal
            } else if M::INFORMED && best_cost.is_finite() {
                informed_state::<S>(rng, problem, best_cost)
            } else {
                random_state::<S>(rng, problem)
            };
            probe.sample(sample.position);
            let Some((added, new_prepared)) = g.grow(sample, step, &rewire_radius, &mut probe)
            else {
                continue;
            };
            let new = S::state_of(&new_prepared);
            if reaches(new) {
                g.reach_goal(added.0, None);
            } else {
                g.join_goal(added.0, &new_prepared, &goal_prepared, step, &mut probe);
            }
        };

        let mut counters = probe.counters;
        counters.vertices = g.tree.len() as u64;
        counters.edges = g.tree.len() as u64 - 1;
        let graph = options
            .record_graph
            .then(|| graph_of(std::slice::from_ref(&g.tree)));
        Outcome::of(g.route(goal, ended), counters)
            .with_graph(graph)
            .with_cost_trace(trace)
            .with_limit(budget.reached())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On 100 units² of free space with factor 1: γ² = 300 / π, and at n = 100,
    /// r = √(300 / π · ln 100 / 100) = 2.09704 (by hand); the factor scales it.
    #[test]
    fn rewire_radius_follows_the_free_area() {
        let radius = RewireRadius::new(1.0, 100.0);
        assert!(
            (radius.at(100.0) - 2.09704).abs() < 1e-5,
            "{}",
            radius.at(100.0)
        );
        let wider = RewireRadius::new(1.1, 100.0);
        assert!((wider.at(100.0) - 1.1 * radius.at(100.0)).abs() < 1e-12);
        let quarter = RewireRadius::new(1.0, 25.0);
        assert!((quarter.at(100.0) - radius.at(100.0) / 2.0).abs() < 1e-12);
    }
}
