//! Property test: the judge's arc-obstacle test and distance agree with dense sampling along the
//! arc, and its arc-in-box test with the samples' extremes.
//!
//! Sampling can only miss a hit (a sample inside proves the arc meets the obstacle), and the exact
//! test must never invent one (when it reports a hit, some sample lies within one sample spacing
//! of the obstacle).

use geometry::{Aabb, DVec2, Obstacle};
use judge::predicates::{arc_distance, arc_inside_box, arc_meets, point_meets, segment_distance};
use proptest::prelude::*;
use testkit::strategies::{arc, obstacle};

/// The judge's distance from a point: the one-point path's.
fn distance(obstacle: &Obstacle, p: DVec2) -> f64 {
    segment_distance(obstacle, p, p)
}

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
        let hit = arc_meets(&obstacle, &arc);
        let spacing = arc.length() / SAMPLES as f64;
        if samples.iter().any(|&p| point_meets(&obstacle, p)) {
            prop_assert!(hit, "a sample lies inside but the exact test says no hit");
        }
        let nearest = samples.iter().map(|&p| distance(&obstacle, p)).fold(f64::INFINITY, f64::min);
        let d = arc_distance(&obstacle, &arc);
        if hit {
            prop_assert!(
                nearest <= spacing + 1e-9,
                "exact hit, but the nearest sample is {nearest} away"
            );
            prop_assert_eq!(d, 0.0);
        } else {
            // The exact distance is a lower bound of every sample's and close to the nearest.
            prop_assert!(d > 0.0, "no hit but distance {d}");
            prop_assert!(
                nearest >= d - 1e-9 && nearest <= d + spacing + 1e-9,
                "distance {d}, nearest sample {nearest}"
            );
        }
        // The arc lies in the box of its samples grown by a spacing, not in one shrunk by it.
        let lo = samples.iter().fold(DVec2::INFINITY, |m, &p| m.min(p));
        let hi = samples.iter().fold(DVec2::NEG_INFINITY, |m, &p| m.max(p));
        let pad = DVec2::splat(spacing + 1e-9);
        prop_assert!(arc_inside_box(&arc, &Aabb::new(lo - pad, hi + pad)));
        if arc.sweep.abs() > 1e-6 {
            prop_assert!(!arc_inside_box(&arc, &Aabb::new(lo + pad, hi - pad)));
        }
    }
}
