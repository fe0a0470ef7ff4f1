//! Experiments: which scenarios, which planners (with parameters), how many trials, which master
//! seed; loaded from an experiment file or assembled from command-line flags.
//!
//! Design choice: like scenario files, an experiment file is deserialized into a raw, spanned
//! mirror and then validated as a whole; the scenarios it names are loaded (paths relative to the
//! experiment file) and their own problems reported under their own file names. Each scenario
//! keeps a digest of its file's text, so a results directory can tell whether it was made by the
//! same experiment. A planner runs on every scenario unless its own `scenarios` names some of the
//! experiment's (a car's planners on the car's maps, say); a planner that cannot run on one of
//! its scenarios is an error, never silently skipped.

use std::path::{Path, PathBuf};

use rayon::prelude::*;
use scenario::source::Real;
use scenario::{Diagnostic, LoadError, SourceFile};
use serde::Deserialize;
use toml::Spanned;

use crate::registry;
use crate::scen_entries::{self, ScenEntry, Selection};
pub use crate::scenario_entry::ScenarioEntry;
use crate::sweep;
use planners::{RawPlanner, load_planners, unsupported};
use results::directory::DEFAULT_OPTIMUM_TIME_LIMIT_MS;
use results::{Kind, Limits, PlannerEntry};

mod planners;

/// The paper's default weight β of κ in the objective J.
pub const DEFAULT_BETA: f64 = judge::metrics::DEFAULT_BETA;

/// A validated experiment.
#[derive(Debug, Clone)]
pub struct Experiment {
    /// Identifier used in outputs.
    pub name: String,
    /// Master seed; trial `i` uses `trial_seed(seed, i)`.
    pub seed: u64,
    /// Trials per (scenario, planner).
    pub trials: u64,
    /// Weight β of κ in the objective J reported for every planner.
    pub beta: f64,
    /// Per-trial time limit in milliseconds, if any.
    pub time_limit_ms: Option<u64>,
    /// The limits every planner shares (`[budget]`); see [`Experiment::set_budget`].
    pub budget: Limits,
    /// The parameters each planner's table names, in planner order: a planner's own cap that
    /// is not among them is only its default, which a shared budget replaces.
    given: Vec<Vec<String>>,
    /// How long each map's optimum may take, ms; past it `optimal_length` is left empty.
    pub optimum_time_limit_ms: u64,
    /// The scenarios, in file order.
    pub scenarios: Vec<ScenarioEntry>,
    /// The planners, in file order.
    pub planners: Vec<PlannerEntry>,
    /// The report's optional sections this experiment asks for ([`REPORT_SECTIONS`]).
    pub report: Vec<String>,
}

