//! Planner traces: what a planner did, decision by decision, for the step-through view.
//!
//! Design choices:
//! - A trace is asked for by setting [`PlanOptions::trace`]; a planner reports through a
//!   [`Probe`], which counts every sample and collision check in its [`Counters`] and, only when
//!   a trace was asked for, records the matching [`Event`]. Counts and events therefore agree by
//!   construction, and with tracing off an event site costs one predictable branch.
//! - Events carry plain coordinates (`[x, y]`) and the planner's own vertex indices, so the view
//!   can replay them without knowing the planner; a collision check that fails carries the first
//!   point of the checked shape found in collision (searched only while tracing).

use std::f64::consts::PI;
use std::sync::{Arc, Mutex};

use collision::World;

use geometry::curve::Placed;
use geometry::{Curve, DVec2, Pose};
use serde::{Deserialize, Serialize};

use crate::outcome::Counters;
use crate::steer::SteeringCurve;
use results::EdgeKind;

/// A point as the trace writes it.
pub type Xy = [f64; 2];

/// `p` as the trace writes it.
pub fn xy(p: DVec2) -> Xy {
    [p.x, p.y]
}

/// A shape a collision check tested.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "snake_case")]
pub enum Checked {
    /// A point.
    Point {
        /// Where.
        at: Xy,
    },
    /// A straight segment.
    Segment {
        /// One end.
        from: Xy,
        /// The other end.
        to: Xy,
    },
    /// A curve (a Dubins path), as points along it.
    Curve {
        /// Points along the curve, ends included.
        points: Vec<Xy>,
    },
}

/// One decision of a planner.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "event", rename_all = "snake_case")]
pub enum Event {
    /// A random configuration drawn (counted in `samples`).
    Sample {
        /// Where.
        at: Xy,
    },
    /// A collision query (counted in `collision_checks`) and its verdict.
    Check {
        /// What was tested.
        #[serde(flatten)]
        shape: Checked,
        /// Whether it was free.
        free: bool,
        /// For a failed check, the first point found in collision.
        #[serde(skip_serializing_if = "Option::is_none")]
        hit: Option<Xy>,
    },
    /// A vertex added to the planner's structure, by its own index.
    Vertex {
        /// The planner's index of the vertex.
        id: u32,
        /// Where.
        at: Xy,
        /// When, for a planner that plans in time (the view moves its clock there).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        t: Option<f64>,
    },
    /// An edge added between two vertices.
    Edge {
        /// From this vertex.
        from: u32,
        /// To this one.
        to: u32,
        /// What kind of move it is.
        kind: EdgeKind,
        /// For a curved edge (a Dubins curve), points along it; absent for a straight one.
        #[serde(skip_serializing_if = "Option::is_none")]
        curve: Option<Vec<Xy>>,
    },
    /// A vertex given a new parent (RRT*'s rewiring): the edge from `old` is replaced by one
    /// from `new`.
    Rewire {
        /// The rewired vertex.
        vertex: u32,
        /// Its parent before.
        old: u32,
        /// Its parent after.
        new: u32,
        /// For a curved edge, points along the new one.
        #[serde(skip_serializing_if = "Option::is_none")]
        curve: Option<Vec<Xy>>,
    },
    /// DCCPPA's local step toward the goal, tried: the κ it compared with its threshold (at
    /// `to` for `dccppa`; at `from` for the paper's code, which steps whenever κ where it stands
    /// is low). The events after it say whether it was taken (an `edge` of kind `local_step`).
    LocalStep {
        /// Where the step starts.
        from: Xy,
        /// Where it ends.
        to: Xy,
        /// The κ compared with the threshold.
        kappa: f64,
        /// The threshold.
        threshold: f64,
    },
    /// A candidate point of DCCPPA's global search, accepted or refused, and why.
    Candidate {
        /// The candidate.
        at: Xy,
        /// κ at the candidate.
        kappa: f64,
        /// Whether it was taken.
        accepted: bool,
        /// Why (`kappa above threshold`, `blocked`, `farther from the goal`, `best`, ...).
        why: String,
    },
    /// DCCPPA's jump to a point of the global search.
    Jump {
        /// From here.
        from: Xy,
        /// To here.
        to: Xy,
    },
    /// A step back along the walk built so far: its last vertex and the edge to it are
    /// dropped.
    Backtrack {
        /// The point returned to.
        to: Xy,
    },
    /// Replanning starts a round: the robot is at `at` at time `t`, and the planner is asked
    /// again on the map as it then stands (its vertices are numbered afresh).
    Round {
        /// Where the robot is.
        at: Xy,
        /// When.
        t: f64,
    },
    /// A path found, or a better one (its length `cost`).
    Path {
        /// Its points.
        points: Vec<Xy>,
        /// Its length.
        cost: f64,
    },
}

