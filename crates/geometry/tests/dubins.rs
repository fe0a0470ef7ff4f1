//! Dubins paths against hand-derived cases, an independent implementation and properties that
//! must hold for every pair of poses.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_3, PI, TAU};

use geometry::arc::signed_angle;
use geometry::dubins::{self, WORDS};
use geometry::{Curve, DVec2, State};
use proptest::prelude::*;

fn state(x: f64, y: f64, heading: f64) -> State {
    State {
        position: DVec2::new(x, y),
        heading,
    }
}

/// Whether the curve ends at `to` to within `tol` in position and heading.
fn ends_at(curve: &Curve, to: State, tol: f64) -> bool {
    let end = curve.end();
    (end.position - to.position).length() <= tol
        && signed_angle(end.heading - to.heading).abs() <= tol
}

fn lengths(curve: &Curve) -> Vec<f64> {
    curve.pieces().iter().map(|p| p.length).collect()
}

fn assert_path(from: State, to: State, radius: f64, word: &str, want: [f64; 3]) {
    let best = dubins::shortest(from, to, radius);
    assert_eq!(best.word(), word, "{from:?} -> {to:?}");
    for (got, want) in lengths(&best).iter().zip(want) {
        assert!(
            (got - want).abs() < 1e-12,
            "{word}: {:?}, want {want:?}",
            lengths(&best)
        );
    }
    assert!(ends_at(&best, to, 1e-12));
}

/// One case per word, radius 1, derived on paper from the circles the pieces run along.
#[test]
fn each_word_by_hand() {
    let origin = state(0.0, 0.0, 0.0);
    // LSL to (0, 4) facing back: a left quarter round (0, 1) to (1, 1), up 2, a left quarter round
    // (0, 3). RSR is its mirror image.
    assert_path(
        origin,
        state(0.0, 4.0, PI),
        1.0,
        "LSL",
        [FRAC_PI_2, 2.0, FRAC_PI_2],
    );
    assert_path(
        origin,
        state(0.0, -4.0, PI),
        1.0,
        "RSR",
        [FRAC_PI_2, 2.0, FRAC_PI_2],
    );
    // LSR to (2, 4) facing +x: left quarter to (1, 1), up 2 to (1, 3), right quarter round (2, 3).
    // RSL is its mirror image.
    assert_path(
        origin,
        state(2.0, 4.0, 0.0),
        1.0,
        "LSR",
        [FRAC_PI_2, 2.0, FRAC_PI_2],
    );
    assert_path(
        origin,
        state(2.0, -4.0, 0.0),
        1.0,
        "RSL",
        [FRAC_PI_2, 2.0, FRAC_PI_2],
    );
    // Turning round on the spot, to the origin facing -x: the right circles of the two poses are
    // centred at (0, -1) and (0, 1); a left circle touching both is centred at (√3, 0). A sixth of
    // a turn on the first, five sixths on the middle one, a sixth on the last: RLR, 7π/3. (Its
    // mirror LRL is as long; the earlier word wins the tie.)
    assert_path(
        origin,
        state(0.0, 0.0, PI),
        1.0,
        "RLR",
        [FRAC_PI_3, 5.0 * FRAC_PI_3, FRAC_PI_3],
    );
    // To (0, -1) facing -x: left circles centred at (0, 1) and (0, -2), 3 apart; the right circle
    // touching both is centred at (√1.75, -0.5). The first arc ends where the line of centres
    // leaves (0, 1): π/2 - atan(1.5/√1.75); the middle arc is 2π less the angle its centre sees
    // between the others, acos((4 + 4 - 9)/8).
    let t = FRAC_PI_2 - (1.5 / 1.75f64.sqrt()).atan();
    assert_path(
        origin,
        state(0.0, -1.0, PI),
        1.0,
        "LRL",
        [t, TAU - (-1.0f64 / 8.0).acos(), t],
    );
}

