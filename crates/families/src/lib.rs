//! Map families: seeded generators of scenario files (forests of disks, walls with passages, a
//! bug trap, perfect mazes, rooms joined by doors, and disks that move: crossing the robot's
//! line or drifting), for sweeps over density, gap width and the
//! like, and for `harness gen`.
//!
//! Design choices:
//! - A family is data: its name, its options (each a number with a default, a range and a line of
//!   help) and a layout function from options and a generator to a problem. The command line and
//!   experiment files build their option parsing from that table, so they never disagree.
//! - The output is the scenario file's text, and what a run uses is that text parsed back: every
//!   coordinate is rounded to [`DIGITS`] decimals before any check, so what was checked is what
//!   was written, byte for byte the same for the same options and seed.
//! - A generated map must be solvable: the exact shortest path (`visibility`) must join start and
//!   goal. When it does not, the next derived seed is tried, and the file says which one won.

mod layouts;
mod moving;

use std::collections::BTreeMap;
use std::fmt::Write;

use geometry::seed::{trial_rng, trial_seed};
use geometry::{Aabb, ChaCha8Rng, DVec2, Obstacle};
use reference::visibility::{RoadmapCache, optimal_length};
use scenario::{Scenario, SourceFile};

/// Decimals every generated coordinate is rounded to.
pub const DIGITS: i32 = 4;

/// Seeds tried (the given one, then derived ones) before a family gives up.
pub const ATTEMPTS: u64 = 32;

/// One option of a family.
#[derive(Clone, Copy, Debug)]
pub struct Param {
    /// Its name in experiment files; the command line writes it with `-` for `_`.
    pub name: &'static str,
    /// Its value when not given.
    pub default: f64,
    /// The smallest value allowed.
    pub min: f64,
    /// The largest value allowed.
    pub max: f64,
    /// Whether it counts something (a whole number).
    pub whole: bool,
    /// One line for `--help` and the docs.
    pub help: &'static str,
}

/// A map family.
#[derive(Clone, Copy, Debug)]
pub struct Family {
    /// Its name: `forest`, `passage`, `bugtrap`, `maze`, `rooms`, `crossing`, `traffic`.
    pub name: &'static str,
    /// One sentence on what it draws.
    pub about: &'static str,
    /// Its options, the map size and goal tolerance included.
    pub params: &'static [Param],
    layout: fn(&Options, &mut ChaCha8Rng) -> Result<Layout, String>,
}

/// A family's options, every one of them set (given values over defaults).
#[derive(Clone, Debug, PartialEq)]
pub struct Options(BTreeMap<&'static str, f64>);

impl Options {
    /// The value of option `name` (one of the family's).
    pub fn get(&self, name: &str) -> f64 {
        self.0[name]
    }

    /// The value of a whole-number option.
    pub fn count(&self, name: &str) -> usize {
        self.get(name) as usize
    }
}

/// What a layout function draws: the problem without its name.
#[derive(Clone, Debug)]
struct Layout {
    bounds: Aabb,
    start: DVec2,
    goal: DVec2,
    obstacles: Vec<Obstacle>,
    /// The robot's top speed, for a family whose obstacles move.
    speed: Option<f64>,
    /// The moving obstacles' velocities, by index into `obstacles`.
    motions: Vec<(usize, DVec2)>,
}

/// Why a map could not be generated.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum GenError {
    /// No family of that name.
    #[error("unknown map family {0:?}; known families: {known}", known = names())]
    UnknownFamily(String),
    /// An option the family does not have.
    #[error("{family} has no option {option:?}; its options: {known}")]
    UnknownOption {
        /// The family.
        family: &'static str,
        /// The option as given.
        option: String,
        /// The family's options.
        known: String,
    },
    /// An option's value outside its range or not whole.
    #[error("{family} option {option}: {message}")]
    BadValue {
        /// The family.
        family: &'static str,
        /// The option.
        option: &'static str,
        /// What is wrong with it.
        message: String,
    },
    /// The options cannot give a map (a density the disks cannot reach, say).
    #[error("{family}: {message}")]
    Impossible {
        /// The family.
        family: &'static str,
        /// Why not.
        message: String,
    },
    /// The generated file does not load (a name unfit for file names, say).
    #[error("{family}: {message}")]
    Invalid {
        /// The family.
        family: &'static str,
        /// The loader's message.
        message: String,
    },
    /// No seed tried gave a map whose start and goal are joined.
    #[error("{family}: no path joins start and goal on any of {ATTEMPTS} seeds from {seed}")]
    Unsolvable {
        /// The family.
        family: &'static str,
        /// The seed given.
        seed: u64,
    },
}

