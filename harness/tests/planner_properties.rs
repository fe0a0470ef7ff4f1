//! Properties every registered planner must have, checked through the registry so a new planner
//! is covered by adding it there.
//!
//! - Over random maps of circles, rectangles and polygons, every `solved` outcome of a fair
//!   planner passes the independent validator, and its reported count is its path's node count.
//! - On a map whose goal is walled off, every fair planner stops with `budget`, and every path a
//!   `-code` planner claims is rejected by the validator.
//! - The same seed gives the same outcome.

use std::path::Path;

use harness::registry::{self, PLANNERS};
use planner_core::generate::{MapSpec, random_problem};
use planner_core::seed::trial_rng;
use planner_core::{Aabb, DVec2, Failure, PlanOptions, Planner, Scenario, Status, validate_path};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;

const FAIR: [&str; 3] = ["dccppa", "rrt", "prm"];

fn planner(id: &str) -> Box<dyn Planner> {
    planner_with(id, "")
}

fn planner_with(id: &str, params: &str) -> Box<dyn Planner> {
    registry::find(id)
        .unwrap()
        .build(&toml::from_str(params).unwrap())
        .unwrap()
        .planner
}

/// The fair planners with budgets small enough for hundreds of random maps. On cluttered maps
/// DCCPPA's κ threshold often leaves no acceptable point, and it would spend its default budget
/// (a second) on each; validity of what it does solve does not depend on the budget.
fn quick_fair_planners() -> Vec<(&'static str, Box<dyn Planner>)> {
    vec![
        (
            "dccppa",
            planner_with("dccppa", "max_iterations = 2000\nmax_samples = 20000"),
        ),
        ("rrt", planner("rrt")),
        ("prm", planner("prm")),
    ]
}

fn random_map(seed: u64, obstacles: usize) -> planner_core::Problem {
    let spec = MapSpec {
        bounds: Aabb::new(DVec2::ZERO, DVec2::splat(10.0)),
        obstacles,
        max_size: 1.5,
        goal_tolerance: 0.1,
    };
    random_problem(&mut trial_rng(seed), &spec)
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 150,
        rng_seed: RngSeed::Fixed(0x9A7E),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn every_solved_path_is_valid(map_seed in any::<u64>(), plan_seed in any::<u64>(), obstacles in 0..16usize) {
        let problem = random_map(map_seed, obstacles);
        for (id, planner) in quick_fair_planners() {
            let out = planner.plan(&problem, &mut trial_rng(plan_seed), &PlanOptions::default());
            if out.status == Status::Solved {
                prop_assert_eq!(validate_path(&problem, &out.path), Ok(()), "{} on map {}", id, map_seed);
                prop_assert_eq!(out.reported_nodes, out.path.len() as u64);
            } else {
                prop_assert!(out.path.is_empty() || validate_path(&problem, &out.path).is_err());
            }
        }
    }
}

/// Keeps the property above from passing vacuously: on the same kind of maps, each fair planner
/// does solve a fair share (floors far below what they reach, not tuned results).
#[test]
fn fair_planners_solve_most_random_maps() {
    for (id, planner) in quick_fair_planners() {
        let solved = (0..100u64)
            .filter(|&seed| {
                let problem = random_map(seed, (seed % 16) as usize);
                planner
                    .plan(&problem, &mut trial_rng(seed), &PlanOptions::default())
                    .status
                    == Status::Solved
            })
            .count();
        let floor = if id == "dccppa" { 10 } else { 80 };
        assert!(solved >= floor, "{id} solved {solved} of 100");
        eprintln!("{id}: solved {solved} of 100 random maps");
    }
}

fn walled_goal() -> Scenario {
    Scenario::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/walled-goal.toml")).unwrap()
}

#[test]
fn fair_planners_run_to_their_budget_when_the_goal_is_walled_off() {
    let scenario = walled_goal();
    for id in FAIR {
        for seed in 0..3 {
            let out = planner(id).plan(&scenario.problem, &mut trial_rng(seed), &PlanOptions::default());
            assert_eq!(out.status, Status::Failed(Failure::Budget), "{id}, seed {seed}");
            assert!(out.counters.iterations > 0);
        }
    }
}

#[test]
fn code_planners_claims_through_walls_are_rejected() {
    let scenario = walled_goal();
    let mut claims = 0;
    for spec in PLANNERS.iter().filter(|p| p.id.ends_with("-code")) {
        let planner = spec.build(&toml::Table::new()).unwrap().planner;
        for seed in 0..20 {
            let out = planner.plan(&scenario.problem, &mut trial_rng(seed), &PlanOptions::default());
            if out.status == Status::Solved {
                claims += 1;
                assert!(
                    validate_path(&scenario.problem, &out.path).is_err(),
                    "{} seed {seed}",
                    spec.id
                );
            }
        }
    }
    // dccppa-code ignores walls entirely, so it always "reaches" the goal: the check above is
    // exercised.
    assert!(claims >= 20, "{claims}");
}

#[test]
fn same_seed_same_outcome() {
    let scenario =
        Scenario::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/paper-figure.toml"))
            .unwrap();
    for spec in PLANNERS {
        let planner = spec.build(&toml::Table::new()).unwrap().planner;
        let options = PlanOptions {
            record_graph: true,
            ..PlanOptions::default()
        };
        let a = planner.plan(&scenario.problem, &mut trial_rng(42), &options);
        let b = planner.plan(&scenario.problem, &mut trial_rng(42), &options);
        assert_eq!(a, b, "{}", spec.id);
    }
}
