//! Property test: the planners' exact segment-obstacle test agrees with dense sampling along the
//! segment.
//!
//! Sampling can only miss a hit (a sample that lies inside proves the segment intersects), and the
//! exact test must never invent one (when it reports a hit, some sample lies within one sample
//! spacing of the obstacle, by the judge's distance).

use collision::Intersects;
use geometry::DVec2;
use judge::predicates::segment_distance;
use proptest::prelude::*;
use testkit::strategies::{obstacle, point};

const SAMPLES: usize = 400;

proptest! {
    // A fixed seed: the suite is the same on every run and every machine.
    #![proptest_config(ProptestConfig {
        cases: 4000,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x5EED_0001),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn exact_test_agrees_with_dense_sampling(obstacle in obstacle(), a in point(), b in point()) {
        let samples: Vec<DVec2> =
            (0..=SAMPLES).map(|i| a.lerp(b, i as f64 / SAMPLES as f64)).collect();
        let hit = obstacle.intersects_segment(a, b);
        let spacing = (b - a).length() / SAMPLES as f64;

        if samples.iter().any(|&p| obstacle.contains(p)) {
            prop_assert!(hit, "a sample lies inside but the exact test says no hit");
        }
        if hit {
            let nearest = samples
                .iter()
                .map(|&p| segment_distance(&obstacle, p, p))
                .fold(f64::INFINITY, f64::min);
            prop_assert!(
                nearest <= spacing + 1e-9,
                "exact hit, but the nearest sample is {nearest} away"
            );
        }
        // The degenerate segment is the point test.
        prop_assert_eq!(obstacle.intersects_segment(a, a), obstacle.contains(a));
    }
}
