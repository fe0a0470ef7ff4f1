//! Curves a vehicle drives between two poses: up to three pieces, each a straight run or an arc
//! of a fixed turning radius, as Dubins paths are made of.
//!
//! A [`Curve`] is stored as its start pose and its pieces' kinds and lengths (in world units);
//! positions along it are computed in closed form from the start of each piece, so the end pose
//! of a long path carries only the rounding of a few sines and cosines, never an integration's
//! drift. Every curved path a planner reports is made of these, checked by the planners' exact
//! collision test (`collision::World::curve_free`) and by the judge's own; a straight segment is
//! a one-piece curve (while planning, straight steering drives the leaner [`crate::Segment`],
//! which turns into one exactly).

use glam::DVec2;

use crate::arc::{Arc, wrap_angle};
use crate::primitives::Pose;
use crate::trig;

/// How the vehicle moves along a piece.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Motion {
    /// Turning counter-clockwise at the curve's radius.
    Left,
    /// Driving straight.
    Straight,
    /// Turning clockwise at the curve's radius.
    Right,
}

impl Motion {
    /// The letter used in Dubins words: `L`, `S` or `R`.
    pub fn letter(self) -> char {
        match self {
            Self::Left => 'L',
            Self::Straight => 'S',
            Self::Right => 'R',
        }
    }

    /// The same motion seen driving the curve backwards: left and right swap.
    fn mirrored(self) -> Self {
        match self {
            Self::Left => Self::Right,
            Self::Straight => Self::Straight,
            Self::Right => Self::Left,
        }
    }
}

/// One piece of a curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piece {
    /// Straight or turning.
    pub motion: Motion,
    /// Length along the piece, world units, non-negative.
    pub length: f64,
}

/// The filler of a curve's unused piece slots, so equal curves compare equal.
const NO_PIECE: Piece = Piece {
    motion: Motion::Straight,
    length: 0.0,
};

/// The geometry of one piece once placed: a segment or an arc.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Placed {
    /// A straight run from the first point to the second.
    Segment(DVec2, DVec2),
    /// A circular arc.
    Arc(Arc),
}

/// A position and a heading: where a curve starts or ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// Position.
    pub position: DVec2,
    /// Heading, radians counter-clockwise from +x.
    pub heading: f64,
}

impl State {
    /// A state from a pose, taking a missing heading as 0.
    pub fn of(pose: Pose) -> Self {
        Self {
            position: pose.position,
            heading: pose.heading.unwrap_or(0.0),
        }
    }

    /// The state as a pose with its heading.
    pub fn pose(self) -> Pose {
        Pose::with_heading(self.position, self.heading)
    }

    /// The same state, its heading in [0, 2π).
    pub fn wrapped(self) -> Self {
        Self {
            position: self.position,
            heading: wrap_angle(self.heading),
        }
    }

    /// The same place facing the other way.
    #[inline]
    pub fn flipped(self) -> Self {
        Self {
            position: self.position,
            heading: wrap_angle(self.heading + std::f64::consts::PI),
        }
    }

    /// Where `length` along `motion` from here leads, at turning radius `radius`.
    pub fn advance(self, motion: Motion, length: f64, radius: f64) -> Self {
        Oriented::of(self).advance(motion, length, radius).state
    }
}

/// A state with its heading's direction (cos, sin), so driving a run of pieces takes each sine
/// and cosine once (a straight piece none, an arc those of its end heading), and a state
/// measured against many others (`planner_core::Steering::prepare`) takes them once. The direction
/// is the sine and cosine of the heading bit for bit, except along a straight segment
/// ([`crate::Segment`]), whose direction is the segment's own.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Oriented {
    state: State,
    direction: DVec2,
}

impl Oriented {
    /// `state` with the sine and cosine of its heading.
    pub fn of(state: State) -> Self {
        let (sin, cos) = trig::sin_cos(state.heading);
        Self {
            state,
            direction: DVec2::new(cos, sin),
        }
    }

    /// `state` with `direction` as its heading's (cos, sin), taken as given.
    pub(crate) fn with_direction(state: State, direction: DVec2) -> Self {
        Self { state, direction }
    }

    /// The state.
    pub fn state(&self) -> State {
        self.state
    }

