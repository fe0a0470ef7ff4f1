//! The run's tables while it is unfinished: `trials.csv.partial` and its siblings, started
//! with their headers, cut back to the journal's last checkpoint on `--resume`, and renamed
//! into place when every trial is written.

use std::fs::{self};
use std::path::{Path, PathBuf};
use std::time::Duration;

use anyhow::Context;

use super::order::{Chosen, FigureChoice, TrialOrder};
use crate::ordered::{PARTIAL_SUFFIX, PartialTables, last_checkpoint};
use results::directory::{
    CONVERGENCE_FILE, DERIVED_FILES, JOURNAL_FILE, PATHS_FILE, TRIALS_FILE, remove_if_present,
};
use results::record::{PATH_HEADER, TRACE_HEADER, TRIAL_HEADER};

/// How often the tables are flushed and a checkpoint journaled.
pub(super) const CHECKPOINT_EVERY: Duration = Duration::from_millis(50);

/// The names of the tables a run writes, in the order of [`PartialTables`].
const TABLES: [&str; 3] = [TRIALS_FILE, PATHS_FILE, CONVERGENCE_FILE];

/// The partial files the tables are written to until the run completes.
pub(super) fn partial_names(dir: &Path) -> [PathBuf; 3] {
    TABLES.map(|name| dir.join(format!("{name}{PARTIAL_SUFFIX}")))
}

/// A CSV header line.
pub(super) fn header_line(header: &[&str]) -> String {
    let mut line = header.join(",");
    line.push('\n');
    line
}

/// Starts the tables of a run from nothing, each with its header (the paths table empty
/// without `paths`).
pub(super) fn start_tables(dir: &Path, paths: bool) -> anyhow::Result<PartialTables> {
    let paths_header = if paths {
        header_line(&PATH_HEADER)
    } else {
        String::new()
    };
    let headers = [
        header_line(&TRIAL_HEADER),
        paths_header,
        header_line(&TRACE_HEADER),
    ];
    PartialTables::create(partial_names(dir), headers.each_ref().map(String::as_str))
}

/// The tables of an interrupted run cut back to its last checkpoint, with the trials they
/// hold, and the trials the figures draw among them noted in `chosen`; `None`, with a warning,
/// when they cannot be continued and the trials start over.
pub(super) fn reopen_tables(
    dir: &Path,
    order: &TrialOrder,
    choice: &FigureChoice,
    chosen: &mut Chosen,
) -> anyhow::Result<Option<(PartialTables, u64)>> {
    let journal_path = dir.join(JOURNAL_FILE);
    let reopened = last_checkpoint(&journal_path)
        .with_context(|| format!("cannot read {}", journal_path.display()))?
        .context("it holds no checkpoint")
        .and_then(|checkpoint| {
            let tables = PartialTables::reopen(partial_names(dir), &checkpoint)?;
            note_written_trials(
                &partial_names(dir)[0],
                order,
                checkpoint.written,
                choice,
                chosen,
            )?;
            Ok((tables, checkpoint.written))
        });
    match reopened {
        Ok(reopened) => Ok(Some(reopened)),
        Err(e) => {
            eprintln!(
                "warning: cannot continue the interrupted run in {} ({e:#}); running its trials \
                    again",
                dir.display()
            );
            *chosen = Chosen::default();
            Ok(None)
        }
    }
}

/// Reads the `written` rows of a partial trials table, checking that they are the run's first
/// trials in order, and notes those the figures draw.
fn note_written_trials(
    path: &Path,
    order: &TrialOrder,
    written: u64,
    choice: &FigureChoice,
    chosen: &mut Chosen,
) -> anyhow::Result<()> {
    let mut reader =
        csv::Reader::from_path(path).with_context(|| format!("cannot read {}", path.display()))?;
    let mut row = csv::StringRecord::new();
    let mut index = 0;
    while reader
        .read_record(&mut row)
        .with_context(|| format!("{}: row {} is malformed", path.display(), index + 2))?
    {
        anyhow::ensure!(
            index < written,
            "{} has more rows than its checkpoint",
            path.display()
        );
        let key = order.key(index);
        let trial = key.trial.to_string();
        anyhow::ensure!(
            (&row[0], &row[1], &row[2]) == choice.names(key, &trial),
            "{}: row {} is not the run's trial {index}",
            path.display(),
            index + 2
        );
        if choice.draws(key) {
            chosen.note(key, &row[4] == "solved");
        }
        index += 1;
    }
    anyhow::ensure!(
        index == written,
        "{} holds {index} trials, not the {written} of its checkpoint",
        path.display()
    );
    Ok(())
}

/// Renames the finished partial tables into place; a table not `kept` (paths not asked for, no
/// convergence rows) is removed, with any older file of its name, as are the report's files.
pub(super) fn move_tables_into_place(dir: &Path, kept: [bool; 3]) -> anyhow::Result<()> {
    for ((partial, name), keep) in partial_names(dir).iter().zip(TABLES).zip(kept) {
        let target = dir.join(name);
        if keep {
            fs::rename(partial, &target)
                .with_context(|| format!("cannot move {} into place", target.display()))?;
        } else {
            remove_if_present(partial)?;
            remove_if_present(&target)?;
        }
    }
    for name in DERIVED_FILES {
        remove_if_present(&dir.join(name))?;
    }
    Ok(())
}
