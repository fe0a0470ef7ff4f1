//! `rrt`: standard RRT (LaValle 1998) with exact edge checks, a goal test and a budget.
//!
//! Each iteration draws a sample (the goal with probability `goal_bias`, else uniform over the
//! bounds), extends the nearest vertex toward it by at most `step`, and adds the new vertex when
//! the edge is collision-free by the exact segment test. It stops at the first solution: a new
//! vertex within the goal tolerance, or one within `step` of the goal whose straight connection
//! to the goal is free (the goal is then added). The nearest vertex comes from
//! [`planner_core::PointGrid`]: a plain scan while the tree has at most 256 vertices (faster at
//! that size), a self-refining uniform grid beyond.
//!
//! Guarantee: every edge of a solved path is collision-free and inside the bounds.
//! Probabilistically complete; not optimal. Cost per iteration: a grid query plus one segment
//! test against each obstacle.

use planner_core::sampling::{chance, uniform_point};
use planner_core::{
    Budget, ChaCha8Rng, Outcome, ParamError, PlanOptions, Planner, PlannerConfig, PointGrid, Probe,
    Problem, Step,
};
use serde::{Deserialize, Serialize};

use crate::steer;
use crate::tree::Tree;

/// Parameters of `rrt`; step and goal bias default to the paper's code.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Rrt {
    /// Largest extension: a length, or `"auto"` for [`crate::STEP_SHARE`] of the map's longest
    /// side (`"auto"`).
    pub step: Step,
    /// Probability of drawing the goal as the sample (0.1).
    pub goal_bias: f64,
    /// Iterations before giving up (100 000).
    pub max_iterations: u64,
}

impl Default for Rrt {
    fn default() -> Self {
        Self {
            step: Step::Auto,
            goal_bias: 0.1,
            max_iterations: 100_000,
        }
    }
}

impl PlannerConfig for Rrt {
    fn check(&self) -> Result<(), ParamError> {
        self.step.check("step")?;
        ParamError::within("goal_bias", self.goal_bias, 0.0, 1.0)?;
        ParamError::at_least_one("max_iterations", self.max_iterations)
    }
}

impl Planner for Rrt {
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let world = &problem.world;
        let step = self.step.on(world, crate::STEP_SHARE);
        let (start, goal) = (problem.start.position, problem.goal.position);
        let mut budget = Budget::iterations(self.max_iterations, options);
        let mut probe = Probe::new(world, options.trace.as_ref());
        let mut tree = Tree::new(start, &probe);
        let mut grid = PointGrid::with_capacity(world.bounds(), crate::tree::INITIAL_CAPACITY);
        grid.insert(start);

        let result = if (start - goal).length() <= problem.goal_tolerance {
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
                    uniform_point(rng, world.bounds())
                };
                probe.sample(sample);
                let (nearest, _) = grid.nearest(sample).expect("the tree has its root");
                let from = tree.points[nearest as usize];
                let new = steer(from, sample, step);
                if !probe.segment_free(from, new) {
                    continue;
                }
                let v = tree.add(new, nearest, &probe);
                grid.insert(new);
                let to_goal = (goal - new).length();
                if to_goal <= problem.goal_tolerance {
                    break Ok(v);
                }
                if to_goal <= step && probe.segment_free(new, goal) {
                    break Ok(tree.add(goal, v, &probe));
                }
            }
        };

        let mut counters = probe.counters;
        counters.vertices = tree.len() as u64;
        counters.edges = tree.len() as u64 - 1;
        let graph = options.record_graph.then(|| tree.graph());
        let route = result.map(|end| (tree.path_to(end), Vec::new()));
        if let Ok((path, curves)) = &route {
            probe.found(path, curves);
        }
        Outcome::of(route, counters)
            .with_graph(graph)
            .with_limit(budget.reached())
    }
}
