//! The results directory of a run as a type: the contract between the run that writes it and
//! every tool that reads it (the report, merge, OMPL's logs both ways, a user's notebook).
//!
//! - [`budget`]: the limits every planner of an experiment shares, and the `stopped_by`
//!   column's vocabulary.
//! - [`directory`]: its file names, the experiment's [`Identity`] and `meta.json` ([`Meta`]),
//!   atomic writes, the commit that made them, and the rows of a complete directory;
//!   [`machine`]: where its timings were measured;
//!   [`lock`]: one live run per directory.
//! - [`record`]: the rows of `trials.csv`, `paths.csv` and `convergence.csv`;
//!   [`failure`]: the `failure` column's reasons; [`trial_table`]: `trials.csv` read as a
//!   stream into its (scenario, planner) pairs.
//! - [`planners`]: each planner as recorded (id, label, kind, steering, parameters);
//!   [`sweep`]: what a swept planner or map stands for.
//! - [`figures`]: what the report draws beyond the tables (`figures.json`); [`views`]: the
//!   step-through pages' names; [`scenarios`]: the copies of the scenario files and their
//!   digests.
//! - [`ompl_log`], [`ompl_export`]: OMPL's benchmark log format, read and written.
//!
//! Design choice: this crate knows files and rows, never planners, collision or the judge: a
//! reader of results links nothing that could re-decide what the run decided.

pub mod budget;
pub mod directory;
pub mod failure;
pub mod figures;
pub mod lock;
pub mod machine;
pub mod ompl_export;
pub mod ompl_log;
pub mod planners;
pub mod record;
pub mod scenarios;
pub mod sweep;
pub mod trial_table;
pub mod views;

pub use budget::{Limit, Limits, StoppedBy};
pub use directory::{Identity, Meta, ScenarioIdentity, Shard};
pub use failure::{Failure, UnknownFailure};
pub use figures::EdgeKind;
pub use planners::{IMPORTED_ID, Kind, PlannerEntry, SteeringKind};
pub use sweep::Sweep;
