//! The harness: experiments (scenarios × planners × trials), the planner registry, the runs
//! that write a results directory, and the commands of the `harness` binary.
//!
//! Its public surface is what a program built on it needs: [`cli::main`] (the whole command
//! line), [`registry`] (to add planners), [`experiment`] and [`trial`] (to load an experiment
//! and run one trial as a run does), [`replay_view`] (a trial's step-through page and the
//! document inside it), and the planner API re-exported from `planner-core`. The rest is
//! private:
//!
//! - `scenario_entry`, `scen_entries`, `sweep`: an experiment's scenarios as loaded, Moving AI
//!   `.scen` problems, and sweeps expanded into entries.
//! - `run`: parallel, resumable, shardable experiment runs, their tables streamed to disk
//!   (`ordered`: the trials' order, partial tables, checkpoints); `figures`: what the report
//!   draws, recorded at the end of a run.
//! - `merge`: shard directories into one result, k-way; `ompl_import`: OMPL's benchmark logs
//!   as a results directory; `machine`: the machine a run records its timings on.
//!
//! The results directory itself is the `results` crate's; its report, the `report` crate's.

pub mod cli;
pub mod experiment;
mod figures;
mod machine;
mod merge;
mod ompl_import;
mod ordered;
pub mod registry;
pub mod replay_view;
mod run;
mod scen_entries;
mod scenario_entry;
mod sweep;
pub mod trial;

pub use planner_core::{
    ChaCha8Rng, Counters, Failure, Outcome, ParamError, PlanOptions, Planner, PlannerConfig, Probe,
    Problem,
};
