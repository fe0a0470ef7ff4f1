//! The documentation's example planner, compiled and run: the code between the markers below is
//! the "Adding a planner to this repository" block of `docs/planners.md`, character for character
//! (a test checks it), so the page cannot drift from what compiles; and the README's own-planner
//! program is `examples/own-planner/src/main.rs`'s `main`, character for character.

// README example begin

use planner_core::{
    ChaCha8Rng, Counters, Failure, Outcome, ParamError, PlanOptions, Planner, PlannerConfig,
    Problem,
};
use serde::{Deserialize, Serialize};

/// Parameters of `straight` (it has none).
#[derive(Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Straight {}

impl PlannerConfig for Straight {
    fn check(&self) -> Result<(), ParamError> {
        Ok(())
    }
}

impl Planner for Straight {
    fn plan(&self, problem: &Problem, _: &mut ChaCha8Rng, _: &PlanOptions) -> Outcome {
        let counters = Counters {
            collision_checks: 1,
            ..Counters::default()
        };
        let (a, b) = (problem.start.position, problem.goal.position);
        if problem.world.segment_free(a, b) {
            Outcome::solved(vec![problem.start, problem.goal], Vec::new(), counters)
        } else {
            Outcome::failed(Failure::Disconnected, counters)
        }
    }
}
// README example end

use planner_core::seed::trial_rng;

fn problem(blocked: bool) -> Problem {
    let obstacles = if blocked {
        vec![planner_core::Obstacle::circle(
            planner_core::DVec2::splat(5.0),
            1.0,
        )]
    } else {
        Vec::new()
    };
    Problem::new(&scenario::Problem {
        bounds: planner_core::Aabb::new(
            planner_core::DVec2::ZERO,
            planner_core::DVec2::splat(10.0),
        ),
        obstacles,
        start: planner_core::Pose::point(planner_core::DVec2::splat(1.0)),
        goal: planner_core::Pose::point(planner_core::DVec2::splat(9.0)),
        goal_tolerance: 0.1,
        turning_radius: None,
        timing: None,
    })
}

#[test]
fn the_example_solves_a_free_map_and_fails_a_blocked_one() {
    let free =
        Straight::default().plan(&problem(false), &mut trial_rng(1), &PlanOptions::default());
    assert_eq!(free.status, planner_core::Status::Solved);
    assert_eq!(free.reported_nodes, 2);
    let blocked =
        Straight::default().plan(&problem(true), &mut trial_rng(1), &PlanOptions::default());
    assert_eq!(
        blocked.status,
        planner_core::Status::Failed(Failure::Disconnected)
    );
    assert!(Straight::default().check().is_ok());
}

#[test]
fn the_planners_page_shows_this_code() {
    let here = include_str!("readme_planner.rs");
    let begin = here.find("// README example begin\n").unwrap() + "// README example begin\n".len();
    let end = here.find("// README example end").unwrap();
    let code = &here[begin..end];
    let page = include_str!("../../docs/planners.md");
    assert!(
        page.contains(code),
        "docs/planners.md's example planner differs from this file's"
    );
}

#[test]
fn the_readme_shows_the_own_planner_examples_main() {
    let example = include_str!("../../examples/own-planner/src/main.rs");
    let main = &example[example.find("fn main()").unwrap()..];
    let main = &main[..main.find("\n}\n").unwrap() + 3];
    let readme = include_str!("../../README.md");
    assert!(
        readme.contains(&format!("```rust\n{main}```")),
        "the README's own-planner program differs from examples/own-planner/src/main.rs:\n{main}"
    );
}
