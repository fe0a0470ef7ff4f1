//! The planners' exact obstacle predicates: whether a segment or an arc meets an obstacle, and
//! a batched disk test for many circles at once.
//!
//! Every obstacle is a closed set: a segment that touches the boundary at a single point meets
//! it. Each predicate is analytic; none samples points along a segment. These are the fast paths
//! behind [`crate::World`]; the judge decides the same questions with plain predicates of its own,
//! and tests hold the two against each other.

use geometry::arc::Arc;

use crate::arcs::{ArcTests, reach_of, rect_meets_arc};
use crate::segments::{segment_intersects_aabb, segments_intersect};
use geometry::shape::{Circle, Obstacle, Polygon};
use glam::{DVec2, Vec4};

/// The exact collision tests of an obstacle.
pub trait Intersects {
    /// Whether the closed segment `a b` shares at least one point with the obstacle.
    fn intersects_segment(&self, a: DVec2, b: DVec2) -> bool;

    /// Whether the arc shares at least one point with the obstacle: for a disk, whether the
    /// arc comes within its radius of the centre; for a box or polygon, whether an end of the arc
    /// lies inside it or the arc meets one of its edges.
    fn intersects_arc(&self, arc: &Arc) -> bool;
}

impl Intersects for Obstacle {
    #[inline]
    fn intersects_segment(&self, a: DVec2, b: DVec2) -> bool {
        match self {
            Self::Circle(c) => circle_meets_segment(c, a, b),
            Self::Rect(r) => segment_intersects_aabb(a, b, r),
            Self::Polygon(poly) => polygon_meets_segment(poly, a, b),
            Self::Grid(g) => crate::grid::meets_segment(g, a, b),
        }
    }

    fn intersects_arc(&self, arc: &Arc) -> bool {
        match self {
            Self::Circle(c) => {
                // A disk farther from the arc's whole circle than its radius (by more than
                // rounding) is clear of the arc too; the early answer skips the angles.
                let apart = (c.center - arc.center).length();
                let ring = (apart - arc.radius).abs();
                ring - c.radius <= 1e-9 * (c.radius + arc.radius + apart)
                    && arc.distance_to_point(c.center) <= c.radius
            }
            Self::Rect(r) => rect_meets_arc(r, arc),
            Self::Polygon(poly) => {
                reach_of(arc).overlaps(poly.bbox())
                    && (self.contains(arc.start())
                        || self.contains(arc.end())
                        || poly.edges().any(|(p, q)| arc.meets_segment(p, q)))
            }
            Self::Grid(g) => crate::grid::meets_arc(g, arc),
        }
    }
}

/// Whether the closed disk meets the closed segment `a b`, without division or square root:
/// with `f = c − a`, `d = b − a` and `t = f · d`, the nearest point of the segment is `a` when
/// `t ≤ 0`, `b` when `t ≥ |d|²`, and otherwise the foot of the perpendicular, whose squared
/// distance times `|d|²` is `(f × d)²` (Lagrange's identity).
#[inline]
fn circle_meets_segment(c: &Circle, a: DVec2, b: DVec2) -> bool {
    // Cheap rejection: the disk's box misses the segment's box.
    let (lo, hi) = (a.min(b), a.max(b));
    if c.center.x + c.radius < lo.x
        || c.center.x - c.radius > hi.x
        || c.center.y + c.radius < lo.y
        || c.center.y - c.radius > hi.y
    {
        return false;
    }
    let r2 = c.radius * c.radius;
    let (f, d) = (c.center - a, b - a);
    let t = f.dot(d);
    if t <= 0.0 {
        return f.length_squared() <= r2;
    }
    let dd = d.length_squared();
    if t >= dd {
        return (c.center - b).length_squared() <= r2;
    }
    let cross = f.perp_dot(d);
    cross * cross <= r2 * dd
}

/// Disks screened by their boxes, for testing one segment against many at once.
///
/// Design choice: a short segment's box meets few of the disks' boxes (on forest-12, about one
/// disk in thirty), so [`CircleBatch::meets_segment`] compares the boxes first, four disks per
/// 128-bit vector in `f32`, and runs the exact [`circle_meets_segment`] only on the disks whose
/// boxes it cannot rule out. The screen is exact without an error bound: each box bound is the
/// very `f64` that the exact test's own box rejection compares (`x − r`, `x + r`, computed once),
/// rounded to `f32`, and so is the segment's box; rounding to nearest never reverses a `≤`, so a
/// box pair the exact test keeps is kept by the screen too. Its answer is the one-disk test's
/// for every disk.
#[derive(Clone, Debug, Default)]
pub(crate) struct CircleBatch {
    disks: Vec<Circle>,
    /// The disks' boxes in `f32`, [`LANES`] at a time, the last block padded with empty boxes
    /// (min +∞, max −∞) that no segment's box meets.
    boxes: Vec<Boxes>,
}

/// Disks per block of boxes.
const LANES: usize = 4;

