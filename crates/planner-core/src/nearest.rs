//! Nearest-neighbour search over a growing set of points: a uniform grid of buckets.
//!
//! Design choice: planners insert points one at a time and query between insertions, so the index
//! must be incremental; in 2D a uniform grid is the simplest index that is, with O(1) insertion and
//! queries that visit rings of cells outward from the query until no unvisited cell can hold a
//! closer point. Every point inserted must lie inside the grid's bounds; queries may lie anywhere.
//! With cells about as wide as the typical gap between neighbours, a query touches a handful of
//! cells whatever the number of points. Results are deterministic: ties go to the smaller index.

use glam::DVec2;

use crate::geometry::Aabb;

/// At most this many cells; a finer `cell_size` is widened to fit.
const MAX_CELLS: usize = 1 << 16;

/// An incremental 2D nearest-neighbour index.
#[derive(Clone, Debug)]
pub struct PointGrid {
    origin: DVec2,
    cell: f64,
    nx: usize,
    ny: usize,
    cells: Vec<Vec<u32>>,
    points: Vec<DVec2>,
}

impl PointGrid {
    /// An empty grid over `bounds` with cells of about `cell_size` (widened so the grid has at
    /// most 65 536 cells).
    pub fn new(bounds: &Aabb, cell_size: f64) -> Self {
        let size = bounds.size();
        let mut cell = cell_size
            .max(size.max_element() / MAX_CELLS as f64)
            .max(f64::MIN_POSITIVE);
        let dims = |cell: f64| {
            (
                ((size.x / cell).ceil() as usize).max(1),
                ((size.y / cell).ceil() as usize).max(1),
            )
        };
        let (mut nx, mut ny) = dims(cell);
        while nx * ny > MAX_CELLS {
            cell *= ((nx * ny) as f64 / MAX_CELLS as f64).sqrt().max(1.01);
            (nx, ny) = dims(cell);
        }
        Self {
            origin: bounds.min,
            cell,
            nx,
            ny,
            cells: vec![Vec::new(); nx * ny],
            points: Vec::new(),
        }
    }

