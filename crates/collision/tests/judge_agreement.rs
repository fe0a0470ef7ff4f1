//! The planners' fast predicates against the judge's plain ones: two implementations of every
//! segment and arc test, which must give the same verdict on every case.
//!
//! For each obstacle kind (circle, rectangle, polygon, grid), at least 10^5 segment cases and
//! 10^5 arc cases, a third of them random and the rest the special cases where an implementation
//! is most likely to go wrong: segments tangent to a disk or along a box's edge, ending exactly
//! on a boundary, through a corner or vertex, touching a disk's bounding box, of zero length;
//! arcs tangent to an edge or to a disk, half and full turns, tiny sweeps, both directions; for
//! grids, along cell edges and through the corners where blocked cells touch diagonally. The
//! constructed cases use small integers and Pythagorean triples, so "touching" is exact in
//! `f64` and both implementations must see it. A world-level check does the same through
//! [`World`] (its disk screen and its broad phase) on random maps.
//!
//! [`the_check_catches_a_broken_predicate`] keeps this honest: predicates with a deliberate
//! mistake (strict comparisons, a radius off by one part in 10^9) must disagree.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use collision::arcs::ArcTests;
use collision::{Intersects, World};
use geometry::arc::Arc;
use geometry::sampling::{uniform, uniform_point};
use geometry::seed::trial_rng;
use geometry::{Aabb, ChaCha8Rng, DVec2, Grid, Obstacle, Polygon};
use judge::predicates::{arc_inside_box, arc_meets, box_holds, segment_meets};
use scenario::generate::{random_obstacle, star_polygon};

/// Cases per obstacle kind, for segments and again for arcs.
const CASES: usize = 100_000;

