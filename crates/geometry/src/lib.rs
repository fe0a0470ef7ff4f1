//! Pure geometry: the vocabulary every other crate of curvature-bench speaks, with no collision
//! fast path and no planner in it.
//!
//! - [`primitives`]: poses and boxes on `glam::DVec2`.
//! - [`arc`]: circular arcs.
//! - [`curve`]: curves of straight runs and arcs, the edges every planner draws.
//! - [`dubins`]: shortest paths of bounded curvature (all six Dubins words).
//! - [`shape`]: obstacle shapes (circle, rectangle, simple polygon, grid) as closed sets.
//! - [`grid`]: occupancy grids, whose blocked cells are closed squares.
//! - [`motion`]: how moving obstacles translate over time.
//! - [`trig`]: sine, cosine and arctangent, fast and the same bits on every platform.
//! - [`sampling`]: random draws in a documented order.
//! - [`seed`]: per-trial seeds and generators (the seeding rule of `docs/formats.md`).
//!
//! Design choice: the crates that decide collisions (the planners' `collision` and the `judge`)
//! both build on these types, and neither shares its predicates with the other, so this crate
//! holds what a shape *is* (its validation, box and point containment), never how a segment or
//! an arc is tested against it: those tests are `collision`'s, out of the judge's reach.

pub mod arc;
pub mod curve;
pub mod dubins;
pub mod grid;
pub mod motion;
pub mod primitives;
pub mod sampling;
pub mod seed;
pub mod shape;
pub mod trig;

pub use curve::{Curve, Oriented, Segment, State};
pub use grid::{Grid, GridError};
pub use motion::Trajectory;
pub use primitives::{Aabb, Pose};
pub use shape::{Circle, Obstacle, Polygon, PolygonError};

pub use glam::DVec2;
pub use rand_chacha::ChaCha8Rng;
