//! The statistics of a report: quantiles, bootstrap and Wilson intervals, the Mann-Whitney U
//! test and the Vargha-Delaney effect size.
//!
//! Design choices: conventions follow the references a reader would check against. Quantiles
//! interpolate linearly between order statistics (Hyndman-Fan type 7, numpy's and R's default).
//! Mann-Whitney follows SciPy's `mannwhitneyu`: U is the first sample's statistic; the two-sided
//! p-value is exact (from the permutation distribution) when there are no ties and the samples
//! are small, and otherwise the normal approximation with tie and continuity corrections. The
//! bootstrap is seeded, so a report is reproduced exactly.

use geometry::ChaCha8Rng;
use geometry::seed::trial_rng;
use rand::RngExt;

/// Two-sided 95 % critical value of the standard normal distribution.
pub const Z_95: f64 = 1.959_963_984_540_054;

/// Bootstrap resamples per interval.
pub const BOOTSTRAP_RESAMPLES: usize = 1000;

/// The exact Mann-Whitney distribution is used while `n_a · n_b` is at most this (and there are
/// no ties); its table has `n_a · n_b / 2 + 1` entries per (i, j) pair.
pub const EXACT_LIMIT: usize = 2500;

/// The `q`-quantile (`0 ≤ q ≤ 1`) of sorted values, by linear interpolation (type 7).
/// NaN for an empty slice.
pub fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let h = (sorted.len() - 1) as f64 * q;
    let (lo, hi) = (h.floor() as usize, h.ceil() as usize);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

/// Mean and sample standard deviation (n − 1; NaN below two values).
pub fn mean_sd(values: &[f64]) -> (f64, f64) {
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let sd = if values.len() < 2 {
        f64::NAN
    } else {
        (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
    };
    (mean, sd)
}

/// A 95 % percentile-bootstrap interval of the mean from `resamples` resamples drawn with `rng`.
/// A single value, or all values equal, gives a zero-width interval.
pub fn bootstrap_mean_ci(values: &[f64], resamples: usize, rng: &mut ChaCha8Rng) -> (f64, f64) {
    let n = values.len();
    if n == 0 {
        return (f64::NAN, f64::NAN);
    }
    let mut means: Vec<f64> = (0..resamples)
        .map(|_| (0..n).map(|_| values[rng.random_range(0..n)]).sum::<f64>() / n as f64)
        .collect();
    means.sort_by(f64::total_cmp);
    (quantile(&means, 0.025), quantile(&means, 0.975))
}

/// Past this many values the interval of a mean is the normal one ([`normal_mean_ci`]) instead
/// of a bootstrap: the bootstrap's cost grows with n (resamples × n draws), while at this n the
/// sample mean is normal to well within the bootstrap's own Monte Carlo error.
pub const BOOTSTRAP_MAX_N: usize = 10_000;

/// The normal 95 % interval of a mean, `mean ± z · sd / √n`, from its sufficient statistics.
pub fn normal_mean_ci(mean: f64, sd: f64, n: usize) -> (f64, f64) {
    let half = Z_95 * sd / (n as f64).sqrt();
    (mean - half, mean + half)
}

/// The generator for the bootstrap of one (scenario, planner, metric), derived from the run's
/// master seed so that every interval of a report is reproducible and independent of the others.
pub fn bootstrap_rng(master: u64, scenario: usize, planner: usize, metric: usize) -> ChaCha8Rng {
    let stream = ((scenario as u64) << 40) ^ ((planner as u64) << 20) ^ metric as u64;
    trial_rng(geometry::seed::trial_seed(master ^ 0xB007_57A9, stream))
}

/// The Wilson score interval at 95 % for `successes` of `n` (NaN for n = 0).
pub fn wilson(successes: u64, n: u64) -> (f64, f64) {
    if n == 0 {
        return (f64::NAN, f64::NAN);
    }
    let (n, p, z2) = (n as f64, successes as f64 / n as f64, Z_95 * Z_95);
    let centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
    let half = Z_95 / (1.0 + z2 / n) * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// A distribution-free 95 % interval for the median of `sorted` (ascending, finite): the order
/// statistics `x(j)` and `x(n + 1 − j)` for the largest `j` with `P(B ≤ j − 1) ≤ 0.025`, `B`
/// binomial(n, ½), so the interval covers the median with probability at least 95 %. Below
/// n = 6 no such `j` exists and the interval is the whole range (coverage `1 − 2^(1−n)`).
/// `None` for no values.
pub fn median_ci(sorted: &[f64]) -> Option<(f64, f64)> {
    let n = sorted.len();
    if n == 0 {
        return None;
    }
    let mut ln_pmf = -(n as f64) * std::f64::consts::LN_2; // ln P(B = 0)
    let (mut cdf, mut best) = (0.0, 0);
    for k in 0..n {
        cdf += ln_pmf.exp();
        if cdf > 0.025 {
            break;
        }
        best = k + 1; // P(B ≤ k) ≤ 0.025: j = k + 1 qualifies
        ln_pmf += ((n - k) as f64 / (k + 1) as f64).ln();
    }
    let j = best.max(1);
    Some((sorted[j - 1], sorted[n - j]))
}

/// Holm's step-down adjustment of `p` as one family (Holm 1979): with the values sorted
/// ascending, the `i`-th (from 1) of `m` becomes `min(1, max over j ≤ i of (m − j + 1) p(j))`,
/// returned in `p`'s order. It holds the chance of any false rejection in the family at the
/// level, whatever the dependence between the tests. A NaN counts as 1.
pub fn holm(p: &[f64]) -> Vec<f64> {
    let m = p.len();
    let value = |i: usize| if p[i].is_nan() { 1.0 } else { p[i] };
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| value(a).total_cmp(&value(b)).then(a.cmp(&b)));
    let mut adjusted = vec![0.0; m];
    let mut running = 0.0f64;
    for (rank, &i) in order.iter().enumerate() {
        running = running.max(((m - rank) as f64 * value(i)).min(1.0));
        adjusted[i] = running;
    }
    adjusted
}

/// How a p-value was computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PMethod {
    /// The exact permutation distribution of U.
    Exact,
    /// The normal approximation with tie and continuity corrections.
    Normal,
}

