//! The space-time judge against independent truth: a hand-computed crossing (a disk sweeping
//! across the robot's leg just before, at and just after the robot passes), an exact tangency,
//! and 10^5 random legs per obstacle kind decided by sampling in time where sampling is
//! conclusive (a sample inside the obstacle proves a collision; a sampled clearance above what
//! the relative motion can close between samples proves none). The same for a car's arcs: a
//! hand-computed crossing of an arc, 10^5 random arcs per obstacle kind against sampling, and
//! obstacles held still against the exact static arc test.

use geometry::curve::{Motion, Piece, Placed};
use geometry::{Aabb, Curve, DVec2, Obstacle, Polygon, Pose, State, Trajectory};
use judge::predicates::{point_meets, segment_distance};
use judge::relative::relative_stretches;
use judge::{Violation, clearance_over_time, validate_timed};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use scenario::{Problem, Timing};

/// A 20 x 20 world with one obstacle moving by `motion`, from (0, 0) to (10, 0), speed 1.
fn world(obstacle: Obstacle, motion: Trajectory) -> Problem {
    Problem {
        bounds: Aabb::new(DVec2::splat(-10.0), DVec2::splat(10.0)),
        obstacles: vec![obstacle],
        start: Pose::point(DVec2::ZERO),
        goal: Pose::point(DVec2::new(10.0, 0.0)),
        goal_tolerance: 0.1,
        turning_radius: None,
        timing: Some(Timing {
            speed: 1.0,
            motions: vec![(0, motion)],
        }),
    }
}

fn straight() -> (Vec<Pose>, Vec<f64>) {
    let path = vec![Pose::point(DVec2::ZERO), Pose::point(DVec2::new(10.0, 0.0))];
    (path, vec![0.0, 10.0])
}

/// The robot drives (t, 0) for t in [0, 10]; a disk of radius 0.5 moves up at speed 1 with its
/// centre at (5, y0 + t). The distance squared is (t − 5)² + (y0 + t)², least at
/// t* = (5 − y0)/2, where it is (5 + y0)²/2: they meet exactly when |5 + y0| ≤ 0.5·√2 ≈ 0.707.
#[test]
fn a_disk_crossing_just_before_at_and_just_after_the_robot_is_decided_right() {
    let (path, times) = straight();
    let crossing = |y0: f64| {
        let disk = Obstacle::circle(DVec2::new(5.0, y0), 0.5);
        world(disk, Trajectory::Velocity(DVec2::new(0.0, 1.0)))
    };
    // The disk is past the line before the robot arrives: least distance 0.8/√2 − 0.5 > 0.
    let early = crossing(-4.2);
    assert_eq!(validate_timed(&early, &path, &times), Ok(()));
    let clearance = clearance_over_time(&early, &path, &times);
    assert!(
        (clearance - (0.8 / 2f64.sqrt() - 0.5)).abs() < 1e-12,
        "{clearance}"
    );
    // Centred on the robot at t = 5: first contact where (t − 5)² + (t − 5)² = 0.25.
    let at = crossing(-5.0);
    match validate_timed(&at, &path, &times) {
        Err(Violation::MovingCollision {
            segment: 0,
            obstacle: 0,
            time,
        }) => assert!((time - (5.0 - 0.5 / 2f64.sqrt())).abs() < 1e-5, "{time}"),
        other => panic!("{other:?}"),
    }
    assert_eq!(clearance_over_time(&at, &path, &times), 0.0);
    // Still below the line when the robot has passed.
    let late = crossing(-5.8);
    assert_eq!(validate_timed(&late, &path, &times), Ok(()));
    // Frozen where it is drawn (at t = 0, far below the line), the disk never meets the path: a
    // static judge would accept the path that the moving disk hits.
    let mut frozen = at.clone();
    frozen.timing = None;
    assert_eq!(validate_timed(&frozen, &path, &times), Ok(()));
}

/// A robot that drives to (5, 0), waits there from t = 5 to 15 and drives on, and a unit disk
/// sliding along y = 1 with its centre at (t − 5, 1): tangent at t = 10, during the wait, which
/// touches a closed obstacle; a hair smaller, it does not.
#[test]
fn an_exact_tangency_in_time_touches_and_a_hair_less_does_not() {
    let path = vec![
        Pose::point(DVec2::ZERO),
        Pose::point(DVec2::new(5.0, 0.0)),
        Pose::point(DVec2::new(5.0, 0.0)),
        Pose::point(DVec2::new(10.0, 0.0)),
    ];
    let times = [0.0, 5.0, 15.0, 20.0];
    let slide = |radius: f64| {
        let disk = Obstacle::circle(DVec2::new(-5.0, 1.0), radius);
        world(disk, Trajectory::Velocity(DVec2::new(1.0, 0.0)))
    };
    match validate_timed(&slide(1.0), &path, &times) {
        Err(Violation::MovingCollision {
            segment: 1,
            obstacle: 0,
            time,
        }) => assert!((time - 10.0).abs() < 1e-5, "{time}"),
        other => panic!("{other:?}"),
    }
    assert_eq!(validate_timed(&slide(1.0 - 1e-9), &path, &times), Ok(()));
}

