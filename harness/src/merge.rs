//! `harness merge DIR... --out DIR`: shard directories into one result, as if run whole.
//!
//! Design choice: merging trusts nothing it can check. Every shard must come from the same
//! experiment (identities equal but for the shard), every shard of `1..=N` must be present once,
//! and every (scenario, planner, trial) row must appear exactly once; anything else is an error
//! that names the missing or doubled shards and trials. Rows are then sorted exactly as a whole
//! run sorts them, so the merged `trials.csv` equals a single run's (timing columns aside).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};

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

/// Merges the shard directories `inputs` into `out`.
pub fn merge(inputs: &[PathBuf], out: &Path, command: Vec<String>) -> anyhow::Result<MergeReport> {
    if inputs.is_empty() {
        bail!("name at least one shard directory");
    }
    let mut loaded = Vec::new();
    for dir in inputs {
        let results = load_results(dir).with_context(|| format!("reading shard {}", dir.display()))?;
        loaded.push((dir, results.meta, results.records, results.paths, results.traces));
    }
    let whole = |m: &Meta| Identity {
        shard: None,
        ..m.identity.clone()
    };
    let identity = whole(&loaded[0].1);
    for (dir, meta, ..) in &loaded[1..] {
        if whole(meta) != identity {
            bail!(
                "{} comes from a different experiment than {} (names, seeds, trials, scenarios or planner parameters differ)",
                dir.display(),
                loaded[0].0.display()
            );
        }
    }

    let mut by_shard: BTreeMap<u64, &Path> = BTreeMap::new();
    let count = loaded[0].1.identity.shard.map(|s| s.count);
    for (dir, meta, ..) in &loaded {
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
                loaded[0].0.display(),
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
                let trials: Vec<u64> = (0..identity.trials).filter(|t| t % count == k - 1).collect();
                format!("shard {k}/{count} (trials {})", list(&trials))
            })
            .collect();
        bail!("missing {}", parts.join("; "));
    }

    // Check and order every row as a whole run orders it.
    let scenario_index: BTreeMap<&str, usize> = identity
        .scenarios
        .iter()
        .enumerate()
        .map(|(i, s)| (s.name.as_str(), i))
        .collect();
    let planner_index: BTreeMap<&str, usize> = identity
        .planners
        .iter()
        .enumerate()
        .map(|(i, p)| (p.label.as_str(), i))
        .collect();
    let key_of = |scenario: &str, planner: &str, trial: u64| -> anyhow::Result<(usize, usize, u64)> {
        Ok((
            *scenario_index
                .get(scenario)
                .with_context(|| format!("unknown scenario {scenario:?} in a shard"))?,
            *planner_index
                .get(planner)
                .with_context(|| format!("unknown planner {planner:?} in a shard"))?,
            trial,
        ))
    };
    let mut rows: BTreeMap<(usize, usize, u64), TrialRecord> = BTreeMap::new();
    let mut doubled = Vec::new();
    let mut paths: Vec<((usize, usize, u64, u64), PathRow)> = Vec::new();
    let mut traces: Vec<((usize, usize, u64), TraceRow)> = Vec::new();
    for (_, _, records, shard_paths, shard_traces) in loaded.iter() {
        for r in records {
            let key = key_of(&r.scenario, &r.planner, r.trial)?;
            if rows.insert(key, r.clone()).is_some() {
                doubled.push(r.trial);
            }
        }
        for p in shard_paths.iter().flatten() {
            let (s, pl, t) = key_of(&p.scenario, &p.planner, p.trial)?;
            paths.push(((s, pl, t, p.index), p.clone()));
        }
        for r in shard_traces {
            traces.push((key_of(&r.scenario, &r.planner, r.trial)?, r.clone()));
        }
    }
    if !doubled.is_empty() {
        doubled.sort_unstable();
        doubled.dedup();
        bail!("trials {} appear in more than one shard", list(&doubled));
    }
    let expected = identity.pairs() * identity.trials as usize;
    if rows.len() != expected {
        let present: std::collections::BTreeSet<u64> = rows.keys().map(|k| k.2).collect();
        let absent: Vec<u64> = (0..identity.trials).filter(|t| !present.contains(t)).collect();
        bail!(
            "the shards hold {} of {expected} trial rows; missing trials {}",
            rows.len(),
            list(&absent)
        );
    }

    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    if let Ok(text) = std::fs::read_to_string(out.join(META_FILE)) {
        let existing: Option<Meta> = serde_json::from_str(&text).ok();
        if existing.is_none_or(|m| m.identity != identity) {
            bail!(
                "{} already holds other results; remove them or choose another --out",
                out.display()
            );
        }
    }
    let records: Vec<TrialRecord> = rows.into_values().collect();
    write_atomically(out, TRIALS_FILE, |w| Ok(write_csv(&records, &TRIAL_HEADER, w)?))?;
    if identity.paths {
        paths.sort_by_key(|(k, _)| *k);
        let rows: Vec<PathRow> = paths.into_iter().map(|(_, r)| r).collect();
        write_atomically(out, PATHS_FILE, |w| Ok(write_csv(&rows, &PATH_HEADER, w)?))?;
    }
    // A stable sort keeps each trial's improvements in the order the planner recorded them.
    traces.sort_by_key(|(k, _)| *k);
    let traces: Vec<TraceRow> = traces.into_iter().map(|(_, r)| r).collect();
    write_traces(out, &traces)?;
    let first = &loaded[0].1;
    let meta = Meta {
        identity,
        command,
        threads: loaded.iter().map(|(_, m, ..)| m.threads).max().unwrap_or(1),
        harness_version: env!("CARGO_PKG_VERSION").to_string(),
        git_commit: first.git_commit.clone(),
        scenario_files: first.scenario_files.clone(),
        trials_total: records.len() as u64,
        complete: true,
        trials_seconds: loaded.iter().map(|(_, m, ..)| m.trials_seconds).sum(),
        peak_rss_kib: loaded.iter().filter_map(|(_, m, ..)| m.peak_rss_kib).max(),
    };
    write_meta(out, &meta)?;
    Ok(MergeReport {
        shards: loaded.len(),
        trials: records.len(),
    })
}
