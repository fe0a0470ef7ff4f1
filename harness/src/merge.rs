//! `harness merge DIR... --out DIR`: shard directories into one result, as if run whole; or
//! whole runs (ours, or imported from OMPL) side by side in one result.
//!
//! Design choice: merging trusts nothing it can check. Every shard must come from the same
//! experiment (identities equal but for the shard), every shard of `1..=N` must be present once,
//! and every (scenario, planner, trial) row must appear exactly once; anything else is an error
//! that names the missing or doubled shards and trials. Rows are then sorted exactly as a whole
//! run sorts them, so the merged `trials.csv` equals a single run's (timing columns aside).
//! Whole runs (no shard) are combined instead: their planners side by side, each on its own
//! run's scenarios; a scenario of one name must be the same file in every run, and a planner
//! label may appear in one run only.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};

use crate::figures::{
    Figures, FirstTrial, LaterTrial, copy_scenario_copies, read_figures, write_figures,
};
use crate::record::{PATH_HEADER, PathRow, TRIAL_HEADER, TraceRow, TrialRecord, write_csv};
use crate::run::{
    Identity, META_FILE, Meta, PATHS_FILE, TRIALS_FILE, load_results, write_atomically, write_meta,
    write_traces,
};

/// What a merge wrote.
#[derive(Debug, PartialEq, Eq)]
pub struct MergeReport {
    /// Shards merged.
    pub shards: usize,
    /// Trial rows written.
    pub trials: usize,
    /// Whether whole runs were set side by side rather than shards merged.
    pub combined: bool,
}

fn list(items: &[u64]) -> String {
    let shown: Vec<String> = items.iter().take(10).map(u64::to_string).collect();
    let more = if items.len() > 10 {
        format!(" and {} more", items.len() - 10)
    } else {
        String::new()
    };
    format!("{}{more}", shown.join(", "))
}

/// One shard directory, read.
struct ShardResults {
    dir: PathBuf,
    meta: Meta,
    records: Vec<TrialRecord>,
    paths: Option<Vec<PathRow>>,
    traces: Vec<TraceRow>,
    figures: Figures,
}

/// A row's place in a whole run: (scenario, planner, trial) in the experiment's order.
type Place = (usize, usize, u64);

/// Merges the shard directories `inputs` into `out`.
pub fn merge(inputs: &[PathBuf], out: &Path, command: Vec<String>) -> anyhow::Result<MergeReport> {
    if inputs.is_empty() {
        bail!("name at least one shard directory");
    }
    let bar = crate::progress::steps(inputs.len() as u64 + 1);
    let mut loaded = Vec::new();
    for dir in inputs {
        bar.set_message(format!("reading {}", dir.display()));
        let results =
            load_results(dir).with_context(|| format!("reading shard {}", dir.display()))?;
        bar.inc(1);
        let figures = read_figures(dir)?.unwrap_or_default();
        loaded.push(ShardResults {
            dir: dir.clone(),
            meta: results.meta,
            records: results.records,
            paths: results.paths,
            traces: results.traces,
            figures,
        });
    }
    let combining = loaded.len() > 1 && loaded.iter().all(|s| s.meta.identity.shard.is_none());
    let identity = if combining {
        combined_identity(&loaded)?
    } else {
        let identity = common_identity(&loaded)?;
        check_every_shard_once(&loaded, &identity)?;
        identity
    };
    let order = Order::of(&identity);
    let merged = Merged::collect(&loaded, &order)?;
    if !combining {
        merged.check_complete(&identity)?;
    }
    refuse_other_results(out, &identity)?;
    let trials = merged.rows.len();
    bar.set_message(format!("writing {}", out.display()));
    merged.write(out, &identity)?;
    bar.finish_and_clear();
    copy_every_scenario(&loaded, out)?;
    let first = &loaded[0].meta;
    let meta = Meta {
        identity,
        command,
        threads: loaded.iter().map(|s| s.meta.threads).max().unwrap_or(1),
        harness_version: env!("CARGO_PKG_VERSION").to_string(),
        git_commit: first.git_commit.clone(),
        scenario_files: union(loaded.iter().map(|s| &s.meta.scenario_files)),
        report: first.report.clone(),
        trials_total: trials as u64,
        complete: true,
        trials_seconds: loaded.iter().map(|s| s.meta.trials_seconds).sum(),
        peak_rss_kib: loaded.iter().filter_map(|s| s.meta.peak_rss_kib).max(),
        imported: loaded
            .iter()
            .flat_map(|s| s.meta.imported.iter().cloned())
            .collect(),
    };
    write_meta(out, &meta)?;
    Ok(MergeReport {
        shards: loaded.len(),
        trials,
        combined: combining,
    })
}

/// The experiment every shard comes from (its identity without the shard).
fn common_identity(loaded: &[ShardResults]) -> anyhow::Result<Identity> {
    let whole = |m: &Meta| Identity {
        shard: None,
        ..m.identity.clone()
    };
    let identity = whole(&loaded[0].meta);
    for shard in &loaded[1..] {
        if whole(&shard.meta) != identity {
            bail!(
                "{} comes from a different experiment than {} (names, seeds, trials, scenarios or \
                    planner parameters differ)",
                shard.dir.display(),
                loaded[0].dir.display()
            );
        }
    }
    Ok(identity)
}

