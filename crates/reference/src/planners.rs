//! The reference planners as [`Planner`]s the harness runs like any other.
//!
//! `grid-astar` ([`GridAstar`]) solves a scenario whose one obstacle is a grid: octile A* from the
//! start's cell to the goal's cell ([`crate::grid_astar`]), the path running from the start
//! through the centres of the cells between to the goal; its `vertices` are the cells it
//! expanded and its `edges` the moves that first reached them (the search tree). On a Moving AI
//! problem, whose start and goal sit at their cells' centres, its length is the published
//! optimum. Every segment of the
//! path lies in the free cells it joins (a diagonal move passes a corner whose four cells are all
//! free, since corners are never cut), so the judge accepts it.
//!
//! `visibility` ([`Visibility`]) returns the exact Euclidean shortest path of a point robot
//! ([`crate::visibility`]) to the goal region, its arcs round disks as curves. The obstacle graph
//! depends only on the map, so it is built once per map and margin, in `prepare` (outside the
//! trial's timing), and kept (a few maps at a time) for every later trial on it, in the cache
//! the harness's optimum shares ([`RoadmapCache::shared`]): `cpu_us` is the query alone.

use geometry::curve::{Motion, Piece};
use planner_core::{
    Budget, ChaCha8Rng, Counters, Curve, DVec2, Deadline, EdgeKind, Failure, Obstacle, Outcome,
    ParamError, PlanOptions, Planner, PlannerConfig, Pose, Probe, Problem, State,
};
use serde::{Deserialize, Serialize};

use crate::grid_astar::{Search, search};
use crate::visibility::{
    DEFAULT_MARGIN, Effort, Leg, Look, Query, Roadmap, RoadmapCache, ShortestPath, Watch,
};

/// `grid-astar`: no parameters.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GridAstar {}

/// The problem's one grid, if its obstacles are exactly one grid.
fn only_grid(problem: &Problem) -> Option<&geometry::Grid> {
    match problem.world.obstacles() {
        [Obstacle::Grid(g)] => Some(g),
        _ => None,
    }
}

/// The cell of the grid holding `p`, when there is one.
fn cell_of(grid: &geometry::Grid, p: planner_core::DVec2) -> Option<(i64, i64)> {
    let cell = (grid.index_of(p.x, 0), grid.index_of(p.y, 1));
    let inside =
        (0..grid.width() as i64).contains(&cell.0) && (0..grid.height() as i64).contains(&cell.1);
    inside.then_some(cell)
}

impl PlannerConfig for GridAstar {
    fn check(&self) -> Result<(), ParamError> {
        Ok(())
    }

    fn supports(problem: &Problem) -> Result<(), &'static str> {
        let grid =
            only_grid(problem).ok_or("grid-astar needs a scenario whose one obstacle is a grid")?;
        for p in [problem.start.position, problem.goal.position] {
            cell_of(grid, p).ok_or("grid-astar needs the start and goal inside the grid")?;
        }
        Ok(())
    }
}

impl Planner for GridAstar {
    fn plan(&self, problem: &Problem, _rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let counters = Counters::default();
        let Some(grid) = only_grid(problem) else {
            let why = "grid-astar needs a scenario whose one obstacle is a grid";
            return Outcome::failed(Failure::Unsupported(why.into()), counters);
        };
        let (start, goal) = (problem.start.position, problem.goal.position);
        let (Some(from), Some(to)) = (cell_of(grid, start), cell_of(grid, goal)) else {
            let why = "grid-astar needs the start and goal inside the grid";
            return Outcome::failed(Failure::Unsupported(why.into()), counters);
        };
        let mut budget = Budget::shared(options);
        let mut stopped = None;
        let mut probe = Probe::new(&problem.world, options.trace.as_ref());
        let id = |(col, row): (i64, i64)| (row * grid.width() as i64 + col) as u32;
        let centre = |(col, row): (i64, i64)| grid.cell_box(col, row).center();
        let found = search(grid, from, to, |next| {
            // Each expansion is an iteration.
            stopped = budget.exhausted(&probe.counters);
            if stopped.is_some() {
                return true;
            }
            probe.counters.iterations += 1;
            probe.counters.vertices += 1;
            probe.vertex(id(next.cell), centre(next.cell));
            if let Some(parent) = next.parent {
                probe.counters.edges += 1;
                probe.edge(id(parent), id(next.cell), EdgeKind::Connection);
            }
            false
        });
        let counters = probe.counters;
        let cells = match found {
            Search::Found(path) => path.cells,
            Search::NoPath => return Outcome::failed(Failure::NoPath, counters),
            Search::Stopped => {
                let reason = stopped.unwrap_or(Failure::Timeout);
                return Outcome::failed(reason, counters).with_limit(budget.reached());
            }
        };
        let mut path = vec![Pose::point(start)];
        let inner = cells.len().saturating_sub(1);
        for &cell in cells.iter().take(inner).skip(1) {
            path.push(Pose::point(centre(cell)));
        }
        if cells.len() > 1 || start != goal {
            path.push(Pose::point(goal));
        }
        probe.found(&path, &[]);
        Outcome::solved(path, Vec::new(), counters)
    }
}