impl PMethod {
    /// `exact` or `normal`, for `comparisons.csv`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Exact => "exact",
            Self::Normal => "normal",
        }
    }
}

/// The result of a two-sided Mann-Whitney U test of `a` against `b`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MannWhitney {
    /// U of the first sample: pairs with `a > b`, plus half the ties.
    pub u: f64,
    /// Two-sided p-value.
    pub p_value: f64,
    /// How it was computed.
    pub method: PMethod,
    /// Vargha-Delaney A12 = U / (n_a n_b): the probability that a value of `a` exceeds one of `b`
    /// (ties counting half). 0.5 means no effect; 0.56, 0.64, 0.71 are the conventional small,
    /// medium and large thresholds (and symmetrically below 0.5).
    pub a12: f64,
}

/// The two-sided Mann-Whitney U test and A12 of `a` against `b` (both non-empty).
pub fn mann_whitney(a: &[f64], b: &[f64]) -> MannWhitney {
    let (n1, n2) = (a.len(), b.len());
    let mut all: Vec<(f64, usize)> = a
        .iter()
        .map(|&v| (v, 0))
        .chain(b.iter().map(|&v| (v, 1)))
        .collect();
    all.sort_by(|x, y| x.0.total_cmp(&y.0));
    // Mid-ranks, and the tie term Σ (t³ − t).
    let n = all.len();
    let mut rank_sum_a = 0.0;
    let mut tie_term = 0.0;
    let mut i = 0;
    while i < n {
        let mut j = i;
        while j + 1 < n && all[j + 1].0 == all[i].0 {
            j += 1;
        }
        let mid_rank = (i + j) as f64 / 2.0 + 1.0;
        let t = (j - i + 1) as f64;
        tie_term += t * t * t - t;
        rank_sum_a += mid_rank * all[i..=j].iter().filter(|(_, s)| *s == 0).count() as f64;
        i = j + 1;
    }
    let u = rank_sum_a - (n1 * (n1 + 1)) as f64 / 2.0;
    let (f1, f2) = (n1 as f64, n2 as f64);
    let a12 = u / (f1 * f2);
    let (p_value, method) = if tie_term == 0.0 && n1 * n2 <= EXACT_LIMIT {
        (exact_p(u as usize, n1, n2), PMethod::Exact)
    } else {
        let mean = f1 * f2 / 2.0;
        let nn = (n1 + n2) as f64;
        let var = f1 * f2 / 12.0 * ((nn + 1.0) - tie_term / (nn * (nn - 1.0)));
        let p = if var <= 0.0 {
            1.0
        } else {
            let z = (u.max(f1 * f2 - u) - mean - 0.5) / var.sqrt();
            (2.0 * normal_sf(z)).min(1.0)
        };
        (p, PMethod::Normal)
    };
    MannWhitney {
        u,
        p_value,
        method,
        a12,
    }
}

