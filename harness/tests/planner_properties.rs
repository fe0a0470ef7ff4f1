//! Properties every registered planner must have, checked through the registry so a new planner
//! is covered by adding it there.
//!
//! - Over random maps of circles, rectangles and polygons, every `solved` outcome of a contestant
//!   (a fair or standard planner: neither as-coded nor an oracle) passes the independent
//!   validator, curves included, and its reported count is its path's node count. Planners that
//!   need headings get the same maps with random start and goal headings and a turning radius,
//!   and their curves must turn no tighter than it.
//! - On a map whose goal is walled off, every contestant stops with `budget`, and every path a
//!   `-code` planner claims is rejected by the validator.
//! - The same seed gives the same outcome.
//!
//! The oracles (kind reference) have tests of their own against known optima
//! (`reference_planners.rs`).

use std::f64::consts::TAU;
use std::path::Path;

mod common;

use common::with_budgets;
use harness::registry::{self, Kind, PLANNERS, PlannerSpec};
use judge::validate_path;
use judge::validate_route;
use planner_core::sampling::uniform;
use planner_core::seed::trial_rng;
use planner_core::{Aabb, DVec2, Failure, PlanOptions, Planner, Problem, Status};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use scenario::Scenario;
use scenario::generate::{MapSpec, random_problem};

/// The turning radius of the random maps' vehicle (the maps are 10 wide).
const RADIUS: f64 = 0.25;

/// The planner as built from `params`, shortcutting included when they ask for it.
fn planner_with(id: &str, params: &str) -> Box<dyn Planner> {
    Box::new(with_budgets(registry::find(id).unwrap(), params))
}

/// Every contestant (fair and standard planners: neither as-coded nor an oracle), with budgets
/// small enough for hundreds of random maps. On cluttered maps DCCPPA's κ threshold often leaves
/// no acceptable point, and it would spend its default budget (a second) on each; validity of
/// what a planner does solve does not depend on its budget.
fn quick_fair_planners() -> Vec<(&'static PlannerSpec, Box<dyn Planner>)> {
    PLANNERS
        .iter()
        .filter(|spec| matches!(spec.kind, Kind::Fair | Kind::Standard))
        .map(|spec| {
            let params = match spec.id {
                "dccppa" | "dccppa-dubins" => "max_iterations = 2000\nmax_samples = 20000",
                "rrt" | "prm" | "prm-star" => "",
                "prm-dubins" => "max_samples = 1500",
                // RRT* spends its whole budget improving; a small one keeps the suite quick.
                id if id.contains("rrt-star") => "max_iterations = 600",
                _ => "max_iterations = 5000",
            };
            (spec, planner_with(spec.id, params))
        })
        .collect()
}

fn random_map(seed: u64, obstacles: usize) -> scenario::Problem {
    let spec = MapSpec {
        bounds: Aabb::new(DVec2::ZERO, DVec2::splat(10.0)),
        obstacles,
        max_size: 1.5,
        goal_tolerance: 0.1,
    };
    random_problem(&mut trial_rng(seed), &spec)
}

/// `problem` as `spec`'s planner needs it: unchanged; or with the robot's top speed, for a
/// planner that plans in time; or with the `headings` and the vehicle's turning radius.
fn fit(spec: &PlannerSpec, problem: &scenario::Problem, headings: (f64, f64)) -> scenario::Problem {
    let mut fitted = problem.clone();
    if spec.supports(&Problem::new(&fitted)).is_ok() {
        return fitted;
    }
    fitted.timing = Some(scenario::Timing {
        speed: 1.0,
        motions: Vec::new(),
    });
    if spec.supports(&Problem::new(&fitted)).is_ok() {
        return fitted;
    }
    fitted.timing = None;
    fitted.start.heading = Some(headings.0);
    fitted.goal.heading = Some(headings.1);
    fitted.turning_radius = Some(RADIUS);
    fitted
}

