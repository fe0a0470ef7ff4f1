//! An experiment's `[[planners]]`: each table checked against the registry (its id, its
//! parameters, the scenarios it runs on), expanded into one entry per combination of its
//! list-valued parameters, and held to the scenarios it must run on.
//!
//! Design choice: a planner that cannot run on one of its scenarios is an error naming both,
//! never silently skipped; an external planner's working directory is the experiment file's.

use std::collections::BTreeMap;
use std::path::Path;

use scenario::{Diagnostic, SourceFile};
use toml::Spanned;

use crate::registry;
use crate::scenario_entry::ScenarioEntry;
use crate::sweep;
use results::PlannerEntry;

/// A `[[planners]]` table with the position of every key and value.
pub(super) type RawPlanner = BTreeMap<Spanned<String>, Spanned<toml::Value>>;

/// Checks and builds the experiment's planners: each entry, with the parameters its table
/// names (the rest being defaults).
pub(super) fn load_planners(
    source: &SourceFile,
    raw: &Spanned<Vec<Spanned<RawPlanner>>>,
    listed: &[(&str, Vec<String>)],
    scenarios: &[ScenarioEntry],
    diagnostics: &mut Vec<Diagnostic>,
) -> Vec<(PlannerEntry, Vec<String>)> {
    if raw.get_ref().is_empty() {
        diagnostics.push(source.diagnostic(raw, "planners", "names no planner"));
    }
    let mut planners: Vec<(PlannerEntry, Vec<String>)> = Vec::new();
    for (i, table) in raw.get_ref().iter().enumerate() {
        let variants = match planner_entry(source, table, i, listed) {
            Ok(variants) => variants,
            Err(d) => {
                diagnostics.push(d);
                continue;
            }
        };
        for (p, given) in variants {
            if planners.iter().any(|(q, _)| q.label == p.label) {
                diagnostics.push(source.diagnostic(
                    table,
                    format!("planners[{i}].label"),
                    format!(
                        "a second planner named {:?}; give each entry a distinct `label`",
                        p.label
                    ),
                ));
                continue;
            }
            if let Some(problem) = unsupported(&p, scenarios) {
                diagnostics.push(source.diagnostic(table, format!("planners[{i}].id"), problem));
            }
            planners.push((p, given));
        }
    }
    planners
}

/// The first scenario `planner` is to run on but cannot, as a message naming both and what is
/// missing.
pub(super) fn unsupported(planner: &PlannerEntry, scenarios: &[ScenarioEntry]) -> Option<String> {
    let spec = registry::find(&planner.id)?;
    let mut assigned = scenarios
        .iter()
        .filter(|s| planner.runs_on(&s.scenario.name));
    assigned.find_map(|s| {
        spec.supports(&s.problem).err().map(|why| {
            format!(
                "{:?} cannot run on scenario {:?} ({}): {why}",
                planner.id,
                s.scenario.name,
                s.path.display()
            )
        })
    })
}

/// A `[[planners]]` table as its entries: one, or one per combination of its list-valued
/// parameters ([`sweep`]). `listed` is the experiment's `scenarios` as written, each with its
/// scenario's name once loaded: a planner's own `scenarios` names some of those entries.
fn planner_entry(
    source: &SourceFile,
    table: &Spanned<RawPlanner>,
    index: usize,
    listed: &[(&str, Vec<String>)],
) -> Result<Vec<(PlannerEntry, Vec<String>)>, Diagnostic> {
    let field = format!("planners[{index}]");
    let mut id = None;
    let mut label = None;
    let mut scenarios = Vec::new();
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
            "scenarios" => scenarios = assigned_scenarios(source, value, &field, listed)?,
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
    if spec.id == registry::EXTERNAL.id && !params.contains_key(WORKING_DIR) {
        params.insert(WORKING_DIR.to_string(), experiment_dir(source).into());
    }
    let keys: Vec<String> = params
        .keys()
        .filter(|k| !spec.list_params.contains(&k.as_str()))
        .cloned()
        .collect();
    let product = sweep::combinations(&params, &keys).map_err(|message| {
        let key = message.split(':').next().unwrap_or_default().to_string();
        let span = spans.get(&key).cloned().unwrap_or_else(|| table.span());
        source.diagnostic_at(span, format!("{field}.{key}"), message)
    })?;
    let base = label.unwrap_or_else(|| id.clone());
    let mut variants = Vec::new();
    for combination in &product {
        let built = spec
            .build(&sweep::with_values(&params, combination))
            .map_err(|problem| {
                let span = spans
                    .get(problem.param())
                    .cloned()
                    .unwrap_or_else(|| table.span());
                source.diagnostic_at(
                    span,
                    format!("{field}.{}", problem.param()),
                    problem.to_string(),
                )
            })?;
        let entry = PlannerEntry {
            label: sweep::variant_label(&base, combination),
            id: id.clone(),
            kind: spec.kind,
            steering: built.steering.unwrap_or(spec.steering),
            params: built.params,
            scenarios: scenarios.clone(),
            sweep: sweep::sweep_of(&base, combination),
        };
        variants.push((entry, params.keys().cloned().collect()));
    }
    Ok(variants)
}

/// The external planner's parameter naming the directory its command runs in.
const WORKING_DIR: &str = "working_dir";

/// The experiment file's directory, absolute, as an external planner's default `working_dir`:
/// its `command` is relative to the experiment file.
fn experiment_dir(source: &SourceFile) -> String {
    let dir = source.path().parent().unwrap_or(Path::new("."));
    let dir = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    std::path::absolute(dir)
        .unwrap_or_else(|_| dir.to_path_buf())
        .display()
        .to_string()
}

/// A planner's `scenarios`: a non-empty list of entries of the experiment's own `scenarios`, as
/// their scenario names (entries whose file did not load, already reported, are left out).
fn assigned_scenarios(
    source: &SourceFile,
    value: &Spanned<toml::Value>,
    field: &str,
    listed: &[(&str, Vec<String>)],
) -> Result<Vec<String>, Diagnostic> {
    let field = format!("{field}.scenarios");
    let written: Vec<String> = listed.iter().map(|(w, _)| format!("{w:?}")).collect();
    let problem = |message: String| source.diagnostic(value, field.clone(), message);
    let toml::Value::Array(items) = value.get_ref() else {
        return Err(problem(format!(
            "must be a list of this experiment's scenarios, some of {}",
            written.join(", ")
        )));
    };
    if items.is_empty() {
        return Err(problem(
            "names no scenario (leave it out to run on every scenario)".to_string(),
        ));
    }
    let mut names = Vec::new();
    for (k, item) in items.iter().enumerate() {
        let found = item
            .as_str()
            .and_then(|text| listed.iter().find(|(w, _)| *w == text));
        let Some((_, name)) = found else {
            return Err(source.diagnostic(
                value,
                format!("{field}[{k}]"),
                format!(
                    "{item} is not one of this experiment's scenarios: {}",
                    written.join(", ")
                ),
            ));
        };
        for name in name {
            if !names.contains(name) {
                names.push(name.clone());
            }
        }
    }
    Ok(names)
}
