//! The independent path validator: the harness's verdict on every path, whatever the planner
//! claims.
//!
//! Design choice: it decides every collision with the judge's own plain predicates
//! ([`crate::predicates`]), checking every segment and arc against every obstacle by brute force.
//! It shares no code with the planners' collision checks (Cargo keeps this crate from reaching
//! them), so no planner-side shortcut or bug (a spatial index, a screen, a broken predicate) can
//! hide a collision from it.
//!
//! A curved path ([`validate_route`]) is checked as the curves the planner says it drives, not
//! recomputed: each must start at its pose and end at the next (position and heading), turn no
//! tighter than the scenario's turning radius, stay in the bounds and touch no obstacle; and the
//! path must arrive facing the goal's heading.

use std::fmt;

use geometry::Pose;
use geometry::arc::signed_angle;
use geometry::curve::{Curve, Placed};
use scenario::Problem;

use crate::predicates::{arc_inside_box, arc_meets, box_holds, segment_meets};

/// Relative slack for "starts at the start": planners copy the start, so this only absorbs
/// rounding in a round trip through text. Also the slack for a curve meeting its poses.
const START_SLACK: f64 = 1e-9;

/// Radians a curved path's final heading may differ from the goal's.
pub const HEADING_SLACK: f64 = 1e-6;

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
    /// A curved path has a different number of curves than gaps between its points.
    CurveCount {
        /// Number of curves.
        curves: usize,
        /// Number of points.
        points: usize,
    },
    /// Curve `curve` does not start at point `curve` or does not end at point `curve + 1`.
    CurveBroken {
        /// Index of the curve.
        curve: usize,
        /// The larger miss, in position (world units) or heading (radians).
        miss: f64,
    },
    /// Curve `curve` turns tighter than the turning radius allows.
    TooSharp {
        /// Index of the curve.
        curve: usize,
        /// Its curvature, 1/length unit.
        curvature: f64,
    },
    /// Curve `curve` leaves the bounds.
    CurveOutOfBounds {
        /// Index of the curve.
        curve: usize,
    },
    /// The path arrives at the goal facing another way.
    GoalHeadingMissed {
        /// Angle between the final heading and the goal's, radians.
        angle: f64,
    },
    /// A timed path has a different number of times than points.
    TimeCount {
        /// Number of times.
        times: usize,
        /// Number of points.
        points: usize,
    },
    /// Time `index` is not finite.
    TimeNotFinite {
        /// Index of the offending time.
        index: usize,
    },
    /// A timed path's first time is not 0.
    StartsLate {
        /// Its first time.
        time: f64,
    },
    /// Segment `segment` ends before it starts.
    TimeReversed {
        /// Index of the segment's first point.
        segment: usize,
    },
    /// Segment `segment` is driven faster than the top speed.
    TooFast {
        /// Index of the segment's first point.
        segment: usize,
        /// Its speed, world units per unit of time.
        speed: f64,
    },
    /// Segment `segment` touches moving obstacle `obstacle`, first at time `time`.
    MovingCollision {
        /// Index of the segment's first point.
        segment: usize,
        /// Index of the obstacle in the scenario.
        obstacle: usize,
        /// When the robot first touches it (to a millionth of the stretch's duration).
        time: f64,
    },
    /// A path of curves that gives its own times: curves are judged driven at top speed from
    /// t = 0 only.
    TimedCurves,
}

impl Violation {
    /// The index of the segment (from its first point) or curve the violation names, if any.
    pub fn place(&self) -> Option<usize> {
        match *self {
            Self::NotFinite { index } | Self::OutOfBounds { index } => Some(index),
            Self::Collision { segment, .. }
            | Self::MovingCollision { segment, .. }
            | Self::TimeReversed { segment }
            | Self::TooFast { segment, .. } => Some(segment),
            Self::TimeNotFinite { index } => Some(index),
            Self::CurveBroken { curve, .. }
            | Self::TooSharp { curve, .. }
            | Self::CurveOutOfBounds { curve } => Some(curve),
            _ => None,
        }
    }
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Empty => f.write_str("the path is empty"),
            Self::NotFinite { index } => write!(f, "point {index} is not finite"),
            Self::WrongStart { distance } => {
                write!(f, "the path starts {distance} away from the start")
            }
            Self::GoalMissed { distance } => {
                write!(f, "the path ends {distance} away from the goal")
            }
            Self::OutOfBounds { index } => write!(f, "point {index} lies outside the bounds"),
            Self::Collision { segment, obstacle } => {
                write!(f, "segment {segment} touches obstacle {obstacle}")
            }
            Self::CurveCount { curves, points } => {
                write!(f, "{curves} curves join {points} points")
            }
            Self::CurveBroken { curve, miss } => {
                write!(f, "curve {curve} misses its end poses by {miss}")
            }
            Self::TooSharp { curve, curvature } => {
                write!(
                    f,
                    "curve {curve} has curvature {curvature}, above 1/turning_radius"
                )
            }
            Self::CurveOutOfBounds { curve } => write!(f, "curve {curve} leaves the bounds"),
            Self::GoalHeadingMissed { angle } => {
                write!(f, "the path arrives {angle} rad off the goal's heading")
            }
            Self::TimeCount { times, points } => write!(f, "{times} times for {points} points"),
            Self::TimedCurves => f.write_str(
                "a curved path with its own times is not judged (curves are driven at top speed)",
            ),
            Self::TimeNotFinite { index } => write!(f, "time {index} is not finite"),
            Self::StartsLate { time } => write!(f, "the path starts at t = {time}, not 0"),
            Self::TimeReversed { segment } => write!(f, "segment {segment} goes back in time"),
            Self::TooFast { segment, speed } => {
                write!(
                    f,
                    "segment {segment} is driven at {speed}, above the top speed"
                )
            }
            Self::MovingCollision {
                segment,
                obstacle,
                time,
            } => write!(
                f,
                "segment {segment} touches moving obstacle {obstacle} at t = {time:.4}"
            ),
        }
    }
}