/// The inputs where rounding bites.
#[test]
fn rounding_cases() {
    let origin = state(0.0, 0.0, 0.0);
    // Exact quarter and half circles, at radius 1 and at a radius that is not a power of two.
    for radius in [1.0, 0.3, 7.0] {
        let quarter = dubins::shortest(origin, state(radius, radius, FRAC_PI_2), radius);
        assert!(
            (quarter.length() - FRAC_PI_2 * radius).abs() < 1e-12,
            "{radius}: {quarter:?}"
        );
        let half = dubins::shortest(origin, state(0.0, 2.0 * radius, PI), radius);
        assert!(
            (half.length() - PI * radius).abs() < 1e-12,
            "{radius}: {half:?}"
        );
        let right_half = dubins::shortest(origin, state(0.0, -2.0 * radius, PI), radius);
        assert!(
            (right_half.length() - PI * radius).abs() < 1e-12,
            "{radius}: {right_half:?}"
        );
    }
    // Coincident poses: the empty path, whatever the heading's representation.
    for (h0, h1) in [
        (0.0, 0.0),
        (1.0, 1.0 + TAU),
        (-FRAC_PI_2, 3.0 * FRAC_PI_2),
        (7.0, 7.0 - 4.0 * TAU),
    ] {
        let p = dubins::shortest(state(3.0, -2.0, h0), state(3.0, -2.0, h1), 1.0);
        assert_eq!(p.length(), 0.0, "{h0} -> {h1}");
        assert_eq!(
            dubins::distance(state(3.0, -2.0, h0), state(3.0, -2.0, h1), 1.0),
            0.0
        );
    }
    // Headings outside [0, 2π) give the same path as their reduced values.
    let a = dubins::shortest(state(1.0, 2.0, 0.5), state(-4.0, 3.0, 2.0), 1.3);
    let b = dubins::shortest(
        state(1.0, 2.0, 0.5 - 6.0 * TAU),
        state(-4.0, 3.0, 2.0 + 3.0 * TAU),
        1.3,
    );
    assert_eq!(a.word(), b.word());
    assert!((a.length() - b.length()).abs() < 1e-9);
    // Where words meet: to (2, 0) facing back, the start's left circle (centre (0, 1)) touches
    // the goal's right circle (centre (2, 1)), so LSR's straight has length exactly 0 and its
    // square rounds either side of 0: a quarter turn left to (1, 1), three quarters right, 2π.
    let meet = dubins::shortest(origin, state(2.0, 0.0, PI), 1.0);
    assert!((meet.length() - TAU).abs() < 1e-9, "{meet:?}");
    assert!(ends_at(&meet, state(2.0, 0.0, PI), 1e-9));
    // Nearly coincident positions: a tiny straight step.
    let tiny = dubins::shortest(origin, state(1e-12, 0.0, 0.0), 1.0);
    assert!((tiny.length() - 1e-12).abs() < 1e-15, "{tiny:?}");
}

/// Our shortest path agrees with Andrew Walker's `dubins.c` on 1000 random pairs of poses: the
/// same length, and the same word unless two words tie within 1e-9.
#[test]
fn agrees_with_an_independent_implementation() {
    let text = include_str!("fixtures/dubins_walker.csv");
    let mut words_compared = 0;
    for (n, line) in text.lines().skip(1).enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        let num = |i: usize| f[i].parse::<f64>().expect("a number");
        let (from, to, radius) = (
            state(num(0), num(1), num(2)),
            state(num(3), num(4), num(5)),
            num(6),
        );
        let best = dubins::shortest(from, to, radius);
        let scale = 1.0 + num(8);
        assert!(
            (best.length() - num(8)).abs() <= 1e-9 * scale,
            "row {n}: ours {} {}, theirs {} {}",
            best.word(),
            best.length(),
            f[7],
            num(8)
        );
        let mut all: Vec<f64> = dubins::candidates(from, to, radius)
            .iter()
            .flatten()
            .map(Curve::length)
            .collect();
        all.sort_by(f64::total_cmp);
        if all.len() < 2 || all[1] - all[0] > 1e-9 * scale {
            assert_eq!(best.word(), f[7], "row {n}");
            for (k, got) in lengths(&best).iter().enumerate() {
                assert!(
                    (got - num(9 + k)).abs() <= 1e-9 * scale,
                    "row {n} piece {k}"
                );
            }
            words_compared += 1;
        }
    }
    assert!(
        words_compared > 900,
        "only {words_compared} rows without ties"
    );
}

