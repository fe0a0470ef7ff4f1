//! Random draws shared by planners, each in a fixed, documented order of generator calls so that
//! a planner reimplemented from its description draws the same numbers.
//!
//! Design choice: a uniform real in `[lo, hi)` is `lo + (hi − lo) · u` with `u` the generator's
//! 53-bit uniform in `[0, 1)`, the same affine form as Python's `random.uniform`, which the
//! paper's original code uses.

use glam::DVec2;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

use crate::primitives::Aabb;

/// A uniform real in `[lo, hi)`: one draw.
#[inline]
pub fn uniform(rng: &mut ChaCha8Rng, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * rng.random::<f64>()
}

/// A uniform point in the box: two draws, x first, then y.
#[inline]
pub fn uniform_point(rng: &mut ChaCha8Rng, bounds: &Aabb) -> DVec2 {
    let x = uniform(rng, bounds.min.x, bounds.max.x);
    let y = uniform(rng, bounds.min.y, bounds.max.y);
    DVec2::new(x, y)
}

/// `true` with probability `p`: one draw, `u < p`.
#[inline]
pub fn chance(rng: &mut ChaCha8Rng, p: f64) -> bool {
    rng.random::<f64>() < p
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn draws_stay_in_range_and_follow_the_documented_order() {
        let bounds = Aabb::new(DVec2::new(-1.0, 10.0), DVec2::new(1.0, 20.0));
        let mut a = ChaCha8Rng::seed_from_u64(3);
        let mut b = ChaCha8Rng::seed_from_u64(3);
        for _ in 0..1000 {
            let p = uniform_point(&mut a, &bounds);
            assert!(bounds.contains(p));
            let x = -1.0 + 2.0 * b.random::<f64>();
            let y = 10.0 + 10.0 * b.random::<f64>();
            assert_eq!(p, DVec2::new(x, y));
        }
    }

    #[test]
    fn chance_frequency() {
        // 10 000 draws at p = 0.1: sd of the count is 30, so ±150 is a 5-sigma bound.
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let hits = (0..10_000).filter(|_| chance(&mut rng, 0.1)).count();
        assert!((850..=1150).contains(&hits), "{hits}");
    }
}
