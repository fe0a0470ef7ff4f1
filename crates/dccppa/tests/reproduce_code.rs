//! Statistical reproduction: `dccppa-code` on the original code's map matches the distributions
//! measured on the original Python script (REFERENCE.md: 5000 runs, mean count 38.5 with sd 24.9,
//! mean path length 14.27, 47.5 % of runs with a jump across an obstacle).
//!
//! Bounds are two-sample z tests at 99.9 % confidence (z = 3.29) that combine our standard error
//! with the reference's own, plus half a unit of the reference's last printed digit. Seeds are
//! fixed, so the test is deterministic.

use std::path::Path;

use dccppa::DccppaCode;
use planner_core::seed::{trial_rng, trial_seed};
use planner_core::{PathMetrics, PlanOptions, Planner, Scenario, Status, Violation, validate_path};

const Z_999: f64 = 3.29;
const RUNS: u64 = 20_000;

fn paper_code() -> Scenario {
    Scenario::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/paper-code.toml")).unwrap()
}

struct Sample {
    n: f64,
    sum: f64,
    sum_sq: f64,
}

impl Sample {
    fn new() -> Self {
        Self {
            n: 0.0,
            sum: 0.0,
            sum_sq: 0.0,
        }
    }
    fn push(&mut self, x: f64) {
        self.n += 1.0;
        self.sum += x;
        self.sum_sq += x * x;
    }
    fn mean(&self) -> f64 {
        self.sum / self.n
    }
    fn sd(&self) -> f64 {
        ((self.sum_sq - self.sum * self.sum / self.n) / (self.n - 1.0)).sqrt()
    }
    fn se(&self) -> f64 {
        self.sd() / self.n.sqrt()
    }
}

/// Asserts `ours` is within the 99.9 % bound of a reference mean with standard error `ref_se`,
/// printed with precision `ref_half_digit`.
fn assert_matches(what: &str, ours: &Sample, reference: f64, ref_se: f64, ref_half_digit: f64) {
    let bound = Z_999 * (ours.se().powi(2) + ref_se.powi(2)).sqrt() + ref_half_digit;
    let diff = (ours.mean() - reference).abs();
    assert!(
        diff <= bound,
        "{what}: mean {:.4} vs reference {reference}: |diff| {diff:.4} > bound {bound:.4}",
        ours.mean()
    );
}

#[test]
fn matches_the_original_scripts_distributions() {
    let scenario = paper_code();
    let planner = DccppaCode::default();
    let options = PlanOptions::default();
    let (mut count, mut length, mut crossing) = (Sample::new(), Sample::new(), Sample::new());
    for trial in 0..RUNS {
        let mut rng = trial_rng(trial_seed(0xDCC, trial));
        let outcome = planner.plan(&scenario.problem, &mut rng, &options);
        assert_eq!(outcome.status, Status::Solved, "trial {trial}");
        let points: Vec<_> = outcome.path.iter().map(|p| p.position).collect();
        let metrics = PathMetrics::compute(&points, &scenario.problem.world.obstacles, 1.0).unwrap();
        count.push(outcome.reported_nodes as f64);
        length.push(metrics.length);
        let crosses = matches!(
            validate_path(&scenario.problem, &outcome.path),
            Err(Violation::Collision { .. })
        );
        crossing.push(if crosses { 1.0 } else { 0.0 });
    }
    // The original: 5000 runs. Count: sd 24.9, printed to 0.1. Length: sd 3.44 (measured on a
    // re-implementation; the original's was not printed), printed to 0.01. Crossing: a binomial
    // proportion, printed to 0.1 %.
    assert_matches("count", &count, 38.5, 24.9 / 5000f64.sqrt(), 0.05);
    assert_matches("path length", &length, 14.27, 3.44 / 5000f64.sqrt(), 0.005);
    assert_matches(
        "crossing fraction",
        &crossing,
        0.475,
        (0.475 * 0.525 / 5000f64).sqrt(),
        0.0005,
    );
    // The count's spread matches too (sd 24.9): a loose check of the distribution's shape.
    assert!((count.sd() - 24.9).abs() < 1.5, "sd {}", count.sd());
    eprintln!(
        "dccppa-code: count {:.2} (sd {:.2}), length {:.3}, crossing {:.3}",
        count.mean(),
        count.sd(),
        length.mean(),
        crossing.mean()
    );
}
