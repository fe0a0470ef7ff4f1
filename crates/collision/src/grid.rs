//! Segment and arc tests against an occupancy grid, at a cost that follows the cells the query
//! crosses, not the number of blocked cells.
//!
//! Both tests walk the grid column by column over the query's x-range. In each column strip the
//! query is one connected, y-monotone piece (a segment always; an arc once it is cut at the
//! angles where it turns in x or y), so the rows it can touch are those between its heights at
//! the strip's two sides. Those rows are widened by a rounding pad and are only candidates: each
//! blocked candidate is decided by the exact closed-set box test the `rect` obstacle uses, so the
//! walk changes the cost, never the answer (a segment along a blocked cell's edge, or through a
//! corner where two blocked cells touch, collides).

use std::f64::consts::FRAC_PI_2;
use std::ops::RangeInclusive;

use geometry::arc::Arc;
use geometry::grid::Grid;
use geometry::primitives::Aabb;

use crate::segments::segment_intersects_aabb;
use glam::DVec2;

use crate::arcs::{reach_of, rect_meets_arc};

/// Candidate padding of a segment's heights, in cells, per unit of its coordinates' magnitude.
const SEGMENT_PAD: f64 = 1e-9;

/// Candidate padding of an arc's heights, in cells, per unit of its size: the height of a circle
/// at a given x has a square-root sensitivity near the circle's leftmost and rightmost points.
const ARC_PAD: f64 = 1e-6;

/// Whether the closed segment `a b` meets a blocked cell.
pub(crate) fn meets_segment(grid: &Grid, a: DVec2, b: DVec2) -> bool {
    if !Aabb::around(&[a, b]).overlaps(&grid.extent()) {
        return false;
    }
    let (ua, ub) = (in_cells(grid, a), in_cells(grid, b));
    let (left, right) = if ua.x <= ub.x { (ua, ub) } else { (ub, ua) };
    let pad = SEGMENT_PAD * (1.0 + left.abs().max(right.abs()).max_element());
    let dx = right.x - left.x;
    let height_at = |x: f64| {
        if dx > 0.0 {
            left.y + (x - left.x) * ((right.y - left.y) / dx)
        } else {
            left.y
        }
    };
    let blocked_in = |col: i64| {
        let (y0, y1) = if dx > 0.0 {
            let x0 = (col as f64).clamp(left.x, right.x);
            let x1 = ((col + 1) as f64).clamp(left.x, right.x);
            (height_at(x0), height_at(x1))
        } else {
            (left.y, right.y)
        };
        rows(grid, y0.min(y1) - pad, y0.max(y1) + pad).any(|row| {
            grid.is_blocked(col, row) && segment_intersects_aabb(a, b, &grid.cell_box(col, row))
        })
    };
    columns(grid, left.x - pad, right.x + pad).any(blocked_in)
}

/// Whether the arc meets a blocked cell.
pub(crate) fn meets_arc(grid: &Grid, arc: &Arc) -> bool {
    if !reach_of(arc).overlaps(&grid.extent()) {
        return false;
    }
    let center = in_cells(grid, arc.center);
    let radius = arc.radius / grid.cell();
    let pad = ARC_PAD * (1.0 + radius + center.abs().max_element());
    monotone_pieces(arc).any(|(from, to)| {
        let (p, q) = (
            in_cells(grid, arc.point_at_angle(from)),
            in_cells(grid, arc.point_at_angle(to)),
        );
        let upper = geometry::trig::sin_cos(0.5 * (from + to)).0 >= 0.0;
        let (x_lo, x_hi) = (p.x.min(q.x), p.x.max(q.x));
        let (y_lo, y_hi) = (p.y.min(q.y), p.y.max(q.y));
        let height_at = |x: f64| {
            let half = (radius * radius - (x - center.x) * (x - center.x))
                .max(0.0)
                .sqrt();
            let y = if upper {
                center.y + half
            } else {
                center.y - half
            };
            y.clamp(y_lo, y_hi)
        };
        columns(grid, x_lo - pad, x_hi + pad).any(|col| {
            let y0 = height_at((col as f64).clamp(x_lo, x_hi));
            let y1 = height_at(((col + 1) as f64).clamp(x_lo, x_hi));
            rows(grid, y0.min(y1) - pad, y0.max(y1) + pad).any(|row| {
                grid.is_blocked(col, row) && rect_meets_arc(&grid.cell_box(col, row), arc)
            })
        })
    })
}

/// `p` in cell units from the grid's origin.
fn in_cells(grid: &Grid, p: DVec2) -> DVec2 {
    (p - grid.origin()) / grid.cell()
}

/// The columns, clamped to the grid, whose strips meet `[lo, hi]` (in cell units).
fn columns(grid: &Grid, lo: f64, hi: f64) -> RangeInclusive<i64> {
    clamped(lo, hi, grid.width())
}

