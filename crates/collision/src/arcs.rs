//! The planners' exact tests of a circular arc: whether it spans a direction, its distance to a
//! point, whether it meets a segment or a box, and the box that screens it.
//!
//! Design choice: like the segment tests in [`crate::segments`], every test is analytic (the
//! closest point of a circle, the roots of a quadratic), never a sampling of points along the
//! arc, and treats sets as closed. Whether a point of the arc's circle lies on the arc is decided
//! by its angle from the start, with a tolerance of `geometry::arc::ANGLE_SLACK` radians on the
//! generous side, and every test also tries the two end points directly. Rounding can therefore
//! only make an arc seem to touch a little more than it does, never less: a planner may lose a
//! path that grazes an obstacle by 1e-12, but never accepts one that crosses it. They live here,
//! not in `geometry`, so the judge (which has its own) cannot call them.

use geometry::Aabb;
use geometry::arc::Arc;
use glam::DVec2;

/// Relative tolerance of the root finding in [`ArcTests::meets_segment`].
const SLACK: f64 = 1e-12;

/// The exact tests of an arc the planners' collision checks use.
pub trait ArcTests {
    /// Whether the direction from the centre toward `p` falls within the sweep (to within
    /// `geometry::arc::ANGLE_SLACK`); `p` need not lie on the circle. The centre itself is in
    /// every direction.
    fn spans(&self, p: DVec2) -> bool;

    /// Distance from `p` to the nearest point of the arc.
    fn distance_to_point(&self, p: DVec2) -> f64;

    /// Whether the arc shares a point with the closed segment `a b`.
    fn meets_segment(&self, a: DVec2, b: DVec2) -> bool;
}

impl ArcTests for Arc {
    fn spans(&self, p: DVec2) -> bool {
        let v = p - self.center;
        v == DVec2::ZERO || self.sweeps_over(geometry::trig::atan2(v.y, v.x))
    }

    fn distance_to_point(&self, p: DVec2) -> f64 {
        if self.spans(p) {
            ((p - self.center).length() - self.radius).abs()
        } else {
            (p - self.start()).length().min((p - self.end()).length())
        }
    }

    fn meets_segment(&self, a: DVec2, b: DVec2) -> bool {
        let r2 = self.radius * self.radius;
        let e = b - a;
        let f = a - self.center;
        let (aa, half_b, c) = (e.length_squared(), f.dot(e), f.length_squared() - r2);
        if aa == 0.0 {
            // The segment is a point: on the arc when at the radius in a spanned direction.
            return c.abs() <= r2 * SLACK && self.spans(a);
        }
        // |f + u e|² = r² for u in [0, 1]: aa u² + 2 half_b u + c = 0. A tangent line's
        // discriminant is zero, so rounding below zero by a relative hair still counts, and so do
        // roots a hair outside [0, 1]: an end point on the circle.
        let disc = half_b * half_b - aa * c;
        if disc < -SLACK * (half_b * half_b + (aa * c).abs()) {
            return false;
        }
        let root = disc.max(0.0).sqrt();
        [(-half_b - root) / aa, (-half_b + root) / aa]
            .into_iter()
            .filter(|u| (-SLACK..=1.0 + SLACK).contains(u))
            .any(|u| self.spans(a + e * u.clamp(0.0, 1.0)))
    }
}

/// Whether the arc meets the closed box: an end inside it, or the arc crossing an edge.
pub(crate) fn rect_meets_arc(r: &Aabb, arc: &Arc) -> bool {
    let [a, b, c, d] = r.corners();
    reach_of(arc).overlaps(r)
        && (r.contains(arc.start())
            || r.contains(arc.end())
            || [(a, b), (b, c), (c, d), (d, a)]
                .into_iter()
                .any(|(p, q)| arc.meets_segment(p, q)))
}

/// The arc's box grown by a rounding margin, for screening obstacles before the exact tests.
///
/// The box comes from the arc's end points, which the sine and cosine put a few ulps off the
/// ideal arc; an arc that touches an obstacle at its very end could then miss it by its box
/// alone (found by the judge-agreement test: an end at (4, 6 + 5e-16) on a box whose top is
/// y = 6). The margin keeps the screen on the side of "maybe touching"; the exact tests decide.
pub fn reach_of(arc: &Arc) -> Aabb {
    let b = arc.bbox();
    let margin = 1e-9 * (arc.radius + arc.center.abs().max_element());
    Aabb::new(b.min - margin, b.max + margin)
}

#[cfg(test)]
mod tests {
    use std::f64::consts::{PI, TAU};

    use super::*;

    fn v(x: f64, y: f64) -> DVec2 {
        DVec2::new(x, y)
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
    fn spans_by_hand() {
        let arc = upper();
        assert!(arc.spans(v(0.0, 5.0)));
        assert!(!arc.spans(v(0.0, -5.0)));
        // The same half traversed clockwise from (-1, 0).
        let back = Arc {
            start_angle: PI,
            sweep: -PI,
            ..arc
        };
        assert!(back.spans(v(0.0, 5.0)) && !back.spans(v(0.0, -5.0)));
        // A start angle given outside [0, 2π).
        let shifted = Arc {
            start_angle: -3.0 * TAU,
            ..arc
        };
        assert!(shifted.spans(v(0.0, 5.0)) && !shifted.spans(v(0.0, -5.0)));
    }

    #[test]
    fn distances_by_hand() {
        let arc = upper();
        // Above: straight to the circle. Below: to the nearer end point.
        assert!((arc.distance_to_point(v(0.0, 3.0)) - 2.0).abs() < 1e-15);
        assert!((arc.distance_to_point(v(0.0, -1.0)) - 2f64.sqrt()).abs() < 1e-15);
        assert!((arc.distance_to_point(v(0.0, 0.0)) - 1.0).abs() < 1e-15);
    }

    #[test]
    fn segments_by_hand() {
        let arc = upper();
        // Crosses the top; tangent at the top; below the arc (meets only the lower half).
        assert!(arc.meets_segment(v(-2.0, 0.5), v(2.0, 0.5)));
        assert!(arc.meets_segment(v(-2.0, 1.0), v(2.0, 1.0)));
        assert!(!arc.meets_segment(v(-2.0, -0.5), v(2.0, -0.5)));
        // Inside the circle and short of it; ending exactly on the arc.
        assert!(!arc.meets_segment(v(-0.5, 0.1), v(0.5, 0.1)));
        assert!(arc.meets_segment(v(0.0, 0.0), v(0.0, 1.0)));
        // Through an end point, from below.
        assert!(arc.meets_segment(v(1.0, -1.0), v(1.0, 0.0)));
        // Just past it.
        assert!(!arc.meets_segment(v(1.0, -1.0), v(1.0, -1e-9)));
        // A point on the arc, and one off it.
        assert!(arc.meets_segment(v(0.0, 1.0), v(0.0, 1.0)));
        assert!(!arc.meets_segment(v(0.0, -1.0), v(0.0, -1.0)));
    }
}