/// Checks a path given as poses joined by `curves` (`curves[i]` from `path[i]` to
/// `path[i + 1]`); with no curves, the straight segments between them ([`validate_path`]).
/// Returns the first violation found.
pub fn validate_route(problem: &Problem, path: &[Pose], curves: &[Curve]) -> Result<(), Violation> {
    if curves.is_empty() {
        return validate_path(problem, path);
    }
    check_ends(problem, path)?;
    if curves.len() + 1 != path.len() {
        return Err(Violation::CurveCount {
            curves: curves.len(),
            points: path.len(),
        });
    }
    let scale = problem.bounds.size().max_element().max(1.0);
    // An obstacle that moves is not where it is drawn when the car passes: the curves are
    // judged against it in time ([`crate::validate_curves_in_time`]).
    let fixed: Vec<usize> = (0..problem.obstacles.len())
        .filter(|&i| problem.motion_of(i).is_none())
        .collect();
    for (i, curve) in curves.iter().enumerate() {
        let miss = [(curve.start(), path[i]), (curve.end(), path[i + 1])]
            .into_iter()
            .map(|(state, pose)| {
                let off = (state.position - pose.position).length() / scale;
                let turned = pose
                    .heading
                    .map_or(0.0, |h| signed_angle(state.heading - h).abs());
                off.max(turned)
            })
            .fold(0.0, f64::max);
        if miss > START_SLACK {
            return Err(Violation::CurveBroken { curve: i, miss });
        }
        if let Some(radius) = problem.turning_radius {
            let curvature = curve.max_curvature();
            if curvature * radius > 1.0 + START_SLACK {
                return Err(Violation::TooSharp {
                    curve: i,
                    curvature,
                });
            }
        }
        for piece in curve.placed() {
            let inside = match piece {
                Placed::Segment(a, b) => {
                    box_holds(&problem.bounds, a) && box_holds(&problem.bounds, b)
                }
                Placed::Arc(arc) => arc_inside_box(&arc, &problem.bounds),
            };
            if !inside {
                return Err(Violation::CurveOutOfBounds { curve: i });
            }
            if let Some(obstacle) = fixed.iter().copied().find(|&i| {
                let o = &problem.obstacles[i];
                match piece {
                    Placed::Segment(a, b) => segment_meets(o, a, b),
                    Placed::Arc(arc) => arc_meets(o, &arc),
                }
            }) {
                return Err(Violation::Collision {
                    segment: i,
                    obstacle,
                });
            }
        }
    }
    if let (Some(want), Some(last)) = (problem.goal.heading, curves.last()) {
        let angle = signed_angle(last.end().heading - want).abs();
        if angle > HEADING_SLACK {
            return Err(Violation::GoalHeadingMissed { angle });
        }
    }
    Ok(())
}

/// Checks that `path` starts at the start, ends within the goal tolerance, stays inside the
/// bounds and that no segment touches an obstacle. Returns the first violation found.
pub fn validate_path(problem: &Problem, path: &[Pose]) -> Result<(), Violation> {
    let first = check_ends(problem, path)?;
    // A one-point path is the degenerate segment from the point to itself.
    let segments = path
        .windows(2)
        .map(|w| (w[0].position, w[1].position))
        .chain((path.len() == 1).then_some((first.position, first.position)));
    for (segment, (a, b)) in segments.enumerate() {
        if let Some(obstacle) = problem
            .obstacles
            .iter()
            .position(|o| segment_meets(o, a, b))
        {
            return Err(Violation::Collision { segment, obstacle });
        }
    }
    Ok(())
}

