//! An external planner's overhead on forest-12: what the harness itself spends on a trial of a
//! planner that runs in another process, and the whole round trip to a trivial one.
//!
//! - `external/harness-share`: everything the harness does for one trial besides waiting: the
//!   request written from the problem, the reply parsed into an outcome, the command's CPU time
//!   read from `/proc` before and after, the judge's validation and metrics of the path. The
//!   reply is the one a planner returning RRT's path would write (the fair `rrt`'s path on
//!   forest-12 for one seed, 30-odd points), so the work is a real trial's.
//! - `external/round-trip`: the external planner's `plan` on this package's `pipe-planner`, which
//!   answers each request at once with the straight line: the pipe, two context switches and the
//!   command's own JSON handling come on top of the share above.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use external::{External, ExternalParams, Steering, protocol};
use judge::{PathMetrics, validate_route};
use planner_core::seed::trial_rng;
use planner_core::{PlanOptions, Planner, Problem, Step};
use scenario::Scenario;

fn forest() -> (scenario::Problem, Problem) {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/forest-12.toml");
    let spec = Scenario::load(&file)
        .expect("shipped scenarios load")
        .problem;
    let problem = Problem::new(&spec);
    (spec, problem)
}

/// The reply a planner returning the fair RRT's path for `seed` would write.
fn rrt_reply(problem: &Problem, seed: u64) -> String {
    let rrt = rrt::Rrt {
        step: Step::Fixed(5.0),
        ..rrt::Rrt::default()
    };
    let out = rrt.plan(problem, &mut trial_rng(seed), &PlanOptions::default());
    let path: Vec<[f64; 2]> = out.path.iter().map(|p| p.position.to_array()).collect();
    serde_json::json!({"status": "solved", "path": path, "samples": out.counters.samples,
        "vertices": out.counters.vertices, "edges": out.counters.edges,
        "collision_checks": out.counters.collision_checks, "iterations": out.counters.iterations})
    .to_string()
}

fn overhead(c: &mut Criterion) {
    let (spec, problem) = forest();
    let reply = rrt_reply(&problem, 7);
    let options = PlanOptions {
        trial: 3,
        seed: 7,
        ..PlanOptions::default()
    };
    let params = r#"{"step":5.0,"goal_bias":0.05}"#;
    let pid = std::process::id();
    let mut group = c.benchmark_group("external");
    group.bench_function("harness-share", |b| {
        b.iter(|| {
            let request = protocol::request(&problem, &options, params, 1000);
            let before = external::process::cpu_time(pid);
            let (outcome, _) = protocol::outcome(black_box(&reply), &problem, Steering::Point)
                .expect("the reply parses");
            let after = external::process::cpu_time(pid);
            let valid = validate_route(&spec, &outcome.path, &outcome.curves).is_ok();
            let metrics =
                PathMetrics::of_route(&outcome.path, &outcome.curves, &spec.obstacles, 1.0);
            black_box((request, before, after, valid, metrics))
        })
    });
    let log = std::env::temp_dir().join(format!("pipe-planner-bench-{pid}.log"));
    let planner = External::new(
        ExternalParams {
            command: vec![env!("CARGO_BIN_EXE_pipe-planner").to_string()],
            ..ExternalParams::default()
        },
        Some(log.clone()),
    )
    .expect("the parameters are valid");
    group.bench_function("round-trip", |b| {
        b.iter(|| black_box(planner.plan(&problem, &mut trial_rng(7), &options)))
    });
    group.finish();
    drop(planner);
    let _ = std::fs::remove_file(log);
}

criterion_group!(benches, overhead);
criterion_main!(benches);
