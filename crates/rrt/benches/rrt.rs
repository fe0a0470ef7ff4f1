//! Both RRT variants, one `plan` call per iteration, seeds cycling over 256 trial seeds so the
//! figure is a distribution over trials, not one lucky seed.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use planner_core::seed::{trial_rng, trial_seed};
use planner_core::{PlanOptions, Planner, Problem, Scenario};
use rrt::{Rrt, RrtCode};

fn scenario(name: &str) -> Problem {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../scenarios/{name}.toml"));
    Scenario::load(&file).expect("shipped scenarios load").problem
}

fn bench(c: &mut Criterion, group: &str, problem: &Problem, planners: &[(&str, &dyn Planner)]) {
    let seeds: Vec<u64> = (0..256).map(|i| trial_seed(0xBE7C, i)).collect();
    let mut g = c.benchmark_group(group);
    for (name, planner) in planners {
        let mut i = 0;
        g.bench_function(*name, |b| {
            b.iter(|| {
                i = (i + 1) % seeds.len();
                black_box(planner.plan(problem, &mut trial_rng(seeds[i]), &PlanOptions::default()))
            })
        });
    }
    g.finish();
}

fn planners(c: &mut Criterion) {
    let code = RrtCode::default();
    let fair = Rrt::default();
    bench(
        c,
        "paper-code",
        &scenario("paper-code"),
        &[("rrt-code", &code), ("rrt", &fair)],
    );
    // On forest-12 the peers ran with range 5 and goal bias 0.05 (OMPL's setup in REFERENCE.md).
    let forest = Rrt {
        step: 5.0,
        goal_bias: 0.05,
        ..Rrt::default()
    };
    bench(
        c,
        "forest-12",
        &scenario("forest-12"),
        &[("rrt-code", &code), ("rrt", &forest)],
    );
}

criterion_group!(benches, planners);
criterion_main!(benches);
