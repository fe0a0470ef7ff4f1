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
//! ([`crate::nearest`]'s users prune by it). A state measured against many others is prepared
//! once ([`Steering::prepare`]): for Dubins, its heading's sine and cosine, which are most of a
//! distance's cost besides its arctangents.

use std::f64::consts::TAU;

use rand_chacha::ChaCha8Rng;

use crate::curve::{Curve, Oriented, State};
use crate::dubins;
use crate::planner::{Counters, Failure, Outcome};
use crate::sampling::{uniform, uniform_point};
use crate::scenario::Problem;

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

    /// The curve from `from` to `to`.
    fn connect(&self, from: State, to: State) -> Curve;

    /// The length of [`Self::connect`]'s curve, at least the Euclidean distance.
    fn distance(&self, from: State, to: State) -> f64;

    /// A state with what the steering computes from it for every distance and curve (for
    /// Dubins, its heading's sine and cosine), computed once: a planner that measures one state
    /// against many (a nearest-neighbour query) keeps its vertices this way.
    type Prepared: Copy + Send + Sync;

    /// `state`, prepared.
    fn prepare(&self, state: State) -> Self::Prepared;

    /// The state `oriented` holds, prepared, reusing its direction (a curve's end has it).
    fn prepare_oriented(&self, oriented: Oriented) -> Self::Prepared;

    /// [`Self::distance`] between prepared states, bit for bit.
    fn prepared_distance(&self, from: &Self::Prepared, to: &Self::Prepared) -> f64;

    /// [`Self::connect`] between prepared states; `from`'s heading must lie in [0, 2π), as
    /// every curve's end does.
    fn prepared_connect(&self, from: &Self::Prepared, to: &Self::Prepared) -> Curve;
}

/// Straight segments; the heading of a pose is the direction it was reached from.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Straight;

impl Steering for Straight {
    const NEEDS_HEADINGS: bool = false;
    const EUCLIDEAN: bool = true;

    fn for_problem(_: &Problem) -> Result<Self, &'static str> {
        Ok(Self)
    }

    fn connect(&self, from: State, to: State) -> Curve {
        Curve::segment(from.position, to.position, from.heading)
    }

    fn distance(&self, from: State, to: State) -> f64 {
        (to.position - from.position).length()
    }

    type Prepared = State;

    fn prepare(&self, state: State) -> State {
        state
    }

    fn prepare_oriented(&self, oriented: Oriented) -> State {
        oriented.state()
    }

    fn prepared_distance(&self, from: &State, to: &State) -> f64 {
        self.distance(*from, *to)
    }

    fn prepared_connect(&self, from: &State, to: &State) -> Curve {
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

    fn prepare_oriented(&self, oriented: Oriented) -> Oriented {
        oriented
    }

    fn prepared_distance(&self, from: &Oriented, to: &Oriented) -> f64 {
        dubins::distance_oriented(from, to, self.radius)
    }

    fn prepared_connect(&self, from: &Oriented, to: &Oriented) -> Curve {
        dubins::shortest_oriented(from, to, self.radius)
    }
}