fn any_state(span: f64) -> impl Strategy<Value = State> {
    (-span..span, -span..span, -20.0..20.0f64).prop_map(|(x, y, h)| state(x, y, h))
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 3000,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0xD0B1),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    /// Every word that exists ends exactly at the goal, turns no tighter than the radius, and is
    /// no shorter than the one `shortest` picks; `distance` is that length; the reversed curve
    /// drives back from the goal facing backwards.
    #[test]
    fn every_word_ends_at_the_goal(
        from in any_state(30.0),
        to in any_state(30.0),
        radius in 0.05..10.0f64,
        close in any::<bool>(),
    ) {
        // Half the cases bring the goal within a few radii, where the three-arc words matter.
        let to = if close {
            State {
                position: from.position + (to.position - from.position) * (radius / 15.0),
                ..to
            }
        } else {
            to
        };
        let best = dubins::shortest(from, to, radius);
        let tol = 1e-9 * (1.0 + from.position.length() + to.position.length() + radius);
        let mut count = 0;
        for (curve, word) in dubins::candidates(from, to, radius).iter().zip(WORDS) {
            let Some(curve) = curve else { continue };
            count += 1;
            let letters: String = word.iter().map(|m| m.letter()).collect();
            prop_assert!(
                ends_at(curve, to, tol),
                "{letters} ends at {:?}, not {to:?}",
                curve.end()
            );
            prop_assert!(curve.length() >= best.length(), "{letters} is shorter than the pick");
            prop_assert!(curve.max_curvature() <= 1.0 / radius + 1e-9);
            prop_assert!(curve.pieces().iter().all(|p| p.length >= 0.0));
            let mut turning = curve
                .pieces()
                .iter()
                .filter(|p| p.motion != geometry::curve::Motion::Straight);
            prop_assert!(turning.all(|p| p.length < TAU * radius + 1e-9));
        }
        prop_assert!(count >= 2, "LSL and RSR always exist");
        prop_assert!(best.length() >= (to.position - from.position).length() - tol);
        prop_assert!((dubins::distance(from, to, radius) - best.length()).abs() <= tol);
        let back = best.reversed();
        prop_assert!(ends_at(&back, from.flipped(), tol));
    }

    /// A piece of a shortest path is a shortest path: driving `step` along it leaves exactly the
    /// rest, so the distance falls by `step` each time, never by a spurious loop. Poses on a
    /// shortest path are where two words meet (a straight run of zero), the rounding bites.
    #[test]
    fn stepping_along_a_shortest_path_leaves_the_rest(
        from in any_state(10.0),
        to in any_state(10.0),
        radius in 0.2..3.0f64,
        steps in 2..40usize,
    ) {
        let total = dubins::distance(from, to, radius);
        prop_assume!(total > 1e-6);
        let step = total / steps as f64;
        let mut at = from;
        for k in 1..steps {
            at = dubins::shortest(at, to, radius).truncated(step).end();
            let left = dubins::distance(at, to, radius);
            let want = total - k as f64 * step;
            prop_assert!(
                (left - want).abs() <= 1e-6 * (1.0 + total),
                "after {k} steps {left}, not {want}"
            );
        }
    }
}

/// `distance` adds LSL's and RSR's outer arcs up without their arctangents; it must equal the
/// length of the curve `shortest` builds arc by arc, to rounding, above all where the two ways
/// part: a tangent along a heading (a first or last arc of zero or of nearly a full turn), no
/// heading change, a straight run of nearly zero. Goals are reached by known curves built from
/// such pieces, so the shortest is also no longer than the curve that reached the goal.
#[test]
fn distance_is_the_shortest_length_where_words_meet() {
    use geometry::curve::{Motion, Piece};
    use geometry::seed::trial_rng;
    let mut rng = trial_rng(31);
    let radius = 1.7;
    let edge_arcs = [
        0.0,
        1e-13,
        1e-9,
        5e-7,
        1e-6,
        3e-6,
        1e-4,
        1.0001e-4,
        0.5,
        PI,
        TAU - 1e-4,
        TAU - 5e-7,
        TAU - 1e-9,
    ];
    let edge_runs = [0.0, 1e-12, 1e-9, 1e-6, 2.0, 30.0];
    let motions = [Motion::Left, Motion::Straight, Motion::Right];
    for _ in 0..40_000 {
        // `from`'s heading in [0, 2π), as `shortest` reduces it: both then see the same
        // problem to the last bit, and differ by how they add the arcs alone.
        let from = state(
            rng.random_range(-50.0..50.0),
            rng.random_range(-50.0..50.0),
            rng.random_range(0.0..TAU),
        );
        let pieces: Vec<Piece> = (0..3)
            .map(|_| {
                let motion = motions[rng.random_range(0..3)];
                let length = if rng.random_bool(0.2) {
                    rng.random_range(0.0..8.0)
                } else if motion == Motion::Straight {
                    edge_runs[rng.random_range(0..edge_runs.len())]
                } else {
                    edge_arcs[rng.random_range(0..edge_arcs.len())] * radius
                };
                Piece { motion, length }
            })
            .collect();
        let reached = Curve::new(from, radius, &pieces);
        let to = reached.end();
        let best = dubins::shortest(from, to, radius);
        let distance = dubins::distance(from, to, radius);
        let scale = 1.0 + best.length();
        assert!(
            (distance - best.length()).abs() <= 1e-12 * scale,
            "{from:?} -> {to:?}: distance {distance}, shortest {} ({})",
            best.length(),
            best.word()
        );
        // The arcs may be snapped (loops below a millionth of a radian taken as none).
        assert!(
            distance <= reached.length() + 1e-5 * radius,
            "{from:?} -> {to:?}"
        );
    }
}
