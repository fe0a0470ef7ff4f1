//! Scenario files: loading the TOML format of `docs/formats.md`, validating it, and the
//! [`Problem`] it describes.
//!
//! Design choice: the file is first deserialized into a raw mirror of its syntax (every value that
//! a later check may complain about kept as [`toml::Spanned`]), then validated as a whole, so one
//! run reports every problem in the file, each with its line, column and field, instead of
//! stopping at the first.

use std::path::{Path, PathBuf};

use glam::DVec2;
use serde::Deserialize;
use toml::Spanned;

use geometry::{Aabb, Obstacle, Pose, Trajectory};

use crate::source::{Diagnostic, LoadError, Real, SourceFile};

mod obstacles;

/// A planning problem as a scenario file states it: the bounds, the obstacles, the start and goal
/// poses, the goal tolerance and, for a car-like vehicle, its turning radius. Plain data: the
/// planners build their collision world from it, the judge checks paths against it.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// The closed region a path must stay in.
    pub bounds: Aabb,
    /// The obstacles, each a closed set, in file order.
    pub obstacles: Vec<Obstacle>,
    /// Where the path starts.
    pub start: Pose,
    /// Where the path should end.
    pub goal: Pose,
    /// A path ends well when its last point is within this distance of the goal (positive).
    pub goal_tolerance: f64,
    /// The vehicle's minimum turning radius (positive), for curvature-constrained planners; they
    /// also need the start and goal headings. Point-robot planners ignore both.
    pub turning_radius: Option<f64>,
    /// Time: the robot's top speed and the obstacles that move; `None` for an untimed, static
    /// problem.
    pub timing: Option<Timing>,
}

/// Time in a problem: the robot's top speed, and how the moving obstacles move.
#[derive(Clone, Debug, PartialEq)]
pub struct Timing {
    /// The robot's top speed, world units per unit of time (positive).
    pub speed: f64,
    /// The moving obstacles, in file order: the index of each in `obstacles` and its motion
    /// (its offset from where `obstacles` draws it).
    pub motions: Vec<(usize, Trajectory)>,
}

impl Problem {
    /// Obstacle `i` where it is at time `t` (where it is drawn, when it does not move).
    pub fn obstacle_at(&self, i: usize, t: f64) -> Obstacle {
        match self.motion_of(i) {
            Some(motion) => self.obstacles[i].translated(motion.offset(t)),
            None => self.obstacles[i].clone(),
        }
    }

    /// How obstacle `i` moves, when it does.
    pub fn motion_of(&self, i: usize) -> Option<&Trajectory> {
        let timing = self.timing.as_ref()?;
        timing
            .motions
            .iter()
            .find_map(|(j, motion)| (*j == i).then_some(motion))
    }

    /// Whether any obstacle moves.
    pub fn has_motion(&self) -> bool {
        self.timing.as_ref().is_some_and(|t| !t.motions.is_empty())
    }
}

/// A named, described problem, as read from a scenario file.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// Identifier used in outputs (file names, CSV rows).
    pub name: String,
    /// Free text for people.
    pub description: String,
    /// The planning problem.
    pub problem: Problem,
    /// The files its grids were read from (maps, map_server YAML and images), relative to the
    /// scenario file's folder, in the order read: what a copy of the scenario must carry along.
    pub files: Vec<PathBuf>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScenario {
    name: Option<Spanned<String>>,
    #[serde(default)]
    description: String,
    bounds: Spanned<RawBounds>,
    start: Spanned<Vec<Spanned<Real>>>,
    goal: Spanned<Vec<Spanned<Real>>>,
    goal_tolerance: Spanned<Real>,
    turning_radius: Option<Spanned<Real>>,
    speed: Option<Spanned<Real>>,
    #[serde(default)]
    obstacles: Vec<Spanned<RawObstacle>>,
}

/// `[x, y]` with the position of each number and of the pair.
type RawPoint = Spanned<[Spanned<Real>; 2]>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBounds {
    min: RawPoint,
    max: RawPoint,
}

