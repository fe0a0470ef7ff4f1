//! Moving AI `.scen` files as experiment scenarios: which problems an entry selects, and each
//! selected problem as a [`ScenarioEntry`] on its map.
//!
//! An entry of an experiment's `scenarios` is a `.scen` path (every problem) or a table
//! `{ scen = PATH, first = F, count = N }` (problems F .. F + N − 1, counting problems from 0, not
//! lines) or `{ scen = PATH, per_bucket = K }` (K problems of each bucket, drawn with the
//! experiment's seed), each optionally with `goal_tolerance` (default
//! [`DEFAULT_GOAL_TOLERANCE`]). Each problem becomes the scenario `<map stem>-<index>`, its map
//! found beside the `.scen` by the basename of its map column.
//!
//! Design choice: a problem's scenario is built directly from the parsed map, not by reading a
//! scenario file per problem, so the 1810 problems of a 512 x 512 map parse it once and share
//! its cells; the scenario text a results directory keeps is the one that states the same
//! scenario (`scenario::movingai::scen_scenario`, whose test holds the two together).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use geometry::seed::{trial_rng, trial_seed};
use rand::RngExt;
use scenario::movingai::{
    DEFAULT_GOAL_TOLERANCE, GridMap, ScenProblem, check_fits, load_scen, scen_scenario,
};

use crate::scenario_entry::ScenarioEntry;

/// Which problems of a `.scen` file an entry takes.
#[derive(Clone, Debug, PartialEq)]
pub enum Selection {
    /// Every problem.
    All,
    /// `count` problems from index `first` (`None`: to the end).
    Range {
        /// The first index, from 0.
        first: usize,
        /// How many.
        count: Option<usize>,
    },
    /// Up to this many problems of each bucket, drawn with the experiment's seed.
    PerBucket(usize),
}

/// A `.scen` entry of an experiment, checked.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenEntry {
    /// The `.scen` file, resolved.
    pub path: PathBuf,
    /// Which problems.
    pub selection: Selection,
    /// The goal tolerance of every selected problem.
    pub goal_tolerance: f64,
}

/// Keys an entry table may have.
pub const KEYS: [&str; 5] = ["scen", "first", "count", "per_bucket", "goal_tolerance"];

/// Salt of the per-bucket draws, so they share no stream with the trials' seeds.
const SELECTION_SALT: u64 = 0x5343_454E_5345_4C45; // "SCENSELE"

/// The indices an entry selects among `problems`, in file order. Per bucket, the generator
/// `trial_rng(trial_seed(seed ^ SELECTION_SALT, bucket))` draws `k` distinct problems of the
/// bucket by a partial Fisher–Yates shuffle of its indices.
pub fn select(
    problems: &[ScenProblem],
    selection: &Selection,
    seed: u64,
) -> Result<Vec<usize>, String> {
    let n = problems.len();
    match *selection {
        Selection::All => Ok((0..n).collect()),
        Selection::Range { first, count } => {
            let end = count.map_or(n, |c| first + c);
            if first >= n || end > n {
                return Err(format!(
                    "asks for problems {first} to {} but the file has {n} (indices from 0)",
                    end.saturating_sub(1)
                ));
            }
            Ok((first..end).collect())
        }
        Selection::PerBucket(k) => {
            let mut buckets: BTreeMap<u32, Vec<usize>> = BTreeMap::new();
            for (i, p) in problems.iter().enumerate() {
                buckets.entry(p.bucket).or_default().push(i);
            }
            let mut chosen = Vec::new();
            for (bucket, mut members) in buckets {
                let mut rng = trial_rng(trial_seed(seed ^ SELECTION_SALT, u64::from(bucket)));
                let take = k.min(members.len());
                for j in 0..take {
                    let pick = rng.random_range(j..members.len());
                    members.swap(j, pick);
                }
                chosen.extend_from_slice(&members[..take]);
            }
            chosen.sort_unstable();
            Ok(chosen)
        }
    }
}

