//! Informed RRT* on forest-12, for a point robot and for a car, and BIT* for a point robot:
//! after each solution, every sample lies in the ellipse of that solution's cost (the closed form
//! |x − s| + |x − g| ≤ c plus the goal tolerance), its recorded cost never rises, and every path
//! it returns is valid by the judge.

use std::path::Path;

use judge::validate_route;
use planner_core::seed::trial_rng;
use planner_core::trace::{Event, Trace};
use planner_core::{Dubins, PlanOptions, Planner, Problem, Status, Straight};
use rrt::{BitStar, InformedRrtStar};
use scenario::Scenario;

fn scenario(name: &str) -> Scenario {
    Scenario::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../scenarios/{name}.toml")),
    )
    .unwrap()
}

/// Plans with a trace and checks the samples after each `path` event against its cost; returns
/// how many samples were checked so.
fn check_informed(planner: &dyn Planner, s: &Scenario, seed: u64) -> usize {
    let trace = Trace::new();
    let options = PlanOptions {
        trace: Some(trace.clone()),
        ..PlanOptions::default()
    };
    let out = planner.plan(&Problem::new(&s.problem), &mut trial_rng(seed), &options);
    let at = format!("{} seed {seed}", s.name);
    assert_eq!(out.status, Status::Solved, "{at}");
    assert_eq!(
        validate_route(&s.problem, &out.path, &out.curves),
        Ok(()),
        "{at}"
    );
    let costs: Vec<f64> = out.cost_trace.iter().map(|i| i.cost).collect();
    assert!(costs.windows(2).all(|w| w[1] < w[0]), "{at}: {costs:?}");
    let (start, goal) = (s.problem.start.position, s.problem.goal.position);
    let tolerance = s.problem.goal_tolerance;
    let (mut best, mut checked) = (f64::INFINITY, 0);
    for event in trace.take() {
        match event {
            Event::Path { cost, .. } => best = best.min(cost),
            Event::Sample { at: [x, y] } if best.is_finite() => {
                let p = planner_core::DVec2::new(x, y);
                let through = p.distance(start) + p.distance(goal);
                assert!(
                    through <= best + tolerance + 1e-9,
                    "{at}: {p} outside {best}"
                );
                checked += 1;
            }
            _ => {}
        }
    }
    checked
}

/// BIT* draws its batches from the ellipse too, of the goal's centre, which the tolerance only
/// widens: every sample after its first solution is checked so.
#[test]
fn bit_star_samples_after_a_solution_lie_in_its_ellipse() {
    for seed in 0..3 {
        let checked = check_informed(&BitStar::default(), &scenario("forest-12"), seed);
        assert!(
            checked > 1000,
            "only {checked} samples after the first solution"
        );
    }
}

#[test]
fn samples_after_a_solution_lie_in_its_ellipse() {
    let point = InformedRrtStar::<Straight>::default();
    let car = InformedRrtStar::<Dubins>::default();
    for seed in 0..3 {
        let checked = check_informed(&point, &scenario("forest-12"), seed);
        assert!(
            checked > 1000,
            "only {checked} samples after the first solution"
        );
        let checked = check_informed(&car, &scenario("forest-12-dubins"), seed);
        assert!(
            checked > 1000,
            "only {checked} samples after the first solution"
        );
    }
}
