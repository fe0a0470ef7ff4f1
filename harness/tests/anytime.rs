//! The asymptotically optimal planners the field cites reach the optimum. On forest-12, in 50
//! seeded trials each, Informed RRT* and BIT* on a shared budget of 2·10⁴ collision checks, and
//! FMT* on one batch of 160 000 samples, each end within 1 % of the optimum in at least 45
//! (90 %). The optimum is the visibility graph's exact shortest path to the path's own end
//! (`reference`, which shares no code with the planners). Every path must pass the judge.
//!
//! The check budget is about twice the most any of 20 trials needed in a release run (BIT*
//! 2 167 checks, Informed RRT* 9 362). FMT* at 80 000 samples had 9 of 20 trials within 1 % and
//! at 160 000 all 20. So the floor tests convergence, not luck.

use std::path::Path;

use harness::registry;
use planner_core::seed::trial_rng;
use planner_core::{Limits, PlanOptions, Problem, Status};
use reference::visibility::{RoadmapCache, optimal_length};
use scenario::Scenario;

const TRIALS: u64 = 50;
const CHECKS: u64 = 20_000;

#[test]
fn optimal_planners_end_within_one_percent_of_the_optimum() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/forest-12.toml");
    let spec = Scenario::load(&file).unwrap().problem;
    let problem = Problem::new(&spec);
    let cache = RoadmapCache::default();
    let options = PlanOptions {
        limits: Limits {
            collision_checks: Some(CHECKS),
            ..Limits::default()
        },
        ..PlanOptions::default()
    };
    let unlimited = PlanOptions::default();
    // Under the shared budget the planner's own cap is lifted, as under an experiment's
    // [budget]; FMT* draws one batch, its size its budget.
    for (id, params, options) in [
        ("informed-rrt-star", "max_iterations = 1000000000", &options),
        ("bit-star", "max_samples = 1000000000", &options),
        ("fmt-star", "samples = 160000", &unlimited),
    ] {
        let params: toml::Table = toml::from_str(params).unwrap();
        let planner = registry::find(id).unwrap().build(&params).unwrap().planner;
        let mut within = 0;
        for seed in 0..TRIALS {
            let out = planner.plan(&problem, &mut trial_rng(seed), options);
            assert_eq!(out.status, Status::Solved, "{id} seed {seed}");
            let verdict = judge::validate_route(&spec, &out.path, &out.curves);
            assert_eq!(verdict, Ok(()), "{id} seed {seed}");
            let end = out.path.last().unwrap().position;
            let start = spec.start.position;
            let optimum = optimal_length(&cache, &problem.world, start, end, 0.0).unwrap();
            let length = planner_core::outcome::length_of(&out.path, &out.curves);
            within += u64::from(length <= 1.01 * optimum);
        }
        assert!(
            within * 10 >= TRIALS * 9,
            "{id}: {within} of {TRIALS} within 1 %"
        );
    }
}
