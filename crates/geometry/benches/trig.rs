//! geometry's sine-cosine and arctangent against the standard library's (the platform's C
//! library), on 1024 fixed random headings in [0, 2π) and directions in [−1, 1]², cycled
//! through: what a Dubins query pays for each.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use geometry::sampling::uniform;
use geometry::seed::trial_rng;
use geometry::trig;

fn functions(c: &mut Criterion) {
    let mut rng = trial_rng(9);
    let headings: Vec<f64> = (0..1024)
        .map(|_| uniform(&mut rng, 0.0, std::f64::consts::TAU))
        .collect();
    let directions: Vec<(f64, f64)> = (0..1024)
        .map(|_| (uniform(&mut rng, -1.0, 1.0), uniform(&mut rng, -1.0, 1.0)))
        .collect();
    let mut group = c.benchmark_group("trig");
    let mut i = 0;
    group.bench_function("sin_cos", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            black_box(trig::sin_cos(black_box(headings[i])))
        })
    });
    group.bench_function("sin_cos-std", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            black_box(black_box(headings[i]).sin_cos())
        })
    });
    group.bench_function("atan2", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            let (y, x) = directions[i];
            black_box(trig::atan2(black_box(y), black_box(x)))
        })
    });
    group.bench_function("atan2-std", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            let (y, x) = directions[i];
            black_box(black_box(y).atan2(black_box(x)))
        })
    });
    group.finish();
}

criterion_group!(benches, functions);
criterion_main!(benches);
