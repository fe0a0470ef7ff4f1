//! Test support shared by the crates' tests, and only ever a dev-dependency: no library's public
//! API carries it (the report's statistics live in the harness).
//!
//! - [`stats`]: running moments and the check that a reproduced mean agrees with a published
//!   one, for the planner crates' reproduction tests.
//! - [`shapes`]: small obstacles whose tangents and corners are exact, for unit tests.
//! - [`strategies`]: proptest strategies for points, obstacles of every kind and arcs, for the
//!   property tests of both sets of collision predicates (the planners' and the judge's).

pub mod shapes;
pub mod stats;
pub mod strategies;

pub use stats::{Moments, Reference, Z_999};
