//! Seeding: one master seed per experiment, one derived seed per trial, one generator per trial.
//!
//! Design choice (fixed by `docs/formats.md`): trial `i` gets
//! `splitmix64(master + (i + 1) · 0x9E3779B97F4A7C15)` in wrapping `u64` arithmetic, i.e. the
//! `(i + 1)`-th output of Vigna's SplitMix64 generator started at `master`. Every planner on every
//! scenario gets the same seed for trial `i` (common random numbers), and the seed depends only on
//! the trial index, so results do not depend on thread count, scheduling or sharding.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// SplitMix64's increment, the golden-ratio constant `2^64 / φ`.
pub const GOLDEN_GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;

/// SplitMix64's output function applied to `z` (Vigna's reference `next()` after its increment).
pub fn splitmix64(z: u64) -> u64 {
    let z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    let z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of trial `trial` (from 0) in an experiment with master seed `master`.
pub fn trial_seed(master: u64, trial: u64) -> u64 {
    splitmix64(master.wrapping_add(trial.wrapping_add(1).wrapping_mul(GOLDEN_GAMMA)))
}

/// The generator a trial with seed `seed` plans with.
pub fn trial_rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    /// Vigna's reference SplitMix64 started at 0 prints these first three outputs
    /// (values published with the reference implementation and reproduced widely).
    #[test]
    fn matches_reference_splitmix64_stream() {
        assert_eq!(trial_seed(0, 0), 0xE220_A839_7B1D_CDAF);
        assert_eq!(trial_seed(0, 1), 0x6E78_9E6A_A1B9_65F4);
        assert_eq!(trial_seed(0, 2), 0x06C4_5D18_8009_454F);
    }

    /// Pins the seeds of the paper experiment's master seed; a change here changes every result.
    #[test]
    fn golden_trial_seeds() {
        let seeds: Vec<u64> = (0..3).map(|i| trial_seed(20231122, i)).collect();
        assert_eq!(seeds, GOLDEN_SEEDS);
    }

    /// Pins ChaCha8's stream for `seed_from_u64`, so a dependency upgrade that changes it fails
    /// loudly instead of silently changing every published number.
    #[test]
    fn golden_chacha8_stream() {
        let mut rng = trial_rng(trial_seed(20231122, 0));
        let first: Vec<u64> = (0..3).map(|_| rng.next_u64()).collect();
        assert_eq!(first, GOLDEN_CHACHA);
    }

    const GOLDEN_SEEDS: [u64; 3] = [
        9107236561917241200,
        14265580449296150360,
        3774374714622057905,
    ];
    const GOLDEN_CHACHA: [u64; 3] = [
        12178805760913085351,
        567442789493739311,
        6143462296656691775,
    ];
}
