//! `harness replay`: one trial rerun from its scenario, planner and seed, printed as its
//! `trials.csv` row and `paths.csv` rows; with `--html`, also a page that plays it back.
//!
//! Design choice: the trial runs exactly as in a run (the same `crate::trial`), so its row is
//! the run's row, timing aside.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use anyhow::Context;
use reference::visibility::RoadmapCache;
use results::record::{PATH_HEADER, TRIAL_HEADER, write_csv};

use crate::experiment::{DEFAULT_BETA, OWN_CAPS, ScenarioEntry, UNBOUNDED};
use crate::registry;
use crate::trial::{TrialInput, run_traced_trial, run_trial};
use results::Limits;

#[derive(clap::Args)]
pub(super) struct ReplayArgs {
    /// Scenario file.
    #[arg(long)]
    scenario: PathBuf,
    /// Planner id.
    #[arg(long)]
    planner: String,
    /// The trial's seed (the `seed` column of trials.csv).
    #[arg(long)]
    seed: u64,
    /// The trial index to print in the row (the seed alone decides the result).
    #[arg(long, default_value_t = 0)]
    trial: u64,
    /// A planner parameter as NAME=VALUE (TOML value), repeatable.
    #[arg(long = "param", value_name = "NAME=VALUE")]
    params: Vec<String>,
    /// β of the objective J.
    #[arg(long, default_value_t = DEFAULT_BETA)]
    beta: f64,
    #[command(flatten)]
    budget: super::budget::BudgetArgs,
    /// Also write a page that plays the trial back, decision by decision (open FILE#end for its
    /// last step).
    #[arg(long, value_name = "FILE")]
    html: Option<PathBuf>,
}

/// `harness replay`: the trial's row and its path, as `trials.csv` and `paths.csv` write them.
pub(super) fn replay(args: &ReplayArgs, out: &mut impl Write) -> anyhow::Result<ExitCode> {
    let entry = ScenarioEntry::load(&args.scenario).map_err(|e| anyhow::anyhow!("{e}"))?;
    let planner = &args.planner;
    let spec = registry::find(planner).with_context(|| {
        format!(
            "unknown planner {planner:?}; known planners: {}",
            registry::known_ids()
        )
    })?;
    let limits = args
        .budget
        .over(Limits::default())
        .map_err(|e| anyhow::anyhow!(e))?;
    let mut params = param_table(&args.params)?;
    // As in an experiment: under a shared budget, a cap not given is unbounded.
    if !limits.is_empty() && spec.kind != results::Kind::AsCoded {
        for cap in OWN_CAPS {
            if spec.defaults().contains_key(cap) && !params.contains_key(cap) {
                params.insert(cap.to_string(), toml::Value::Integer(UNBOUNDED));
            }
        }
    }
    let built = spec
        .build(&params)
        .map_err(|e| anyhow::anyhow!("planner {planner:?}: {e}"))?;
    let roadmaps = RoadmapCache::shared();
    let input = TrialInput {
        scenario: &entry.scenario.name,
        spec: &entry.scenario.problem,
        problem: &entry.problem,
        planner_label: planner,
        planner: built.planner.as_ref(),
        simplify_attempts: built.simplify_attempts,
        trial: args.trial,
        seed: args.seed,
        beta: args.beta,
        time_limit: None,
        limits,
        keep_path: true,
        optimal_length: {
            let limit = Duration::from_millis(results::directory::DEFAULT_OPTIMUM_TIME_LIMIT_MS);
            if let Some(warning) = entry.compute_optimum(&roadmaps, limit) {
                eprintln!("warning: {warning}");
            }
            entry.optimal_length(&roadmaps)
        },
        roadmaps: Some(&roadmaps),
    };
    let result = match &args.html {
        None => run_trial(&input),
        Some(file) => {
            let traced = run_traced_trial(&input);
            if traced.events.is_empty() {
                let why = match &traced.result.record.failure {
                    Some(failure) => format!("its trial failed: {failure}"),
                    None => "a planner records them through `PlanOptions::trace`; an external \
                        one sends them as `events` when a request says `\"trace\": true`"
                        .to_string(),
                };
                anyhow::bail!(
                    "{planner} recorded no decisions to play back, so --html has nothing to \
                        show ({why})"
                );
            }
            let page = crate::replay_view::trial_page(&input, &traced)?;
            std::fs::write(file, page)
                .with_context(|| format!("cannot write {}", file.display()))?;
            traced.result
        }
    };
    write_csv(
        std::slice::from_ref(&result.record),
        &TRIAL_HEADER,
        &mut *out,
    )?;
    writeln!(out)?;
    write_csv(&result.path, &PATH_HEADER, &mut *out)?;
    Ok(ExitCode::SUCCESS)
}

/// `--param NAME=VALUE` arguments as a parameter table; a value that is not TOML is a string.
fn param_table(params: &[String]) -> anyhow::Result<toml::Table> {
    let mut table = toml::Table::new();
    for param in params {
        let (name, value) = param
            .split_once('=')
            .with_context(|| format!("--param {param:?}: expected NAME=VALUE"))?;
        let value: toml::Value = toml::from_str::<toml::Table>(&format!("v = {value}"))
            .ok()
            .and_then(|mut t| t.remove("v"))
            .unwrap_or_else(|| toml::Value::String(value.to_string()));
        table.insert(name.trim().to_string(), value);
    }
    Ok(table)
}