/// Every key any obstacle kind may have; which ones a kind needs is checked afterwards, so a
/// misplaced key gets a message that names the kind.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawObstacle {
    #[serde(rename = "type")]
    kind: Spanned<String>,
    center: Option<RawPoint>,
    radius: Option<Spanned<Real>>,
    min: Option<RawPoint>,
    max: Option<RawPoint>,
    points: Option<Spanned<Vec<RawPoint>>>,
    origin: Option<RawPoint>,
    cell: Option<Spanned<Real>>,
    cells: Option<Spanned<Vec<Spanned<String>>>>,
    movingai: Option<Spanned<String>>,
    ros: Option<Spanned<String>>,
    velocity: Option<RawPoint>,
    waypoints: Option<RawWaypoints>,
}

/// `[[t, x, y], ...]`, each number and list with its position.
type RawWaypoints = Spanned<Vec<Spanned<Vec<Spanned<Real>>>>>;

impl Scenario {
    /// Reads and validates a scenario file. The name defaults to the file stem.
    pub fn load(path: &Path) -> Result<Self, LoadError> {
        Self::from_source(&SourceFile::read(path)?)
    }

    /// Parses and validates scenario text; `source.path()` names it in messages and gives the
    /// default name.
    pub fn from_source(source: &SourceFile) -> Result<Self, LoadError> {
        let raw: RawScenario = source.parse()?;
        let mut checker = Checker {
            source,
            diagnostics: Vec::new(),
            files: Vec::new(),
        };
        let scenario = checker.scenario(raw);
        match scenario {
            Some(s) if checker.diagnostics.is_empty() => Ok(s),
            _ => Err(source.invalid(checker.diagnostics)),
        }
    }
}

/// Collects diagnostics while turning raw values into checked ones.
struct Checker<'a> {
    source: &'a SourceFile,
    diagnostics: Vec<Diagnostic>,
    /// The files read so far, relative to the scenario file's folder.
    files: Vec<PathBuf>,
}

