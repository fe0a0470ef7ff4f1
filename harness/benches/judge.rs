//! The judge in space and time against the judge on the map frozen at t = 0, on the paths the
//! planners return: RRT's straight paths on `moving-crossing` (`validate_timed` through
//! `validate_untimed`) and RRT-Dubins's curves on `moving-crossing-car` (the certified arc
//! search, `validate_curves_in_time`). Paths are planned once, outside the timing, from 64 trial
//! seeds; one iteration judges one path, cycling over them. Judging is outside a trial's timed
//! `plan`; this measures what it adds to a run.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use planner_core::seed::{trial_rng, trial_seed};
use planner_core::{Curve, PlanOptions, Pose, Problem, Status};
use scenario::Scenario;

fn scenario(name: &str) -> scenario::Problem {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../scenarios/{name}.toml"));
    Scenario::load(&file)
        .expect("shipped scenarios load")
        .problem
}

/// The solved paths of `planner` on `spec` over 64 seeds.
fn paths(spec: &scenario::Problem, planner: &str) -> Vec<(Vec<Pose>, Vec<Curve>)> {
    let built = harness::registry::find(planner)
        .expect("registered")
        .build(&toml::Table::new())
        .expect("defaults build");
    let problem = Problem::new(spec);
    (0..64)
        .map(|i| {
            let mut rng = trial_rng(trial_seed(0x7E57, i));
            built
                .planner
                .plan(&problem, &mut rng, &PlanOptions::default())
        })
        .filter(|o| o.status == Status::Solved)
        .map(|o| (o.path, o.curves))
        .collect()
}

fn judge_in_time(c: &mut Criterion) {
    for (name, planner) in [
        ("moving-crossing", "rrt"),
        ("moving-crossing-car", "rrt-dubins"),
    ] {
        let moving = scenario(name);
        let frozen = scenario::Problem {
            obstacles: (0..moving.obstacles.len())
                .map(|i| moving.obstacle_at(i, 0.0))
                .collect(),
            timing: None,
            ..moving.clone()
        };
        let solved = paths(&moving, planner);
        let mut group = c.benchmark_group(format!("judge/{name}/{planner}"));
        for (label, problem) in [("in-time", &moving), ("frozen-at-0", &frozen)] {
            let mut k = 0;
            group.bench_function(label, |b| {
                b.iter(|| {
                    let (path, curves) = &solved[k % solved.len()];
                    k += 1;
                    black_box(judge::validate_untimed(problem, path, curves))
                })
            });
        }
        group.finish();
    }
}

criterion_group!(benches, judge_in_time);
criterion_main!(benches);
