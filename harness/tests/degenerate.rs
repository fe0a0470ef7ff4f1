//! Degenerate but valid problems, for every registered planner: start equal to the goal, no
//! obstacles, obstacles touching the goal's tolerance circle, tangent circles forming a closed
//! wall, and coordinates of 1e9. Every planner must terminate, and every path it calls solved
//! must pass the validator; where the answer is known, it must be the answer.

mod common;

use common::with_budgets;
use harness::registry::{Kind, PLANNERS};
use judge::validate_path;
use planner_core::seed::trial_rng;
use planner_core::{Aabb, DVec2, Failure, Obstacle, Outcome, PlanOptions, Pose, Problem, Status};

fn problem(
    bounds: Aabb,
    obstacles: Vec<Obstacle>,
    start: DVec2,
    goal: DVec2,
    tolerance: f64,
) -> scenario::Problem {
    scenario::Problem {
        bounds,
        obstacles,
        start: Pose::point(start),
        goal: Pose::point(goal),
        goal_tolerance: tolerance,
        turning_radius: None,
        timing: None,
    }
}

/// A top speed of 1 and nothing moving: what a planner in time needs of a static map.
fn timed() -> scenario::Timing {
    scenario::Timing {
        speed: 1.0,
        motions: Vec::new(),
    }
}

fn square(side: f64) -> Aabb {
    Aabb::new(DVec2::ZERO, DVec2::splat(side))
}

/// Runs every planner (with small budgets, so unsolvable problems end quickly) and checks the
/// validator agrees with every `solved`. A planner that needs headings gets the problem with
/// both facing +x and a turning radius of a fortieth of the map. A reference planner that does
/// not apply to the map (the grid oracle on a map without a grid) is left out; no other may be.
fn every_planner(p: &scenario::Problem) -> Vec<(&'static str, Outcome)> {
    PLANNERS
        .iter()
        .filter(|spec| applies(spec, p))
        .map(|spec| {
            let params = match spec.id {
                "dccppa" | "dccppa-dubins" => "max_iterations = 3000\nmax_samples = 30000",
                "prm" => "max_samples = 1500",
                "prm-star" | "prm-dubins" => "max_samples = 500",
                "prm-code" => "",
                "rrt-code" => "iterations = 3000",
                id if id.starts_with("rrt-star") => "max_iterations = 600",
                _ => "max_iterations = 3000",
            };
            let planner = with_budgets(spec, params).planner;
            let mut p = p.clone();
            if spec.supports(&Problem::new(&p)).is_err() {
                p.timing = Some(timed());
            }
            if spec.supports(&Problem::new(&p)).is_err() {
                p.timing = None;
                p.start.heading = Some(0.0);
                p.goal.heading = Some(0.0);
                p.turning_radius = Some(p.bounds.size().max_element() / 40.0);
            }
            let out = planner.plan(
                &Problem::new(&p),
                &mut trial_rng(4),
                &PlanOptions::default(),
            );
            if out.status == Status::Solved && spec.kind != Kind::AsCoded {
                assert_eq!(harness::trial::verdict(&p, &out), Ok(()), "{}", spec.id);
            }
            (spec.id, out)
        })
        .collect()
}

/// Whether `spec` takes `p` (as a car when it needs one); only an oracle may refuse.
fn applies(spec: &harness::registry::PlannerSpec, p: &scenario::Problem) -> bool {
    let mut car = p.clone();
    car.start.heading = Some(0.0);
    car.goal.heading = Some(0.0);
    car.turning_radius = Some(1.0);
    let mut timed_map = p.clone();
    timed_map.timing = Some(timed());
    let takes = [p, &car, &timed_map]
        .iter()
        .any(|q| spec.supports(&Problem::new(q)).is_ok());
    assert!(takes || spec.kind == Kind::Reference, "{} refuses", spec.id);
    takes
}

