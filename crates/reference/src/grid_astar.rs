//! Octile A* on an occupancy grid: the Moving AI convention, so its lengths reproduce the
//! published `.scen` optima.
//!
//! Moves go to the 8 neighbouring cells: a straight move costs 1, a diagonal √2, and a diagonal
//! move (dx, dy) is allowed only when both cells it passes between, (x + dx, y) and (x, y + dy),
//! are passable (no corner cutting). The heuristic is the octile distance, admissible and
//! consistent for these costs, so the first time the goal is taken from the queue its cost is
//! optimal.
//!
//! Design choice: a cost is counted as straight and diagonal moves, `(s, d)`, and compared as
//! `s + d·√2` only to order the queue; the length returned is computed once from the counts, so
//! it carries one rounding, not one per move. Cost O(cells · log cells) time, O(cells) memory.
//! The search runs on anything that says which cells are open ([`Cells`]): a Moving AI
//! [`GridMap`] or a scenario's [`Grid`].

use std::collections::BinaryHeap;
use std::f64::consts::SQRT_2;

use geometry::Grid;
use scenario::movingai::GridMap;

use crate::queue::{Entry, walk_back};

/// A grid A* can search: its size and which cells are open. Cells are (x, y) with
/// `0 ≤ x < width`, `0 ≤ y < height`; which way y counts does not matter to octile lengths.
pub trait Cells {
    /// Columns.
    fn width(&self) -> usize;
    /// Rows.
    fn height(&self) -> usize;
    /// Whether (x, y) is inside and passable.
    fn passable(&self, x: i64, y: i64) -> bool;
}

impl Cells for GridMap {
    fn width(&self) -> usize {
        self.width
    }
    fn height(&self) -> usize {
        self.height
    }
    fn passable(&self, x: i64, y: i64) -> bool {
        GridMap::passable(self, x, y)
    }
}

/// A geometry grid's cells as (column, row), rows from the bottom.
impl Cells for Grid {
    fn width(&self) -> usize {
        Grid::width(self)
    }
    fn height(&self) -> usize {
        Grid::height(self)
    }
    fn passable(&self, x: i64, y: i64) -> bool {
        (0..Grid::width(self) as i64).contains(&x)
            && (0..Grid::height(self) as i64).contains(&y)
            && !self.is_blocked(x, y)
    }
}

/// How a bounded search ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Search {
    /// The shortest path.
    Found(GridPath),
    /// Start or goal blocked, or no path joins them.
    NoPath,
    /// `stop` asked the search to end before it did.
    Stopped,
}

/// A shortest octile path: its length and its cells from start to goal.
#[derive(Clone, Debug, PartialEq)]
pub struct GridPath {
    /// `straight + diagonal · √2`.
    pub length: f64,
    /// The cells, (x, y) with y counting down from the top row, start and goal included.
    pub cells: Vec<(i64, i64)>,
}

/// The octile distance between two cells: the length of the shortest path on an empty grid.
pub fn octile_distance(a: (i64, i64), b: (i64, i64)) -> f64 {
    let (dx, dy) = ((a.0 - b.0).abs(), (a.1 - b.1).abs());
    let (long, short) = (dx.max(dy), dx.min(dy));
    (long - short) as f64 + short as f64 * SQRT_2
}

/// The shortest octile path from `start` to `goal`, or `None` when either is blocked or no path
/// joins them.
pub fn shortest_path(map: &impl Cells, start: (i64, i64), goal: (i64, i64)) -> Option<GridPath> {
    match search(map, start, goal, |_| false) {
        Search::Found(path) => Some(path),
        _ => None,
    }
}

/// The cell a search is about to expand.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Expanding {
    /// Cells expanded before this one.
    pub expanded: u64,
    /// The cell.
    pub cell: (i64, i64),
    /// The cell it was reached from (`None` for the start).
    pub parent: Option<(i64, i64)>,
}

