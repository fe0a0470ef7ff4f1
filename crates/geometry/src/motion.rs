//! Obstacle motion: where a moving obstacle is at a time, as a translation of the shape the
//! scenario draws.
//!
//! Design choice: obstacles translate and never turn, and between the knots of their motion
//! they move at constant velocity. A robot that also moves at constant velocity between its own
//! breakpoints therefore moves along a straight segment *relative to the obstacle*, so whether
//! it meets a moving obstacle is the static question of whether that relative segment meets the
//! shape where it is drawn, which the judge already decides exactly for closed sets.

use glam::DVec2;

/// How an obstacle moves, as its offset from where its shape is drawn.
#[derive(Clone, Debug, PartialEq)]
pub enum Trajectory {
    /// Constant velocity from t = 0, world units per unit of time: the offset at t is `v · t`.
    Velocity(DVec2),
    /// Piecewise linear through `(t, offset)` knots of strictly increasing t ≥ 0, holding the
    /// first offset before the first knot and the last after the last.
    Knots(Vec<(f64, DVec2)>),
}

impl Trajectory {
    /// How far the obstacle is from where its shape is drawn at time `t`.
    pub fn offset(&self, t: f64) -> DVec2 {
        match self {
            Self::Velocity(v) => *v * t,
            Self::Knots(knots) => {
                let after = knots.partition_point(|&(tk, _)| tk <= t);
                match (after.checked_sub(1).map(|i| knots[i]), knots.get(after)) {
                    (None, Some(&(_, first))) => first,
                    (Some((_, last)), None) => last,
                    (Some((ta, a)), Some(&(tb, b))) => a.lerp(b, (t - ta) / (tb - ta)),
                    (None, None) => DVec2::ZERO,
                }
            }
        }
    }

    /// The times strictly between `t0` and `t1` at which the velocity changes, in order
    /// (without allocating: collision checks in time call it for every leg).
    pub fn breaks_within(&self, t0: f64, t1: f64) -> impl Iterator<Item = f64> + '_ {
        let knots: &[(f64, DVec2)] = match self {
            Self::Velocity(_) => &[],
            Self::Knots(knots) => knots,
        };
        knots
            .iter()
            .map(|&(t, _)| t)
            .filter(move |&t| t > t0 && t < t1)
    }

    /// The same motion as offsets from where the obstacle is at t = 0 (a map that draws its
    /// obstacles at t = 0 moves them by this).
    pub fn from_start(&self) -> Trajectory {
        match self {
            Self::Velocity(v) => Self::Velocity(*v),
            Self::Knots(knots) => {
                let at_start = self.offset(0.0);
                Self::Knots(knots.iter().map(|&(t, d)| (t, d - at_start)).collect())
            }
        }
    }

    /// The fastest it moves, world units per unit of time.
    pub fn top_speed(&self) -> f64 {
        match self {
            Self::Velocity(v) => v.length(),
            Self::Knots(knots) => knots
                .windows(2)
                .map(|w| (w[1].1 - w[0].1).length() / (w[1].0 - w[0].0))
                .fold(0.0, f64::max),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn knots_interpolate_and_hold_at_both_ends() {
        let path = Trajectory::Knots(vec![
            (1.0, DVec2::new(0.0, 0.0)),
            (3.0, DVec2::new(4.0, 0.0)),
            (4.0, DVec2::new(4.0, 2.0)),
        ]);
        assert_eq!(path.offset(0.0), DVec2::ZERO);
        assert_eq!(path.offset(2.0), DVec2::new(2.0, 0.0));
        assert_eq!(path.offset(3.0), DVec2::new(4.0, 0.0));
        assert_eq!(path.offset(3.5), DVec2::new(4.0, 1.0));
        assert_eq!(path.offset(9.0), DVec2::new(4.0, 2.0));
        let breaks = |t0, t1| path.breaks_within(t0, t1).collect::<Vec<_>>();
        assert_eq!(breaks(1.0, 3.5), [3.0]);
        assert_eq!(breaks(0.0, 5.0), [1.0, 3.0, 4.0]);
        assert_eq!(path.top_speed(), 2.0);
        let drift = Trajectory::Velocity(DVec2::new(3.0, -4.0));
        assert_eq!(drift.offset(2.0), DVec2::new(6.0, -8.0));
        assert_eq!(drift.breaks_within(0.0, 10.0).count(), 0);
        assert_eq!(drift.top_speed(), 5.0);
        assert_eq!(drift.from_start(), drift);
        // Held at its first knot before it, the obstacle is there at t = 0.
        let later = Trajectory::Knots(vec![
            (1.0, DVec2::new(0.0, 1.0)),
            (3.0, DVec2::new(0.0, 5.0)),
        ]);
        assert_eq!(
            later.from_start(),
            Trajectory::Knots(vec![(1.0, DVec2::ZERO), (3.0, DVec2::new(0.0, 4.0))])
        );
    }
}
