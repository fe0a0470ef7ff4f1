//! The planners' exact segment tests: whether two closed segments share a point, and whether a
//! segment meets a closed box.
//!
//! Design choice: every test is a small pure function over closed sets, evaluated analytically
//! (orientation signs, slab clipping), never by sampling points along a segment, with a box
//! rejection first since most pairs a planner asks about are far apart. Touching counts as
//! intersecting: a segment that ends on a boundary or runs tangent to it meets the set. The
//! arithmetic is ordinary `f64`, so "exact" means exact up to rounding of the inputs' own
//! operations. They live here, not in `geometry`, so the judge (which has its own) cannot call
//! them.

use geometry::Aabb;
use glam::DVec2;

/// Twice the signed area of triangle `(a, b, c)`: positive when `c` lies left of `a → b`,
/// negative when right, zero when the three points are collinear.
fn orient(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    (b - a).perp_dot(c - a)
}

/// Whether `p`, known to be collinear with `a` and `b`, lies within the closed segment's box.
fn within_segment_box(a: DVec2, b: DVec2, p: DVec2) -> bool {
    p.x >= a.x.min(b.x) && p.x <= a.x.max(b.x) && p.y >= a.y.min(b.y) && p.y <= a.y.max(b.y)
}

/// Whether the closed segments `p1 p2` and `q1 q2` share a point.
///
/// Proper crossings, an endpoint on the other segment, collinear overlap and zero-length
/// segments are all handled.
pub fn segments_intersect(p1: DVec2, p2: DVec2, q1: DVec2, q2: DVec2) -> bool {
    // Most pairs a planner asks about are far apart: their boxes settle it before any sign.
    if p1.x.max(p2.x) < q1.x.min(q2.x)
        || q1.x.max(q2.x) < p1.x.min(p2.x)
        || p1.y.max(p2.y) < q1.y.min(q2.y)
        || q1.y.max(q2.y) < p1.y.min(p2.y)
    {
        return false;
    }
    let d1 = orient(q1, q2, p1);
    let d2 = orient(q1, q2, p2);
    let d3 = orient(p1, p2, q1);
    let d4 = orient(p1, p2, q2);
    let opposite = |u: f64, v: f64| (u > 0.0 && v < 0.0) || (u < 0.0 && v > 0.0);
    if opposite(d1, d2) && opposite(d3, d4) {
        return true;
    }
    (d1 == 0.0 && within_segment_box(q1, q2, p1))
        || (d2 == 0.0 && within_segment_box(q1, q2, p2))
        || (d3 == 0.0 && within_segment_box(p1, p2, q1))
        || (d4 == 0.0 && within_segment_box(p1, p2, q2))
}