/// The items of every list, each once, in order of first appearance.
fn union<'a, T: PartialEq + Clone + 'a>(lists: impl Iterator<Item = &'a Vec<T>>) -> Vec<T> {
    let mut all: Vec<T> = Vec::new();
    for item in lists.flatten() {
        if !all.contains(item) {
            all.push(item.clone());
        }
    }
    all
}

/// The identity of whole runs set side by side: every scenario once (one name, one file), every
/// planner of every run (labels unique), each on the scenarios of its own run.
fn combined_identity(loaded: &[ShardResults]) -> anyhow::Result<Identity> {
    let first = &loaded[0].meta.identity;
    let mut identity = Identity {
        name: loaded
            .iter()
            .map(|s| s.meta.identity.name.as_str())
            .collect::<Vec<_>>()
            .join("+"),
        trials: loaded
            .iter()
            .map(|s| s.meta.identity.trials)
            .max()
            .unwrap_or(0),
        paths: loaded.iter().all(|s| s.meta.identity.paths),
        scenarios: Vec::new(),
        planners: Vec::new(),
        ..first.clone()
    };
    for shard in loaded {
        let id = &shard.meta.identity;
        if id.beta != first.beta {
            bail!(
                "{} weighs κ in J by β = {}, {} by β = {}: their objective J differ",
                shard.dir.display(),
                id.beta,
                loaded[0].dir.display(),
                first.beta
            );
        }
        if id.time_limit_ms != first.time_limit_ms {
            identity.time_limit_ms = None;
        }
        for scenario in &id.scenarios {
            match identity.scenarios.iter().find(|s| s.name == scenario.name) {
                Some(known) if known.digest != scenario.digest => bail!(
                    "scenario {:?} of {} is not the file of the same name in another input \
                        (their digests differ)",
                    scenario.name,
                    shard.dir.display()
                ),
                Some(_) => {}
                None => identity.scenarios.push(scenario.clone()),
            }
        }
        let names: Vec<String> = id.scenarios.iter().map(|s| s.name.clone()).collect();
        for planner in &id.planners {
            if identity.planners.iter().any(|p| p.label == planner.label) {
                bail!(
                    "planner {:?} of {} is in another input too; give one of them another \
                        `label`",
                    planner.label,
                    shard.dir.display()
                );
            }
            let mut entry = planner.clone();
            if entry.scenarios.is_empty() {
                entry.scenarios = names.clone();
            }
            identity.planners.push(entry);
        }
    }
    Ok(identity)
}

/// Copies each scenario from the first input that holds it.
fn copy_every_scenario(loaded: &[ShardResults], out: &Path) -> anyhow::Result<()> {
    let mut copied: Vec<String> = Vec::new();
    for shard in loaded {
        let mut own = shard.meta.identity.clone();
        own.scenarios.retain(|s| !copied.contains(&s.name));
        copy_scenario_copies(&shard.dir, out, &own)?;
        copied.extend(own.scenarios.into_iter().map(|s| s.name));
    }
    Ok(())
}

/// Every shard `1..=N` of one split is present exactly once.
fn check_every_shard_once(loaded: &[ShardResults], identity: &Identity) -> anyhow::Result<()> {
    let mut by_shard: BTreeMap<u64, &Path> = BTreeMap::new();
    let count = loaded[0].meta.identity.shard.map(|s| s.count);
    for ShardResults { dir, meta, .. } in loaded {
        let Some(shard) = meta.identity.shard else {
            bail!(
                "{} is a whole run, not a shard: there is nothing to merge it with",
                dir.display()
            );
        };
        if Some(shard.count) != count {
            bail!(
                "{} is shard {shard}, but {} splits the trials into {} shards",
                dir.display(),
                loaded[0].dir.display(),
                count.unwrap_or(0)
            );
        }
        if let Some(first) = by_shard.insert(shard.index, dir) {
            bail!(
                "shard {shard} is given twice: {} and {}",
                first.display(),
                dir.display()
            );
        }
    }
    let count = count.unwrap_or(0);
    let missing: Vec<u64> = (1..=count).filter(|k| !by_shard.contains_key(k)).collect();
    if !missing.is_empty() {
        let parts: Vec<String> = missing
            .iter()
            .map(|&k| {
                let trials: Vec<u64> = (0..identity.trials)
                    .filter(|t| t % count == k - 1)
                    .collect();
                format!("shard {k}/{count} (trials {})", list(&trials))
            })
            .collect();
        bail!("missing {}", parts.join("; "));
    }
    Ok(())
}

/// The experiment's order of scenarios and planners, by name.
struct Order<'a> {
    scenarios: BTreeMap<&'a str, usize>,
    planners: BTreeMap<&'a str, usize>,
}

