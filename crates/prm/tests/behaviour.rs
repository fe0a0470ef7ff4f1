//! Hand-checkable behaviour of the fair PRM.

use std::path::Path;

use judge::validate_path;
use planner_core::seed::trial_rng;
use planner_core::{PlanOptions, Planner, Problem, Status};
use prm::Prm;
use scenario::Scenario;

fn scenario(name: &str) -> Scenario {
    Scenario::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../scenarios/{name}.toml")),
    )
    .unwrap()
}

#[test]
fn free_straight_line_is_found_before_any_sample() {
    // On the original code's map the segment start → goal is free (clearance 0.414): the goal's
    // first connection, to the start, solves it.
    let s = scenario("paper-code");
    let out = Prm::default().plan(
        &Problem::new(&s.problem),
        &mut trial_rng(0),
        &PlanOptions::default(),
    );
    assert_eq!(out.status, Status::Solved);
    assert_eq!(out.path, vec![s.problem.start, s.problem.goal]);
    assert_eq!(out.counters.samples, 0);
}

#[test]
fn fair_prm_paths_and_roadmaps_are_valid_on_the_figure_map() {
    let s = scenario("paper-figure");
    let problem = Problem::new(&s.problem);
    let world = &problem.world;
    let options = PlanOptions {
        record_graph: true,
        ..PlanOptions::default()
    };
    for seed in 0..100 {
        let out = Prm::default().plan(&Problem::new(&s.problem), &mut trial_rng(seed), &options);
        assert_eq!(out.status, Status::Solved, "seed {seed}");
        assert_eq!(validate_path(&s.problem, &out.path), Ok(()));
        assert_eq!(out.reported_nodes, out.path.len() as u64);
        // The whole roadmap is collision-free, not only the path through it.
        let graph = out.graph.unwrap();
        assert_eq!(graph.vertices.len() as u64, out.counters.vertices);
        assert_eq!(graph.edges.len() as u64, out.counters.edges);
        assert!(graph.vertices.iter().all(|&v| world.point_free(v)));
        for e in &graph.edges {
            assert!(world.segment_free(
                graph.vertices[e.from as usize],
                graph.vertices[e.to as usize]
            ));
        }
    }
}
