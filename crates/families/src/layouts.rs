//! The five static families' layouts: what each draws from its options and a generator.
//!
//! Every coordinate goes through `rounded` before it is compared with anything, so the checks
//! here hold for the written file. Walls are rectangles (merged along a line where they meet),
//! the bug trap one non-convex polygon.

use std::f64::consts::PI;

use geometry::sampling::uniform;
use geometry::{Aabb, ChaCha8Rng, DVec2, Obstacle, Polygon};

use crate::{Family, Layout, Options, Param, round, rounded};

pub(crate) const fn param(
    name: &'static str,
    default: f64,
    min: f64,
    max: f64,
    help: &'static str,
) -> Param {
    Param {
        name,
        default,
        min,
        max,
        whole: false,
        help,
    }
}

pub(crate) const fn count(name: &'static str, default: f64, max: f64, help: &'static str) -> Param {
    Param {
        name,
        default,
        min: 1.0,
        max,
        whole: true,
        help,
    }
}

pub(crate) const TOLERANCE: Param = param(
    "goal_tolerance",
    0.5,
    1e-6,
    1e3,
    "radius of the goal region",
);
const SIDE: f64 = 1e4;

pub(crate) const FOREST: Family = Family {
    name: "forest",
    about: "disks of random radii, a minimum gap apart, covering a set share of the map",
    params: &[
        param(
            "density",
            0.2,
            0.0,
            0.5,
            "share of the map's area the disks cover",
        ),
        param("radius_min", 0.5, 0.01, 1e3, "smallest disk radius"),
        param("radius_max", 1.5, 0.01, 1e3, "largest disk radius"),
        param(
            "gap",
            0.2,
            0.0,
            1e3,
            "least free space between two disks, a disk and the map's edge, the start or goal",
        ),
        param("width", 30.0, 1.0, SIDE, "map width"),
        param("height", 30.0, 1.0, SIDE, "map height"),
        TOLERANCE,
    ],
    layout: forest,
};

pub(crate) const PASSAGE: Family = Family {
    name: "passage",
    about: "evenly spaced walls across the map, each with one gap at a random height",
    params: &[
        count("walls", 3.0, 100.0, "walls between start and goal"),
        param("gap_width", 1.0, 1e-3, 1e3, "width of each wall's gap"),
        param("thickness", 0.5, 1e-3, 1e3, "wall thickness"),
        param("width", 30.0, 1.0, SIDE, "map width"),
        param("height", 20.0, 1.0, SIDE, "map height"),
        TOLERANCE,
    ],
    layout: passage,
};

pub(crate) const BUGTRAP: Family = Family {
    name: "bugtrap",
    about: "a U-shaped trap whose mouth faces the start, the goal behind its back",
    params: &[
        param(
            "trap_width",
            8.0,
            0.1,
            1e3,
            "inner width of the trap's mouth",
        ),
        param("trap_depth", 6.0, 0.1, 1e3, "inner depth of the trap"),
        param("thickness", 0.5, 1e-3, 1e3, "wall thickness"),
        param("width", 30.0, 1.0, SIDE, "map width"),
        param("height", 20.0, 1.0, SIDE, "map height"),
        TOLERANCE,
    ],
    layout: bugtrap,
};

pub(crate) const MAZE: Family = Family {
    name: "maze",
    about: "a perfect maze (one path between any two cells), start and goal in opposite corners",
    params: &[
        count("cells_x", 10.0, 200.0, "cells across"),
        count("cells_y", 10.0, 200.0, "cells up"),
        param("cell", 2.0, 0.01, 1e3, "cell side"),
        param("wall", 0.2, 1e-3, 1e3, "wall thickness"),
        TOLERANCE,
    ],
    layout: maze,
};

pub(crate) const ROOMS: Family = Family {
    name: "rooms",
    about: "a grid of square rooms, each wall between two rooms with one door",
    params: &[
        count("rooms_x", 4.0, 100.0, "rooms across"),
        count("rooms_y", 3.0, 100.0, "rooms up"),
        param("room", 6.0, 0.1, 1e3, "room side"),
        param("door", 1.0, 1e-3, 1e3, "door width"),
        param("wall", 0.3, 1e-3, 1e3, "wall thickness"),
        TOLERANCE,
    ],
    layout: rooms,
};

pub(crate) fn bounds(width: f64, height: f64) -> Aabb {
    Aabb::new(DVec2::ZERO, rounded(DVec2::new(width, height)))
}

fn rect(min: DVec2, max: DVec2) -> Obstacle {
    Obstacle::rect(rounded(min), rounded(max))
}

