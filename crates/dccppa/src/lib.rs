//! DCCPPA, the planner of "Dynamic Curvature-Constrained Path Planning", twice:
//!
//! - [`DccppaCode`] (`dccppa-code`): exactly what the paper's original script does, defects
//!   included, so the paper's experiment can be reproduced and audited.
//! - [`Dccppa`] (`dccppa`): the algorithm as the paper describes it, with those defects fixed, so
//!   it can be compared fairly.
//!
//! - [`DccppaDubins`] (`dccppa-dubins`): `dccppa` for a car with a minimum turning radius, its
//!   local steps and jumps Dubins curves.
//!
//! All three walk from the start toward the goal in short local steps and, when the paper's
//! proximity score κ ([`KappaField`]) says a point is too close to obstacles, make a "global
//! search" jump. They share [`local_step`].

mod code;
mod dubins;
mod fair;
pub mod kappa;

pub use code::DccppaCode;
pub use dubins::DccppaDubins;
pub use fair::Dccppa;
pub use kappa::KappaField;

use planner_core::{
    Curve, DVec2, Edge, EdgeKind, Failure, Graph, Outcome, PlanOptions, Pose, Probe, Status,
};

/// One local step: from `p` toward `goal` by `min(step, |goal − p|)`, landing exactly on the goal
/// when it is within one step. Returns `p` itself when `p == goal`.
pub fn local_step(p: DVec2, goal: DVec2, step: f64) -> DVec2 {
    let to_goal = goal - p;
    step_toward(p, goal, to_goal, to_goal.length(), step)
}

/// [`local_step`] with `to_goal = goal − p` and its length `d` already at hand.
#[inline]
fn step_toward(p: DVec2, goal: DVec2, to_goal: DVec2, d: f64, step: f64) -> DVec2 {
    if d <= step {
        goal
    } else {
        p + to_goal * (step / d)
    }
}

/// Records the walk's newest point `at`, the last of its `len` points, and the move to it (its
/// `kind`), along `curve` when it is curved.
fn walk_edge(probe: &Probe, len: usize, at: DVec2, kind: EdgeKind, curve: Option<&Curve>) {
    let v = len as u32 - 1;
    probe.vertex(v, at);
    match curve {
        Some(curve) => probe.curved_edge(v - 1, v, kind, || *curve),
        None => probe.edge(v - 1, v, kind),
    }
}

/// The outcome of a walk from the start: `path` with `jumps[i]` telling whether the move from
/// point `i` to point `i + 1` was a jump (along `curves[i]`, or straight when `curves` is empty);
/// solved unless `failure` says otherwise. Every variant reports the path's points, start
/// included.
fn walk_outcome(
    path: Vec<Pose>,
    curves: Vec<Curve>,
    jumps: &[bool],
    failure: Option<Failure>,
    probe: &Probe,
    options: &PlanOptions,
) -> Outcome {
    let mut counters = probe.counters;
    if failure.is_none() {
        probe.found(&path, &curves);
    }
    counters.vertices = path.len() as u64;
    counters.edges = path.len() as u64 - 1;
    let graph = options.record_graph.then(|| path_graph(&path, jumps));
    let status = failure.map_or(Status::Solved, Status::Failed);
    Outcome::new(status, path, curves, counters).with_graph(graph)
}

/// The path as a graph whose edges say whether each is a local step or a jump.
fn path_graph(path: &[Pose], jumps: &[bool]) -> Graph {
    Graph {
        vertices: path.iter().map(|p| p.position).collect(),
        edges: jumps
            .iter()
            .enumerate()
            .map(|(i, &jump)| Edge {
                from: i as u32,
                to: i as u32 + 1,
                kind: if jump {
                    EdgeKind::Jump
                } else {
                    EdgeKind::LocalStep
                },
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_local_step() {
        // From (1,1) toward (4,5): distance 5, so a step of 0.1 moves (0.06, 0.08).
        let p = local_step(DVec2::new(1.0, 1.0), DVec2::new(4.0, 5.0), 0.1);
        assert!((p - DVec2::new(1.06, 1.08)).length() < 1e-15, "{p}");
        // Within one step the goal itself is reached.
        assert_eq!(
            local_step(DVec2::new(3.95, 5.0), DVec2::new(4.0, 5.0), 0.1),
            DVec2::new(4.0, 5.0)
        );
        assert_eq!(
            local_step(DVec2::new(4.0, 5.0), DVec2::new(4.0, 5.0), 0.1),
            DVec2::new(4.0, 5.0)
        );
    }
}