/// `visibility`: the exact shortest path of a point robot.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Visibility {
    /// How far the path keeps off the obstacles: corners are moved off and disks grown by this
    /// much (world units, positive), so the path is valid and within a few margins of the
    /// infimum, which touches the obstacles.
    pub margin: f64,
    #[serde(skip)]
    roadmaps: RoadmapCache,
}

impl Default for Visibility {
    fn default() -> Self {
        Self {
            margin: DEFAULT_MARGIN,
            roadmaps: RoadmapCache::shared(),
        }
    }
}

impl PartialEq for Visibility {
    fn eq(&self, other: &Self) -> bool {
        self.margin == other.margin
    }
}

impl PlannerConfig for Visibility {
    fn check(&self) -> Result<(), ParamError> {
        ParamError::positive("margin", self.margin)
    }

    fn supports(problem: &Problem) -> Result<(), &'static str> {
        match problem.turning_radius {
            Some(_) => Err(
                "visibility is a point robot's optimum; for a car it is only a lower bound \
                 (optimal_length)",
            ),
            None => Ok(()),
        }
    }
}

impl Planner for Visibility {
    /// Builds the map's obstacle graph (or finds it kept, by this planner or by the harness's
    /// optimum: they share [`RoadmapCache::shared`]), so no trial's `plan` pays for it.
    fn prepare(&self, problem: &Problem, options: &PlanOptions) {
        if Self::supports(problem).is_ok() {
            let mut deadline = Deadline::new(options);
            let _ = self
                .roadmaps
                .get(&problem.world, self.margin, || deadline.passed());
        }
    }

    fn plan(&self, problem: &Problem, _rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let mut counters = Counters::default();
        if let Err(why) = Self::supports(problem) {
            return Outcome::failed(Failure::Unsupported(why.into()), counters);
        }
        let mut budget = Budget::shared(options);
        let Some(roadmap) = self.roadmaps.get(&problem.world, self.margin, || {
            budget.exhausted(&Counters::default()).is_some()
        }) else {
            return Outcome::failed(Failure::Timeout, counters);
        };
        counters.vertices = roadmap.node_count() as u64;
        counters.edges = roadmap.edge_count() as u64;
        let probe = Probe::new(&problem.world, options.trace.as_ref());
        if probe.tracing() {
            trace_roadmap(&probe, &roadmap);
        }
        let (start, goal) = (problem.start.position, problem.goal.position);
        let mut watch = TracedQuery {
            budget,
            stopped: None,
            probe: &probe,
        };
        let query = roadmap.query(
            &problem.world,
            start,
            goal,
            problem.goal_tolerance,
            &mut watch,
        );
        let (stopped, reached) = (watch.stopped, watch.budget.reached());
        match query {
            Query::Found(path) => {
                let effort = Effort {
                    expanded: path.expanded,
                    checks: path.checks,
                };
                let counters = with(counters, effort);
                let (poses, curves) = route_of(&path);
                probe.found(&poses, &curves);
                Outcome::solved(poses, curves, counters)
            }
            Query::NoPath(effort) => Outcome::failed(Failure::NoPath, with(counters, effort)),
            Query::Stopped(effort) => {
                let reason = stopped.unwrap_or(Failure::Timeout);
                Outcome::failed(reason, with(counters, effort)).with_limit(reached)
            }
        }
    }
}

/// `counters` with a query's `effort`: its expansions as iterations, its tests as collision
/// checks.
fn with(counters: Counters, effort: Effort) -> Counters {
    Counters {
        iterations: effort.expanded,
        collision_checks: effort.checks,
        ..counters
    }
}

/// Records the obstacle graph a query searches: its nodes, and its directed edges (arcs as
/// curves).
fn trace_roadmap(probe: &Probe, roadmap: &Roadmap) {
    for (id, at) in roadmap.node_positions().enumerate() {
        probe.vertex(id as u32, at);
    }
    for (from, to, arc) in roadmap.directed_edges() {
        match arc {
            None => probe.edge(from as u32, to as u32, EdgeKind::Connection),
            Some(arc) => probe.curved_edge(from as u32, to as u32, EdgeKind::Connection, || {
                arc_curve(arc.start(), arc.center, arc.radius, arc.sweep)
            }),
        }
    }
}

/// A query's watch: stops at the budget (its expansions as iterations, its tests as collision
/// checks), and records each collision test while tracing.
struct TracedQuery<'a> {
    budget: Budget,
    stopped: Option<Failure>,
    probe: &'a Probe<'a>,
}

