//! A robot's straight leg as seen from a moving obstacle: the relative segments, one per stretch
//! of time over which the obstacle keeps one velocity, and the first contact along one. Both the
//! straight-leg judge ([`crate::spacetime`]) and the curves' ([`crate::curves_in_time`]) build on
//! it.
//!
//! Design choice: an obstacle translates and never turns ([`geometry::motion`]); between its
//! knots it moves at constant velocity, so a straight leg relative to it is a straight segment,
//! judged by the static exact tests ([`crate::predicates`]).

use geometry::{DVec2, Obstacle, Trajectory};

use crate::predicates::segment_meets;

/// One stretch of a leg against one obstacle: the robot's segment relative to the obstacle
/// (from, to) over the times (t0, t1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Relative {
    /// Where the robot is relative to the obstacle's drawn place at `t0`.
    pub from: DVec2,
    /// And at `t1`.
    pub to: DVec2,
    /// Start of the stretch.
    pub t0: f64,
    /// End of the stretch.
    pub t1: f64,
}

/// The leg from `a` at `t0` to `b` at `t1` relative to an obstacle moving by `motion` (`None`:
/// fixed), cut at the obstacle's knots, in time order.
pub fn relative_stretches(
    (a, t0): (DVec2, f64),
    (b, t1): (DVec2, f64),
    motion: Option<&Trajectory>,
) -> Vec<Relative> {
    let Some(motion) = motion else {
        return vec![Relative {
            from: a,
            to: b,
            t0,
            t1,
        }];
    };
    let robot = |t: f64| {
        if t1 > t0 {
            a.lerp(b, (t - t0) / (t1 - t0))
        } else {
            a
        }
    };
    steady_stretches(motion, t0, t1)
        .into_iter()
        .map(|(s0, s1)| Relative {
            from: robot(s0) - motion.offset(s0),
            to: robot(s1) - motion.offset(s1),
            t0: s0,
            t1: s1,
        })
        .collect()
}

/// The stretches of [t0, t1] between the knots of `motion`, in time order: over each the
/// obstacle keeps one velocity.
pub(crate) fn steady_stretches(motion: &Trajectory, t0: f64, t1: f64) -> Vec<(f64, f64)> {
    let mut cuts = vec![t0];
    cuts.extend(motion.breaks_within(t0, t1));
    cuts.push(t1);
    cuts.windows(2).map(|w| (w[0], w[1])).collect()
}

/// The first time in `stretch` at which the robot touches `shape` (which the stretch is known
/// to meet), to within a millionth of its duration: bisection on the free prefix.
pub(crate) fn first_contact(shape: &Obstacle, stretch: &Relative) -> f64 {
    let at = |s: f64| stretch.from.lerp(stretch.to, s);
    if segment_meets(shape, stretch.from, stretch.from) {
        return stretch.t0;
    }
    let (mut free, mut met) = (0.0, 1.0);
    while met - free > 1e-6 {
        let mid = 0.5 * (free + met);
        if segment_meets(shape, stretch.from, at(mid)) {
            met = mid;
        } else {
            free = mid;
        }
    }
    stretch.t0 + met * (stretch.t1 - stretch.t0)
}
