//! Hand-checkable behaviour of both RRT variants.

use std::path::Path;

use judge::validate_path;
use planner_core::seed::trial_rng;
use planner_core::{DVec2, PlanOptions, Planner, Pose, Problem, Status};
use rrt::{Rrt, RrtCode};
use scenario::Scenario;

fn scenario(name: &str) -> Scenario {
    Scenario::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../scenarios/{name}.toml")),
    )
    .unwrap()
}

#[test]
fn code_path_runs_through_the_tree_to_the_goal() {
    let s = scenario("paper-code");
    for seed in 0..20 {
        let out = RrtCode::default().plan(
            &Problem::new(&s.problem),
            &mut trial_rng(seed),
            &PlanOptions {
                record_graph: true,
                ..Default::default()
            },
        );
        let graph = out.graph.unwrap();
        assert_eq!(out.reported_nodes as usize, graph.edges.len());
        assert_eq!(graph.vertices.len(), graph.edges.len() + 1);
        if out.status == Status::Solved {
            assert_eq!(out.path[0], s.problem.start);
            // Consecutive path points are tree edges, each at most one step long.
            for w in out.path.windows(2) {
                assert!((w[1].position - w[0].position).length() <= 0.5 + 1e-12);
            }
            assert!((out.path.last().unwrap().position - s.problem.goal.position).length() <= 0.1);
        }
    }
}

#[test]
fn fair_rrt_solves_with_valid_paths_and_stops_early() {
    let s = scenario("paper-figure");
    for seed in 0..100 {
        let out = Rrt::default().plan(
            &Problem::new(&s.problem),
            &mut trial_rng(seed),
            &PlanOptions::default(),
        );
        assert_eq!(out.status, Status::Solved, "seed {seed}");
        assert_eq!(validate_path(&s.problem, &out.path), Ok(()));
        assert!(out.counters.iterations < 100_000);
    }
}

#[test]
fn start_within_tolerance_of_the_goal_is_one_node() {
    let mut p = scenario("paper-code").problem;
    p.goal = Pose::point(p.start.position + DVec2::new(0.05, 0.0));
    let out = Rrt::default().plan(
        &Problem::new(&p),
        &mut trial_rng(0),
        &PlanOptions::default(),
    );
    assert_eq!(out.status, Status::Solved);
    assert_eq!(out.path, vec![p.start]);
    assert_eq!(out.reported_nodes, 1);
}
