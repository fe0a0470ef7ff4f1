//! A car among moving obstacles: a path of curves (Dubins arcs and straight runs) driven at top
//! speed from t = 0, judged in space and time, and its least distance to the obstacles over time.
//!
//! Design choice: an obstacle translates at constant velocity between its knots, so relative to
//! it a straight run is a straight segment (decided exactly, as in [`crate::relative`]) and an
//! arc is a trochoid, for which the judge knows no closed form. It decides arcs by a certified
//! search instead. Over a stretch of duration `w` in which the obstacle keeps one velocity, the
//! relative place `q(t)` has the arc's acceleration, `speed² / ρ`, so it strays from its chord
//! by at most `w² · speed² / (8ρ)`: a chord farther than that from the shape proves the stretch
//! free, and the rest is halved, earliest half first. A stretch a millionth of the arc's
//! duration long ([`TIME_SLACK`]) whose chord is still within the bound (by then a few 1e-12 of
//! the radius) is a contact, and its start the first contact: touching is a collision, as
//! everywhere. The least distance over time is the same search as a branch and bound, to
//! [`CONTACT_SLACK`] of the map's size, and never above the truth. Obstacles that do not move
//! are judged with the exact static arc tests ([`crate::validate_route`]) and distances.

use geometry::arc::Arc;
use geometry::curve::Placed;
use geometry::{Curve, DVec2, Obstacle, Pose, Trajectory};
use scenario::Problem;

use crate::predicates::{arc_distance, segment_distance, segment_meets};
use crate::relative::{first_contact, relative_stretches, steady_stretches};
use crate::validity::{Violation, validate_route};

/// Resolution of the least distance over time on an arc, relative to the map's size.
pub const CONTACT_SLACK: f64 = 1e-9;

/// Resolution of a first contact on an arc, relative to the arc's duration.
pub const TIME_SLACK: f64 = 1e-6;

/// One piece of a driven curve: where it runs and when.
#[derive(Clone, Copy, Debug)]
struct TimedPiece {
    piece: Placed,
    t0: f64,
    t1: f64,
}

/// The pieces of `curves` driven at `speed` from t = 0, each with the index of its curve.
fn timed_pieces(curves: &[Curve], speed: f64) -> Vec<(usize, TimedPiece)> {
    let mut t = 0.0;
    let mut out = Vec::new();
    for (i, curve) in curves.iter().enumerate() {
        for piece in curve.placed() {
            let length = match piece {
                Placed::Segment(a, b) => (b - a).length(),
                Placed::Arc(arc) => arc.length(),
            };
            let t1 = t + length / speed;
            out.push((i, TimedPiece { piece, t0: t, t1 }));
            t = t1;
        }
    }
    out
}

/// An arc driven at constant speed from `t0` to `t1`, relative to an obstacle moving by
/// `motion`.
struct ArcInTime<'a> {
    arc: Arc,
    t0: f64,
    t1: f64,
    motion: &'a Trajectory,
}

impl ArcInTime<'_> {
    /// The robot's place relative to the obstacle's drawn place at time `t`.
    fn relative_at(&self, t: f64) -> DVec2 {
        let share = if self.t1 > self.t0 {
            (t - self.t0) / (self.t1 - self.t0)
        } else {
            0.0
        };
        let angle = self.arc.start_angle + self.arc.sweep * share;
        self.arc.point_at_angle(angle) - self.motion.offset(t)
    }

    /// How far the relative place can stray from its chord over a stretch of duration `w` in
    /// which the obstacle keeps one velocity: its acceleration is the arc's, `v² / ρ`, with
    /// `v = length / duration`.
    fn stray(&self, w: f64) -> f64 {
        let duration = self.t1 - self.t0;
        if duration <= 0.0 {
            return 0.0;
        }
        let v = self.arc.length() / duration;
        w * w * v * v / (8.0 * self.arc.radius)
    }

    /// The first time the robot touches `shape` on the arc, if it does (to [`TIME_SLACK`] of
    /// the arc's duration).
    fn first_contact(&self, shape: &Obstacle) -> Option<f64> {
        let slack = TIME_SLACK * (self.t1 - self.t0);
        steady_stretches(self.motion, self.t0, self.t1)
            .into_iter()
            .find_map(|(a, b)| {
                let ends = ((a, self.relative_at(a)), (b, self.relative_at(b)));
                self.contact_within(shape, ends.0, ends.1, slack)
            })
    }

    /// [`Self::first_contact`] within one steady stretch, from its ends' relative places.
    fn contact_within(
        &self,
        shape: &Obstacle,
        (ta, qa): (f64, DVec2),
        (tb, qb): (f64, DVec2),
        slack: f64,
    ) -> Option<f64> {
        let bound = self.stray(tb - ta);
        if segment_distance(shape, qa, qb) > bound {
            return None;
        }
        if tb - ta <= slack {
            return Some(ta);
        }
        let tm = 0.5 * (ta + tb);
        let qm = self.relative_at(tm);
        self.contact_within(shape, (ta, qa), (tm, qm), slack)
            .or_else(|| self.contact_within(shape, (tm, qm), (tb, qb), slack))
    }

    /// The least distance from the robot to `shape` over the arc, to [`CONTACT_SLACK`] of
    /// `scale`, lowering `best`: a branch and bound on the same stray bound.
    fn least_distance(&self, shape: &Obstacle, scale: f64, best: &mut f64) {
        let slack = CONTACT_SLACK * scale;
        for (a, b) in steady_stretches(self.motion, self.t0, self.t1) {
            let (qa, qb) = (self.relative_at(a), self.relative_at(b));
            for q in [qa, qb] {
                *best = best.min(segment_distance(shape, q, q));
            }
            self.least_within(shape, (a, qa), (b, qb), slack, best);
        }
    }

    fn least_within(
        &self,
        shape: &Obstacle,
        (ta, qa): (f64, DVec2),
        (tb, qb): (f64, DVec2),
        slack: f64,
        best: &mut f64,
    ) {
        let bound = self.stray(tb - ta);
        let chord = segment_distance(shape, qa, qb);
        if chord - bound >= *best {
            return;
        }
        if bound <= slack {
            // The least distance here is within the bound of the chord's.
            *best = best.min((chord - bound).max(0.0));
            return;
        }
        let tm = 0.5 * (ta + tb);
        let qm = self.relative_at(tm);
        *best = best.min(segment_distance(shape, qm, qm));
        self.least_within(shape, (ta, qa), (tm, qm), slack, best);
        self.least_within(shape, (tm, qm), (tb, qb), slack, best);
    }
}

