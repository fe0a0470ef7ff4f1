//! Shortcutting: shortening a found path by replacing stretches of it with one steering curve.
//!
//! Each attempt draws two poses of the path that are not neighbours (uniformly, two draws), joins
//! them with the same steering the path was built with (a segment for a polyline; for a curved
//! path, the Dubins curve of its radius, so the headings at the kept poses, and with them the
//! joins, stay as they were), and keeps the new curve when it is shorter than the stretch it
//! replaces and passes the exact collision test. A fixed number of attempts is the budget; the
//! generator makes it repeatable. The result never is longer than the input, and every curve it
//! adds is collision-free, so a valid path stays valid.

use rand_chacha::ChaCha8Rng;

use crate::outcome::Route;
use crate::steer::{Dubins, Steering, SteeringCurve, Straight};
use collision::World;
use geometry::Pose;
use geometry::curve::State;
use geometry::sampling::uniform;

/// `route` shortened by up to `attempts` random shortcuts.
pub fn shortcut(world: &World, route: &Route, rng: &mut ChaCha8Rng, attempts: u64) -> Route {
    let path = route.path.clone();
    match route.curves.first() {
        None => {
            let segments = path
                .windows(2)
                .map(|w| Straight.connect(State::of(w[0]), State::of(w[1])))
                .collect();
            let (path, _) = shortcut_with(&Straight, world, path, segments, rng, attempts);
            Route {
                path,
                curves: Vec::new(),
            }
        }
        Some(curve) => {
            let dubins = Dubins {
                radius: curve.radius(),
            };
            let (path, curves) =
                shortcut_with(&dubins, world, path, route.curves.clone(), rng, attempts);
            Route { path, curves }
        }
    }
}

/// The poses and curves (curve `i` joins pose `i` to pose `i + 1`) after the shortcuts.
fn shortcut_with<S: Steering>(
    steering: &S,
    world: &World,
    mut poses: Vec<Pose>,
    mut curves: Vec<S::Curve>,
    rng: &mut ChaCha8Rng,
    attempts: u64,
) -> (Vec<Pose>, Vec<S::Curve>) {
    let mut states: Vec<State> = poses.iter().map(|p| State::of(*p)).collect();
    for _ in 0..attempts {
        let n = states.len();
        if n < 3 {
            break;
        }
        let i = index(rng, n - 2);
        let j = i + 2 + index(rng, n - i - 2);
        let shortcut = steering.connect(states[i], states[j]);
        let replaced: f64 = curves[i..j].iter().map(S::Curve::length).sum();
        if shortcut.length() < replaced && shortcut.is_free(world) {
            states.drain(i + 1..j);
            poses.drain(i + 1..j);
            curves.splice(i..j, [shortcut]);
        }
    }
    (poses, curves)
}

/// A uniform index in `0..n` (`n` ≥ 1): one draw.
fn index(rng: &mut ChaCha8Rng, n: usize) -> usize {
    (uniform(rng, 0.0, n as f64) as usize).min(n - 1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use geometry::Aabb;
    use geometry::Obstacle;
    use geometry::seed::trial_rng;
    use glam::DVec2;

    fn zigzag() -> Route {
        let path = [
            (0.0, 0.0),
            (1.0, 3.0),
            (2.0, 0.0),
            (3.0, 3.0),
            (4.0, 0.0),
            (9.0, 9.0),
        ]
        .map(|(x, y)| Pose::point(DVec2::new(x, y)))
        .to_vec();
        Route {
            path,
            curves: Vec::new(),
        }
    }

    #[test]
    fn an_empty_world_collapses_to_the_straight_line() {
        let world = World::new(Aabb::new(DVec2::ZERO, DVec2::splat(10.0)), vec![]);
        let out = shortcut(&world, &zigzag(), &mut trial_rng(1), 200);
        assert_eq!(out.path.len(), 2);
        assert_eq!(out.path[0], zigzag().path[0]);
        assert_eq!(out.path[1], *zigzag().path.last().unwrap());
        assert!((out.length() - 9.0 * 2f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn obstacles_keep_their_detour() {
        // A disk in the middle of the straight line from (0, 0) to (9, 9) must stay avoided.
        let world = World::new(
            Aabb::new(DVec2::ZERO, DVec2::splat(10.0)),
            vec![Obstacle::circle(DVec2::new(6.0, 6.0), 1.0)],
        );
        let input = zigzag();
        let out = shortcut(&world, &input, &mut trial_rng(1), 200);
        assert!(out.length() < input.length());
        assert!(out.path.len() > 2);
        for w in out.path.windows(2) {
            assert!(world.segment_free(w[0].position, w[1].position));
        }
        // Seeded: the same generator state gives the same result.
        assert_eq!(out, shortcut(&world, &input, &mut trial_rng(1), 200));
    }
}
