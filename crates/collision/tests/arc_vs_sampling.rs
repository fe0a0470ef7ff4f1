//! Property test: the planners' exact arc-obstacle test agrees with dense sampling along the
//! arc, and the arc's box (which the broad phase and the arc test use) holds it tightly.
//!
//! Sampling can only miss a hit (a sample inside proves the arc meets the obstacle), and the exact
//! test must never invent one (when it reports a hit, some sample lies within one sample spacing
//! of the obstacle, by the judge's distance).

use collision::Intersects;
use geometry::{Aabb, DVec2};
use judge::predicates::segment_distance;
use proptest::prelude::*;
use testkit::strategies::{arc, obstacle};

const SAMPLES: usize = 2000;

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 4000,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x5EED_0002),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn exact_test_agrees_with_dense_sampling(obstacle in obstacle(), arc in arc()) {
        let samples: Vec<DVec2> = (0..=SAMPLES)
            .map(|i| arc.point_at_angle(arc.start_angle + arc.sweep * i as f64 / SAMPLES as f64))
            .collect();
        let hit = obstacle.intersects_arc(&arc);
        let spacing = arc.length() / SAMPLES as f64;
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
        // The box holds every sample, and touches the arc on each side.
        let b = arc.bbox();
        let grown = Aabb::new(b.min - DVec2::splat(1e-9), b.max + DVec2::splat(1e-9));
        prop_assert!(samples.iter().all(|&p| grown.contains(p)));
        for (side, extreme) in [
            (b.min.x, samples.iter().map(|p| p.x).fold(f64::INFINITY, f64::min)),
            (b.min.y, samples.iter().map(|p| p.y).fold(f64::INFINITY, f64::min)),
            (b.max.x, samples.iter().map(|p| p.x).fold(f64::NEG_INFINITY, f64::max)),
            (b.max.y, samples.iter().map(|p| p.y).fold(f64::NEG_INFINITY, f64::max)),
        ] {
            prop_assert!((side - extreme).abs() <= spacing + 1e-9);
        }
    }
}
