//! Statistical reproduction: `dccppa-code` on the original code's map matches the distributions
//! measured on the original Python script (`docs/paper.md`: 5000 runs, mean count 38.5 with sd
//! 24.9, mean path length 14.27, 47.5 % of runs with a jump across an obstacle).
//!
//! Bounds are two-sample z tests at 99.9 % confidence that combine our standard error with the
//! reference's own, plus half a unit of the reference's last printed digit
//! ([`Moments::check_agrees`]). Seeds are fixed, so the test is deterministic.

use std::path::Path;

use dccppa::DccppaCode;
use judge::{PathMetrics, Violation, validate_path};
use planner_core::seed::{trial_rng, trial_seed};
use planner_core::{PlanOptions, Planner, Problem, Status};
use scenario::Scenario;
use testkit::{Moments, Reference, Z_999};

const RUNS: u64 = 20_000;

fn paper_code() -> Scenario {
    Scenario::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/paper-code.toml"))
        .unwrap()
}

#[test]
fn matches_the_original_scripts_distributions() {
    let scenario = paper_code();
    let planner = DccppaCode::default();
    let options = PlanOptions::default();
    let (mut count, mut length, mut crossing) =
        (Moments::default(), Moments::default(), Moments::default());
    for trial in 0..RUNS {
        let mut rng = trial_rng(trial_seed(0xDCC, trial));
        let outcome = planner.plan(&Problem::new(&scenario.problem), &mut rng, &options);
        assert_eq!(outcome.status, Status::Solved, "trial {trial}");
        let points: Vec<_> = outcome.path.iter().map(|p| p.position).collect();
        let metrics = PathMetrics::compute(&points, &scenario.problem.obstacles, 1.0).unwrap();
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
    let reference = |mean: f64, sd: f64, half_digit: f64| Reference {
        mean,
        standard_error: sd / 5000f64.sqrt(),
        half_digit,
    };
    count
        .check_agrees("count", &reference(38.5, 24.9, 0.05), Z_999)
        .unwrap();
    length
        .check_agrees("path length", &reference(14.27, 3.44, 0.005), Z_999)
        .unwrap();
    let p = 0.475;
    crossing
        .check_agrees(
            "crossing fraction",
            &reference(p, (p * (1.0 - p)).sqrt(), 0.0005),
            Z_999,
        )
        .unwrap();
    // The spread matches too: an sd estimate from n near-normal values has an error of about
    // sd/√(2n), 0.25 for the reference's, so ±1.5 is a loose bound that tolerates the skew.
    assert!((count.sd() - 24.9).abs() < 1.5, "sd {}", count.sd());
    eprintln!(
        "dccppa-code: count {:.2} (sd {:.2}), length {:.3}, crossing {:.3}",
        count.mean(),
        count.sd(),
        length.mean(),
        crossing.mean()
    );
}
