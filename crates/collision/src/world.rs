//! The world a planner moves in: the bounds and the obstacles, with the collision queries planners
//! call.
//!
//! A point collides when it lies inside or on an obstacle, or outside the closed bounds; a segment
//! collides when any of its points does. Because the bounds are convex, a segment lies inside them
//! exactly when both its endpoints do, so the segment test is exact without sampling.
//!
//! Design choice: with many obstacles, a broad phase keeps queries cheap. A uniform grid (cells
//! about as wide as a typical obstacle) lists, per cell, the obstacles whose bounding box meets it;
//! a query tests exactly only the obstacles listed in the cells its segment passes through, so its
//! cost follows the obstacles near the segment, not their total number. Small worlds skip the
//! grid: testing a dozen circles directly is faster than any index, and faster still when the
//! disks are screened four at a time by their boxes (`CircleBatch`). Either way the final
//! verdict comes from the same exact predicates. Occupancy grids stay out of the broad phase:
//! each is one obstacle covering the whole map, already indexed by its own cells, so every query
//! asks it once directly.

use std::sync::OnceLock;

use glam::DVec2;

use crate::arcs::reach_of;
use crate::predicates::{CircleBatch, Intersects};
use geometry::arc::Arc;
use geometry::curve::{Curve, Placed};
use geometry::grid::Grid;
use geometry::primitives::Aabb;

use crate::segments::segment_intersects_aabb;
use geometry::shape::Obstacle;

/// From this many obstacles on, queries go through the broad-phase grid.
pub const BROAD_PHASE_MIN: usize = 32;

/// The free area is measured on a lattice of this many cell centres a side.
pub const FREE_AREA_LATTICE: usize = 128;

/// At most this many broad-phase cells.
const MAX_CELLS: usize = 1 << 18;

/// Bounds and obstacles, with a broad-phase index built once from them.
#[derive(Clone, Debug)]
pub struct World {
    bounds: Aabb,
    obstacles: Vec<Obstacle>,
    /// The occupancy grids among the obstacles.
    grids: Vec<Grid>,
    /// Every other obstacle, which the broad phase indexes.
    shapes: Vec<Obstacle>,
    index: Option<ObstacleGrid>,
    /// Without the broad phase: the disks, batched for the segment test, and every other obstacle.
    circles: CircleBatch,
    others: Vec<Obstacle>,
    /// The free area, measured on first use ([`World::free_area`]).
    free_area: OnceLock<f64>,
}

impl PartialEq for World {
    /// Worlds are equal when their bounds and obstacles are; the index follows from those.
    fn eq(&self, other: &Self) -> bool {
        self.bounds == other.bounds && self.obstacles == other.obstacles
    }
}

/// Per cell, the obstacles whose bounding box meets the cell (compressed rows: the obstacles of
/// cell `c` are `items[starts[c]..starts[c + 1]]`).
#[derive(Clone, Debug)]
struct ObstacleGrid {
    origin: DVec2,
    cell: f64,
    nx: usize,
    ny: usize,
    starts: Vec<u32>,
    items: Vec<u32>,
}

impl ObstacleGrid {
    fn new(bounds: &Aabb, obstacles: &[Obstacle]) -> Self {
        let size = bounds.size();
        let typical = obstacles
            .iter()
            .map(|o| o.bbox().size().max_element())
            .sum::<f64>()
            / obstacles.len() as f64;
        let mut cell = typical
            .max(size.max_element() / 4096.0)
            .max(f64::MIN_POSITIVE);
        let dims = |cell: f64| {
            (
                ((size.x / cell).ceil() as usize).max(1),
                ((size.y / cell).ceil() as usize).max(1),
            )
        };
        let (mut nx, mut ny) = dims(cell);
        while nx * ny > MAX_CELLS {
            cell *= 1.25;
            (nx, ny) = dims(cell);
        }
        let mut grid = Self {
            origin: bounds.min,
            cell,
            nx,
            ny,
            starts: Vec::new(),
            items: Vec::new(),
        };
        let mut counts = vec![0u32; nx * ny + 1];
        for o in obstacles {
            grid.for_cells(&o.bbox(), |c| counts[c] += 1);
        }
        let mut total = 0;
        for c in counts.iter_mut() {
            let n = *c;
            *c = total;
            total += n;
        }
        let mut fill = counts.clone();
        let mut items = vec![0u32; total as usize];
        for (i, o) in obstacles.iter().enumerate() {
            grid.for_cells(&o.bbox(), |c| {
                items[fill[c] as usize] = i as u32;
                fill[c] += 1;
            });
        }
        grid.starts = counts;
        grid.items = items;
        grid
    }

