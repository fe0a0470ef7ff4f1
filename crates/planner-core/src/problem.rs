//! The problem as a planner sees it: the scenario's start, goal and tolerances, with the
//! collision world built once from its bounds and obstacles.
//!
//! Design choice: a scenario's [`scenario::Problem`] is plain data, shared with the judge; the
//! planners' [`Problem`] adds the [`World`] with its broad phase and screens, built once per
//! scenario by the harness and shared by every trial, so no trial pays for it and no judge sees
//! it.

use collision::{TimedWorld, World};
use geometry::Pose;

/// What a planner is asked to solve: the world, the start and goal poses, the goal tolerance and,
/// for a car-like vehicle, its turning radius.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// Bounds and obstacles, with the collision queries planners call.
    pub world: World,
    /// Where the path starts.
    pub start: Pose,
    /// Where the path should end.
    pub goal: Pose,
    /// A path ends well when its last point is within this distance of the goal (positive).
    pub goal_tolerance: f64,
    /// The vehicle's minimum turning radius (positive), for curvature-constrained planners; they
    /// also need the start and goal headings. Point-robot planners ignore both.
    pub turning_radius: Option<f64>,
    /// The robot's top speed (world units per unit of time), when the scenario gives one.
    pub speed: Option<f64>,
    /// The map in time, when obstacles move, for planners that plan in time or replan; `world`
    /// holds the obstacles where they are at t = 0.
    pub moving: Option<TimedWorld>,
}

impl Problem {
    /// The planners' view of `spec`: the same poses and tolerances, and its world.
    pub fn new(spec: &scenario::Problem) -> Self {
        // Obstacles that move are where they are at t = 0 (a planner that knows nothing of time
        // sees the map as it starts).
        let obstacles = (0..spec.obstacles.len())
            .map(|i| spec.obstacle_at(i, 0.0))
            .collect();
        let world = World::new(spec.bounds, obstacles);
        // Measured here, once per scenario, so no trial's timing includes it.
        world.free_area();
        Self {
            world,
            start: spec.start,
            goal: spec.goal,
            goal_tolerance: spec.goal_tolerance,
            turning_radius: spec.turning_radius,
            speed: spec.timing.as_ref().map(|t| t.speed),
            moving: spec
                .timing
                .as_ref()
                .filter(|_| spec.has_motion())
                .map(|t| TimedWorld::new(spec.bounds, &spec.obstacles, &t.motions)),
        }
    }
}
