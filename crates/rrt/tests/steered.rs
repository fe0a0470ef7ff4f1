//! The steered planners on forest-12-dubins: every solved path ends exactly at the goal pose,
//! passes the validator as driven and turns no tighter than the vehicle can; and the straight
//! RRT-Connect on forest-12.

use std::path::Path;

use geometry::arc::signed_angle;
use judge::validate_path;
use judge::validate_route;
use planner_core::seed::trial_rng;
use planner_core::{Dubins, PlanOptions, Planner, Problem, Status, Step, Straight};
use rrt::{RrtConnect, SteeredRrt};
use scenario::Scenario;

fn scenario(name: &str) -> Scenario {
    Scenario::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../scenarios/{name}.toml")),
    )
    .unwrap()
}

fn planners() -> Vec<(&'static str, Box<dyn Planner>)> {
    let mut connect = RrtConnect::<Dubins>::default();
    connect.step = Step::Fixed(5.0);
    let mut rrt = SteeredRrt::<Dubins>::default();
    rrt.step = Step::Fixed(5.0);
    rrt.goal_bias = 0.05;
    vec![
        ("rrt-connect-dubins", Box::new(connect)),
        ("rrt-dubins", Box::new(rrt)),
    ]
}

#[test]
fn dubins_paths_end_at_the_goal_pose_and_respect_the_radius() {
    let s = scenario("forest-12-dubins");
    let spec = &s.problem;
    let problem = &Problem::new(spec);
    let radius = problem.turning_radius.unwrap();
    let goal = problem.goal;
    for (id, planner) in planners() {
        let mut solved = 0;
        for seed in 0..40 {
            let out = planner.plan(problem, &mut trial_rng(seed), &PlanOptions::default());
            assert!(
                out.status == Status::Solved,
                "{id} seed {seed}: {:?}",
                out.status
            );
            solved += 1;
            assert_eq!(
                validate_route(spec, &out.path, &out.curves),
                Ok(()),
                "{id} seed {seed}"
            );
            assert_eq!(out.curves.len() + 1, out.path.len());
            let end = out.curves.last().unwrap().end();
            assert!(
                (end.position - goal.position).length() < 1e-9,
                "{id} seed {seed}: {end:?}"
            );
            assert!(signed_angle(end.heading - goal.heading.unwrap()).abs() < 1e-9);
            for curve in &out.curves {
                assert!(curve.max_curvature() <= 1.0 / radius + 1e-9);
                assert!(problem.world.curve_free(curve));
            }
            // The curves join up: each starts where the previous one ends, facing the same way.
            for pair in out.curves.windows(2) {
                let (a, b) = (pair[0].end(), pair[1].start());
                assert!(
                    (a.position - b.position).length() < 1e-9
                        && signed_angle(a.heading - b.heading).abs() < 1e-9
                );
            }
        }
        assert_eq!(solved, 40);
    }
}

#[test]
fn straight_rrt_connect_solves_forest_12() {
    let s = scenario("forest-12");
    let mut planner = RrtConnect::<Straight>::default();
    planner.step = Step::Fixed(5.0);
    for seed in 0..40 {
        let out = planner.plan(
            &Problem::new(&s.problem),
            &mut trial_rng(seed),
            &PlanOptions::default(),
        );
        assert_eq!(out.status, Status::Solved, "seed {seed}");
        assert!(out.curves.is_empty(), "a polyline");
        assert_eq!(validate_path(&s.problem, &out.path), Ok(()), "seed {seed}");
        assert_eq!(out.path.first().unwrap().position, s.problem.start.position);
        assert_eq!(out.path.last().unwrap().position, s.problem.goal.position);
        // Every edge at most one step long.
        for w in out.path.windows(2) {
            assert!((w[1].position - w[0].position).length() <= 5.0 + 1e-9);
        }
    }
}

/// RRT* with range 5 run for its default 5000 iterations, and again to its first solution only.
fn full_and_first<S: planner_core::Steering>(
    s: &Scenario,
    seed: u64,
) -> (planner_core::Outcome, planner_core::Outcome) {
    let mut p = rrt::RrtStar::<S>::default();
    p.step = Step::Fixed(5.0);
    p.max_iterations = 5000;
    let full = p.plan(
        &Problem::new(&s.problem),
        &mut trial_rng(seed),
        &PlanOptions::default(),
    );
    p.stop_at_first = true;
    (
        full,
        p.plan(
            &Problem::new(&s.problem),
            &mut trial_rng(seed),
            &PlanOptions::default(),
        ),
    )
}

/// RRT* improves its solution: the recorded costs fall strictly, the last is the returned path's
/// length, and with `stop_at_first` it returns the first of them.
#[test]
fn rrt_star_improves_and_records_it() {
    for (name, dubins) in [("forest-12", false), ("forest-12-dubins", true)] {
        let s = scenario(name);
        for seed in 0..4 {
            let (out, first) = if dubins {
                full_and_first::<Dubins>(&s, seed)
            } else {
                full_and_first::<Straight>(&s, seed)
            };
            assert_eq!(out.status, Status::Solved, "{name} seed {seed}");
            assert_eq!(
                validate_route(&s.problem, &out.path, &out.curves),
                Ok(()),
                "{name} seed {seed}"
            );
            let trace: Vec<(u64, f64)> = out
                .cost_trace
                .iter()
                .map(|i| (i.iteration, i.cost))
                .collect();
            assert!(
                out.cost_trace
                    .windows(2)
                    .all(|w| w[1].elapsed >= w[0].elapsed)
            );
            assert!(
                trace.len() >= 2,
                "{name} seed {seed}: it improved at least once: {trace:?}"
            );
            assert!(trace.windows(2).all(|w| w[1].1 < w[0].1 && w[1].0 > w[0].0));
            let length = if dubins {
                out.curves.iter().map(|c| c.length()).sum::<f64>()
            } else {
                out.path
                    .windows(2)
                    .map(|w| (w[1].position - w[0].position).length())
                    .sum()
            };
            assert!(
                (length - trace.last().unwrap().1).abs() < 1e-9 * length,
                "{name} seed {seed}"
            );
            // The first solution is where the full run's trace starts.
            let first_trace: Vec<(u64, f64)> = first
                .cost_trace
                .iter()
                .map(|i| (i.iteration, i.cost))
                .collect();
            assert_eq!(first_trace, trace[..1]);
            assert_eq!(first.counters.iterations, trace[0].0);
        }
    }
}
