//! The harness: experiments (scenarios × planners × trials), the planner registry and the
//! commands of the `harness` binary.
//!
//! - [`registry`]: every planner the harness can run, by id, with its parameters.
//! - [`experiment`]: experiment files and their validation.
//! - [`trial`]: one seeded, timed, validated trial.
//! - [`record`]: the `trials.csv` and `paths.csv` rows.
//! - [`figures`]: what the report draws of trial 0, recorded at run time.
//! - [`run`]: parallel, resumable, shardable experiment runs, their tables streamed to disk
//!   ([`ordered`]: the trials' order, partial tables, checkpoints).
//! - [`merge`]: shard directories into one result, k-way.
//! - [`trial_table`]: `trials.csv` read as a stream into its (scenario, planner) pairs.
//! - [`stats`], [`summary`], [`charts`], [`report`]: statistics, tables, SVG charts and the
//!   Markdown report of a results directory; [`peers`]: the peers' figures it quotes.
//! - [`ompl_export`], [`ompl_log`], [`ompl_import`]: OMPL's benchmark logs written from our
//!   results, read, and imported as results.
//! - [`progress`]: progress bars with time estimates on a terminal.
//! - [`replay_view`]: one trial played back, decision by decision, as a self-contained page.
//! - [`input_check`]: the `harness validate` command over scenario and experiment files.
//! - [`dubins_cli`]: the `harness dubins` command; [`gen_cli`]: the `harness gen` command.

pub mod cli;
pub mod dubins_cli;
pub mod experiment;
pub mod figures;
pub mod gen_cli;
pub mod input_check;
pub mod merge;
pub mod ompl_import;
pub mod ordered;
pub mod registry;
pub mod replay_view;
pub mod run;
pub mod scen_entries;
pub mod sweep;
pub mod trial;