/// When the robot first touches moving obstacle `shape` on `piece`, if it does.
fn piece_contact(piece: &TimedPiece, shape: &Obstacle, motion: &Trajectory) -> Option<f64> {
    match piece.piece {
        Placed::Segment(a, b) => relative_stretches((a, piece.t0), (b, piece.t1), Some(motion))
            .iter()
            .find(|s| segment_meets(shape, s.from, s.to))
            .map(|s| first_contact(shape, s)),
        Placed::Arc(arc) => ArcInTime {
            arc,
            t0: piece.t0,
            t1: piece.t1,
            motion,
        }
        .first_contact(shape),
    }
}

/// The map's size, the scale of [`CONTACT_SLACK`].
fn scale(problem: &Problem) -> f64 {
    problem.bounds.size().max_element().max(1.0)
}

/// Checks a path of curves (`curves[i]` from `path[i]` to `path[i + 1]`) driven at the
/// problem's top speed from t = 0: [`validate_route`]'s checks with the obstacles that do not
/// move, then every moving obstacle in time. A contact is reported on the first piece that has
/// one, at the earliest of its obstacles' first contacts.
pub fn validate_curves_in_time(
    problem: &Problem,
    path: &[Pose],
    curves: &[Curve],
) -> Result<(), Violation> {
    validate_route(problem, path, curves)?;
    let Some(timing) = &problem.timing else {
        return Ok(());
    };
    for (segment, piece) in timed_pieces(curves, timing.speed) {
        let first = timing
            .motions
            .iter()
            .filter_map(|(obstacle, motion)| {
                let time = piece_contact(&piece, &problem.obstacles[*obstacle], motion)?;
                Some((*obstacle, time))
            })
            .min_by(|a, b| a.1.total_cmp(&b.1));
        if let Some((obstacle, time)) = first {
            return Err(Violation::MovingCollision {
                segment,
                obstacle,
                time,
            });
        }
    }
    Ok(())
}

/// The least distance over time from the robot driving `curves` at `speed` from t = 0 to any
/// obstacle: exact to the obstacles that do not move and along straight runs, to
/// [`CONTACT_SLACK`] of the map's size (and never above the truth) on arcs near moving ones;
/// infinity with no obstacles.
pub fn curve_clearance_over_time(problem: &Problem, curves: &[Curve], speed: f64) -> f64 {
    let scale = scale(problem);
    let mut least = f64::INFINITY;
    for (_, piece) in timed_pieces(curves, speed) {
        for (i, shape) in problem.obstacles.iter().enumerate() {
            let motion = problem.motion_of(i);
            match (piece.piece, motion) {
                (Placed::Segment(a, b), _) => {
                    for s in relative_stretches((a, piece.t0), (b, piece.t1), motion) {
                        least = least.min(segment_distance(shape, s.from, s.to));
                    }
                }
                (Placed::Arc(arc), None) => least = least.min(arc_distance(shape, &arc)),
                (Placed::Arc(arc), Some(motion)) => ArcInTime {
                    arc,
                    t0: piece.t0,
                    t1: piece.t1,
                    motion,
                }
                .least_distance(shape, scale, &mut least),
            }
        }
    }
    least
}