    /// The range of cell indices, clamped to the grid, that the box `b` spans.
    fn span(&self, b: &Aabb) -> (usize, usize, usize, usize) {
        let cell = |v: f64, o: f64, n: usize| (((v - o) / self.cell).max(0.0) as usize).min(n - 1);
        (
            cell(b.min.x, self.origin.x, self.nx),
            cell(b.min.y, self.origin.y, self.ny),
            cell(b.max.x, self.origin.x, self.nx),
            cell(b.max.y, self.origin.y, self.ny),
        )
    }

    fn for_cells(&self, b: &Aabb, mut f: impl FnMut(usize)) {
        let (x0, y0, x1, y1) = self.span(b);
        for y in y0..=y1 {
            for x in x0..=x1 {
                f(y * self.nx + x);
            }
        }
    }

    /// Cell `(x, y)` as a closed box, widened by a hair so that rounding in the cell arithmetic
    /// can never leave a point of the segment outside every cell it is filed under.
    fn cell_box(&self, x: usize, y: usize) -> Aabb {
        let min = self.origin + DVec2::new(x as f64, y as f64) * self.cell;
        let hair = DVec2::splat(self.cell * 1e-9);
        Aabb::new(min - hair, min + DVec2::splat(self.cell) + hair)
    }

    fn in_cell(&self, c: usize) -> &[u32] {
        &self.items[self.starts[c] as usize..self.starts[c + 1] as usize]
    }
}

impl World {
    /// A world of `bounds` and `obstacles`; builds the broad phase when there are many obstacles.
    pub fn new(bounds: Aabb, obstacles: Vec<Obstacle>) -> Self {
        let (grids, shapes): (Vec<&Obstacle>, Vec<&Obstacle>) = obstacles
            .iter()
            .partition(|o| matches!(o, Obstacle::Grid(_)));
        let grids = grids
            .into_iter()
            .filter_map(|o| match o {
                Obstacle::Grid(g) => Some(g.clone()),
                _ => None,
            })
            .collect();
        let shapes: Vec<Obstacle> = shapes.into_iter().cloned().collect();
        let index = (shapes.len() >= BROAD_PHASE_MIN).then(|| ObstacleGrid::new(&bounds, &shapes));
        let (circles, others) = if index.is_some() {
            (CircleBatch::default(), Vec::new())
        } else {
            let circles = CircleBatch::new(shapes.iter().filter_map(|o| match o {
                Obstacle::Circle(c) => Some(c),
                _ => None,
            }));
            let others = shapes
                .iter()
                .filter(|o| !matches!(o, Obstacle::Circle(_)))
                .cloned()
                .collect();
            (circles, others)
        };
        Self {
            bounds,
            obstacles,
            grids,
            shapes,
            index,
            circles,
            others,
            free_area: OnceLock::new(),
        }
    }

    /// This world with its free area given instead of measured: for a map frozen in time,
    /// whose obstacles keep the shapes of one already measured.
    pub fn with_free_area(self, area: f64) -> Self {
        let free_area = OnceLock::new();
        free_area.get_or_init(|| area);
        Self { free_area, ..self }
    }

    /// The area of the free space: the bounds' area times the share of a lattice of
    /// [`FREE_AREA_LATTICE`]² cell centres that [`World::point_free`] finds free. Deterministic,
    /// measured once per world on first use (`planner_core::Problem::new` asks for it, so no
    /// trial pays for it); the measure Karaman and Frazzoli's neighbourhood constants need.
    pub fn free_area(&self) -> f64 {
        *self.free_area.get_or_init(|| {
            let (min, size) = (self.bounds.min, self.bounds.size());
            let n = FREE_AREA_LATTICE;
            let cell = size / n as f64;
            let free = (0..n * n)
                .filter(|i| {
                    let (x, y) = ((i % n) as f64 + 0.5, (i / n) as f64 + 0.5);
                    self.point_free(min + DVec2::new(x, y) * cell)
                })
                .count();
            size.x * size.y * free as f64 / (n * n) as f64
        })
    }