/// Whether `events` can be played back: every edge and rewire between vertices already added,
/// every curve and path with points; else the first event that cannot, by index, and why.
/// Events from outside (an external planner's, read from JSON, so finite) are checked so.
pub fn check_events(events: &[Event]) -> Result<(), String> {
    let mut vertices = std::collections::HashSet::new();
    for (i, event) in events.iter().enumerate() {
        let known = |v: &u32| vertices.contains(v);
        let unknown = match event {
            Event::Edge { from, to, .. } => [from, to].into_iter().find(|v| !known(v)),
            Event::Rewire {
                vertex, old, new, ..
            } => [vertex, old, new].into_iter().find(|v| !known(v)),
            _ => None,
        };
        if let Some(v) = unknown {
            return Err(format!(
                "event {i}: names vertex {v}, which no vertex event added"
            ));
        }
        let empty = match event {
            Event::Check {
                shape: Checked::Curve { points },
                ..
            }
            | Event::Path { points, .. } => points.is_empty(),
            _ => false,
        };
        if empty {
            return Err(format!("event {i}: has no points"));
        }
        match event {
            Event::Vertex { id, .. } => {
                vertices.insert(*id);
            }
            Event::Round { .. } => vertices.clear(),
            _ => {}
        }
    }
    Ok(())
}

/// Where a planner's events go: shared, so the caller keeps a handle while the planner writes.
#[derive(Clone, Debug, Default)]
pub struct Trace(Arc<Mutex<Vec<Event>>>);

impl PartialEq for Trace {
    /// Two traces are equal when they are the same sink.
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

impl Trace {
    /// A new, empty trace.
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends `event`.
    pub fn push(&self, event: Event) {
        self.0.lock().unwrap_or_else(|e| e.into_inner()).push(event);
    }

    /// The events so far, leaving the trace empty.
    pub fn take(&self) -> Vec<Event> {
        std::mem::take(&mut *self.0.lock().unwrap_or_else(|e| e.into_inner()))
    }
}

/// What a planner reports through while it plans: its counters, and the trace when one was
/// asked for.
pub struct Probe<'a> {
    /// The counters, for the planner to read and to fill in what it counts itself (iterations,
    /// vertices, edges).
    pub counters: Counters,
    world: &'a World,
    trace: Option<&'a Trace>,
}

impl<'a> Probe<'a> {
    /// A probe over `world`, recording into `trace` when there is one (a call's
    /// `PlanOptions::trace`).
    pub fn new(world: &'a World, trace: Option<&'a Trace>) -> Self {
        Self {
            counters: Counters::default(),
            world,
            trace,
        }
    }

    /// Whether events are being recorded.
    #[inline]
    pub fn tracing(&self) -> bool {
        self.trace.is_some()
    }

    /// Records the event `make` builds, when tracing (it is not built otherwise).
    #[inline]
    pub fn emit(&self, make: impl FnOnce() -> Event) {
        if let Some(trace) = self.trace {
            record_cold(trace, make);
        }
    }

    /// Counts a sample drawn at `at`.
    #[inline]
    pub fn sample(&mut self, at: DVec2) {
        self.counters.samples += 1;
        self.emit(|| Event::Sample { at: xy(at) });
    }

    /// Counts and performs the check that the point `p` is free.
    #[inline]
    pub fn point_free(&mut self, p: DVec2) -> bool {
        self.counters.collision_checks += 1;
        let free = self.world.point_free(p);
        self.emit(|| Event::Check {
            shape: Checked::Point { at: xy(p) },
            free,
            hit: (!free).then(|| xy(p)),
        });
        free
    }