    /// The heading's direction, (cos, sin).
    pub fn direction(&self) -> DVec2 {
        self.direction
    }

    fn advance(self, motion: Motion, length: f64, radius: f64) -> Self {
        let State { position, heading } = self.state;
        let (cos0, sin0) = (self.direction.x, self.direction.y);
        // The end heading is wrapped before its sine and cosine are taken, so the direction is
        // bit for bit what `Oriented::of` gives the end state.
        let turned = |heading: f64, offset: fn(f64, f64, f64, f64) -> DVec2| {
            let heading = wrap_angle(heading);
            let (sin1, cos1) = trig::sin_cos(heading);
            Self {
                state: State {
                    position: position + radius * offset(sin0, cos0, sin1, cos1),
                    heading,
                },
                direction: DVec2::new(cos1, sin1),
            }
        };
        match motion {
            Motion::Straight => Self {
                state: State {
                    position: position + length * self.direction,
                    heading,
                },
                direction: self.direction,
            },
            Motion::Left => turned(heading + length / radius, |s0, c0, s1, c1| {
                DVec2::new(s1 - s0, c0 - c1)
            }),
            Motion::Right => turned(heading - length / radius, |s0, c0, s1, c1| {
                DVec2::new(s0 - s1, c1 - c0)
            }),
        }
    }
}

/// A curve of at most three pieces from a start state, turning at a fixed radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Curve {
    start: State,
    /// The start heading's direction (cos, sin), computed once.
    direction: DVec2,
    radius: f64,
    pieces: [Piece; 3],
    count: usize,
}

impl Curve {
    /// A curve from `start` through `pieces` (at most three) turning at `radius` (unused when
    /// every piece is straight).
    pub fn new(start: State, radius: f64, pieces: &[Piece]) -> Self {
        Self::from_oriented(Oriented::of(start.wrapped()), radius, pieces)
    }

    /// [`Self::new`] from a start whose heading is in [0, 2π) and whose direction is at hand.
    pub(crate) fn from_oriented(start: Oriented, radius: f64, pieces: &[Piece]) -> Self {
        assert!(pieces.len() <= 3, "a curve has at most three pieces");
        let mut stored = [NO_PIECE; 3];
        stored[..pieces.len()].copy_from_slice(pieces);
        Self {
            start: start.state,
            direction: start.direction,
            radius,
            pieces: stored,
            count: pieces.len(),
        }
    }

    /// The straight segment from `a` to `b`, heading along it (along +x when `a == b`): the
    /// one-piece curve of [`Segment`]. Its direction is the segment's own, so driving it takes
    /// no sine or cosine.
    pub fn segment(a: DVec2, b: DVec2) -> Self {
        Segment::new(a, b).to_curve()
    }

    fn start_moving(&self) -> Oriented {
        Oriented {
            state: self.start,
            direction: self.direction,
        }
    }

    /// The start state.
    pub fn start(&self) -> State {
        self.start
    }

    /// The turning radius.
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The pieces in driving order.
    pub fn pieces(&self) -> &[Piece] {
        &self.pieces[..self.count]
    }

    /// Total length.
    pub fn length(&self) -> f64 {
        self.pieces().iter().map(|p| p.length).sum()
    }

    /// The state at arc length `s` from the start, clamped to the curve.
    pub fn state_at(&self, s: f64) -> State {
        let mut at = self.start_moving();
        let mut left = s.max(0.0);
        for piece in self.pieces() {
            let run = left.min(piece.length);
            at = at.advance(piece.motion, run, self.radius);
            left -= run;
            if left <= 0.0 {
                break;
            }
        }
        at.state
    }

    /// The end state.
    pub fn end(&self) -> State {
        self.end_oriented().state
    }

    /// The end state with its heading's direction.
    pub fn end_oriented(&self) -> Oriented {
        self.pieces().iter().fold(self.start_moving(), |at, piece| {
            at.advance(piece.motion, piece.length, self.radius)
        })
    }

