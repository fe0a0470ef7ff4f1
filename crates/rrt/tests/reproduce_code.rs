//! Statistical reproduction: `rrt-code` on the original code's map stores as many edges as the
//! original script (`docs/paper.md`: mean 912, sd 10.8, over 500 runs of the original).
//!
//! The bound is a two-sample z test at 99.9 % confidence combining our standard error with the
//! reference's, plus half a unit of its last printed digit. Seeds are fixed.

use std::path::Path;

use planner_core::seed::{trial_rng, trial_seed};
use planner_core::{PlanOptions, Planner, Problem};
use rrt::RrtCode;
use scenario::Scenario;
use testkit::{Moments, Reference, Z_999};

#[test]
fn stored_edges_match_the_original_script() {
    let scenario = Scenario::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/paper-code.toml"),
    )
    .unwrap();
    let planner = RrtCode::default();
    let mut edges = Moments::default();
    for trial in 0..2000 {
        let outcome = planner.plan(
            &Problem::new(&scenario.problem),
            &mut trial_rng(trial_seed(0x88, trial)),
            &PlanOptions::default(),
        );
        assert_eq!(outcome.reported_nodes, outcome.counters.edges);
        assert_eq!(outcome.counters.iterations, 1000, "no early stop");
        edges.push(outcome.reported_nodes as f64);
    }
    let reference = Reference {
        mean: 912.0,
        standard_error: 10.8 / 500f64.sqrt(),
        half_digit: 0.5,
    };
    edges
        .check_agrees("stored edges", &reference, Z_999)
        .unwrap();
    eprintln!("rrt-code: edges {:.2} (sd {:.2})", edges.mean(), edges.sd());
}
