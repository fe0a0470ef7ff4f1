//! The exact collision predicates: a point and a segment against each obstacle kind, over 1024
//! fixed random queries cycled through (about half of them hits), one query per iteration.

use std::hint::black_box;

use collision::Intersects;
use criterion::{Criterion, criterion_group, criterion_main};
use geometry::sampling::uniform_point;
use geometry::seed::trial_rng;
use geometry::{Aabb, DVec2, Obstacle};
use scenario::generate::star_polygon;

fn collision(c: &mut Criterion) {
    let area = Aabb::new(DVec2::splat(-2.0), DVec2::splat(2.0));
    let mut rng = trial_rng(1);
    let points: Vec<DVec2> = (0..1024).map(|_| uniform_point(&mut rng, &area)).collect();
    let segments: Vec<(DVec2, DVec2)> = (0..1024)
        .map(|_| {
            let a = uniform_point(&mut rng, &area);
            (a, a + (uniform_point(&mut rng, &area) - a) * 0.5)
        })
        .collect();
    let obstacles = [
        ("circle", Obstacle::circle(DVec2::ZERO, 1.0)),
        (
            "rect",
            Obstacle::rect(DVec2::splat(-1.0), DVec2::splat(1.0)),
        ),
        (
            "polygon-8",
            Obstacle::Polygon(star_polygon(&mut rng, DVec2::ZERO, 1.4, 8)),
        ),
    ];
    let mut group = c.benchmark_group("collision");
    for (name, obstacle) in &obstacles {
        let mut i = 0;
        group.bench_function(format!("point-{name}"), |b| {
            b.iter(|| {
                i = (i + 1) & 1023;
                black_box(obstacle.contains(black_box(points[i])))
            })
        });
        let mut i = 0;
        group.bench_function(format!("segment-{name}"), |b| {
            b.iter(|| {
                i = (i + 1) & 1023;
                let (a, z) = segments[i];
                black_box(obstacle.intersects_segment(black_box(a), black_box(z)))
            })
        });
    }
    group.finish();
}

criterion_group!(benches, collision);
criterion_main!(benches);