/// The map as `spec`'s planner needs it ([`fit`]), headings drawn from the map's seed.
fn map_for(spec: &PlannerSpec, seed: u64, obstacles: usize) -> scenario::Problem {
    let mut rng = trial_rng(seed ^ 0xD0B1);
    let headings = (uniform(&mut rng, 0.0, TAU), uniform(&mut rng, 0.0, TAU));
    let problem = fit(spec, &random_map(seed, obstacles), headings);
    assert_eq!(
        spec.supports(&Problem::new(&problem)),
        Ok(()),
        "{}",
        spec.id
    );
    problem
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 150,
        rng_seed: RngSeed::Fixed(0x9A7E),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn every_solved_path_is_valid(
        map_seed in any::<u64>(),
        plan_seed in any::<u64>(),
        obstacles in 0..16usize,
    ) {
        for (spec, planner) in quick_fair_planners() {
            let problem = map_for(spec, map_seed, obstacles);
            let planning = Problem::new(&problem);
            let out = planner.plan(&planning, &mut trial_rng(plan_seed), &PlanOptions::default());
            if out.status == Status::Solved {
                prop_assert_eq!(
                    harness::trial::verdict(&problem, &out),
                    Ok(()),
                    "{} on map {}",
                    spec.id,
                    map_seed
                );
                prop_assert_eq!(out.reported_nodes, out.path.len() as u64);
                for curve in &out.curves {
                    prop_assert!(curve.max_curvature() <= 1.0 / RADIUS + 1e-9, "{}", spec.id);
                }
            } else {
                let rejected = harness::trial::verdict(&problem, &out).is_err();
                prop_assert!(out.path.is_empty() || rejected);
            }
        }
    }
}

/// Keeps the property above from passing vacuously: on the same kind of maps, each fair planner
/// does solve a fair share (floors far below what they reach, not tuned results).
#[test]
fn fair_planners_solve_most_random_maps() {
    for (spec, planner) in quick_fair_planners() {
        let solved = (0..100u64)
            .filter(|&seed| {
                let problem = map_for(spec, seed, (seed % 16) as usize);
                planner
                    .plan(
                        &Problem::new(&problem),
                        &mut trial_rng(seed),
                        &PlanOptions::default(),
                    )
                    .status
                    == Status::Solved
            })
            .count();
        let floor = if spec.id.starts_with("dccppa") {
            10
        } else {
            60
        };
        eprintln!("{}: solved {solved} of 100 random maps", spec.id);
        assert!(solved >= floor, "{} solved {solved} of 100", spec.id);
    }
}

fn walled_goal() -> Scenario {
    Scenario::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/walled-goal.toml"))
        .unwrap()
}

#[test]
fn fair_planners_run_to_their_budget_when_the_goal_is_walled_off() {
    let scenario = walled_goal();
    for (spec, planner) in quick_fair_planners() {
        let problem = fit(spec, &scenario.problem, (0.0, 0.0));
        for seed in 0..3 {
            let out = planner.plan(
                &Problem::new(&problem),
                &mut trial_rng(seed),
                &PlanOptions::default(),
            );
            // FMT* draws its batch, then marches until nothing is open: every sample it
            // reached explored, it says so rather than running out of a budget.
            let expected = match spec.id {
                "fmt-star" => Failure::Disconnected,
                _ => Failure::Budget,
            };
            assert_eq!(
                out.status,
                Status::Failed(expected),
                "{}, seed {seed}",
                spec.id
            );
            assert!(out.counters.iterations > 0);
        }
    }
}

/// A planner that needs headings, run on a map without them anyway (a library user can), fails
/// with the reason instead of panicking.
#[test]
fn planners_say_what_a_map_lacks() {
    let problem = random_map(1, 3);
    for spec in PLANNERS
        .iter()
        .filter(|spec| spec.steering == registry::SteeringKind::Dubins)
    {
        let out = planner_with(spec.id, "").plan(
            &Problem::new(&problem),
            &mut trial_rng(1),
            &PlanOptions::default(),
        );
        assert!(
            matches!(
                &out.status,
                Status::Failed(Failure::Unsupported(why)) if why.contains("turning_radius")
            ),
            "{}: {:?}",
            spec.id,
            out.status
        );
    }
}

