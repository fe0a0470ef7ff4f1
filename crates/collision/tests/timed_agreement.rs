//! The planners' check in time ([`TimedWorld::leg_free`]) against the judge's
//! (`judge::validate_timed`): two implementations that must agree on random legs among moving
//! circles, rectangles and polygons, 20 000 per kind.

use collision::TimedWorld;
use geometry::sampling::uniform;
use geometry::seed::trial_rng;
use geometry::{Aabb, DVec2, Obstacle, Pose, Trajectory};
use scenario::generate::random_obstacle;
use scenario::{Problem, Timing};

fn motion(rng: &mut geometry::ChaCha8Rng) -> Trajectory {
    let mut v = || DVec2::new(uniform(rng, -2.0, 2.0), uniform(rng, -2.0, 2.0));
    if v().x > 0.0 {
        return Trajectory::Velocity(v());
    }
    let mut knots = vec![(0.5, v())];
    for k in 1..4 {
        let (t, offset) = knots[k - 1];
        knots.push((t + 1.1, offset + v()));
    }
    Trajectory::Knots(knots)
}

#[test]
fn the_planners_check_in_time_agrees_with_the_judges() {
    let bounds = Aabb::new(DVec2::splat(-50.0), DVec2::splat(50.0));
    let mut rng = trial_rng(20261222);
    let mut counts = [[0usize; 2]; 3];
    for case in 0..60_000 {
        let kind = case % 3;
        let obstacle = loop {
            let o = random_obstacle(
                &mut rng,
                &Aabb::new(DVec2::splat(-3.0), DVec2::splat(3.0)),
                2.0,
            );
            let wanted = matches!(
                (&o, kind),
                (Obstacle::Circle(_), 0) | (Obstacle::Rect(_), 1) | (Obstacle::Polygon(_), 2)
            );
            if wanted {
                break o;
            }
        };
        let motion = motion(&mut rng);
        let mut point = || DVec2::new(uniform(&mut rng, -5.0, 5.0), uniform(&mut rng, -5.0, 5.0));
        let (a, b) = (point(), point());
        let t1 = uniform(&mut rng, 0.1, 5.0);
        let planners = TimedWorld::new(
            bounds,
            std::slice::from_ref(&obstacle),
            &[(0, motion.clone())],
        );
        let ours = planners.leg_free((a, 0.0), (b, t1));
        let problem = Problem {
            bounds,
            obstacles: vec![obstacle],
            start: Pose::point(a),
            goal: Pose::point(b),
            goal_tolerance: 1e-9,
            turning_radius: None,
            timing: Some(Timing {
                speed: f64::INFINITY,
                motions: vec![(0, motion)],
            }),
        };
        let path = [Pose::point(a), Pose::point(b)];
        let theirs = judge::validate_timed(&problem, &path, &[0.0, t1]).is_ok();
        assert_eq!(
            ours, theirs,
            "case {case}: {:?} from {a} to {b} by {t1}",
            problem.obstacles[0]
        );
        counts[kind][usize::from(ours)] += 1;
    }
    // Both verdicts are common for every kind.
    for (kind, [met, free]) in counts.iter().enumerate() {
        assert!(
            *met > 2000 && *free > 2000,
            "kind {kind}: {met} meet, {free} free"
        );
    }
}
