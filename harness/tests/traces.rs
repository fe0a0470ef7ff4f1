//! Planner traces against the planners' own counters: for every planner that traces, on the
//! shipped maps and several seeds, the events tally exactly to the counts of its outcome (one
//! `sample` per sample, one `check` per collision check, one `vertex` per vertex and one `edge`
//! per edge of its final structure, rewires replacing edges), its last `path` event is the path
//! it returned, and tracing changes nothing it returns.

use std::path::Path;

use harness::registry;
use planner_core::seed::trial_rng;
use planner_core::{Event, Outcome, PlanOptions, Planner, Problem, Route, Status, Trace};
use scenario::Scenario;

/// The planners that report their decisions.
const TRACED: [&str; 21] = [
    "rrt",
    "rrt-code",
    "rrt-connect",
    "rrt-star",
    "informed-rrt-star",
    "informed-rrt-star-dubins",
    "bit-star",
    "fmt-star",
    "rrt-dubins",
    "rrt-connect-dubins",
    "rrt-star-dubins",
    "dccppa",
    "dccppa-code",
    "dccppa-dubins",
    "prm",
    "prm-code",
    "prm-star",
    "prm-dubins",
    "visibility",
    "grid-astar",
    "rrt-st",
];

/// The registered planner whose events come from its command, not from the harness: tested in
/// `crates/pipe-planner/tests/replay_view.rs`.
const EXTERNAL: &str = "external";

#[test]
fn every_registered_planner_is_traced_here_or_external() {
    for spec in registry::all() {
        assert!(
            TRACED.contains(&spec.id) != (spec.id == EXTERNAL),
            "{} must be in TRACED",
            spec.id
        );
    }
}

fn scenario(name: &str) -> Scenario {
    Scenario::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../scenarios/{name}.toml")))
        .unwrap()
}

/// What the events of one plan add up to.
#[derive(Debug, Default, PartialEq, Eq)]
struct Tally {
    samples: u64,
    collision_checks: u64,
    vertices: u64,
    edges: u64,
}

fn tally(events: &[Event]) -> Tally {
    let mut t = Tally::default();
    for event in events {
        match event {
            Event::Sample { .. } => t.samples += 1,
            Event::Check { .. } => t.collision_checks += 1,
            Event::Vertex { .. } => t.vertices += 1,
            Event::Edge { .. } => t.edges += 1,
            // A walk's backtrack drops its last vertex and the edge to it.
            Event::Backtrack { .. } => {
                t.vertices -= 1;
                t.edges -= 1;
            }
            _ => {}
        }
    }
    t
}

fn counted(outcome: &Outcome) -> Tally {
    let c = &outcome.counters;
    Tally {
        samples: c.samples,
        collision_checks: c.collision_checks,
        vertices: c.vertices,
        edges: c.edges,
    }
}

#[test]
fn every_traced_planners_events_tally_to_its_counters() {
    let maps = [
        "paper-code",
        "paper-figure",
        "forest-12",
        "walled-goal",
        "forest-12-dubins",
        "grid-rooms",
        "moving-crossing",
    ];
    for name in maps {
        let problem = scenario(name).problem;
        for id in TRACED {
            let spec = registry::find(id).unwrap();
            if spec.supports(&Problem::new(&problem)).is_err() {
                continue;
            }
            let planner = spec.build(&toml::Table::new()).unwrap();
            for seed in 0..4 {
                let at = format!("{id} on {name}, seed {seed}");
                assert_traced(planner.planner.as_ref(), &problem, seed, &at);
            }
        }
    }
}

/// Replanned planners trace every round's decisions and the layer's own checks, tallying to
/// their counters, and end with the path the robot drove.
#[test]
fn replanned_planners_events_tally_to_their_counters() {
    let problem = scenario("moving-crossing").problem;
    let params: toml::Table = toml::from_str("replan_every = 0.5").unwrap();
    for id in ["rrt", "prm", "dccppa"] {
        let planner = registry::find(id).unwrap().build(&params).unwrap();
        for seed in 0..4 {
            let at = format!("{id} replanned, seed {seed}");
            let (outcome, events) = assert_traced(planner.planner.as_ref(), &problem, seed, &at);
            // Each round starts where and when the driven path has the robot, the first at the
            // start at t = 0.
            let rounds: Vec<([f64; 2], f64)> = events
                .iter()
                .filter_map(|e| match e {
                    Event::Round { at, t } => Some((*at, *t)),
                    _ => None,
                })
                .collect();
            assert_eq!(rounds.first(), Some(&([1.0, 5.0], 0.0)), "{at}");
            if outcome.status == Status::Solved {
                for (place, t) in rounds {
                    let i = outcome.times.iter().position(|&s| s == t).expect(&at);
                    let p = outcome.path[i].position;
                    assert_eq!([p.x, p.y], place, "{at}: round at t = {t}");
                }
            }
        }
    }
}

/// One plan's events tally to its counters, tracing changes nothing it returns, and its last
/// `path` event is the path it returned; returns the plan and its events.
fn assert_traced(
    planner: &dyn Planner,
    problem: &scenario::Problem,
    seed: u64,
    at: &str,
) -> (Outcome, Vec<Event>) {
    let trace = Trace::new();
    let traced_options = PlanOptions {
        trace: Some(trace.clone()),
        ..PlanOptions::default()
    };
    let plan = |options: &PlanOptions| {
        let outcome = planner.plan(&Problem::new(problem), &mut trial_rng(seed), options);
        Outcome {
            cost_trace: Vec::new(),
            ..outcome
        }
    };
    let traced = plan(&traced_options);
    let events = trace.take();
    assert_eq!(tally(&events), counted(&traced), "{at}");
    assert_eq!(
        traced,
        plan(&PlanOptions::default()),
        "{at}: tracing changed it"
    );
    let last_path = events.iter().rev().find_map(|e| match e {
        Event::Path { points, cost } => Some((points.clone(), *cost)),
        _ => None,
    });
    match traced.status {
        Status::Solved => {
            let (points, cost) = last_path.expect(at);
            let returned: Vec<[f64; 2]> = traced
                .path
                .iter()
                .map(|p| [p.position.x, p.position.y])
                .collect();
            let route = Route {
                path: traced.path.clone(),
                curves: traced.curves.clone(),
            };
            assert_eq!(cost, route.length(), "{at}");
            if traced.curves.is_empty() {
                assert!(points == returned, "{at}: the path event is not the path");
            } else {
                // Drawn along the curves, which end where the path's poses are.
                let near = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]) < 1e-9;
                assert!(near(points[0], returned[0]), "{at}");
                assert!(near(points[points.len() - 1], returned[returned.len() - 1]));
            }
        }
        // A replanned planner that fails may have drawn its rounds' plans; others draw none.
        Status::Failed(_) if at.contains("replanned") => {}
        Status::Failed(_) => assert!(last_path.is_none(), "{at}"),
    }
    (traced, events)
}