/// Every family, in the order the docs list them.
pub const FAMILIES: [Family; 7] = [
    layouts::FOREST,
    layouts::PASSAGE,
    layouts::BUGTRAP,
    layouts::MAZE,
    layouts::ROOMS,
    moving::CROSSING,
    moving::TRAFFIC,
];

/// The family named `name`.
pub fn find(name: &str) -> Result<&'static Family, GenError> {
    FAMILIES
        .iter()
        .find(|f| f.name == name)
        .ok_or_else(|| GenError::UnknownFamily(name.to_string()))
}

fn names() -> String {
    FAMILIES.map(|f| f.name).join(", ")
}

impl Family {
    /// The family's options from `given` (name, value) pairs over the defaults, each checked.
    pub fn options(&self, given: &[(String, f64)]) -> Result<Options, GenError> {
        let mut values: BTreeMap<&'static str, f64> =
            self.params.iter().map(|p| (p.name, p.default)).collect();
        for (name, value) in given {
            let param = self.param(name)?;
            check_value(self.name, param, *value)?;
            values.insert(param.name, *value);
        }
        Ok(Options(values))
    }

    /// The option named `name` (with `_` or `-` between words).
    pub fn param(&self, name: &str) -> Result<&'static Param, GenError> {
        let wanted = name.replace('-', "_");
        self.params
            .iter()
            .find(|p| p.name == wanted)
            .ok_or_else(|| GenError::UnknownOption {
                family: self.name,
                option: name.to_string(),
                known: self
                    .params
                    .iter()
                    .map(|p| p.name)
                    .collect::<Vec<_>>()
                    .join(", "),
            })
    }

    /// Generates the map of `options` and `seed` as scenario text named `name`; the first of
    /// [`ATTEMPTS`] seeds (`seed`, then `trial_seed(seed, k)`) whose map is solvable wins.
    pub fn generate(
        &self,
        options: &Options,
        seed: u64,
        name: &str,
    ) -> Result<Generated, GenError> {
        for attempt in 0..ATTEMPTS {
            let used = if attempt == 0 {
                seed
            } else {
                trial_seed(seed, attempt)
            };
            let layout = (self.layout)(options, &mut trial_rng(used)).map_err(|message| {
                GenError::Impossible {
                    family: self.name,
                    message,
                }
            })?;
            let text = self.render(options, seed, used, name, &layout);
            let source = SourceFile::new(format!("{name}.toml"), text.clone());
            // Only a name unfit for file names fails here; anything else is a generator's bug,
            // reported the same way rather than as a panic.
            let scenario = Scenario::from_source(&source).map_err(|e| GenError::Invalid {
                family: self.name,
                message: e.to_string(),
            })?;
            let p = planner_core::Problem::new(&scenario.problem);
            let optimum = optimal_length(
                &RoadmapCache::default(),
                &p.world,
                p.start.position,
                p.goal.position,
                p.goal_tolerance,
            );
            if let Some(optimal_length) = optimum {
                return Ok(Generated {
                    text,
                    scenario,
                    seed: used,
                    optimal_length,
                });
            }
        }
        Err(GenError::Unsolvable {
            family: self.name,
            seed,
        })
    }

    /// The command line that regenerates a map: every option, given or not, and the seed.
    pub fn command(&self, options: &Options, seed: u64) -> String {
        let mut line = format!("harness gen {}", self.name);
        for p in self.params {
            write!(
                line,
                " --{} {}",
                p.name.replace('_', "-"),
                options.get(p.name)
            )
            .unwrap();
        }
        write!(line, " --seed {seed}").unwrap();
        line
    }

    fn render(&self, options: &Options, seed: u64, used: u64, name: &str, map: &Layout) -> String {
        let mut out = String::new();
        writeln!(out, "# Generated by `{}`.", self.command(options, seed)).unwrap();
        if used != seed {
            writeln!(
                out,
                "# Seed {seed} gave no path; this is derived seed {used}."
            )
            .unwrap();
        }
        writeln!(out, "name = {name:?}").unwrap();
        writeln!(out, "description = \"{}: {}\"", self.name, self.about).unwrap();
        if let Some(speed) = map.speed {
            writeln!(out, "speed = {speed:?}").unwrap();
        }
        let (lo, hi) = (map.bounds.min, map.bounds.max);
        writeln!(
            out,
            "bounds = {{ min = {}, max = {} }}",
            point(lo),
            point(hi)
        )
        .unwrap();
        writeln!(out, "start = {}", point(map.start)).unwrap();
        writeln!(out, "goal = {}", point(map.goal)).unwrap();
        writeln!(out, "goal_tolerance = {:?}", options.get("goal_tolerance")).unwrap();
        for (i, obstacle) in map.obstacles.iter().enumerate() {
            out.push_str("\n[[obstacles]]\n");
            match obstacle {
                Obstacle::Circle(c) => {
                    writeln!(out, "type = \"circle\"\ncenter = {}", point(c.center)).unwrap();
                    writeln!(out, "radius = {:?}", c.radius).unwrap();
                }
                Obstacle::Rect(r) => {
                    writeln!(out, "type = \"rect\"\nmin = {}", point(r.min)).unwrap();
                    writeln!(out, "max = {}", point(r.max)).unwrap();
                }
                Obstacle::Polygon(p) => {
                    let points: Vec<String> = p.points().iter().map(|&q| point(q)).collect();
                    writeln!(out, "type = \"polygon\"\npoints = [{}]", points.join(", ")).unwrap();
                }
                Obstacle::Grid(_) => unreachable!("no family draws grids"),
            }
            if let Some((_, v)) = map.motions.iter().find(|(j, _)| *j == i) {
                writeln!(out, "velocity = {}", point(*v)).unwrap();
            }
        }
        out
    }
}