impl Checker<'_> {
    fn report<T>(&mut self, value: &Spanned<T>, field: &str, message: String) {
        self.diagnostics
            .push(self.source.diagnostic(value, field, message));
    }

    fn finite(&mut self, value: &Spanned<Real>, field: &str) -> Option<f64> {
        let x = value.get_ref().0;
        if x.is_finite() {
            Some(x)
        } else {
            self.report(value, field, format!("must be a finite number, got {x}"));
            None
        }
    }

    fn point(&mut self, value: &RawPoint, field: &str) -> Option<DVec2> {
        let [x, y] = value.get_ref();
        let x = self.finite(x, &format!("{field}[0]"));
        let y = self.finite(y, &format!("{field}[1]"));
        Some(DVec2::new(x?, y?))
    }

    fn positive(&mut self, value: &Spanned<Real>, field: &str) -> Option<f64> {
        let x = self.finite(value, field)?;
        if x > 0.0 {
            Some(x)
        } else {
            self.report(value, field, format!("must be positive, got {x}"));
            None
        }
    }

    fn scenario(&mut self, raw: RawScenario) -> Option<Scenario> {
        let name = match &raw.name {
            Some(name) => self.name(name),
            None => self.default_name(),
        };
        let bounds = self.bounds(&raw.bounds);
        let obstacles: Vec<Option<Obstacle>> = raw
            .obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| self.obstacle(o, &format!("obstacles[{i}]")))
            .collect();
        let start = self.pose(&raw.start, "start");
        let goal = self.pose(&raw.goal, "goal");
        let goal_tolerance = self.positive(&raw.goal_tolerance, "goal_tolerance");
        let turning_radius = raw
            .turning_radius
            .as_ref()
            .map(|r| self.positive(r, "turning_radius"));
        let speed = raw.speed.as_ref().map(|s| self.positive(s, "speed"));
        let motions: Vec<(usize, Trajectory)> = raw
            .obstacles
            .iter()
            .zip(&obstacles)
            .enumerate()
            .filter_map(|(i, (o, shape))| {
                let field = format!("obstacles[{i}]");
                let motion = self.motion(o.get_ref(), &field, shape.as_ref()?)?;
                self.motion_allowed(o.get_ref(), &field, speed.is_some());
                Some((i, motion))
            })
            .collect();
        // Where each obstacle is at t = 0, for the start and goal checks.
        let at_zero: Vec<Option<Obstacle>> = obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| {
                let offset = motions
                    .iter()
                    .find_map(|(j, m)| (*j == i).then(|| m.offset(0.0)));
                o.as_ref()
                    .map(|o| o.translated(offset.unwrap_or(DVec2::ZERO)))
            })
            .collect();

        // Start and goal are checked against every obstacle that did parse, so their problems
        // are reported even when another field is broken.
        for (pose, raw_pose, field) in [(&start, &raw.start, "start"), (&goal, &raw.goal, "goal")] {
            let Some(p) = pose.map(|p| p.position) else {
                continue;
            };
            if bounds.is_some_and(|b| !b.contains(p)) {
                self.report(
                    raw_pose,
                    field,
                    format!("({}, {}) lies outside the bounds", p.x, p.y),
                );
            } else if let Some(i) = at_zero
                .iter()
                .position(|o| o.as_ref().is_some_and(|o| o.contains(p)))
            {
                let when = if motions.iter().any(|(j, _)| *j == i) {
                    " at t = 0"
                } else {
                    ""
                };
                self.report(
                    raw_pose,
                    field,
                    format!("({}, {}) lies inside or on obstacles[{i}]{when}", p.x, p.y),
                );
            }
        }
        let complete = obstacles.iter().all(Option::is_some);
        let (bounds, obstacles) = (bounds?, obstacles.into_iter().flatten().collect());
        if !complete {
            return None;
        }
        Some(Scenario {
            files: std::mem::take(&mut self.files),
            name: name?,
            description: raw.description,
            problem: Problem {
                bounds,
                obstacles,
                start: start?,
                goal: goal?,
                goal_tolerance: goal_tolerance?,
                turning_radius: match turning_radius {
                    Some(checked) => Some(checked?),
                    None => None,
                },
                timing: match speed {
                    Some(speed) => Some(Timing {
                        speed: speed?,
                        motions,
                    }),
                    None => None,
                },
            },
        })
    }

    fn name(&mut self, name: &Spanned<String>) -> Option<String> {
        let text = name.get_ref();
        if is_identifier(text) {
            Some(text.clone())
        } else {
            self.report(
                name,
                "name",
                format!(
                    "{text:?} is not usable in file names: use letters, digits, '-', '_' or '.'"
                ),
            );
            None
        }
    }

    fn default_name(&mut self) -> Option<String> {
        let stem = self
            .source
            .path()
            .file_stem()?
            .to_string_lossy()
            .into_owned();
        if is_identifier(&stem) {
            Some(stem)
        } else {
            self.diagnostics.push(Diagnostic {
                location: None,
                field: Some("name".into()),
                message: format!(
                    "the file name {stem:?} is not a usable scenario name; set `name` to letters, \
                        digits, '-', '_' or '.'"
                ),
            });
            None
        }
    }

    fn bounds(&mut self, raw: &Spanned<RawBounds>) -> Option<Aabb> {
        let min = self.point(&raw.get_ref().min, "bounds.min");
        let max = self.point(&raw.get_ref().max, "bounds.max");
        let (min, max) = (min?, max?);
        if min.x < max.x && min.y < max.y {
            Some(Aabb::new(min, max))
        } else {
            self.report(
                raw,
                "bounds",
                format!(
                    "must enclose an area: min ({}, {}) must be below and left of max ({}, {})",
                    min.x, min.y, max.x, max.y
                ),
            );
            None
        }
    }

    fn pose(&mut self, raw: &Spanned<Vec<Spanned<Real>>>, field: &str) -> Option<Pose> {
        let values = raw.get_ref();
        if values.len() != 2 && values.len() != 3 {
            self.report(
                raw,
                field,
                format!(
                    "must be [x, y] or [x, y, heading in radians], got {} numbers",
                    values.len()
                ),
            );
            return None;
        }
        let numbers: Vec<Option<f64>> = values
            .iter()
            .enumerate()
            .map(|(i, v)| self.finite(v, &format!("{field}[{i}]")))
            .collect();
        let numbers: Vec<f64> = numbers.into_iter().collect::<Option<_>>()?;
        let position = DVec2::new(numbers[0], numbers[1]);
        Some(match numbers.get(2) {
            Some(&heading) => Pose::with_heading(position, heading),
            None => Pose::point(position),
        })
    }
}

