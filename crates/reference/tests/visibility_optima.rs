//! `visibility` against answers known without it: closed forms for one disk and one rectangle,
//! the straight line on an empty map, octile A* (never shorter than the Euclidean optimum) on
//! grids, a closed wall of tangent disks, and the judge on random maps of every kind.

use std::f64::consts::{PI, TAU};

use geometry::{Aabb, DVec2, Grid, Obstacle, Polygon, Pose};
use planner_core::sampling::uniform;
use planner_core::seed::trial_rng;
use planner_core::{ChaCha8Rng, Failure, PlanOptions, Planner, Problem, Status};
use reference::Visibility;
use reference::grid_astar::shortest_path;
use scenario::generate::{MapSpec, random_problem};

/// Margins are 1e-6; a few of them per bend.
const NEAR: f64 = 1e-5;

fn problem(
    obstacles: Vec<Obstacle>,
    start: DVec2,
    goal: DVec2,
    tolerance: f64,
) -> scenario::Problem {
    scenario::Problem {
        bounds: Aabb::new(DVec2::ZERO, DVec2::splat(10.0)),
        obstacles,
        start: Pose::point(start),
        goal: Pose::point(goal),
        goal_tolerance: tolerance,
        turning_radius: None,
        timing: None,
    }
}

/// Plans, checks the judge accepts the route and its measured length is the planner's, and
/// returns that length (or the failure).
fn optimum(p: &scenario::Problem) -> Result<f64, Status> {
    let out = Visibility::default().plan(&Problem::new(p), &mut rng(), &PlanOptions::default());
    if out.status != Status::Solved {
        return Err(out.status);
    }
    assert_eq!(judge::validate_route(p, &out.path, &out.curves), Ok(()));
    let length = if out.curves.is_empty() {
        let points: Vec<DVec2> = out.path.iter().map(|q| q.position).collect();
        judge::metrics::path_length(&points)
    } else {
        out.curves.iter().map(|c| c.length()).sum()
    };
    Ok(length)
}

fn rng() -> ChaCha8Rng {
    trial_rng(0)
}

#[test]
fn an_empty_map_gives_the_straight_line_less_the_tolerance() {
    let p = problem(vec![], DVec2::new(1.0, 2.0), DVec2::new(7.0, 10.0), 0.5);
    let length = optimum(&p).unwrap();
    assert!((length - 9.5).abs() < 1e-9, "{length}");
}

#[test]
fn one_disk_matches_the_closed_form() {
    // From (1, 5) to (9, 5) round a disk of radius 2 at (5, 5): two tangents of length
    // sqrt(d² − r²) and the arc between their tangent points, r (π − 2 acos(r / d)).
    let (d, r) = (4.0f64, 2.0f64);
    let expected = 2.0 * (d * d - r * r).sqrt() + r * (PI - 2.0 * (r / d).acos());
    let p = problem(
        vec![Obstacle::circle(DVec2::splat(5.0), r)],
        DVec2::new(1.0, 5.0),
        DVec2::new(9.0, 5.0),
        1e-9,
    );
    let length = optimum(&p).unwrap();
    assert!(
        length >= expected - 1e-9 && length - expected < NEAR,
        "{length} vs {expected}"
    );
}

#[test]
fn one_rectangle_matches_the_closed_form() {
    // Round [4, 6] x [2, 7] from (1, 5) to (9, 5): over its top corners is shorter, 2·√(9 + 4)
    // plus the top edge.
    let expected = 2.0 * 13f64.sqrt() + 2.0;
    let p = problem(
        vec![Obstacle::rect(DVec2::new(4.0, 2.0), DVec2::new(6.0, 7.0))],
        DVec2::new(1.0, 5.0),
        DVec2::new(9.0, 5.0),
        1e-9,
    );
    let length = optimum(&p).unwrap();
    let below = 2.0 * (9f64 + 9.0).sqrt() + 2.0;
    assert!(expected < below);
    assert!(
        length >= expected - 1e-9 && length - expected < NEAR,
        "{length} vs {expected}"
    );
}

