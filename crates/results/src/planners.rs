//! The planners of a run as `meta.json` records them: each entry's id, label, kind, steering
//! and every parameter it ran with.
//!
//! Design choice: kinds and steering are labels here, chosen by the registry that builds the
//! planners; a reader of the results needs the words, never the planner types.

use serde::{Deserialize, Serialize};

use crate::Sweep;

/// The `id` of an imported planner in `meta.json`: no planner of the registry, so such rows
/// cannot be replayed, only reported.
pub const IMPORTED_ID: &str = "ompl";

/// What a planner is there for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Kind {
    /// The paper's original code, defects included, reporting the counts that code reports.
    AsCoded,
    /// One of the paper's planners as a fair planner: exact checks, a goal test, a budget.
    Fair,
    /// A planner the field uses, set beside the paper's (RRT-Connect, RRT*, PRM*, ...).
    Standard,
    /// An oracle: an exact planner whose answer is the optimum the others are measured against
    /// (`grid-astar`, `visibility`), shown apart from the contestants.
    Reference,
}

/// How a planner joins poses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SteeringKind {
    /// Straight segments for a point robot.
    Point,
    /// Dubins curves for a car of the scenario's turning radius.
    Dubins,
}

impl Kind {
    /// The name `meta.json` and `harness planners` use.
    pub fn name(self) -> &'static str {
        match self {
            Self::AsCoded => "as-coded",
            Self::Fair => "fair",
            Self::Standard => "standard",
            Self::Reference => "reference",
        }
    }
}

impl SteeringKind {
    /// The name `meta.json` and `harness planners` use.
    pub fn name(self) -> &'static str {
        match self {
            Self::Point => "point",
            Self::Dubins => "dubins",
        }
    }
}

/// One planner of an experiment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlannerEntry {
    /// Registry id.
    pub id: String,
    /// Name in outputs (the `planner` column); defaults to the id, unique within an experiment.
    pub label: String,
    /// The registry's word on what it is: as coded, fair or reference.
    pub kind: Kind,
    /// Point or Dubins.
    pub steering: SteeringKind,
    /// Every parameter the planner runs with: the file's values over the defaults.
    pub params: toml::Table,
    /// The names of the scenarios it runs on; empty means every scenario of the experiment.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub scenarios: Vec<String>,
    /// For a variant of a list-valued parameter: its base label and swept values.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sweep: Option<Sweep>,
}

impl PlannerEntry {
    /// Whether the planner runs on the scenario named `scenario`.
    pub fn runs_on(&self, scenario: &str) -> bool {
        self.scenarios.is_empty() || self.scenarios.iter().any(|s| s == scenario)
    }
}
