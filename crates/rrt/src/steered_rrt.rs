//! `rrt-dubins`: RRT (LaValle 1998) for a car-like vehicle, generic over the steering.
//!
//! Each iteration draws a state (the goal with probability `goal_bias`, else a uniform position
//! and heading), extends the vertex nearest under the steering's distance (exact, see
//! [`crate::steered`]) by at most `step` along the steering curve, and keeps the piece when its
//! exact check passes. It stops at the first vertex whose own curve to the goal, at most `step`
//! long, is free: the goal pose, heading included, is then the path's end. Probabilistically
//! complete; not optimal.

use std::marker::PhantomData;

use planner_core::sampling::chance;
use planner_core::steer::{at_goal, random_state, steering_for};
use planner_core::{
    Budget, ChaCha8Rng, Outcome, ParamError, PlanOptions, Planner, PlannerConfig, Probe, Problem,
    State, Steering, SteeringCurve, Step,
};
use serde::{Deserialize, Serialize};

use crate::steered::{SteeredTree, forward_path, graph_of, pose_of};

/// Parameters of `rrt-dubins`; step and goal bias as `rrt`.
#[derive(Serialize, Deserialize)]
#[serde(default, deny_unknown_fields, bound = "")]
pub struct SteeredRrt<S> {
    /// Largest extension along the steering curve (`"auto"`, as `rrt`).
    pub step: Step,
    /// Probability of drawing the goal as the sample (0.1).
    pub goal_bias: f64,
    /// Iterations before giving up (100 000).
    pub max_iterations: u64,
    #[serde(skip)]
    steering: PhantomData<fn() -> S>,
}

impl<S> Default for SteeredRrt<S> {
    fn default() -> Self {
        Self {
            step: Step::Auto,
            goal_bias: 0.1,
            max_iterations: 100_000,
            steering: PhantomData,
        }
    }
}

impl<S: Steering> PlannerConfig for SteeredRrt<S> {
    fn check(&self) -> Result<(), ParamError> {
        self.step.check("step")?;
        ParamError::within("goal_bias", self.goal_bias, 0.0, 1.0)?;
        ParamError::at_least_one("max_iterations", self.max_iterations)
    }

    fn supports(problem: &Problem) -> Result<(), &'static str> {
        S::for_problem(problem).map(|_| ())
    }
}

impl<S: Steering> Planner for SteeredRrt<S> {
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
        let mut tree = SteeredTree::new(start, steering.clone(), world.bounds());
        tree.record_root(&probe);
        let reaches_goal = |s: State| at_goal(&steering, problem, s);

        let result = if reaches_goal(start) {
            Ok(0)
        } else {
            loop {
                if let Some(reason) = budget.exhausted(&probe.counters) {
                    break Err(reason);
                }
                probe.counters.iterations += 1;
                let sample = if chance(rng, self.goal_bias) {
                    goal
                } else {
                    random_state::<S>(rng, problem)
                };
                probe.sample(sample.position);
                let Some((v, _)) = tree.extend(&mut probe, sample, step) else {
                    continue;
                };
                let new = tree.state(v);
                if reaches_goal(new) {
                    break Ok(v);
                }
                let to_goal = steering.connect(new, goal);
                if to_goal.length() <= step && probe.curve_free(&to_goal) {
                    break Ok(tree.add_recorded(to_goal, v, &probe));
                }
            }
        };

        let mut counters = probe.counters;
        counters.vertices = tree.len() as u64;
        counters.edges = tree.len() as u64 - 1;
        let graph = options
            .record_graph
            .then(|| graph_of(std::slice::from_ref(&tree)));
        let route = result.map(|end| match end {
            0 => (vec![pose_of::<S>(start)], Vec::new()),
            end => forward_path(&tree, end),
        });
        if let Ok((path, curves)) = &route {
            probe.found(path, curves);
        }
        Outcome::of(route, counters)
            .with_graph(graph)
            .with_limit(budget.reached())
    }
}