/// `path` with `.` steps dropped and each `..` folded into the step before it where there is one,
/// so messages and copies name files plainly; no file system access.
pub fn normalized(path: &Path) -> PathBuf {
    use std::path::Component;
    let mut out = PathBuf::new();
    for part in path.components() {
        match part {
            Component::ParentDir
                if matches!(out.components().next_back(), Some(Component::Normal(_))) =>
            {
                out.pop();
            }
            Component::CurDir => {}
            other => out.push(other),
        }
    }
    out
}

fn is_identifier(text: &str) -> bool {
    !text.is_empty()
        && text
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn load(text: &str) -> Result<Scenario, LoadError> {
        Scenario::from_source(&SourceFile::new("dir/test-map.toml", text))
    }

    const BASE: &str = r#"
bounds = { min = [0, 0], max = [10.0, 10.0] }
start = [1.0, 1.0]
goal = [9.0, 9.0, 0.5]
goal_tolerance = 0.1
"#;

    #[test]
    fn minimal_file_loads_with_defaults() {
        let s = load(BASE).unwrap();
        assert_eq!(s.name, "test-map");
        assert_eq!(s.description, "");
        assert_eq!(s.problem.start, Pose::point(DVec2::new(1.0, 1.0)));
        assert_eq!(
            s.problem.goal,
            Pose::with_heading(DVec2::new(9.0, 9.0), 0.5)
        );
        assert_eq!(s.problem.bounds, Aabb::new(DVec2::ZERO, DVec2::splat(10.0)));
        assert!(s.problem.obstacles.is_empty());
    }

    #[test]
    fn every_obstacle_kind_loads() {
        let text = format!(
            "{BASE}
[[obstacles]]
type = \"circle\"
center = [5, 2]
radius = 1
[[obstacles]]
type = \"rect\"
min = [4.0, 4.0]
max = [5.0, 7.0]
[[obstacles]]
type = \"polygon\"
points = [[1.0, 3.0], [2.0, 3.0], [1.5, 4.0]]
"
        );
        let s = load(&text).unwrap();
        assert_eq!(s.problem.obstacles.len(), 3);
        assert_eq!(
            s.problem.obstacles[0],
            Obstacle::circle(DVec2::new(5.0, 2.0), 1.0)
        );
    }

    #[test]
    fn grids_load_inline_and_from_files() {
        let text = format!(
            "{BASE}
[[obstacles]]
type = \"grid\"
origin = [2, 3]
cell = 0.5
cells = [\"@T.\", \"..G\"]
"
        );
        let s = load(&text).unwrap();
        let Obstacle::Grid(g) = &s.problem.obstacles[0] else {
            panic!("a grid");
        };
        // The first row is the top one; `T` is blocked, `.` and `G` passable.
        assert_eq!((g.width(), g.height()), (3, 2));
        assert_eq!(g.blocked_cells().collect::<Vec<_>>(), [(0, 1), (1, 1)]);
        assert_eq!(
            g.cell_box(0, 1),
            Aabb::new(DVec2::new(2.0, 3.5), DVec2::new(2.5, 4.0))
        );

        let dir = std::env::temp_dir().join(format!("grid-files-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("maps")).unwrap();
        std::fs::write(
            dir.join("maps/a.map"),
            "type octile\nheight 2\nwidth 3\nmap\n@T.\n..G\n",
        )
        .unwrap();
        std::fs::write(
            dir.join("maps/a.pgm"),
            b"P5 3 2 255 \x00\x00\xfe\xfe\xfe\xfe",
        )
        .unwrap();
        std::fs::write(
            dir.join("maps/a.yaml"),
            "image: a.pgm\nresolution: 0.5\norigin: [2.0, 3.0, 0.0]\nnegate: 0\n\
                occupied_thresh: 0.65\nfree_thresh: 0.196\n",
        )
        .unwrap();
        for source in [
            "movingai = \"maps/a.map\"\norigin = [2, 3]\ncell = 0.5",
            "ros = \"maps/a.yaml\"",
        ] {
            let text = format!("{BASE}\n[[obstacles]]\ntype = \"grid\"\n{source}\n");
            let path = dir.join("s.toml");
            let s = Scenario::from_source(&SourceFile::new(&path, text)).unwrap();
            assert_eq!(
                s.problem.obstacles[0],
                Obstacle::Grid(g.clone()),
                "{source}"
            );
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    fn messages(text: &str) -> Vec<String> {
        load(text)
            .unwrap_err()
            .to_string()
            .lines()
            .map(str::to_owned)
            .collect()
    }

    #[test]
    fn all_problems_are_reported_at_once() {
        let text = format!(
            "{BASE}
[[obstacles]]
type = \"circle\"
center = [5, 2]
radius = -1
[[obstacles]]
type = \"circle\"
center = [9, 9]
radius = 0.5
"
        )
        .replace("goal_tolerance = 0.1", "goal_tolerance = 0");
        let m = messages(&text);
        assert_eq!(m.len(), 3, "{m:#?}");
        assert!(
            m[0].starts_with(
                "dir/test-map.toml:10:10: field `obstacles[0].radius`: must be positive"
            ),
            "{}",
            m[0]
        );
        assert!(
            m[1].contains("field `goal_tolerance`: must be positive, got 0"),
            "{}",
            m[1]
        );
        assert!(
            m[2].contains("field `goal`: (9, 9) lies inside or on obstacles[1]"),
            "{}",
            m[2]
        );
    }

    #[test]
    fn moving_obstacles_load_as_offsets_from_where_they_are_drawn() {
        let text = format!(
            "speed = 2.0\n{BASE}
[[obstacles]]
type = \"circle\"
center = [5, 5]
radius = 1
velocity = [0.5, -1]
[[obstacles]]
type = \"rect\"
min = [2, 6]
max = [4, 8]
waypoints = [[1, 3, 7], [3, 5, 7]]
[[obstacles]]
type = \"circle\"
center = [8, 2]
radius = 0.5
"
        );
        let p = load(&text).unwrap().problem;
        let timing = p.timing.as_ref().unwrap();
        assert_eq!(timing.speed, 2.0);
        assert_eq!(timing.motions.len(), 2);
        assert!(p.has_motion());
        // The rect's reference point is its centre (3, 7): the offsets are 0 and (2, 0).
        assert_eq!(
            p.obstacle_at(1, 2.0),
            Obstacle::rect(DVec2::new(3.0, 6.0), DVec2::new(5.0, 8.0))
        );
        assert_eq!(
            p.obstacle_at(0, 2.0),
            Obstacle::circle(DVec2::new(6.0, 3.0), 1.0)
        );
        assert_eq!(p.obstacle_at(2, 7.0), p.obstacles[2]);
        let still = load(&format!("speed = 1\n{BASE}")).unwrap().problem;
        assert!(!still.has_motion() && still.timing.is_some());
    }

    #[test]
    fn bad_motion_is_named_with_its_line_and_field() {
        let disk = "[[obstacles]]\ntype = \"circle\"\ncenter = [5, 5]\nradius = 1";
        let moving = |motion: &str, top: &str| messages(&format!("{top}{BASE}{disk}\n{motion}\n"));
        let m = moving("velocity = [1, 0]", "");
        assert!(
            m[0].contains(
                ":10:12: field `obstacles[0].velocity`: a moving obstacle needs the \
                robot's top `speed`"
            ),
            "{m:?}"
        );
        let m = moving(
            "waypoints = [[0, 5, 5], [2, 6, 5], [2, 7, 5]]",
            "speed = 1\n",
        );
        assert!(
            m[0].contains("field `obstacles[0].waypoints[2][0]`: times must increase: 2 follows 2"),
            "{m:?}"
        );
        let m = moving("waypoints = [[-1, 5, 5]]", "speed = 1\n");
        assert!(
            m[0].contains("`obstacles[0].waypoints[0][0]`: time must be ≥ 0, got -1"),
            "{m:?}"
        );
        let m = moving("waypoints = [[0, nan, 5]]", "speed = 1\n");
        assert!(
            m[0].contains("`obstacles[0].waypoints[0][1]`: must be a finite number"),
            "{m:?}"
        );
        let m = moving("waypoints = [[0, 5]]", "speed = 1\n");
        assert!(
            m[0].contains("`obstacles[0].waypoints[0]`: must be [t, x, y], got 2"),
            "{m:?}"
        );
        let m = moving("velocity = [inf, 0]", "speed = 1\n");
        assert!(
            m[0].contains("`obstacles[0].velocity[0]`: must be a finite number"),
            "{m:?}"
        );
        let m = moving("velocity = [1, 0]\nwaypoints = [[0, 5, 5]]", "speed = 1\n");
        assert!(
            m[0].contains("give `velocity` or `waypoints`, not both"),
            "{m:?}"
        );
        // A car among moving obstacles is judged along its curves in time.
        let car = format!("speed = 1\nturning_radius = 1\n{BASE}{disk}\nvelocity = [1, 0]\n");
        assert_eq!(load(&car).unwrap().problem.turning_radius, Some(1.0));
        let m = moving("velocity = [1, 0]", "speed = 0\n");
        assert!(
            m[0].contains("field `speed`: must be positive, got 0"),
            "{m:?}"
        );
        // The start is checked where the obstacle is at t = 0.
        let m = moving("waypoints = [[0, 1, 1], [5, 5, 5]]", "speed = 1\n");
        assert!(
            m[0].contains("field `start`: (1, 1) lies inside or on obstacles[0] at t = 0"),
            "{m:?}"
        );
        let grid = messages(&format!(
            "speed = 1\n{BASE}[[obstacles]]\ntype = \"grid\"\ncells = [\"..\"]\nvelocity = [1, 0]\n"
        ));
        assert!(
            grid[0].contains("a grid obstacle has no `velocity`"),
            "{grid:?}"
        );
    }

    #[test]
    fn misplaced_and_missing_obstacle_keys() {
        let text = format!("{BASE}\n[[obstacles]]\ntype = \"rect\"\nmin = [1, 1]\nradius = 2\n");
        let m = messages(&text);
        assert!(
            m.iter()
                .any(|l| l
                    .contains("field `obstacles[0].radius`: a rect obstacle has no `radius`")),
            "{m:#?}"
        );
        assert!(
            m.iter()
                .any(|l| l.contains("field `obstacles[0].max`: a rect obstacle needs `max`")),
            "{m:#?}"
        );
    }

    #[test]
    fn start_outside_bounds() {
        let m = messages(&BASE.replace("start = [1.0, 1.0]", "start = [11, 1]"));
        assert_eq!(m.len(), 1);
        assert!(
            m[0].contains(":3:9: field `start`: (11, 1) lies outside the bounds"),
            "{}",
            m[0]
        );
    }
}
