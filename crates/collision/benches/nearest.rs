//! Nearest-neighbour queries (the nearest, the nearest with its clearance, the ten nearest) on the
//! self-refining grid holding 10², 10³ and 10⁴ uniform points in [0, 100]², over 1024 fixed
//! random queries cycled through.

use std::hint::black_box;

use collision::PointGrid;
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use geometry::sampling::uniform_point;
use geometry::seed::trial_rng;
use geometry::{Aabb, DVec2};

fn nearest(c: &mut Criterion) {
    let bounds = Aabb::new(DVec2::ZERO, DVec2::splat(100.0));
    let mut rng = trial_rng(2);
    let queries: Vec<DVec2> = (0..1024)
        .map(|_| uniform_point(&mut rng, &bounds))
        .collect();
    let mut group = c.benchmark_group("nearest");
    for n in [100, 1000, 10_000] {
        let mut grid = PointGrid::new(&bounds);
        for _ in 0..n {
            grid.insert(uniform_point(&mut rng, &bounds));
        }
        let mut i = 0;
        group.bench_function(BenchmarkId::new("nearest", n), |b| {
            b.iter(|| {
                i = (i + 1) & 1023;
                black_box(grid.nearest(black_box(queries[i])))
            })
        });
        group.bench_function(BenchmarkId::new("clearance", n), |b| {
            b.iter(|| {
                i = (i + 1) & 1023;
                black_box(grid.nearest_with_clearance(black_box(queries[i])))
            })
        });
        let mut out = Vec::with_capacity(10);
        group.bench_function(BenchmarkId::new("k10", n), |b| {
            b.iter(|| {
                i = (i + 1) & 1023;
                grid.k_nearest(black_box(queries[i]), 10, &mut out);
                black_box(out.len())
            })
        });
    }
    group.finish();
}

criterion_group!(benches, nearest);
criterion_main!(benches);