/// The optional sections of a report: `paper`, the paper's Table III, its claim and the
/// differences from it; `peers`, this run's figures beside the peers' published ones.
pub const REPORT_SECTIONS: [&str; 2] = ["paper", "peers"];

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawExperiment {
    name: Option<Spanned<String>>,
    seed: Spanned<i64>,
    trials: Spanned<i64>,
    beta: Option<Spanned<Real>>,
    time_limit_ms: Option<Spanned<i64>>,
    optimum_time_limit_ms: Option<Spanned<i64>>,
    budget: Option<Spanned<toml::Value>>,
    #[serde(default)]
    scenarios: Vec<Spanned<toml::Value>>,
    planners: Spanned<Vec<Spanned<RawPlanner>>>,
    #[serde(default)]
    families: Vec<Spanned<RawPlanner>>,
    #[serde(default)]
    report: Vec<Spanned<String>>,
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

/// What a planner's own cap is set to under a shared budget: as good as no cap (the largest
/// integer a TOML file holds), so only the shared limits bind.
pub const UNBOUNDED: i64 = i64::MAX;

/// The parameters that are a planner's own cap on a count it keeps.
pub const OWN_CAPS: [&str; 2] = ["max_iterations", "max_samples"];

impl Experiment {
    /// Sets the limits every planner shares. Under a shared budget a planner's own cap
    /// ([`OWN_CAPS`]) that its table does not set is [`UNBOUNDED`], so no planner stops at a
    /// default of its own first (and `meta.json` records it so); without one it is the
    /// planner's default again. An as-coded planner keeps its code's counts.
    pub fn set_budget(&mut self, budget: Limits) {
        self.budget = budget;
        for (planner, given) in self.planners.iter_mut().zip(&self.given) {
            // The as-coded planners keep their code's own counts: they are the reproduction.
            let Some(spec) = registry::find(&planner.id).filter(|s| s.kind != Kind::AsCoded) else {
                continue;
            };
            let defaults = spec.defaults();
            for cap in OWN_CAPS {
                if given.iter().any(|g| g == cap) || !planner.params.contains_key(cap) {
                    continue;
                }
                let value = match (budget.is_empty(), defaults.get(cap)) {
                    (true, Some(default)) => default.clone(),
                    _ => toml::Value::Integer(UNBOUNDED),
                };
                planner.params.insert(cap.to_string(), value);
            }
        }
    }

    /// Sets the per-trial time limit. A planner whose own `time_limit_ms` is only its fallback
    /// when the experiment sets none (an external planner's, sent in each request) then records
    /// the limit it is given, so `meta.json` lists what was used.
    pub fn set_time_limit(&mut self, limit_ms: Option<u64>) {
        self.time_limit_ms = limit_ms;
        let Some(ms) = limit_ms.and_then(|ms| i64::try_from(ms).ok()) else {
            return;
        };
        for planner in &mut self.planners {
            if let Some(value) = planner
                .params
                .get_mut(crate::registry::EXPERIMENT_TIME_LIMIT)
            {
                *value = toml::Value::Integer(ms);
            }
        }
    }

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
        let optimum_time_limit_ms = match &raw.optimum_time_limit_ms {
            Some(t) => whole_number(&source, t, "optimum_time_limit_ms", 1, &mut diagnostics)
                .unwrap_or(DEFAULT_OPTIMUM_TIME_LIMIT_MS),
            None => DEFAULT_OPTIMUM_TIME_LIMIT_MS,
        };
        let time_limit_ms = match &raw.time_limit_ms {
            Some(t) => whole_number(&source, t, "time_limit_ms", 1, &mut diagnostics).map(Some),
            None => Some(None),
        };
        let beta = match &raw.beta {
            Some(b) if b.get_ref().0.is_finite() && b.get_ref().0 >= 0.0 => b.get_ref().0,
            Some(b) => {
                let message = format!("must be a finite number ≥ 0, got {}", b.get_ref().0);
                diagnostics.push(source.diagnostic(b, "beta", message));
                DEFAULT_BETA
            }
            None => DEFAULT_BETA,
        };

        let (scenarios, listed) = load_scenarios(
            &source,
            &raw,
            path,
            seed,
            &mut diagnostics,
            &mut scenario_errors,
        );
        let planners = load_planners(
            &source,
            &raw.planners,
            &listed,
            &scenarios,
            &mut diagnostics,
        );
        let report = report_sections(&source, &raw.report, &mut diagnostics);
        let budget = budget_table(&source, raw.budget.as_ref(), &mut diagnostics);

        let mut errors = Vec::new();
        if !diagnostics.is_empty() {
            errors.push(source.invalid(diagnostics));
        }
        errors.extend(scenario_errors);
        match (seed, trials, time_limit_ms) {
            (Some(seed), Some(trials), Some(time_limit_ms)) if errors.is_empty() => {
                let (planners, given) = planners.into_iter().unzip();
                let mut experiment = Self {
                    name,
                    seed,
                    trials,
                    beta,
                    time_limit_ms: None,
                    budget: Limits::default(),
                    given,
                    optimum_time_limit_ms,
                    scenarios,
                    planners,
                    report,
                };
                experiment.set_time_limit(time_limit_ms);
                experiment.set_budget(budget);
                Ok(experiment)
            }
            _ => Err(errors),
        }
    }

    /// How many (scenario, planner) pairs run.
    pub fn pairs(&self) -> usize {
        self.scenarios
            .iter()
            .map(|s| {
                self.planners
                    .iter()
                    .filter(|p| p.runs_on(&s.scenario.name))
                    .count()
            })
            .sum()
    }

    /// An experiment from command-line flags: scenario files, planner ids with default
    /// parameters, trials and seed.
    pub fn from_flags(
        scenario_files: &[PathBuf],
        planner_ids: &[String],
        trials: u64,
        seed: u64,
    ) -> anyhow::Result<Self> {
        let mut scenarios: Vec<ScenarioEntry> = Vec::new();
        for path in scenario_files {
            let entry = ScenarioEntry::load(path).map_err(|e| anyhow::anyhow!("{e}"))?;
            if scenarios
                .iter()
                .any(|s| s.scenario.name == entry.scenario.name)
            {
                anyhow::bail!(
                    "two scenarios are named {:?}; scenario names must be unique",
                    entry.scenario.name
                );
            }
            scenarios.push(entry);
        }
        let mut planners: Vec<PlannerEntry> = Vec::new();
        for id in planner_ids {
            let spec = registry::find(id).ok_or_else(|| {
                anyhow::anyhow!(
                    "unknown planner {id:?}; known planners: {}",
                    registry::known_ids()
                )
            })?;
            if planners.iter().any(|p| &p.id == id) {
                anyhow::bail!("planner {id:?} is named twice");
            }
            let built = spec.build(&spec.defaults()).map_err(|e| {
                anyhow::anyhow!("--planner {id}: {e}; give its parameters in an experiment file")
            })?;
            planners.push(PlannerEntry {
                id: id.clone(),
                label: id.clone(),
                kind: spec.kind,
                steering: spec.steering,
                params: built.params,
                scenarios: Vec::new(),
                sweep: None,
            });
        }
        for planner in &planners {
            if let Some(problem) = unsupported(planner, &scenarios) {
                anyhow::bail!("--planner {}", problem);
            }
        }
        anyhow::ensure!(trials >= 1, "--trials must be at least 1");
        Ok(Self {
            name: "cli".to_string(),
            seed,
            trials,
            beta: DEFAULT_BETA,
            time_limit_ms: None,
            budget: Limits::default(),
            given: vec![Vec::new(); planners.len()],
            optimum_time_limit_ms: DEFAULT_OPTIMUM_TIME_LIMIT_MS,
            scenarios,
            planners,
            report: Vec::new(),
        })
    }

    /// No scenario's trials get an `optimal_length` (`--no-optimum`).
    pub fn without_optima(&mut self) {
        self.scenarios = std::mem::take(&mut self.scenarios)
            .into_iter()
            .map(ScenarioEntry::without_optimum)
            .collect();
    }
}

