//! Trials on maps whose obstacles move: a path without times is driven at top speed from t = 0
//! and judged in space and time. Hand-computed: the straight line from (1, 5) to (9, 5) at
//! speed 1 is at (1 + t, 5); a unit disk moving up at speed 1 from (5, c0) is at (5, c0 + t); the
//! distance is least at t = (9 − c0)/2, where it is |1 − c0|/√2, so they meet exactly when
//! |1 − c0| ≤ √2. Frozen where it is drawn, the disk never comes near the line.

use harness::trial::{TrialInput, run_trial};
use planner_core::{ChaCha8Rng, Counters, Outcome, PlanOptions, Planner, Problem};
use scenario::{Scenario, SourceFile};

/// A planner that returns the straight line from start to goal, whatever is in the way; with
/// `wait`, timed: it waits at the start that long, then drives at speed 1.
struct StraightLine {
    wait: Option<f64>,
}

impl Planner for StraightLine {
    fn plan(&self, problem: &Problem, _: &mut ChaCha8Rng, _: &PlanOptions) -> Outcome {
        let Some(wait) = self.wait else {
            let path = vec![problem.start, problem.goal];
            return Outcome::solved(path, Vec::new(), Counters::default());
        };
        let path = vec![problem.start, problem.start, problem.goal];
        let run = (problem.goal.position - problem.start.position).length();
        Outcome::solved(path, Vec::new(), Counters::default()).with_times(vec![
            0.0,
            wait,
            wait + run,
        ])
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

/// The trial of the straight line (waiting first `wait`, when given) on `scenario`.
fn trial(scenario: &Scenario, wait: Option<f64>) -> harness::trial::TrialResult {
    let problem = Problem::new(&scenario.problem);
    run_trial(&TrialInput {
        scenario: &scenario.name,
        spec: &scenario.problem,
        problem: &problem,
        planner_label: "straight",
        planner: &StraightLine { wait },
        simplify_attempts: None,
        trial: 0,
        seed: 1,
        beta: 1.0,
        time_limit: None,
        limits: Default::default(),
        keep_path: true,
        optimal_length: None,
        roadmaps: None,
    })
}

/// The straight line's (valid, min_clearance) on `scenario`.
fn judged(scenario: &Scenario) -> (bool, Option<f64>) {
    let record = trial(scenario, None).record;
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

#[test]
fn a_timed_path_that_waits_for_the_obstacle_to_pass_is_valid_and_arrives_later() {
    // Driven at once, the line meets the disk (c0 = 1) at t = 4; waiting 4 first, the robot is
    // at (t − 3, 5) and the disk at (5, 1 + t): least distance √8 at t = 6, clearance √8 − 1.
    let scenario = crossing(1.0, "[0, 1]");
    let at_once = trial(&scenario, None).record;
    assert!(!at_once.valid);
    assert_eq!(at_once.arrival_time, Some(8.0));
    let result = trial(&scenario, Some(4.0));
    let r = &result.record;
    assert!(r.valid);
    assert!((r.min_clearance.unwrap() - (8f64.sqrt() - 1.0)).abs() < 1e-12);
    assert_eq!(r.arrival_time, Some(12.0));
    // The bound: the straight line to the path's own end, the goal 8 away, at speed 1.
    assert!((r.arrival_ratio.unwrap() - 12.0 / 8.0).abs() < 1e-12);
    let times: Vec<Option<f64>> = result.path.iter().map(|p| p.time).collect();
    assert_eq!(times, [Some(0.0), Some(4.0), Some(12.0)]);
    // Waiting 4 but driving faster than the top speed of 1 is refused.
    let mut slow = crossing(1.0, "[0, 1]");
    slow.problem.timing.as_mut().unwrap().speed = 0.5;
    assert!(!trial(&slow, Some(4.0)).record.valid);
}

#[test]
fn rrt_st_solves_the_crossing_with_paths_valid_in_time() {
    let file =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/moving-crossing.toml");
    let scenario = Scenario::load(&file).unwrap();
    let problem = Problem::new(&scenario.problem);
    let built = harness::registry::find("rrt-st")
        .unwrap()
        .build(&toml::Table::new())
        .unwrap();
    let mut solved = 0;
    for seed in 0..20 {
        let record = run_trial(&TrialInput {
            scenario: &scenario.name,
            spec: &scenario.problem,
            problem: &problem,
            planner_label: "rrt-st",
            planner: built.planner.as_ref(),
            simplify_attempts: None,
            trial: seed,
            seed,
            beta: 1.0,
            time_limit: None,
            limits: Default::default(),
            keep_path: false,
            optimal_length: None,
            roadmaps: None,
        })
        .record;
        if record.status == results::record::TrialStatus::Solved {
            solved += 1;
            assert!(record.valid, "seed {seed}");
            assert!(record.arrival_ratio.unwrap() >= 1.0, "seed {seed}");
        }
    }
    assert!(solved >= 16, "{solved} of 20 solved");
}

/// `replan_every`: any planner, replanned on the map frozen over the next rounds, drives its
/// plans in time. Unlike `rrt-st`'s, its paths are not valid by construction (an obstacle can
/// sweep over a robot that found no plan and waits), so validity is counted: most trials give
/// a valid timed path.
#[test]
fn replanning_planners_solve_the_crossing_with_valid_timed_paths() {
    let file =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/moving-crossing.toml");
    let scenario = Scenario::load(&file).unwrap();
    let problem = Problem::new(&scenario.problem);
    for id in ["rrt", "dccppa", "prm"] {
        let params: toml::Table = toml::from_str("replan_every = 0.5").unwrap();
        let built = harness::registry::find(id).unwrap().build(&params).unwrap();
        assert_eq!(built.params["replan_every"].as_float(), Some(0.5));
        let mut valid = 0;
        for seed in 0..10 {
            let result = run_trial(&TrialInput {
                scenario: &scenario.name,
                spec: &scenario.problem,
                problem: &problem,
                planner_label: id,
                planner: built.planner.as_ref(),
                simplify_attempts: None,
                trial: seed,
                seed,
                beta: 1.0,
                time_limit: None,
                limits: Default::default(),
                keep_path: true,
                optimal_length: None,
                roadmaps: None,
            });
            let r = &result.record;
            if r.status == results::record::TrialStatus::Solved {
                valid += usize::from(r.valid);
                assert_eq!(result.path[0].time, Some(0.0));
                assert!(result.path.windows(2).all(|w| w[0].time <= w[1].time));
            }
        }
        eprintln!("{id} replanned every 0.5: {valid} of 10 valid");
        assert!(valid >= 7, "{id}: {valid} of 10 valid");
    }
    let bad: toml::Table = toml::from_str("replan_every = -1").unwrap();
    let refused = harness::registry::find("rrt")
        .unwrap()
        .build(&bad)
        .err()
        .unwrap();
    assert!(refused.to_string().contains("replan_every"), "{refused}");
}

/// A shortcut would be checked against the map at one instant, so on a moving map `simplify`
/// makes none; the same planner on the same map held still gets its shortened length.
#[test]
fn paths_among_moving_obstacles_are_not_shortcut() {
    let file =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/moving-crossing.toml");
    let moving = Scenario::load(&file).unwrap();
    let mut frozen = moving.clone();
    frozen.problem.timing = None;
    let built = harness::registry::find("rrt")
        .unwrap()
        .build(&toml::Table::new())
        .unwrap();
    for (scenario, shortcut) in [(&moving, false), (&frozen, true)] {
        let problem = Problem::new(&scenario.problem);
        let record = run_trial(&TrialInput {
            scenario: &scenario.name,
            spec: &scenario.problem,
            problem: &problem,
            planner_label: "rrt",
            planner: built.planner.as_ref(),
            simplify_attempts: Some(200),
            trial: 0,
            seed: 3,
            beta: 1.0,
            time_limit: None,
            limits: Default::default(),
            keep_path: false,
            optimal_length: None,
            roadmaps: None,
        })
        .record;
        assert_eq!(record.status, results::record::TrialStatus::Solved);
        assert_eq!(record.path_length_simplified.is_some(), shortcut);
    }
}

/// The replanning layer counts its own checks: a straight-line planner that checks nothing,
/// replanned on the crossing, shows at least one check for every leg its robot drove (each is
/// tried in time before it is driven), where it used to show none.
#[test]
fn the_replanning_layers_checks_are_counted() {
    let scenario = crossing(1.0, "[0, 1]");
    let problem = Problem::new(&scenario.problem);
    let replanned = planner_core::Replanning {
        inner: Box::new(StraightLine { wait: None }),
        every: 0.5,
        max_rounds: 1000,
    };
    let outcome = replanned.plan(
        &problem,
        &mut planner_core::seed::trial_rng(1),
        &PlanOptions::default(),
    );
    assert_eq!(outcome.status, planner_core::Status::Solved);
    let legs = outcome.path.len() as u64 - 1;
    assert!(legs > 16, "{legs} legs: it had to give way");
    assert!(
        outcome.counters.collision_checks >= legs,
        "{} checks for {legs} driven legs",
        outcome.counters.collision_checks
    );
}

/// The car crossing's disks at time t, from the file (hand-made): unit disks centred at
/// (5, 1 + t) and (7, 9 − t).
fn car_disks(t: f64) -> [planner_core::DVec2; 2] {
    [
        planner_core::DVec2::new(5.0, 1.0 + t),
        planner_core::DVec2::new(7.0, 9.0 - t),
    ]
}

/// `rrt-dubins` plans on the car crossing as it stands at t = 0 and drives its curves at top
/// speed: each trial's verdict is what 20 001 samples of the driven curves see (a valid path
/// keeps clear of both disks at every sample; a rejected one is within 1e-3 of a disk at the
/// judge's time of first contact, and clear of both a little before it), and `paths.csv`'s
/// last time is the arrival along the curves.
#[test]
fn a_cars_curves_among_moving_disks_are_judged_as_sampling_sees_them() {
    let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../scenarios/moving-crossing-car.toml");
    let scenario = Scenario::load(&file).unwrap();
    let problem = Problem::new(&scenario.problem);
    let built = harness::registry::find("rrt-dubins")
        .unwrap()
        .build(&toml::Table::new())
        .unwrap();
    let (mut valid, mut hit) = (0, 0);
    for seed in 0..12 {
        let outcome = built.planner.plan(
            &problem,
            &mut planner_core::seed::trial_rng(seed),
            &PlanOptions::default(),
        );
        if outcome.status != planner_core::Status::Solved {
            continue;
        }
        let length: f64 = outcome.curves.iter().map(planner_core::Curve::length).sum();
        let place = |t: f64| {
            let mut s = t;
            for curve in &outcome.curves {
                if s <= curve.length() {
                    return curve.state_at(s).position;
                }
                s -= curve.length();
            }
            outcome.curves.last().unwrap().end().position
        };
        let gap = |t: f64| {
            car_disks(t)
                .iter()
                .map(|c| (place(t) - *c).length() - 1.0)
                .fold(f64::INFINITY, f64::min)
        };
        let sampled = (0..=20_000)
            .map(|k| gap(length * k as f64 / 20_000.0))
            .fold(f64::INFINITY, f64::min);
        let verdict = judge::validate_untimed(&scenario.problem, &outcome.path, &outcome.curves);
        match verdict {
            Ok(()) => {
                valid += 1;
                assert!(sampled > 0.0, "seed {seed}: valid, but a sample is inside");
            }
            Err(judge::Violation::MovingCollision { time, .. }) => {
                hit += 1;
                assert!(
                    gap(time).abs() < 1e-3,
                    "seed {seed}: gap {} at {time}",
                    gap(time)
                );
                assert!(gap(time - 0.01) > 0.0, "seed {seed}: met before {time}");
            }
            Err(other) => panic!("seed {seed}: {other}"),
        }
        let result = run_trial(&TrialInput {
            scenario: &scenario.name,
            spec: &scenario.problem,
            problem: &problem,
            planner_label: "rrt-dubins",
            planner: built.planner.as_ref(),
            simplify_attempts: None,
            trial: 0,
            seed,
            beta: 1.0,
            time_limit: None,
            limits: Default::default(),
            keep_path: true,
            optimal_length: None,
            roadmaps: None,
        });
        let arrival = result.record.arrival_time.unwrap();
        assert!((arrival - length).abs() < 1e-9);
        let last = result.path.last().unwrap().time.unwrap();
        assert!((last - arrival).abs() < 1e-9, "{last} vs {arrival}");
        if result.record.valid {
            let clearance = result.record.min_clearance.unwrap();
            assert!(clearance <= sampled + 1e-9 && clearance > sampled - 1e-3);
        }
    }
    assert!(valid >= 1 && hit >= 1, "{valid} valid, {hit} hit");
}
