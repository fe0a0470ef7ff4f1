//! `harness merge DIR... --out DIR`: shard directories into one result, as if run whole; or
//! whole runs (ours, or imported from OMPL) side by side in one result.
//!
//! Design choices:
//! - Merging trusts nothing it can check. Every shard must come from the same experiment
//!   (identities equal but for the shard), every shard of `1..=N` must be present once, and the
//!   merged rows must be exactly the experiment's trials, each once; anything else is an error
//!   that names the missing or doubled shards and trials. The merged `trials.csv` equals a single
//!   run's (timing columns aside).
//! - Shards stream: each holds its rows in the whole run's order, so the tables are merged k ways
//!   by (scenario, planner, trial), holding one row per shard, never a shard whole.
//! - Whole runs (no shard) are combined instead: their planners side by side, each on its own
//!   run's scenarios; a scenario of one name must be the same file in every run, and a planner
//!   label may appear in one run only. Their rows are read whole and put in the combined order
//!   (a run's scenarios need not come in that order); such runs are comparisons of a few
//!   thousand trials, not a cluster's output.

use std::cmp::Reverse;
use std::collections::{BTreeMap, BinaryHeap};
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};
use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::run::TrialOrder;
use results::directory::{
    CONVERGENCE_FILE, Identity, META_FILE, Meta, PATHS_FILE, TRIALS_FILE, load_complete_meta,
    remove_if_present, write_atomically, write_meta,
};
use results::figures::{Figures, read_figures, write_figures};
use results::record::{
    PATH_HEADER, PathRow, TRACE_HEADER, TRIAL_HEADER, TraceRow, TrialRecord, read_csv,
};
use results::scenarios::copy_scenario_copies;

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

/// One input directory: its description and figures (its tables are read as they merge).
struct Input {
    dir: PathBuf,
    meta: Meta,
    figures: Figures,
}

/// Copies the step-through pages every input lists into `out/views/` (emptied first); a page
/// listed but missing, or two inputs' pages of one name, is an error.
fn copy_views(loaded: &[Input], out: &Path) -> anyhow::Result<()> {
    results::views::clear(out)?;
    let mut copied = std::collections::HashSet::new();
    for input in loaded {
        for file in input.figures.views.iter().filter_map(|v| v.file.as_ref()) {
            let (from, to) = (input.dir.join(file), out.join(file));
            if !copied.insert(file.clone()) {
                bail!("two inputs have a page {file}; merge them into separate directories");
            }
            if let Some(parent) = to.parent() {
                std::fs::create_dir_all(parent)
                    .with_context(|| format!("cannot create {}", parent.display()))?;
            }
            std::fs::copy(&from, &to).with_context(|| {
                format!(
                    "{} lists {file}, which cannot be copied",
                    input.dir.display()
                )
            })?;
        }
    }
    Ok(())
}

/// A row's place in the merged result: (scenario, planner, trial) in its order.
type Place = (usize, usize, u64);

