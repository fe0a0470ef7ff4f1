//! Occupancy grids as obstacles: `width × height` square cells of side `cell` from an `origin`
//! (the lower-left corner of cell (0, 0)), each blocked or free.
//!
//! The obstacle is the union of the blocked cells, each a closed square, so two blocked cells
//! that touch at a corner share that corner point and a segment through it collides. Columns
//! count from the left and rows from the bottom (world `y` up); file formats that list rows from
//! the top, as Moving AI and ROS do, flip them when they build a grid.
//!
//! Design choice: a cell's square is always computed the same way, by [`Grid::cell_box`]
//! (`origin + index · cell`, in `f64`), so every test that asks about a cell (the planners'
//! traversals in `collision`, the judge's plain loops) agrees on where its edges are. Indices
//! from world coordinates are only ever used as candidates, widened by one cell where rounding
//! could matter, and the squares decide. The cells are shared (`Arc`), so the many problems of
//! one Moving AI map, and every copy of a problem, hold one copy of the map.

use std::sync::Arc;

use glam::DVec2;

use crate::primitives::Aabb;

/// A `width × height` occupancy grid.
#[derive(Clone, PartialEq)]
pub struct Grid {
    origin: DVec2,
    cell: f64,
    width: usize,
    height: usize,
    /// Row-major from the bottom row: cell (col, row) is `blocked[row * width + col]`.
    blocked: Arc<[bool]>,
    blocked_count: usize,
}

impl std::fmt::Debug for Grid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "Grid({} x {} cells of {} from {}, {} blocked)",
            self.width, self.height, self.cell, self.origin, self.blocked_count
        )
    }
}

/// Why a grid cannot be built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GridError {
    /// The grid has no cells.
    #[error("a grid needs at least one row and one column, got {0} x {1}")]
    Empty(usize, usize),
    /// The cell side is not a positive finite number.
    #[error("the cell side must be a positive finite number, got {0}")]
    BadCell(f64),
    /// The origin is not finite.
    #[error("the origin must be finite, got ({0}, {1})")]
    BadOrigin(f64, f64),
    /// The cells given do not number `width × height`.
    #[error("a {0} x {1} grid has {2} cells, got {3}")]
    WrongCount(usize, usize, usize, usize),
}

impl Grid {
    /// The same cells with the origin moved by `offset` (the cells are shared, not copied).
    pub fn translated(&self, offset: DVec2) -> Self {
        Self {
            origin: self.origin + offset,
            ..self.clone()
        }
    }

    /// A grid from its cells, row-major from the bottom row, `true` where blocked.
    pub fn new(
        origin: DVec2,
        cell: f64,
        width: usize,
        height: usize,
        blocked: Vec<bool>,
    ) -> Result<Self, GridError> {
        if width == 0 || height == 0 {
            return Err(GridError::Empty(width, height));
        }
        if !(cell.is_finite() && cell > 0.0) {
            return Err(GridError::BadCell(cell));
        }
        if !origin.is_finite() {
            return Err(GridError::BadOrigin(origin.x, origin.y));
        }
        if blocked.len() != width * height {
            return Err(GridError::WrongCount(
                width,
                height,
                width * height,
                blocked.len(),
            ));
        }
        let blocked_count = blocked.iter().filter(|&&b| b).count();
        Ok(Self {
            origin,
            cell,
            width,
            height,
            blocked: blocked.into(),
            blocked_count,
        })
    }

    /// A grid from rows listed top row first, as text maps are written: `rows[0]` is the top row.
    /// Every row must have `width` cells.
    pub fn from_top_rows(
        origin: DVec2,
        cell: f64,
        width: usize,
        rows: &[Vec<bool>],
    ) -> Result<Self, GridError> {
        let height = rows.len();
        let mut blocked = Vec::with_capacity(width * height);
        for row in rows.iter().rev() {
            if row.len() != width {
                return Err(GridError::WrongCount(
                    width,
                    height,
                    width * height,
                    row.len(),
                ));
            }
            blocked.extend_from_slice(row);
        }
        Self::new(origin, cell, width, height, blocked)
    }

    /// The lower-left corner of cell (0, 0).
    pub fn origin(&self) -> DVec2 {
        self.origin
    }

    /// The side of a cell.
    pub fn cell(&self) -> f64 {
        self.cell
    }

    /// Columns.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Rows.
    pub fn height(&self) -> usize {
        self.height
    }

    /// How many cells are blocked.
    pub fn blocked_count(&self) -> usize {
        self.blocked_count
    }

    /// Whether cell (col, row) exists and is blocked; cells outside the grid are free.
    #[inline]
    pub fn is_blocked(&self, col: i64, row: i64) -> bool {
        (0..self.width as i64).contains(&col)
            && (0..self.height as i64).contains(&row)
            && self.blocked[row as usize * self.width + col as usize]
    }

    /// The closed square of cell (col, row).
    #[inline]
    pub fn cell_box(&self, col: i64, row: i64) -> Aabb {
        let min = self.origin + DVec2::new(col as f64, row as f64) * self.cell;
        let max = self.origin + DVec2::new((col + 1) as f64, (row + 1) as f64) * self.cell;
        Aabb::new(min, max)
    }