fn v(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

/// A segment query: the obstacle and the two ends.
type SegmentCase = (Obstacle, DVec2, DVec2);

/// An arc query: the obstacle and the arc.
type ArcCase = (Obstacle, Arc);

/// The obstacle kinds, in the order the case generators number them.
const KINDS: [&str; 4] = ["circle", "rect", "polygon", "grid"];

/// The lattice points on the circle of radius 5 about the origin (3-4-5 triangles).
const ON_FIVE: [(f64, f64); 12] = [
    (5.0, 0.0),
    (-5.0, 0.0),
    (0.0, 5.0),
    (0.0, -5.0),
    (3.0, 4.0),
    (-3.0, 4.0),
    (3.0, -4.0),
    (-3.0, -4.0),
    (4.0, 3.0),
    (-4.0, 3.0),
    (4.0, -3.0),
    (-4.0, -3.0),
];

/// A small integer in `[lo, hi]`.
fn int(rng: &mut ChaCha8Rng, lo: i32, hi: i32) -> f64 {
    (lo + (uniform(rng, 0.0, f64::from(hi - lo + 1)) as i32).min(hi - lo)).into()
}

fn lattice_point(rng: &mut ChaCha8Rng) -> DVec2 {
    v(int(rng, -8, 8), int(rng, -8, 8))
}

fn area() -> Aabb {
    Aabb::new(v(-10.0, -10.0), v(10.0, 10.0))
}

/// An integer polygon: a star polygon's vertices rounded to the lattice, when still simple.
fn lattice_polygon(rng: &mut ChaCha8Rng) -> Obstacle {
    loop {
        let centre = lattice_point(rng);
        let (radius, vertices) = (uniform(rng, 2.0, 6.0), 3 + int(rng, 0, 5) as usize);
        let star = star_polygon(rng, centre, radius, vertices);
        let rounded = star.points().iter().map(|p| p.round()).collect();
        if let Ok(polygon) = Polygon::new(rounded) {
            return Obstacle::Polygon(polygon);
        }
    }
}

/// A grid of up to 12 x 12 cells of side `cell` from `origin`, about a third of them blocked.
fn random_grid(rng: &mut ChaCha8Rng, origin: DVec2, cell: f64) -> Obstacle {
    let (width, height) = (int(rng, 1, 12) as usize, int(rng, 1, 12) as usize);
    let blocked = (0..width * height)
        .map(|_| uniform(rng, 0.0, 1.0) < 0.35)
        .collect();
    Obstacle::Grid(Grid::new(origin, cell, width, height, blocked).unwrap())
}

fn random_of_kind(rng: &mut ChaCha8Rng, kind: usize) -> Obstacle {
    let centre = uniform_point(rng, &area());
    match kind {
        3 => {
            let cell = uniform(rng, 0.2, 2.0);
            random_grid(rng, centre - DVec2::splat(6.0 * cell), cell)
        }
        0 => Obstacle::circle(centre, uniform(rng, 0.1, 5.0)),
        1 => Obstacle::rect(
            centre,
            centre + v(uniform(rng, 0.1, 5.0), uniform(rng, 0.1, 5.0)),
        ),
        _ => {
            let (radius, vertices) = (uniform(rng, 0.3, 5.0), 3 + int(rng, 0, 6) as usize);
            Obstacle::Polygon(star_polygon(rng, centre, radius, vertices))
        }
    }
}

/// The special obstacles of each kind: a lattice disk of radius 5, a lattice box, a lattice
/// polygon, a grid of unit or double cells on the lattice.
fn special_of_kind(rng: &mut ChaCha8Rng, kind: usize) -> Obstacle {
    match kind {
        3 => {
            let origin = lattice_point(rng) - DVec2::splat(4.0);
            let cell = int(rng, 1, 2);
            random_grid(rng, origin, cell)
        }
        0 => Obstacle::circle(lattice_point(rng), 5.0),
        1 => {
            let min = lattice_point(rng);
            Obstacle::rect(min, min + v(int(rng, 1, 6), int(rng, 1, 6)))
        }
        _ => lattice_polygon(rng),
    }
}

/// Points where a segment case may start or end on or near the obstacle: on its boundary
/// (lattice points of the disk, corners and edge points of a box, vertices and edge midpoints of
/// a polygon), on the disk's bounding box, or nearby lattice points.
fn boundary_points(obstacle: &Obstacle) -> Vec<DVec2> {
    match obstacle {
        Obstacle::Circle(c) => {
            let mut points: Vec<DVec2> = ON_FIVE.iter().map(|&(x, y)| c.center + v(x, y)).collect();
            points.extend(
                [v(5.0, 5.0), v(-5.0, 5.0), v(5.0, -5.0), v(-5.0, -5.0)].map(|d| c.center + d),
            );
            points
        }
        Obstacle::Rect(r) => {
            let mut points = r.corners().to_vec();
            points.extend([
                r.center(),
                v(r.min.x, r.center().y),
                v(r.center().x, r.max.y),
            ]);
            points
        }
        Obstacle::Polygon(p) => {
            let mut points = p.points().to_vec();
            points.extend(p.edges().map(|(a, b)| (a + b) * 0.5));
            points
        }
        // The corners and edge midpoints of the blocked cells (the grid's origin when none is).
        Obstacle::Grid(g) => {
            let mut points = vec![g.origin()];
            for (col, row) in g.blocked_cells() {
                let r = g.cell_box(col, row);
                points.extend(r.corners());
                points.extend([v(r.min.x, r.center().y), v(r.center().x, r.max.y)]);
            }
            points
        }
    }
}

/// One special segment case on `obstacle`.
fn special_segment(rng: &mut ChaCha8Rng, obstacle: &Obstacle) -> (DVec2, DVec2) {
    let points = boundary_points(obstacle);
    let pick = |rng: &mut ChaCha8Rng| {
        points[(uniform(rng, 0.0, points.len() as f64) as usize).min(points.len() - 1)]
    };
    match int(rng, 0, 5) as u32 {
        // Boundary to boundary: chords, edges, diagonals, tangent lines along a box's side.
        0 => (pick(rng), pick(rng)),
        // From a boundary point outward or inward along a lattice direction.
        1 => {
            let p = pick(rng);
            (p, p + v(int(rng, -6, 6), int(rng, -6, 6)))
        }
        // A horizontal or vertical line through a boundary point: tangent at a disk's extreme
        // points (its box's edges), along a box's or polygon's axis-aligned edges.
        2 => {
            let p = pick(rng);
            let (lo, hi) = (int(rng, -9, 0), int(rng, 0, 9));
            if int(rng, 0, 1) == 0.0 {
                (v(p.x + lo, p.y), v(p.x + hi, p.y))
            } else {
                (v(p.x, p.y + lo), v(p.x, p.y + hi))
            }
        }
        // Zero length, on the boundary or near it.
        3 => {
            let p = pick(rng) + v(int(rng, -1, 1), int(rng, -1, 1)) * 0.5;
            (p, p)
        }
        // Lattice segments near the obstacle.
        _ => {
            let p = pick(rng);
            (
                p + v(int(rng, -3, 3), int(rng, -3, 3)),
                p + v(int(rng, -3, 3), int(rng, -3, 3)),
            )
        }
    }
}

fn segment_cases(kind: usize) -> Vec<SegmentCase> {
    let mut rng = trial_rng(0xA6EE + kind as u64);
    let mut cases = Vec::with_capacity(CASES);
    while cases.len() < CASES {
        if cases.len() % 3 == 0 {
            let o = random_of_kind(&mut rng, kind);
            let a = uniform_point(&mut rng, &area());
            let b = a + (uniform_point(&mut rng, &area()) - a) * uniform(&mut rng, 0.0, 1.0);
            cases.push((o, a, b));
        } else {
            let o = special_of_kind(&mut rng, kind);
            for _ in 0..8 {
                let (a, b) = special_segment(&mut rng, &o);
                cases.push((o.clone(), a, b));
            }
        }
    }
    cases
}

/// One special arc on `obstacle`: centred on the lattice with a lattice radius, so that it is
/// tangent to axis-aligned lattice edges and to the disk of radius 5 at exact points; starting at
/// a quarter, half or random angle, sweeping a quarter, a half, a full turn, a hair or at random,
/// either way.
fn special_arc(rng: &mut ChaCha8Rng, obstacle: &Obstacle) -> Arc {
    let anchor = boundary_points(obstacle)[0];
    let (center, radius) = match obstacle {
        // Externally or internally tangent to the disk, or crossing it.
        Obstacle::Circle(c) => {
            let (x, y) = ON_FIVE[int(rng, 0, 11) as usize];
            let scale = int(rng, 1, 3);
            let radius =
                [5.0 * scale - 5.0, 5.0 * scale + 5.0, int(rng, 1, 6)][int(rng, 0, 2) as usize];
            (c.center + v(x, y) * scale, radius.max(1.0))
        }
        _ => (anchor + v(int(rng, -4, 4), int(rng, -4, 4)), int(rng, 1, 4)),
    };
    let start_angle =
        [0.0, FRAC_PI_2, PI, -FRAC_PI_2, uniform(rng, -TAU, TAU)][int(rng, 0, 4) as usize];
    let magnitude = [FRAC_PI_2, PI, TAU, 1e-9, uniform(rng, 0.0, TAU)][int(rng, 0, 4) as usize];
    let sign = if int(rng, 0, 1) == 0.0 { 1.0 } else { -1.0 };
    Arc {
        center,
        radius,
        start_angle,
        sweep: sign * magnitude,
    }
}

fn random_arc(rng: &mut ChaCha8Rng) -> Arc {
    Arc {
        center: uniform_point(rng, &area()),
        radius: uniform(rng, 0.1, 6.0),
        start_angle: uniform(rng, -20.0, 20.0),
        sweep: uniform(rng, -TAU, TAU),
    }
}

fn arc_cases(kind: usize) -> Vec<ArcCase> {
    let mut rng = trial_rng(0xA6C0 + kind as u64);
    let mut cases = Vec::with_capacity(CASES);
    while cases.len() < CASES {
        if cases.len() % 3 == 0 {
            cases.push((random_of_kind(&mut rng, kind), random_arc(&mut rng)));
        } else {
            let o = special_of_kind(&mut rng, kind);
            for _ in 0..8 {
                let arc = special_arc(&mut rng, &o);
                cases.push((o.clone(), arc));
            }
        }
    }
    cases
}

/// The segment cases on which `fast` and the judge disagree, and how many of all cases hit.
/// The cases on which `fast` and `judged` disagree, and how many the judge calls hits.
fn disagreements<C: std::fmt::Debug>(
    cases: &[C],
    judged: impl Fn(&C) -> bool,
    fast: impl Fn(&C) -> bool,
) -> (Vec<String>, usize) {
    let mut hits = 0;
    let mut wrong = Vec::new();
    for case in cases {
        let verdict = judged(case);
        hits += usize::from(verdict);
        if fast(case) != verdict {
            wrong.push(format!("{case:?}: judge says {verdict}"));
        }
    }
    (wrong, hits)
}

fn segment_disagreements(
    cases: &[SegmentCase],
    fast: impl Fn(&Obstacle, DVec2, DVec2) -> bool,
) -> (Vec<String>, usize) {
    disagreements(
        cases,
        |(o, a, b)| segment_meets(o, *a, *b),
        |(o, a, b)| fast(o, *a, *b),
    )
}

fn arc_disagreements(
    cases: &[ArcCase],
    fast: impl Fn(&Obstacle, &Arc) -> bool,
) -> (Vec<String>, usize) {
    disagreements(cases, |(o, arc)| arc_meets(o, arc), |(o, arc)| fast(o, arc))
}

/// Both verdicts must occur often, so agreement is not agreement on one answer.
fn assert_balanced(what: &str, hits: usize) {
    assert!(
        hits > CASES / 10 && hits < CASES * 9 / 10,
        "{what}: {hits} hits of {CASES}"
    );
}

#[test]
fn segment_tests_agree_with_the_judge_for_every_kind() {
    for (kind, name) in KINDS.iter().enumerate() {
        let cases = segment_cases(kind);
        assert!(cases.len() >= CASES);
        let (wrong, hits) = segment_disagreements(&cases, |o, a, b| o.intersects_segment(a, b));
        assert!(
            wrong.is_empty(),
            "{name}: {} disagreements, first {}",
            wrong.len(),
            wrong[0]
        );
        assert_balanced(name, hits);
    }
}

#[test]
fn arc_tests_agree_with_the_judge_for_every_kind() {
    for (kind, name) in KINDS.iter().enumerate() {
        let cases = arc_cases(kind);
        assert!(cases.len() >= CASES);
        let (wrong, hits) = arc_disagreements(&cases, |o, arc| o.intersects_arc(arc));
        assert!(
            wrong.is_empty(),
            "{name}: {} disagreements, first {}",
            wrong.len(),
            wrong[0]
        );
        assert_balanced(name, hits);
    }
}

/// Whole worlds, below and above the broad phase, disks screened by their boxes: the world's
/// verdict is the judge's over the bounds and every obstacle.
#[test]
fn worlds_agree_with_the_judge() {
    let bounds = Aabb::new(v(0.0, 0.0), v(100.0, 100.0));
    let mut rng = trial_rng(0xA6E1);
    for (count, size, grids) in [(12, 12.0, 0), (31, 8.0, 0), (64, 6.0, 0), (400, 2.0, 0)]
        .into_iter()
        .chain([(0, 0.0, 1), (12, 12.0, 2), (64, 6.0, 1)])
    {
        let mut obstacles: Vec<Obstacle> = (0..count)
            .map(|_| random_obstacle(&mut rng, &bounds, size))
            .collect();
        // Grids of 30 to 60 cells of side 1 to 3, placed anywhere (some reach past the bounds).
        for _ in 0..grids {
            let (width, height) = (
                int(&mut rng, 30, 60) as usize,
                int(&mut rng, 30, 60) as usize,
            );
            let blocked = (0..width * height)
                .map(|_| uniform(&mut rng, 0.0, 1.0) < 0.04)
                .collect();
            let origin = uniform_point(&mut rng, &Aabb::new(v(-20.0, -20.0), v(60.0, 60.0)));
            let cell = uniform(&mut rng, 1.0, 3.0);
            let grid = Grid::new(origin, cell, width, height, blocked).unwrap();
            obstacles.push(Obstacle::Grid(grid));
        }
        let world = World::new(bounds, obstacles.clone());
        let (mut blocked, mut arcs_blocked) = (0, 0);
        for _ in 0..5000 {
            let a = uniform_point(&mut rng, &bounds);
            let b = a + (uniform_point(&mut rng, &bounds) - a) * 0.1;
            let judged = bounds.contains(a)
                && bounds.contains(b)
                && !obstacles.iter().any(|o| segment_meets(o, a, b));
            assert_eq!(
                world.segment_free(a, b),
                judged,
                "{count} obstacles, {a} -> {b}"
            );
            blocked += usize::from(!judged);
            let arc = Arc {
                center: a,
                radius: uniform(&mut rng, 0.5, 8.0),
                start_angle: uniform(&mut rng, 0.0, TAU),
                sweep: uniform(&mut rng, -TAU, TAU),
            };
            let judged =
                arc_inside_box(&arc, &bounds) && !obstacles.iter().any(|o| arc_meets(o, &arc));
            assert_eq!(world.arc_free(&arc), judged, "{count} obstacles, {arc:?}");
            arcs_blocked += usize::from(!judged);
        }
        assert!(
            blocked > 250 && blocked < 4750,
            "{count}: {blocked} segments blocked"
        );
        assert!(
            arcs_blocked > 250 && arcs_blocked < 4750,
            "{count}: {arcs_blocked} arcs blocked"
        );
    }
}

/// Worlds of lattice obstacles below the broad phase, so the disks go through the box screen,
/// queried with the special segments and arcs: segments that touch a disk's box at its edge
/// (tangent at the disk's extreme points) must reach the exact test.
#[test]
fn lattice_worlds_agree_with_the_judge() {
    let bounds = Aabb::new(v(-20.0, -20.0), v(20.0, 20.0));
    let mut rng = trial_rng(0xA6E2);
    let mut blocked = 0;
    for world_index in 0..400 {
        let kind = world_index % 4;
        let obstacles: Vec<Obstacle> = (0..6).map(|_| special_of_kind(&mut rng, kind)).collect();
        let world = World::new(bounds, obstacles.clone());
        for o in &obstacles {
            for _ in 0..40 {
                let (a, b) = special_segment(&mut rng, o);
                let judged = box_holds(&bounds, a)
                    && box_holds(&bounds, b)
                    && !obstacles.iter().any(|o| segment_meets(o, a, b));
                assert_eq!(
                    world.segment_free(a, b),
                    judged,
                    "{a} -> {b} among {obstacles:?}"
                );
                blocked += usize::from(!judged);
                let arc = special_arc(&mut rng, o);
                let judged =
                    arc_inside_box(&arc, &bounds) && !obstacles.iter().any(|o| arc_meets(o, &arc));
                assert_eq!(world.arc_free(&arc), judged, "{arc:?} among {obstacles:?}");
            }
        }
    }
    assert!(
        blocked > 13_000 && blocked < 90_000,
        "{blocked} of 96000 segments blocked"
    );
}

/// The check has teeth: predicates broken the way a fast path plausibly breaks disagree with the
/// judge on the cases above.
#[test]
fn the_check_catches_a_broken_predicate() {
    let circles = segment_cases(0);
    // Touching no longer counts (a strict comparison where `<=` belongs).
    let strict = |o: &Obstacle, a: DVec2, b: DVec2| match o {
        Obstacle::Circle(c) => {
            let t = ((c.center - a).dot(b - a) / (b - a).length_squared().max(f64::MIN_POSITIVE))
                .clamp(0.0, 1.0);
            (c.center - (a + (b - a) * t)).length_squared() < c.radius * c.radius
        }
        _ => o.intersects_segment(a, b),
    };
    assert!(!segment_disagreements(&circles, strict).0.is_empty());
    // A radius off by one part in 10^9.
    let shrunk = |o: &Obstacle, a: DVec2, b: DVec2| match o {
        Obstacle::Circle(c) => {
            Obstacle::circle(c.center, c.radius * (1.0 - 1e-9)).intersects_segment(a, b)
        }
        _ => o.intersects_segment(a, b),
    };
    assert!(!segment_disagreements(&circles, shrunk).0.is_empty());
    // A box whose closed edge became open on one side.
    let boxes = segment_cases(1);
    let open_right = |o: &Obstacle, a: DVec2, b: DVec2| match o {
        Obstacle::Rect(r) => {
            let inner = Aabb::new(r.min, r.max - v(1e-9, 0.0));
            Obstacle::Rect(inner).intersects_segment(a, b)
        }
        _ => o.intersects_segment(a, b),
    };
    assert!(!segment_disagreements(&boxes, open_right).0.is_empty());
    // An arc test that forgets the arc's ends lie inside a region.
    let arcs = arc_cases(2);
    let no_ends = |o: &Obstacle, arc: &Arc| match o {
        Obstacle::Polygon(p) => p.edges().any(|(a, b)| arc.meets_segment(a, b)),
        _ => o.intersects_arc(arc),
    };
    assert!(!arc_disagreements(&arcs, no_ends).0.is_empty());
    // Grid cells a hair smaller than their squares: edges and shared corners no longer collide.
    let shrunk_cells = |o: &Obstacle| match o {
        Obstacle::Grid(g) => g
            .blocked_cells()
            .map(|(col, row)| {
                let r = g.cell_box(col, row);
                Obstacle::rect(r.min + 1e-9, r.max - 1e-9)
            })
            .collect(),
        _ => vec![o.clone()],
    };
    let grid_segments = segment_cases(3);
    let open_cells = |o: &Obstacle, a: DVec2, b: DVec2| {
        shrunk_cells(o).iter().any(|r| r.intersects_segment(a, b))
    };
    assert!(
        !segment_disagreements(&grid_segments, open_cells)
            .0
            .is_empty()
    );
    let grid_arcs = arc_cases(3);
    let open_cells =
        |o: &Obstacle, arc: &Arc| shrunk_cells(o).iter().any(|r| r.intersects_arc(arc));
    assert!(!arc_disagreements(&grid_arcs, open_cells).0.is_empty());
}