/// Disks drawn one by one, each kept when it keeps the gap to everything, until they cover the
/// density asked for.
fn forest(o: &Options, rng: &mut ChaCha8Rng) -> Result<Layout, String> {
    let (r_min, r_max, gap) = (o.get("radius_min"), o.get("radius_max"), o.get("gap"));
    if r_min > r_max {
        return Err(format!("radius_min {r_min} exceeds radius_max {r_max}"));
    }
    let map = bounds(o.get("width"), o.get("height"));
    let size = map.max - map.min;
    let (start, goal) = ends(&map);
    if 2.0 * (r_max + gap) > size.min_element() {
        return Err(format!(
            "disks of radius {r_max} with gap {gap} do not fit the map"
        ));
    }
    let target = o.get("density") * size.x * size.y;
    let (mut covered, mut disks) = (0.0, Vec::<(DVec2, f64)>::new());
    const DRAWS: u32 = 200_000;
    for _ in 0..DRAWS {
        if covered >= target {
            break;
        }
        let r = round(uniform(rng, r_min, r_max));
        let reach = r + gap;
        let c = rounded(DVec2::new(
            uniform(rng, reach, size.x - reach),
            uniform(rng, reach, size.y - reach),
        ));
        let clear = |p: DVec2, room: f64| (c - p).length() > room;
        if clear(start, reach)
            && clear(goal, reach)
            && disks.iter().all(|&(d, s)| clear(d, reach + s))
        {
            disks.push((c, r));
            covered += PI * r * r;
        }
    }
    if covered < target {
        return Err(format!(
            "density {} not reached in {DRAWS} draws ({:.3} covered); lower the density or the \
             gap, or widen the radius range",
            o.get("density"),
            covered / (size.x * size.y)
        ));
    }
    Ok(Layout {
        speed: None,
        motions: Vec::new(),
        bounds: map,
        start,
        goal,
        obstacles: disks
            .into_iter()
            .map(|(c, r)| Obstacle::circle(c, r))
            .collect(),
    })
}

/// Start and goal at mid-height, a twentieth of the width in from the left and right edges.
pub(crate) fn ends(map: &Aabb) -> (DVec2, DVec2) {
    let size = map.max - map.min;
    let inset = size.x / 20.0;
    (
        rounded(DVec2::new(inset, size.y / 2.0)),
        rounded(DVec2::new(size.x - inset, size.y / 2.0)),
    )
}

fn passage(o: &Options, rng: &mut ChaCha8Rng) -> Result<Layout, String> {
    let (walls, gap, t) = (o.count("walls"), o.get("gap_width"), o.get("thickness"));
    let map = bounds(o.get("width"), o.get("height"));
    let size = map.max;
    let (start, goal) = ends(&map);
    let spacing = size.x / (walls + 1) as f64;
    if spacing - t / 2.0 <= start.x || gap + 2.0 * t > size.y {
        return Err(format!(
            "{walls} walls {t} thick with gaps of {gap} do not fit a {} x {} map",
            size.x, size.y
        ));
    }
    let mut obstacles = Vec::new();
    for k in 1..=walls {
        let x = spacing * k as f64;
        let y = uniform(rng, t, size.y - t - gap);
        obstacles.push(rect(
            DVec2::new(x - t / 2.0, 0.0),
            DVec2::new(x + t / 2.0, y),
        ));
        obstacles.push(rect(
            DVec2::new(x - t / 2.0, y + gap),
            DVec2::new(x + t / 2.0, size.y),
        ));
    }
    Ok(Layout {
        speed: None,
        motions: Vec::new(),
        bounds: map,
        start,
        goal,
        obstacles,
    })
}

/// The trap's back at a random place in the map's middle fifth, its height jittered.
fn bugtrap(o: &Options, rng: &mut ChaCha8Rng) -> Result<Layout, String> {
    let (mouth, depth, t) = (o.get("trap_width"), o.get("trap_depth"), o.get("thickness"));
    let map = bounds(o.get("width"), o.get("height"));
    let size = map.max;
    let outer = mouth + 2.0 * t;
    let room = (size.y - outer) / 2.0;
    let back = uniform(rng, 0.5, 0.6) * size.x;
    let (x0, x1) = (back - depth, back);
    if room <= 0.5 || x0 < 0.15 * size.x || x1 + t > 0.85 * size.x {
        return Err(format!(
            "a trap {mouth} wide and {depth} deep does not fit a {} x {} map with room round it",
            size.x, size.y
        ));
    }
    let cy = size.y / 2.0 + uniform(rng, -0.5, 0.5) * room;
    let (y0, y1) = (cy - mouth / 2.0, cy + mouth / 2.0);
    let outline = [
        (x0, y0 - t),
        (x1 + t, y0 - t),
        (x1 + t, y1 + t),
        (x0, y1 + t),
        (x0, y1),
        (x1, y1),
        (x1, y0),
        (x0, y0),
    ]
    .map(|(x, y)| rounded(DVec2::new(x, y)));
    let trap = Polygon::new(outline.to_vec()).map_err(|e| format!("trap outline: {e}"))?;
    Ok(Layout {
        speed: None,
        motions: Vec::new(),
        bounds: map,
        start: rounded(DVec2::new(0.08 * size.x, cy)),
        goal: rounded(DVec2::new(0.92 * size.x, cy)),
        obstacles: vec![Obstacle::Polygon(trap)],
    })
}