    /// The region the grid's cells cover, blocked or not.
    pub fn extent(&self) -> Aabb {
        self.cell_box(0, 0)
            .union(&self.cell_box(self.width as i64 - 1, self.height as i64 - 1))
    }

    /// The blocked cells as (col, row), row by row from the bottom.
    pub fn blocked_cells(&self) -> impl Iterator<Item = (i64, i64)> + '_ {
        self.blocked
            .iter()
            .enumerate()
            .filter(|&(_, &b)| b)
            .map(|(i, _)| ((i % self.width) as i64, (i / self.width) as i64))
    }

    /// The column (or row, with `axis` 1) whose cells hold coordinate `v` along that axis, in
    /// cell units and without clamping: a candidate, exact only up to rounding.
    #[inline]
    pub fn index_of(&self, v: f64, axis: usize) -> i64 {
        ((v - self.origin[axis]) / self.cell).floor() as i64
    }

    /// The columns and rows, clamped to the grid, of every cell whose closed square can meet the
    /// closed box `b`: a superset (one cell wider on each side, for rounding), empty when `b`
    /// misses the grid. Returned as `(cols, rows)`, each an inclusive range that may be empty.
    pub fn cells_near(
        &self,
        b: &Aabb,
    ) -> (std::ops::RangeInclusive<i64>, std::ops::RangeInclusive<i64>) {
        let clamp = |lo: f64, hi: f64, axis: usize, n: usize| {
            let first = self.index_of(lo, axis).saturating_sub(1).max(0);
            let last = self.index_of(hi, axis).saturating_add(1).min(n as i64 - 1);
            first..=last
        };
        (
            clamp(b.min.x, b.max.x, 0, self.width),
            clamp(b.min.y, b.max.y, 1, self.height),
        )
    }

    /// Whether `p` lies in or on a blocked cell.
    pub fn contains(&self, p: DVec2) -> bool {
        let (cols, rows) = self.cells_near(&Aabb::new(p, p));
        rows.clone().any(|row| {
            cols.clone()
                .any(|col| self.is_blocked(col, row) && self.cell_box(col, row).contains(p))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64) -> DVec2 {
        DVec2::new(x, y)
    }

    /// Two blocked cells touching at the corner (1, 1) of a 2 x 2 grid of unit cells:
    /// rows from the top "#." and ".#", so (0, 1) and (1, 0) are blocked.
    fn diagonal() -> Grid {
        Grid::from_top_rows(DVec2::ZERO, 1.0, 2, &[vec![true, false], vec![false, true]]).unwrap()
    }

    #[test]
    fn rows_from_the_top_are_flipped() {
        let g = diagonal();
        assert!(g.is_blocked(0, 1));
        assert!(g.is_blocked(1, 0));
        assert!(!g.is_blocked(0, 0));
        assert!(!g.is_blocked(2, 0));
        assert!(!g.is_blocked(-1, 0));
        assert_eq!(g.blocked_count(), 2);
        assert_eq!(g.blocked_cells().collect::<Vec<_>>(), [(1, 0), (0, 1)]);
        assert_eq!(g.extent(), Aabb::new(DVec2::ZERO, v(2.0, 2.0)));
    }

    #[test]
    fn cells_are_closed_squares() {
        let g = diagonal();
        assert!(g.contains(v(1.0, 1.0))); // the shared corner
        assert!(g.contains(v(1.5, 0.0))); // the bottom edge of (1, 0)
        assert!(g.contains(v(1.0, 0.5))); // the left edge of (1, 0)
        assert!(g.contains(v(0.5, 2.0))); // the top edge of (0, 1)
        assert!(!g.contains(v(0.5, 0.5)));
        assert!(!g.contains(v(0.999, 0.999)));
        assert!(!g.contains(v(2.0 + 1e-12, 0.5)));
    }

    #[test]
    fn offset_and_scaled_cells() {
        let g = Grid::new(v(-3.0, 2.0), 0.5, 2, 1, vec![false, true]).unwrap();
        assert_eq!(g.cell_box(1, 0), Aabb::new(v(-2.5, 2.0), v(-2.0, 2.5)));
        assert!(g.contains(v(-2.5, 2.25)));
        assert!(!g.contains(v(-2.6, 2.25)));
    }

    #[test]
    fn bad_grids_are_refused() {
        assert_eq!(
            Grid::new(DVec2::ZERO, 1.0, 0, 3, vec![]),
            Err(GridError::Empty(0, 3))
        );
        assert_eq!(
            Grid::new(DVec2::ZERO, 0.0, 1, 1, vec![true]),
            Err(GridError::BadCell(0.0))
        );
        assert_eq!(
            Grid::new(DVec2::ZERO, 1.0, 2, 2, vec![true]),
            Err(GridError::WrongCount(2, 2, 4, 1))
        );
        assert!(matches!(
            Grid::from_top_rows(DVec2::ZERO, 1.0, 2, &[vec![true], vec![true, false]]),
            Err(GridError::WrongCount(..))
        ));
    }
}
