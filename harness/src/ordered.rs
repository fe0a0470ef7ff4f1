//! Pieces of a streaming run (work in progress, not yet used by `run`): trials handed out in
//! the experiment's order, finished trials put back into that order, and checkpoints of the
//! tables written so far.
//!
//! Design choice: workers take chunks of trials from one counter, in order, and may run at most
//! a fixed number of chunks ahead of the next chunk due to be written, so the results waiting to
//! be written are bounded by that window, whatever the number of trials; rayon's work stealing
//! would split the run into far-apart ranges and make the window half the run.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Duration;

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

    /// How many items wait for an earlier one.
    pub fn waiting(&self) -> usize {
        self.waiting.len()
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

    #[test]
    fn a_cancelled_run_hands_out_nothing_more() {
        let chunks = OrderedChunks::new(10, 2);
        assert_eq!(chunks.take(), Some(0));
        chunks.cancel();
        assert_eq!(chunks.take(), None);
    }
}