/// A perfect maze by the recursive backtracker (depth-first carving from cell (0, 0)).
fn maze(o: &Options, rng: &mut ChaCha8Rng) -> Result<Layout, String> {
    let (nx, ny, cell, wall) = (
        o.count("cells_x"),
        o.count("cells_y"),
        o.get("cell"),
        o.get("wall"),
    );
    if wall >= cell / 2.0 {
        return Err(format!(
            "walls {wall} thick leave no room in cells of {cell}"
        ));
    }
    if nx * ny < 2 {
        return Err("a maze needs at least two cells".to_string());
    }
    let mut carved = Carving::new(nx, ny);
    carved.carve(rng);
    let map = bounds(nx as f64 * cell, ny as f64 * cell);
    let half = wall / 2.0;
    let mut obstacles = Vec::new();
    // Walls east of column i, as runs of consecutive rows; then north of row j, by columns.
    for i in 0..nx - 1 {
        let x = (i + 1) as f64 * cell;
        for (j0, j1) in runs(ny, |j| carved.east[i * ny + j]) {
            let (y0, y1) = (j0 as f64 * cell, j1 as f64 * cell);
            obstacles.push(rect(
                DVec2::new(x - half, (y0 - half).max(0.0)),
                DVec2::new(x + half, (y1 + half).min(map.max.y)),
            ));
        }
    }
    for j in 0..ny - 1 {
        let y = (j + 1) as f64 * cell;
        for (i0, i1) in runs(nx, |i| carved.north[i * ny + j]) {
            let (x0, x1) = (i0 as f64 * cell, i1 as f64 * cell);
            obstacles.push(rect(
                DVec2::new((x0 - half).max(0.0), y - half),
                DVec2::new((x1 + half).min(map.max.x), y + half),
            ));
        }
    }
    let centre = |i: usize, j: usize| rounded(DVec2::new(i as f64 + 0.5, j as f64 + 0.5) * cell);
    Ok(Layout {
        speed: None,
        motions: Vec::new(),
        bounds: map,
        start: centre(0, 0),
        goal: centre(nx - 1, ny - 1),
        obstacles,
    })
}

/// The maximal runs `[a, b)` of indices below `n` where `present` holds.
fn runs(n: usize, present: impl Fn(usize) -> bool) -> Vec<(usize, usize)> {
    let mut found = Vec::new();
    let mut open = None;
    for k in 0..=n {
        match (open, k < n && present(k)) {
            (None, true) => open = Some(k),
            (Some(a), false) => {
                found.push((a, k));
                open = None;
            }
            _ => {}
        }
    }
    found
}

/// A maze's walls: `east[i·ny + j]` between cells (i, j) and (i+1, j), `north[i·ny + j]` between
/// (i, j) and (i, j+1).
struct Carving {
    nx: usize,
    ny: usize,
    east: Vec<bool>,
    north: Vec<bool>,
}

impl Carving {
    fn new(nx: usize, ny: usize) -> Self {
        Self {
            nx,
            ny,
            east: vec![true; nx * ny],
            north: vec![true; nx * ny],
        }
    }

    /// Carves a spanning tree of the cells, depth first, choosing among unvisited neighbours
    /// uniformly.
    fn carve(&mut self, rng: &mut ChaCha8Rng) {
        let (nx, ny) = (self.nx, self.ny);
        let mut visited = vec![false; nx * ny];
        let mut stack = vec![(0usize, 0usize)];
        visited[0] = true;
        while let Some(&(i, j)) = stack.last() {
            let mut next = Vec::with_capacity(4);
            if i > 0 && !visited[(i - 1) * ny + j] {
                next.push((i - 1, j));
            }
            if i + 1 < nx && !visited[(i + 1) * ny + j] {
                next.push((i + 1, j));
            }
            if j > 0 && !visited[i * ny + j - 1] {
                next.push((i, j - 1));
            }
            if j + 1 < ny && !visited[i * ny + j + 1] {
                next.push((i, j + 1));
            }
            if next.is_empty() {
                stack.pop();
                continue;
            }
            let pick = ((uniform(rng, 0.0, 1.0) * next.len() as f64) as usize).min(next.len() - 1);
            let (a, b) = next[pick];
            match (a.cmp(&i), b.cmp(&j)) {
                (std::cmp::Ordering::Less, _) => self.east[a * ny + b] = false,
                (std::cmp::Ordering::Greater, _) => self.east[i * ny + j] = false,
                (_, std::cmp::Ordering::Less) => self.north[a * ny + b] = false,
                _ => self.north[i * ny + j] = false,
            }
            visited[a * ny + b] = true;
            stack.push((a, b));
        }
    }
}

