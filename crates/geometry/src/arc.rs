//! Circular arcs: the curved pieces of a Dubins path, as data (centre, radius, start angle,
//! sweep), with their points, length and box.
//!
//! An arc is a centre, a radius, the angle (around the centre) where it starts and a signed sweep:
//! positive turns counter-clockwise (a left turn), negative clockwise. The planners' exact tests
//! of an arc against points and segments are `collision::arcs`'s, out of the judge's reach.
//!
//! Design choice: the box counts an axis extreme as swept with a tolerance of [`ANGLE_SLACK`]
//! radians on the generous side, so rounding can only make a box larger, never smaller.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use glam::DVec2;

use crate::primitives::Aabb;

/// Angular tolerance of the sweep: an angle within this of the arc counts as on it, radians.
pub const ANGLE_SLACK: f64 = 1e-12;

/// A circular arc.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arc {
    /// Centre of the circle.
    pub center: DVec2,
    /// Radius, positive.
    pub radius: f64,
    /// Angle of the start point around the centre, radians.
    pub start_angle: f64,
    /// Signed sweep, radians: positive counter-clockwise; at most a full turn in magnitude.
    pub sweep: f64,
}

impl Arc {
    /// The point at `angle` (radians) on the arc's circle.
    pub fn point_at_angle(&self, angle: f64) -> DVec2 {
        let (sin, cos) = crate::trig::sin_cos(angle);
        self.center + self.radius * DVec2::new(cos, sin)
    }

    /// The first point.
    pub fn start(&self) -> DVec2 {
        self.point_at_angle(self.start_angle)
    }

    /// The last point.
    pub fn end(&self) -> DVec2 {
        self.point_at_angle(self.start_angle + self.sweep)
    }

    /// Arc length.
    pub fn length(&self) -> f64 {
        self.radius * self.sweep.abs()
    }

    /// Whether the direction at `angle` (radians, any value) from the centre falls within the
    /// sweep, to within [`ANGLE_SLACK`].
    pub fn sweeps_over(&self, angle: f64) -> bool {
        if self.sweep.abs() >= TAU - ANGLE_SLACK {
            return true;
        }
        let from_start = if self.sweep >= 0.0 {
            angle - self.start_angle
        } else {
            self.start_angle - angle
        };
        let turned = from_start.rem_euclid(TAU);
        // Just short of a full turn is just past the start, seen from the other side.
        turned <= self.sweep.abs() + ANGLE_SLACK || turned >= TAU - ANGLE_SLACK
    }

    /// The smallest box holding the arc: its end points and every axis extreme it sweeps over.
    pub fn bbox(&self) -> Aabb {
        let ends = Aabb::around(&[self.start(), self.end()]);
        // The extremes are placed along the axes exactly (a cosine of 3π/2 rounds to -1.8e-16,
        // which would push a box past bounds that the arc only touches).
        [DVec2::X, DVec2::Y, DVec2::NEG_X, DVec2::NEG_Y]
            .into_iter()
            .enumerate()
            .filter(|&(k, _)| self.sweeps_over(k as f64 * FRAC_PI_2))
            .map(|(_, axis)| self.center + axis * self.radius)
            .fold(ends, |b, p| Aabb::new(b.min.min(p), b.max.max(p)))
    }
}

/// `angle` in `[0, 2π)`, with values within [`ANGLE_SLACK`] below 2π taken as 0: the rounding of
/// an exact full turn must not turn into a spurious loop.
#[inline]
pub fn wrap_angle(angle: f64) -> f64 {
    // Within two turns below or one above [0, 2π) the remainder is one or two steps, each what
    // `rem_euclid` does, bit for bit (its `fmod` step is exact there by Sterbenz's lemma); the
    // general `fmod` is kept for the rest.
    let wrapped = if angle.abs() < TAU {
        // The common case first: one comparison, then the sign.
        if angle < 0.0 { angle + TAU } else { angle }
    } else if (TAU..2.0 * TAU).contains(&angle) {
        angle - TAU
    } else if angle > -2.0 * TAU && angle < -TAU {
        (angle + TAU) + TAU
    } else {
        angle.rem_euclid(TAU)
    };
    if wrapped >= TAU - ANGLE_SLACK {
        0.0
    } else {
        wrapped
    }
}

/// `angle` in `(-π, π]`.
pub fn signed_angle(angle: f64) -> f64 {
    let wrapped = wrap_angle(angle);
    if wrapped > PI { wrapped - TAU } else { wrapped }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64) -> DVec2 {
        DVec2::new(x, y)
    }

    /// The fast paths of `wrap_angle` return exactly what the `rem_euclid` definition does, bit
    /// for bit, on the edges of each range and on a dense sweep across them.
    #[test]
    fn wrap_angle_fast_paths_equal_the_remainder() {
        let reference = |a: f64| {
            let w = a.rem_euclid(TAU);
            if w >= TAU - ANGLE_SLACK { 0.0 } else { w }
        };
        let ulp_below = |x: f64| f64::from_bits(x.to_bits() - 1);
        let mut angles = vec![
            0.0,
            -0.0,
            TAU,
            -TAU,
            2.0 * TAU,
            ulp_below(TAU),
            -ulp_below(TAU),
            ulp_below(2.0 * TAU),
            1e-300,
            -1e-300,
            PI,
            -PI,
            3.0 * PI,
        ];
        angles.extend((0..=60_000).map(|i| -3.0 * TAU + i as f64 * (6.0 * TAU / 60_000.0)));
        for a in angles {
            assert_eq!(wrap_angle(a).to_bits(), reference(a).to_bits(), "{a:e}");
        }
    }

    /// The upper half of the unit circle, counter-clockwise from (1, 0) to (-1, 0).
    fn upper() -> Arc {
        Arc {
            center: DVec2::ZERO,
            radius: 1.0,
            start_angle: 0.0,
            sweep: PI,
        }
    }

    #[test]
    fn ends_and_length() {
        let arc = upper();
        assert!((arc.start() - v(1.0, 0.0)).length() < 1e-15);
        assert!((arc.end() - v(-1.0, 0.0)).length() < 1e-15);
        assert_eq!(arc.length(), PI);
    }

    #[test]
    fn bbox_by_hand() {
        let arc = upper();
        let b = arc.bbox();
        assert!((b.min - v(-1.0, 0.0)).length() < 1e-15 && (b.max - v(1.0, 1.0)).length() < 1e-15);
        // A quarter arc from (0, 1) to (-1, 0) reaches no further than its ends.
        let quarter = Arc {
            start_angle: FRAC_PI_2,
            sweep: FRAC_PI_2,
            ..arc
        };
        let q = quarter.bbox();
        assert!((q.min - v(-1.0, 0.0)).length() < 1e-15 && (q.max - v(0.0, 1.0)).length() < 1e-15);
    }

    #[test]
    fn wrapping() {
        assert_eq!(wrap_angle(TAU), 0.0);
        assert_eq!(wrap_angle(TAU - 1e-15), 0.0);
        assert_eq!(wrap_angle(-FRAC_PI_2), 1.5 * PI);
        assert_eq!(signed_angle(1.5 * PI), -FRAC_PI_2);
        assert_eq!(signed_angle(PI), PI);
    }
}
