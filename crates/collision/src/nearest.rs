//! Nearest-neighbour search over a growing set of points: a uniform grid of buckets.
//!
//! Design choice: planners insert points one at a time and query between insertions, so the index
//! must be incremental; in 2D a uniform grid is the simplest index that is, with O(1) insertion,
//! nearest queries that visit rings of cells outward from the query until no unvisited cell can
//! hold a closer point, and radius queries that read the cells the disk's box spans (while there
//! are few points a plain scan of all of them is faster, and is used instead, screened in `f32`
//! with exact answers: the `screen` module). Points are filed in cells only when a query first
//! needs the cells, and the grid refines itself as they are filed, keeping cells about as wide
//! as the typical gap between points, so a query touches a handful of cells whatever their
//! number. A nearest query can also report a clearance, a distance no other point is nearer
//! than (the runner-up's, while the points are scanned): a caller can then often answer a radius
//! query near the nearest point without one, and the scan's distances answer the others
//! ([`PointGrid::within_after_nearest`]). Every point inserted must lie inside the grid's
//! bounds; queries may lie anywhere. Results are deterministic: ties go to the smaller index.

mod screen;

use glam::DVec2;

use geometry::primitives::Aabb;
use screen::{LINEAR_LIMIT, NONE, Screen};

/// At most this many cells.
const MAX_CELLS: usize = 1 << 16;

/// The grid is refined (cells halved in width) when it holds more than this many points per cell
/// on average, so cells stay about as wide as the typical gap between points.
const POINTS_PER_CELL: usize = 2;

/// The same for k-nearest queries, whose sorted insertions make a plain scan costlier sooner.
const LINEAR_LIMIT_K: usize = 32;

/// An incremental 2D nearest-neighbour index.
#[derive(Clone, Debug)]
pub struct PointGrid {
    bounds: Aabb,
    origin: DVec2,
    cell: f64,
    nx: usize,
    ny: usize,
    /// The most recent point filed in each cell, or [`NONE`]; each cell's points form a linked
    /// list through `next`, so filing a point allocates nothing.
    head: Vec<u32>,
    /// The point filed before each point in the same cell, or [`NONE`].
    next: Vec<u32>,
    points: Vec<DVec2>,
    /// How many of `points` (the first ones) are filed in cells.
    filed: usize,
    /// The cell count last asked of [`Self::layout`]; the grid refines when the points outgrow it.
    target: usize,
    /// The smallest box of cells holding every point, `(x0, y0, x1, y1)`, inclusive.
    occupied: Option<(isize, isize, isize, isize)>,
    /// The points again, for the plain scans.
    screen: Screen,
}

impl PointGrid {
    /// An empty index over `bounds`. It starts as a single cell and refines itself as points
    /// arrive (rebuilding with cells half as wide whenever it averages more than two points per
    /// cell), so a sparse tree and a dense roadmap are both searched through few cells; the
    /// rebuilds cost O(1) amortized per insertion. Points are filed in cells only when a query
    /// first needs the cells, so an index small enough for plain scans never builds them.
    pub fn new(bounds: &Aabb) -> Self {
        Self::with_capacity(bounds, 0)
    }

    /// [`Self::new`] with room for `capacity` points before its storage first grows.
    pub fn with_capacity(bounds: &Aabb, capacity: usize) -> Self {
        let mut grid = Self {
            bounds: *bounds,
            origin: bounds.min,
            cell: 1.0,
            nx: 1,
            ny: 1,
            head: Vec::new(),
            next: Vec::new(),
            points: Vec::with_capacity(capacity),
            filed: 0,
            target: 1,
            occupied: None,
            screen: Screen::new(bounds.center()),
        };
        grid.layout(1);
        grid
    }