/// [`shortest_path`] that asks `stop` before each expansion, with the cell about to be
/// expanded, and ends with [`Search::Stopped`] when it answers yes (the cell is then not
/// expanded).
pub fn search(
    map: &impl Cells,
    start: (i64, i64),
    goal: (i64, i64),
    mut stop: impl FnMut(Expanding) -> bool,
) -> Search {
    if !map.passable(start.0, start.1) || !map.passable(goal.0, goal.1) {
        return Search::NoPath;
    }
    let width = map.width() as i64;
    let index = |(x, y): (i64, i64)| (y * width + x) as usize;
    let cell_of = |i: usize| (i as i64 % width, i as i64 / width);
    let cells = map.width() * map.height();
    let mut expanded = 0u64;
    // Moves so far, straight and diagonal; u32::MAX where the cell is not reached yet.
    let mut moves = vec![(u32::MAX, u32::MAX); cells];
    let mut parent = vec![usize::MAX; cells];
    let mut closed = vec![false; cells];
    let cost = |(s, d): (u32, u32)| f64::from(s) + f64::from(d) * SQRT_2;
    let mut queue = BinaryHeap::new();
    moves[index(start)] = (0, 0);
    queue.push(Entry {
        estimate: octile_distance(start, goal),
        item: index(start),
    });
    while let Some(Entry { item: cell, .. }) = queue.pop() {
        if closed[cell] {
            continue;
        }
        let here = cell_of(cell);
        let from = (parent[cell] != usize::MAX).then(|| cell_of(parent[cell]));
        let expanding = Expanding {
            expanded,
            cell: here,
            parent: from,
        };
        if stop(expanding) {
            return Search::Stopped;
        }
        expanded += 1;
        closed[cell] = true;
        if here == goal {
            return Search::Found(GridPath {
                length: cost(moves[cell]),
                cells: walk_back(&parent, cell).into_iter().map(cell_of).collect(),
            });
        }
        for (dx, dy) in NEIGHBOURS {
            let next = (here.0 + dx, here.1 + dy);
            let diagonal = dx != 0 && dy != 0;
            if !map.passable(next.0, next.1)
                || (diagonal
                    && !(map.passable(here.0 + dx, here.1) && map.passable(here.0, here.1 + dy)))
            {
                continue;
            }
            let (s, d) = moves[cell];
            let step = if diagonal { (s, d + 1) } else { (s + 1, d) };
            let n = index(next);
            if !closed[n] && (moves[n].0 == u32::MAX || cost(step) < cost(moves[n])) {
                moves[n] = step;
                parent[n] = cell;
                queue.push(Entry {
                    estimate: cost(step) + octile_distance(next, goal),
                    item: n,
                });
            }
        }
    }
    Search::NoPath
}

