//! The pieces of a streaming run: trials handed out in the experiment's order, finished trials
//! put back into that order, the tables written as they come under partial names, and
//! checkpoints of how far they were written.
//!
//! Design choices:
//! - Workers take chunks of trials from one counter, in order, and may run at most a fixed
//!   number of chunks ahead of the next chunk due to be written, so the results waiting to be
//!   written are bounded by that window, whatever the number of trials; rayon's work stealing
//!   would split the run into far-apart ranges and make the window half the run.
//! - A checkpoint is recorded only after the partial tables are flushed up to it, so after a
//!   kill every table is at least as long as the last checkpoint says, and resuming cuts them
//!   back to it: what was written after it is written again, identically.

use std::collections::BTreeMap;
use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Duration;

use anyhow::Context;
use serde::{Deserialize, Serialize};

/// Chunks `0..count` handed out in order, never more than `ahead` past the next one written.
pub struct OrderedChunks {
    count: usize,
    ahead: usize,
    next: AtomicUsize,
    written: AtomicUsize,
    cancelled: AtomicBool,
}

impl OrderedChunks {
    /// `count` chunks; a worker waits before taking a chunk `ahead` or more past the written.
    pub fn new(count: usize, ahead: usize) -> Self {
        Self {
            count,
            ahead: ahead.max(1),
            next: AtomicUsize::new(0),
            written: AtomicUsize::new(0),
            cancelled: AtomicBool::new(false),
        }
    }

    /// The next chunk to work on, waiting while the window is full; `None` once every chunk is
    /// handed out or the run is cancelled.
    pub fn take(&self) -> Option<usize> {
        let chunk = self.next.fetch_add(1, Ordering::Relaxed);
        if chunk >= self.count {
            return None;
        }
        while chunk >= self.written.load(Ordering::Acquire) + self.ahead {
            if self.cancelled.load(Ordering::Relaxed) {
                return None;
            }
            std::thread::sleep(Duration::from_micros(200));
        }
        (!self.cancelled.load(Ordering::Relaxed)).then_some(chunk)
    }

    /// Records that chunks `0..written` are written, letting workers move on.
    pub fn set_written(&self, written: usize) {
        self.written.store(written, Ordering::Release);
    }

    /// Stops handing out chunks (the writer failed).
    pub fn cancel(&self) {
        self.cancelled.store(true, Ordering::Relaxed);
    }
}

/// Items arriving by index in any order, handed on in index order.
pub struct Reorder<T> {
    next: usize,
    waiting: BTreeMap<usize, T>,
}

impl<T> Reorder<T> {
    /// Expects index `first` next.
    pub fn new(first: usize) -> Self {
        Self {
            next: first,
            waiting: BTreeMap::new(),
        }
    }

    /// Takes `item` at `index` and returns every item now due, in order.
    pub fn push(&mut self, index: usize, item: T) -> Vec<T> {
        self.waiting.insert(index, item);
        let mut due = Vec::new();
        while let Some(item) = self.waiting.remove(&self.next) {
            due.push(item);
            self.next += 1;
        }
        due
    }

    /// The next index due.
    pub fn next(&self) -> usize {
        self.next
    }

    /// How many items wait for an earlier one (for the tests' checks that none is left).
    #[cfg(test)]
    fn waiting(&self) -> usize {
        self.waiting.len()
    }
}

/// How far a run's partial tables were written: the trials written, in the experiment's order,
/// and the byte length of each partial file (trials, paths, convergence) after them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Checkpoint {
    /// Trials written.
    pub written: u64,
    /// Bytes of each partial file when they were.
    pub lengths: [u64; 3],
}

/// Checkpoints, one JSON line each, rewritten to the last one when they grow past
/// [`JOURNAL_LINES`] lines, so the journal stays small however long the run.
pub struct Journal {
    path: PathBuf,
    file: File,
    lines: usize,
}

/// Lines a journal holds before it is compacted to its last.
pub const JOURNAL_LINES: usize = 1000;

impl Journal {
    /// Opens (or creates) the journal at `path` for appending.
    pub fn open(path: &Path) -> anyhow::Result<Self> {
        let lines = std::fs::read_to_string(path).map_or(0, |t| t.lines().count());
        let file = OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .with_context(|| format!("cannot open {}", path.display()))?;
        Ok(Self {
            path: path.to_path_buf(),
            file,
            lines,
        })
    }

    /// Records `checkpoint`; the partial files must be flushed up to it first.
    pub fn record(&mut self, checkpoint: &Checkpoint) -> anyhow::Result<()> {
        self.append(checkpoint)
            .with_context(|| format!("writing {}", self.path.display()))
    }