/// A map read once for every problem on it: the parsed map, its grid and its file's bytes.
struct LoadedMap {
    map: GridMap,
    grid: geometry::Grid,
    bytes: Arc<[u8]>,
}

/// The scenarios an entry selects, or every problem with the files found as one message
/// (naming the file and line).
pub fn load(entry: &ScenEntry, seed: u64) -> Result<Vec<ScenarioEntry>, String> {
    let problems = load_scen(&entry.path).map_err(|e| e.to_string())?;
    let chosen = select(&problems, &entry.selection, seed)?;
    let dir = entry.path.parent().unwrap_or(Path::new("")).to_path_buf();
    let mut maps: BTreeMap<String, LoadedMap> = BTreeMap::new();
    let mut scenarios = Vec::with_capacity(chosen.len());
    for index in chosen {
        let problem = &problems[index];
        let name = problem.map_name().to_string();
        if !maps.contains_key(&name) {
            let path = dir.join(&name);
            let bytes = std::fs::read(&path).map_err(|e| {
                format!(
                    "{}:{}: its map {} cannot be read: {e}",
                    entry.path.display(),
                    problem.line,
                    path.display()
                )
            })?;
            let text = String::from_utf8_lossy(&bytes);
            let map = GridMap::parse(&path, &text).map_err(|e| e.to_string())?;
            let grid = map
                .to_grid(geometry::DVec2::ZERO, 1.0)
                .map_err(|e| format!("{}: {e}", path.display()))?;
            let bytes = bytes.into();
            maps.insert(name.clone(), LoadedMap { map, grid, bytes });
        }
        let loaded = &maps[&name];
        check_fits(problem, &loaded.map, &entry.path).map_err(|e| e.to_string())?;
        let (scenario, text) = scen_scenario(
            problem,
            index,
            &loaded.map,
            &loaded.grid,
            entry.goal_tolerance,
        );
        scenarios.push(ScenarioEntry::new(
            dir.join(format!("{}.toml", scenario.name)),
            text,
            vec![(PathBuf::from(&name), loaded.bytes.clone())],
            scenario,
        ));
    }
    Ok(scenarios)
}

