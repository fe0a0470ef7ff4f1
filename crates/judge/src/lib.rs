//! The judge: whether a path is a valid solution, and what it measures, the same way for every
//! planner and independent of all of them.
//!
//! - [`validity`]: the path validator ([`validate_path`], [`validate_route`]).
//! - [`metrics`]: path metrics ([`PathMetrics`]).
//! - [`predicates`]: the judge's own collision predicates and distances.
//! - [`relative`]: a straight leg as seen from a moving obstacle, shared by the next two.
//! - [`spacetime`]: timed paths among moving obstacles ([`validate_timed`]).
//! - [`curves_in_time`]: a car's curves among moving obstacles ([`validate_curves_in_time`]).
//!
//! Design choice: the judge depends on `geometry` and `scenario` only. It cannot reach the
//! planners' collision world or their predicates, so it decides every collision with plain
//! predicates of its own; the agreement tests (in the `collision` crate, which may depend on
//! this one) hold the two implementations against each other.
//!
//! ```
//! use geometry::{DVec2, Pose};
//! use scenario::{Scenario, SourceFile};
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
//! let problem = Scenario::from_source(&SourceFile::new("demo.toml", text)).unwrap().problem;
//! // The straight line hits the circle; a detour along the bottom and right edges does not.
//! let straight = [problem.start, problem.goal];
//! assert!(judge::validate_path(&problem, &straight).is_err());
//! let detour = [problem.start, Pose::point(DVec2::new(9.0, 1.0)), problem.goal];
//! assert!(judge::validate_path(&problem, &detour).is_ok());
//! ```

pub mod curves_in_time;
pub mod metrics;
pub mod predicates;
pub mod relative;
pub mod spacetime;
pub mod validity;

pub use curves_in_time::{curve_clearance_over_time, validate_curves_in_time};
pub use metrics::PathMetrics;
pub use spacetime::{
    clearance_over_time, goal_covered, times_at_speed, validate_timed, validate_untimed,
};
pub use validity::{Violation, validate_path, validate_route};
