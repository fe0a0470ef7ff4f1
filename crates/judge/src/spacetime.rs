//! The space-time judge: whether a timed path keeps clear of every obstacle at every instant,
//! moving ones included, and its smallest clearance over time.
//!
//! Design choice: an obstacle translates and never turns ([`geometry::motion`]), and the robot
//! moves at constant velocity between its poses. Between consecutive breakpoints (the path's
//! times and the obstacle's knots) both velocities are constant, so the robot's position
//! *relative to the obstacle*, `p(t) − offset(t)`, runs along a straight segment, and the robot
//! meets the obstacle at some instant of the interval exactly when that relative segment meets the
//! obstacle where it is drawn. That is the static closed-set question [`segment_meets`] already
//! decides exactly (for a disk it is the quadratic `|p(t) − c(t)|² ≤ r²` minimised over the
//! interval; for a rectangle or polygon its edge and inside tests), and [`segment_distance`] of
//! the same segment is the smallest distance over the interval. The path is judged from its first
//! pose, at t = 0, to its last: the robot is not in the world after it arrives.

use geometry::{Curve, DVec2, Pose, Trajectory};
use scenario::Problem;

use crate::curves_in_time::validate_curves_in_time;
use crate::predicates::{segment_distance, segment_meets};
use crate::relative::{first_contact, relative_stretches};
use crate::validity::{Violation, check_ends, validate_route};

/// Relative slack of the speed test, for rounding in times computed from lengths.
const SPEED_SLACK: f64 = 1e-9;

/// The times of `path` driven at `speed` from t = 0: each pose reached after the length so far
/// over the speed.
pub fn times_at_speed(path: &[Pose], speed: f64) -> Vec<f64> {
    let mut t = 0.0;
    let mut times = Vec::with_capacity(path.len());
    for (i, pose) in path.iter().enumerate() {
        if i > 0 {
            t += (pose.position - path[i - 1].position).length() / speed;
        }
        times.push(t);
    }
    times
}

/// Checks a timed path: `times[i]` is when the robot is at `path[i]`. Valid when it starts at
/// the start at t = 0, ends within the goal tolerance, stays in the bounds, its times never
/// decrease, no leg is faster than the problem's top speed, and at no instant does the robot
/// touch an obstacle where that obstacle then is. Returns the first violation found.
pub fn validate_timed(problem: &Problem, path: &[Pose], times: &[f64]) -> Result<(), Violation> {
    check_ends(problem, path)?;
    check_times(problem, path, times)?;
    let legs = legs(path, times);
    for (segment, (a, b)) in legs.enumerate() {
        for (obstacle, shape) in problem.obstacles.iter().enumerate() {
            let motion = problem.motion_of(obstacle);
            for stretch in relative_stretches(a, b, motion) {
                if !segment_meets(shape, stretch.from, stretch.to) {
                    continue;
                }
                return Err(match motion {
                    None => Violation::Collision { segment, obstacle },
                    Some(_) => Violation::MovingCollision {
                        segment,
                        obstacle,
                        time: first_contact(shape, &stretch),
                    },
                });
            }
        }
    }
    Ok(())
}

/// The smallest distance from the robot to any obstacle over the whole timed path (zero when
/// they meet), or infinity with no obstacles.
pub fn clearance_over_time(problem: &Problem, path: &[Pose], times: &[f64]) -> f64 {
    let mut least = f64::INFINITY;
    for (a, b) in legs(path, times) {
        for (obstacle, shape) in problem.obstacles.iter().enumerate() {
            for stretch in relative_stretches(a, b, problem.motion_of(obstacle)) {
                least = least.min(segment_distance(shape, stretch.from, stretch.to));
            }
        }
    }
    least
}

/// The path's legs as ((from, t0), (to, t1)); a one-pose path is the pose held for no time.
fn legs<'a>(
    path: &'a [Pose],
    times: &'a [f64],
) -> impl Iterator<Item = ((DVec2, f64), (DVec2, f64))> + 'a {
    let single = (path.len() == 1).then(|| {
        let at = (path[0].position, times[0]);
        (at, at)
    });
    path.windows(2)
        .zip(times.windows(2))
        .map(|(p, t)| ((p[0].position, t[0]), (p[1].position, t[1])))
        .chain(single)
}

/// The verdict on a path as a run records it: on a problem whose obstacles move, the path driven
/// at top speed from t = 0 judged in space and time (straight: [`times_at_speed`] and
/// [`validate_timed`]; curved: [`validate_curves_in_time`]); otherwise [`validate_route`].
pub fn validate_untimed(
    problem: &Problem,
    path: &[Pose],
    curves: &[Curve],
) -> Result<(), Violation> {
    match &problem.timing {
        Some(_) if problem.has_motion() && !curves.is_empty() => {
            validate_curves_in_time(problem, path, curves)
        }
        Some(timing) if problem.has_motion() => {
            validate_timed(problem, path, &times_at_speed(path, timing.speed))
        }
        _ => validate_route(problem, path, curves),
    }
}

/// When the goal first lies inside or on a moving obstacle, if it ever does, for each moving
/// obstacle that covers it: (obstacle index, first time, to a millionth of a stretch). A
/// constant velocity is followed until the obstacle is past the goal for good.
pub fn goal_covered(problem: &Problem) -> Vec<(usize, f64)> {
    let Some(timing) = &problem.timing else {
        return Vec::new();
    };
    let goal = problem.goal.position;
    timing
        .motions
        .iter()
        .filter_map(|(i, motion)| {
            let shape = &problem.obstacles[*i];
            let end = match motion {
                Trajectory::Velocity(v) if *v == DVec2::ZERO => 0.0,
                Trajectory::Velocity(v) => {
                    let b = shape.bbox();
                    let reach = (goal - b.min).length().max((goal - b.max).length());
                    2.0 * reach / v.length() + 1.0
                }
                Trajectory::Knots(knots) => knots.last().map_or(0.0, |k| k.0),
            };
            relative_stretches((goal, 0.0), (goal, end), Some(motion))
                .iter()
                .find(|s| segment_meets(shape, s.from, s.to))
                .map(|s| (*i, first_contact(shape, s)))
        })
        .collect()
}

/// One time per pose, finite, from 0, never decreasing, no leg faster than the top speed.
fn check_times(problem: &Problem, path: &[Pose], times: &[f64]) -> Result<(), Violation> {
    if times.len() != path.len() {
        return Err(Violation::TimeCount {
            times: times.len(),
            points: path.len(),
        });
    }
    if let Some(index) = times.iter().position(|t| !t.is_finite()) {
        return Err(Violation::TimeNotFinite { index });
    }
    if times[0] != 0.0 {
        return Err(Violation::StartsLate { time: times[0] });
    }
    let speed = problem.timing.as_ref().map_or(f64::INFINITY, |t| t.speed);
    for (segment, (p, t)) in path.windows(2).zip(times.windows(2)).enumerate() {
        let dt = t[1] - t[0];
        if dt < 0.0 {
            return Err(Violation::TimeReversed { segment });
        }
        let run = (p[1].position - p[0].position).length();
        // Relative slack for rounding in times, and an absolute one for points a rounding apart.
        let reach = p[0].position.abs().max_element().max(1.0);
        if run > speed * dt * (1.0 + SPEED_SLACK) + 1e-12 * reach {
            return Err(Violation::TooFast {
                segment,
                speed: run / dt,
            });
        }
    }
    Ok(())
}