    /// Counts and performs the check that the segment `a`–`b` is free.
    #[inline]
    pub fn segment_free(&mut self, a: DVec2, b: DVec2) -> bool {
        self.counters.collision_checks += 1;
        let free = self.world.segment_free(a, b);
        self.record_segment_check(a, b, free);
        free
    }

    /// Counts and performs the check that `curve` (any steering's) is free, by its own exact
    /// test.
    #[inline]
    pub fn curve_free<C: SteeringCurve>(&mut self, curve: &C) -> bool {
        self.counters.collision_checks += 1;
        let free = curve.is_free(self.world);
        self.emit(|| curve_check(self.world, &curve.to_curve(), free));
        free
    }

    /// Records the verdict `free` of a check of the segment `a`–`b` that the planner made and
    /// counted itself.
    #[inline]
    pub fn record_segment_check(&self, a: DVec2, b: DVec2, free: bool) {
        self.emit(|| Event::Check {
            shape: Checked::Segment {
                from: xy(a),
                to: xy(b),
            },
            free,
            hit: (!free).then(|| xy(first_hit(self.world, a, b))),
        });
    }

    /// Records the verdict `free` of a check of `curve` that the planner made and counted
    /// itself.
    #[inline]
    pub fn record_curve_check(&self, curve: &Curve, free: bool) {
        self.emit(|| curve_check(self.world, curve, free));
    }

    /// Records a vertex added.
    #[inline]
    pub fn vertex(&self, id: u32, at: DVec2) {
        self.emit(|| Event::Vertex {
            id,
            at: xy(at),
            t: None,
        });
    }

    /// Records a vertex added at place `at` and time `t`, for a planner in space and time.
    #[inline]
    pub fn vertex_in_time(&self, id: u32, at: DVec2, t: f64) {
        self.emit(|| Event::Vertex {
            id,
            at: xy(at),
            t: Some(t),
        });
    }

    /// Records a straight edge added.
    #[inline]
    pub fn edge(&self, from: u32, to: u32, kind: EdgeKind) {
        self.emit(|| Event::Edge {
            from,
            to,
            kind,
            curve: None,
        });
    }

    /// Records an edge added along `curve` (drawn as the curve).
    #[inline]
    pub fn curved_edge(&self, from: u32, to: u32, kind: EdgeKind, curve: impl FnOnce() -> Curve) {
        self.emit(|| Event::Edge {
            from,
            to,
            kind,
            curve: Some(curve_points(&curve()).into_iter().map(xy).collect()),
        });
    }

    /// Counts a check of the point `at` that the planner made with its own predicate (a
    /// publication's code, say), and records its verdict `free`.
    #[inline]
    pub fn own_point_check(&mut self, at: DVec2, free: bool) {
        self.counters.collision_checks += 1;
        self.emit(|| Event::Check {
            shape: Checked::Point { at: xy(at) },
            free,
            hit: (!free).then(|| xy(at)),
        });
    }

    /// Records a path found or improved: `path` joined by `curves` (none: straight segments).
    pub fn found(&self, path: &[Pose], curves: &[Curve]) {
        self.emit(|| {
            let route = crate::outcome::Route {
                path: path.to_vec(),
                curves: curves.to_vec(),
            };
            let points = if curves.is_empty() {
                path.iter().map(|p| xy(p.position)).collect()
            } else {
                // Each curve starts where the one before it ends: that point once.
                let mut points = vec![xy(path[0].position)];
                for curve in curves {
                    points.extend(curve_points(curve).into_iter().skip(1).map(xy));
                }
                points
            };
            Event::Path {
                points,
                cost: route.length(),
            }
        });
    }
}

/// Builds and records an event out of the planner's loop, so that with tracing off the loop's
/// code is what it was without events (one test and a jump it never takes).
#[cold]
#[inline(never)]
fn record_cold(trace: &Trace, make: impl FnOnce() -> Event) {
    trace.push(make());
}

