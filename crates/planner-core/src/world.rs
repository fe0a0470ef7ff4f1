//! The world a planner moves in: the bounds and the obstacles, with the collision queries planners
//! call.
//!
//! A point collides when it lies inside or on an obstacle, or outside the closed bounds; a segment
//! collides when any of its points does. Because the bounds are convex, a segment lies inside them
//! exactly when both its endpoints do, so the segment test is exact without sampling.

use glam::DVec2;

use crate::geometry::Aabb;
use crate::obstacle::Obstacle;

/// Bounds and obstacles.
#[derive(Clone, Debug, PartialEq)]
pub struct World {
    /// The closed region a path must stay in.
    pub bounds: Aabb,
    /// Obstacles, each a closed set.
    pub obstacles: Vec<Obstacle>,
}

impl World {
    /// Whether `p` is inside the bounds and touches no obstacle.
    pub fn point_free(&self, p: DVec2) -> bool {
        self.bounds.contains(p) && !self.obstacles.iter().any(|o| o.contains(p))
    }

    /// Whether the closed segment `a b` stays inside the bounds and touches no obstacle.
    pub fn segment_free(&self, a: DVec2, b: DVec2) -> bool {
        self.bounds.contains(a)
            && self.bounds.contains(b)
            && !self.obstacles.iter().any(|o| o.intersects_segment(a, b))
    }

    /// Distance from `p` to the nearest obstacle (infinite when there are none).
    pub fn clearance(&self, p: DVec2) -> f64 {
        self.obstacles
            .iter()
            .map(|o| o.distance(p))
            .fold(f64::INFINITY, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn world() -> World {
        World {
            bounds: Aabb::new(DVec2::ZERO, DVec2::splat(10.0)),
            obstacles: vec![Obstacle::circle(DVec2::new(5.0, 5.0), 1.0)],
        }
    }

    #[test]
    fn bounds_are_closed_and_part_of_the_test() {
        let w = world();
        assert!(w.point_free(DVec2::new(0.0, 10.0)));
        assert!(!w.point_free(DVec2::new(-1e-9, 5.0)));
        assert!(w.segment_free(DVec2::new(0.0, 0.0), DVec2::new(10.0, 0.0)));
        assert!(!w.segment_free(DVec2::new(1.0, 1.0), DVec2::new(11.0, 1.0)));
    }

    #[test]
    fn obstacles_block_points_and_segments() {
        let w = world();
        assert!(!w.point_free(DVec2::new(5.0, 6.0)));
        assert!(!w.segment_free(DVec2::new(0.0, 6.0), DVec2::new(10.0, 6.0)));
        assert!(w.segment_free(DVec2::new(0.0, 6.5), DVec2::new(10.0, 6.5)));
        assert_eq!(w.clearance(DVec2::new(5.0, 8.0)), 2.0);
    }
}
