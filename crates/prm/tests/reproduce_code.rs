//! Statistical reproduction: `prm-code` on the original code's map stores as many edges as the
//! original script (`docs/paper.md`: mean 3615, sd 218, over 500 runs of the original) and keeps as
//! many vertices as geometry predicts (200 · (1 − 3π/100) + 2 = 183.15: the three unit circles
//! cover 3π/100 of the square).
//!
//! Bounds are two-sample z tests at 99.9 % confidence combining our standard error with the
//! reference's, plus half a unit of its last printed digit. Seeds are fixed.

use std::f64::consts::PI;
use std::path::Path;

use planner_core::seed::{trial_rng, trial_seed};
use planner_core::{PlanOptions, Planner, Problem};
use prm::PrmCode;
use scenario::Scenario;
use testkit::{Moments, Reference, Z_999};

#[test]
fn stored_edges_and_vertices_match_the_original_script() {
    let scenario = Scenario::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/paper-code.toml"),
    )
    .unwrap();
    let planner = PrmCode::default();
    let (mut edges, mut vertices) = (Moments::default(), Moments::default());
    for trial in 0..2000 {
        let outcome = planner.plan(
            &Problem::new(&scenario.problem),
            &mut trial_rng(trial_seed(0x77, trial)),
            &PlanOptions::default(),
        );
        assert_eq!(outcome.reported_nodes, outcome.counters.edges);
        edges.push(outcome.reported_nodes as f64);
        vertices.push(outcome.counters.vertices as f64);
    }
    let reference = Reference {
        mean: 3615.0,
        standard_error: 218.0 / 500f64.sqrt(),
        half_digit: 0.5,
    };
    edges
        .check_agrees("stored edges", &reference, Z_999)
        .unwrap();
    // The vertex count is 2 + Binomial(200, 1 − 3π/100): an exact prediction with no error.
    let p_free = 1.0 - 3.0 * PI / 100.0;
    let predicted = Reference {
        mean: 2.0 + 200.0 * p_free,
        standard_error: 0.0,
        half_digit: 0.0,
    };
    vertices
        .check_agrees("vertices", &predicted, Z_999)
        .unwrap();
    eprintln!(
        "prm-code: edges {:.1} (sd {:.1}), vertices {:.2}",
        edges.mean(),
        edges.sd(),
        vertices.mean()
    );
}