    fn append(&mut self, checkpoint: &Checkpoint) -> std::io::Result<()> {
        let mut line = serde_json::to_string(checkpoint).expect("checkpoints serialize");
        line.push('\n');
        if self.lines >= JOURNAL_LINES {
            let tmp = self.path.with_extension("jsonl.compact");
            std::fs::write(&tmp, &line)?;
            std::fs::rename(&tmp, &self.path)?;
            self.file = OpenOptions::new().append(true).open(&self.path)?;
            self.lines = 1;
            return Ok(());
        }
        self.file.write_all(line.as_bytes())?;
        self.lines += 1;
        Ok(())
    }
}

/// The last complete checkpoint in the journal at `path` (a line torn by a kill is ignored), or
/// `None` when there is none.
pub fn last_checkpoint(path: &Path) -> std::io::Result<Option<Checkpoint>> {
    let text = match std::fs::read_to_string(path) {
        Ok(text) => text,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(e),
    };
    Ok(text
        .split_inclusive('\n')
        .rev()
        .filter(|l| l.ends_with('\n'))
        .find_map(|l| serde_json::from_str(l).ok()))
}

/// Cuts each partial file back to its length at `checkpoint`, dropping what was written after
/// it; a file shorter than that is an error (it lost rows the checkpoint counts).
pub fn truncate_to(files: &[PathBuf; 3], checkpoint: &Checkpoint) -> anyhow::Result<()> {
    for (file, &length) in files.iter().zip(&checkpoint.lengths) {
        let handle = OpenOptions::new()
            .write(true)
            .open(file)
            .with_context(|| format!("cannot open {}", file.display()))?;
        let actual = handle.metadata()?.len();
        anyhow::ensure!(
            actual >= length,
            "{} has {actual} bytes, fewer than the {length} its checkpoint recorded",
            file.display()
        );
        handle
            .set_len(length)
            .with_context(|| format!("cannot cut {} back", file.display()))?;
    }
    Ok(())
}

/// The suffix of a table being written: `trials.csv.partial` becomes `trials.csv` when the run
/// completes.
pub const PARTIAL_SUFFIX: &str = ".partial";

/// A run's three tables (trials, paths, convergence) being appended to, with their lengths.
pub struct PartialTables {
    names: [PathBuf; 3],
    files: [BufWriter<File>; 3],
    lengths: [u64; 3],
}

impl PartialTables {
    /// Creates the tables afresh, each starting with its header line (a table given an empty
    /// header stays empty).
    pub fn create(names: [PathBuf; 3], headers: [&str; 3]) -> anyhow::Result<Self> {
        let mut tables = Self::open(names, |path| File::create(path))?;
        tables.append(headers)?;
        Ok(tables)
    }

    /// Opens the tables of an interrupted run cut back to `checkpoint`.
    pub fn reopen(names: [PathBuf; 3], checkpoint: &Checkpoint) -> anyhow::Result<Self> {
        truncate_to(&names, checkpoint)?;
        let mut tables = Self::open(names, |path| OpenOptions::new().append(true).open(path))?;
        tables.lengths = checkpoint.lengths;
        Ok(tables)
    }

    fn open(
        names: [PathBuf; 3],
        open: impl Fn(&Path) -> std::io::Result<File>,
    ) -> anyhow::Result<Self> {
        let open_one = |name: &PathBuf| {
            open(name)
                .map(|file| BufWriter::with_capacity(1 << 16, file))
                .with_context(|| format!("cannot open {}", name.display()))
        };
        let files = [
            open_one(&names[0])?,
            open_one(&names[1])?,
            open_one(&names[2])?,
        ];
        Ok(Self {
            names,
            files,
            lengths: [0; 3],
        })
    }

    /// Appends CSV text to each table.
    pub fn append(&mut self, texts: [&str; 3]) -> anyhow::Result<()> {
        for (i, text) in texts.iter().enumerate() {
            self.files[i]
                .write_all(text.as_bytes())
                .with_context(|| format!("writing {}", self.names[i].display()))?;
            self.lengths[i] += text.len() as u64;
        }
        Ok(())
    }

    /// Flushes every table and returns the checkpoint of `written` trials.
    pub fn checkpoint(&mut self, written: u64) -> anyhow::Result<Checkpoint> {
        for (file, name) in self.files.iter_mut().zip(&self.names) {
            file.flush()
                .with_context(|| format!("writing {}", name.display()))?;
        }
        Ok(Checkpoint {
            written,
            lengths: self.lengths,
        })
    }