/// The checks of every path's points: present, finite, from the start, to the goal, inside the
/// bounds. Returns the first point.
pub(crate) fn check_ends<'a>(problem: &Problem, path: &'a [Pose]) -> Result<&'a Pose, Violation> {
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
        .position(|p| !box_holds(&problem.bounds, p.position))
    {
        return Err(Violation::OutOfBounds { index });
    }
    Ok(first)
}

#[cfg(test)]
mod tests {
    use super::*;
    use geometry::{Aabb, DVec2, Obstacle};
    use std::f64::consts::{FRAC_PI_2, PI};

    fn problem() -> Problem {
        Problem {
            bounds: Aabb::new(DVec2::ZERO, DVec2::splat(10.0)),
            obstacles: vec![Obstacle::circle(DVec2::new(5.0, 5.0), 1.0)],
            start: Pose::point(DVec2::new(1.0, 1.0)),
            goal: Pose::point(DVec2::new(9.0, 9.0)),
            goal_tolerance: 0.1,
            turning_radius: None,
            timing: None,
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

    /// Start (1, 1) facing +x, 7 along the bottom, a left quarter turn of radius 1 round (8, 2),
    /// 7 up the right side to the goal (9, 9) facing +y.
    fn curved(radius: f64, goal_heading: f64) -> (Problem, Vec<Pose>, Vec<Curve>) {
        use geometry::curve::{Motion, Piece, State};
        let mut p = problem();
        p.start = Pose::with_heading(DVec2::new(1.0, 1.0), 0.0);
        p.goal = Pose::with_heading(DVec2::new(9.0, 9.0), goal_heading);
        p.turning_radius = Some(radius);
        let pieces = [
            (Motion::Straight, 7.0),
            (Motion::Left, FRAC_PI_2),
            (Motion::Straight, 7.0),
        ]
        .map(|(motion, length)| Piece { motion, length });
        let curve = Curve::new(State::of(p.start), 1.0, &pieces);
        let path = vec![p.start, curve.end().pose()];
        (p, path, vec![curve])
    }

    #[test]
    fn curved_paths() {
        let (p, path, curves) = curved(1.0, FRAC_PI_2);
        assert_eq!(validate_route(&p, &path, &curves), Ok(()));
        // The same curve for a vehicle that cannot turn that tight.
        let (wide, ..) = curved(2.0, FRAC_PI_2);
        assert!(matches!(
            validate_route(&wide, &path, &curves),
            Err(Violation::TooSharp { curve: 0, .. })
        ));
        // Arriving facing +y at a goal that faces -x.
        let (facing, ..) = curved(1.0, PI);
        assert!(matches!(
            validate_route(&facing, &path, &curves),
            Err(Violation::GoalHeadingMissed { .. })
        ));
        // A curve that does not reach the next pose, and a count that does not match.
        let moved = vec![
            path[0],
            Pose::with_heading(DVec2::new(9.0, 8.95), FRAC_PI_2),
        ];
        assert!(matches!(
            validate_route(&p, &moved, &curves),
            Err(Violation::CurveBroken { curve: 0, .. })
        ));
        assert_eq!(
            validate_route(&p, &[path[0], path[1], path[1]], &curves),
            Err(Violation::CurveCount {
                curves: 1,
                points: 3
            })
        );
        // No curves: the straight segment from start to goal, through the circle.
        assert!(matches!(
            validate_route(&p, &path, &[]),
            Err(Violation::Collision { segment: 0, .. })
        ));
    }

    #[test]
    fn arcs_collide_and_leave_the_bounds() {
        use geometry::curve::{Motion, Piece, State};
        let arc = |x: f64, y: f64, heading: f64, motion: Motion, length: f64| {
            let start = Pose::with_heading(DVec2::new(x, y), heading);
            let curve = Curve::new(State::of(start), 1.0, &[Piece { motion, length }]);
            let mut p = problem();
            p.start = start;
            p.goal = curve.end().pose();
            (p, vec![start, curve.end().pose()], vec![curve])
        };
        // From (4.5, 4) a left quarter round (4.5, 5): it passes 0.7 from the circle's centre.
        let (p, path, curves) = arc(4.5, 4.0, 0.0, Motion::Left, FRAC_PI_2);
        assert_eq!(
            validate_route(&p, &path, &curves),
            Err(Violation::Collision {
                segment: 0,
                obstacle: 0
            })
        );
        // From (1, 0.5) facing down, a left half turn round (2, 0.5) to (3, 0.5): both ends are
        // inside the bounds, its lowest point (2, -0.5) is not. The same turn higher up is fine.
        let (p, path, curves) = arc(1.0, 0.5, -FRAC_PI_2, Motion::Left, PI);
        assert_eq!(
            validate_route(&p, &path, &curves),
            Err(Violation::CurveOutOfBounds { curve: 0 })
        );
        let (p, path, curves) = arc(1.0, 1.5, -FRAC_PI_2, Motion::Left, PI);
        assert_eq!(validate_route(&p, &path, &curves), Ok(()));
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
