//! Scaling with the number of obstacles: `prm` on forests of 10 to 10 000 circles covering the
//! same 10 % of [0, 100]², one `plan` call per iteration, seeds cycling.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use planner_core::seed::{trial_rng, trial_seed};
use planner_core::{PlanOptions, Planner, Problem};
use prm::Prm;
use scenario::generate::forest_problem;

fn scaling(c: &mut Criterion) {
    let prm = Prm::default();
    let seeds: Vec<u64> = (0..64).map(|i| trial_seed(0x5CA1E, i)).collect();
    let mut group = c.benchmark_group("scaling");
    for count in [10, 100, 1000, 10_000] {
        let problem = Problem::new(&forest_problem(&mut trial_rng(count as u64), count));
        let mut i = 0;
        group.bench_with_input(BenchmarkId::new("prm", count), &problem, |b, p| {
            b.iter(|| {
                i = (i + 1) % seeds.len();
                black_box(prm.plan(p, &mut trial_rng(seeds[i]), &PlanOptions::default()))
            })
        });
    }
    group.finish();
}

criterion_group!(benches, scaling);
criterion_main!(benches);