    /// The first `s` of the curve (all of it when `s` is at least its length).
    pub fn truncated(&self, s: f64) -> Self {
        let mut cut = *self;
        let mut left = s.max(0.0);
        cut.pieces = [NO_PIECE; 3];
        cut.count = 0;
        for piece in self.pieces() {
            let run = left.min(piece.length);
            cut.pieces[cut.count] = Piece {
                motion: piece.motion,
                length: run,
            };
            cut.count += 1;
            left -= run;
            if left <= 0.0 {
                break;
            }
        }
        cut
    }

    /// The curve cut at arc length `s` (clamped to it): the first `s`, exactly
    /// [`Self::truncated`], and the rest, which starts where the first ends (heading and
    /// direction included) and is empty when `s` reaches the end.
    pub fn split(&self, s: f64) -> (Self, Self) {
        let mut at = self.start_moving();
        let mut left = s.max(0.0);
        let mut rest = [NO_PIECE; 3];
        let mut count = 0;
        let mut cut = None;
        for piece in self.pieces() {
            if cut.is_some() {
                rest[count] = *piece;
                count += 1;
                continue;
            }
            let run = left.min(piece.length);
            at = at.advance(piece.motion, run, self.radius);
            left -= run;
            if left <= 0.0 {
                cut = Some(at);
                if piece.length > run {
                    rest[count] = Piece {
                        motion: piece.motion,
                        length: piece.length - run,
                    };
                    count += 1;
                }
            }
        }
        let tail = Self::from_oriented(cut.unwrap_or(at), self.radius, &rest[..count]);
        (self.truncated(s), tail)
    }

    /// The same points driven the other way: from the end, facing backwards, pieces in reverse
    /// order with left and right swapped.
    pub fn reversed(&self) -> Self {
        let mut back = *self;
        let start = Oriented::of(self.end().flipped());
        back.start = start.state;
        back.direction = start.direction;
        for (to, from) in back.pieces[..self.count]
            .iter_mut()
            .zip(self.pieces().iter().rev())
        {
            *to = Piece {
                motion: from.motion.mirrored(),
                length: from.length,
            };
        }
        back
    }

    /// The largest curvature along the curve: 1/radius if it turns at all, else 0.
    pub fn max_curvature(&self) -> f64 {
        if self
            .pieces()
            .iter()
            .any(|p| p.motion != Motion::Straight && p.length > 0.0)
        {
            1.0 / self.radius
        } else {
            0.0
        }
    }

    /// Each non-empty piece placed in the plane, in driving order.
    pub fn placed(&self) -> impl Iterator<Item = Placed> + '_ {
        let mut at = self.start_moving();
        self.pieces()
            .iter()
            .filter(|p| p.length > 0.0)
            .map(move |piece| {
                let from = at;
                at = from.advance(piece.motion, piece.length, self.radius);
                let (from, (cos, sin)) = (from.state, (from.direction.x, from.direction.y));
                match piece.motion {
                    Motion::Straight => Placed::Segment(from.position, at.state.position),
                    Motion::Left => Placed::Arc(Arc {
                        center: from.position + self.radius * DVec2::new(-sin, cos),
                        radius: self.radius,
                        start_angle: from.heading - std::f64::consts::FRAC_PI_2,
                        sweep: piece.length / self.radius,
                    }),
                    Motion::Right => Placed::Arc(Arc {
                        center: from.position + self.radius * DVec2::new(sin, -cos),
                        radius: self.radius,
                        start_angle: from.heading + std::f64::consts::FRAC_PI_2,
                        sweep: -piece.length / self.radius,
                    }),
                }
            })
    }

    /// Poses along the curve, start and end included, no further apart (along the curve) than
    /// `spacing`: every piece is cut into equal steps, so piece ends are always among them.
    pub fn sample(&self, spacing: f64, out: &mut Vec<Pose>) {
        self.each_sample(spacing, |pose, _| out.push(pose));
    }

    /// [`Self::sample`] with each pose's length along the curve from its start.
    pub fn sample_along(&self, spacing: f64, out: &mut Vec<(Pose, f64)>) {
        self.each_sample(spacing, |pose, along| out.push((pose, along)));
    }

    fn each_sample(&self, spacing: f64, mut visit: impl FnMut(Pose, f64)) {
        visit(self.start.pose(), 0.0);
        let mut at = self.start_moving();
        let mut before = 0.0;
        for piece in self.pieces().iter().filter(|p| p.length > 0.0) {
            let steps = (piece.length / spacing).ceil().max(1.0) as usize;
            for k in 1..=steps {
                let run = piece.length * k as f64 / steps as f64;
                visit(
                    at.advance(piece.motion, run, self.radius).state.pose(),
                    before + run,
                );
            }
            at = at.advance(piece.motion, piece.length, self.radius);
            before += piece.length;
        }
    }

    /// The word of the curve's motions, such as `LSR`.
    pub fn word(&self) -> String {
        self.pieces().iter().map(|p| p.motion.letter()).collect()
    }
}

