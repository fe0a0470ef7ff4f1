//! Core of curvature-bench: everything planners and the harness share, and nothing that belongs
//! to one planner.
//!
//! - [`generate`]: random maps and problems from a seed.
//! - [`geometry`]: poses, boxes and segment primitives on `glam::DVec2`.
//! - [`arc`]: circular arcs and their exact predicates.
//! - [`curve`]: curves of straight runs and arcs, the edges every planner draws.
//! - [`dubins`]: shortest paths of bounded curvature (all six Dubins words).
//! - [`steer`]: how planners connect poses: straight or Dubins.
//! - [`obstacle`]: circles, rectangles and simple polygons with exact predicates.
//! - [`world`]: bounds plus obstacles, the collision queries planners call.
//! - [`scenario`]: scenario files, their validation, and the [`Problem`] a planner solves.
//! - [`source`]: TOML input with errors that name file, line, column and field.
//! - [`planner`]: the [`Planner`] trait and its [`Outcome`].
//! - [`sampling`]: random draws in a documented order.
//! - [`metrics`]: path metrics, the same for every planner.
//! - [`nearest`]: an incremental nearest-neighbour grid for tree and roadmap planners.
//! - [`validate`]: the independent path validator.
//! - [`seed`]: per-trial seeds and generators.
//! - [`shortcut`]: random shortcutting of a found path with the planner's own steering.
//! - [`stats`]: running moments and agreement with a published mean.
//! - [`trig`]: sine, cosine and arctangent, fast and the same bits on every platform.
//!
//! ```
//! use planner_core::{seed, Scenario, SourceFile, validate_path, Pose};
//!
//! let text = r#"
//! bounds = { min = [0, 0], max = [10, 10] }
//! start = [1, 1]
//! goal = [9, 9]
//! goal_tolerance = 0.1
//! [[obstacles]]
//! type = "circle"
//! center = [5, 5]
//! radius = 1
//! "#;
//! let scenario = Scenario::from_source(&SourceFile::new("demo.toml", text)).unwrap();
//! let problem = &scenario.problem;
//! // The straight line hits the circle; a detour along the bottom and right edges does not.
//! let straight = [problem.start, problem.goal];
//! assert!(validate_path(problem, &straight).is_err());
//! let detour = [problem.start, Pose::point(glam::DVec2::new(9.0, 1.0)), problem.goal];
//! assert!(validate_path(problem, &detour).is_ok());
//! assert_ne!(seed::trial_seed(7, 0), seed::trial_seed(7, 1));
//! ```

pub mod arc;
pub mod curve;
pub mod dubins;
pub mod generate;
pub mod geometry;
pub mod metrics;
pub mod nearest;
pub mod obstacle;
pub mod planner;
pub mod sampling;
pub mod scenario;
pub mod seed;
pub mod shortcut;
pub mod source;
pub mod stats;
pub mod steer;
pub mod trig;
pub mod validate;
pub mod world;

pub use curve::{Curve, Oriented, State};
pub use geometry::{Aabb, Pose};
pub use metrics::PathMetrics;
pub use obstacle::{Circle, Obstacle, Polygon};
pub use planner::{
    Counters, Deadline, Edge, EdgeKind, Failure, Graph, Outcome, ParamError, PlanOptions, Planner,
    PlannerConfig, Route, Status,
};
pub use scenario::{Problem, Scenario};
pub use source::{Diagnostic, LoadError, LoadErrorKind, Location, SourceFile};
pub use steer::{Dubins, Segment, Steering, SteeringCurve, Straight};
pub use validate::{Violation, validate_path};
pub use world::World;

pub use glam::DVec2;
pub use nearest::PointGrid;
pub use rand_chacha::ChaCha8Rng;
