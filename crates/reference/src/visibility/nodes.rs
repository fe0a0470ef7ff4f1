//! The nodes of the visibility graph: corners moved `margin` off their obstacle (with the
//! directions of the obstacle's edges there), tangent points on disks, and the tangents and
//! bitangents that join them.
//!
//! Design choice: a node carries what the tangency test needs (its obstacle's edge directions,
//! or its disk and angle), so the graph's builder never looks back at the obstacle.

use geometry::{Aabb, DVec2, Grid, Obstacle, Polygon};

/// One graph node: a moved-off corner, a tangent point, or a query's start or goal tangent.
#[derive(Clone, Copy, Debug)]
pub(super) struct Node {
    pub(super) at: DVec2,
    /// For a tangent point: its disk's index and its angle round the centre.
    pub(super) circle: Option<(usize, f64)>,
    /// For a corner: the directions of its obstacle's two edges from it.
    pub(super) edges: Option<(DVec2, DVec2)>,
}

impl Node {
    pub(super) fn point(at: DVec2) -> Self {
        Self {
            at,
            circle: None,
            edges: None,
        }
    }

    /// Whether the line through the node along `direction` keeps its obstacle to one side.
    ///
    /// A line along one of the obstacle's own edges is tangent, but rounding in the moved-off
    /// corners can tilt it by an ulp into the obstacle's cone: the test allows a relative
    /// [`TANGENT_SLACK`]. Letting a few more lines through only costs a collision check.
    pub(super) fn tangent_along(&self, direction: DVec2) -> bool {
        self.edges.is_none_or(|(e1, e2)| {
            direction.perp_dot(e1) * direction.perp_dot(e2)
                >= -TANGENT_SLACK * direction.length_squared()
        })
    }
}

/// How far (as a sine) a line may lean into a corner's cone and still count as tangent.
const TANGENT_SLACK: f64 = 1e-9;

/// The points where the lines through `p` touch the circle (c, r); none when `p` is inside it.
pub(super) fn tangents_from(p: DVec2, c: DVec2, r: f64) -> Option<[DVec2; 2]> {
    let d = p - c;
    let distance = d.length();
    if distance <= r {
        return None;
    }
    let (u, cos) = (d / distance, r / distance);
    let sin = (1.0 - cos * cos).max(0.0).sqrt();
    let v = u.perp();
    Some([c + r * (cos * u + sin * v), c + r * (cos * u - sin * v)])
}

/// The tangent points of the (up to four) lines touching both circles: on each line, the point
/// on the first circle and on the second.
pub(super) fn bitangents((ci, ri): (DVec2, f64), (cj, rj): (DVec2, f64)) -> Vec<(DVec2, DVec2)> {
    let d = cj - ci;
    let distance = d.length();
    let mut lines = Vec::new();
    if distance == 0.0 {
        return lines;
    }
    let (u, v) = (d / distance, (d / distance).perp());
    for side in [1.0, -1.0] {
        // A normal n with n·d = ri − side·rj touches the first circle at ci + ri·n and the
        // second at cj + side·rj·n: both on the line {x : n·x = n·ci + ri}.
        let k = (ri - side * rj) / distance;
        if k.abs() > 1.0 {
            continue;
        }
        let h = (1.0 - k * k).sqrt();
        for n in [k * u + h * v, k * u - h * v] {
            lines.push((ci + ri * n, cj + side * rj * n));
        }
    }
    lines
}

/// The convex corners of an obstacle, moved `margin` off it, with their edges' directions.
pub(super) fn corners(obstacle: &Obstacle, margin: f64) -> Vec<Node> {
    match obstacle {
        Obstacle::Circle(_) => Vec::new(),
        Obstacle::Rect(r) => rect_corners(r, margin),
        Obstacle::Polygon(p) => polygon_corners(p, margin),
        Obstacle::Grid(g) => grid_corners(g, margin),
    }
}

/// The corner of a square or rectangle at `at`, its body toward (−sx, −sy).
pub(super) fn box_corner(at: DVec2, sx: f64, sy: f64, margin: f64) -> Node {
    Node {
        at: at + DVec2::new(sx, sy) * margin,
        circle: None,
        edges: Some((DVec2::new(-sx, 0.0), DVec2::new(0.0, -sy))),
    }
}

const QUADRANTS: [(f64, f64); 4] = [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)];

pub(super) fn rect_corners(r: &Aabb, margin: f64) -> Vec<Node> {
    QUADRANTS
        .iter()
        .map(|&(sx, sy)| {
            let x = if sx > 0.0 { r.max.x } else { r.min.x };
            let y = if sy > 0.0 { r.max.y } else { r.min.y };
            box_corner(DVec2::new(x, y), sx, sy, margin)
        })
        .collect()
}

/// A grid's convex corners: lattice points where exactly one of the four cells is blocked.
pub(super) fn grid_corners(g: &Grid, margin: f64) -> Vec<Node> {
    let mut found = Vec::new();
    for (col, row) in g.blocked_cells() {
        for &(sx, sy) in &QUADRANTS {
            let (dx, dy) = (sx as i64, sy as i64);
            if g.is_blocked(col + dx, row)
                || g.is_blocked(col, row + dy)
                || g.is_blocked(col + dx, row + dy)
            {
                continue;
            }
            let lattice = DVec2::new(
                (col + i64::from(dx > 0)) as f64,
                (row + i64::from(dy > 0)) as f64,
            );
            found.push(box_corner(g.origin() + lattice * g.cell(), sx, sy, margin));
        }
    }
    found
}

/// A polygon's convex vertices, each moved along its outward bisector to `margin` from both
/// edges.
pub(super) fn polygon_corners(p: &Polygon, margin: f64) -> Vec<Node> {
    let points = p.points();
    let n = points.len();
    let twice_area: f64 = (0..n)
        .map(|i| points[i].perp_dot(points[(i + 1) % n]))
        .sum();
    let orientation = twice_area.signum();
    (0..n)
        .filter_map(|i| {
            let (a, v, b) = (points[(i + n - 1) % n], points[i], points[(i + 1) % n]);
            let (e1, e2) = ((a - v).normalize(), (b - v).normalize());
            if (v - a).perp_dot(b - v) * orientation <= 0.0 {
                return None;
            }
            let half = e1.angle_to(e2).abs() / 2.0;
            let outward = -(e1 + e2).normalize();
            Some(Node {
                at: v + outward * (margin / half.sin()),
                circle: None,
                edges: Some((e1, e2)),
            })
        })
        .collect()
}
