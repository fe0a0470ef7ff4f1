//! PRM, the probabilistic roadmap, and its family:
//!
//! - [`PrmCode`] (`prm-code`): exactly what the paper's original PRM script does, defects
//!   included.
//! - [`Prm`] (`prm`): standard PRM with exact edge checks, a query and a budget.
//! - [`SteeredPrm`] (`prm-dubins`): PRM for a car-like vehicle, through a
//!   [`planner_core::Steering`], on a directed roadmap.
//! - [`PrmStar`] (`prm-star`): PRM*, whose neighbour count grows with the roadmap, answering
//!   once its whole sample budget is drawn (and queried as it doubles, for its progress).
//! - [`FmtStar`] (`fmt-star`): FMT*, a tree marched over a batch of samples in order of
//!   cost-to-come, checking only each point's cheapest connection.
//!
//! All but FMT* answer the query with A* over the roadmap and the Euclidean heuristic:
//! [`shortest_path`] for undirected segment edges, [`shortest_path_by`] for `prm-dubins`'
//! directed curve edges.

mod code;
mod fair;
mod fmt;
mod search;
mod star;
mod steered;

pub use code::PrmCode;
pub use fair::Prm;
pub use fmt::FmtStar;
pub use search::{shortest_path, shortest_path_by};
pub use star::PrmStar;
pub use steered::SteeredPrm;
