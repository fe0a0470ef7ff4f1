//! Experiment files: which scenarios, which planners (with parameters), how many trials, which
//! master seed.
//!
//! Design choice: like scenario files, an experiment file is deserialized into a raw, spanned
//! mirror and then validated as a whole; the scenarios it names are loaded (paths relative to the
//! experiment file) and their own problems reported under their own file names.

use std::path::{Path, PathBuf};

use planner_core::{Diagnostic, LoadError, Scenario, SourceFile};
use serde::Deserialize;
use toml::Spanned;

use crate::registry;

/// A validated experiment.
#[derive(Debug)]
pub struct Experiment {
    /// Identifier used in outputs.
    pub name: String,
    /// Master seed; trial `i` uses `trial_seed(seed, i)`.
    pub seed: u64,
    /// Trials per (scenario, planner).
    pub trials: u64,
    /// The scenarios, in file order.
    pub scenarios: Vec<Scenario>,
    /// The scenario files, as resolved against the experiment file.
    pub scenario_paths: Vec<PathBuf>,
    /// The planners, in file order.
    pub planners: Vec<PlannerEntry>,
}

/// One planner of an experiment.
#[derive(Debug, Clone)]
pub struct PlannerEntry {
    /// Registry id.
    pub id: String,
    /// Display name (defaults to the id).
    pub label: String,
    /// Parameters given in the file (every key except `id` and `label`).
    pub params: toml::Table,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawExperiment {
    name: Option<Spanned<String>>,
    seed: Spanned<i64>,
    trials: Spanned<i64>,
    scenarios: Spanned<Vec<Spanned<String>>>,
    planners: Spanned<Vec<Spanned<toml::Table>>>,
}

/// Whether a TOML document looks like an experiment file rather than a scenario file: it has a
/// top-level `planners`, `scenarios` or `trials` key.
pub fn is_experiment(text: &str) -> bool {
    toml::from_str::<toml::Table>(text)
        .map(|t| {
            ["planners", "scenarios", "trials"]
                .iter()
                .any(|k| t.contains_key(*k))
        })
        .unwrap_or(false)
}

impl Experiment {
    /// Reads and validates an experiment file and every scenario it names.
    ///
    /// Returns every problem found: the experiment file's own, then each scenario file's.
    pub fn load(path: &Path) -> Result<Self, Vec<LoadError>> {
        let source = SourceFile::read(path).map_err(|e| vec![e])?;
        let raw: RawExperiment = source.parse().map_err(|e| vec![e])?;
        let mut diagnostics = Vec::new();
        let mut scenario_errors = Vec::new();

        let name = match &raw.name {
            Some(n) => n.get_ref().clone(),
            None => path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default(),
        };
        let seed = whole_number(&source, &raw.seed, "seed", 0, &mut diagnostics);
        let trials = whole_number(&source, &raw.trials, "trials", 1, &mut diagnostics);

        if raw.scenarios.get_ref().is_empty() {
            diagnostics.push(source.diagnostic(&raw.scenarios, "scenarios", "names no scenario file"));
        }
        let base = path.parent().unwrap_or(Path::new(""));
        let mut scenarios = Vec::new();
        let mut scenario_paths = Vec::new();
        for (i, entry) in raw.scenarios.get_ref().iter().enumerate() {
            let resolved = base.join(entry.get_ref());
            if !resolved.is_file() {
                diagnostics.push(source.diagnostic(
                    entry,
                    format!("scenarios[{i}]"),
                    format!(
                        "no scenario file at {} (paths are relative to this file)",
                        resolved.display()
                    ),
                ));
                continue;
            }
            match Scenario::load(&resolved) {
                Ok(s) => {
                    scenarios.push(s);
                    scenario_paths.push(resolved);
                }
                Err(e) => scenario_errors.push(e),
            }
        }

        if raw.planners.get_ref().is_empty() {
            diagnostics.push(source.diagnostic(&raw.planners, "planners", "names no planner"));
        }
        let mut planners = Vec::new();
        for (i, table) in raw.planners.get_ref().iter().enumerate() {
            match planner_entry(&source, table, i) {
                Ok(p) => planners.push(p),
                Err(d) => diagnostics.push(d),
            }
        }

        let mut errors = Vec::new();
        if !diagnostics.is_empty() {
            errors.push(source.invalid(diagnostics));
        }
        errors.extend(scenario_errors);
        match (seed, trials) {
            (Some(seed), Some(trials)) if errors.is_empty() => Ok(Self {
                name,
                seed,
                trials,
                scenarios,
                scenario_paths,
                planners,
            }),
            _ => Err(errors),
        }
    }
}

fn whole_number(
    source: &SourceFile,
    value: &Spanned<i64>,
    field: &str,
    min: u64,
    diagnostics: &mut Vec<Diagnostic>,
) -> Option<u64> {
    let x = *value.get_ref();
    match u64::try_from(x) {
        Ok(n) if n >= min => Some(n),
        _ => {
            diagnostics.push(source.diagnostic(value, field, format!("must be at least {min}, got {x}")));
            None
        }
    }
}

fn planner_entry(
    source: &SourceFile,
    table: &Spanned<toml::Table>,
    index: usize,
) -> Result<PlannerEntry, Diagnostic> {
    let field = format!("planners[{index}]");
    let mut params = table.get_ref().clone();
    let id = match params.remove("id") {
        Some(toml::Value::String(id)) => id,
        Some(other) => {
            return Err(source.diagnostic(
                table,
                format!("{field}.id"),
                format!("must be a string, got {other}"),
            ));
        }
        None => return Err(source.diagnostic(table, format!("{field}.id"), "every planner needs an `id`")),
    };
    if registry::find(&id).is_none() {
        return Err(source.diagnostic(
            table,
            format!("{field}.id"),
            format!(
                "unknown planner {id:?}; known planners: {}",
                registry::known_ids()
            ),
        ));
    }
    let label = match params.remove("label") {
        Some(toml::Value::String(label)) => label,
        Some(other) => {
            return Err(source.diagnostic(
                table,
                format!("{field}.label"),
                format!("must be a string, got {other}"),
            ));
        }
        None => id.clone(),
    };
    Ok(PlannerEntry { id, label, params })
}
