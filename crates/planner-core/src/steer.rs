//! Steering: how a planner connects two poses, and how far apart it considers them.
//!
//! Every planner that joins poses does it through [`Steering`], so one planner type serves both a
//! point robot ([`Straight`]: segments, Euclidean distance) and a car-like vehicle ([`Dubins`]:
//! the shortest forward curve of bounded curvature, its length as the distance). A planner is
//! generic over its steering; the harness registers, for example, `rrt-connect` as the straight
//! instance and `rrt-connect-dubins` as the Dubins one.
//!
//! Design choice: a distance need not be symmetric (the Dubins distance is not: turning round
//! costs), so [`Steering::distance`] is always from the first pose to the second, the direction a
//! vehicle drives. Both distances are at least the Euclidean distance between the positions,
//! which is what lets a Euclidean index find the exact nearest pose under either
//! ([`collision::nearest`]'s users prune by it). A state measured against many others is prepared
//! once ([`Steering::prepare`]): for Dubins, its heading's sine and cosine, which are most of a
//! distance's cost besides its arctangents.
//!
//! Each steering has its own curve type ([`Steering::Curve`], behind [`SteeringCurve`]): a
//! [`Segment`] for straight steering, which is a start, a direction and a length (no heading,
//! no arctangent, no pieces to walk), and the general [`Curve`] for Dubins. Planners cut, check and
//! join them the same way; outputs take the general form ([`SteeringCurve::to_curve`]).

use std::f64::consts::TAU;

use rand_chacha::ChaCha8Rng;

use crate::outcome::{Counters, Outcome};
use crate::problem::Problem;
use collision::World;
use geometry::curve::{Curve, Oriented, Segment, State};
use geometry::dubins;
use geometry::sampling::{uniform, uniform_point};
use results::Failure;

/// The steering `problem` gives `S`, or the failed outcome saying what the problem lacks
/// ([`Failure::Unsupported`]), for a planner to return as it is.
pub fn steering_for<S: Steering>(problem: &Problem) -> Result<S, Box<Outcome>> {
    S::for_problem(problem).map_err(|why| {
        Box::new(Outcome::failed(
            Failure::Unsupported(why.to_string()),
            Counters::default(),
        ))
    })
}

/// Whether `s` counts as at the goal: the goal pose itself (steering distance zero) when the
/// steering uses headings, within the goal tolerance when it does not.
pub fn at_goal<S: Steering>(steering: &S, problem: &Problem, s: State) -> bool {
    let goal = State::of(problem.goal);
    if S::NEEDS_HEADINGS {
        steering.distance(s, goal) == 0.0
    } else {
        (s.position - goal.position).length() <= problem.goal_tolerance
    }
}

/// A uniform random state in the problem's bounds: position (x, then y), then, for a steering
/// that needs headings, a heading uniform in [0, 2π) (a third draw; none otherwise).
pub fn random_state<S: Steering>(rng: &mut ChaCha8Rng, problem: &Problem) -> State {
    let position = uniform_point(rng, problem.world.bounds());
    let heading = if S::NEEDS_HEADINGS {
        uniform(rng, 0.0, TAU)
    } else {
        0.0
    };
    State { position, heading }
}

/// How to connect poses.
pub trait Steering: Clone + Send + Sync + 'static {
    /// Whether the steering needs headings (and a turning radius) from the scenario.
    const NEEDS_HEADINGS: bool;

    /// Whether [`Self::distance`] is exactly the Euclidean distance between the positions, so a
    /// Euclidean nearest-neighbour query answers it directly.
    const EUCLIDEAN: bool;

    /// The steering for `problem`, or what the problem lacks for it.
    fn for_problem(problem: &Problem) -> Result<Self, &'static str>;

    /// The steering's curves.
    type Curve: SteeringCurve;

    /// The curve from `from` to `to`.
    fn connect(&self, from: State, to: State) -> Self::Curve;

    /// The length of [`Self::connect`]'s curve, at least the Euclidean distance.
    fn distance(&self, from: State, to: State) -> f64;

    /// A state with what the steering computes from it for every distance and curve (for
    /// Dubins, its heading's sine and cosine), computed once: a planner that measures one state
    /// against many (a nearest-neighbour query) keeps its vertices this way.
    type Prepared: Copy + Send + Sync;

    /// `state`, prepared.
    fn prepare(&self, state: State) -> Self::Prepared;

    /// The state a prepared state holds.
    fn state_of(prepared: &Self::Prepared) -> State;

    /// Where `curve` ends, prepared (reusing what the curve computed on the way).
    fn end(&self, curve: &Self::Curve) -> Self::Prepared;

    /// [`Self::distance`] between prepared states, bit for bit.
    fn prepared_distance(&self, from: &Self::Prepared, to: &Self::Prepared) -> f64;

    /// [`Self::connect`] between prepared states; `from`'s heading must lie in [0, 2π), as
    /// every curve's end does.
    fn prepared_connect(&self, from: &Self::Prepared, to: &Self::Prepared) -> Self::Curve;
}

