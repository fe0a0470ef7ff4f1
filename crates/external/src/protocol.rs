//! The pipe protocol: one JSON line per request on the command's stdin, one JSON line per reply
//! on its stdout (`docs/external-planners.md` is the reference).
//!
//! Design choice: requests are written by hand into one string from the planners' [`Problem`]
//! (no intermediate tree of values), and replies are read into typed structs with unknown keys
//! refused, so a misspelt counter (`colision_checks`) is a fault naming the key rather than a
//! silent zero.

use std::fmt::Write;
use std::time::Duration;

use geometry::{Curve, DVec2, Obstacle, Pose, State, Trajectory, dubins};
use planner_core::trace::check_events;
use planner_core::{
    Counters, Event, Failure, Improvement, Limit, Outcome, PlanOptions, Problem, StoppedBy,
};
use serde::Deserialize;

/// How the harness joins the poses of a reply.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Steering {
    /// Straight segments between consecutive points.
    Point,
    /// The shortest Dubins curve of the scenario's turning radius between consecutive poses,
    /// each of which must carry a heading.
    Dubins,
}

/// The request line (without its line end) for one trial; it asks for the planner's events
/// (`"trace":true`) when `options` carries a trace, and gives the limits every planner of the
/// experiment shares (`"budget"`) when it sets any.
pub fn request(problem: &Problem, options: &PlanOptions, params: &str, limit_ms: u64) -> String {
    let mut line = String::with_capacity(512);
    let _ = write!(
        line,
        r#"{{"type":"plan","trial":{},"seed":{},"time_limit_ms":{limit_ms},"params":{params},"#,
        options.trial, options.seed
    );
    if !options.limits.is_empty() {
        let budget = serde_json::to_string(&options.limits).unwrap_or_default();
        let _ = write!(line, r#""budget":{budget},"#);
    }
    if options.trace.is_some() {
        line.push_str(r#""trace":true,"#);
    }
    line.push_str(r#""problem":"#);
    write_problem(&mut line, problem);
    line.push('}');
    line
}

/// The problem as the request's `problem` object writes it (bounds, start, goal, tolerance,
/// turning radius, obstacles; where obstacles move, the top speed and each moving obstacle's
/// motion): also the map of the step-through view.
pub fn problem_json(problem: &Problem) -> String {
    let mut text = String::with_capacity(256);
    write_problem(&mut text, problem);
    text
}

fn write_problem(line: &mut String, problem: &Problem) {
    let bounds = problem.world.bounds();
    line.push_str(r#"{"bounds":{"min":"#);
    point(line, bounds.min);
    line.push_str(r#","max":"#);
    point(line, bounds.max);
    line.push_str(r#"},"start":"#);
    pose(line, problem.start);
    line.push_str(r#","goal":"#);
    pose(line, problem.goal);
    line.push_str(r#","goal_tolerance":"#);
    number(line, problem.goal_tolerance);
    line.push_str(r#","turning_radius":"#);
    match problem.turning_radius {
        Some(r) => number(line, r),
        None => line.push_str("null"),
    }
    let moving = problem.moving.as_ref();
    if let (Some(speed), Some(_)) = (problem.speed, moving) {
        line.push_str(r#","speed":"#);
        number(line, speed);
    }
    line.push_str(r#","obstacles":["#);
    for (i, obstacle) in problem.world.obstacles().iter().enumerate() {
        if i > 0 {
            line.push(',');
        }
        let motion = moving.and_then(|m| m.motion(i)).map(Trajectory::from_start);
        write_obstacle(line, obstacle, motion.as_ref());
    }
    line.push_str("]}");
}

/// An obstacle's motion as offsets from where the request draws it (at t = 0).
fn write_motion(line: &mut String, motion: &Trajectory) {
    match motion {
        Trajectory::Velocity(v) => {
            line.push_str(r#"{"velocity":"#);
            point(line, *v);
        }
        Trajectory::Knots(knots) => {
            line.push_str(r#"{"knots":["#);
            for (k, &(t, d)) in knots.iter().enumerate() {
                line.push_str(if k > 0 { ",[" } else { "[" });
                number(line, t);
                line.push(',');
                number(line, d.x);
                line.push(',');
                number(line, d.y);
                line.push(']');
            }
            line.push(']');
        }
    }
    line.push('}');
}

/// A finite number as JSON writes it (Rust's shortest round-trip form), written in place.
fn number(line: &mut String, v: f64) {
    let _ = write!(line, "{v:?}");
}

fn point(line: &mut String, p: DVec2) {
    line.push('[');
    number(line, p.x);
    line.push(',');
    number(line, p.y);
    line.push(']');
}

fn pose(line: &mut String, pose: Pose) {
    point(line, pose.position);
    if let Some(h) = pose.heading {
        line.pop();
        line.push(',');
        number(line, h);
        line.push(']');
    }
}

/// An obstacle's object, with its motion (as offsets from where it is drawn) when it moves.
fn write_obstacle(line: &mut String, obstacle: &Obstacle, motion: Option<&Trajectory>) {
    match obstacle {
        Obstacle::Circle(c) => {
            line.push_str(r#"{"type":"circle","center":"#);
            point(line, c.center);
            line.push_str(r#","radius":"#);
            number(line, c.radius);
        }
        Obstacle::Rect(r) => {
            line.push_str(r#"{"type":"rect","min":"#);
            point(line, r.min);
            line.push_str(r#","max":"#);
            point(line, r.max);
        }
        Obstacle::Polygon(p) => {
            line.push_str(r#"{"type":"polygon","points":["#);
            for (i, &q) in p.points().iter().enumerate() {
                if i > 0 {
                    line.push(',');
                }
                point(line, q);
            }
            line.push(']');
        }
        Obstacle::Grid(g) => {
            line.push_str(r#"{"type":"grid","origin":"#);
            point(line, g.origin());
            let (w, h) = (g.width(), g.height());
            line.push_str(r#","cell":"#);
            number(line, g.cell());
            let _ = write!(line, r#","width":{w},"height":{h},"rows":["#);
            for row in 0..h as i64 {
                line.push_str(if row > 0 { ",\"" } else { "\"" });
                line.extend(
                    (0..w as i64).map(|col| if g.is_blocked(col, row) { '@' } else { '.' }),
                );
                line.push('"');
            }
            line.push(']');
        }
    }
    if let Some(motion) = motion {
        line.push_str(r#","motion":"#);
        write_motion(line, motion);
    }
    line.push('}');
}

/// A reply as the command writes it.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Reply {
    status: ReplyStatus,
    failure: Option<String>,
    #[serde(default)]
    path: Vec<WirePoint>,
    /// The time at each point of `path`, for a planner that plans in time (else the path is
    /// driven at top speed from t = 0).
    #[serde(default)]
    times: Vec<f64>,
    #[serde(default)]
    samples: u64,
    #[serde(default)]
    vertices: u64,
    #[serde(default)]
    edges: u64,
    #[serde(default)]
    collision_checks: u64,
    #[serde(default)]
    iterations: u64,
    /// Which of the request's `budget` limits stopped it, when one did: `iterations`,
    /// `samples`, `collision_checks` or `cpu_time`, written to the `stopped_by` column.
    stopped_by: Option<String>,
    /// The planner's decisions, when the request asked for them.
    #[serde(default)]
    events: Vec<Event>,
    /// An anytime planner's first solution and each improvement, for `convergence.csv`.
    #[serde(default)]
    progress: Vec<WireImprovement>,
    /// The planner's own CPU time for the trial, microseconds, for `cpu_us` (else the
    /// command's, as measured from outside).
    cpu_us: Option<f64>,
}

/// One improvement as a reply writes it: the CPU time and counts by then, in the planner's own
/// measure, and the new best cost.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct WireImprovement {
    elapsed_us: f64,
    cost: f64,
    #[serde(default)]
    iterations: u64,
    #[serde(default)]
    collision_checks: u64,
    #[serde(default)]
    samples: u64,
}

/// The improvements a reply's `progress` states, or why they cannot be a planner's: each cost
/// finite and below the one before, each time finite, not negative and not before the one
/// before.
fn improvements(progress: Vec<WireImprovement>) -> Result<Vec<Improvement>, String> {
    let mut out: Vec<Improvement> = Vec::with_capacity(progress.len());
    for (i, row) in progress.into_iter().enumerate() {
        let fault = |why: &str| Err(format!("gave progress whose row {i} {why}"));
        if !row.cost.is_finite() || !row.elapsed_us.is_finite() || row.elapsed_us < 0.0 {
            return fault("has a cost that is not finite or an elapsed_us not finite and ≥ 0");
        }
        let elapsed = Duration::from_secs_f64(row.elapsed_us / 1e6);
        if let Some(before) = out.last() {
            if row.cost >= before.cost {
                return fault("does not lower the cost");
            }
            if elapsed < before.elapsed {
                return fault("is earlier than the row before it");
            }
        }
        out.push(Improvement {
            iteration: row.iterations,
            cost: row.cost,
            elapsed,
            collision_checks: row.collision_checks,
            samples: row.samples,
        });
    }
    Ok(out)
}

/// A path point as a reply writes it, `[x, y]` or `[x, y, heading]`, read straight from the
/// sequence (no allocation per point).
#[derive(Debug)]
struct WirePoint(Pose);

impl<'de> Deserialize<'de> for WirePoint {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Numbers;
        impl<'de> serde::de::Visitor<'de> for Numbers {
            type Value = WirePoint;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a point [x, y] or [x, y, heading]")
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut seq: A,
            ) -> Result<WirePoint, A::Error> {
                use serde::de::Error;
                let x: f64 = seq
                    .next_element()?
                    .ok_or_else(|| A::Error::invalid_length(0, &self))?;
                let y: f64 = seq
                    .next_element()?
                    .ok_or_else(|| A::Error::invalid_length(1, &self))?;
                let heading: Option<f64> = seq.next_element()?;
                if seq.next_element::<f64>()?.is_some() {
                    return Err(A::Error::invalid_length(4, &self));
                }
                let position = DVec2::new(x, y);
                Ok(WirePoint(match heading {
                    Some(h) => Pose::with_heading(position, h),
                    None => Pose::point(position),
                }))
            }
        }
        deserializer.deserialize_seq(Numbers)
    }
}

#[derive(Debug, Deserialize)]
#[serde(rename_all = "lowercase")]
enum ReplyStatus {
    Solved,
    Failed,
}

/// The outcome a reply line states and the events it sent, or why the line is not a reply.
pub fn outcome(
    line: &str,
    problem: &Problem,
    steering: Steering,
) -> Result<(Outcome, Vec<Event>), String> {
    let mut reply: Reply = serde_json::from_str(line).map_err(|e| {
        let shown: String = line.trim_end().chars().take(80).collect();
        format!("wrote something that is not a reply ({e}): {shown:?}")
    })?;
    check_events(&reply.events).map_err(|why| format!("sent events that do not replay: {why}"))?;
    let limit = reply.stopped_by.as_deref().map(limit_of).transpose()?;
    let progress = improvements(std::mem::take(&mut reply.progress))?;
    if !progress.is_empty() && matches!(reply.status, ReplyStatus::Failed) {
        return Err("gave progress with a failed reply: it found no path to improve".into());
    }
    let own_cpu = match reply.cpu_us {
        Some(us) if us.is_finite() && us >= 0.0 => Some(Duration::from_secs_f64(us / 1e6)),
        Some(us) => return Err(format!("gave cpu_us {us}, not a finite number ≥ 0")),
        None => None,
    };
    let (mut outcome, events) = stated(reply, problem, steering)?;
    outcome.process_cpu = own_cpu;
    Ok((outcome.with_limit(limit).with_cost_trace(progress), events))
}

/// The limit a reply's `stopped_by` names, or why it names none.
fn limit_of(text: &str) -> Result<Limit, String> {
    match text.parse::<StoppedBy>() {
        Ok(StoppedBy::Limit(limit)) => Ok(limit),
        _ => Err(format!(
            "gave stopped_by {text:?}; expected iterations, samples, collision_checks or cpu_time"
        )),
    }
}

/// The outcome a well-formed reply states, before its limit.
fn stated(
    reply: Reply,
    problem: &Problem,
    steering: Steering,
) -> Result<(Outcome, Vec<Event>), String> {
    let events = reply.events;
    let counters = Counters {
        samples: reply.samples,
        vertices: reply.vertices,
        edges: reply.edges,
        collision_checks: reply.collision_checks,
        iterations: reply.iterations,
    };
    let path: Vec<Pose> = reply.path.into_iter().map(|p| p.0).collect();
    match reply.status {
        ReplyStatus::Failed => {
            let why = reply
                .failure
                .unwrap_or_else(|| "no reason given".to_string());
            let mut out = Outcome::failed(reported(why), counters);
            out.reported_nodes = path.len() as u64;
            out.path = path;
            Ok((out, events))
        }
        ReplyStatus::Solved => {
            let curves = match steering {
                Steering::Point => Vec::new(),
                Steering::Dubins => dubins_curves(&path, problem)?,
            };
            let solved = Outcome::solved(path, curves, counters);
            if reply.times.is_empty() {
                return Ok((solved, events));
            }
            if reply.times.len() != solved.path.len() {
                return Err(format!(
                    "gave {} times for a path of {} points",
                    reply.times.len(),
                    solved.path.len()
                ));
            }
            if steering == Steering::Dubins {
                return Err(
                    "gave times with steering = \"dubins\": a timed path is straight".into(),
                );
            }
            Ok((solved.with_times(reply.times), events))
        }
    }
}

/// A reply's failure reason: one of the harness's own plain reasons (`budget`, `no_sample`,
/// `disconnected`, `timeout`, `no_path`) as that reason, so reports count it with the built-in
/// planners', and any other text as the planner's own (`external: reported: <why>`).
fn reported(why: String) -> Failure {
    match why.parse::<Failure>() {
        Ok(
            own @ (Failure::Budget
            | Failure::NoSample
            | Failure::Disconnected
            | Failure::Timeout
            | Failure::NoPath),
        ) => own,
        _ => Failure::External(format!("reported: {why}")),
    }
}

/// The shortest Dubins curves joining consecutive poses, as a Dubins planner's path is joined.
fn dubins_curves(path: &[Pose], problem: &Problem) -> Result<Vec<Curve>, String> {
    let radius = problem
        .turning_radius
        .ok_or("has steering = \"dubins\" but the scenario has no turning_radius")?;
    if let Some(i) = path.iter().position(|p| p.heading.is_none()) {
        return Err(format!(
            "path[{i}] has no heading; steering = \"dubins\" needs [x, y, heading] poses"
        ));
    }
    Ok(path
        .windows(2)
        .map(|w| dubins::shortest(State::of(w[0]), State::of(w[1]), radius))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use geometry::{Aabb, Grid};

    fn problem(obstacles: Vec<Obstacle>) -> Problem {
        Problem::new(&scenario_problem(obstacles))
    }

    fn scenario_problem(obstacles: Vec<Obstacle>) -> scenario::Problem {
        scenario::Problem {
            bounds: Aabb::new(DVec2::ZERO, DVec2::new(10.0, 5.0)),
            obstacles,
            start: Pose::point(DVec2::new(0.5, 0.5)),
            goal: Pose::with_heading(DVec2::new(9.5, 4.5), 1.5),
            goal_tolerance: 0.25,
            turning_radius: None,
            timing: None,
        }
    }

    #[test]
    fn a_request_states_the_problem_as_the_protocol_documents_it() {
        let grid = Grid::new(
            DVec2::new(1.0, 1.0),
            0.5,
            3,
            2,
            vec![true, false, false, false, false, true],
        )
        .unwrap();
        let triangle = geometry::Polygon::new(vec![
            DVec2::new(6.0, 1.0),
            DVec2::new(7.0, 1.0),
            DVec2::new(6.5, 2.0),
        ])
        .unwrap();
        let p = problem(vec![
            Obstacle::circle(DVec2::new(3.0, 2.0), 1.0),
            Obstacle::rect(DVec2::new(4.0, 0.0), DVec2::new(5.0, 1.5)),
            Obstacle::Polygon(triangle),
            Obstacle::Grid(grid),
        ]);
        let options = PlanOptions {
            trial: 3,
            seed: 123,
            ..PlanOptions::default()
        };
        let line = request(&p, &options, r#"{"step":0.5}"#, 1000);
        assert_eq!(
            line,
            concat!(
                r#"{"type":"plan","trial":3,"seed":123,"time_limit_ms":1000,"#,
                r#""params":{"step":0.5},"problem":{"bounds":{"min":[0.0,0.0],"#,
                r#""max":[10.0,5.0]},"start":[0.5,0.5],"goal":[9.5,4.5,1.5],"#,
                r#""goal_tolerance":0.25,"turning_radius":null,"obstacles":["#,
                r#"{"type":"circle","center":[3.0,2.0],"radius":1.0},"#,
                r#"{"type":"rect","min":[4.0,0.0],"max":[5.0,1.5]},"#,
                r#"{"type":"polygon","points":[[6.0,1.0],[7.0,1.0],[6.5,2.0]]},"#,
                r#"{"type":"grid","origin":[1.0,1.0],"cell":0.5,"width":3,"height":2,"#,
                r#""rows":["@..","..@"]}]}}"#
            )
        );
        let parsed: serde_json::Value = serde_json::from_str(&line).unwrap();
        assert_eq!(parsed["problem"]["obstacles"][3]["rows"][1], "..@");
    }

    /// A shared budget goes into the request as its own object, only the limits set.
    #[test]
    fn a_shared_budget_is_sent_with_the_request() {
        let options = PlanOptions {
            limits: planner_core::Limits {
                collision_checks: Some(1000),
                time_ms: Some(2.5),
                ..planner_core::Limits::default()
            },
            ..PlanOptions::default()
        };
        let line = request(&problem(Vec::new()), &options, "{}", 1000);
        let parsed: serde_json::Value = serde_json::from_str(&line).unwrap();
        assert_eq!(
            parsed["budget"],
            serde_json::json!({"time_ms": 2.5, "collision_checks": 1000})
        );
        let none = request(&problem(Vec::new()), &PlanOptions::default(), "{}", 1000);
        assert!(!none.contains("budget"));
    }

    #[test]
    fn a_moving_map_is_requested_with_its_speed_and_motions_from_t_0() {
        let mut spec = scenario_problem(vec![
            Obstacle::circle(DVec2::new(3.0, 2.0), 1.0),
            Obstacle::circle(DVec2::new(6.0, 1.0), 0.5),
            Obstacle::rect(DVec2::new(8.0, 0.0), DVec2::new(9.0, 1.0)),
        ]);
        // The second disk holds its first waypoint, (6, 2), until t = 1: the request draws it
        // there and gives its knots from there.
        spec.timing = Some(scenario::Timing {
            speed: 1.5,
            motions: vec![
                (0, Trajectory::Velocity(DVec2::new(0.0, 0.5))),
                (
                    1,
                    Trajectory::Knots(vec![
                        (1.0, DVec2::new(0.0, 1.0)),
                        (3.0, DVec2::new(2.0, 1.0)),
                    ]),
                ),
            ],
        });
        let line = request(&Problem::new(&spec), &PlanOptions::default(), "{}", 10);
        let problem_part = &line[line.find(r#""goal_tolerance""#).unwrap()..];
        assert_eq!(
            problem_part,
            concat!(
                r#""goal_tolerance":0.25,"turning_radius":null,"speed":1.5,"obstacles":["#,
                r#"{"type":"circle","center":[3.0,2.0],"radius":1.0,"#,
                r#""motion":{"velocity":[0.0,0.5]}},"#,
                r#"{"type":"circle","center":[6.0,2.0],"radius":0.5,"#,
                r#""motion":{"knots":[[1.0,0.0,0.0],[3.0,2.0,0.0]]}},"#,
                r#"{"type":"rect","min":[8.0,0.0],"max":[9.0,1.0]}]}}"#
            )
        );
        assert!(serde_json::from_str::<serde_json::Value>(&line).is_ok());
    }

    #[test]
    fn a_timed_reply_keeps_its_times_and_a_miscounted_one_is_refused() {
        let p = problem(Vec::new());
        let reply =
            r#"{"status":"solved","path":[[0.5,0.5],[0.5,0.5],[9.5,4.5]],"times":[0,2,12]}"#;
        let timed = outcome(reply, &p, Steering::Point).unwrap().0;
        assert_eq!(timed.times, [0.0, 2.0, 12.0]);
        let short = r#"{"status":"solved","path":[[0.5,0.5],[9.5,4.5]],"times":[0]}"#;
        let why = outcome(short, &p, Steering::Point).unwrap_err();
        assert_eq!(why, "gave 1 times for a path of 2 points");
    }

    /// A reply may say which shared limit stopped it; only a limit's name is accepted.
    #[test]
    fn a_reply_names_the_limit_that_stopped_it() {
        let p = problem(Vec::new());
        let line = r#"{"status":"failed","failure":"budget","stopped_by":"collision_checks"}"#;
        let stopped = outcome(line, &p, Steering::Point).unwrap().0;
        assert_eq!(stopped.limit, Some(Limit::CollisionChecks));
        let solved = r#"{"status":"solved","path":[[0.5,0.5],[9.5,4.5]],"stopped_by":"cpu_time"}"#;
        let anytime = outcome(solved, &p, Steering::Point).unwrap().0;
        assert_eq!(anytime.limit, Some(Limit::CpuTime));
        let unsaid = outcome(r#"{"status":"failed"}"#, &p, Steering::Point)
            .unwrap()
            .0;
        assert_eq!(unsaid.limit, None);
        let wrong = r#"{"status":"failed","stopped_by":"solution"}"#;
        let why = outcome(wrong, &p, Steering::Point).unwrap_err();
        assert!(why.contains("gave stopped_by \"solution\""), "{why}");
    }

    /// An anytime planner's progress becomes its improvements, for `convergence.csv`, and its
    /// own CPU time its `cpu_us`; rows no planner could write are refused, naming the fault.
    #[test]
    fn a_replys_progress_is_read_as_its_improvements() {
        let p = problem(Vec::new());
        let line = concat!(
            r#"{"status":"solved","path":[[0.5,0.5],[9.5,4.5]],"progress":["#,
            r#"{"elapsed_us":120.5,"cost":12.0,"iterations":40,"collision_checks":90},"#,
            r#"{"elapsed_us":800,"cost":9.9,"iterations":300,"samples":300}]}"#
        );
        let rows = outcome(line, &p, Steering::Point).unwrap().0.cost_trace;
        let first = Improvement {
            iteration: 40,
            cost: 12.0,
            elapsed: Duration::from_nanos(120_500),
            collision_checks: 90,
            samples: 0,
        };
        let then = Improvement {
            iteration: 300,
            cost: 9.9,
            elapsed: Duration::from_micros(800),
            collision_checks: 0,
            samples: 300,
        };
        assert_eq!(rows, [first, then]);
        let faults = [
            (
                r#"[{"elapsed_us":1,"cost":5},{"elapsed_us":2,"cost":5}]"#,
                "row 1 does not lower",
            ),
            (
                r#"[{"elapsed_us":9,"cost":5},{"elapsed_us":2,"cost":4}]"#,
                "row 1 is earlier",
            ),
            (
                r#"[{"elapsed_us":-1,"cost":5}]"#,
                "row 0 has a cost that is not finite",
            ),
            (
                r#"[{"elapsed_us":1,"cost":5,"iters":3}]"#,
                "unknown field `iters`",
            ),
        ];
        for (progress, fault) in faults {
            let line = format!(r#"{{"status":"solved","path":[[0.5,0.5]],"progress":{progress}}}"#);
            let why = outcome(&line, &p, Steering::Point).unwrap_err();
            assert!(why.contains(fault), "{progress}: {why}");
        }
        let timed = r#"{"status":"solved","path":[[0.5,0.5],[9.5,4.5]],"cpu_us":2500.5}"#;
        let own = outcome(timed, &p, Steering::Point).unwrap().0.process_cpu;
        assert_eq!(own, Some(Duration::from_nanos(2_500_500)));
        let negative = r#"{"status":"solved","path":[[0.5,0.5]],"cpu_us":-3}"#;
        let why = outcome(negative, &p, Steering::Point).unwrap_err();
        assert!(why.contains("gave cpu_us -3"), "{why}");
        let failed = r#"{"status":"failed","progress":[{"elapsed_us":1,"cost":5}]}"#;
        let why = outcome(failed, &p, Steering::Point).unwrap_err();
        assert!(why.contains("failed reply"), "{why}");
    }

    #[test]
    fn replies_become_outcomes_and_malformed_ones_name_their_fault() {
        let p = problem(Vec::new());
        let solved = outcome(
            r#"{"status":"solved","path":[[0.5,0.5],[9.5,4.5]],"samples":7,"iterations":3}"#,
            &p,
            Steering::Point,
        )
        .unwrap()
        .0;
        assert_eq!(solved.status, planner_core::Status::Solved);
        assert_eq!((solved.path.len(), solved.reported_nodes), (2, 2));
        assert_eq!(
            (solved.counters.samples, solved.counters.iterations),
            (7, 3)
        );
        let failed = |why: &str| {
            let line = format!(r#"{{"status":"failed","failure":{why:?}}}"#);
            outcome(&line, &p, Steering::Point).unwrap().0.status
        };
        let as_failed = planner_core::Status::Failed;
        assert_eq!(failed("budget"), as_failed(Failure::Budget));
        assert_eq!(failed("no_path"), as_failed(Failure::NoPath));
        let own = |why: &str| as_failed(Failure::External(format!("reported: {why}")));
        assert_eq!(failed("tree full"), own("tree full"));
        assert_eq!(failed("panic: x"), own("panic: x"));
        let typo = outcome(
            r#"{"status":"solved","colision_checks":1}"#,
            &p,
            Steering::Point,
        );
        assert!(
            typo.unwrap_err()
                .contains("unknown field `colision_checks`")
        );
        let short = outcome(r#"{"status":"solved","path":[[1.0]]}"#, &p, Steering::Point);
        let short = short.unwrap_err();
        assert!(
            short.contains("expected a point [x, y] or [x, y, heading]"),
            "{short}"
        );
        let long = outcome(
            r#"{"status":"solved","path":[[1,2,3,4]]}"#,
            &p,
            Steering::Point,
        );
        assert!(long.unwrap_err().contains("invalid length 4"));
        let garbage = outcome("hello\n", &p, Steering::Point).unwrap_err();
        assert!(
            garbage.starts_with("wrote something that is not a reply"),
            "{garbage}"
        );
        let headless = outcome(
            r#"{"status":"solved","path":[[1,1],[2,2]]}"#,
            &p,
            Steering::Dubins,
        );
        assert!(headless.unwrap_err().contains("no turning_radius"));
    }

    #[test]
    fn a_replys_events_are_read_as_the_planners_own_and_checked() {
        let p = problem(Vec::new());
        let line = r#"{"status":"solved","path":[[0.5,0.5],[9.5,4.5]],"events":[
            {"event":"sample","at":[9.5,4.5]},
            {"event":"vertex","id":0,"at":[0.5,0.5]},
            {"event":"check","shape":"segment","from":[0.5,0.5],"to":[9.5,4.5],"free":true},
            {"event":"vertex","id":1,"at":[9.5,4.5]},
            {"event":"edge","from":0,"to":1,"kind":"connection"},
            {"event":"path","points":[[0.5,0.5],[9.5,4.5]],"cost":9.85}]}"#;
        let (_, events) = outcome(line, &p, Steering::Point).unwrap();
        assert_eq!(events.len(), 6);
        assert_eq!(
            events[2],
            Event::Check {
                shape: planner_core::trace::Checked::Segment {
                    from: [0.5, 0.5],
                    to: [9.5, 4.5]
                },
                free: true,
                hit: None
            }
        );
        let early_edge = r#"{"status":"failed","events":[{"event":"vertex","id":0,"at":[0,0]},
            {"event":"edge","from":0,"to":1,"kind":"connection"}]}"#;
        let why = outcome(early_edge, &p, Steering::Point).unwrap_err();
        assert_eq!(
            why,
            "sent events that do not replay: event 1: names vertex 1, which no vertex event added"
        );
        let unknown = r#"{"status":"failed","events":[{"event":"teleport","at":[0,0]}]}"#;
        let why = outcome(unknown, &p, Steering::Point).unwrap_err();
        assert!(why.contains("unknown variant `teleport`"), "{why}");
    }

    #[test]
    fn dubins_replies_are_joined_by_the_shortest_curves_of_the_radius() {
        let mut spec = scenario_problem(Vec::new());
        spec.turning_radius = Some(1.0);
        let p = Problem::new(&spec);
        let line = r#"{"status":"solved","path":[[0,0,0],[4,0,0],[4,4,3.141592653589793]]}"#;
        let (out, _) = outcome(line, &p, Steering::Dubins).unwrap();
        assert_eq!(out.curves.len(), 2);
        // A straight run along the heading is a straight curve of exactly its length.
        assert!((out.curves[0].length() - 4.0).abs() < 1e-12);
        let missing = outcome(
            r#"{"status":"solved","path":[[0,0,0],[4,0]]}"#,
            &p,
            Steering::Dubins,
        );
        assert!(missing.unwrap_err().starts_with("path[1] has no heading"));
    }
}
