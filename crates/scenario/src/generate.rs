//! Random scenarios from a seed: obstacle fields of circles, rectangles and simple polygons, for
//! property tests, scaling benchmarks and users who want more maps than the paper's one.
//!
//! Design choice: everything is drawn from one `ChaCha8Rng`, so a map is named by its parameters
//! and a seed. Polygons are star-shaped around a centre with every angular gap below π, which
//! makes them simple by construction (often non-convex), so no rejection loop is needed.

use glam::DVec2;
use rand_chacha::ChaCha8Rng;

use geometry::sampling::{uniform, uniform_point};
use geometry::{Aabb, Obstacle, Polygon, Pose};

use crate::file::Problem;

/// A star-shaped simple polygon of `vertices` (at least 3) points around `center`, each at a
/// distance in `[radius / 3, radius]`.
pub fn star_polygon(rng: &mut ChaCha8Rng, center: DVec2, radius: f64, vertices: usize) -> Polygon {
    let n = vertices.max(3);
    // Angular shares in [0.6, 1): the largest gap is below 1 / (1 + 0.6 · 2) of a turn < π.
    let shares: Vec<f64> = (0..n).map(|_| uniform(rng, 0.6, 1.0)).collect();
    let total: f64 = shares.iter().sum();
    let mut angle = uniform(rng, 0.0, std::f64::consts::TAU);
    let points = shares
        .iter()
        .map(|share| {
            angle += share / total * std::f64::consts::TAU;
            center + uniform(rng, radius / 3.0, radius) * DVec2::from_angle(angle)
        })
        .collect();
    Polygon::new(points).expect("a star polygon with gaps below π is simple")
}

/// What kind of random map to draw.
#[derive(Clone, Debug, PartialEq)]
pub struct MapSpec {
    /// The map's bounds.
    pub bounds: Aabb,
    /// Obstacles to draw (fewer remain if some cover the start or goal).
    pub obstacles: usize,
    /// Largest obstacle radius (half-width for rectangles).
    pub max_size: f64,
    /// Goal tolerance of the problem.
    pub goal_tolerance: f64,
}

/// One random obstacle of any kind with size up to `max_size`, centred in `bounds`.
pub fn random_obstacle(rng: &mut ChaCha8Rng, bounds: &Aabb, max_size: f64) -> Obstacle {
    let center = uniform_point(rng, bounds);
    let size = uniform(rng, max_size * 0.1, max_size);
    match (uniform(rng, 0.0, 3.0)) as u32 {
        0 => Obstacle::circle(center, size),
        1 => {
            let half = DVec2::new(size, uniform(rng, max_size * 0.1, max_size));
            Obstacle::rect(center - half, center + half)
        }
        _ => {
            let vertices = 3 + uniform(rng, 0.0, 6.0) as usize;
            Obstacle::Polygon(star_polygon(rng, center, size, vertices))
        }
    }
}

/// A random problem: obstacles, then a start and a goal uniform in the bounds; obstacles covering
/// the start or the goal are dropped, so the problem is always valid (though not always
/// solvable).
pub fn random_problem(rng: &mut ChaCha8Rng, spec: &MapSpec) -> Problem {
    let mut obstacles: Vec<Obstacle> = (0..spec.obstacles)
        .map(|_| random_obstacle(rng, &spec.bounds, spec.max_size))
        .collect();
    let start = uniform_point(rng, &spec.bounds);
    let goal = uniform_point(rng, &spec.bounds);
    obstacles.retain(|o| !o.contains(start) && !o.contains(goal));
    Problem {
        bounds: spec.bounds,
        obstacles,
        start: Pose::point(start),
        goal: Pose::point(goal),
        goal_tolerance: spec.goal_tolerance,
        turning_radius: None,
        timing: None,
    }
}

/// A forest of `count` equal circles, centres uniform in `bounds`, whose total area is `coverage`
/// of the bounds' (overlaps make the covered fraction a little smaller), so forests of different
/// counts have about the same free space. Circles that would cover `keep_free` points are left
/// out.
pub fn circle_forest(
    rng: &mut ChaCha8Rng,
    bounds: &Aabb,
    count: usize,
    coverage: f64,
    keep_free: &[DVec2],
) -> Vec<Obstacle> {
    let size = bounds.size();
    let radius = (coverage * size.x * size.y / (count.max(1) as f64 * std::f64::consts::PI)).sqrt();
    (0..count)
        .map(|_| Obstacle::circle(uniform_point(rng, bounds), radius))
        .filter(|o| !keep_free.iter().any(|&p| o.contains(p)))
        .collect()
}

/// The scaling benchmarks' problem: the square [0, 100]², start (5, 5), goal (95, 95) with
/// tolerance 0.5, and a [`circle_forest`] of `count` circles covering 10 % of it.
pub fn forest_problem(rng: &mut ChaCha8Rng, count: usize) -> Problem {
    let bounds = Aabb::new(DVec2::ZERO, DVec2::splat(100.0));
    let (start, goal) = (DVec2::splat(5.0), DVec2::splat(95.0));
    Problem {
        bounds,
        obstacles: circle_forest(rng, &bounds, count, 0.1, &[start, goal]),
        start: Pose::point(start),
        goal: Pose::point(goal),
        goal_tolerance: 0.5,
        turning_radius: None,
        timing: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use geometry::seed::trial_rng;

    /// Whether `p` is in the bounds and outside every obstacle.
    fn free(problem: &Problem, p: DVec2) -> bool {
        problem.bounds.contains(p) && !problem.obstacles.iter().any(|o| o.contains(p))
    }

    #[test]
    fn forests_cover_about_the_asked_fraction() {
        for count in [10, 1000] {
            let p = forest_problem(&mut trial_rng(count as u64), count);
            let covered: f64 = p
                .obstacles
                .iter()
                .map(|o| match o {
                    Obstacle::Circle(c) => std::f64::consts::PI * c.radius * c.radius,
                    _ => unreachable!("forests are circles"),
                })
                .sum();
            // Nominal 10 % of 10 000, less the few circles dropped near start and goal.
            assert!(
                (800.0..=1000.0 + 1e-9).contains(&covered),
                "{count}: {covered}"
            );
            assert!(free(&p, p.start.position) && free(&p, p.goal.position));
        }
    }

    #[test]
    fn problems_are_valid_and_reproducible() {
        let spec = MapSpec {
            bounds: Aabb::new(DVec2::ZERO, DVec2::splat(10.0)),
            obstacles: 12,
            max_size: 1.5,
            goal_tolerance: 0.1,
        };
        for seed in 0..200 {
            let p = random_problem(&mut trial_rng(seed), &spec);
            assert!(free(&p, p.start.position) && free(&p, p.goal.position));
            assert_eq!(p, random_problem(&mut trial_rng(seed), &spec));
        }
    }
}