#[test]
fn a_path_along_a_slanted_polygon_edge_matches_the_closed_form() {
    // Triangle (2, 2), (6, 3), (4, 8) from (1, 3) to (7, 4): under it along the slanted edge,
    // √2 + √17 + √2, against √34 + 5 over its apex; the same turned round (5, 5) in 64 steps.
    // The edge's two moved-off corners see each other only along the edge itself, where
    // rounding once tilted the line into the triangle and lost the edge.
    let expected = 2.0 * 2f64.sqrt() + 17f64.sqrt();
    assert!(expected < 34f64.sqrt() + 5.0);
    for step in 0..64 {
        let turn = DVec2::from_angle(TAU * f64::from(step) / 64.0);
        let at = |x: f64, y: f64| DVec2::splat(5.0) + turn.rotate(DVec2::new(x - 5.0, y - 5.0));
        let triangle = Polygon::new(vec![at(2.0, 2.0), at(6.0, 3.0), at(4.0, 8.0)]).unwrap();
        let p = problem(
            vec![Obstacle::Polygon(triangle)],
            at(1.0, 3.0),
            at(7.0, 4.0),
            1e-9,
        );
        let length = optimum(&p).unwrap();
        assert!(
            length >= expected - 1e-9 && length - expected < NEAR,
            "turn {step}/64: {length} vs {expected}"
        );
    }
}

#[test]
fn a_wall_of_tangent_disks_has_no_path() {
    let wall = (0..=5)
        .map(|k| Obstacle::circle(DVec2::new(5.0, 2.0 * k as f64), 1.0))
        .collect();
    let p = problem(wall, DVec2::new(1.0, 5.0), DVec2::new(9.0, 5.0), 0.1);
    assert_eq!(optimum(&p), Err(Status::Failed(Failure::NoPath)));
}

/// A seeded random grid of `width` x `height` with about `fill` of its cells blocked.
fn random_grid(seed: u64, width: usize, height: usize, fill: f64) -> Grid {
    let mut r = trial_rng(seed);
    let blocked = (0..width * height)
        .map(|_| uniform(&mut r, 0.0, 1.0) < fill)
        .collect();
    Grid::new(DVec2::ZERO, 1.0, width, height, blocked).unwrap()
}

#[test]
fn on_grids_it_is_never_longer_than_octile_astar_nor_shorter_than_the_line() {
    let mut compared = 0;
    for seed in 0..60u64 {
        let grid = random_grid(seed, 12, 12, 0.25);
        let free: Vec<(i64, i64)> = (0..12)
            .flat_map(|y| (0..12).map(move |x| (x, y)))
            .filter(|&(x, y)| !grid.is_blocked(x, y))
            .collect();
        let (a, b) = (
            free[seed as usize % free.len()],
            free[(seed as usize * 7 + 3) % free.len()],
        );
        let centre = |(x, y): (i64, i64)| DVec2::new(x as f64 + 0.5, y as f64 + 0.5);
        let octile = shortest_path(&grid, a, b).map(|p| p.length);
        let mut p = problem(vec![Obstacle::Grid(grid)], centre(a), centre(b), 1e-9);
        p.bounds = Aabb::new(DVec2::ZERO, DVec2::splat(12.0));
        let exact = optimum(&p);
        match (octile, exact) {
            (Some(octile), Ok(exact)) => {
                let line = (centre(a) - centre(b)).length();
                assert!(
                    exact <= octile + NEAR,
                    "seed {seed}: {exact} > octile {octile}"
                );
                assert!(exact >= line - 1e-9, "seed {seed}: {exact} < line {line}");
                compared += 1;
            }
            // Octile moves never pass where no path exists, so A* finding none means none.
            (None, Err(status)) => assert_eq!(status, Status::Failed(Failure::NoPath)),
            (octile, exact) => panic!("seed {seed}: octile {octile:?}, visibility {exact:?}"),
        }
    }
    assert!(compared >= 40, "{compared}");
}

