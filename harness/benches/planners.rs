//! Every registered planner on `paper-code` and `forest-12`, one `plan` call per iteration, seeds
//! cycling over 256 trial seeds so the figure averages over trials instead of timing one lucky
//! seed.
//!
//! Planners come from the registry with their default parameters, except where `planners.toml`
//! sets others: on `forest-12` and `forest-12-dubins` the RRT family runs as the peers did and
//! the fair DCCPPA takes steps of 1 on the 100-unit map. Planners that steer a car run on
//! `forest-12-dubins` only. A planner is benchmarked by being registered. A benchmark is named by
//! the planner's label as the experiments name it: an anytime planner stopped at its first
//! solution is `<id>-first` (`rrt-star-first`), as in `scenarios/curvature.toml`, so one name
//! means one thing in every results folder.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use harness::registry::PLANNERS;
use planner_core::seed::{trial_rng, trial_seed};
use planner_core::{PlanOptions, Problem};
use scenario::Scenario;

fn scenario(name: &str) -> Problem {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../scenarios/{name}.toml"));
    Problem::new(
        &Scenario::load(&file)
            .expect("shipped scenarios load")
            .problem,
    )
}

/// The parameters `planners.toml` gives planner `id` on map `scenario` (none: its defaults).
fn params(scenario: &str, id: &str) -> toml::Table {
    let all: toml::Table =
        toml::from_str(include_str!("planners.toml")).expect("planners.toml parses");
    all.get(scenario)
        .and_then(|planners| planners.get(id))
        .and_then(|p| p.as_table().cloned())
        .unwrap_or_default()
}

fn planners(c: &mut Criterion) {
    let seeds: Vec<u64> = (0..256).map(|i| trial_seed(0xBE7C, i)).collect();
    for name in ["paper-code", "forest-12", "forest-12-dubins"] {
        let problem = scenario(name);
        let mut group = c.benchmark_group(name);
        // Each planner on the maps it applies to; on forest-12-dubins only those that steer.
        for spec in PLANNERS.iter().filter(|spec| {
            spec.supports(&problem).is_ok()
                && (name != "forest-12-dubins" || spec.supports(&scenario("forest-12")).is_err())
        }) {
            let params = params(name, spec.id);
            let planner = spec
                .build(&params)
                .expect("registered defaults build")
                .planner;
            let label = if params.get("stop_at_first") == Some(&true.into()) {
                format!("{}-first", spec.id)
            } else {
                spec.id.to_string()
            };
            let mut i = 0;
            group.bench_function(label, |b| {
                b.iter(|| {
                    i = (i + 1) % seeds.len();
                    black_box(planner.plan(
                        &problem,
                        &mut trial_rng(seeds[i]),
                        &PlanOptions::default(),
                    ))
                })
            });
        }
        group.finish();
    }
}

criterion_group!(benches, planners);
criterion_main!(benches);