/// The experiment's `[budget]` table, checked: each limit a positive count, or for `time_ms` a
/// positive number of milliseconds; no other key.
fn budget_table(
    source: &SourceFile,
    raw: Option<&Spanned<toml::Value>>,
    diagnostics: &mut Vec<Diagnostic>,
) -> Limits {
    let Some(raw) = raw else {
        return Limits::default();
    };
    let parsed = raw
        .get_ref()
        .clone()
        .try_into::<Limits>()
        .map_err(|e| e.message().to_string())
        .and_then(|limits| limits.check().map(|()| limits));
    parsed.unwrap_or_else(|message| {
        diagnostics.push(source.diagnostic(raw, "budget", message));
        Limits::default()
    })
}

/// The experiment's `scenarios`, each entry as written (a path) with the names of the scenarios
/// it gave once loaded.
type Listed<'a> = Vec<(&'a str, Vec<String>)>;

/// Loads the experiment's scenario files and `.scen` selections (paths relative to it): the
/// scenarios that loaded, and each entry as written with the names of its scenarios.
fn load_scenarios<'a>(
    source: &SourceFile,
    raw: &'a RawExperiment,
    path: &Path,
    seed: Option<u64>,
    diagnostics: &mut Vec<Diagnostic>,
    scenario_errors: &mut Vec<LoadError>,
) -> (Vec<ScenarioEntry>, Listed<'a>) {
    if raw.scenarios.is_empty() && raw.families.is_empty() {
        diagnostics.push(source.diagnostic(
            &raw.planners,
            "scenarios",
            "names no scenario file and no [[families]] of generated maps",
        ));
    }
    let base = path.parent().unwrap_or(Path::new(""));
    let mut scenarios: Vec<ScenarioEntry> = Vec::new();
    let mut listed: Listed<'a> = Vec::new();
    for (i, entry) in raw.scenarios.iter().enumerate() {
        let field = format!("scenarios[{i}]");
        let loaded = match scenario_entry(source, entry, &field, base, seed) {
            Ok((written, loaded)) => {
                listed.push((written, Vec::new()));
                loaded
            }
            Err(d) => {
                diagnostics.push(d);
                continue;
            }
        };
        match loaded {
            Ok(entries) => {
                for s in entries {
                    if scenarios.iter().any(|t| t.scenario.name == s.scenario.name) {
                        diagnostics.push(source.diagnostic(
                            entry,
                            field.clone(),
                            format!(
                                "a second scenario named {:?}; scenario names must be unique",
                                s.scenario.name
                            ),
                        ));
                        continue;
                    }
                    if let Some((_, names)) = listed.last_mut() {
                        names.push(s.scenario.name.clone());
                    }
                    scenarios.push(s);
                }
            }
            Err(e) => scenario_errors.push(e),
        }
    }
    if let Some(seed) = seed {
        for (i, table) in raw.families.iter().enumerate() {
            let field = format!("families[{i}]");
            match family_entries(source, table, &field, base, seed, i as u64) {
                Ok((label, entries)) => {
                    let mut names = Vec::new();
                    for entry in entries {
                        if scenarios
                            .iter()
                            .any(|t| t.scenario.name == entry.scenario.name)
                        {
                            let message = format!(
                                "a second scenario named {:?}; give the family a distinct `label`",
                                entry.scenario.name
                            );
                            diagnostics.push(source.diagnostic(table, field.clone(), message));
                            continue;
                        }
                        names.push(entry.scenario.name.clone());
                        scenarios.push(entry);
                    }
                    listed.push((label, names));
                }
                Err(d) => diagnostics.push(d),
            }
        }
    }
    (scenarios, listed)
}

