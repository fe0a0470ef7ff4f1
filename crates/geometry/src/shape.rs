//! Obstacle shapes: closed disks, axis-aligned rectangles, simple polygons and occupancy grids,
//! as data.
//!
//! Every obstacle is a closed set: a point on its boundary is inside it. This module holds what a
//! shape is (its validation, its box, point containment, the disk the paper's κ uses); the
//! collision tests planners run live in the `collision` crate, and the judge has its own.
//!
//! Polygons are validated once, when built ([`Polygon::new`]), so every user can assume a simple
//! polygon of either orientation.

use glam::DVec2;

use crate::grid::Grid;
use crate::primitives::Aabb;

/// A closed disk.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle {
    /// Centre.
    pub center: DVec2,
    /// Radius, positive.
    pub radius: f64,
}

/// A closed simple polygon, stored with its bounding box for quick rejection.
#[derive(Clone, Debug, PartialEq)]
pub struct Polygon {
    points: Vec<DVec2>,
    bbox: Aabb,
}

/// Why a list of points is not a simple polygon.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum PolygonError {
    /// Fewer than three points.
    #[error("a polygon needs at least 3 points, got {0}")]
    TooFewPoints(usize),
    /// Two consecutive points coincide (a zero-length edge).
    #[error("points {0} and {1} coincide (a zero-length edge)")]
    RepeatedPoint(usize, usize),
    /// All points lie on one line, so the polygon has no area.
    #[error("all points are collinear, so the polygon has no area")]
    Collinear,
    /// Two edges cross or overlap.
    #[error(
        "edge {0} (points {0}-{1}) and edge {2} (points {2}-{3}) intersect: the polygon is not \
            simple"
    )]
    SelfIntersecting(usize, usize, usize, usize),
}

impl Polygon {
    /// Builds a polygon from its vertices in order (either orientation; closed implicitly).
    ///
    /// Rejects fewer than 3 points, coincident consecutive points (including a last point that
    /// repeats the first), collinear point sets and self-intersecting outlines.
    pub fn new(points: Vec<DVec2>) -> Result<Self, PolygonError> {
        let n = points.len();
        if n < 3 {
            return Err(PolygonError::TooFewPoints(n));
        }
        for i in 0..n {
            if points[i] == points[(i + 1) % n] {
                return Err(PolygonError::RepeatedPoint(i, (i + 1) % n));
            }
        }
        if (2..n).all(|i| orient(points[0], points[1], points[i]) == 0.0) {
            return Err(PolygonError::Collinear);
        }
        for i in 0..n {
            let (a, b) = (points[i], points[(i + 1) % n]);
            for j in i + 1..n {
                let (c, d) = (points[j], points[(j + 1) % n]);
                let next = j == i + 1;
                let wraps = i == 0 && j == n - 1;
                let overlaps = if next {
                    // Adjacent edges share `b == c`; they must not fold back onto each other.
                    orient(a, b, d) == 0.0 && (a - b).dot(d - b) > 0.0
                } else if wraps {
                    // Edge n-1 ends where edge 0 starts (`d == a`).
                    orient(c, d, b) == 0.0 && (c - a).dot(b - a) > 0.0
                } else {
                    segments_intersect(a, b, c, d)
                };
                if overlaps {
                    return Err(PolygonError::SelfIntersecting(
                        i,
                        (i + 1) % n,
                        j,
                        (j + 1) % n,
                    ));
                }
            }
        }
        let bbox = Aabb::around(&points);
        Ok(Self { points, bbox })
    }

    /// The same polygon moved by `offset`.
    pub fn translated(&self, offset: DVec2) -> Self {
        Self {
            points: self.points.iter().map(|&p| p + offset).collect(),
            bbox: Aabb::new(self.bbox.min + offset, self.bbox.max + offset),
        }
    }

    /// The vertices in the order given.
    pub fn points(&self) -> &[DVec2] {
        &self.points
    }

    /// The bounding box.
    pub fn bbox(&self) -> &Aabb {
        &self.bbox
    }

    /// Closed point-in-polygon: on an edge counts as inside; otherwise the even-odd crossing rule.
    pub fn contains(&self, p: DVec2) -> bool {
        if !self.bbox.contains(p) {
            return false;
        }
        let mut inside = false;
        for (a, b) in self.edges() {
            if point_on_segment(p, a, b) {
                return true;
            }
            if (a.y > p.y) != (b.y > p.y) {
                let x_cross = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
                if p.x < x_cross {
                    inside = !inside;
                }
            }
        }
        inside
    }

    /// The edges as `(start, end)` pairs, the last closing back to the first vertex.
    pub fn edges(&self) -> impl Iterator<Item = (DVec2, DVec2)> + '_ {
        let n = self.points.len();
        (0..n).map(move |i| (self.points[i], self.points[(i + 1) % n]))
    }
}