/// Whether the closed segment `a b` meets the closed box, by Liang–Barsky slab clipping.
pub fn segment_intersects_aabb(a: DVec2, b: DVec2, bx: &Aabb) -> bool {
    let d = b - a;
    let mut t_enter: f64 = 0.0;
    let mut t_exit: f64 = 1.0;
    for (start, delta, lo, hi) in [
        (a.x, d.x, bx.min.x, bx.max.x),
        (a.y, d.y, bx.min.y, bx.max.y),
    ] {
        if delta == 0.0 {
            if start < lo || start > hi {
                return false;
            }
            continue;
        }
        let (mut t0, mut t1) = ((lo - start) / delta, (hi - start) / delta);
        if t0 > t1 {
            std::mem::swap(&mut t0, &mut t1);
        }
        t_enter = t_enter.max(t0);
        t_exit = t_exit.min(t1);
        if t_enter > t_exit {
            return false;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64) -> DVec2 {
        DVec2::new(x, y)
    }

    #[test]
    fn orientation_signs() {
        assert!(orient(v(0.0, 0.0), v(1.0, 0.0), v(0.0, 1.0)) > 0.0);
        assert!(orient(v(0.0, 0.0), v(1.0, 0.0), v(0.0, -1.0)) < 0.0);
        assert_eq!(orient(v(0.0, 0.0), v(1.0, 1.0), v(3.0, 3.0)), 0.0);
    }

    #[test]
    fn crossing_segments_intersect() {
        assert!(segments_intersect(
            v(0.0, 0.0),
            v(2.0, 2.0),
            v(0.0, 2.0),
            v(2.0, 0.0)
        ));
    }

    #[test]
    fn parallel_disjoint_segments_do_not_intersect() {
        assert!(!segments_intersect(
            v(0.0, 0.0),
            v(2.0, 0.0),
            v(0.0, 1.0),
            v(2.0, 1.0)
        ));
    }

    #[test]
    fn endpoint_touching_counts() {
        // T-junction: the end of one segment lies in the middle of the other.
        assert!(segments_intersect(
            v(1.0, 0.0),
            v(1.0, 1.0),
            v(0.0, 1.0),
            v(2.0, 1.0)
        ));
        // Shared endpoint.
        assert!(segments_intersect(
            v(0.0, 0.0),
            v(1.0, 1.0),
            v(1.0, 1.0),
            v(2.0, 0.0)
        ));
    }

    #[test]
    fn collinear_overlap_and_gap() {
        assert!(segments_intersect(
            v(0.0, 0.0),
            v(2.0, 0.0),
            v(1.0, 0.0),
            v(3.0, 0.0)
        ));
        assert!(segments_intersect(
            v(0.0, 0.0),
            v(1.0, 0.0),
            v(1.0, 0.0),
            v(3.0, 0.0)
        ));
        assert!(!segments_intersect(
            v(0.0, 0.0),
            v(1.0, 0.0),
            v(1.5, 0.0),
            v(3.0, 0.0)
        ));
    }

    #[test]
    fn zero_length_segments() {
        // A point on a segment, off it, and two coincident points.
        assert!(segments_intersect(
            v(1.0, 0.0),
            v(1.0, 0.0),
            v(0.0, 0.0),
            v(2.0, 0.0)
        ));
        assert!(!segments_intersect(
            v(1.0, 0.5),
            v(1.0, 0.5),
            v(0.0, 0.0),
            v(2.0, 0.0)
        ));
        assert!(segments_intersect(
            v(1.0, 1.0),
            v(1.0, 1.0),
            v(1.0, 1.0),
            v(1.0, 1.0)
        ));
        assert!(!segments_intersect(
            v(1.0, 1.0),
            v(1.0, 1.0),
            v(1.0, 2.0),
            v(1.0, 2.0)
        ));
    }

    #[test]
    fn aabb_clipping() {
        let bx = Aabb::new(v(0.0, 0.0), v(1.0, 1.0));
        assert!(segment_intersects_aabb(v(-1.0, 0.5), v(2.0, 0.5), &bx)); // through
        assert!(segment_intersects_aabb(v(-1.0, 0.5), v(0.0, 0.5), &bx)); // ends on the edge
        assert!(segment_intersects_aabb(v(-1.0, 1.0), v(2.0, 1.0), &bx)); // along the top edge
        assert!(segment_intersects_aabb(v(-1.0, 0.0), v(1.0, 2.0), &bx)); // grazes corner (0,1)
        assert!(!segment_intersects_aabb(v(-1.0, 0.5), v(-0.1, 0.5), &bx)); // stops short
        assert!(!segment_intersects_aabb(v(-1.0, 1.5), v(2.0, 1.5), &bx)); // passes above
        assert!(segment_intersects_aabb(v(0.5, 0.5), v(0.5, 0.5), &bx)); // a point inside
        assert!(!segment_intersects_aabb(v(1.5, 0.5), v(1.5, 0.5), &bx)); // a point outside
        assert!(segment_intersects_aabb(v(0.0, 2.0), v(2.0, 0.0), &bx)); // touches corner (1,1)
    }
}