/// The event of a check of `curve` with the verdict `free`: a segment when the curve is
/// straight, else points along it.
fn curve_check(world: &World, curve: &Curve, free: bool) -> Event {
    let points = curve_points(curve);
    let hit = (!free).then(|| xy(first_hit_along(world, &points)));
    let shape = match points[..] {
        [from, to] => Checked::Segment {
            from: xy(from),
            to: xy(to),
        },
        _ => Checked::Curve {
            points: points.into_iter().map(xy).collect(),
        },
    };
    Event::Check { shape, free, hit }
}

/// Points along `curve` for drawing: its start, the end of each straight piece, and points
/// along each arc no more than π/16 of a turn apart (so a curve has at most about 70 points,
/// however long its straight runs).
pub fn curve_points(curve: &Curve) -> Vec<DVec2> {
    let mut points = vec![curve.start().position];
    for piece in curve.placed() {
        match piece {
            Placed::Segment(_, to) => points.push(to),
            Placed::Arc(arc) => {
                let steps = (arc.sweep.abs() / (PI / 16.0)).ceil().max(1.0);
                let step = arc.sweep / steps;
                points.extend(
                    (1..=steps as usize)
                        .map(|k| arc.point_at_angle(arc.start_angle + step * k as f64)),
                );
            }
        }
    }
    points
}

/// The first point of segment `a`–`b` (whose check failed) in collision, to within a
/// millionth of its length: bisection on the free prefix.
pub fn first_hit(world: &World, a: DVec2, b: DVec2) -> DVec2 {
    if !world.point_free(a) {
        return a;
    }
    let (mut free, mut blocked) = (0.0, 1.0);
    while blocked - free > 1e-6 {
        let mid = 0.5 * (free + blocked);
        if world.segment_free(a, a.lerp(b, mid)) {
            free = mid;
        } else {
            blocked = mid;
        }
    }
    a.lerp(b, blocked)
}

/// The first point in collision along the polyline `points` (the last point when none is
/// found: the exact curve test can be stricter than its sampled polyline).
fn first_hit_along(world: &World, points: &[DVec2]) -> DVec2 {
    points
        .windows(2)
        .find(|w| !world.segment_free(w[0], w[1]))
        .map_or(points[points.len() - 1], |w| first_hit(world, w[0], w[1]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::PlanOptions;
    use geometry::{Aabb, Obstacle};

    fn world() -> World {
        World::new(
            Aabb::new(DVec2::ZERO, DVec2::new(10.0, 10.0)),
            vec![Obstacle::circle(DVec2::new(5.0, 5.0), 1.0)],
        )
    }

    #[test]
    fn a_blocked_segment_is_hit_where_it_meets_the_circle() {
        let hit = first_hit(&world(), DVec2::new(0.0, 5.0), DVec2::new(10.0, 5.0));
        assert!((hit - DVec2::new(4.0, 5.0)).length() < 1e-5, "{hit}");
    }

    #[test]
    fn a_probe_counts_alike_with_and_without_a_trace_and_records_only_with_one() {
        let world = world();
        let trace = Trace::new();
        let traced = PlanOptions {
            trace: Some(trace.clone()),
            ..PlanOptions::default()
        };
        let untraced = PlanOptions::default();
        let mut counts = Vec::new();
        for options in [&traced, &untraced] {
            let mut probe = Probe::new(&world, options.trace.as_ref());
            probe.sample(DVec2::new(1.0, 1.0));
            assert!(probe.segment_free(DVec2::new(0.0, 0.0), DVec2::new(1.0, 1.0)));
            assert!(!probe.segment_free(DVec2::new(0.0, 5.0), DVec2::new(10.0, 5.0)));
            assert!(!probe.point_free(DVec2::new(5.0, 5.0)));
            counts.push(probe.counters);
        }
        assert_eq!(counts[0], counts[1]);
        assert_eq!((counts[0].samples, counts[0].collision_checks), (1, 3));
        let events = trace.take();
        assert_eq!(events.len(), 4);
        assert!(matches!(
            events[2],
            Event::Check {
                free: false,
                hit: Some(_),
                ..
            }
        ));
        let json = serde_json::to_string(&events[1]).unwrap();
        assert_eq!(
            json,
            r#"{"event":"check","shape":"segment","from":[0.0,0.0],"to":[1.0,1.0],"free":true}"#
        );
    }
}