    /// The closed region a path must stay in.
    pub fn bounds(&self) -> &Aabb {
        &self.bounds
    }

    /// The obstacles, each a closed set, in scenario order.
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// Whether `p` is inside the bounds and touches no obstacle.
    pub fn point_free(&self, p: DVec2) -> bool {
        if !self.bounds.contains(p) || self.grids.iter().any(|g| g.contains(p)) {
            return false;
        }
        match &self.index {
            None => !self.shapes.iter().any(|o| o.contains(p)),
            Some(grid) => {
                let mut hit = false;
                grid.for_cells(&Aabb::new(p, p), |c| {
                    hit = hit
                        || grid
                            .in_cell(c)
                            .iter()
                            .any(|&i| self.shapes[i as usize].contains(p));
                });
                !hit
            }
        }
    }

    /// Whether the closed segment `a b` stays inside the bounds and touches no obstacle.
    #[inline]
    pub fn segment_free(&self, a: DVec2, b: DVec2) -> bool {
        if !self.bounds.contains(a)
            || !self.bounds.contains(b)
            || self
                .grids
                .iter()
                .any(|g| crate::grid::meets_segment(g, a, b))
        {
            return false;
        }
        match &self.index {
            None => {
                !self.circles.meets_segment(a, b)
                    && !self.others.iter().any(|o| o.intersects_segment(a, b))
            }
            Some(grid) => {
                let (x0, y0, x1, y1) = grid.span(&Aabb::around(&[a, b]));
                for y in y0..=y1 {
                    for x in x0..=x1 {
                        let c = y * grid.nx + x;
                        let candidates = grid.in_cell(c);
                        if candidates.is_empty()
                            || !segment_intersects_aabb(a, b, &grid.cell_box(x, y))
                        {
                            continue;
                        }
                        if candidates
                            .iter()
                            .any(|&i| self.shapes[i as usize].intersects_segment(a, b))
                        {
                            return false;
                        }
                    }
                }
                true
            }
        }
    }

    /// Whether the closed arc stays inside the bounds and touches no obstacle.
    pub fn arc_free(&self, arc: &Arc) -> bool {
        let bbox = arc.bbox();
        if !self.bounds.contains(bbox.min)
            || !self.bounds.contains(bbox.max)
            || self.grids.iter().any(|g| crate::grid::meets_arc(g, arc))
        {
            return false;
        }
        match &self.index {
            None => !self.shapes.iter().any(|o| o.intersects_arc(arc)),
            Some(grid) => {
                let mut hit = false;
                grid.for_cells(&reach_of(arc), |c| {
                    hit = hit
                        || grid
                            .in_cell(c)
                            .iter()
                            .any(|&i| self.shapes[i as usize].intersects_arc(arc));
                });
                !hit
            }
        }
    }