/// The boxes of [`LANES`] disks, one bound per vector.
#[derive(Clone, Copy, Debug)]
struct Boxes {
    min_x: Vec4,
    max_x: Vec4,
    min_y: Vec4,
    max_y: Vec4,
}

impl CircleBatch {
    /// The disks among `obstacles`, in their order.
    pub(crate) fn new<'a>(obstacles: impl IntoIterator<Item = &'a Circle>) -> Self {
        let disks: Vec<Circle> = obstacles.into_iter().copied().collect();
        let boxes = disks
            .chunks(LANES)
            .map(|block| {
                let mut bounds = [[
                    f32::INFINITY,
                    f32::NEG_INFINITY,
                    f32::INFINITY,
                    f32::NEG_INFINITY,
                ]; LANES];
                for (bound, c) in bounds.iter_mut().zip(block) {
                    // The bounds `circle_meets_segment` compares, in the same arithmetic.
                    *bound = [
                        (c.center.x - c.radius) as f32,
                        (c.center.x + c.radius) as f32,
                        (c.center.y - c.radius) as f32,
                        (c.center.y + c.radius) as f32,
                    ];
                }
                let column = |k: usize| Vec4::from_array(bounds.map(|b| b[k]));
                Boxes {
                    min_x: column(0),
                    max_x: column(1),
                    min_y: column(2),
                    max_y: column(3),
                }
            })
            .collect();
        Self { disks, boxes }
    }

    /// Whether the closed segment `a b` meets any of the disks.
    pub(crate) fn meets_segment(&self, a: DVec2, b: DVec2) -> bool {
        let (lo, hi) = (a.min(b).as_vec2(), a.max(b).as_vec2());
        let (lo_x, lo_y) = (Vec4::splat(lo.x), Vec4::splat(lo.y));
        let (hi_x, hi_y) = (Vec4::splat(hi.x), Vec4::splat(hi.y));
        for (k, block) in self.boxes.iter().enumerate() {
            // Written as "the boxes meet", so a NaN (and the padding) meets nothing.
            let meets = block.max_x.cmpge(lo_x)
                & block.min_x.cmple(hi_x)
                & block.max_y.cmpge(lo_y)
                & block.min_y.cmple(hi_y);
            let mut maybe = meets.bitmask();
            while maybe != 0 {
                let i = k * LANES + maybe.trailing_zeros() as usize;
                if circle_meets_segment(&self.disks[i], a, b) {
                    return true;
                }
                maybe &= maybe - 1;
            }
        }
        false
    }
}

