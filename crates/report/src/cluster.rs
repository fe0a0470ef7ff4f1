//! Intervals for a figure pooled over several problems: the two-stage (cluster) bootstrap.
//!
//! Trials of one problem share its difficulty, so pooling the trials of eight maps and treating
//! them as independent understates the uncertainty: a new set of maps would move the figure more
//! than a new set of seeds. The two-stage bootstrap (Davison and Hinkley 1997, section 3.8)
//! resamples what varies: first the problems, with replacement, then the trials within each
//! drawn problem, with replacement; the statistic of each pooled resample gives the percentile
//! interval.
//!
//! Design choice: problems and trials are drawn from two separate generators, so with a single
//! problem the trial draws are exactly those of the plain bootstrap from the same trial
//! generator, and the two intervals are equal; a test holds them to that.

use geometry::ChaCha8Rng;
use geometry::seed::{trial_rng, trial_seed};
use rand::RngExt;

use crate::stats::{BOOTSTRAP_RESAMPLES, quantile};

/// A statistic of pooled values (their order may be changed).
pub type Statistic = fn(&mut [f64]) -> f64;

/// The mean (NaN for none).
pub fn mean(values: &mut [f64]) -> f64 {
    values.iter().sum::<f64>() / values.len() as f64
}

/// The median, as [`quantile`] at 0.5 (NaN for none).
pub fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    quantile(values, 0.5)
}

/// The two generators of a report's pooled intervals: problems' draws, then trials' draws.
/// Fixed, so a report is reproduced exactly.
fn generators() -> (ChaCha8Rng, ChaCha8Rng) {
    const SEED: u64 = 0xC1A5_7E55;
    (
        trial_rng(trial_seed(SEED, 0)),
        trial_rng(trial_seed(SEED, 1)),
    )
}

/// Where problems come from: the plain bootstrap has one problem and draws none.
trait ProblemDraws {
    fn draw(&mut self, problems: usize) -> usize;
}

impl ProblemDraws for ChaCha8Rng {
    fn draw(&mut self, problems: usize) -> usize {
        self.random_range(0..problems)
    }
}

/// The 95 % percentile interval of `statistic` over trials pooled from `clusters` (one list of
/// values per problem; empty ones are left out), by the two-stage bootstrap: `clusters.len()`
/// problems drawn with replacement, then each drawn problem's trials with replacement, from
/// the two fixed [`generators`]. NaN bounds when no problem has a value.
pub fn pooled_ci(clusters: &[Vec<f64>], statistic: Statistic) -> (f64, f64) {
    let (mut problems, mut trials) = generators();
    cluster_bootstrap_ci(
        clusters,
        statistic,
        BOOTSTRAP_RESAMPLES,
        (&mut problems, &mut trials),
    )
}

fn cluster_bootstrap_ci(
    clusters: &[Vec<f64>],
    statistic: Statistic,
    resamples: usize,
    (problems, trials): (&mut impl ProblemDraws, &mut ChaCha8Rng),
) -> (f64, f64) {
    let clusters: Vec<&Vec<f64>> = clusters.iter().filter(|c| !c.is_empty()).collect();
    if clusters.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    let mut pooled = Vec::new();
    let mut estimates: Vec<f64> = (0..resamples)
        .map(|_| {
            pooled.clear();
            for _ in 0..clusters.len() {
                let cluster = clusters[problems.draw(clusters.len())];
                let n = cluster.len();
                pooled.extend((0..n).map(|_| cluster[trials.random_range(0..n)]));
            }
            statistic(&mut pooled)
        })
        .collect();
    estimates.sort_by(f64::total_cmp);
    (quantile(&estimates, 0.025), quantile(&estimates, 0.975))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The plain bootstrap has one problem and draws none.
    struct NoDraws;

    impl ProblemDraws for NoDraws {
        fn draw(&mut self, _: usize) -> usize {
            0
        }
    }

    /// The 95 % percentile interval of `statistic` from `resamples` plain bootstrap resamples of
    /// `values`, drawn with `trials`. NaN bounds for no values.
    fn bootstrap_ci(
        values: &[f64],
        statistic: Statistic,
        resamples: usize,
        trials: &mut ChaCha8Rng,
    ) -> (f64, f64) {
        cluster_bootstrap_ci(
            std::slice::from_ref(&values.to_vec()),
            statistic,
            resamples,
            (&mut NoDraws, trials),
        )
    }

    use crate::stats::{Z_95, mean_sd};

    /// With one problem the two-stage bootstrap draws the same trials as the plain one, so the
    /// intervals are equal, for the mean and the median alike.
    #[test]
    fn one_problem_is_the_plain_bootstrap() {
        let values: Vec<f64> = (0..37).map(|i| ((i * 7919) % 101) as f64 / 10.0).collect();
        for statistic in [mean as Statistic, median] {
            let pooled = pooled_ci(std::slice::from_ref(&values), statistic);
            let (_, mut trials) = generators();
            let plain = bootstrap_ci(&values, statistic, BOOTSTRAP_RESAMPLES, &mut trials);
            assert_eq!(pooled, plain);
            assert!(plain.0 < plain.1);
        }
    }

    /// 20 problems whose means are spread with standard deviation τ = 1 (evenly, by
    /// construction), each with 20 trials spread ±σ about it (σ = 0.1): the pooled mean's
    /// standard error is √(τ² / K + σ² / (K n)) = 0.2237 (by hand; the within term is 0.05 % of
    /// it). The two-stage interval's half-width is within 15 % of 1.96 times that (its bootstrap
    /// error at 4000 resamples is about 2 %, and the resampled between-problem variance is
    /// (K − 1) / K of τ², 2.5 % less); the plain bootstrap over the 400 trials, treating them
    /// as independent, is at most a third as wide.
    #[test]
    fn between_problem_variance_widens_the_interval() {
        let (k, n, sigma) = (20usize, 20usize, 0.1);
        let raw: Vec<f64> = (0..k).map(|i| i as f64 - (k - 1) as f64 / 2.0).collect();
        let (_, sd) = mean_sd(&raw);
        let means: Vec<f64> = raw.iter().map(|m| m / sd).collect();
        let clusters: Vec<Vec<f64>> = means
            .iter()
            .map(|m| {
                (0..n)
                    .map(|j| m + sigma * if j % 2 == 0 { 1.0 } else { -1.0 })
                    .collect()
            })
            .collect();
        let se = (1.0 / k as f64 + sigma * sigma / (k * n) as f64).sqrt();
        assert!((se - 0.2237).abs() < 1e-4, "{se}");
        let (mut problems, mut trials) = generators();
        let (lo, hi) = cluster_bootstrap_ci(&clusters, mean, 4000, (&mut problems, &mut trials));
        let half = (hi - lo) / 2.0;
        assert!((half / (Z_95 * se) - 1.0).abs() < 0.15, "half-width {half}");
        let all: Vec<f64> = clusters.concat();
        let (plo, phi) = bootstrap_ci(&all, mean, 4000, &mut trials);
        assert!((phi - plo) / 2.0 < half / 3.0, "plain {plo}..{phi}");
    }
}
