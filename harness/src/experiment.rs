//! Experiment files: which scenarios, which planners (with parameters), how many trials, which
//! master seed.
//!
//! Design choice: like scenario files, an experiment file is deserialized into a raw, spanned
//! mirror and then validated as a whole; the scenarios it names are loaded (paths relative to the
//! experiment file) and their own problems reported under their own file names.

use std::collections::BTreeMap;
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
    /// Every parameter the planner runs with: the file's values over the defaults.
    pub params: toml::Table,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawExperiment {
    name: Option<Spanned<String>>,
    seed: Spanned<i64>,
    trials: Spanned<i64>,
    scenarios: Spanned<Vec<Spanned<String>>>,
    planners: Spanned<Vec<Spanned<RawPlanner>>>,
}

/// A `[[planners]]` table with the position of every key and value.
type RawPlanner = BTreeMap<Spanned<String>, Spanned<toml::Value>>;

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
    table: &Spanned<RawPlanner>,
    index: usize,
) -> Result<PlannerEntry, Diagnostic> {
    let field = format!("planners[{index}]");
    let mut id = None;
    let mut label = None;
    let mut params = toml::Table::new();
    let mut spans = BTreeMap::new();
    for (key, value) in table.get_ref() {
        let name = key.get_ref().as_str();
        let as_string = || match value.get_ref() {
            toml::Value::String(s) => Ok(s.clone()),
            other => Err(source.diagnostic(
                value,
                format!("{field}.{name}"),
                format!("must be a string, got {other}"),
            )),
        };
        match name {
            "id" => id = Some((as_string()?, value.span())),
            "label" => label = Some(as_string()?),
            _ => {
                params.insert(name.to_string(), value.get_ref().clone());
                spans.insert(name.to_string(), key.span());
            }
        }
    }
    let Some((id, id_span)) = id else {
        return Err(source.diagnostic(table, format!("{field}.id"), "every planner needs an `id`"));
    };
    let Some(spec) = registry::find(&id) else {
        return Err(source.diagnostic_at(
            id_span,
            format!("{field}.id"),
            format!(
                "unknown planner {id:?}; known planners: {}",
                registry::known_ids()
            ),
        ));
    };
    let built = spec.build(&params).map_err(|problem| {
        let span = spans
            .get(problem.param())
            .cloned()
            .unwrap_or_else(|| table.span());
        source.diagnostic_at(span, format!("{field}.{}", problem.param()), problem.to_string())
    })?;
    Ok(PlannerEntry {
        label: label.unwrap_or_else(|| id.clone()),
        id,
        params: built.params,
    })
}