#[inline(never)]
fn polygon_meets_segment(poly: &Polygon, a: DVec2, b: DVec2) -> bool {
    segment_intersects_aabb(a, b, poly.bbox())
        && (poly.contains(a) || poly.edges().any(|(c, d)| segments_intersect(a, b, c, d)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use geometry::primitives::Aabb;
    use geometry::sampling::uniform_point;
    use geometry::seed::trial_rng;
    use testkit::shapes::{ell, unit_circle, unit_square, v};

    /// The batched disk test answers exactly as the one-disk predicate, for every count of disks
    /// (padding included), on tangent and endpoint-touching segments and on random ones.
    #[test]
    fn circle_batch_agrees_with_each_disk() {
        let mut rng = trial_rng(5);
        let area = Aabb::new(v(-3.0, -3.0), v(3.0, 3.0));
        let unit = Circle {
            center: v(0.0, 0.0),
            radius: 1.0,
        };
        // Tangent from above, ending on the boundary, degenerate on the boundary, just missing.
        let touching = [
            (v(-2.0, 1.0), v(2.0, 1.0), true),
            (v(0.0, 3.0), v(0.0, 1.0), true),
            (v(1.0, 0.0), v(1.0, 0.0), true),
            (v(-2.0, 1.0 + 1e-12), v(2.0, 1.0 + 1e-12), false),
        ];
        for (a, b, want) in touching {
            assert_eq!(circle_meets_segment(&unit, a, b), want, "{a} {b}");
            assert_eq!(
                CircleBatch::new([&unit]).meets_segment(a, b),
                want,
                "{a} {b}"
            );
        }
        for count in 0..20 {
            let circles: Vec<Circle> = (0..count)
                .map(|_| Circle {
                    center: uniform_point(&mut rng, &area),
                    radius: 0.1 + uniform_point(&mut rng, &area).x.abs() / 3.0,
                })
                .collect();
            let batch = CircleBatch::new(&circles);
            let mut hits = 0;
            for _ in 0..2000 {
                let a = uniform_point(&mut rng, &area);
                let b = a + (uniform_point(&mut rng, &area) - a) * 0.3;
                let each = circles.iter().any(|c| circle_meets_segment(c, a, b));
                assert_eq!(batch.meets_segment(a, b), each, "{count} disks, {a} -> {b}");
                hits += usize::from(each);
            }
            // Both answers occur, so the comparison tested something.
            assert!(
                count == 0 || (0 < hits && hits < 2000),
                "{count} disks, {hits} hits"
            );
        }
    }

    /// Where a segment touches a disk's box only at its edge, the `f32` box screen must still
    /// keep the disk: segments from outside that end on a disk's leftmost, rightmost, lowest or
    /// highest point (computed as the exact test computes its box, `x ± r`), with centres and
    /// radii that `f32` cannot hold, so the screen compares rounded bounds. About half of them
    /// meet the disk exactly, half miss it by an ulp; the batch must agree every time.
    #[test]
    fn circle_batch_keeps_disks_touched_at_their_box_edge() {
        let mut rng = trial_rng(8);
        let area = Aabb::new(v(-50.0, -50.0), v(50.0, 50.0));
        let (mut hits, mut total) = (0, 0);
        for _ in 0..500 {
            let circles: Vec<Circle> = (0..6)
                .map(|_| Circle {
                    center: uniform_point(&mut rng, &area),
                    radius: 0.5 + uniform_point(&mut rng, &area).x.abs() / 7.0,
                })
                .collect();
            let batch = CircleBatch::new(&circles);
            for c in &circles {
                let (x, y, r) = (c.center.x, c.center.y, c.radius);
                for (edge, outward) in [
                    (v(x + r, y), v(1.0, 0.0)),
                    (v(x - r, y), v(-1.0, 0.0)),
                    (v(x, y + r), v(0.0, 1.0)),
                    (v(x, y - r), v(0.0, -1.0)),
                ] {
                    let from = edge + outward * 3.0;
                    let each = circles.iter().any(|c| circle_meets_segment(c, from, edge));
                    assert_eq!(batch.meets_segment(from, edge), each, "{from} -> {edge}");
                    hits += usize::from(each);
                    total += 1;
                }
            }
        }
        assert!(
            hits > total / 5 && hits < total * 4 / 5,
            "{hits} of {total}"
        );
    }

    #[test]
    fn segment_tangent_to_circle_intersects() {
        let c = unit_circle();
        assert!(c.intersects_segment(v(-2.0, 1.0), v(2.0, 1.0)));
        assert!(!c.intersects_segment(v(-2.0, 1.0 + 1e-12), v(2.0, 1.0 + 1e-12)));
    }

    #[test]
    fn segment_ending_on_circle_boundary_intersects() {
        let c = unit_circle();
        assert!(c.intersects_segment(v(3.0, 0.0), v(1.0, 0.0)));
        assert!(!c.intersects_segment(v(3.0, 0.0), v(1.0 + 1e-12, 0.0)));
    }

    #[test]
    fn segment_inside_circle_intersects() {
        assert!(unit_circle().intersects_segment(v(-0.1, 0.0), v(0.1, 0.0)));
    }

    #[test]
    fn zero_length_segment_is_a_point_test() {
        for obstacle in [unit_circle(), unit_square(), ell()] {
            for p in [
                v(0.5, 0.5),
                v(1.0, 0.0),
                v(1.5, 1.5),
                v(3.0, 3.0),
                v(0.0, 1.0),
            ] {
                assert_eq!(
                    obstacle.intersects_segment(p, p),
                    obstacle.contains(p),
                    "{obstacle:?} at {p}"
                );
            }
        }
    }

    #[test]
    fn rect_edges_and_corners_are_inside() {
        let r = unit_square();
        assert!(r.contains(v(0.0, 0.0)));
        assert!(r.contains(v(1.0, 0.5)));
        assert!(!r.contains(v(1.0 + 1e-12, 0.5)));
        assert!(r.intersects_segment(v(2.0, 2.0), v(1.0, 1.0))); // ends on the corner
        assert!(r.intersects_segment(v(-1.0, 1.0), v(1.0, -1.0))); // grazes corner (0,0)
        assert!(!r.intersects_segment(v(-1.0, 0.9), v(1.0, -1.1)));
    }

    #[test]
    fn polygon_vertex_touching() {
        let l = ell();
        // The reflex vertex (1,1) and a convex vertex (0,2) are on the polygon.
        assert!(l.contains(v(1.0, 1.0)));
        assert!(l.contains(v(0.0, 2.0)));
        // A segment through the reflex vertex from the notch outside.
        assert!(l.intersects_segment(v(2.0, 2.0), v(1.0, 1.0)));
        // A segment that touches only the vertex (2,1), from the lower right into the notch.
        assert!(l.intersects_segment(v(3.0, 0.0), v(1.5, 1.5)));
        assert!(!l.intersects_segment(v(3.0, 0.1), v(1.6, 1.5)));
        // Inside the notch, not touching.
        assert!(!l.contains(v(1.5, 1.5)));
        assert!(!l.intersects_segment(v(1.2, 1.8), v(1.8, 1.2)));
    }

    #[test]
    fn segment_inside_polygon_intersects() {
        assert!(ell().intersects_segment(v(0.2, 0.2), v(0.4, 1.5)));
    }
}
