//! The independent path validator: the harness's verdict on every path, whatever the planner
//! claims.
//!
//! Design choice: it uses only the bounds' containment test and each obstacle's exact predicates
//! ([`Obstacle::contains`](crate::obstacle::Obstacle::contains),
//! [`Obstacle::intersects_segment`](crate::obstacle::Obstacle::intersects_segment)), checking
//! every segment against every obstacle by brute force, so no planner-side shortcut (a spatial
//! index, a cached test, a sampled edge check) can hide a collision from it.

use std::fmt;

use crate::geometry::Pose;
use crate::scenario::Problem;

/// Relative slack for "starts at the start": planners copy the start, so this only absorbs
/// rounding in a round trip through text.
const START_SLACK: f64 = 1e-9;

/// Why a path is not a valid solution.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Violation {
    /// The path has no points.
    Empty,
    /// Point `index` has a coordinate that is not finite.
    NotFinite {
        /// Index of the offending point.
        index: usize,
    },
    /// The first point is not the start.
    WrongStart {
        /// Distance from the first point to the start.
        distance: f64,
    },
    /// The last point is farther from the goal than the tolerance.
    GoalMissed {
        /// Distance from the last point to the goal.
        distance: f64,
    },
    /// Point `index` lies outside the bounds.
    OutOfBounds {
        /// Index of the offending point.
        index: usize,
    },
    /// Segment `segment` (points `segment` and `segment + 1`; for a one-point path, the point)
    /// touches obstacle `obstacle`.
    Collision {
        /// Index of the segment's first point.
        segment: usize,
        /// Index of the obstacle in the scenario.
        obstacle: usize,
    },
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Empty => f.write_str("the path is empty"),
            Self::NotFinite { index } => write!(f, "point {index} is not finite"),
            Self::WrongStart { distance } => write!(f, "the path starts {distance} away from the start"),
            Self::GoalMissed { distance } => write!(f, "the path ends {distance} away from the goal"),
            Self::OutOfBounds { index } => write!(f, "point {index} lies outside the bounds"),
            Self::Collision { segment, obstacle } => {
                write!(f, "segment {segment} touches obstacle {obstacle}")
            }
        }
    }
}

/// Checks that `path` starts at the start, ends within the goal tolerance, stays inside the
/// bounds and that no segment touches an obstacle. Returns the first violation found.
pub fn validate_path(problem: &Problem, path: &[Pose]) -> Result<(), Violation> {
    let (Some(first), Some(last)) = (path.first(), path.last()) else {
        return Err(Violation::Empty);
    };
    if let Some(index) = path.iter().position(|p| !p.position.is_finite()) {
        return Err(Violation::NotFinite { index });
    }
    let start = problem.start.position;
    let start_distance = (first.position - start).length();
    if start_distance > START_SLACK * start.length().max(1.0) {
        return Err(Violation::WrongStart {
            distance: start_distance,
        });
    }
    let goal_distance = (last.position - problem.goal.position).length();
    if goal_distance > problem.goal_tolerance {
        return Err(Violation::GoalMissed {
            distance: goal_distance,
        });
    }
    if let Some(index) = path
        .iter()
        .position(|p| !problem.world.bounds().contains(p.position))
    {
        return Err(Violation::OutOfBounds { index });
    }
    // A one-point path is the degenerate segment from the point to itself.
    let segments = path
        .windows(2)
        .map(|w| (w[0].position, w[1].position))
        .chain((path.len() == 1).then_some((first.position, first.position)));
    for (segment, (a, b)) in segments.enumerate() {
        if let Some(obstacle) = problem
            .world
            .obstacles()
            .iter()
            .position(|o| o.intersects_segment(a, b))
        {
            return Err(Violation::Collision { segment, obstacle });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Aabb;
    use crate::obstacle::Obstacle;
    use crate::world::World;
    use glam::DVec2;

    fn problem() -> Problem {
        Problem {
            world: World::new(
                Aabb::new(DVec2::ZERO, DVec2::splat(10.0)),
                vec![Obstacle::circle(DVec2::new(5.0, 5.0), 1.0)],
            ),
            start: Pose::point(DVec2::new(1.0, 1.0)),
            goal: Pose::point(DVec2::new(9.0, 9.0)),
            goal_tolerance: 0.1,
            turning_radius: None,
        }
    }

    fn path(points: &[(f64, f64)]) -> Vec<Pose> {
        points
            .iter()
            .map(|&(x, y)| Pose::point(DVec2::new(x, y)))
            .collect()
    }

    #[test]
    fn detour_around_the_circle_is_valid() {
        assert_eq!(
            validate_path(&problem(), &path(&[(1.0, 1.0), (9.0, 1.0), (9.0, 8.95)])),
            Ok(())
        );
    }

    #[test]
    fn each_violation_is_caught() {
        let p = problem();
        assert_eq!(validate_path(&p, &[]), Err(Violation::Empty));
        assert_eq!(
            validate_path(&p, &path(&[(1.0, 1.0), (9.0, 9.0)])),
            Err(Violation::Collision {
                segment: 0,
                obstacle: 0
            })
        );
        assert!(matches!(
            validate_path(&p, &path(&[(1.5, 1.0), (9.0, 1.0), (9.0, 9.0)])),
            Err(Violation::WrongStart { .. })
        ));
        assert!(matches!(
            validate_path(&p, &path(&[(1.0, 1.0), (9.0, 1.0), (9.0, 8.8)])),
            Err(Violation::GoalMissed { .. })
        ));
        assert_eq!(
            validate_path(&p, &path(&[(1.0, 1.0), (11.0, 1.0), (9.0, 9.0)])),
            Err(Violation::OutOfBounds { index: 1 })
        );
        assert_eq!(
            validate_path(&p, &path(&[(1.0, 1.0), (f64::NAN, 1.0), (9.0, 9.0)])),
            Err(Violation::NotFinite { index: 1 })
        );
    }

    #[test]
    fn tangent_segment_is_a_collision() {
        // The segment y = 6 from (1, 6) to (9, 6) touches the circle's top at (5, 6).
        let p = problem();
        assert_eq!(
            validate_path(&p, &path(&[(1.0, 1.0), (1.0, 6.0), (9.0, 6.0), (9.0, 9.0)])),
            Err(Violation::Collision {
                segment: 1,
                obstacle: 0
            })
        );
    }
}