/// An obstacle of any supported kind.
#[derive(Clone, Debug, PartialEq)]
pub enum Obstacle {
    /// A closed disk.
    Circle(Circle),
    /// A closed axis-aligned rectangle.
    Rect(Aabb),
    /// A closed simple polygon.
    Polygon(Polygon),
    /// The blocked cells of an occupancy grid, each a closed square.
    Grid(Grid),
}

impl Obstacle {
    /// A disk obstacle.
    pub fn circle(center: DVec2, radius: f64) -> Self {
        Self::Circle(Circle { center, radius })
    }

    /// A rectangle obstacle from its lower-left and upper-right corners.
    pub fn rect(min: DVec2, max: DVec2) -> Self {
        Self::Rect(Aabb::new(min, max))
    }

    /// The same obstacle moved by `offset`.
    pub fn translated(&self, offset: DVec2) -> Self {
        match self {
            Self::Circle(c) => Self::circle(c.center + offset, c.radius),
            Self::Rect(r) => Self::rect(r.min + offset, r.max + offset),
            Self::Polygon(p) => Self::Polygon(p.translated(offset)),
            Self::Grid(g) => Self::Grid(g.translated(offset)),
        }
    }

    /// The point a moving obstacle's waypoints give the positions of: a circle's centre, a
    /// rectangle's centre, a polygon's first vertex, a grid's origin.
    pub fn reference_point(&self) -> DVec2 {
        match self {
            Self::Circle(c) => c.center,
            Self::Rect(r) => 0.5 * (r.min + r.max),
            Self::Polygon(p) => p.points[0],
            Self::Grid(g) => g.origin(),
        }
    }

    /// An axis-aligned box around the obstacle: the smallest for a disk, box or polygon, the
    /// whole extent of a grid (blocked or not).
    pub fn bbox(&self) -> Aabb {
        match self {
            Self::Circle(c) => Aabb::new(c.center - c.radius, c.center + c.radius),
            Self::Rect(r) => *r,
            Self::Polygon(p) => p.bbox,
            Self::Grid(g) => g.extent(),
        }
    }

    /// Whether `p` lies inside or on the obstacle.
    pub fn contains(&self, p: DVec2) -> bool {
        match self {
            Self::Circle(c) => (p - c.center).length_squared() <= c.radius * c.radius,
            Self::Rect(r) => r.contains(p),
            Self::Polygon(poly) => poly.contains(p),
            Self::Grid(g) => g.contains(p),
        }
    }

    /// The centres and radii that the paper's proximity score κ sums over for this obstacle.
    ///
    /// For a circle, its own; the paper only has circles, so a rectangle or polygon gives the
    /// mean of its vertices and the largest distance from there to a vertex (the circle around
    /// the vertex centroid that encloses the obstacle), and a grid gives one such circle per
    /// blocked cell (its centre, half its diagonal), so κ on a grid costs a term per blocked
    /// cell, as it would with the cells written as rectangles.
    pub fn kappa_disks(&self) -> Vec<(DVec2, f64)> {
        match self {
            Self::Circle(c) => vec![(c.center, c.radius)],
            Self::Rect(r) => vec![enclosing_disk(r)],
            Self::Polygon(poly) => {
                let n = poly.points.len() as f64;
                let centroid = poly.points.iter().copied().sum::<DVec2>() / n;
                let reach = poly
                    .points
                    .iter()
                    .map(|&q| (q - centroid).length())
                    .fold(0.0, f64::max);
                vec![(centroid, reach)]
            }
            Self::Grid(g) => g
                .blocked_cells()
                .map(|(col, row)| enclosing_disk(&g.cell_box(col, row)))
                .collect(),
        }
    }
}

/// A box's centre and half its diagonal.
fn enclosing_disk(r: &Aabb) -> (DVec2, f64) {
    (r.center(), r.size().length() * 0.5)
}

// The segment tests a polygon's validation and point containment need, private to this module:
// the planners' (`collision::segments`) and the judge's are their own.

/// Twice the signed area of triangle `(a, b, c)`: positive when `c` lies left of `a → b`,
/// negative when right, zero when the three points are collinear.
fn orient(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    (b - a).perp_dot(c - a)
}

/// Whether `p`, known to be collinear with `a` and `b`, lies within the closed segment's box.
fn within_segment_box(a: DVec2, b: DVec2, p: DVec2) -> bool {
    p.x >= a.x.min(b.x) && p.x <= a.x.max(b.x) && p.y >= a.y.min(b.y) && p.y <= a.y.max(b.y)
}

/// Whether `p` lies on the closed segment `a b` (a degenerate segment is the single point `a`).
fn point_on_segment(p: DVec2, a: DVec2, b: DVec2) -> bool {
    orient(a, b, p) == 0.0 && within_segment_box(a, b, p)
}