    /// Whether table `table` holds more than `header` bytes.
    pub fn has_rows(&self, table: usize, header: &str) -> bool {
        self.lengths[table] > header.len() as u64
    }

    /// Flushes the tables to the disk and closes them.
    pub fn finish(self) -> anyhow::Result<()> {
        for (file, name) in self.files.into_iter().zip(&self.names) {
            file.into_inner()
                .map_err(|e| e.into_error())
                .and_then(|f| f.sync_all())
                .with_context(|| format!("writing {}", name.display()))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::seq::SliceRandom;

    #[test]
    fn items_come_out_in_order_whatever_order_they_arrive_in() {
        let mut order: Vec<usize> = (0..1000).collect();
        order.shuffle(&mut planner_core::seed::trial_rng(3));
        let mut reorder = Reorder::new(0);
        let mut out = Vec::new();
        for i in order {
            out.extend(reorder.push(i, i));
        }
        assert_eq!(out, (0..1000).collect::<Vec<_>>());
        assert_eq!((reorder.next(), reorder.waiting()), (1000, 0));
    }

    #[test]
    fn workers_never_run_more_than_the_window_ahead_of_the_writer() {
        let chunks = OrderedChunks::new(200, 4);
        let max_ahead = AtomicUsize::new(0);
        let written = AtomicUsize::new(0);
        let (send, receive) = std::sync::mpsc::channel();
        std::thread::scope(|scope| {
            for _ in 0..3 {
                let send = send.clone();
                let (chunks, max_ahead, written) = (&chunks, &max_ahead, &written);
                scope.spawn(move || {
                    while let Some(c) = chunks.take() {
                        let ahead = c - written.load(Ordering::Acquire);
                        max_ahead.fetch_max(ahead, Ordering::Relaxed);
                        send.send(c).unwrap();
                    }
                });
            }
            drop(send);
            let mut reorder = Reorder::new(0);
            for c in receive {
                reorder.push(c, ());
                written.store(reorder.next(), Ordering::Release);
                chunks.set_written(reorder.next());
            }
            assert_eq!(reorder.next(), 200);
        });
        assert!(max_ahead.load(Ordering::Relaxed) < 4);
    }

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("ordered-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn the_last_whole_checkpoint_survives_a_torn_line_and_compaction() {
        let dir = scratch("journal");
        let path = dir.join("journal.jsonl");
        let at = |written: u64| Checkpoint {
            written,
            lengths: [written * 10, written * 3, 0],
        };
        assert_eq!(last_checkpoint(&path).unwrap(), None);
        let mut journal = Journal::open(&path).unwrap();
        for written in 1..=(JOURNAL_LINES as u64 + 5) {
            journal.record(&at(written)).unwrap();
        }
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(
            text.lines().count() <= 6,
            "compacted: {} lines",
            text.lines().count()
        );
        assert_eq!(
            last_checkpoint(&path).unwrap(),
            Some(at(JOURNAL_LINES as u64 + 5))
        );
        // A kill in the middle of a line leaves the checkpoint before it.
        std::fs::write(&path, format!("{text}{{\"written\":99")).unwrap();
        assert_eq!(
            last_checkpoint(&path).unwrap(),
            Some(at(JOURNAL_LINES as u64 + 5))
        );
    }

    #[test]
    fn partial_files_are_cut_back_to_their_checkpoint() {
        let dir = scratch("truncate");
        let files = ["a", "b", "c"].map(|n| dir.join(n));
        for (file, text) in files.iter().zip(["0123456789", "abc", ""]) {
            std::fs::write(file, text).unwrap();
        }
        truncate_to(
            &files,
            &Checkpoint {
                written: 2,
                lengths: [4, 3, 0],
            },
        )
        .unwrap();
        assert_eq!(std::fs::read_to_string(&files[0]).unwrap(), "0123");
        assert_eq!(std::fs::read_to_string(&files[1]).unwrap(), "abc");
        let short = truncate_to(
            &files,
            &Checkpoint {
                written: 3,
                lengths: [9, 3, 0],
            },
        );
        assert!(short.unwrap_err().to_string().contains("fewer than the 9"));
    }

    #[test]
    fn a_cancelled_run_hands_out_nothing_more() {
        let chunks = OrderedChunks::new(10, 2);
        assert_eq!(chunks.take(), Some(0));
        chunks.cancel();
        assert_eq!(chunks.take(), None);
    }
}