#[test]
fn code_planners_claims_through_walls_are_rejected() {
    let scenario = walled_goal();
    let mut claims = 0;
    for spec in PLANNERS.iter().filter(|p| p.kind == Kind::AsCoded) {
        let planner = spec.build(&toml::Table::new()).unwrap().planner;
        for seed in 0..20 {
            let out = planner.plan(
                &Problem::new(&scenario.problem),
                &mut trial_rng(seed),
                &PlanOptions::default(),
            );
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
    let scenario = Scenario::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/paper-figure.toml"),
    )
    .unwrap();
    for spec in PLANNERS {
        let planner = spec.build(&toml::Table::new()).unwrap().planner;
        let options = PlanOptions {
            record_graph: true,
            ..PlanOptions::default()
        };
        let problem = fit(spec, &scenario.problem, (1.0, -2.0));
        // Everything but the improvements' wall-clock times, which are the machine's.
        let untimed = |mut outcome: planner_core::Outcome| {
            for improvement in &mut outcome.cost_trace {
                improvement.elapsed = std::time::Duration::ZERO;
            }
            outcome
        };
        let a = planner.plan(&Problem::new(&problem), &mut trial_rng(42), &options);
        let b = planner.plan(&Problem::new(&problem), &mut trial_rng(42), &options);
        assert_eq!(untimed(a), untimed(b), "{}", spec.id);
    }
}

/// `simplify = true` works for every contestant: the shortcut path is valid, never longer than
/// the raw one, and for tree planners usually shorter; the raw path is left as found.
#[test]
fn shortcutting_keeps_paths_valid_and_shortens_them() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios");
    let plain = Scenario::load(&dir.join("forest-12.toml")).unwrap().problem;
    let dubins = Scenario::load(&dir.join("forest-12-dubins.toml"))
        .unwrap()
        .problem;
    for spec in PLANNERS
        .iter()
        .filter(|s| matches!(s.kind, Kind::Fair | Kind::Standard))
    {
        let problem = if spec.supports(&Problem::new(&plain)).is_ok() {
            &plain
        } else {
            &dubins
        };
        let step = match spec.id {
            "prm" | "prm-star" | "prm-dubins" => "",
            "dccppa" | "dccppa-dubins" => "step = 1.0\n",
            id if id.starts_with("rrt-star") => "step = 5.0\nmax_iterations = 300\n",
            _ => "step = 5.0\n",
        };
        let raw = planner_with(spec.id, step);
        let simplified = planner_with(spec.id, &format!("{step}simplify = true"));
        let (mut shorter, mut solved) = (0, 0);
        for seed in 0..10 {
            let a = raw.plan(
                &Problem::new(problem),
                &mut trial_rng(seed),
                &PlanOptions::default(),
            );
            let b = simplified.plan(
                &Problem::new(problem),
                &mut trial_rng(seed),
                &PlanOptions::default(),
            );
            assert_eq!(
                (&a.path, &a.curves),
                (&b.path, &b.curves),
                "{}: the raw path is kept",
                spec.id
            );
            let Some(route) = b.simplified else {
                assert_ne!(b.status, Status::Solved, "{}", spec.id);
                continue;
            };
            solved += 1;
            assert_eq!(
                validate_route(problem, &route.path, &route.curves),
                Ok(()),
                "{} seed {seed}",
                spec.id
            );
            let before = planner_core::Route {
                path: a.path.clone(),
                curves: a.curves.clone(),
            }
            .length();
            assert!(route.length() <= before + 1e-9, "{} seed {seed}", spec.id);
            shorter += usize::from(route.length() < before - 1e-9);
        }
        // Tree paths zigzag, so most shorten; a roadmap's shortest path may have nothing to cut.
        if !spec.id.starts_with("prm") {
            assert!(
                solved == 0 || shorter * 2 >= solved,
                "{}: {shorter} of {solved} shortened",
                spec.id
            );
        }
    }
}