/// A `[[families]]` table's generated maps, in order, with the label planners name it by:
/// `generator` (a family), `maps` (per combination, default 1), an optional `label` (default the
/// generator) and the family's options, each a number or a list of numbers to sweep.
fn family_entries<'a>(
    source: &SourceFile,
    table: &'a Spanned<RawPlanner>,
    field: &str,
    base: &Path,
    seed: u64,
    index: u64,
) -> Result<(&'a str, Vec<ScenarioEntry>), Diagnostic> {
    let at = |key: &str, message: String| {
        let span = table
            .get_ref()
            .iter()
            .find(|(k, _)| k.get_ref() == key)
            .map_or_else(|| table.span(), |(_, v)| v.span());
        let name = if key.is_empty() {
            field.to_string()
        } else {
            format!("{field}.{key}")
        };
        source.diagnostic_at(span, name, message)
    };
    let (mut generator, mut label, mut maps) = (None, None, 1u64);
    let mut options = toml::Table::new();
    for (key, value) in table.get_ref() {
        match (key.get_ref().as_str(), value.get_ref()) {
            ("generator", toml::Value::String(g)) => generator = Some(g.as_str()),
            ("label", toml::Value::String(l)) => label = Some(l.as_str()),
            ("maps", toml::Value::Integer(n)) if *n >= 1 => maps = *n as u64,
            ("maps", other) => {
                return Err(at(
                    "maps",
                    format!("must be a whole number ≥ 1, got {other}"),
                ));
            }
            (name @ ("generator" | "label"), other) => {
                return Err(at(name, format!("must be a string, got {other}")));
            }
            (name, other) => {
                options.insert(name.to_string(), other.clone());
            }
        }
    }
    let known = families::FAMILIES.map(|f| f.name).join(", ");
    let generator =
        generator.ok_or_else(|| at("generator", format!("name a generator: one of {known}")))?;
    let family = families::find(generator).map_err(|e| at("generator", e.to_string()))?;
    let label = label.unwrap_or(generator);
    let order: Vec<String> = options.keys().cloned().collect();
    let wanted = sweep::family_maps(family, label, &options, &order, maps, seed, index)
        .map_err(|(key, message)| at(&key, message))?;
    let generated: Vec<Result<ScenarioEntry, String>> = wanted
        .into_par_iter()
        .map(|map| {
            let made = family
                .generate(&map.options, map.seed, &map.name)
                .map_err(|e| format!("map {}: {e}", map.name))?;
            let path = base.join(format!("{}.toml", map.name));
            Ok(ScenarioEntry::generated(path, made, map.sweep))
        })
        .collect();
    let entries = generated
        .into_iter()
        .collect::<Result<Vec<_>, _>>()
        .map_err(|message| at("", message))?;
    Ok((label, entries))
}

