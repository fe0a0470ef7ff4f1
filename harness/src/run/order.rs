//! Which trials a run holds, in the experiment's order, and which of them it replays for the
//! report's figures.
//!
//! Design choice: trials are addressed by position (each running (scenario, planner) pair, then
//! its trials, a shard's every N-th), so no list of every trial is ever held; the figures' choice
//! is made as rows stream past, from the scenarios the report draws.

use results::Identity;
use results::figures::DRAWN_TRIALS;

use crate::experiment::Experiment;

/// The (scenario, planner, trial) coordinates of a trial, as indices into the experiment.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Key {
    pub(super) scenario: usize,
    pub(super) planner: usize,
    pub(super) trial: u64,
}

/// The trials of a run (or shard) in the experiment's order, by position: each (scenario,
/// planner) pair that runs, in order, with its trials, so no list of every trial is held.
pub(crate) struct TrialOrder {
    pairs: Vec<(usize, usize)>,
    per_pair: u64,
    first_trial: u64,
    trial_step: u64,
}

impl TrialOrder {
    pub(crate) fn of(identity: &Identity) -> Self {
        let pairs = (0..identity.scenarios.len())
            .flat_map(|s| {
                (0..identity.planners.len())
                    .filter(move |&p| identity.runs(s, p))
                    .map(move |p| (s, p))
            })
            .collect();
        let (first_trial, trial_step) = identity.shard.map_or((0, 1), |s| (s.index - 1, s.count));
        Self {
            pairs,
            per_pair: identity
                .trials
                .saturating_sub(first_trial)
                .div_ceil(trial_step),
            first_trial,
            trial_step,
        }
    }

    pub(crate) fn len(&self) -> u64 {
        self.pairs.len() as u64 * self.per_pair
    }

    /// The (scenario, planner, trial) indices of the trial at position `index`.
    pub(crate) fn place(&self, index: u64) -> (usize, usize, u64) {
        let key = self.key(index);
        (key.scenario, key.planner, key.trial)
    }

    /// The trial at position `index` (below [`Self::len`]).
    pub(super) fn key(&self, index: u64) -> Key {
        let (scenario, planner) = self.pairs[(index / self.per_pair) as usize];
        Key {
            scenario,
            planner,
            trial: self.first_trial + index % self.per_pair * self.trial_step,
        }
    }
}

/// Which trials the report's figures replay: trial 0 of every pair whose scenario the report
/// draws ([`results::sweep::in_full`]), and its solved trials below [`DRAWN_TRIALS`].
pub(super) struct FigureChoice {
    drawn: Vec<bool>,
    scenarios: Vec<String>,
    planners: Vec<String>,
}

impl FigureChoice {
    pub(super) fn of(experiment: &Experiment) -> Self {
        let scenarios: Vec<String> = experiment
            .scenarios
            .iter()
            .map(|s| s.scenario.name.clone())
            .collect();
        Self {
            drawn: results::sweep::in_full(&scenarios),
            scenarios,
            planners: experiment
                .planners
                .iter()
                .map(|p| p.label.clone())
                .collect(),
        }
    }

    /// Whether the figures may replay trial `key` (if it is trial 0 or solved).
    pub(super) fn draws(&self, key: Key) -> bool {
        self.drawn[key.scenario] && key.trial < DRAWN_TRIALS
    }

    /// The scenario, planner and trial columns of trial `key`'s row.
    pub(super) fn names<'a>(&'a self, key: Key, trial: &'a str) -> (&'a str, &'a str, &'a str) {
        (
            &self.scenarios[key.scenario],
            &self.planners[key.planner],
            trial,
        )
    }
}

/// The trials chosen for the figures so far.
#[derive(Default)]
pub(super) struct Chosen {
    pub(super) firsts: Vec<Key>,
    pub(super) laters: Vec<Key>,
}

impl Chosen {
    pub(super) fn note(&mut self, key: Key, solved: bool) {
        if key.trial == 0 {
            self.firsts.push(key);
        } else if solved {
            self.laters.push(key);
        }
    }
}