/// Reads an entry table's values: `Err` names the key and what is wrong.
pub fn parse_table(table: &toml::Table, base: &Path) -> Result<ScenEntry, (String, String)> {
    if let Some(key) = table.keys().find(|k| !KEYS.contains(&k.as_str())) {
        return Err((
            key.clone(),
            format!("unknown key; a .scen entry takes {}", KEYS.join(", ")),
        ));
    }
    let Some(scen) = table.get("scen").and_then(toml::Value::as_str) else {
        return Err(("scen".into(), "needs the path of a .scen file".into()));
    };
    let whole = |key: &str, min: i64| -> Result<Option<usize>, (String, String)> {
        match table.get(key) {
            None => Ok(None),
            Some(toml::Value::Integer(n)) if *n >= min => Ok(Some(*n as usize)),
            Some(other) => Err((
                key.into(),
                format!("must be a whole number ≥ {min}, got {other}"),
            )),
        }
    };
    let (first, count, per_bucket) = (
        whole("first", 0)?,
        whole("count", 1)?,
        whole("per_bucket", 1)?,
    );
    let selection = match (first, count, per_bucket) {
        (None, None, Some(k)) => Selection::PerBucket(k),
        (_, _, Some(_)) => {
            return Err((
                "per_bucket".into(),
                "cannot be combined with `first` or `count`".into(),
            ));
        }
        (None, None, None) => Selection::All,
        (first, count, None) => Selection::Range {
            first: first.unwrap_or(0),
            count,
        },
    };
    let goal_tolerance = match table.get("goal_tolerance") {
        None => DEFAULT_GOAL_TOLERANCE,
        Some(v) => match v.as_float().or_else(|| v.as_integer().map(|i| i as f64)) {
            Some(t) if t.is_finite() && t > 0.0 => t,
            _ => {
                return Err((
                    "goal_tolerance".into(),
                    format!("must be a positive number, got {v}"),
                ));
            }
        },
    };
    Ok(ScenEntry {
        path: scenario::file::normalized(&base.join(scen)),
        selection,
        goal_tolerance,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn problems(buckets: &[u32]) -> Vec<ScenProblem> {
        buckets
            .iter()
            .enumerate()
            .map(|(i, &bucket)| ScenProblem {
                line: i + 2,
                bucket,
                map: "m.map".into(),
                size: None,
                start: (0, 0),
                goal: (1, 1),
                optimal: 1.0,
                optimal_decimals: 0,
            })
            .collect()
    }

    #[test]
    fn ranges_and_buckets() {
        let p = problems(&[0, 0, 0, 1, 1, 2, 2, 2, 2]);
        assert_eq!(select(&p, &Selection::All, 1).unwrap().len(), 9);
        let range = Selection::Range {
            first: 2,
            count: Some(3),
        };
        assert_eq!(select(&p, &range, 1).unwrap(), [2, 3, 4]);
        let tail = Selection::Range {
            first: 7,
            count: None,
        };
        assert_eq!(select(&p, &tail, 1).unwrap(), [7, 8]);
        let beyond = Selection::Range {
            first: 7,
            count: Some(3),
        };
        assert!(
            select(&p, &beyond, 1)
                .unwrap_err()
                .contains("the file has 9")
        );
        // One of each bucket, the same for the same seed, in file order.
        let one = select(&p, &Selection::PerBucket(1), 7).unwrap();
        assert_eq!(one.len(), 3);
        assert_eq!(
            one.iter().map(|&i| p[i].bucket).collect::<Vec<_>>(),
            [0, 1, 2]
        );
        assert_eq!(select(&p, &Selection::PerBucket(1), 7).unwrap(), one);
        // More than a bucket holds takes all of it.
        assert_eq!(select(&p, &Selection::PerBucket(9), 7).unwrap().len(), 9);
        // Over seeds, every member of a bucket is drawn (so the draw is not stuck).
        let drawn: std::collections::BTreeSet<usize> = (0..200)
            .map(|seed| select(&p, &Selection::PerBucket(1), seed).unwrap()[2])
            .collect();
        assert_eq!(drawn.into_iter().collect::<Vec<_>>(), [5, 6, 7, 8]);
    }

    #[test]
    fn tables_are_checked() {
        let table = |text: &str| -> toml::Table { toml::from_str(text).unwrap() };
        let base = Path::new("dir");
        let e = parse_table(&table("scen = \"a.scen\"\nper_bucket = 2"), base).unwrap();
        assert_eq!(e.selection, Selection::PerBucket(2));
        assert_eq!(e.path, Path::new("dir/a.scen"));
        assert_eq!(e.goal_tolerance, DEFAULT_GOAL_TOLERANCE);
        let e = parse_table(
            &table("scen = \"a.scen\"\ncount = 4\ngoal_tolerance = 1"),
            base,
        );
        assert_eq!(
            e.unwrap().selection,
            Selection::Range {
                first: 0,
                count: Some(4)
            }
        );
        let bad = |text: &str| parse_table(&table(text), base).unwrap_err().0;
        assert_eq!(
            bad("scen = \"a.scen\"\nfirst = 1\nper_bucket = 2"),
            "per_bucket"
        );
        assert_eq!(bad("scen = \"a.scen\"\ncount = 0"), "count");
        assert_eq!(bad("scen = \"a.scen\"\nfrist = 0"), "frist");
        assert_eq!(bad("first = 0"), "scen");
        assert_eq!(
            bad("scen = \"a.scen\"\ngoal_tolerance = -1"),
            "goal_tolerance"
        );
    }
}