    /// The points in insertion order; a point's index is its position here.
    pub fn points(&self) -> &[DVec2] {
        &self.points
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether no point has been inserted.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    fn cell_of(&self, p: DVec2) -> (usize, usize) {
        let rel = (p - self.origin) / self.cell;
        let clamp = |v: f64, n: usize| (v.max(0.0) as usize).min(n - 1);
        (clamp(rel.x, self.nx), clamp(rel.y, self.ny))
    }

    /// Adds a point (inside the bounds) and returns its index.
    pub fn insert(&mut self, p: DVec2) -> u32 {
        let index = self.points.len() as u32;
        let (cx, cy) = self.cell_of(p);
        self.cells[cy * self.nx + cx].push(index);
        self.points.push(p);
        index
    }

    /// Visits the cells at Chebyshev distance `ring` from cell `(cx, cy)`.
    fn ring(&self, (cx, cy): (usize, usize), ring: usize, mut visit: impl FnMut(&[u32])) {
        let (cx, cy, r) = (cx as isize, cy as isize, ring as isize);
        let (nx, ny) = (self.nx as isize, self.ny as isize);
        let mut visit_cell = |x: isize, y: isize| {
            if (0..nx).contains(&x) {
                visit(&self.cells[(y * nx + x) as usize]);
            }
        };
        for y in (cy - r).max(0)..=(cy + r).min(ny - 1) {
            if y == cy - r || y == cy + r {
                (cx - r..=cx + r).for_each(|x| visit_cell(x, y));
            } else {
                visit_cell(cx - r, y);
                visit_cell(cx + r, y);
            }
        }
    }

    fn rings(&self) -> usize {
        self.nx.max(self.ny)
    }

    /// The index of the point nearest to `q` and its distance; `None` when empty.
    pub fn nearest(&self, q: DVec2) -> Option<(u32, f64)> {
        let home = self.cell_of(q);
        let mut best: Option<(f64, u32)> = None;
        for ring in 0..self.rings() {
            self.ring(home, ring, |bucket| {
                for &i in bucket {
                    let d2 = (self.points[i as usize] - q).length_squared();
                    if best.is_none_or(|(b, bi)| d2 < b || (d2 == b && i < bi)) {
                        best = Some((d2, i));
                    }
                }
            });
            // Points in rings beyond `ring` are at least `ring · cell` away from `q`.
            let reach = ring as f64 * self.cell;
            if best.is_some_and(|(b, _)| b < reach * reach) {
                break;
            }
        }
        best.map(|(d2, i)| (i, d2.sqrt()))
    }

    /// The `k` points nearest to `q`, nearest first, as `(distance, index)` in `out` (cleared
    /// first). Fewer when the grid holds fewer.
    pub fn k_nearest(&self, q: DVec2, k: usize, out: &mut Vec<(f64, u32)>) {
        out.clear();
        if k == 0 {
            return;
        }
        let home = self.cell_of(q);
        for ring in 0..self.rings() {
            self.ring(home, ring, |bucket| {
                for &i in bucket {
                    let candidate = ((self.points[i as usize] - q).length_squared(), i);
                    if out.len() == k && candidate >= out[k - 1] {
                        continue;
                    }
                    let at = out.partition_point(|c| *c < candidate);
                    out.insert(at, candidate);
                    out.truncate(k);
                }
            });
            let reach = ring as f64 * self.cell;
            if out.len() == k && out[k - 1].0 < reach * reach {
                break;
            }
        }
        for c in out.iter_mut() {
            c.0 = c.0.sqrt();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn brute_k(points: &[DVec2], q: DVec2, k: usize) -> Vec<(f64, u32)> {
        let mut all: Vec<(f64, u32)> = points
            .iter()
            .enumerate()
            .map(|(i, p)| ((*p - q).length_squared(), i as u32))
            .collect();
        all.sort_by(|a, b| a.partial_cmp(b).unwrap());
        all.truncate(k);
        all.into_iter().map(|(d, i)| (d.sqrt(), i)).collect()
    }

    #[test]
    fn agrees_with_brute_force() {
        let bounds = Aabb::new(DVec2::new(-5.0, 0.0), DVec2::new(15.0, 8.0));
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        for cell in [0.05, 0.5, 3.0, 100.0] {
            let mut grid = PointGrid::new(&bounds, cell);
            let mut out = Vec::new();
            for n in 0..400 {
                let p = DVec2::new(rng.random_range(-5.0..15.0), rng.random_range(0.0..8.0));
                // Queries inside and outside the bounds.
                let q = DVec2::new(rng.random_range(-10.0..20.0), rng.random_range(-3.0..11.0));
                if n > 0 {
                    let want = brute_k(grid.points(), q, 1)[0];
                    assert_eq!(grid.nearest(q), Some((want.1, want.0)), "cell {cell}, n {n}");
                    grid.k_nearest(q, 7, &mut out);
                    assert_eq!(out, brute_k(grid.points(), q, 7), "cell {cell}, n {n}");
                }
                grid.insert(p);
            }
        }
    }

    #[test]
    fn ties_go_to_the_earliest_point() {
        let bounds = Aabb::new(DVec2::ZERO, DVec2::splat(10.0));
        let mut grid = PointGrid::new(&bounds, 1.0);
        assert_eq!(grid.nearest(DVec2::ZERO), None);
        grid.insert(DVec2::new(6.0, 5.0));
        grid.insert(DVec2::new(4.0, 5.0));
        grid.insert(DVec2::new(6.0, 5.0));
        assert_eq!(grid.nearest(DVec2::new(5.0, 5.0)), Some((0, 1.0)));
        assert_eq!(grid.nearest(DVec2::new(6.0, 5.0)), Some((0, 0.0)));
    }

    #[test]
    fn cell_count_is_capped() {
        let bounds = Aabb::new(DVec2::ZERO, DVec2::splat(1e9));
        let grid = PointGrid::new(&bounds, 1e-3);
        assert!(grid.nx * grid.ny <= MAX_CELLS);
    }
}
