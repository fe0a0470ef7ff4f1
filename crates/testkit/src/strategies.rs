//! Proptest strategies for the collision property tests: points in [-10, 10]², obstacles of
//! every kind around them, arcs of any sweep.
//!
//! Design choice: one definition for the planners' predicate tests (`collision`) and the judge's
//! (`judge`), so both sets of predicates are held against dense sampling on the same kinds of
//! case.

use std::f64::consts::TAU;

use geometry::arc::Arc;
use geometry::seed::trial_rng;
use geometry::{DVec2, Obstacle};
use proptest::prelude::*;
use scenario::generate;

/// A point in [-10, 10]².
pub fn point() -> impl Strategy<Value = DVec2> {
    (-10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y)| DVec2::new(x, y))
}

/// A circle, an axis-aligned rectangle or a star-shaped (often non-convex) polygon.
pub fn obstacle() -> impl Strategy<Value = Obstacle> {
    prop_oneof![
        (point(), 0.1..5.0f64).prop_map(|(c, r)| Obstacle::circle(c, r)),
        (point(), 0.1..5.0f64, 0.1..5.0f64)
            .prop_map(|(min, w, h)| Obstacle::rect(min, min + DVec2::new(w, h))),
        (point(), 0.3..4.0f64, 3..9usize, any::<u64>()).prop_map(|(center, radius, n, seed)| {
            let polygon = generate::star_polygon(&mut trial_rng(seed), center, radius, n);
            Obstacle::Polygon(polygon)
        }),
    ]
}

/// An arc of radius 0.1 to 6 starting at any angle and sweeping up to a full turn either way.
pub fn arc() -> impl Strategy<Value = Arc> {
    (point(), 0.1..6.0f64, -20.0..20.0f64, -TAU..TAU).prop_map(
        |(center, radius, start_angle, sweep)| Arc {
            center,
            radius,
            start_angle,
            sweep,
        },
    )
}