#[test]
fn times_must_start_at_zero_increase_and_respect_the_top_speed() {
    let far = Obstacle::circle(DVec2::new(0.0, 9.0), 0.5);
    let problem = world(far, Trajectory::Velocity(DVec2::ZERO));
    let (path, _) = straight();
    let judged = |times: &[f64]| validate_timed(&problem, &path, times);
    assert_eq!(judged(&[0.0, 10.0]), Ok(()));
    assert_eq!(judged(&[0.0, 20.0]), Ok(()));
    assert_eq!(
        judged(&[0.0, 5.0]),
        Err(Violation::TooFast {
            segment: 0,
            speed: 2.0
        })
    );
    assert_eq!(
        judged(&[1.0, 11.0]),
        Err(Violation::StartsLate { time: 1.0 })
    );
    assert_eq!(
        judged(&[0.0]),
        Err(Violation::TimeCount {
            times: 1,
            points: 2
        })
    );
    assert_eq!(
        judged(&[0.0, -1.0]),
        Err(Violation::TimeReversed { segment: 0 })
    );
}

/// A random obstacle of `kind` near the origin.
fn shape(kind: usize, rng: &mut ChaCha8Rng) -> Obstacle {
    let at = DVec2::new(rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0));
    match kind {
        0 => Obstacle::circle(at, rng.random_range(0.2..1.5)),
        1 => {
            let size = DVec2::new(rng.random_range(0.2..2.0), rng.random_range(0.2..2.0));
            Obstacle::rect(at, at + size)
        }
        _ => loop {
            // A random triangle or quadrilateral, kept when simple.
            let n = rng.random_range(3..5);
            let points: Vec<DVec2> = (0..n)
                .map(|_| at + DVec2::new(rng.random_range(-1.5..1.5), rng.random_range(-1.5..1.5)))
                .collect();
            if let Ok(polygon) = Polygon::new(points) {
                break Obstacle::Polygon(polygon);
            }
        },
    }
}

/// A random motion over [0, 4]: a constant velocity, or up to three knots.
fn motion(rng: &mut ChaCha8Rng) -> Trajectory {
    let mut v = || DVec2::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0));
    if v().x > 0.0 {
        return Trajectory::Velocity(v());
    }
    let first = v();
    let mut knots = vec![(0.0, first)];
    for k in 1..4 {
        let (t, offset) = knots[k - 1];
        knots.push((t + 1.3, offset + v()));
    }
    Trajectory::Knots(knots)
}

/// What sampling the leg at `n` instants says: `Some(true)` when a sample is inside the
/// obstacle, `Some(false)` when every sample clears it by more than the relative motion can
/// close in half a sampling step, `None` when it cannot tell; and the least sampled distance.
fn sampled(
    shape: &Obstacle,
    leg: ((DVec2, f64), (DVec2, f64)),
    motion: &Trajectory,
    n: usize,
) -> (Option<bool>, f64) {
    let ((a, t0), (b, t1)) = leg;
    let robot_speed = (b - a).length() / (t1 - t0);
    let fastest = robot_speed + motion.top_speed();
    let step = (t1 - t0) / (n - 1) as f64;
    let mut least = f64::INFINITY;
    for k in 0..n {
        let t = t0 + step * k as f64;
        let p = a.lerp(b, (t - t0) / (t1 - t0)) - motion.offset(t);
        if point_meets(shape, p) {
            return (Some(true), 0.0);
        }
        least = least.min(segment_distance(shape, p, p));
    }
    let conclusive = least > fastest * step / 2.0 + 1e-9;
    (conclusive.then_some(false), least)
}