impl<'a> Order<'a> {
    fn of(identity: &'a Identity) -> Self {
        Self {
            scenarios: identity
                .scenarios
                .iter()
                .enumerate()
                .map(|(i, s)| (s.name.as_str(), i))
                .collect(),
            planners: identity
                .planners
                .iter()
                .enumerate()
                .map(|(i, p)| (p.label.as_str(), i))
                .collect(),
        }
    }

    fn place(&self, scenario: &str, planner: &str, trial: u64) -> anyhow::Result<Place> {
        Ok((
            *self
                .scenarios
                .get(scenario)
                .with_context(|| format!("unknown scenario {scenario:?} in a shard"))?,
            *self
                .planners
                .get(planner)
                .with_context(|| format!("unknown planner {planner:?} in a shard"))?,
            trial,
        ))
    }
}

/// Every shard's rows, each at its place in a whole run.
struct Merged {
    rows: BTreeMap<Place, TrialRecord>,
    paths: Vec<((Place, u64), PathRow)>,
    traces: Vec<(Place, TraceRow)>,
    figures: Vec<(Place, FirstTrial)>,
    later: Vec<(Place, LaterTrial)>,
}

impl Merged {
    /// Places every row; a trial in two shards is an error naming it.
    fn collect(loaded: &[ShardResults], order: &Order<'_>) -> anyhow::Result<Self> {
        let mut merged = Self {
            rows: BTreeMap::new(),
            paths: Vec::new(),
            traces: Vec::new(),
            figures: Vec::new(),
            later: Vec::new(),
        };
        let mut doubled = Vec::new();
        for shard in loaded {
            for r in &shard.records {
                if merged
                    .rows
                    .insert(order.place(&r.scenario, &r.planner, r.trial)?, r.clone())
                    .is_some()
                {
                    doubled.push(r.trial);
                }
            }
            for p in shard.paths.iter().flatten() {
                let place = order.place(&p.scenario, &p.planner, p.trial)?;
                merged.paths.push(((place, p.index), p.clone()));
            }
            for r in &shard.traces {
                merged
                    .traces
                    .push((order.place(&r.scenario, &r.planner, r.trial)?, r.clone()));
            }
            for f in &shard.figures.first_trials {
                merged
                    .figures
                    .push((order.place(&f.scenario, &f.planner, 0)?, f.clone()));
            }
            for f in &shard.figures.later_trials {
                merged
                    .later
                    .push((order.place(&f.scenario, &f.planner, f.trial)?, f.clone()));
            }
        }
        if !doubled.is_empty() {
            doubled.sort_unstable();
            doubled.dedup();
            bail!("trials {} appear in more than one shard", list(&doubled));
        }
        Ok(merged)
    }

    /// Every trial of the experiment is present.
    fn check_complete(&self, identity: &Identity) -> anyhow::Result<()> {
        let expected = identity.pairs() * identity.trials as usize;
        if self.rows.len() != expected {
            let present: std::collections::BTreeSet<u64> = self.rows.keys().map(|k| k.2).collect();
            let absent: Vec<u64> = (0..identity.trials)
                .filter(|t| !present.contains(t))
                .collect();
            bail!(
                "the shards hold {} of {expected} trial rows; missing trials {}",
                self.rows.len(),
                list(&absent)
            );
        }
        Ok(())
    }

    /// Writes the tables and figures in a whole run's order.
    fn write(mut self, out: &Path, identity: &Identity) -> anyhow::Result<()> {
        let records: Vec<TrialRecord> = self.rows.into_values().collect();
        write_atomically(out, TRIALS_FILE, |w| {
            Ok(write_csv(&records, &TRIAL_HEADER, w)?)
        })?;
        if identity.paths {
            self.paths.sort_by_key(|(k, _)| *k);
            let rows: Vec<PathRow> = self.paths.into_iter().map(|(_, r)| r).collect();
            write_atomically(out, PATHS_FILE, |w| Ok(write_csv(&rows, &PATH_HEADER, w)?))?;
        }
        // A stable sort keeps each trial's improvements in the order the planner recorded them.
        self.traces.sort_by_key(|(k, _)| *k);
        let traces: Vec<TraceRow> = self.traces.into_iter().map(|(_, r)| r).collect();
        write_traces(out, &traces)?;
        self.figures.sort_by_key(|(k, _)| *k);
        self.later.sort_by_key(|(k, _)| *k);
        let figures = Figures {
            first_trials: self.figures.into_iter().map(|(_, f)| f).collect(),
            later_trials: self.later.into_iter().map(|(_, f)| f).collect(),
        };
        write_figures(out, &figures)
    }
}

/// Refuses an output directory that holds another experiment's results.
fn refuse_other_results(out: &Path, identity: &Identity) -> anyhow::Result<()> {
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    if let Ok(text) = std::fs::read_to_string(out.join(META_FILE)) {
        let existing: Option<Meta> = serde_json::from_str(&text).ok();
        if existing.is_none_or(|m| m.identity != *identity) {
            bail!(
                "{} already holds other results; remove them or choose another --out",
                out.display()
            );
        }
    }
    Ok(())
}
