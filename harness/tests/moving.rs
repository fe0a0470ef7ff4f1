//! Trials on maps whose obstacles move: a path without times is driven at top speed from t = 0
//! and judged in space and time. Hand-computed: the straight line from (1, 5) to (9, 5) at
//! speed 1 is at (1 + t, 5); a unit disk moving up at speed 1 from (5, c0) is at (5, c0 + t); the
//! distance is least at t = (9 − c0)/2, where it is |1 − c0|/√2, so they meet exactly when
//! |1 − c0| ≤ √2. Frozen where it is drawn, the disk never comes near the line.

use harness::trial::{TrialInput, run_trial};
use planner_core::{ChaCha8Rng, Counters, Outcome, PlanOptions, Planner, Problem};
use scenario::{Scenario, SourceFile};

/// A planner that returns the straight line from start to goal, whatever is in the way.
struct StraightLine;

impl Planner for StraightLine {
    fn plan(&self, problem: &Problem, _: &mut ChaCha8Rng, _: &PlanOptions) -> Outcome {
        let path = vec![problem.start, problem.goal];
        Outcome::solved(path, Vec::new(), Counters::default())
    }
}

fn crossing(c0: f64, velocity: &str) -> Scenario {
    let text = format!(
        "speed = 1.0\nbounds = {{ min = [0, -5], max = [10, 10] }}\nstart = [1, 5]\n\
         goal = [9, 5]\ngoal_tolerance = 0.1\n[[obstacles]]\ntype = \"circle\"\n\
         center = [5, {c0}]\nradius = 1\nvelocity = {velocity}\n"
    );
    Scenario::from_source(&SourceFile::new("crossing.toml", &text)).unwrap()
}

/// The straight line's (valid, min_clearance) on `scenario`.
fn judged(scenario: &Scenario) -> (bool, Option<f64>) {
    let problem = Problem::new(&scenario.problem);
    let record = run_trial(&TrialInput {
        scenario: &scenario.name,
        spec: &scenario.problem,
        problem: &problem,
        planner_label: "straight",
        planner: &StraightLine,
        simplify_attempts: None,
        trial: 0,
        seed: 1,
        beta: 1.0,
        time_limit: None,
        keep_path: false,
        optimal_length: None,
    })
    .record;
    (record.valid, record.min_clearance)
}

#[test]
fn a_static_planners_path_is_judged_where_the_obstacle_is_when_it_passes() {
    // c0 = 1: centred on the robot at t = 4.
    assert_eq!(judged(&crossing(1.0, "[0, 1]")), (false, Some(0.0)));
    // c0 = -2: least distance 3/√2, clearance 3/√2 − 1.
    let (valid, clearance) = judged(&crossing(-2.0, "[0, 1]"));
    assert!(valid);
    let expected = 3.0 / 2f64.sqrt() - 1.0;
    assert!(
        (clearance.unwrap() - expected).abs() < 1e-12,
        "{clearance:?}"
    );
    // c0 = 3: already past the line when the robot comes (|1 − 3| = 2 > √2).
    assert!(judged(&crossing(3.0, "[0, 1]")).0);
}

#[test]
fn an_obstacle_that_does_not_move_is_judged_as_a_fixed_one() {
    // The space-time judge and the static one agree where nothing moves: a disk at (5, 4.5)
    // meets the line, at (5, 3.5) it clears it by exactly 0.5.
    for (c0, valid, clearance) in [(4.5, false, 0.0), (3.5, true, 0.5)] {
        let moving = judged(&crossing(c0, "[0, 0]"));
        let mut fixed = crossing(c0, "[0, 0]");
        fixed.problem.timing = None;
        assert_eq!(moving, judged(&fixed));
        assert_eq!(moving, (valid, Some(clearance)));
    }
}