/// Whether the closed segments `p1 p2` and `q1 q2` share a point.
///
/// Proper crossings, an endpoint on the other segment, collinear overlap and zero-length
/// segments are all handled.
fn segments_intersect(p1: DVec2, p2: DVec2, q1: DVec2, q2: DVec2) -> bool {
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

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64) -> DVec2 {
        DVec2::new(x, y)
    }

    fn unit_circle() -> Obstacle {
        Obstacle::circle(v(0.0, 0.0), 1.0)
    }

    /// A non-convex "L" polygon, clockwise, with a reflex corner at (1, 1).
    fn ell() -> Obstacle {
        Obstacle::Polygon(
            Polygon::new(vec![
                v(0.0, 0.0),
                v(0.0, 2.0),
                v(1.0, 2.0),
                v(1.0, 1.0),
                v(2.0, 1.0),
                v(2.0, 0.0),
            ])
            .unwrap(),
        )
    }

    #[test]
    fn point_on_horizontal_polygon_edge() {
        // The crossing rule alone is ambiguous on horizontal edges; the edge test settles it.
        let l = ell();
        assert!(l.contains(v(1.5, 1.0)));
        assert!(l.contains(v(0.5, 0.0)));
        assert!(l.contains(v(0.5, 1.5)));
        assert!(!l.contains(v(2.5, 1.0)));
    }

    #[test]
    fn polygon_validation() {
        assert_eq!(
            Polygon::new(vec![v(0.0, 0.0), v(1.0, 0.0)]),
            Err(PolygonError::TooFewPoints(2))
        );
        assert_eq!(
            Polygon::new(vec![v(0.0, 0.0), v(1.0, 1.0), v(2.0, 2.0)]),
            Err(PolygonError::Collinear)
        );
        assert_eq!(
            Polygon::new(vec![v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.0, 0.0)]),
            Err(PolygonError::RepeatedPoint(3, 0))
        );
        // A bow tie: edges 0 (0-1) and 2 (2-3) cross.
        assert_eq!(
            Polygon::new(vec![v(0.0, 0.0), v(1.0, 1.0), v(1.0, 0.0), v(0.0, 1.0)]),
            Err(PolygonError::SelfIntersecting(0, 1, 2, 3))
        );
        // A spike folding back along its own edge.
        assert!(matches!(
            Polygon::new(vec![v(0.0, 0.0), v(2.0, 0.0), v(1.0, 0.0), v(1.0, 1.0)]),
            Err(PolygonError::SelfIntersecting(..))
        ));
        // Both orientations of a triangle are accepted.
        assert!(Polygon::new(vec![v(0.0, 0.0), v(1.0, 0.0), v(0.5, 1.0)]).is_ok());
        assert!(Polygon::new(vec![v(0.0, 0.0), v(0.5, 1.0), v(1.0, 0.0)]).is_ok());
    }

    #[test]
    fn kappa_disks_of_each_kind() {
        assert_eq!(unit_circle().kappa_disks(), [(v(0.0, 0.0), 1.0)]);
        assert_eq!(
            Obstacle::rect(v(0.0, 0.0), v(6.0, 8.0)).kappa_disks(),
            [(v(3.0, 4.0), 5.0)]
        );
        let grid = Grid::new(v(0.0, 0.0), 6.0, 2, 1, vec![false, true]).unwrap();
        let [(c, r)] = Obstacle::Grid(grid).kappa_disks()[..] else {
            panic!("one blocked cell, one disk");
        };
        assert_eq!(c, v(9.0, 3.0));
        assert!((r - 18f64.sqrt()).abs() < 1e-15);
        let tri =
            Obstacle::Polygon(Polygon::new(vec![v(0.0, 0.0), v(3.0, 0.0), v(0.0, 3.0)]).unwrap());
        let [(c, r)] = tri.kappa_disks()[..] else {
            panic!("a polygon has one disk");
        };
        assert_eq!(c, v(1.0, 1.0));
        assert!((r - 5f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn points_on_the_boundary_are_inside() {
        let c = unit_circle();
        assert!(c.contains(v(1.0, 0.0)));
        assert!(c.contains(v(0.0, -1.0)));
        assert!(!c.contains(v(1.0, 1e-7)));
        let r = Obstacle::rect(v(0.0, 0.0), v(1.0, 1.0));
        assert!(r.contains(v(0.0, 0.0)));
        assert!(r.contains(v(1.0, 0.5)));
        assert!(!r.contains(v(1.0 + 1e-12, 0.5)));
        let l = ell();
        assert!(l.contains(v(1.0, 1.0)));
        assert!(l.contains(v(0.0, 2.0)));
        assert!(!l.contains(v(1.5, 1.5)));
    }
}
