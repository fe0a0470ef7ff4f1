//! Informed sampling (Gammell, Srinivasa and Barfoot 2014): once a solution of cost c exists,
//! only points x with |x − start| + |x − goal| ≤ c can lie on a shorter path, so samples are
//! drawn uniformly from that ellipse (the prolate hyperspheroid of the plane) intersected with
//! the bounds, instead of from the whole map.
//!
//! Design choice: the ellipse is sampled directly, as the paper does: a uniform point of the
//! unit disk, scaled by the semi-axes (c / 2 along the start-goal line, √(c² − c_min²) / 2
//! across it, c_min = |goal − start|), rotated onto the start-goal line and moved to its middle.
//! Where the ellipse is larger than the bounds, uniform points of the bounds are drawn instead
//! and kept inside the ellipse; either way the result is uniform over the intersection, by
//! rejection from the smaller of the two. The straight-line bound holds for a Dubins car too,
//! whose paths are never shorter than the segments between their points.

use std::f64::consts::PI;

use planner_core::sampling::{uniform, uniform_point};
use planner_core::{Aabb, ChaCha8Rng, DVec2};

/// The informed set of paths from `start` to `goal` no longer than `cost`: an ellipse.
#[derive(Clone, Copy, Debug)]
pub struct Ellipse {
    centre: DVec2,
    /// Unit vector from start to goal (x when they coincide).
    axis: DVec2,
    semi_major: f64,
    semi_minor: f64,
    start: DVec2,
    goal: DVec2,
    cost: f64,
}

impl Ellipse {
    /// The points through which a path from `start` to `goal` can be at most `cost` long.
    pub fn new(start: DVec2, goal: DVec2, cost: f64) -> Self {
        let c_min = start.distance(goal);
        let cost = cost.max(c_min);
        Self {
            centre: (start + goal) / 2.0,
            axis: (goal - start).try_normalize().unwrap_or(DVec2::X),
            semi_major: cost / 2.0,
            semi_minor: (cost * cost - c_min * c_min).max(0.0).sqrt() / 2.0,
            start,
            goal,
            cost,
        }
    }

    /// Whether `p` lies in the ellipse.
    pub fn contains(&self, p: DVec2) -> bool {
        p.distance(self.start) + p.distance(self.goal) <= self.cost
    }

    /// Its area, π a b.
    pub fn area(&self) -> f64 {
        PI * self.semi_major * self.semi_minor
    }

    /// A uniform point of the ellipse: a uniform point of the unit disk (radius √u, then an
    /// angle), scaled, rotated and moved.
    fn draw(&self, rng: &mut ChaCha8Rng) -> DVec2 {
        let r = uniform(rng, 0.0, 1.0).sqrt();
        let angle = uniform(rng, 0.0, 2.0 * PI);
        let (x, y) = (
            r * angle.cos() * self.semi_major,
            r * angle.sin() * self.semi_minor,
        );
        self.centre + self.axis * x + self.axis.perp() * y
    }

    /// A uniform point of the ellipse within `bounds`, by rejection from the smaller of the two.
    /// The caller's solution lies in both, so the intersection is not empty; the draws end with
    /// probability 1, in about (smaller area / intersection area) tries.
    pub fn sample(&self, rng: &mut ChaCha8Rng, bounds: &Aabb) -> DVec2 {
        let size = bounds.size();
        loop {
            if self.area() < size.x * size.y {
                let p = self.draw(rng);
                if bounds.contains(p) {
                    return p;
                }
            } else {
                let p = uniform_point(rng, bounds);
                if self.contains(p) {
                    return p;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use planner_core::seed::trial_rng;

    /// Every sample lies in the ellipse by its closed form (|x − s| + |x − g| ≤ c) and in the
    /// bounds; and they are uniform: the share inside the ellipse of half the semi-axes (a
    /// quarter of the area) is 1/4 within 4.5 standard errors of 10⁴ draws (√(3/16 / 10⁴) =
    /// 0.0043, so a failure by chance has probability below 10⁻⁵), and the share ahead of the
    /// centre along the axis 1/2 likewise.
    #[test]
    fn samples_fill_the_ellipse_uniformly() {
        let (start, goal) = (DVec2::new(1.0, 2.0), DVec2::new(7.0, 5.0));
        let c_min = start.distance(goal);
        let big = Aabb::new(DVec2::splat(-50.0), DVec2::splat(50.0));
        for (cost, bounds) in [(1.2 * c_min, big), (3.0 * c_min, big)] {
            let e = Ellipse::new(start, goal, cost);
            let inner = Ellipse {
                semi_major: e.semi_major / 2.0,
                semi_minor: e.semi_minor / 2.0,
                ..e
            };
            let mut rng = trial_rng(4);
            let n = 10_000;
            let (mut in_inner, mut ahead) = (0, 0);
            for _ in 0..n {
                let p = e.sample(&mut rng, &bounds);
                assert!(e.contains(p) || (p.distance(start) + p.distance(goal) - cost) < 1e-9);
                assert!(bounds.contains(p));
                let local = p - e.centre;
                let (x, y) = (local.dot(e.axis), local.dot(e.axis.perp()));
                let q = (x / inner.semi_major).powi(2) + (y / inner.semi_minor).powi(2);
                in_inner += usize::from(q <= 1.0);
                ahead += usize::from(x > 0.0);
            }
            let share = |k: usize| k as f64 / n as f64;
            assert!(
                (share(in_inner) - 0.25).abs() < 4.5 * 0.0043,
                "{}",
                share(in_inner)
            );
            assert!((share(ahead) - 0.5).abs() < 4.5 * 0.005, "{}", share(ahead));
        }
    }

    /// An ellipse larger than the map is sampled from the map: every sample in both.
    #[test]
    fn a_wide_ellipse_draws_from_the_bounds() {
        let bounds = Aabb::new(DVec2::ZERO, DVec2::splat(10.0));
        let (start, goal) = (DVec2::splat(1.0), DVec2::splat(9.0));
        let e = Ellipse::new(start, goal, 40.0);
        assert!(e.area() > 100.0);
        let mut rng = trial_rng(5);
        for _ in 0..1000 {
            let p = e.sample(&mut rng, &bounds);
            assert!(bounds.contains(p) && e.contains(p));
        }
    }
}