#[test]
fn random_maps_of_every_kind_give_judged_paths_no_shorter_than_the_line() {
    let mut solved = 0;
    for seed in 0..200u64 {
        let spec = MapSpec {
            bounds: Aabb::new(DVec2::ZERO, DVec2::splat(10.0)),
            obstacles: (seed % 14) as usize,
            max_size: 1.5,
            goal_tolerance: 0.1,
        };
        let p = random_problem(&mut trial_rng(seed), &spec);
        let line = (p.start.position - p.goal.position).length() - p.goal_tolerance;
        match optimum(&p) {
            Ok(length) => {
                assert!(
                    length >= line.max(0.0) - 1e-9,
                    "seed {seed}: {length} < {line}"
                );
                solved += 1;
            }
            Err(status) => assert_eq!(status, Status::Failed(Failure::NoPath), "seed {seed}"),
        }
    }
    assert!(solved >= 150, "{solved}");
}

/// A second implementation on small grids: Dijkstra over every lattice point of the map moved
/// the margin off in all four diagonal directions (a superset of the convex corners, with no
/// tangency pruning), every pair joined when the collision test allows. Its moved-off points may
/// hug a corner a little closer, so the two agree within a few margins per bend ([`NEAR`]); a
/// path the pruning lost would differ by far more.
#[test]
fn on_grids_it_equals_a_brute_force_visibility_graph() {
    let margin = reference::visibility::DEFAULT_MARGIN;
    let mut compared = 0;
    for seed in 100..160u64 {
        let grid = random_grid(seed, 8, 8, 0.2);
        let (start, goal) = (DVec2::new(0.5, 0.5), DVec2::new(7.5, 7.5));
        if grid.is_blocked(0, 0) || grid.is_blocked(7, 7) {
            continue;
        }
        let mut p = problem(vec![Obstacle::Grid(grid)], start, goal, 1e-9);
        p.bounds = Aabb::new(DVec2::ZERO, DVec2::splat(8.0));
        let world = Problem::new(&p).world;
        let mut points = vec![start, goal];
        for x in 0..=8 {
            for y in 0..=8 {
                for (sx, sy) in [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)] {
                    let q = DVec2::new(x as f64 + sx * margin, y as f64 + sy * margin);
                    if world.point_free(q) {
                        points.push(q);
                    }
                }
            }
        }
        let brute = dijkstra(&points, |a, b| world.segment_free(a, b));
        match (brute, optimum(&p)) {
            (Some(brute), Ok(exact)) => {
                assert!(
                    (exact - brute).abs() < NEAR,
                    "seed {seed}: {exact} vs brute {brute}"
                );
                compared += 1;
            }
            (None, Err(status)) => assert_eq!(status, Status::Failed(Failure::NoPath)),
            (brute, exact) => panic!("seed {seed}: brute {brute:?}, visibility {exact:?}"),
        }
    }
    assert!(compared >= 25, "{compared}");
}

/// Shortest distance from `points[0]` to `points[1]` over straight edges `sees` allows.
fn dijkstra(points: &[DVec2], sees: impl Fn(DVec2, DVec2) -> bool) -> Option<f64> {
    let n = points.len();
    let mut dist = vec![f64::INFINITY; n];
    let mut done = vec![false; n];
    dist[0] = 0.0;
    loop {
        let u = (0..n)
            .filter(|&i| !done[i] && dist[i].is_finite())
            .min_by(|&a, &b| dist[a].total_cmp(&dist[b]))?;
        if u == 1 {
            return Some(dist[1]);
        }
        done[u] = true;
        for v in 0..n {
            let through = dist[u] + (points[u] - points[v]).length();
            if !done[v] && through < dist[v] && sees(points[u], points[v]) {
                dist[v] = through;
            }
        }
    }
}