/// A straight steering's curve: a start, a unit direction and a length, so its points are
/// `start + s · direction`, bit for bit the arithmetic of a straight [`Curve`] piece.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    start: DVec2,
    direction: DVec2,
    length: f64,
}

impl Segment {
    /// The segment from `a` to `b` (of length zero, pointing along +x, when they coincide).
    #[inline]
    pub fn new(a: DVec2, b: DVec2) -> Self {
        let d = b - a;
        let length = d.length();
        let direction = if length == 0.0 { DVec2::X } else { d / length };
        Self {
            start: a,
            direction,
            length,
        }
    }

    /// The start point.
    #[inline]
    pub fn start(&self) -> DVec2 {
        self.start
    }

    /// The end point, `start + length · direction` (within rounding of the `b` it was made to).
    #[inline]
    pub fn end(&self) -> DVec2 {
        self.start + self.length * self.direction
    }

    #[inline]
    /// The length.
    pub fn length(&self) -> f64 {
        self.length
    }

    #[inline]
    /// The first `s` of it (clamped to [0, length]).
    pub fn truncated(&self, s: f64) -> Self {
        Self {
            length: s.max(0.0).min(self.length),
            ..*self
        }
    }

    #[inline]
    /// The first `s` of it and the rest.
    pub fn split(&self, s: f64) -> (Self, Self) {
        let first = self.truncated(s);
        let rest = Self {
            start: first.end(),
            direction: self.direction,
            length: self.length - first.length,
        };
        (first, rest)
    }

    #[inline]
    /// The same segment driven the other way.
    pub fn reversed(&self) -> Self {
        Self {
            start: self.end(),
            direction: -self.direction,
            length: self.length,
        }
    }

    #[inline]
    /// The general one-piece [`Curve`] it is.
    pub fn to_curve(&self) -> Curve {
        let heading = wrap_angle(crate::trig::atan2(self.direction.y, self.direction.x));
        Curve::from_oriented(
            Oriented::with_direction(
                State {
                    position: self.start,
                    heading,
                },
                self.direction,
            ),
            f64::INFINITY,
            &[Piece {
                motion: Motion::Straight,
                length: self.length,
            }],
        )
    }
}

#[cfg(test)]
mod tests {
    use std::f64::consts::{FRAC_PI_2, PI};

    use super::*;

    fn state(x: f64, y: f64, heading: f64) -> State {
        State {
            position: DVec2::new(x, y),
            heading,
        }
    }

    fn close(a: State, b: State) -> bool {
        (a.position - b.position).length() < 1e-12
            && crate::arc::signed_angle(a.heading - b.heading).abs() < 1e-12
    }

    fn piece(motion: Motion, length: f64) -> Piece {
        Piece { motion, length }
    }

    #[test]
    fn quarter_turns_by_hand() {
        // From the origin facing +x, a left quarter turn of radius 2 ends at (2, 2) facing +y;
        // a right one at (2, -2) facing -y.
        let left = Curve::new(state(0.0, 0.0, 0.0), 2.0, &[piece(Motion::Left, PI)]);
        assert!(close(left.end(), state(2.0, 2.0, FRAC_PI_2)));
        let right = Curve::new(state(0.0, 0.0, 0.0), 2.0, &[piece(Motion::Right, PI)]);
        assert!(close(right.end(), state(2.0, -2.0, -FRAC_PI_2)));
        // Left quarter, 3 straight, right quarter: (2, 2) then (2, 5) then (4, 7) facing +x.
        let lsr = Curve::new(
            state(0.0, 0.0, 0.0),
            2.0,
            &[
                piece(Motion::Left, PI),
                piece(Motion::Straight, 3.0),
                piece(Motion::Right, PI),
            ],
        );
        assert!(close(lsr.end(), state(4.0, 7.0, 0.0)));
        assert!(close(lsr.state_at(PI + 1.5), state(2.0, 3.5, FRAC_PI_2)));
        assert_eq!(lsr.length(), 2.0 * PI + 3.0);
        assert_eq!(lsr.word(), "LSR");
        assert_eq!(lsr.max_curvature(), 0.5);
    }