/// Every wall between two rooms, split round one door at a random place along it.
fn rooms(o: &Options, rng: &mut ChaCha8Rng) -> Result<Layout, String> {
    let (nx, ny, room) = (o.count("rooms_x"), o.count("rooms_y"), o.get("room"));
    let (door, wall) = (o.get("door"), o.get("wall"));
    if door + 2.0 * wall > room {
        return Err(format!(
            "a door {door} wide in walls {wall} thick does not fit rooms of {room}"
        ));
    }
    if nx * ny < 2 {
        return Err("rooms need at least two rooms".to_string());
    }
    let map = bounds(nx as f64 * room, ny as f64 * room);
    let half = wall / 2.0;
    let mut obstacles = Vec::new();
    // A wall along `along` from `a` to `b` at `across`, with a door; `vertical` says which axis.
    let mut wall_with_door = |across: f64, a: f64, b: f64, end: f64, vertical: bool| {
        let d = uniform(rng, a + wall, b - wall - door);
        for (lo, hi) in [((a - half).max(0.0), d), (d + door, (b + half).min(end))] {
            let (min, max) = if vertical {
                (DVec2::new(across - half, lo), DVec2::new(across + half, hi))
            } else {
                (DVec2::new(lo, across - half), DVec2::new(hi, across + half))
            };
            obstacles.push(rect(min, max));
        }
    };
    for i in 1..nx {
        for j in 0..ny {
            let (a, b) = (j as f64 * room, (j + 1) as f64 * room);
            wall_with_door(i as f64 * room, a, b, map.max.y, true);
        }
    }
    for j in 1..ny {
        for i in 0..nx {
            let (a, b) = (i as f64 * room, (i + 1) as f64 * room);
            wall_with_door(j as f64 * room, a, b, map.max.x, false);
        }
    }
    let centre = |i: usize, j: usize| rounded(DVec2::new(i as f64 + 0.5, j as f64 + 0.5) * room);
    Ok(Layout {
        speed: None,
        motions: Vec::new(),
        bounds: map,
        start: centre(0, 0),
        goal: centre(nx - 1, ny - 1),
        obstacles,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use geometry::seed::trial_rng;

    /// A perfect maze is a spanning tree of its cells: `cells − 1` open walls, all connected.
    #[test]
    fn the_backtracker_carves_a_spanning_tree() {
        for seed in 0..20 {
            let (nx, ny) = (3 + seed as usize % 5, 2 + seed as usize % 7);
            let mut c = Carving::new(nx, ny);
            c.carve(&mut trial_rng(seed));
            let open_east = (0..nx - 1)
                .flat_map(|i| (0..ny).map(move |j| (i, j)))
                .filter(|&(i, j)| !c.east[i * ny + j]);
            let open_north = (0..nx)
                .flat_map(|i| (0..ny - 1).map(move |j| (i, j)))
                .filter(|&(i, j)| !c.north[i * ny + j]);
            let edges: Vec<((usize, usize), (usize, usize))> = open_east
                .map(|(i, j)| ((i, j), (i + 1, j)))
                .chain(open_north.map(|(i, j)| ((i, j), (i, j + 1))))
                .collect();
            assert_eq!(edges.len(), nx * ny - 1, "seed {seed}");
            // Union-find: a tree's edges never close a cycle, so every union joins two sets.
            let mut parent: Vec<usize> = (0..nx * ny).collect();
            fn root(p: &mut [usize], mut x: usize) -> usize {
                while p[x] != x {
                    x = p[x];
                }
                x
            }
            for ((a, b), (c2, d)) in edges {
                let (x, y) = (
                    root(&mut parent, a * ny + b),
                    root(&mut parent, c2 * ny + d),
                );
                assert_ne!(x, y, "seed {seed}: a cycle");
                parent[x] = y;
            }
        }
    }

    #[test]
    fn runs_are_maximal() {
        let walls = [true, true, false, true, false, false, true];
        assert_eq!(runs(7, |k| walls[k]), vec![(0, 2), (3, 4), (6, 7)]);
        assert_eq!(runs(3, |_| false), vec![]);
    }
}