/// What planners do with a steering's curves.
pub trait SteeringCurve: Copy + Send + Sync + 'static {
    /// Total length.
    fn length(&self) -> f64;

    /// The first `s` of the curve (all of it when `s` is at least its length).
    fn truncated(&self, s: f64) -> Self;

    /// The curve cut at arc length `s` (clamped to it): exactly [`Self::truncated`], and the
    /// rest, which starts where the first part ends.
    fn split(&self, s: f64) -> (Self, Self);

    /// The same points driven the other way.
    fn reversed(&self) -> Self;

    /// Whether the curve stays clear of every obstacle and inside the bounds, tested exactly.
    fn is_free(&self, world: &World) -> bool;

    /// The curve as the general [`Curve`] outputs carry.
    fn to_curve(&self) -> Curve;
}

impl SteeringCurve for Curve {
    fn length(&self) -> f64 {
        Curve::length(self)
    }

    fn truncated(&self, s: f64) -> Self {
        Curve::truncated(self, s)
    }

    fn split(&self, s: f64) -> (Self, Self) {
        Curve::split(self, s)
    }

    fn reversed(&self) -> Self {
        Curve::reversed(self)
    }

    fn is_free(&self, world: &World) -> bool {
        world.curve_free(self)
    }

    fn to_curve(&self) -> Curve {
        *self
    }
}

impl SteeringCurve for Segment {
    #[inline]
    fn length(&self) -> f64 {
        Segment::length(self)
    }

    #[inline]
    fn truncated(&self, s: f64) -> Self {
        Segment::truncated(self, s)
    }

    #[inline]
    fn split(&self, s: f64) -> (Self, Self) {
        Segment::split(self, s)
    }

    #[inline]
    fn reversed(&self) -> Self {
        Segment::reversed(self)
    }

    #[inline]
    fn is_free(&self, world: &World) -> bool {
        if self.length() > 0.0 {
            world.segment_free(self.start(), self.end())
        } else {
            world.point_free(self.start())
        }
    }

    #[inline]
    fn to_curve(&self) -> Curve {
        Segment::to_curve(self)
    }
}

/// Straight segments. A point robot has no heading: the states it reaches have heading 0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Straight;

impl Steering for Straight {
    const NEEDS_HEADINGS: bool = false;
    const EUCLIDEAN: bool = true;

    #[inline]
    fn for_problem(_: &Problem) -> Result<Self, &'static str> {
        Ok(Self)
    }

    type Curve = Segment;

    #[inline]
    fn connect(&self, from: State, to: State) -> Segment {
        Segment::new(from.position, to.position)
    }

    #[inline]
    fn distance(&self, from: State, to: State) -> f64 {
        (to.position - from.position).length()
    }

    type Prepared = State;

    #[inline]
    fn prepare(&self, state: State) -> State {
        state
    }

    #[inline]
    fn state_of(prepared: &State) -> State {
        *prepared
    }

    #[inline]
    fn end(&self, curve: &Segment) -> State {
        State {
            position: curve.end(),
            heading: 0.0,
        }
    }

    #[inline]
    fn prepared_distance(&self, from: &State, to: &State) -> f64 {
        self.distance(*from, *to)
    }

    #[inline]
    fn prepared_connect(&self, from: &State, to: &State) -> Segment {
        self.connect(*from, *to)
    }
}

/// Dubins curves of a minimum turning radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dubins {
    /// Minimum turning radius, positive.
    pub radius: f64,
}

impl Steering for Dubins {
    const NEEDS_HEADINGS: bool = true;
    const EUCLIDEAN: bool = false;