/// One entry of `scenarios`: a scenario file, a `.scen` file or a `.scen` table. `Err` is a
/// problem of the experiment file itself; the inner result is the loaded scenarios or the
/// scenario file's own problems.
#[allow(clippy::type_complexity)]
fn scenario_entry<'a>(
    source: &SourceFile,
    entry: &'a Spanned<toml::Value>,
    field: &str,
    base: &Path,
    seed: Option<u64>,
) -> Result<(&'a str, Result<Vec<ScenarioEntry>, LoadError>), Diagnostic> {
    let problem = |field: String, message: String| source.diagnostic(entry, field, message);
    let mut wanted = true;
    let scen = match entry.get_ref() {
        toml::Value::String(written) if written.ends_with(".scen") => (
            written.as_str(),
            ScenEntry {
                path: scenario::file::normalized(&base.join(written)),
                selection: Selection::All,
                goal_tolerance: scenario::movingai::DEFAULT_GOAL_TOLERANCE,
            },
        ),
        toml::Value::String(written) => {
            let loaded = scenario_file(base, written).map_err(|m| problem(field.into(), m))?;
            return Ok((written, loaded));
        }
        toml::Value::Table(table) => {
            let mut rest = table.clone();
            wanted = match rest.remove("optimum") {
                None => true,
                Some(toml::Value::Boolean(b)) => b,
                Some(other) => {
                    let message = format!("must be true or false, got {other}");
                    return Err(problem(format!("{field}.optimum"), message));
                }
            };
            if let Some(written) = table.get("file") {
                if let Some(key) = rest.keys().find(|k| *k != "file") {
                    let message = "unknown key: a file entry has `file` and `optimum`".into();
                    return Err(problem(format!("{field}.{key}"), message));
                }
                let written = written
                    .as_str()
                    .ok_or_else(|| problem(format!("{field}.file"), "must be a path".into()))?;
                let loaded = scenario_file(base, written)
                    .map_err(|m| problem(format!("{field}.file"), m))?
                    .map(|entries| with_optimum(entries, wanted));
                return Ok((written, loaded));
            }
            let parsed = scen_entries::parse_table(&rest, base)
                .map_err(|(key, message)| problem(format!("{field}.{key}"), message))?;
            let written = table
                .get("scen")
                .and_then(toml::Value::as_str)
                .unwrap_or("");
            (written, parsed)
        }
        other => {
            return Err(problem(
                field.to_string(),
                format!(
                    "must be a scenario file, a .scen file or a table {{ scen = ... }}, got {other}"
                ),
            ));
        }
    };
    let (written, scen) = scen;
    if !scen.path.is_file() {
        return Err(problem(
            field.to_string(),
            format!(
                "no .scen file at {} (paths are relative to this file)",
                scen.path.display()
            ),
        ));
    }
    // Without a valid seed (already reported) the per-bucket draw has nothing to go on.
    let Some(seed) = seed else {
        return Ok((written, Ok(Vec::new())));
    };
    scen_entries::load(&scen, seed)
        .map(|entries| (written, Ok(with_optimum(entries, wanted))))
        .map_err(|message| problem(field.to_string(), message))
}

/// The scenario file `written`, relative to `base`, loaded; an error message when there is none.
fn scenario_file(
    base: &Path,
    written: &str,
) -> Result<Result<Vec<ScenarioEntry>, LoadError>, String> {
    let resolved = base.join(written);
    if !resolved.is_file() {
        return Err(format!(
            "no scenario file at {} (paths are relative to this file)",
            resolved.display()
        ));
    }
    Ok(ScenarioEntry::load(&resolved).map(|s| vec![s]))
}

/// `entries`, without their optimum unless `wanted`.
fn with_optimum(entries: Vec<ScenarioEntry>, wanted: bool) -> Vec<ScenarioEntry> {
    if wanted {
        return entries;
    }
    entries
        .into_iter()
        .map(ScenarioEntry::without_optimum)
        .collect()
}

/// What is wrong with asking for the report section `name` after `earlier`: not one of
/// [`REPORT_SECTIONS`], or named twice.
pub fn section_problem(name: &str, earlier: &[String]) -> Option<String> {
    if !REPORT_SECTIONS.contains(&name) {
        Some(format!(
            "unknown report section {name:?}; known sections: {}",
            REPORT_SECTIONS.join(", ")
        ))
    } else if earlier.iter().any(|e| e == name) {
        Some(format!("the section {name:?} is named twice"))
    } else {
        None
    }
}

/// The report sections the experiment asks for, each one of [`REPORT_SECTIONS`] and named once.
fn report_sections(
    source: &SourceFile,
    raw: &[Spanned<String>],
    diagnostics: &mut Vec<Diagnostic>,
) -> Vec<String> {
    let mut sections: Vec<String> = Vec::new();
    for (i, section) in raw.iter().enumerate() {
        let name = section.get_ref();
        match section_problem(name, &sections) {
            Some(message) => {
                diagnostics.push(source.diagnostic(section, format!("report[{i}]"), message))
            }
            None => sections.push(name.clone()),
        }
    }
    sections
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
            diagnostics.push(source.diagnostic(
                value,
                field,
                format!("must be at least {min}, got {x}"),
            ));
            None
        }
    }
}
