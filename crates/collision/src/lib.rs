//! The collision world planners query: every fast path of curvature-bench, behind narrow
//! interfaces.
//!
//! - [`segments`], [`arcs`]: the exact tests of a segment against a segment or a box, and of an
//!   arc against a point or a segment (out of the judge's reach: `geometry` holds only data).
//! - [`predicates`]: the exact segment and arc tests of each obstacle ([`Intersects`]) and the
//!   batched disk screen.
//! - `grid`: the column walk behind the occupancy-grid tests.
//! - [`world`]: the bounds and obstacles with a broad phase ([`World`]).
//! - [`nearest`]: an incremental nearest-neighbour grid for tree and roadmap planners
//!   ([`PointGrid`]).
//! - [`timed`]: the same checks in time, among obstacles that move ([`TimedWorld`]).
//!
//! Design choice: nothing that judges a path depends on this crate. The `judge` decides the same
//! questions with plain predicates of its own, so a bug here is committed by a planner and caught
//! by the judge; the agreement tests in `tests/judge_agreement.rs` hold the two against each other.

pub mod arcs;
mod grid;
pub mod nearest;
pub mod predicates;
pub mod segments;
pub mod timed;
pub mod world;

pub use nearest::PointGrid;
pub use predicates::Intersects;
pub use timed::TimedWorld;
pub use world::World;
