//! The planner registry: every planner id the harness can run, with a one-line summary.
//!
//! Design choice: the registry is the only place that names concrete planner types; a new planner
//! is one entry here. The core and the planners know nothing of it.

/// One runnable planner.
#[derive(Clone, Copy, Debug)]
pub struct PlannerSpec {
    /// The id used in experiment files and outputs (`dccppa-code`, `rrt`, ...).
    pub id: &'static str,
    /// What it is, in one line.
    pub summary: &'static str,
}

/// Every registered planner, in display order. Planners arrive with their crates.
pub const PLANNERS: &[PlannerSpec] = &[];

/// The planner with this id.
pub fn find(id: &str) -> Option<&'static PlannerSpec> {
    PLANNERS.iter().find(|p| p.id == id)
}

/// The registered ids, comma-separated, for error messages.
pub fn known_ids() -> String {
    if PLANNERS.is_empty() {
        "none are registered yet".to_string()
    } else {
        PLANNERS.iter().map(|p| p.id).collect::<Vec<_>>().join(", ")
    }
}
