//! A Dubins shortest-path query over 1024 fixed random pairs of poses in [0, 100]² with radius
//! 1, cycled through: the distance from two states (sines and cosines of both headings taken
//! per query), the distance between prepared states (headings' sines and cosines at hand, what a
//! tree's nearest-vertex search uses), and the full curve (what extension and collision checking
//! use).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use geometry::dubins;
use geometry::sampling::{uniform, uniform_point};
use geometry::seed::trial_rng;
use geometry::{Aabb, DVec2, Oriented, State};

fn queries(c: &mut Criterion) {
    let area = Aabb::new(DVec2::ZERO, DVec2::splat(100.0));
    let mut rng = trial_rng(8);
    let mut state = || State {
        position: uniform_point(&mut rng, &area),
        heading: uniform(&mut rng, 0.0, std::f64::consts::TAU),
    };
    let pairs: Vec<(State, State)> = (0..1024).map(|_| (state(), state())).collect();
    let mut group = c.benchmark_group("dubins");
    let mut i = 0;
    group.bench_function("distance", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            let (from, to) = pairs[i];
            black_box(dubins::distance(black_box(from), black_box(to), 1.0))
        })
    });
    let prepared: Vec<(Oriented, Oriented)> = pairs
        .iter()
        .map(|&(from, to)| (Oriented::of(from), Oriented::of(to)))
        .collect();
    group.bench_function("distance-prepared", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            let (from, to) = &prepared[i];
            black_box(dubins::distance_oriented(
                black_box(from),
                black_box(to),
                1.0,
            ))
        })
    });
    group.bench_function("shortest", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            let (from, to) = pairs[i];
            black_box(dubins::shortest(black_box(from), black_box(to), 1.0))
        })
    });
    group.finish();
}

criterion_group!(benches, queries);
criterion_main!(benches);