/// A generated map.
#[derive(Clone, Debug)]
pub struct Generated {
    /// The scenario file's text.
    pub text: String,
    /// That text, loaded.
    pub scenario: Scenario,
    /// The seed whose map this is (the one given, or a derived one when that gave no path).
    pub seed: u64,
    /// The length of the point robot's shortest path to the goal region.
    pub optimal_length: f64,
}

fn check_value(family: &'static str, param: &'static Param, value: f64) -> Result<(), GenError> {
    let bad = |message: String| GenError::BadValue {
        family,
        option: param.name,
        message,
    };
    if !value.is_finite() || value < param.min || value > param.max {
        return Err(bad(format!(
            "must be in [{}, {}], got {value}",
            param.min, param.max
        )));
    }
    if param.whole && value.fract() != 0.0 {
        return Err(bad(format!("must be a whole number, got {value}")));
    }
    Ok(())
}

/// `x` rounded to [`DIGITS`] decimals.
fn round(x: f64) -> f64 {
    let scale = 10f64.powi(DIGITS);
    (x * scale).round() / scale
}

/// `p` with both coordinates rounded.
fn rounded(p: DVec2) -> DVec2 {
    DVec2::new(round(p.x), round(p.y))
}

fn point(p: DVec2) -> String {
    format!("[{:?}, {:?}]", p.x, p.y)
}
