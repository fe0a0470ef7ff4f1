//! What a sweep leaves in the results directory: the base name and swept values of a planner
//! or scenario ([`Sweep`], in `meta.json`), and how a report groups entries by them.
//!
//! Design choice: the run expands sweeps into ordinary entries before any trial; only these
//! labels ride along, so a report can draw a sweep without knowing how it was expanded.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// What a swept planner or scenario stands for: its base name and its values of the swept keys.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sweep {
    /// The planner's label or the family's, without the swept values.
    pub base: String,
    /// Each swept key with its value here, in the order written.
    pub values: Vec<(String, f64)>,
}

/// Groups of swept entries for the report: for each base name and swept key that takes more
/// than one value, the entries (by index) with their value of that key.
pub fn axes(sweeps: &[Option<&Sweep>]) -> BTreeMap<(String, String), Vec<(usize, f64)>> {
    let mut axes: BTreeMap<(String, String), Vec<(usize, f64)>> = BTreeMap::new();
    for (i, sweep) in sweeps.iter().enumerate() {
        let Some(sweep) = sweep else { continue };
        for (key, value) in &sweep.values {
            axes.entry((sweep.base.clone(), key.clone()))
                .or_default()
                .push((i, *value));
        }
    }
    axes.retain(|_, points| {
        let first = points[0].1;
        points.iter().any(|&(_, v)| v != first)
    });
    axes
}

/// The series a scenario belongs to: its name without a trailing `-N` (`forest-density0.1-3`
/// and `arena-12` are of the series `forest-density0.1` and `arena`; `forest-12` of `forest`).
pub fn series_of(name: &str) -> &str {
    match name.rsplit_once('-') {
        Some((stem, index)) if !index.is_empty() && index.bytes().all(|b| b.is_ascii_digit()) => {
            stem
        }
        _ => name,
    }
}

/// Up to this many scenarios, each gets its own charts and tables in a report; past it, only
/// the first of each series ([`series_of`]), the rest being in the CSVs and the sweep tables.
pub const IN_FULL_UP_TO: usize = 12;

/// Which of `scenarios` a report draws and tabulates one by one (and a run records trial-0
/// figures for): all up to [`IN_FULL_UP_TO`], else the first of each series.
pub fn in_full(scenarios: &[String]) -> Vec<bool> {
    if scenarios.len() <= IN_FULL_UP_TO {
        return vec![true; scenarios.len()];
    }
    let mut seen = std::collections::HashSet::new();
    scenarios
        .iter()
        .map(|name| seen.insert(series_of(name)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_drop_a_trailing_index() {
        assert_eq!(series_of("forest-density0.1-3"), "forest-density0.1");
        assert_eq!(series_of("arena-12"), "arena");
        assert_eq!(series_of("paper-code"), "paper-code");
        assert_eq!(series_of("x-"), "x-");
    }

    #[test]
    fn axes_keep_keys_that_vary() {
        let s = |base: &str, values: &[(&str, f64)]| Sweep {
            base: base.into(),
            values: values.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
        };
        let (a, b, c) = (
            s("f", &[("density", 0.1), ("gap", 1.0)]),
            s("f", &[("density", 0.2), ("gap", 1.0)]),
            s("g", &[("walls", 2.0)]),
        );
        let axes = axes(&[Some(&a), None, Some(&b), Some(&c)]);
        assert_eq!(axes.len(), 1);
        assert_eq!(
            axes[&("f".into(), "density".into())],
            vec![(0, 0.1), (2, 0.2)]
        );
    }
}
