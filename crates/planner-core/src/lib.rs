//! The planner API of curvature-bench: what a planner implements, what it is given and what it
//! returns.
//!
//! - [`planner`]: the [`Planner`] trait, its parameters ([`PlannerConfig`]), options and budget.
//! - [`order`]: a cost ordered totally, for priority queues.
//! - [`outcome`]: the [`Outcome`] a planner returns, with its counters, graph and improvements.
//! - [`problem`]: the [`Problem`] a planner solves, with its collision [`World`].
//! - [`steer`]: how planners connect poses: straight or Dubins.
//! - [`step`]: steps and ranges given outright or as a share of the map's extent.
//! - [`shortcut`]: random shortcutting of a found path with the planner's own steering.
//! - [`replan`]: any planner among moving obstacles, replanned on the map frozen in time.
//! - [`trace`]: a planner's decisions as events ([`Probe`] counts and records them), for the
//!   step-through view.
//! - [`sampling`] and [`seed`]: random draws in a documented order, and the per-trial seeding
//!   rule (re-exported from `geometry`, where the scenario generators use them too).
//!
//! Design choice: a planner crate depends on this crate, `collision` (through [`World`] and its
//! nearest-neighbour structures) and `geometry`, never on the judge: a planner reports what it
//! did and found; whether that is a valid path, and how good, is the judge's to say.

pub mod order;
pub mod outcome;
pub mod planner;
pub mod problem;
pub mod replan;
pub mod shortcut;
pub mod steer;
pub mod step;
pub mod trace;

pub use geometry::{sampling, seed};
pub use results::{EdgeKind, Failure, Limit, Limits, StoppedBy, UnknownFailure};

pub use outcome::{Counters, Edge, Graph, Improvement, Outcome, Route, Status};
pub use planner::{Budget, Deadline, ParamError, PlanOptions, Planner, PlannerConfig};
pub use problem::Problem;
pub use replan::Replanning;
pub use steer::{Dubins, Steering, SteeringCurve, Straight};
pub use step::Step;
pub use trace::{Event, Probe, Trace};

pub use collision::{PointGrid, TimedWorld, World};
pub use geometry::{Aabb, Curve, DVec2, Obstacle, Oriented, Pose, Segment, State};
pub use rand_chacha::ChaCha8Rng;