    /// A split gives the truncation and a rest that starts exactly at its end and drives on along
    /// the same curve, at every cut: inside a piece, on a piece boundary, at and past the end.
    #[test]
    fn a_split_is_the_truncation_and_the_rest() {
        let lsr = Curve::new(
            state(1.0, -1.0, 0.3),
            2.0,
            &[
                piece(Motion::Left, PI),
                piece(Motion::Straight, 3.0),
                piece(Motion::Right, PI),
            ],
        );
        for cut in [
            0.0,
            1.0,
            PI,
            PI + 2.0,
            PI + 3.0,
            2.0 * PI + 2.9,
            lsr.length(),
            99.0,
        ] {
            let (head, rest) = lsr.split(cut);
            assert_eq!(head, lsr.truncated(cut), "cut {cut}");
            assert_eq!(head.end(), rest.start(), "cut {cut}");
            let done = cut.min(lsr.length());
            assert!(
                (rest.length() - (lsr.length() - done)).abs() < 1e-12,
                "cut {cut}"
            );
            for u in [0.0, 0.5, 2.0, 5.0] {
                assert!(
                    close(rest.state_at(u), lsr.state_at(done + u)),
                    "cut {cut}, u {u}"
                );
            }
            assert!(close(rest.end(), lsr.end()));
        }
        let (_, empty) = lsr.split(lsr.length());
        assert!(empty.pieces().is_empty());
    }

    #[test]
    fn reversal_and_truncation() {
        let lsr = Curve::new(
            state(1.0, -1.0, 0.3),
            1.5,
            &[
                piece(Motion::Left, 1.0),
                piece(Motion::Straight, 2.0),
                piece(Motion::Right, 0.7),
            ],
        );
        let back = lsr.reversed();
        assert_eq!(back.word(), "LSR");
        assert!(close(back.start(), lsr.end().flipped()));
        assert!(close(back.end(), lsr.start().flipped()));
        assert!(close(
            back.state_at(0.7).flipped(),
            lsr.state_at(lsr.length() - 0.7)
        ));
        let head = lsr.truncated(1.5);
        assert!((head.length() - 1.5).abs() < 1e-15);
        assert!(close(head.end(), lsr.state_at(1.5)));
        assert_eq!(lsr.truncated(99.0), lsr);
    }

    #[test]
    fn placed_pieces_join_up() {
        let rsl = Curve::new(
            state(0.0, 0.0, 2.0),
            1.0,
            &[
                piece(Motion::Right, 2.5),
                piece(Motion::Straight, 1.0),
                piece(Motion::Left, 4.0),
            ],
        );
        let mut at = rsl.start().position;
        for placed in rsl.placed() {
            let (a, b) = match placed {
                Placed::Segment(a, b) => (a, b),
                Placed::Arc(arc) => (arc.start(), arc.end()),
            };
            assert!((a - at).length() < 1e-12);
            at = b;
        }
        assert!((at - rsl.end().position).length() < 1e-12);
        let mut poses = Vec::new();
        rsl.sample(0.1, &mut poses);
        assert_eq!(poses.len(), 1 + 25 + 10 + 40);
        assert!((poses.last().unwrap().position - at).length() < 1e-12);
    }

    #[test]
    fn a_segment_is_a_straight_curve() {
        let s = Curve::segment(DVec2::new(1.0, 1.0), DVec2::new(4.0, 5.0));
        assert_eq!(s.length(), 5.0);
        assert_eq!(s.max_curvature(), 0.0);
        assert!((s.end().position - DVec2::new(4.0, 5.0)).length() < 1e-14);
        let still = Curve::segment(DVec2::ONE, DVec2::ONE);
        assert_eq!((still.length(), still.start().heading), (0.0, 0.0));
    }
}
