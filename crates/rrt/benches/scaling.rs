//! Scaling with the number of obstacles: forests of 10 to 10 000 circles covering the same 10 %
//! of [0, 100]². `segment_free` times one collision query (random segments of length up to 2),
//! `rrt` one `plan` call (step 1), seeds cycling.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use planner_core::sampling::uniform_point;
use planner_core::seed::{trial_rng, trial_seed};
use planner_core::{DVec2, PlanOptions, Planner, Problem, Step};
use rrt::Rrt;
use scenario::generate::forest_problem;

fn scaling(c: &mut Criterion) {
    let rrt = Rrt {
        step: Step::Fixed(1.0),
        goal_bias: 0.05,
        ..Rrt::default()
    };
    let seeds: Vec<u64> = (0..64).map(|i| trial_seed(0x5CA1E, i)).collect();
    let mut group = c.benchmark_group("scaling");
    for count in [10, 100, 1000, 10_000] {
        let problem = Problem::new(&forest_problem(&mut trial_rng(count as u64), count));
        let mut rng = trial_rng(7);
        let segments: Vec<(DVec2, DVec2)> = (0..1024)
            .map(|_| {
                let a = uniform_point(&mut rng, problem.world.bounds());
                let b = (a + DVec2::new(rng_step(&mut rng), rng_step(&mut rng)))
                    .clamp(DVec2::ZERO, DVec2::splat(100.0));
                (a, b)
            })
            .collect();
        let mut i = 0;
        group.bench_with_input(BenchmarkId::new("segment_free", count), &problem, |b, p| {
            b.iter(|| {
                i = (i + 1) & 1023;
                let (a, z) = segments[i];
                black_box(p.world.segment_free(a, z))
            })
        });
        let mut i = 0;
        group.bench_with_input(BenchmarkId::new("rrt", count), &problem, |b, p| {
            b.iter(|| {
                i = (i + 1) % seeds.len();
                black_box(rrt.plan(p, &mut trial_rng(seeds[i]), &PlanOptions::default()))
            })
        });
    }
    group.finish();
}

fn rng_step(rng: &mut planner_core::ChaCha8Rng) -> f64 {
    planner_core::sampling::uniform(rng, -1.414, 1.414)
}

criterion_group!(benches, scaling);
criterion_main!(benches);