    /// Lays the grid out, empty, with about `target` square cells (fewer when that would exceed
    /// [`MAX_CELLS`]).
    fn layout(&mut self, target: usize) {
        let size = self.bounds.size();
        let area = (size.x * size.y).max(f64::MIN_POSITIVE);
        let mut cell = (area / target as f64).sqrt().max(f64::MIN_POSITIVE);
        let dims = |cell: f64| {
            (
                ((size.x / cell).ceil() as usize).max(1),
                ((size.y / cell).ceil() as usize).max(1),
            )
        };
        let (mut nx, mut ny) = dims(cell);
        while nx * ny > MAX_CELLS {
            cell *= 1.05;
            (nx, ny) = dims(cell);
        }
        self.cell = cell;
        self.nx = nx;
        self.ny = ny;
        self.head.clear();
        self.head.resize(nx * ny, NONE);
        self.next.clear();
        self.occupied = None;
        self.filed = 0;
        self.target = target;
    }

    /// Files the points inserted since the last filing, refining the grid first when they would
    /// crowd it.
    fn file_pending(&mut self) {
        if self.points.len() > POINTS_PER_CELL * self.target && self.target < MAX_CELLS {
            let mut target = self.target;
            while self.points.len() > POINTS_PER_CELL * target && target < MAX_CELLS {
                target *= 4;
            }
            self.layout(target);
        }
        while self.filed < self.points.len() {
            self.file(self.filed as u32);
            self.filed += 1;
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

    fn cell_of(&self, p: DVec2) -> (isize, isize) {
        let rel = (p - self.origin) / self.cell;
        let clamp = |v: f64, n: usize| (v.max(0.0) as usize).min(n - 1) as isize;
        (clamp(rel.x, self.nx), clamp(rel.y, self.ny))
    }

    /// Adds a point (inside the bounds) and returns its index.
    #[inline]
    pub fn insert(&mut self, p: DVec2) -> u32 {
        self.points.push(p);
        self.points.len() as u32 - 1
    }

    /// Puts point `index`, the next unfiled one, in its cell.
    fn file(&mut self, index: u32) {
        let (cx, cy) = self.cell_of(self.points[index as usize]);
        let cell = cy as usize * self.nx + cx as usize;
        self.next.push(self.head[cell]);
        self.head[cell] = index;
        self.occupied = Some(match self.occupied {
            None => (cx, cy, cx, cy),
            Some((x0, y0, x1, y1)) => (x0.min(cx), y0.min(cy), x1.max(cx), y1.max(cy)),
        });
    }

    /// Visits the points ring by ring outward from `q`'s cell, skipping rings and cells outside
    /// the occupied box, until every point has been visited or `enough(reach)` says no unvisited
    /// point can matter: every point beyond the visited rings is at least `reach` from `q`. (For
    /// `q` outside the grid, its clamped cell works too: projecting `q` onto the grid only
    /// shortens distances.)
    fn scan(&self, q: DVec2, mut visit: impl FnMut(u32), mut enough: impl FnMut(f64) -> bool) {
        let Some((x0, y0, x1, y1)) = self.occupied else {
            return;
        };
        let (cx, cy) = self.cell_of(q);
        // Where q sits in its cell, to bound the distance to cells beyond a ring tightly; a q
        // outside the grid falls back to the looser bound of whole rings.
        let local = (q - self.origin) / self.cell - DVec2::new(cx as f64, cy as f64);
        let inside = local.x >= 0.0 && local.x < 1.0 && local.y >= 0.0 && local.y < 1.0;
        let reach = |r: isize| {
            let r = r as f64;
            if inside {
                (local.x + r)
                    .min(r + 1.0 - local.x)
                    .min(local.y + r)
                    .min(r + 1.0 - local.y)
                    * self.cell
            } else {
                r * self.cell
            }
        };
        let first = (x0 - cx).max(cx - x1).max(y0 - cy).max(cy - y1).max(0);
        let last = (cx - x0).max(x1 - cx).max(cy - y0).max(y1 - cy);
        let nx = self.nx as isize;
        let seen = std::cell::Cell::new(0);
        let mut visit_cell = |x: isize, y: isize| {
            let mut i = self.head[(y * nx + x) as usize];
            while i != NONE {
                visit(i);
                seen.set(seen.get() + 1);
                i = self.next[i as usize];
            }
        };
        for r in first..=last {
            for y in (cy - r).max(y0)..=(cy + r).min(y1) {
                if y == cy - r || y == cy + r {
                    for x in (cx - r).max(x0)..=(cx + r).min(x1) {
                        visit_cell(x, y);
                    }
                } else {
                    for x in [cx - r, cx + r] {
                        if (x0..=x1).contains(&x) {
                            visit_cell(x, y);
                        }
                    }
                }
            }
            if seen.get() == self.points.len() || enough(reach(r)) {
                break;
            }
        }
    }

    /// The index of the point nearest to `q` and its distance; `None` when empty. (Mutable
    /// because it files the points inserted since the last query, when it needs the cells.)
    #[inline]
    pub fn nearest(&mut self, q: DVec2) -> Option<(u32, f64)> {
        if self.points.len() > LINEAR_LIMIT {
            return self.nearest_in_cells(q);
        }
        let (d2, i) = self.screen.nearest_alone(&self.points, q);
        (i != NONE).then(|| (i, d2.sqrt()))
    }

    /// [`Self::nearest`] through the cells.
    fn nearest_in_cells(&mut self, q: DVec2) -> Option<(u32, f64)> {
        self.file_pending();
        let best = std::cell::Cell::new((f64::INFINITY, NONE));
        self.scan(
            q,
            |i| {
                let d2 = (self.points[i as usize] - q).length_squared();
                let b = best.get();
                if d2 < b.0 || (d2 == b.0 && i < b.1) {
                    best.set((d2, i));
                }
            },
            |reach| best.get().0 < reach * reach,
        );
        let (d2, i) = best.get();
        (i != NONE).then(|| (i, d2.sqrt()))
    }

    /// [`Self::nearest`], with a clearance: no other point is nearer to `q` than that. While the
    /// points are few enough to scan, it is the runner-up's distance or a hair less (its square
    /// at most 2⁻¹⁸S² less, S bounding the offsets from the bounds' centre: the `screen`
    /// module's tolerance), infinite when there is no other point; past that, it is the
    /// nearest's own distance, a bound that says little, since widening the ring search to find
    /// the runner-up cost more than it saved (the anytime RRT* on forest-12: about 5 %).
    #[inline]
    pub fn nearest_with_clearance(&mut self, q: DVec2) -> Option<(u32, f64, f64)> {
        if self.points.len() > LINEAR_LIMIT {
            return self.nearest_in_cells(q).map(|(i, d)| (i, d, d));
        }
        let (d2, i, second) = self.screen.nearest(&self.points, q);
        (i != NONE).then(|| (i, d2.sqrt(), second.sqrt()))
    }

    /// Visits, in no particular order, every point within distance `r` of `q` (closed), with
    /// its index and squared distance. (Mutable for the reason [`Self::nearest`] is.)
    ///
    /// Once the points are too many to scan, it visits the cells the box around the disk spans:
    /// a point's cell comes from the same never-decreasing function of its coordinates, so a
    /// point inside the box is filed in one of them, whatever the rounding.
    pub fn within(&mut self, q: DVec2, r: f64, mut visit: impl FnMut(u32, f64)) {
        let r2 = r * r;
        if self.points.len() <= LINEAR_LIMIT {
            return self.screen.within(&self.points, q, r2, visit);
        }
        let mut offer = |i: u32, p: DVec2| {
            let d2 = (p - q).length_squared();
            if d2 <= r2 {
                visit(i, d2);
            }
        };
        self.file_pending();
        let Some((ox0, oy0, ox1, oy1)) = self.occupied else {
            return;
        };
        let (x0, y0) = self.cell_of(q - DVec2::splat(r));
        let (x1, y1) = self.cell_of(q + DVec2::splat(r));
        for y in y0.max(oy0)..=y1.min(oy1) {
            for x in x0.max(ox0)..=x1.min(ox1) {
                let mut i = self.head[y as usize * self.nx + x as usize];
                while i != NONE {
                    offer(i, self.points[i as usize]);
                    i = self.next[i as usize];
                }
            }
        }
    }

    /// [`Self::within`] for a disk around `p` near the last nearest query, at `q`: while the
    /// points are few enough to scan and none was inserted since that query, its distances say
    /// which points can lie in the disk, and only those are measured again. The points visited
    /// are those [`Self::within`] visits (in index order while the points are scanned).
    pub fn within_after_nearest(
        &mut self,
        q: DVec2,
        p: DVec2,
        r: f64,
        visit: impl FnMut(u32, f64),
    ) {
        if self.points.len() <= LINEAR_LIMIT {
            return self.screen.within_after(&self.points, q, p, r, visit);
        }
        self.within(p, r, visit)
    }

    /// The `k` points nearest to `q`, nearest first, as `(distance, index)` in `out` (cleared
    /// first). Fewer when the grid holds fewer. (Mutable for the reason [`Self::nearest`] is.)
    pub fn k_nearest(&mut self, q: DVec2, k: usize, out: &mut Vec<(f64, u32)>) {
        out.clear();
        if k == 0 {
            return;
        }
        if self.points.len() <= LINEAR_LIMIT_K {
            for (i, p) in self.points.iter().enumerate() {
                offer(out, k, ((*p - q).length_squared(), i as u32));
            }
        } else {
            self.file_pending();
            let kth = std::cell::Cell::new(f64::INFINITY);
            let points = &self.points;
            self.scan(
                q,
                |i| {
                    offer(out, k, ((points[i as usize] - q).length_squared(), i));
                    if out.len() == k {
                        kth.set(out[k - 1].0);
                    }
                },
                |reach| kth.get() < reach * reach,
            );
        }
        for c in out.iter_mut() {
            c.0 = c.0.sqrt();
        }
    }
}

/// Keeps `out` the `k` smallest `(squared distance, index)` pairs offered so far, sorted.
#[inline]
fn offer(out: &mut Vec<(f64, u32)>, k: usize, candidate: (f64, u32)) {
    if out.len() == k && candidate >= out[k - 1] {
        return;
    }
    let at = out.partition_point(|c| *c < candidate);
    out.insert(at, candidate);
    out.truncate(k);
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
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        // A wide box, a thin strip, and points clustered in one corner of a big box.
        for (min, max, spread) in [
            ((-5.0, 0.0), (15.0, 8.0), 1.0),
            ((0.0, 0.0), (100.0, 0.5), 1.0),
            ((0.0, 0.0), (100.0, 100.0), 0.05),
        ] {
            let bounds = Aabb::new(DVec2::new(min.0, min.1), DVec2::new(max.0, max.1));
            let mut grid = PointGrid::new(&bounds);
            let mut out = Vec::new();
            for n in 0..1500 {
                let p = bounds.min
                    + bounds.size() * spread * DVec2::new(rng.random::<f64>(), rng.random::<f64>());
                // Queries inside and outside the bounds.
                let q = bounds.min
                    + bounds.size()
                        * DVec2::new(rng.random_range(-0.5..1.5), rng.random_range(-0.5..1.5));
                if n > 0 && (n < 100 || n % 37 == 0) {
                    let r = bounds.size().max_element() * 0.1;
                    let mut found = Vec::new();
                    grid.within(q, r, |i, _| found.push(i));
                    found.sort_unstable();
                    let want: Vec<u32> = (0..grid.len() as u32)
                        .filter(|&i| (grid.points()[i as usize] - q).length() <= r)
                        .collect();
                    assert_eq!(found, want, "{bounds:?}, n {n}");
                    let want = brute_k(grid.points(), q, 1)[0];
                    assert_eq!(grid.nearest(q), Some((want.1, want.0)), "{bounds:?}, n {n}");
                    // The clearance is the runner-up's distance (to the screen's tolerance) while
                    // the points are scanned, the nearest's past that.
                    let runner_up = brute_k(grid.points(), q, 2)
                        .get(1)
                        .map_or(f64::INFINITY, |c| c.0);
                    let (i, d, clearance) = grid.nearest_with_clearance(q).unwrap();
                    assert_eq!((i, d), (want.1, want.0), "{bounds:?}, n {n}");
                    if grid.len() <= LINEAR_LIMIT {
                        assert_clearance(&grid, q, clearance, runner_up);
                    } else {
                        assert_eq!(clearance, d, "{bounds:?}, n {n}");
                    }
                    grid.k_nearest(q, 7, &mut out);
                    assert_eq!(out, brute_k(grid.points(), q, 7), "{bounds:?}, n {n}");
                }
                grid.insert(p);
            }
            assert!(grid.head.len() > 64, "the grid refined itself");
        }
    }

    #[test]
    fn ties_go_to_the_earliest_point() {
        let bounds = Aabb::new(DVec2::ZERO, DVec2::splat(10.0));
        let mut grid = PointGrid::new(&bounds);
        assert_eq!(grid.nearest(DVec2::ZERO), None);
        grid.insert(DVec2::new(6.0, 5.0));
        grid.insert(DVec2::new(4.0, 5.0));
        grid.insert(DVec2::new(6.0, 5.0));
        assert_eq!(grid.nearest(DVec2::new(5.0, 5.0)), Some((0, 1.0)));
        assert_eq!(grid.nearest(DVec2::new(6.0, 5.0)), Some((0, 0.0)));
        // Several equal distances further on: 3, 6 and 9 tie.
        for x in [9.0, 9.0, 9.0, 3.0, 1.0, 9.0, 3.0, 9.0, 9.0, 3.0] {
            grid.insert(DVec2::new(x, 0.0));
        }
        assert_eq!(grid.nearest(DVec2::new(3.0, 0.0)), Some((6, 0.0)));
        assert_eq!(grid.nearest(DVec2::new(2.0, 0.0)), Some((6, 1.0)));
        // The runner-up of a tie is the tie's other point, at the same distance.
        assert_eq!(
            grid.nearest_with_clearance(DVec2::new(3.0, 0.0)),
            Some((6, 0.0, 0.0))
        );
        assert_eq!(
            grid.nearest_with_clearance(DVec2::new(5.0, 5.0)),
            Some((0, 1.0, 1.0))
        );
        let q = DVec2::new(1.0, 0.0);
        let (i, d, clearance) = grid.nearest_with_clearance(q).unwrap();
        assert_eq!((i, d), (7, 0.0));
        assert_clearance(&grid, q, clearance, 2.0);
    }

    /// `clearance` is at most `runner_up` and its square at most 2⁻¹⁸ S² less, S the points'
    /// largest offset from the bounds' centre on either axis plus both of `q`'s (twice the
    /// screen's tolerance, see `screen.rs`).
    fn assert_clearance(grid: &PointGrid, q: DVec2, clearance: f64, runner_up: f64) {
        let centre = grid.bounds.center();
        let offset = |p: DVec2| (p - centre).abs().max_element();
        let reach = grid.points().iter().map(|&p| offset(p)).fold(0.0, f64::max)
            + (q - centre).abs().element_sum();
        let slack = 2f64.powi(-18) * reach * reach;
        assert!(
            clearance <= runner_up && clearance * clearance >= runner_up * runner_up - slack,
            "clearance {clearance}, runner-up {runner_up}, slack {slack}"
        );
    }

    #[test]
    fn cell_count_is_capped() {
        let bounds = Aabb::new(DVec2::ZERO, DVec2::new(1e9, 1.0));
        let mut grid = PointGrid::new(&bounds);
        grid.layout(10 * MAX_CELLS);
        assert!(grid.nx * grid.ny <= MAX_CELLS);
    }
}