/// Merges the shard directories `inputs` into `out`.
pub fn merge(inputs: &[PathBuf], out: &Path, command: Vec<String>) -> anyhow::Result<MergeReport> {
    if inputs.is_empty() {
        bail!("name at least one shard directory");
    }
    let mut loaded = Vec::new();
    for dir in inputs {
        let meta =
            load_complete_meta(dir).with_context(|| format!("reading shard {}", dir.display()))?;
        let figures = read_figures(dir)?.unwrap_or_default();
        loaded.push(Input {
            dir: dir.clone(),
            meta,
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
    refuse_other_results(out, &identity)?;
    let tables = Tables {
        loaded: &loaded,
        order: Order::of(&identity),
        combining,
    };
    let bar = report::progress::steps(4);
    bar.set_message(format!("merging {TRIALS_FILE}"));
    let trials = tables.merge_trials(out, &identity)?;
    bar.inc(1);
    bar.set_message(format!("merging {PATHS_FILE}"));
    if identity.paths {
        tables.merge::<PathRow>(out, PATHS_FILE, &PATH_HEADER)?;
    }
    bar.inc(1);
    bar.set_message(format!("merging {CONVERGENCE_FILE}"));
    if tables.merge::<TraceRow>(out, CONVERGENCE_FILE, &TRACE_HEADER)? == 0 {
        remove_if_present(&out.join(CONVERGENCE_FILE))?;
    }
    bar.inc(1);
    bar.set_message("figures and scenarios");
    write_figures(out, &tables.figures()?)?;
    copy_views(&loaded, out)?;
    copy_every_scenario(&loaded, out)?;
    bar.finish_and_clear();
    let first = &loaded[0].meta;
    let meta = Meta {
        identity: identity.clone(),
        command,
        threads: loaded.iter().map(|s| s.meta.threads).max().unwrap_or(1),
        harness_version: env!("CARGO_PKG_VERSION").to_string(),
        git_commit: first.git_commit.clone(),
        scenario_files: union(loaded.iter().map(|s| &s.meta.scenario_files)),
        report: first.report.clone(),
        trials_total: trials,
        complete: true,
        trials_seconds: loaded.iter().map(|s| s.meta.trials_seconds).sum(),
        peak_rss_kib: loaded.iter().filter_map(|s| s.meta.peak_rss_kib).max(),
        // The earliest shard's start (RFC 3339 in UTC sorts as time does).
        started: loaded.iter().filter_map(|s| s.meta.started.clone()).min(),
        // One machine when every input names the same one; none when they differ.
        machine: first
            .machine
            .clone()
            .filter(|m| loaded.iter().all(|s| s.meta.machine.as_ref() == Some(m))),
        warnings: loaded
            .iter()
            .flat_map(|s| s.meta.warnings.iter().cloned())
            .collect(),
        unmapped: union(loaded.iter().map(|s| &s.meta.unmapped)),
        imported: loaded
            .iter()
            .flat_map(|s| s.meta.imported.iter().cloned())
            .collect(),
    };
    write_meta(out, &meta)?;
    Ok(MergeReport {
        shards: loaded.len(),
        trials: trials as usize,
        combined: combining,
    })
}

/// The experiment every shard comes from (its identity without the shard).
fn common_identity(loaded: &[Input]) -> anyhow::Result<Identity> {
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
fn combined_identity(loaded: &[Input]) -> anyhow::Result<Identity> {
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
        if id.budget != first.budget {
            bail!(
                "{} shares the budget {:?} among its planners, {} {:?}: set side by side, \
                    their planners would not have run on equal terms",
                shard.dir.display(),
                id.budget.describe(),
                loaded[0].dir.display(),
                first.budget.describe()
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
fn copy_every_scenario(loaded: &[Input], out: &Path) -> anyhow::Result<()> {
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
fn check_every_shard_once(loaded: &[Input], identity: &Identity) -> anyhow::Result<()> {
    let mut by_shard: BTreeMap<u64, &Path> = BTreeMap::new();
    let count = loaded[0].meta.identity.shard.map(|s| s.count);
    for Input { dir, meta, .. } in loaded {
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

    fn place_of<T: Placed>(&self, row: &T) -> anyhow::Result<Place> {
        let (scenario, planner, trial) = row.names();
        self.place(scenario, planner, trial)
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

/// A table row, placed by its scenario, planner and trial.
trait Placed: Serialize + DeserializeOwned + 'static {
    fn names(&self) -> (&str, &str, u64);
}

impl Placed for TrialRecord {
    fn names(&self) -> (&str, &str, u64) {
        (&self.scenario, &self.planner, self.trial)
    }
}

impl Placed for PathRow {
    fn names(&self) -> (&str, &str, u64) {
        (&self.scenario, &self.planner, self.trial)
    }
}

impl Placed for TraceRow {
    fn names(&self) -> (&str, &str, u64) {
        (&self.scenario, &self.planner, self.trial)
    }
}

/// One input's rows of a table in the merged order, each with its place.
type Rows<'a, T> = Box<dyn Iterator<Item = anyhow::Result<(Place, T)>> + 'a>;

/// The inputs' tables, merged into one directory.
struct Tables<'a> {
    loaded: &'a [Input],
    order: Order<'a>,
    combining: bool,
}

impl Tables<'_> {
    /// Merges `trials.csv`, checking that its rows are the experiment's trials, each once (for
    /// shards: all of them); returns how many.
    fn merge_trials(&self, out: &Path, identity: &Identity) -> anyhow::Result<u64> {
        let mut check = TrialCheck {
            order: (!self.combining).then(|| TrialOrder::of(identity)),
            next: 0,
            last: None,
            missing: std::collections::BTreeSet::new(),
        };
        self.merge_checked::<TrialRecord>(out, TRIALS_FILE, &TRIAL_HEADER, Some(&mut check))
    }

    /// Merges the table `name` into `out` (an optional table absent from every input is not
    /// written); returns the rows written.
    fn merge<T: Placed>(&self, out: &Path, name: &str, header: &[&str]) -> anyhow::Result<u64> {
        self.merge_checked::<T>(out, name, header, None)
    }

    fn merge_checked<T: Placed>(
        &self,
        out: &Path,
        name: &str,
        header: &[&str],
        mut check: Option<&mut TrialCheck>,
    ) -> anyhow::Result<u64> {
        let optional = name == CONVERGENCE_FILE;
        let mut sources = Vec::with_capacity(self.loaded.len());
        for input in self.loaded {
            sources.push(self.rows::<T>(input.dir.join(name), optional)?);
        }
        let mut heads = KWay::start(sources)?;
        if optional && heads.is_empty() {
            return Ok(0);
        }
        let mut written = 0;
        write_atomically(out, name, |w| {
            let mut writer = csv::WriterBuilder::new().has_headers(false).from_writer(w);
            writer.write_record(header)?;
            while let Some((place, row)) = heads.pop()? {
                if let Some(check) = check.as_deref_mut() {
                    check.row(place, row.names())?;
                }
                writer.serialize(&row)?;
                written += 1;
            }
            if let Some(check) = check {
                check.end(written)?;
            }
            writer.flush()?;
            Ok(())
        })?;
        Ok(written)
    }

    /// The rows of one input's table `file`, in the merged order: a shard's streamed (and
    /// checked to be in order), a whole run's read and sorted.
    fn rows<T: Placed>(&self, file: PathBuf, optional: bool) -> anyhow::Result<Rows<'_, T>> {
        if optional && !file.is_file() {
            return Ok(Box::new(std::iter::empty()));
        }
        if self.combining {
            let mut rows = Vec::new();
            for row in read_csv::<T>(&file)? {
                rows.push((self.order.place_of(&row)?, row));
            }
            // Stable: a trial's path points and improvements keep their order.
            rows.sort_by_key(|(place, _)| *place);
            return Ok(Box::new(rows.into_iter().map(Ok)));
        }
        let reader = csv::Reader::from_path(&file)
            .with_context(|| format!("cannot read {}", file.display()))?;
        let mut last = None;
        Ok(Box::new(reader.into_deserialize::<T>().enumerate().map(
            move |(i, row)| {
                let at = || format!("{}: row {}", file.display(), i + 2);
                let row: T = row.with_context(|| format!("{} is malformed", at()))?;
                let place = self.order.place_of(&row).with_context(at)?;
                if last.is_some_and(|last| place < last) {
                    bail!("{} is out of the run's order (was the file edited?)", at());
                }
                last = Some(place);
                Ok((place, row))
            },
        )))
    }

    /// Every input's figures, in the merged order.
    fn figures(&self) -> anyhow::Result<Figures> {
        let (mut firsts, mut laters, mut views) = (Vec::new(), Vec::new(), Vec::new());
        for input in self.loaded {
            for v in &input.figures.views {
                views.push((self.order.place(&v.scenario, &v.planner, 0)?, v.clone()));
            }
            for f in &input.figures.first_trials {
                firsts.push((self.order.place(&f.scenario, &f.planner, 0)?, f.clone()));
            }
            for f in &input.figures.later_trials {
                laters.push((
                    self.order.place(&f.scenario, &f.planner, f.trial)?,
                    f.clone(),
                ));
            }
        }
        firsts.sort_by_key(|(place, _)| *place);
        laters.sort_by_key(|(place, _)| *place);
        views.sort_by_key(|(place, _)| *place);
        Ok(Figures {
            first_trials: firsts.into_iter().map(|(_, f)| f).collect(),
            later_trials: laters.into_iter().map(|(_, f)| f).collect(),
            views: views.into_iter().map(|(_, v)| v).collect(),
            maps: self
                .loaded
                .first()
                .map(|input| input.figures.maps.clone())
                .unwrap_or_default(),
        })
    }
}

/// A k-way merge: the next row of every input, smallest place first (ties: the earlier input,
/// and within an input the order of its rows).
struct KWay<'a, T> {
    sources: Vec<Rows<'a, T>>,
    heads: BinaryHeap<Reverse<(Place, usize)>>,
    pending: Vec<Option<T>>,
}

impl<'a, T> KWay<'a, T> {
    fn start(sources: Vec<Rows<'a, T>>) -> anyhow::Result<Self> {
        let mut kway = Self {
            pending: sources.iter().map(|_| None).collect(),
            heads: BinaryHeap::with_capacity(sources.len()),
            sources,
        };
        for input in 0..kway.sources.len() {
            kway.advance(input)?;
        }
        Ok(kway)
    }

    fn is_empty(&self) -> bool {
        self.heads.is_empty()
    }

    fn advance(&mut self, input: usize) -> anyhow::Result<()> {
        if let Some(next) = self.sources[input].next() {
            let (place, row) = next?;
            self.pending[input] = Some(row);
            self.heads.push(Reverse((place, input)));
        }
        Ok(())
    }

    fn pop(&mut self) -> anyhow::Result<Option<(Place, T)>> {
        let Some(Reverse((place, input))) = self.heads.pop() else {
            return Ok(None);
        };
        let row = self.pending[input].take().expect("a head has its row");
        self.advance(input)?;
        Ok(Some((place, row)))
    }
}

/// Checks merged trial rows as they are written: strictly in order (no trial twice) and, for
/// shards, exactly the experiment's trials, naming those missing.
struct TrialCheck {
    order: Option<TrialOrder>,
    next: u64,
    last: Option<Place>,
    missing: std::collections::BTreeSet<u64>,
}

impl TrialCheck {
    fn row(&mut self, place: Place, names: (&str, &str, u64)) -> anyhow::Result<()> {
        let (scenario, planner, trial) = names;
        if self.last == Some(place) {
            bail!(
                "trial {} of {} on {} appears in more than one shard",
                trial,
                planner,
                scenario
            );
        }
        self.last = Some(place);
        let Some(trials) = &self.order else {
            return Ok(());
        };
        while self.next < trials.len() && trials.place(self.next) < place {
            self.missing.insert(trials.place(self.next).2);
            self.next += 1;
        }
        if self.next < trials.len() && trials.place(self.next) == place {
            self.next += 1;
            return Ok(());
        }
        bail!(
            "trial {} of {} on {} is not one of the experiment's trials",
            trial,
            planner,
            scenario
        )
    }

    fn end(&mut self, written: u64) -> anyhow::Result<()> {
        let Some(trials) = &self.order else {
            return Ok(());
        };
        for index in self.next..trials.len() {
            self.missing.insert(trials.place(index).2);
        }
        if !self.missing.is_empty() {
            let missing: Vec<u64> = self.missing.iter().copied().collect();
            bail!(
                "the shards hold {written} of {} trial rows; missing trials {}",
                trials.len(),
                list(&missing)
            );
        }
        Ok(())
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