impl Watch for &mut TracedQuery<'_> {
    fn stop(&mut self, effort: Effort) -> bool {
        let used = with(Counters::default(), effort);
        self.stopped = self.budget.exhausted(&used);
        self.stopped.is_some()
    }

    fn looking(&self) -> bool {
        self.probe.tracing()
    }

    fn look(&mut self, look: Look) {
        match look {
            Look::Segment { from, to, free } => self.probe.record_segment_check(from, to, free),
            Look::Arc { arc, free } => {
                let curve = arc_curve(arc.start(), arc.center, arc.radius, arc.sweep);
                self.probe.record_curve_check(&curve, free);
            }
        }
    }
}

/// The path as poses and, when it follows a disk anywhere, one curve per leg.
fn route_of(path: &ShortestPath) -> (Vec<Pose>, Vec<Curve>) {
    let poses = path.points.iter().map(|&p| Pose::point(p)).collect();
    if path.legs.iter().all(|leg| *leg == Leg::Straight) {
        return (poses, Vec::new());
    }
    let curves = path
        .legs
        .iter()
        .zip(path.points.windows(2))
        .map(|(leg, ends)| match *leg {
            Leg::Straight => Curve::segment(ends[0], ends[1]),
            Leg::Arc {
                center,
                radius,
                sweep,
            } => arc_curve(ends[0], center, radius, sweep),
        })
        .collect();
    (poses, curves)
}

/// The arc from `from` round `center` at `radius`, turning by `sweep` radians (positive
/// counter-clockwise), as a curve.
fn arc_curve(from: DVec2, center: DVec2, radius: f64, sweep: f64) -> Curve {
    let d = from - center;
    let quarter = std::f64::consts::FRAC_PI_2.copysign(sweep);
    let start = State {
        position: from,
        heading: d.y.atan2(d.x) + quarter,
    };
    let motion = if sweep > 0.0 {
        Motion::Left
    } else {
        Motion::Right
    };
    let piece = Piece {
        motion,
        length: radius * sweep.abs(),
    };
    Curve::new(start, radius, &[piece])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::visibility::optimal_length;
    use geometry::{Aabb, Circle};
    use planner_core::seed::trial_rng;

    /// Three disks on the square [0, `side`]², from (5, 5) to (95, 95).
    fn forest(side: f64) -> Problem {
        let disks = [(30.0, 40.0, 8.0), (60.0, 55.0, 10.0), (45.0, 80.0, 6.0)];
        Problem::new(&scenario::Problem {
            bounds: Aabb::new(DVec2::ZERO, DVec2::splat(side)),
            obstacles: disks
                .iter()
                .map(|&(x, y, r)| {
                    Obstacle::Circle(Circle {
                        center: DVec2::new(x, y),
                        radius: r,
                    })
                })
                .collect(),
            start: Pose::point(DVec2::new(5.0, 5.0)),
            goal: Pose::point(DVec2::new(95.0, 95.0)),
            goal_tolerance: 0.5,
            turning_radius: None,
            timing: None,
        })
    }

    /// The harness's optimum and the planner's trials build one roadmap between them, and the
    /// build is `prepare`'s, never a trial's `plan`'s.
    #[test]
    fn the_optimum_and_the_planners_trials_share_one_roadmap_built_before_plan() {
        let problem = forest(100.0);
        let cache = RoadmapCache::default();
        let planner = Visibility {
            roadmaps: cache.clone(),
            ..Visibility::default()
        };
        let (start, goal) = (problem.start.position, problem.goal.position);
        let optimum = optimal_length(&cache, &problem.world, start, goal, 0.5).unwrap();
        assert_eq!(cache.built(), 1);
        let options = PlanOptions::default();
        planner.prepare(&problem, &options);
        for seed in 0..3 {
            let outcome = planner.plan(&problem, &mut trial_rng(seed), &options);
            let length: f64 = outcome.curves.iter().map(Curve::length).sum::<f64>().max(
                outcome
                    .path
                    .windows(2)
                    .map(|w| (w[1].position - w[0].position).length())
                    .sum(),
            );
            assert!(
                (length - optimum).abs() < 1e-9,
                "{length} against {optimum}"
            );
        }
        assert_eq!(cache.built(), 1, "a trial built the roadmap again");
        // Another map: prepare builds its roadmap, plan finds it.
        let other = forest(120.0);
        planner.prepare(&other, &options);
        assert_eq!(cache.built(), 2);
        planner.plan(&other, &mut trial_rng(0), &options);
        assert_eq!(cache.built(), 2);
        // Built from its defaults, as the harness builds it, it uses the process's one cache.
        assert!(
            Visibility::default()
                .roadmaps
                .same_as(&RoadmapCache::shared())
        );
    }
}
