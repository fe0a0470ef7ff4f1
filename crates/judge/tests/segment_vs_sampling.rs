//! Property test: the judge's segment-obstacle test and distance agree with dense sampling along
//! the segment.
//!
//! Sampling can only miss a hit (a sample that lies inside proves the segment intersects), and the
//! exact test must never invent one (when it reports a hit, some sample lies within one sample
//! spacing of the obstacle). Distances must agree with the verdict too.

use geometry::{DVec2, Obstacle};
use judge::predicates::{point_meets, segment_distance, segment_meets};
use proptest::prelude::*;
use testkit::strategies::{obstacle, point};

/// The judge's distance from a point: the one-point path's.
fn distance(obstacle: &Obstacle, p: DVec2) -> f64 {
    segment_distance(obstacle, p, p)
}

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
        let hit = segment_meets(&obstacle, a, b);
        let spacing = (b - a).length() / SAMPLES as f64;

        if samples.iter().any(|&p| point_meets(&obstacle, p)) {
            prop_assert!(hit, "a sample lies inside but the exact test says no hit");
        }
        if hit {
            let nearest =
                samples.iter().map(|&p| distance(&obstacle, p)).fold(f64::INFINITY, f64::min);
            prop_assert!(
                nearest <= spacing + 1e-9,
                "exact hit, but the nearest sample is {nearest} away"
            );
            prop_assert_eq!(segment_distance(&obstacle, a, b), 0.0);
        } else {
            let d = segment_distance(&obstacle, a, b);
            prop_assert!(d > 0.0, "no hit but distance {d}");
            for &p in &samples {
                prop_assert!(
                    distance(&obstacle, p) >= d - 1e-9,
                    "a sample is closer than the segment distance"
                );
            }
        }
        // The degenerate segment is the point test.
        prop_assert_eq!(segment_meets(&obstacle, a, a), point_meets(&obstacle, a));
    }
}
