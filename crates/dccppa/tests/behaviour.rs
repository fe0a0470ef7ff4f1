//! Hand-checkable behaviour of the DCCPPA variants: `dccppa-code` and `dccppa` on the original
//! code's map, whose start has κ = 0.5506 (`docs/paper.md`), and `dccppa-dubins` on forest-12 for a
//! car, whose straight line from start to goal runs into the first circle head-on.

use std::path::Path;

use dccppa::{Dccppa, DccppaCode, DccppaDubins, local_step};
use judge::metrics::paper_kappa;
use judge::validate_path;
use judge::validate_route;
use planner_core::seed::trial_rng;
use planner_core::{EdgeKind, PlanOptions, Planner, Problem, Status};
use scenario::Scenario;

fn scenario(name: &str) -> Scenario {
    Scenario::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../scenarios/{name}.toml")),
    )
    .unwrap()
}

fn graph_options() -> PlanOptions {
    PlanOptions {
        record_graph: true,
        ..PlanOptions::default()
    }
}

#[test]
fn code_jumps_exactly_when_kappa_exceeds_the_threshold() {
    let s = scenario("paper-code");
    let p = &s.problem;
    let kappa_start = paper_kappa(p.start.position, &p.obstacles);
    assert!((kappa_start - 0.5506).abs() < 5e-5);

    // Threshold 0.5 < κ(start): the first move is a jump to a point with κ ≤ 0.5.
    let out = DccppaCode::default().plan(&Problem::new(p), &mut trial_rng(1), &graph_options());
    let graph = out.graph.unwrap();
    assert_eq!(graph.edges[0].kind, EdgeKind::Jump);
    assert!(paper_kappa(out.path[1].position, &p.obstacles) <= 0.5);

    // Threshold 0.6 > κ(start): the first move is one local step of 0.1 toward the goal.
    let relaxed = DccppaCode {
        threshold: 0.6,
        ..DccppaCode::default()
    };
    let out = relaxed.plan(&Problem::new(p), &mut trial_rng(1), &graph_options());
    assert_eq!(out.graph.unwrap().edges[0].kind, EdgeKind::LocalStep);
    assert_eq!(
        out.path[1].position,
        local_step(p.start.position, p.goal.position, 0.1)
    );
}

#[test]
fn code_counts_points_including_the_start_and_ends_within_tolerance() {
    let s = scenario("paper-code");
    for seed in 0..50 {
        let out = DccppaCode::default().plan(
            &Problem::new(&s.problem),
            &mut trial_rng(seed),
            &PlanOptions::default(),
        );
        assert_eq!(out.status, Status::Solved);
        assert_eq!(out.reported_nodes, out.path.len() as u64);
        assert_eq!(out.path[0], s.problem.start);
        let last = out.path.last().unwrap().position;
        assert!((last - s.problem.goal.position).length() <= 0.1);
        assert_eq!(
            out.counters.collision_checks, 0,
            "the original code checks nothing"
        );
    }
}

#[test]
fn code_reports_no_sample_where_the_script_would_crash() {
    // With a threshold no point reaches, the first global search rejects all its draws.
    let strict = DccppaCode {
        threshold: 0.01,
        ..DccppaCode::default()
    };
    let out = strict.plan(
        &Problem::new(&scenario("paper-code").problem),
        &mut trial_rng(3),
        &PlanOptions::default(),
    );
    assert_eq!(out.status, Status::Failed(planner_core::Failure::NoSample));
    assert_eq!(out.counters.samples, 100);
}

#[test]
fn fair_nodes_respect_the_threshold_and_paths_are_valid() {
    for name in ["paper-code", "paper-figure"] {
        let s = scenario(name);
        let p = &s.problem;
        let mut solved = 0;
        for seed in 0..200 {
            let out = Dccppa::default().plan(
                &Problem::new(p),
                &mut trial_rng(seed),
                &PlanOptions::default(),
            );
            if out.status != Status::Solved {
                continue;
            }
            solved += 1;
            assert_eq!(validate_path(p, &out.path), Ok(()), "{name} seed {seed}");
            // Every node but the start and the goal itself (a jump may end within the tolerance).
            for pose in out.path[1..]
                .iter()
                .filter(|q| q.position != p.goal.position)
            {
                assert!(
                    paper_kappa(pose.position, &p.obstacles) <= 0.5,
                    "{name} seed {seed}"
                );
            }
        }
        assert!(solved >= 150, "{name}: solved {solved} of 200");
    }
}

#[test]
fn fair_steps_locally_when_the_step_is_acceptable() {
    // With the threshold relaxed above κ everywhere near the start, the first move is the local
    // step; on the original map the straight line is free, so every move is.
    let relaxed = Dccppa {
        threshold: 10.0,
        ..Dccppa::default()
    };
    let p = &scenario("paper-code").problem;
    let out = relaxed.plan(&Problem::new(p), &mut trial_rng(1), &graph_options());
    assert!(
        out.graph
            .unwrap()
            .edges
            .iter()
            .all(|e| e.kind == EdgeKind::LocalStep)
    );
    // 113 steps of 0.1 leave 8√2 − 11.3 = 0.0137 to go, within the tolerance: 114 points.
    assert_eq!(out.path.len(), 114);
    assert_eq!(out.counters.samples, 0);
}

/// The local steps follow the Dubins curve to the goal straight into the circle at (20, 20), and
/// stop with the car facing it closer than its turning radius: no forward curve escapes, so the
/// walk must back up and jump. Every solved path is a valid drive that ends at the goal pose, and
/// every node but the start and the goal respects the threshold.
#[test]
fn dubins_backs_out_of_dead_ends_and_drives_valid_paths_to_the_goal_pose() {
    let s = scenario("forest-12-dubins");
    let p = &s.problem;
    let radius = p.turning_radius.unwrap();
    let mut solved = 0;
    for seed in 0..30 {
        let out =
            DccppaDubins::default().plan(&Problem::new(p), &mut trial_rng(seed), &graph_options());
        if out.status != Status::Solved {
            continue;
        }
        solved += 1;
        assert_eq!(
            validate_route(p, &out.path, &out.curves),
            Ok(()),
            "seed {seed}"
        );
        assert_eq!(*out.path.last().unwrap(), p.goal, "seed {seed}");
        assert!(
            out.curves
                .iter()
                .all(|c| c.max_curvature() <= 1.0 / radius + 1e-9)
        );
        let last = out.path.len() - 1;
        for pose in &out.path[1..last] {
            assert!(
                paper_kappa(pose.position, &p.obstacles) <= 0.5,
                "seed {seed}"
            );
        }
        let graph = out.graph.unwrap();
        assert!(
            graph.edges.iter().any(|e| e.kind == EdgeKind::Jump),
            "seed {seed}"
        );
    }
    // 50 of 50 solved in a measured run; the floor only keeps the checks above from being vacuous.
    assert!(solved >= 20, "solved {solved} of 30");
}