/// The eight moves, straight ones first.
const NEIGHBOURS: [(i64, i64); 8] = [
    (1, 0),
    (-1, 0),
    (0, 1),
    (0, -1),
    (1, 1),
    (1, -1),
    (-1, 1),
    (-1, -1),
];

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn grid(rows: &[&str]) -> GridMap {
        let text = format!(
            "type octile\nheight {}\nwidth {}\nmap\n{}\n",
            rows.len(),
            rows[0].len(),
            rows.join("\n")
        );
        GridMap::parse(Path::new("t.map"), &text).unwrap()
    }

    #[test]
    fn an_empty_grid_gives_the_octile_distance() {
        let m = grid(&["......", "......", "......", "......"]);
        for (a, b) in [
            ((0, 0), (5, 3)),
            ((5, 0), (0, 0)),
            ((2, 2), (2, 2)),
            ((0, 3), (4, 0)),
        ] {
            let path = shortest_path(&m, a, b).unwrap();
            assert!(
                (path.length - octile_distance(a, b)).abs() < 1e-12,
                "{a:?} -> {b:?}"
            );
            assert_eq!((path.cells[0], *path.cells.last().unwrap()), (a, b));
        }
        assert_eq!(octile_distance((0, 0), (3, 1)), 2.0 + SQRT_2);
    }

    #[test]
    fn corners_are_not_cut() {
        // The diagonal from (0, 1) to (1, 0) passes between (0, 0) and (1, 1): (1, 1) is blocked,
        // so the path goes round through (0, 0): two straight moves.
        let m = grid(&["..", ".@"]);
        let path = shortest_path(&m, (0, 1), (1, 0)).unwrap();
        assert_eq!(path.length, 2.0);
        assert_eq!(path.cells, [(0, 1), (0, 0), (1, 0)]);
        // Blocked on both sides of the diagonal: no path at all.
        let closed = grid(&[".@", "@."]);
        assert_eq!(shortest_path(&closed, (0, 0), (1, 1)), None);
    }

    #[test]
    fn a_wall_is_walked_round_and_blocked_ends_fail() {
        let m = grid(&["....", ".@@.", "...."]);
        // From (0, 1) to (3, 1) round the wall: no diagonal may pass the wall's corners, so up,
        // three along the top, down: 5 straight moves.
        let path = shortest_path(&m, (0, 1), (3, 1)).unwrap();
        assert_eq!(path.length, 5.0);
        assert_eq!(path.cells.len(), 6);
        assert_eq!(shortest_path(&m, (1, 1), (3, 1)), None);
        assert_eq!(shortest_path(&m, (0, 0), (9, 0)), None);
    }

    /// A* against a second implementation: relaxing every move until nothing changes (no queue,
    /// no heuristic), on 200 random 12 x 9 grids with a quarter of the cells blocked.
    #[test]
    fn a_star_agrees_with_plain_relaxation() {
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let (w, h) = (12i64, 9i64);
        let mut reached = 0;
        for _ in 0..200 {
            let rows: Vec<String> = (0..h)
                .map(|_| {
                    (0..w)
                        .map(|_| if next() % 4 == 0 { '@' } else { '.' })
                        .collect()
                })
                .collect();
            let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
            let m = grid(&refs);
            let start = ((next() % w as u64) as i64, (next() % h as u64) as i64);
            let goal = ((next() % w as u64) as i64, (next() % h as u64) as i64);
            let relaxed = relax(&m, start).and_then(|d| d[(goal.1 * w + goal.0) as usize]);
            let found = shortest_path(&m, start, goal).map(|p| p.length);
            match (found, relaxed) {
                (Some(a), Some(b)) => {
                    assert!((a - b).abs() < 1e-9, "{start:?} -> {goal:?}: {a} vs {b}");
                    reached += 1;
                }
                (None, None) => {}
                other => panic!("{start:?} -> {goal:?}: {other:?}"),
            }
        }
        assert!(reached > 50, "only {reached} problems had a path");
    }

    /// Every cell's shortest octile distance from `start` by repeated relaxation.
    fn relax(m: &GridMap, start: (i64, i64)) -> Option<Vec<Option<f64>>> {
        if !m.passable(start.0, start.1) {
            return None;
        }
        let w = m.width as i64;
        let mut d: Vec<Option<f64>> = vec![None; m.width * m.height];
        d[(start.1 * w + start.0) as usize] = Some(0.0);
        let mut changed = true;
        while changed {
            changed = false;
            for y in 0..m.height as i64 {
                for x in 0..w {
                    let Some(here) = d[(y * w + x) as usize] else {
                        continue;
                    };
                    for (dx, dy) in NEIGHBOURS {
                        let (nx, ny) = (x + dx, y + dy);
                        let diagonal = dx != 0 && dy != 0;
                        let open = m.passable(nx, ny)
                            && (!diagonal || (m.passable(x + dx, y) && m.passable(x, y + dy)));
                        if !open {
                            continue;
                        }
                        let step = if diagonal { SQRT_2 } else { 1.0 };
                        let slot = &mut d[(ny * w + nx) as usize];
                        if slot.is_none_or(|old| here + step < old - 1e-12) {
                            *slot = Some(here + step);
                            changed = true;
                        }
                    }
                }
            }
        }
        Some(d)
    }
}
