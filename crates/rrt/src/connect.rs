//! `rrt-connect` and `rrt-connect-dubins`: RRT-Connect (Kuffner and LaValle 2000), generic over
//! the steering.
//!
//! Two trees grow, one from the start and one from the goal (in the goal's mirror frame, see
//! [`crate::steered`]). Each iteration draws a uniform random state, extends one tree toward it
//! by at most `step` along the steering curve from its nearest vertex, and, when that succeeds,
//! drives the other tree toward the new vertex step after step until it reaches it (solved) or is
//! blocked; then the trees swap roles. Every piece is checked exactly (segments and arcs), so the
//! first connection is a path. Cost per iteration: two nearest queries and two steering curves,
//! and one curve check per step. Probabilistically complete; not optimal (the raw path is
//! long; `simplify` shortens it).
//!
//! The connection drives along one curve: the steering's curve from the other tree's nearest
//! vertex to the new one, cut into pieces of `step`, each checked and added in turn until one is
//! blocked or the last reaches the new vertex. This is what extending step after step toward
//! the same target does (a piece of a shortest path is a shortest path), without a nearest query
//! and a new curve per step, and it always ends: the curve is finite, and recomputing it from
//! each new vertex cannot, by rounding, turn a hair-long remainder into a full loop. Every
//! extension, a draw's or a connection step's, counts against `max_iterations`.

use std::marker::PhantomData;

use planner_core::steer::{at_goal, random_state, steering_for};
use planner_core::{
    Budget, ChaCha8Rng, Curve, Outcome, ParamError, PlanOptions, Planner, PlannerConfig, Pose,
    Probe, Problem, State, Steering, SteeringCurve, Step,
};
use serde::{Deserialize, Serialize};

use crate::steered::{SteeredTree, forward_path, graph_of, pose_of};

/// Parameters of `rrt-connect` (straight steering) and `rrt-connect-dubins`.
#[derive(Serialize, Deserialize)]
#[serde(default, deny_unknown_fields, bound = "")]
pub struct RrtConnect<S> {
    /// Largest extension, along the steering curve (`"auto"`, as `rrt`).
    pub step: Step,
    /// Extensions (a draw's, and each step of a connection) before giving up (100 000).
    pub max_iterations: u64,
    #[serde(skip)]
    steering: PhantomData<fn() -> S>,
}

impl<S> Default for RrtConnect<S> {
    fn default() -> Self {
        Self {
            step: Step::Auto,
            max_iterations: 100_000,
            steering: PhantomData,
        }
    }
}

impl<S: Steering> PlannerConfig for RrtConnect<S> {
    fn check(&self) -> Result<(), ParamError> {
        self.step.check("step")?;
        ParamError::at_least_one("max_iterations", self.max_iterations)
    }

    fn supports(problem: &Problem) -> Result<(), &'static str> {
        S::for_problem(problem).map(|_| ())
    }
}

impl<S: Steering> Planner for RrtConnect<S> {
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let steering: S = match steering_for(problem) {
            Ok(s) => s,
            Err(failed) => return *failed,
        };
        let world = &problem.world;
        let step = self.step.on(world, crate::STEP_SHARE);
        let (start, goal) = (State::of(problem.start), State::of(problem.goal));
        let mut budget = Budget::iterations(self.max_iterations, options);
        let mut probe = Probe::new(world, options.trace.as_ref());
        // Traces number the start tree's vertices 2v and the goal tree's 2v + 1.
        let mut trees = [
            SteeredTree::new(start, steering.clone(), world.bounds()).numbered(0, 2),
            SteeredTree::new(goal.flipped(), steering.clone(), world.bounds()).numbered(1, 2),
        ];
        trees.iter().for_each(|tree| tree.record_root(&probe));
        let mut grow = 0;
        let result = if at_goal(&steering, problem, start) {
            Ok(None)
        } else {
            'search: loop {
                if let Some(reason) = budget.exhausted(&probe.counters) {
                    break Err(reason);
                }
                probe.counters.iterations += 1;
                let sample = random_state::<S>(rng, problem);
                probe.sample(sample.position);
                if let Some((new, _)) = trees[grow].extend(&mut probe, sample, step) {
                    // The same place facing the other way is the other tree's frame.
                    let target = trees[grow].state(new).flipped();
                    let other = 1 - grow;
                    let (mut from, mut rest) = trees[other].curve_from_nearest(target);
                    loop {
                        if let Some(reason) = budget.exhausted(&probe.counters) {
                            break 'search Err(reason);
                        }
                        probe.counters.iterations += 1;
                        let (piece, tail) = if rest.length() <= step {
                            (rest, None)
                        } else {
                            let (piece, tail) = rest.split(step);
                            (piece, Some(tail))
                        };
                        if !probe.curve_free(&piece) {
                            break;
                        }
                        let v = trees[other].add_recorded(piece, from, &probe);
                        let Some(tail) = tail else {
                            let (v_start, v_goal) = if grow == 0 { (new, v) } else { (v, new) };
                            break 'search Ok(Some((v_start, v_goal)));
                        };
                        (from, rest) = (v, tail);
                    }
                }
                grow = 1 - grow;
            }
        };

        let mut counters = probe.counters;
        counters.vertices = (trees[0].len() + trees[1].len()) as u64;
        counters.edges = counters.vertices - 2;
        let graph = options.record_graph.then(|| graph_of(&trees));
        let route = result.map(|meeting| match meeting {
            None => (vec![pose_of::<S>(start)], Vec::new()),
            Some((v_start, v_goal)) => joined(&trees, v_start, v_goal),
        });
        if let Ok((path, curves)) = &route {
            probe.found(path, curves);
        }
        Outcome::of(route, counters)
            .with_graph(graph)
            .with_limit(budget.reached())
    }
}

/// The path from the start tree's root to `v_start`, then from the goal tree's `v_goal` (the same
/// place, facing the other way) back to its root, driven forward.
fn joined<S: Steering>(
    trees: &[SteeredTree<S>; 2],
    v_start: u32,
    v_goal: u32,
) -> (Vec<Pose>, Vec<Curve>) {
    let (mut path, mut curves) = forward_path(&trees[0], v_start);
    let chain = trees[1].chain(v_goal);
    path.reserve(chain.len());
    for pair in chain.windows(2).rev() {
        let (parent, child) = (pair[0], pair[1]);
        path.push(pose_of::<S>(trees[1].state(parent).flipped()));
        if S::NEEDS_HEADINGS {
            curves.push(trees[1].curve_into(child).reversed().to_curve());
        }
    }
    (path, curves)
}
