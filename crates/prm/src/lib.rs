//! PRM, the probabilistic roadmap, twice:
//!
//! - [`PrmCode`] (`prm-code`): exactly what the paper's original PRM script does, defects
//!   included.
//! - [`Prm`] (`prm`): standard PRM with exact edge checks, a query and a budget.
//! - [`PrmStar`] (`prm-star`): PRM*, whose neighbour count grows with the roadmap, queried once
//!   its whole sample budget is drawn.
//!
//! All answer the query with [`shortest_path`], A* over the roadmap with the Euclidean
//! heuristic.

mod code;
mod fair;
mod search;
mod star;

pub use code::PrmCode;
pub use fair::Prm;
pub use search::shortest_path;
pub use star::PrmStar;
