//! `trials.csv` as the report holds it: the rows of each (scenario, planner) pair, read as a
//! stream.
//!
//! Design choice: rows go straight from the reader into their pair's list, each list reserved
//! for the pair's trials up front, so reading never holds the table twice (no growing one list
//! of every row, no copy when it grows) and a pair's rows are found without a scan. Every row is
//! kept: exact medians, quartiles and rank tests need every value.

use std::collections::HashMap;
use std::path::Path;

use anyhow::{Context, bail};

use crate::directory::Identity;
use crate::record::TrialRecord;

/// Fewer bytes than any `trials.csv` row takes (its 25 fields, one-letter names, empty options).
const SHORTEST_ROW_BYTES: u64 = 32;

/// The rows of a run, by (scenario, planner) pair in the experiment's order.
pub struct TrialTable {
    planners: usize,
    pairs: Vec<Vec<TrialRecord>>,
}

impl TrialTable {
    /// Reads `trials.csv` at `path` of a run of `identity`; a row of a scenario or planner the
    /// run does not have is an error naming its line.
    pub fn read(path: &Path, identity: &Identity) -> anyhow::Result<Self> {
        let index = PairIndex::of(
            identity.scenarios.iter().map(|s| s.name.as_str()),
            identity.planners.iter().map(|p| p.label.as_str()),
        );
        let mut table = Self::empty(identity.scenarios.len(), identity.planners.len());
        // No pair holds more rows than the run's trials, nor than the file could hold.
        let bytes = std::fs::metadata(path).map_or(0, |m| m.len());
        let most = identity.trials.min(bytes / SHORTEST_ROW_BYTES) as usize;
        let mut reader = csv::Reader::from_path(path)
            .with_context(|| format!("cannot read {}", path.display()))?;
        for (i, row) in reader.deserialize::<TrialRecord>().enumerate() {
            let row =
                row.with_context(|| format!("{}: row {} is malformed", path.display(), i + 2))?;
            let Some(pair) = index.of_row(&row) else {
                bail!(
                    "{}: row {} is of scenario {:?} and planner {:?}, which the run does not have",
                    path.display(),
                    i + 2,
                    row.scenario,
                    row.planner
                );
            };
            let list = &mut table.pairs[pair];
            if list.capacity() == 0 {
                list.reserve_exact(most);
            }
            list.push(row);
        }
        for list in &mut table.pairs {
            list.shrink_to_fit();
        }
        Ok(table)
    }

    /// `records` grouped by the names of `scenarios` and `planners` (rows of other names are
    /// left out).
    pub fn of(records: Vec<TrialRecord>, scenarios: &[String], planners: &[String]) -> Self {
        let index = PairIndex::of(
            scenarios.iter().map(String::as_str),
            planners.iter().map(String::as_str),
        );
        let mut table = Self::empty(scenarios.len(), planners.len());
        for row in records {
            if let Some(pair) = index.of_row(&row) {
                table.pairs[pair].push(row);
            }
        }
        table
    }

    fn empty(scenarios: usize, planners: usize) -> Self {
        Self {
            planners,
            pairs: (0..scenarios * planners).map(|_| Vec::new()).collect(),
        }
    }

    /// The rows of scenario `si` and planner `pi`, in the order read.
    pub fn pair(&self, si: usize, pi: usize) -> &[TrialRecord] {
        &self.pairs[si * self.planners + pi]
    }

    /// Every row, pair by pair.
    pub fn iter(&self) -> impl Iterator<Item = &TrialRecord> {
        self.pairs.iter().flatten()
    }

    /// The number of rows.
    pub fn len(&self) -> usize {
        self.pairs.iter().map(Vec::len).sum()
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Finds a row's pair by its scenario and planner names.
struct PairIndex<'a> {
    scenarios: HashMap<&'a str, usize>,
    planners: HashMap<&'a str, usize>,
}

impl<'a> PairIndex<'a> {
    fn of(
        scenarios: impl Iterator<Item = &'a str>,
        planners: impl Iterator<Item = &'a str>,
    ) -> Self {
        Self {
            scenarios: scenarios.enumerate().map(|(i, s)| (s, i)).collect(),
            planners: planners.enumerate().map(|(i, p)| (p, i)).collect(),
        }
    }

    /// The index of `row`'s pair in [`TrialTable::pairs`], if its names are known.
    fn of_row(&self, row: &TrialRecord) -> Option<usize> {
        let si = *self.scenarios.get(row.scenario.as_str())?;
        let pi = *self.planners.get(row.planner.as_str())?;
        Some(si * self.planners.len() + pi)
    }
}
