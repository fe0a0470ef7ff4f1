//! What the report draws beyond the tables, computed at the end of a run and recorded into the
//! results directory (`results::figures`, `results::scenarios`), so that `harness report DIR`
//! reads DIR and nothing else.
//!
//! Two things are kept: a copy of every scenario file (the text the run read, checked against
//! its digest in `meta.json`), for the maps; and `figures.json`: trial 0 of every (scenario,
//! planner) pair the report draws, replayed, with the poses its path is drawn through and its
//! explored graph; the next solved trials' paths; and what only a planner or the judge can say
//! about the picture: which drawn pieces of a rejected path and which explored edges meet an
//! obstacle (the judge's exact test), and DCCPPA's κ at each map's start.
//!
//! Design choice: trial 0 is planned a second time at the end of the run, untimed, with the
//! explored graph recorded and the same panic isolation as every trial; planners are
//! deterministic given the seed, so this is the trial of the row, and the trials themselves keep
//! their memory low and their timing clean. A planner that panics on the replay gets no figure,
//! and the report says so.

use std::path::Path;

use geometry::{DVec2, Obstacle};
use planner_core::{EdgeKind, Graph, Pose};
use results::figures::{
    Construction, DRAWN_DECIMALS, FirstTrial, LaterTrial, MAX_DRAWN_EDGES, MAX_DRAWN_POINTS,
    MapFacts,
};
use results::scenarios::write_scenario_copy;

use crate::experiment::ScenarioEntry;
use crate::trial::{TrialInput, drawn_poses, replay_trial, verdict};

/// The graph's record, when it has local steps or jumps to show and at most
/// [`MAX_DRAWN_EDGES`] edges, with the edges that meet an obstacle.
fn construction_of(graph: &Graph, obstacles: &[Obstacle]) -> Option<Construction> {
    let walked = graph
        .edges
        .iter()
        .any(|e| matches!(e.kind, EdgeKind::LocalStep | EdgeKind::Jump));
    (walked && graph.edges.len() <= MAX_DRAWN_EDGES).then(|| Construction {
        vertices: graph.vertices.iter().map(|v| v.to_array()).collect(),
        edges: graph.edges.iter().map(|e| (e.from, e.to, e.kind)).collect(),
        crossing: graph
            .edges
            .iter()
            .enumerate()
            .filter(|(_, e)| {
                let (a, b) = (
                    graph.vertices[e.from as usize],
                    graph.vertices[e.to as usize],
                );
                meets_an_obstacle(obstacles, a, b)
            })
            .map(|(i, _)| i as u32)
            .collect(),
    })
}

fn meets_an_obstacle(obstacles: &[Obstacle], a: DVec2, b: DVec2) -> bool {
    obstacles
        .iter()
        .any(|o| judge::predicates::segment_meets(o, a, b))
}

/// The pieces of a drawn polyline that meet an obstacle, when the judge rejects its path
/// (`rejected`); none otherwise.
fn crossing_pieces(points: &[[f64; 2]], obstacles: &[Obstacle], rejected: bool) -> Vec<u32> {
    if !rejected {
        return Vec::new();
    }
    points
        .windows(2)
        .enumerate()
        .filter(|(_, w)| meets_an_obstacle(obstacles, w[0].into(), w[1].into()))
        .map(|(i, _)| i as u32)
        .collect()
}

/// Trial 0 replayed for the figure, or `None` when the planner panicked on it. A path of more
/// than [`MAX_DRAWN_POINTS`] points is recorded as none.
pub fn first_trial(input: &TrialInput<'_>) -> Option<FirstTrial> {
    let outcome = replay_trial(input)?;
    let mut drawn: Vec<[f64; 2]> = drawn_poses(&outcome)
        .iter()
        .map(|p| p.position.to_array())
        .collect();
    if drawn.len() > MAX_DRAWN_POINTS {
        drawn.clear();
    }
    let obstacles = &input.spec.obstacles;
    let rejected = verdict(input.spec, &outcome).is_err();
    Some(FirstTrial {
        scenario: input.scenario.to_string(),
        planner: input.planner_label.to_string(),
        crossing: crossing_pieces(&drawn, obstacles, rejected),
        drawn,
        construction: outcome
            .graph
            .as_ref()
            .and_then(|g| construction_of(g, obstacles)),
    })
}

/// A later trial's path replayed for the overlay chart, its points rounded to
/// [`DRAWN_DECIMALS`] decimals; `None` when it panicked, has no path or too many points.
pub fn later_trial(input: &TrialInput<'_>) -> Option<LaterTrial> {
    let outcome = replay_trial(input)?;
    let poses: Vec<Pose> = drawn_poses(&outcome);
    if poses.is_empty() || poses.len() > MAX_DRAWN_POINTS {
        return None;
    }
    let scale = 10f64.powi(DRAWN_DECIMALS);
    let round = |v: f64| (v * scale).round() / scale;
    let drawn: Vec<[f64; 2]> = poses
        .iter()
        .map(|p| [round(p.position.x), round(p.position.y)])
        .collect();
    let rejected = verdict(input.spec, &outcome).is_err();
    Some(LaterTrial {
        scenario: input.scenario.to_string(),
        planner: input.planner_label.to_string(),
        trial: input.trial,
        crossing: crossing_pieces(&drawn, &input.spec.obstacles, rejected),
        drawn,
    })
}

/// What the report says of each scenario's map that only DCCPPA's field or the judge knows.
pub fn map_facts(scenarios: &[ScenarioEntry]) -> Vec<MapFacts> {
    scenarios
        .iter()
        .map(|entry| {
            let problem = &entry.scenario.problem;
            let (start, goal) = (problem.start.position, problem.goal.position);
            MapFacts {
                scenario: entry.scenario.name.clone(),
                start_kappa: judge::metrics::paper_kappa(start, &problem.obstacles),
                straight_line_free: !meets_an_obstacle(&problem.obstacles, start, goal),
            }
        })
        .collect()
}

/// Copies every scenario file's text, as the run read it, into `dir/scenarios/`, with the map
/// files it reads beside it ([`write_scenario_copy`]).
pub fn copy_scenarios(dir: &Path, scenarios: &[ScenarioEntry]) -> anyhow::Result<()> {
    for entry in scenarios {
        write_scenario_copy(
            dir,
            &entry.scenario.name,
            entry.text.as_bytes(),
            &entry.files,
        )?;
    }
    Ok(())
}