#[test]
fn start_equal_to_the_goal() {
    let p = problem(
        square(10.0),
        vec![Obstacle::circle(DVec2::splat(5.0), 1.0)],
        DVec2::splat(2.0),
        DVec2::splat(2.0),
        0.1,
    );
    for (id, out) in every_planner(&p) {
        assert_eq!(out.status, Status::Solved, "{id}");
        if id != "prm-code" {
            assert_eq!(out.path.len(), 1, "{id}: a one-node path");
        }
    }
}

#[test]
fn no_obstacles() {
    let p = problem(
        square(10.0),
        vec![],
        DVec2::splat(1.0),
        DVec2::splat(9.0),
        0.1,
    );
    for (id, out) in every_planner(&p) {
        assert_eq!(out.status, Status::Solved, "{id}: nothing to hit");
    }
}

#[test]
fn obstacle_touching_the_goal_tolerance_circle() {
    // The circle's edge is exactly 0.1 from the goal: the tolerance disk touches it.
    let goal = DVec2::splat(9.0);
    let p = problem(
        square(10.0),
        vec![Obstacle::circle(goal + DVec2::new(0.6, 0.0), 0.5)],
        DVec2::splat(1.0),
        goal,
        0.1,
    );
    for (id, out) in every_planner(&p) {
        assert!(
            !(id == "rrt" || id == "prm") || out.status == Status::Solved,
            "{id} {:?}",
            out.status
        );
    }
}

#[test]
fn tangent_circles_form_a_closed_wall() {
    // Unit circles centred every 2 units along x = 5 touch each other and both walls of the
    // bounds: closed sets, so even the tangent points are blocked and no path exists.
    let wall: Vec<Obstacle> = (0..=5)
        .map(|k| Obstacle::circle(DVec2::new(5.0, 2.0 * k as f64), 1.0))
        .collect();
    let p = problem(
        square(10.0),
        wall,
        DVec2::new(1.0, 5.0),
        DVec2::new(9.0, 5.0),
        0.1,
    );
    for (id, out) in every_planner(&p) {
        let kind = harness::registry::find(id).unwrap().kind;
        if kind == Kind::Reference {
            // An exact oracle knows there is no path.
            assert_eq!(out.status, Status::Failed(Failure::NoPath), "{id}");
        } else if kind != Kind::AsCoded {
            // FMT* marches over its one batch until nothing is open: it says the samples do
            // not connect rather than running out of a budget.
            let expected = match id {
                "fmt-star" => Failure::Disconnected,
                _ => Failure::Budget,
            };
            assert_eq!(
                out.status,
                Status::Failed(expected),
                "{id} must not get through a closed wall"
            );
        }
    }
}

#[test]
fn coordinates_of_a_billion() {
    let scale = 1e9;
    let p = problem(
        square(10.0 * scale),
        vec![Obstacle::circle(DVec2::splat(5.0 * scale), scale)],
        DVec2::splat(1.0 * scale),
        DVec2::splat(9.0 * scale),
        0.1 * scale,
    );
    // Defaults in world units are tiny here; the fair RRT and PRM scale fine with their own
    // parameters, the others must at least terminate.
    let out = PLANNERS
        .iter()
        .find(|s| s.id == "prm")
        .unwrap()
        .build(&toml::Table::new())
        .unwrap()
        .planner
        .plan(
            &Problem::new(&p),
            &mut trial_rng(1),
            &PlanOptions::default(),
        );
    assert_eq!(out.status, Status::Solved);
    assert_eq!(validate_path(&p, &out.path), Ok(()));
    let rrt = PLANNERS.iter().find(|s| s.id == "rrt").unwrap();
    let out = rrt
        .build(&toml::from_str("step = 5e8").unwrap())
        .unwrap()
        .planner
        .plan(
            &Problem::new(&p),
            &mut trial_rng(1),
            &PlanOptions::default(),
        );
    assert_eq!(out.status, Status::Solved);
    assert_eq!(validate_path(&p, &out.path), Ok(()));
    every_planner(&p);
}