    fn for_problem(problem: &Problem) -> Result<Self, &'static str> {
        let radius = problem
            .turning_radius
            .ok_or("the scenario has no `turning_radius`")?;
        if problem.start.heading.is_none() || problem.goal.heading.is_none() {
            return Err("the scenario's start and goal need headings ([x, y, heading])");
        }
        Ok(Self { radius })
    }

    type Curve = Curve;

    fn connect(&self, from: State, to: State) -> Curve {
        dubins::shortest(from, to, self.radius)
    }

    fn distance(&self, from: State, to: State) -> f64 {
        dubins::distance(from, to, self.radius)
    }

    /// A state with its heading's sine and cosine: most of what a distance costs besides.
    type Prepared = Oriented;

    fn prepare(&self, state: State) -> Oriented {
        Oriented::of(state)
    }

    fn state_of(prepared: &Oriented) -> State {
        prepared.state()
    }

    fn end(&self, curve: &Curve) -> Oriented {
        curve.end_oriented()
    }

    fn prepared_distance(&self, from: &Oriented, to: &Oriented) -> f64 {
        dubins::distance_oriented(from, to, self.radius)
    }

    fn prepared_connect(&self, from: &Oriented, to: &Oriented) -> Curve {
        dubins::shortest_oriented(from, to, self.radius)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use geometry::sampling::uniform_point;
    use geometry::seed::trial_rng;
    use geometry::{Aabb, DVec2, Obstacle};

    fn v(x: f64, y: f64) -> DVec2 {
        DVec2::new(x, y)
    }

    /// The 3-4-5 segment, by hand: cut at 2 it ends at 2/5 of the way, (1.2, 1.6); the rest runs
    /// the remaining 3 to (3, 4); reversed, it runs from (3, 4) back along (−0.6, −0.8).
    #[test]
    fn a_segment_cut_and_reversed_by_hand() {
        let s = Segment::new(v(0.0, 0.0), v(3.0, 4.0));
        assert_eq!(s.length(), 5.0);
        let (first, rest) = s.split(2.0);
        assert_eq!((first.length(), rest.length()), (2.0, 3.0));
        assert!(first.end().distance(v(1.2, 1.6)) < 1e-15);
        assert_eq!(rest.start(), first.end());
        assert!(rest.end().distance(v(3.0, 4.0)) < 1e-15);
        assert_eq!(s.truncated(7.0), s);
        assert_eq!(s.truncated(-1.0).length(), 0.0);
        let back = s.reversed();
        assert!(back.start().distance(v(3.0, 4.0)) < 1e-15);
        assert!(back.end().distance(v(0.0, 0.0)) < 1e-15);
        // Coincident points: an empty segment, checked as its point.
        let world = World::new(
            Aabb::new(v(0.0, 0.0), v(10.0, 10.0)),
            vec![Obstacle::circle(v(5.0, 5.0), 1.0)],
        );
        assert_eq!(Segment::new(v(5.0, 5.5), v(5.0, 5.5)).length(), 0.0);
        assert!(!Segment::new(v(5.0, 5.5), v(5.0, 5.5)).is_free(&world));
        assert!(Segment::new(v(1.0, 1.0), v(1.0, 1.0)).is_free(&world));
        assert!(!Segment::new(v(0.0, 5.0), v(10.0, 5.0)).is_free(&world));
        assert!(Segment::new(v(0.0, 3.9), v(10.0, 3.9)).is_free(&world));
    }

    /// A segment is a straight one-piece curve in leaner form: the general curve it turns into
    /// starts and ends where it does, and the curve's own cuts and collision test give what the
    /// segment's give, bit for bit.
    #[test]
    fn a_segment_drives_as_a_straight_curve() {
        let bounds = Aabb::new(v(0.0, 0.0), v(20.0, 20.0));
        let world = World::new(
            bounds,
            vec![
                Obstacle::circle(v(6.0, 7.0), 2.5),
                Obstacle::circle(v(14.0, 12.0), 3.0),
                Obstacle::rect(v(3.0, 14.0), v(8.0, 16.0)),
            ],
        );
        let mut rng = trial_rng(5);
        let (mut free, mut blocked) = (0, 0);
        for _ in 0..2000 {
            let (a, b) = (
                uniform_point(&mut rng, &bounds),
                uniform_point(&mut rng, &bounds),
            );
            let s = uniform_point(&mut rng, &bounds).x;
            let segment = Segment::new(a, b);
            let curve = segment.to_curve();
            assert_eq!(segment.length(), curve.length());
            assert_eq!(
                (curve.start().position, curve.end().position),
                (a, segment.end())
            );
            let ((sf, sr), (cf, cr)) = (segment.split(s), curve.split(s));
            assert_eq!(sf.end(), cf.end().position);
            assert_eq!(sr.end(), cr.end().position);
            assert_eq!(segment.is_free(&world), world.curve_free(&curve));
            assert_eq!(sf.is_free(&world), world.curve_free(&cf));
            if segment.is_free(&world) {
                free += 1;
            } else {
                blocked += 1;
            }
        }
        assert!(
            free > 100 && blocked > 100,
            "{free} free, {blocked} blocked"
        );
    }
}
