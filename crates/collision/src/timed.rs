//! The planners' collision checks in time: whether a robot moving at constant velocity from
//! (a, t0) to (b, t1) touches an obstacle where that obstacle is meanwhile.
//!
//! Design choice: the fixed obstacles stay in a [`World`] (its broad phase and screens); each
//! moving one is tested on its own. An obstacle translates at constant velocity between its
//! knots, so between consecutive knots the robot's position relative to it runs along a
//! straight segment, tested against the shape where it is drawn with the exact predicate of
//! [`Intersects`]. The judge decides the same question with its own code; tests hold the two
//! against each other.

use geometry::{Aabb, DVec2, Obstacle, Trajectory};

use crate::World;
use crate::predicates::Intersects;

/// A map whose obstacles may move, as planners check it.
#[derive(Clone, Debug, PartialEq)]
pub struct TimedWorld {
    /// The bounds and the obstacles that do not move.
    fixed: World,
    /// Every obstacle, where it is drawn.
    obstacles: Vec<Obstacle>,
    /// How each obstacle moves (`None`: it does not).
    motions: Vec<Option<Trajectory>>,
}

impl TimedWorld {
    /// The map of `obstacles` in `bounds`, obstacle `i` moving by `motions` where it lists `i`.
    pub fn new(bounds: Aabb, obstacles: &[Obstacle], motions: &[(usize, Trajectory)]) -> Self {
        let motion_of = |i: usize| {
            motions
                .iter()
                .find_map(|(j, m)| (*j == i).then(|| m.clone()))
        };
        let motions: Vec<Option<Trajectory>> = (0..obstacles.len()).map(motion_of).collect();
        let fixed = obstacles
            .iter()
            .zip(&motions)
            .filter(|(_, m)| m.is_none())
            .map(|(o, _)| o.clone())
            .collect();
        Self {
            fixed: World::new(bounds, fixed),
            obstacles: obstacles.to_vec(),
            motions,
        }
    }

    /// How obstacle `i` moves (`None`: it does not), as an offset from where it is drawn.
    pub fn motion(&self, i: usize) -> Option<&Trajectory> {
        self.motions.get(i)?.as_ref()
    }

    /// The obstacles that move, each with its motion.
    fn moving(&self) -> impl Iterator<Item = (&Obstacle, &Trajectory)> {
        self.obstacles
            .iter()
            .zip(&self.motions)
            .filter_map(|(o, m)| Some((o, m.as_ref()?)))
    }

    /// Whether the robot at `p` at time `t` is inside the bounds and touches no obstacle.
    pub fn point_free_at(&self, p: DVec2, t: f64) -> bool {
        self.fixed.point_free(p)
            && self.moving().all(|(shape, motion)| {
                let q = p - motion.offset(t);
                !shape.intersects_segment(q, q)
            })
    }

    /// Whether the robot moving at constant velocity from `a` at `t0` to `b` at `t1` (t0 ≤ t1)
    /// stays inside the bounds and touches no obstacle at any instant.
    pub fn leg_free(&self, (a, t0): (DVec2, f64), (b, t1): (DVec2, f64)) -> bool {
        self.fixed.segment_free(a, b)
            && self
                .moving()
                .all(|(shape, motion)| relative_free(shape, motion, (a, t0), (b, t1)))
    }

    /// The map frozen at time `t`: every obstacle where it then is, for a planner that plans
    /// without time.
    pub fn frozen_at(&self, t: f64) -> World {
        let obstacles = self
            .obstacles
            .iter()
            .zip(&self.motions)
            .map(|(o, m)| match m {
                Some(m) => o.translated(m.offset(t)),
                None => o.clone(),
            })
            .collect();
        World::new(*self.fixed.bounds(), obstacles)
    }
}

/// Whether the leg keeps off `shape` moving by `motion`: each stretch between the motion's
/// knots is a segment relative to the shape.
fn relative_free(
    shape: &Obstacle,
    motion: &Trajectory,
    (a, t0): (DVec2, f64),
    (b, t1): (DVec2, f64),
) -> bool {
    let at = |t: f64| {
        let robot = if t1 > t0 {
            a + (b - a) * ((t - t0) / (t1 - t0))
        } else {
            a
        };
        robot - motion.offset(t)
    };
    let mut from = (t0, at(t0));
    for t in motion.breaks_within(t0, t1).chain([t1]) {
        let to = at(t);
        if shape.intersects_segment(from.1, to) {
            return false;
        }
        from = (t, to);
    }
    true
}
