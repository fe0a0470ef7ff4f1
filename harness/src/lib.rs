//! The harness: experiments (scenarios × planners × trials), the planner registry and the
//! commands of the `harness` binary.
//!
//! - [`registry`]: every planner the harness can run, by id, with its parameters.
//! - [`experiment`]: experiment files and their validation.
//! - [`validate`]: the `harness validate` command over scenario and experiment files.

pub mod experiment;
pub mod registry;
pub mod validate;
