//! Scenario files and the problems they describe.
//!
//! - [`mod@file`]: the scenario file format, its validation, and [`Problem`], the plain data a
//!   planner and the judge both start from.
//! - [`source`]: TOML input with errors that name file, line, column and field, shared with the
//!   harness's experiment files.
//! - [`generate`]: random maps and problems from a seed.
//! - [`movingai`]: Moving AI grid benchmark files (`.map`, `.scen`).
//! - [`ros`]: ROS map_server occupancy maps (YAML and PGM).
//!
//! Design choice: a [`Problem`] is data only (bounds, obstacles, start, goal, tolerance, turning
//! radius). Planners build their collision world from it and the judge checks paths against it,
//! so this crate depends on geometry alone and the judge can depend on it without reaching any
//! planner's fast path.
//!
//! ```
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
//! let scenario = Scenario::from_source(&SourceFile::new("demo.toml", text)).unwrap();
//! assert_eq!(scenario.name, "demo");
//! assert_eq!(scenario.problem.obstacles.len(), 1);
//! ```

pub mod file;
pub mod generate;
pub mod movingai;
pub mod ros;
pub mod source;

pub use file::{Problem, Scenario, Timing};
pub use source::{Diagnostic, LoadError, LoadErrorKind, Location, SourceFile};