/// The rows, clamped to the grid, whose strips meet `[lo, hi]` (in cell units).
fn rows(grid: &Grid, lo: f64, hi: f64) -> RangeInclusive<i64> {
    clamped(lo, hi, grid.height())
}

fn clamped(lo: f64, hi: f64, n: usize) -> RangeInclusive<i64> {
    // `as` saturates, so far-off queries give empty or whole ranges, never overflow.
    (lo.floor() as i64).max(0)..=(hi.floor() as i64).min(n as i64 - 1)
}

/// The arc's sweep cut at every multiple of π/2 it passes, as `(from, to)` angle pairs: on each
/// piece both coordinates change monotonically.
fn monotone_pieces(arc: &Arc) -> impl Iterator<Item = (f64, f64)> {
    let (start, end) = (arc.start_angle, arc.start_angle + arc.sweep);
    let (lo, hi) = (start.min(end), start.max(end));
    let first = (lo / FRAC_PI_2).floor() as i64 + 1;
    let cuts = (first..)
        .map(|k| k as f64 * FRAC_PI_2)
        .take_while(move |&angle| angle < hi);
    let mut bounds: Vec<f64> = std::iter::once(lo).chain(cuts).chain([hi]).collect();
    if arc.sweep < 0.0 {
        bounds.reverse();
    }
    (0..bounds.len() - 1).map(move |i| (bounds[i], bounds[i + 1]))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64) -> DVec2 {
        DVec2::new(x, y)
    }

    /// Rows from the top "#." and ".#": blocked cells (0, 1) and (1, 0), touching at (1, 1).
    fn diagonal() -> Grid {
        Grid::from_top_rows(DVec2::ZERO, 1.0, 2, &[vec![true, false], vec![false, true]]).unwrap()
    }

    #[test]
    fn closed_set_cases_by_hand() {
        let g = diagonal();
        // Through the corner where the two blocked cells touch.
        assert!(meets_segment(&g, v(0.0, 0.0), v(2.0, 2.0)));
        assert!(meets_segment(&g, v(0.5, 0.5), v(1.0, 1.0)));
        // Along the left edge of (1, 0), entirely in free cell (0, 0) otherwise.
        assert!(meets_segment(&g, v(1.0, 0.2), v(1.0, 0.8)));
        // Inside the free cell, a hair from both blocked ones.
        assert!(!meets_segment(&g, v(0.1, 0.1), v(0.99, 0.99)));
        // Vertical, horizontal and degenerate queries.
        assert!(!meets_segment(&g, v(0.5, 0.1), v(0.5, 0.99)));
        assert!(meets_segment(&g, v(0.5, 0.1), v(0.5, 1.0)));
        assert!(meets_segment(&g, v(1.5, 0.5), v(1.5, 0.5)));
        assert!(!meets_segment(&g, v(1.5, 1.5), v(1.5, 1.5)));
        // Outside the grid entirely.
        assert!(!meets_segment(&g, v(3.0, -1.0), v(5.0, 3.0)));
        // Crossing the whole grid from outside, through both blocked cells.
        assert!(meets_segment(&g, v(-1.0, 1.5), v(3.0, 1.5)));
    }

    #[test]
    fn arcs_by_hand() {
        let g = diagonal();
        // A quarter circle about (0, 0) of radius 0.9 stays in the free cell (0, 0).
        let inside = Arc {
            center: v(0.0, 0.0),
            radius: 0.9,
            start_angle: 0.0,
            sweep: FRAC_PI_2,
        };
        assert!(!meets_arc(&g, &inside));
        // Radius √2 passes through the shared corner (1, 1), at 45°.
        let corner = Arc {
            radius: 2f64.sqrt(),
            ..inside
        };
        assert!(meets_arc(&g, &corner));
        // A clockwise arc about (2, 2) of radius 0.5 in the free cell (1, 1)...
        let free = Arc {
            center: v(2.0, 2.0),
            radius: 0.5,
            start_angle: -FRAC_PI_2,
            sweep: -FRAC_PI_2,
        };
        assert!(!meets_arc(&g, &free));
        // ...and of radius 1, touching (1, 0) at (2, 1) and (0, 1) at (1, 2).
        assert!(meets_arc(
            &g,
            &Arc {
                radius: 1.0,
                ..free
            }
        ));
    }

    #[test]
    fn pieces_cut_at_the_axes() {
        let arc = |start_angle, sweep| Arc {
            center: DVec2::ZERO,
            radius: 1.0,
            start_angle,
            sweep,
        };
        let pieces: Vec<_> = monotone_pieces(&arc(0.25, 2.0)).collect();
        assert_eq!(pieces, [(0.25, FRAC_PI_2), (FRAC_PI_2, 2.25)]);
        let pieces: Vec<_> = monotone_pieces(&arc(0.25, -0.5)).collect();
        assert_eq!(pieces, [(0.25, 0.0), (0.0, -0.25)]);
        assert_eq!(monotone_pieces(&arc(0.25, 0.0)).count(), 1);
    }
}