/// Two-sided exact p-value of U = `u` for samples of `n1` and `n2` without ties:
/// `2 · min(P(U ≤ u), P(U ≥ u))`, at most 1.
fn exact_p(u: usize, n1: usize, n2: usize) -> f64 {
    // counts[i][j][k]: arrangements of i values of the first sample and j of the second with
    // U = k; built row by row over i with the recursion
    // f(i, j, k) = f(i − 1, j, k − j) + f(i, j − 1, k).
    let max_u = n1 * n2;
    let mut previous: Vec<Vec<f64>> = (0..=n2).map(|_| vec![1.0]).collect();
    for i in 1..=n1 {
        let mut current: Vec<Vec<f64>> = Vec::with_capacity(n2 + 1);
        current.push(vec![1.0]);
        for j in 1..=n2 {
            let mut row = vec![0.0; i * j + 1];
            for (k, slot) in row.iter_mut().enumerate() {
                let from_first = if k >= j {
                    previous[j].get(k - j).copied().unwrap_or(0.0)
                } else {
                    0.0
                };
                let from_second = current[j - 1].get(k).copied().unwrap_or(0.0);
                *slot = from_first + from_second;
            }
            current.push(row);
        }
        previous = current;
    }
    let dist = &previous[n2];
    let total: f64 = dist.iter().sum();
    let below: f64 = dist[..=u.min(max_u)].iter().sum::<f64>() / total;
    let above: f64 = dist[u.min(max_u)..].iter().sum::<f64>() / total;
    (2.0 * below.min(above)).min(1.0)
}

/// `P(Z > z)` for a standard normal Z.
pub fn normal_sf(z: f64) -> f64 {
    0.5 * erfc(z / std::f64::consts::SQRT_2)
}

/// The complementary error function, to about 1e-15 relative: the Maclaurin series of erf below
/// 2, a Lentz continued fraction above, and symmetry for negative arguments.
pub fn erfc(x: f64) -> f64 {
    if x < 0.0 {
        return 2.0 - erfc(-x);
    }
    let two_over_sqrt_pi = std::f64::consts::FRAC_2_SQRT_PI;
    if x < 2.0 {
        let x2 = x * x;
        let (mut term, mut sum, mut k) = (x, x, 0.0);
        while term.abs() > 1e-17 * sum.abs() {
            k += 1.0;
            term *= -x2 / k;
            sum += term / (2.0 * k + 1.0);
        }
        return 1.0 - two_over_sqrt_pi * sum;
    }
    // erfc(x) = exp(−x²)/√π · 1/(x + (1/2)/(x + 1/(x + (3/2)/(x + 2/(x + ...))))).
    let tiny = 1e-300;
    let mut f = x;
    let (mut c, mut d) = (x, 0.0);
    for k in 1..200 {
        let a = k as f64 / 2.0;
        d = x + a * d;
        d = if d.abs() < tiny { tiny } else { d };
        c = x + a / c;
        c = if c.abs() < tiny { tiny } else { c };
        d = 1.0 / d;
        let delta = c * d;
        f *= delta;
        if (delta - 1.0).abs() < 1e-16 {
            break;
        }
    }
    (-x * x).exp() / std::f64::consts::PI.sqrt() / f
}

#[cfg(test)]
mod tests {
    #[test]
    fn median_interval_matches_the_published_ranks() {
        // Tables of the sign-test interval (e.g. Conover, Practical Nonparametric Statistics):
        // n = 100 gives ranks 40 and 61; n = 10 gives 2 and 9; n = 6 gives 1 and 6.
        let ranks = |n: usize| {
            let values: Vec<f64> = (1..=n).map(|k| k as f64).collect();
            super::median_ci(&values).unwrap()
        };
        assert_eq!(ranks(100), (40.0, 61.0));
        assert_eq!(ranks(10), (2.0, 9.0));
        assert_eq!(ranks(6), (1.0, 6.0));
        assert_eq!(ranks(3), (1.0, 3.0));
        assert_eq!(super::median_ci(&[]), None);
    }