#[test]
fn random_legs_agree_with_sampling_in_time_for_every_obstacle_kind() {
    let mut rng = ChaCha8Rng::seed_from_u64(20261222);
    for kind in 0..3 {
        let (mut conclusive, mut met) = (0, 0);
        while conclusive < 100_000 {
            let obstacle = shape(kind, &mut rng);
            let motion = motion(&mut rng);
            let mut point = || DVec2::new(rng.random_range(-5.0..5.0), rng.random_range(-5.0..5.0));
            let (a, b) = (point(), point());
            let leg = ((a, 0.0), (b, 4.0));
            let stretches = relative_stretches(leg.0, leg.1, Some(&motion));
            let judged = stretches
                .iter()
                .any(|s| judge::predicates::segment_meets(&obstacle, s.from, s.to));
            let least = stretches
                .iter()
                .map(|s| segment_distance(&obstacle, s.from, s.to))
                .fold(f64::INFINITY, f64::min);
            // Coarse sampling first, finer only where the coarse one cannot tell.
            let (mut truth, mut sampled_least) = sampled(&obstacle, leg, &motion, 64);
            if truth.is_none() {
                (truth, sampled_least) = sampled(&obstacle, leg, &motion, 4096);
            }
            let Some(truth) = truth else { continue };
            conclusive += 1;
            met += usize::from(truth);
            assert_eq!(
                judged, truth,
                "kind {kind}: {obstacle:?} {motion:?} {a} -> {b}"
            );
            // The judge's least distance is the exact minimum: never above any sample's.
            assert!(least <= sampled_least + 1e-9, "{least} > {sampled_least}");
        }
        // Both verdicts are well represented.
        assert!(
            met > 10_000 && met < 90_000,
            "kind {kind}: {met} of 10^5 meet"
        );
    }
}

/// A car (turning radius `radius`) driving one arc at speed 1 from `start`, turning left when
/// `sweep` > 0, among `obstacle` moving by `motion` (`None`: held still), in a 200 x 200 world.
fn on_arc(
    start: State,
    radius: f64,
    sweep: f64,
    obstacle: Obstacle,
    motion: Option<Trajectory>,
) -> (Problem, Vec<Pose>, Vec<Curve>) {
    let turn = if sweep > 0.0 {
        Motion::Left
    } else {
        Motion::Right
    };
    let curve = Curve::new(
        start,
        radius,
        &[Piece {
            motion: turn,
            length: radius * sweep.abs(),
        }],
    );
    let end = curve.end();
    let problem = Problem {
        bounds: Aabb::new(DVec2::splat(-100.0), DVec2::splat(100.0)),
        obstacles: vec![obstacle],
        start: start.pose(),
        goal: end.pose(),
        goal_tolerance: 0.1,
        turning_radius: Some(radius),
        timing: Some(Timing {
            speed: 1.0,
            motions: motion.into_iter().map(|m| (0, m)).collect(),
        }),
    };
    (problem, vec![start.pose(), end.pose()], vec![curve])
}

/// The robot drives the unit circle counter-clockwise from (1, 0) at speed 1, so it is at
/// (cos t, sin t), on the diagonal at t = π/4. A disk of radius 0.1 slides inward along the
/// diagonal at speed 1, crossing the unit circle at time τ. With τ = π/4 they meet (first just
/// before π/4); with τ 0.6 earlier or later the disk is 0.6 from the circle when the robot
/// passes the diagonal, and they never come within 0.1.
#[test]
fn a_disk_crossing_an_arc_before_at_and_after_the_car_is_decided_right() {
    let start = State {
        position: DVec2::new(1.0, 0.0),
        heading: std::f64::consts::FRAC_PI_2,
    };
    let quarter = std::f64::consts::FRAC_PI_4;
    let diagonal = DVec2::splat(std::f64::consts::FRAC_1_SQRT_2);
    for (tau, meets) in [
        (quarter - 0.6, false),
        (quarter, true),
        (quarter + 0.6, false),
    ] {
        // At t = 0 the disk's centre is 1 + τ from the origin along the diagonal.
        let disk = Obstacle::circle(diagonal * (1.0 + tau), 0.1);
        let (problem, path, curves) = on_arc(
            start,
            1.0,
            std::f64::consts::FRAC_PI_2,
            disk,
            Some(Trajectory::Velocity(-diagonal)),
        );
        let verdict = judge::validate_curves_in_time(&problem, &path, &curves);
        // The exact distance at t: |(cos t, sin t) − (1 + τ − t)·d|, sampled finely.
        let distance =
            |t: f64| (DVec2::new(t.cos(), t.sin()) - diagonal * (1.0 + tau - t)).length() - 0.1;
        let n = 400_000;
        let sampled = (0..=n)
            .map(|k| distance(std::f64::consts::FRAC_PI_2 * k as f64 / n as f64))
            .fold(f64::INFINITY, f64::min);
        let least = judge::curve_clearance_over_time(&problem, &curves, 1.0);
        if meets {
            let Err(Violation::MovingCollision { time, .. }) = verdict else {
                panic!("τ = {tau}: {verdict:?}")
            };
            assert!(time < quarter && distance(time).abs() < 1e-5, "{time}");
            assert!(sampled < 0.0 && least <= 1e-6);
        } else {
            assert_eq!(verdict, Ok(()), "τ = {tau}");
            // Within the sampling's own error (speed ≤ 2 over a step of π/2 / 4·10⁵).
            assert!(
                least <= sampled + 1e-9 && least >= sampled - 1e-5,
                "{least} vs {sampled}"
            );
        }
    }
}

