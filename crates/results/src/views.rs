//! The step-through pages a run writes for its report: trial 0 of every (scenario, planner) pair
//! the report draws, replayed with its decisions traced, one page each in `views/`.
//!
//! Design choices: the pages are written by the run, which holds the built planners (an external
//! command is asked again, for its events), beside `figures.json`, which lists them ([`View`]),
//! so `harness report` only links what is there. A trace of more than [`MAX_VIEW_EVENTS`] events
//! gets no page (tens of megabytes a browser plays slowly); `harness replay --html` writes it
//! when asked. The folder is the run's: it is emptied whenever the run writes its figures.

use std::collections::HashSet;
use std::path::Path;

use anyhow::Context;
use serde::{Deserialize, Serialize};

/// The folder of a results directory holding the pages.
pub const VIEWS_DIR: &str = "views";

/// The most events a page is written for: about 0.6 MB of page (some 50 bytes an event), so a
/// results folder stays light; `harness replay --html` writes a longer trace's page on request.
pub const MAX_VIEW_EVENTS: u64 = 12_000;

/// The page of one pair's trial 0, as `figures.json` lists it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct View {
    /// Scenario name.
    pub scenario: String,
    /// Planner label.
    pub planner: String,
    /// The events its planner recorded.
    pub events: u64,
    /// The page, relative to the results directory; `None` when none was written (no events,
    /// or more than [`MAX_VIEW_EVENTS`]).
    pub file: Option<String>,
}

/// One file name per pair, `<scenario>--<planner>.html` with anything but letters, digits, `.`,
/// `-` and `_` written `_`, and a number added where two pairs would share a name.
pub fn file_names<'a>(pairs: impl Iterator<Item = (&'a str, &'a str)>) -> Vec<String> {
    let mut taken = HashSet::new();
    pairs
        .map(|(scenario, planner)| {
            let stem = format!("{}--{}", file_safe(scenario), file_safe(planner));
            let mut name = format!("{stem}.html");
            let mut n = 2;
            while !taken.insert(name.clone()) {
                name = format!("{stem}-{n}.html");
                n += 1;
            }
            name
        })
        .collect()
}

/// `text` with every character other than letters, digits, `.`, `-` and `_` written `_`.
pub fn file_safe(text: &str) -> String {
    text.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '.' | '-' | '_') {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// Empties `dir/views/`, ready for this run's pages.
pub fn clear(dir: &Path) -> anyhow::Result<()> {
    let views = dir.join(VIEWS_DIR);
    match std::fs::remove_dir_all(&views) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(e).with_context(|| format!("cannot remove {}", views.display())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_file_safe_and_never_shared() {
        let names = file_names(
            [
                ("forest-12", "dccppa threshold=0.5"),
                ("forest-12", "dccppa threshold_0.5"),
                ("forest-12", "dccppa threshold/0.5"),
                ("a b", "rrt"),
            ]
            .into_iter(),
        );
        assert_eq!(
            names,
            [
                "forest-12--dccppa_threshold_0.5.html",
                "forest-12--dccppa_threshold_0.5-2.html",
                "forest-12--dccppa_threshold_0.5-3.html",
                "a_b--rrt.html",
            ]
        );
    }
}