    use super::*;

    /// Holm by hand: p = (0.01, 0.04, 0.03, 0.5) over m = 4 sorts to 0.01, 0.03, 0.04, 0.5,
    /// scaled by 4, 3, 2, 1 to 0.04, 0.09, 0.08, 0.5, made non-decreasing: 0.04, 0.09, 0.09,
    /// 0.5; back in the given order.
    #[test]
    fn holm_matches_the_hand_computation() {
        let adjusted = holm(&[0.01, 0.04, 0.03, 0.5]);
        let want = [0.04, 0.09, 0.09, 0.5];
        for (a, w) in adjusted.iter().zip(want) {
            assert!((a - w).abs() < 1e-15, "{adjusted:?}");
        }
        assert_eq!(holm(&[0.6, f64::NAN]), [1.0, 1.0]);
        assert!(holm(&[]).is_empty());
    }

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs().max(1e-300)
    }

    /// The paper's Table III, DCCPPA and RRT columns.
    const DCCPPA: [f64; 10] = [47.0, 28.0, 23.0, 78.0, 50.0, 74.0, 33.0, 60.0, 44.0, 43.0];
    const RRT: [f64; 10] = [37.0, 53.0, 37.0, 44.0, 88.0, 40.0, 50.0, 55.0, 49.0, 78.0];
    const PRM: [f64; 10] = [
        204.0, 321.0, 318.0, 184.0, 264.0, 261.0, 417.0, 287.0, 293.0, 294.0,
    ];

    #[test]
    fn quantiles_match_numpy() {
        // numpy.percentile(DCCPPA, [25, 50, 75]) = [35.5, 45.5, 57.5] (numpy 2, linear method).
        let mut v = DCCPPA.to_vec();
        v.sort_by(f64::total_cmp);
        assert_eq!(
            (quantile(&v, 0.25), quantile(&v, 0.5), quantile(&v, 0.75)),
            (35.5, 45.5, 57.5)
        );
        assert_eq!(quantile(&[3.0], 0.25), 3.0);
        assert!(quantile(&[], 0.5).is_nan());
        let (mean, sd) = mean_sd(&DCCPPA);
        assert_eq!(mean, 48.0);
        assert!(close(sd, 18.306040290327974, 1e-14)); // numpy.std(ddof=1)
        assert!(mean_sd(&[2.0]).1.is_nan());
    }

    /// SciPy 1.17.1, `scipy.stats.mannwhitneyu(x, y, alternative='two-sided', method=...)`.
    #[test]
    fn mann_whitney_matches_scipy() {
        let m = mann_whitney(&[1.1, 3.4, 2.2, 5.0, 4.1], &[6.3, 2.9, 7.7, 8.4, 5.5, 9.1]);
        assert_eq!((m.u, m.method), (3.0, PMethod::Exact));
        assert!(
            close(m.p_value, 0.030303030303030304, 1e-12),
            "{}",
            m.p_value
        );
        assert!(close(m.a12, 0.1, 1e-15));

        let a = [0.5, 1.7, 2.3, 2.9, 3.3, 4.8, 5.2, 6.6, 7.1, 8.0, 9.4, 10.2];
        let b = [
            1.2, 2.0, 3.9, 4.4, 5.9, 6.1, 7.7, 8.8, 9.9, 11.5, 12.3, 13.0, 13.6,
        ];
        let m = mann_whitney(&a, &b);
        assert_eq!((m.u, m.method), (51.0, PMethod::Exact));
        assert!(close(m.p_value, 0.1518723919773859, 1e-12), "{}", m.p_value);

        // The paper's own numbers: DCCPPA vs PRM, no ties, exact.
        let m = mann_whitney(&DCCPPA, &PRM);
        assert_eq!((m.u, m.a12), (0.0, 0.0));
        assert!(
            close(m.p_value, 1.082508822446903e-05, 1e-12),
            "{}",
            m.p_value
        );

        // DCCPPA vs RRT has ties (44, 50 and 78 appear in both): normal approximation.
        let m = mann_whitney(&DCCPPA, &RRT);
        assert_eq!((m.u, m.method), (40.5, PMethod::Normal));
        assert!(
            close(m.p_value, 0.49564282405872084, 1e-12),
            "{}",
            m.p_value
        );
    }

    #[test]
    fn mann_whitney_edge_cases() {
        // Every value tied: no evidence at all (SciPy: U = 3, p = 1).
        let m = mann_whitney(&[1.0, 1.0, 1.0], &[1.0, 1.0]);
        assert_eq!((m.u, m.p_value, m.a12), (3.0, 1.0, 0.5));
        // n = 1 (SciPy exact: U = 2, p = 1).
        let m = mann_whitney(&[3.0], &[1.0, 2.0, 4.0]);
        assert_eq!((m.u, m.p_value, m.method), (2.0, 1.0, PMethod::Exact));
        // Swapping the samples mirrors U and A12 and keeps p.
        let (x, y) = (mann_whitney(&DCCPPA, &PRM), mann_whitney(&PRM, &DCCPPA));
        assert_eq!((y.u, y.a12), (100.0, 1.0));
        assert_eq!(x.p_value, y.p_value);
    }

    #[test]
    fn erfc_matches_known_values() {
        // SciPy 1.17.1, scipy.special.erfc: 0.15729920705028516, 2.2090496998585445e-05,
        // 2.1519736712498913e-17, 1.8427007929497148.
        assert_eq!(erfc(0.0), 1.0);
        assert!(close(erfc(1.0), 0.157_299_207_050_285_16, 1e-14));
        assert!(close(erfc(3.0), 2.209_049_699_858_544e-5, 1e-13));
        assert!(close(erfc(6.0), 2.151_973_671_249_891_3e-17, 1e-13));
        assert!(close(erfc(-1.0), 1.842_700_792_949_714_8, 1e-15));
        assert!(close(normal_sf(Z_95), 0.025, 1e-12));
    }

    /// SciPy 1.17.1, `scipy.stats.binomtest(k, n).proportion_ci(0.95, 'wilson')`.
    #[test]
    fn wilson_matches_scipy() {
        let (lo, hi) = wilson(7, 10);
        assert!(close(lo, 0.39677814746114526, 1e-12) && close(hi, 0.892208732593699, 1e-12));
        let (lo, hi) = wilson(0, 10);
        assert_eq!(lo, 0.0);
        assert!(close(hi, 0.27753279986288926, 1e-12));
        let (lo, hi) = wilson(1, 1);
        assert!(close(lo, 0.20654931437723745, 1e-12));
        assert_eq!(hi, 1.0);
    }

    #[test]
    fn the_normal_interval_is_the_textbook_one() {
        // mean 10, sd 2, n 400: 10 ± 1.959964 · 2 / 20.
        let (lo, hi) = normal_mean_ci(10.0, 2.0, 400);
        assert!((lo - (10.0 - 0.195_996_398_454_005_4)).abs() < 1e-12);
        assert!((hi - (10.0 + 0.195_996_398_454_005_4)).abs() < 1e-12);
    }

    #[test]
    fn bootstrap_is_reproducible_and_near_the_normal_interval() {
        // 2000 values with sd 1: the mean's 95 % interval is about ±1.96/√2000 = ±0.0438 around
        // the sample mean. The bootstrap's own error at 1000 resamples is a few per cent of that.
        let mut rng = trial_rng(1);
        let values: Vec<f64> = (0..2000)
            .map(|_| geometry::sampling::uniform(&mut rng, -3f64.sqrt(), 3f64.sqrt()))
            .collect();
        let (mean, sd) = mean_sd(&values);
        let (lo, hi) =
            bootstrap_mean_ci(&values, BOOTSTRAP_RESAMPLES, &mut bootstrap_rng(5, 0, 1, 2));
        let half = Z_95 * sd / (values.len() as f64).sqrt();
        assert!(
            (lo - (mean - half)).abs() < 0.15 * half,
            "{lo} vs {}",
            mean - half
        );
        assert!(
            (hi - (mean + half)).abs() < 0.15 * half,
            "{hi} vs {}",
            mean + half
        );
        assert_eq!(
            bootstrap_mean_ci(&values, BOOTSTRAP_RESAMPLES, &mut bootstrap_rng(5, 0, 1, 2)),
            (lo, hi)
        );
        assert_eq!(
            bootstrap_mean_ci(&[4.0], 100, &mut trial_rng(0)),
            (4.0, 4.0)
        );
        assert_eq!(
            bootstrap_mean_ci(&[2.0; 7], 100, &mut trial_rng(0)),
            (2.0, 2.0)
        );
    }
}