    /// Whether every piece of the curve is free: its segments by [`Self::segment_free`], its
    /// arcs by [`Self::arc_free`]; an empty curve by its start point.
    pub fn curve_free(&self, curve: &Curve) -> bool {
        let mut pieces = 0;
        let free = curve.placed().all(|piece| {
            pieces += 1;
            match piece {
                Placed::Segment(a, b) => self.segment_free(a, b),
                Placed::Arc(arc) => self.arc_free(&arc),
            }
        });
        if pieces == 0 {
            self.point_free(curve.start().position)
        } else {
            free
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    use geometry::sampling::uniform_point;
    use geometry::seed::trial_rng;
    use scenario::generate::random_obstacle;

    fn world() -> World {
        World::new(
            Aabb::new(DVec2::ZERO, DVec2::splat(10.0)),
            vec![Obstacle::circle(DVec2::new(5.0, 5.0), 1.0)],
        )
    }

    #[test]
    fn bounds_are_closed_and_part_of_the_test() {
        let w = world();
        assert!(w.point_free(DVec2::new(0.0, 10.0)));
        assert!(!w.point_free(DVec2::new(-1e-9, 5.0)));
        assert!(w.segment_free(DVec2::new(0.0, 0.0), DVec2::new(10.0, 0.0)));
        assert!(!w.segment_free(DVec2::new(1.0, 1.0), DVec2::new(11.0, 1.0)));
    }

    #[test]
    fn obstacles_block_points_and_segments() {
        let w = world();
        assert!(!w.point_free(DVec2::new(5.0, 6.0)));
        assert!(!w.segment_free(DVec2::new(0.0, 6.0), DVec2::new(10.0, 6.0)));
        assert!(w.segment_free(DVec2::new(0.0, 6.5), DVec2::new(10.0, 6.5)));
    }

    /// The free area is exact where every cell lies wholly free or blocked (an empty world, a
    /// rectangle on cell edges) and, for a disk, off the exact 100 − π r² by less than the area
    /// of the cells its boundary crosses (perimeter × cell diagonal).
    #[test]
    fn free_area_is_the_measure_of_the_free_space() {
        let bounds = Aabb::new(DVec2::ZERO, DVec2::splat(12.8));
        assert_eq!(World::new(bounds, Vec::new()).free_area(), 12.8 * 12.8);
        let cell = 12.8 / FREE_AREA_LATTICE as f64;
        let rect = Obstacle::rect(DVec2::splat(10.0 * cell), DVec2::splat(50.0 * cell));
        let want = 12.8 * 12.8 - (40.0 * cell) * (40.0 * cell);
        assert!((World::new(bounds, vec![rect]).free_area() - want).abs() < 1e-9);
        let w = world();
        let exact = 100.0 - PI;
        let cell_diagonal = 10.0 / FREE_AREA_LATTICE as f64 * 2f64.sqrt();
        let error = (w.free_area() - exact).abs();
        assert!(error < 2.0 * PI * cell_diagonal, "error {error}");
        assert!(error > 0.0, "a disk is not a union of cells");
    }

    /// Below the broad phase, the disks' box screen and the other obstacles' own tests together
    /// answer as testing every obstacle does, in worlds of mixed kinds up to the last count
    /// before the broad phase; both answers occur, so the comparison tests something.
    #[test]
    fn small_worlds_agree_with_brute_force() {
        let bounds = Aabb::new(DVec2::ZERO, DVec2::splat(100.0));
        let mut rng = trial_rng(10);
        for count in [1, 4, 12, BROAD_PHASE_MIN - 1] {
            let obstacles: Vec<Obstacle> = (0..count)
                .map(|_| random_obstacle(&mut rng, &bounds, 12.0))
                .collect();
            let w = World::new(bounds, obstacles.clone());
            assert!(w.index.is_none());
            let mut blocked = 0;
            for _ in 0..3000 {
                let a = uniform_point(&mut rng, &bounds);
                let b = a.move_towards(uniform_point(&mut rng, &bounds), 10.0);
                let brute = !obstacles.iter().any(|o| o.intersects_segment(a, b));
                assert_eq!(w.segment_free(a, b), brute, "{count} obstacles, {a} -> {b}");
                blocked += usize::from(!brute);
            }
            assert!(
                0 < blocked && blocked < 3000,
                "{count} obstacles, {blocked} blocked"
            );
        }
    }

    /// The broad phase changes the cost, never the answer: it agrees with testing every obstacle.
    #[test]
    fn broad_phase_agrees_with_brute_force() {
        let bounds = Aabb::new(DVec2::ZERO, DVec2::splat(100.0));
        let mut rng = trial_rng(9);
        for count in [BROAD_PHASE_MIN, 200, 2000] {
            let obstacles: Vec<Obstacle> = (0..count)
                .map(|_| random_obstacle(&mut rng, &bounds, 3.0))
                .collect();
            let w = World::new(bounds, obstacles.clone());
            assert!(w.index.is_some());
            for _ in 0..3000 {
                let a = uniform_point(&mut rng, &bounds);
                // Short, long and degenerate segments.
                let b = match uniform_point(&mut rng, &Aabb::new(DVec2::ZERO, DVec2::splat(3.0))).x
                    as u32
                {
                    0 => a + (uniform_point(&mut rng, &bounds) - a) * 0.05,
                    1 => uniform_point(&mut rng, &bounds),
                    _ => a,
                };
                let brute = !obstacles.iter().any(|o| o.intersects_segment(a, b));
                assert_eq!(w.segment_free(a, b), brute, "{count} obstacles, {a} -> {b}");
                let brute_point = !obstacles.iter().any(|o| o.contains(a));
                assert_eq!(w.point_free(a), brute_point);
            }
        }
    }
}