/// A random arc near the origin: its start, radius and signed sweep.
fn random_arc(rng: &mut ChaCha8Rng) -> (State, f64, f64) {
    let start = State {
        position: DVec2::new(rng.random_range(-4.0..4.0), rng.random_range(-4.0..4.0)),
        heading: rng.random_range(-3.2..3.2),
    };
    let radius = rng.random_range(0.5..3.0);
    let sweep = rng.random_range(0.2..6.2) * if rng.random_bool(0.5) { 1.0 } else { -1.0 };
    (start, radius, sweep)
}

/// What sampling a car's arc (at speed 1) at `n` instants says, as [`sampled`] for legs: the
/// relative place moves at most `1 + the obstacle's top speed`.
fn sampled_arc(
    problem: &Problem,
    curve: &Curve,
    motion: Option<&Trajectory>,
    n: usize,
) -> (Option<bool>, f64) {
    let shape = &problem.obstacles[0];
    let duration = curve.length();
    let step = duration / (n - 1) as f64;
    let mut least = f64::INFINITY;
    for k in 0..n {
        let t = step * k as f64;
        let offset = motion.map_or(DVec2::ZERO, |m| m.offset(t));
        let p = curve.state_at(t).position - offset;
        if point_meets(shape, p) {
            return (Some(true), 0.0);
        }
        least = least.min(segment_distance(shape, p, p));
    }
    let fastest = 1.0 + motion.map_or(0.0, Trajectory::top_speed);
    let conclusive = least > fastest * step / 2.0 + 1e-9;
    (conclusive.then_some(false), least)
}

#[test]
fn random_arcs_agree_with_sampling_in_time_for_every_obstacle_kind() {
    let mut rng = ChaCha8Rng::seed_from_u64(20261223);
    for kind in 0..3 {
        let (mut conclusive, mut met) = (0, 0);
        while conclusive < 100_000 {
            let obstacle = shape(kind, &mut rng);
            let motion = motion(&mut rng);
            let (start, radius, sweep) = random_arc(&mut rng);
            let (problem, path, curves) =
                on_arc(start, radius, sweep, obstacle, Some(motion.clone()));
            let judged = judge::validate_curves_in_time(&problem, &path, &curves);
            let (mut truth, mut sampled_least) =
                sampled_arc(&problem, &curves[0], Some(&motion), 64);
            if truth.is_none() {
                (truth, sampled_least) = sampled_arc(&problem, &curves[0], Some(&motion), 4096);
            }
            let Some(truth) = truth else { continue };
            conclusive += 1;
            met += usize::from(truth);
            let at = format!(
                "kind {kind}: {:?} {motion:?} {start:?} {radius} {sweep}",
                problem.obstacles[0]
            );
            assert_eq!(judged.is_err(), truth, "{at}: {judged:?}");
            if !truth {
                let least = judge::curve_clearance_over_time(&problem, &curves, 1.0);
                assert!(
                    least <= sampled_least + 1e-9,
                    "{at}: {least} > {sampled_least}"
                );
            }
        }
        // Both verdicts are well represented (an arc sweeps less of the plane than a leg).
        assert!(
            met > 5_000 && met < 95_000,
            "kind {kind}: {met} of 10^5 meet"
        );
    }
}

/// Held still, an obstacle is decided by the certified search as by the exact static arc test,
/// and its least distance over time is the static one.
#[test]
fn arcs_among_obstacles_held_still_agree_with_the_static_judge() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let still = Trajectory::Velocity(DVec2::ZERO);
    for case in 0..20_000 {
        let obstacle = shape(case % 3, &mut rng);
        let (start, radius, sweep) = random_arc(&mut rng);
        let (problem, path, curves) = on_arc(start, radius, sweep, obstacle, Some(still.clone()));
        let Placed::Arc(arc) = curves[0].placed().next().unwrap() else {
            unreachable!("one turning piece")
        };
        let exact = judge::predicates::arc_distance(&problem.obstacles[0], &arc);
        let judged = judge::validate_curves_in_time(&problem, &path, &curves).is_err();
        // Within a hair of touching (where the search's resolution in time leaves it a few
        // 1e-12 of the radius), either verdict is right.
        if exact > 1e-9 || exact == 0.0 {
            assert_eq!(judged, exact == 0.0, "case {case}: {exact}");
        }
        let least = judge::curve_clearance_over_time(&problem, &curves, 1.0);
        // Never above the truth, and below it by at most twice the resolution, 2e-7 here.
        assert!(
            least <= exact + 1e-12 && least >= exact - 4e-7,
            "case {case}: {least} vs {exact}"
        );
    }
}
