//! The planner registry: every planner id the harness can run, its parameters and defaults.
//!
//! Design choice: the registry is the only place that names concrete planner types, and a new
//! planner is one line in [`PLANNERS`]. Each planner type is its own parameter set
//! ([`PlannerConfig`]), so defaults, checking, merging a file's values and recording the full set
//! all come from serde and the type's `Default`, never from a second hand-written list. The
//! parameters every planner shares (`simplify`, `simplify_attempts`) are handled here, so no
//! planner carries them: [`Built`] keeps the shortcutting apart from the planner, so the harness
//! times planning alone and a caller of [`Built`]'s own `plan` gets both. A program built on
//! the harness adds its own planners with [`register`] before the command line runs; they are
//! found after the built-in ones.

use std::path::PathBuf;
use std::sync::RwLock;

use dccppa::{Dccppa, DccppaCode, DccppaDubins};
use external::{External, ExternalParams};
use planner_core::shortcut::shortcut;
use planner_core::{
    ChaCha8Rng, Dubins, Outcome, PlanOptions, Planner, PlannerConfig, Problem, Route, Status,
    Straight,
};
use prm::{FmtStar, Prm, PrmCode, PrmStar, SteeredPrm};
use reference::{GridAstar, Visibility};
pub use results::{Kind, SteeringKind};
use rrt::{BitStar, InformedRrtStar, Rrt, RrtCode, RrtConnect, RrtSpaceTime, RrtStar, SteeredRrt};
use serde::Serialize;

/// One runnable planner.
#[derive(Clone, Copy)]
pub struct PlannerSpec {
    /// The id used in experiment files and outputs (`dccppa-code`, `rrt`, ...).
    pub id: &'static str,
    /// As coded, fair, standard or reference.
    pub kind: Kind,
    /// Point or Dubins.
    pub steering: SteeringKind,
    /// What it is, in one line.
    pub summary: &'static str,
    /// Parameters whose value is a list by nature (an external planner's `command`), which an
    /// experiment file never reads as a sweep over values.
    pub list_params: &'static [&'static str],
    defaults: fn() -> toml::Table,
    build: fn(&toml::Table, &BuildContext) -> Result<Built, ParamProblem>,
    supports: fn(&Problem) -> Result<(), &'static str>,
}

/// What a run tells a planner as it builds it, besides its parameters.
#[derive(Clone, Debug, Default)]
pub struct BuildContext {
    /// Where an external planner's commands append their stderr (a run's
    /// `DIR/external-<label>.log`); none: the harness's own stderr.
    pub log_file: Option<PathBuf>,
}

/// A planner ready to run, with the full parameter set it runs with. As a [`Planner`] it plans
/// and then, when asked to, shortcuts the solved path ([`simplify`]).
pub struct Built {
    /// The planner itself, without shortcutting.
    pub planner: Box<dyn Planner>,
    /// Every parameter, defaults included.
    pub params: toml::Table,
    /// Shortcut attempts after a solve (`simplify = true`), or `None`.
    pub simplify_attempts: Option<u64>,
    /// How this planner joins poses when its parameters say so (an external planner's
    /// `steering`), in place of its spec's.
    pub steering: Option<SteeringKind>,
}

impl Planner for Built {
    fn plan(&self, problem: &Problem, rng: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let mut outcome = self.planner.plan(problem, rng, options);
        simplify(problem, &mut outcome, rng, self.simplify_attempts);
        outcome
    }

    fn prepare(&self, problem: &Problem, options: &PlanOptions) {
        self.planner.prepare(problem, options);
    }
}

/// With `attempts`, shortcuts a solved outcome's path into [`Outcome::simplified`], continuing
/// the planner's generator so the result is reproduced from the trial's seed.
pub fn simplify(
    problem: &Problem,
    outcome: &mut Outcome,
    rng: &mut ChaCha8Rng,
    attempts: Option<u64>,
) {
    if let Some(attempts) = attempts.filter(|_| outcome.status == Status::Solved) {
        let route = Route {
            path: outcome.path.clone(),
            curves: outcome.curves.clone(),
        };
        outcome.simplified = Some(shortcut(&problem.world, &route, rng, attempts));
    }
}

/// Why a planner's parameters were refused.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamProblem {
    /// A key the planner does not have.
    Unknown {
        /// The key as written.
        param: String,
        /// The nearest valid name, if one is close.
        suggestion: Option<String>,
        /// Every valid name.
        known: Vec<String>,
    },
    /// A value of the wrong type or out of range.
    Invalid {
        /// The key.
        param: String,
        /// What is wrong.
        message: String,
    },
}

impl ParamProblem {
    /// The parameter concerned.
    pub fn param(&self) -> &str {
        match self {
            Self::Unknown { param, .. } | Self::Invalid { param, .. } => param,
        }
    }
}

impl std::fmt::Display for ParamProblem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Unknown {
                param,
                suggestion,
                known,
            } => {
                write!(f, "unknown parameter `{param}`")?;
                if let Some(s) = suggestion {
                    write!(f, "; did you mean `{s}`?")?;
                }
                write!(f, " (parameters: {})", known.join(", "))
            }
            Self::Invalid { param, message } => write!(f, "parameter `{param}`: {message}"),
        }
    }
}

const fn spec<P: PlannerConfig>(
    id: &'static str,
    kind: Kind,
    steering: SteeringKind,
    summary: &'static str,
) -> PlannerSpec {
    PlannerSpec::of::<P>(id, kind, steering, summary)
}

/// Every registered planner, in display order.
pub const PLANNERS: &[PlannerSpec] = &[
    spec::<DccppaCode>(
        "dccppa-code",
        Kind::AsCoded,
        SteeringKind::Point,
        "DCCPPA exactly as the paper's original code behaves (no collision checks)",
    ),
    spec::<RrtCode>(
        "rrt-code",
        Kind::AsCoded,
        SteeringKind::Point,
        "RRT exactly as the paper's original code behaves (1000 iterations, edges unchecked)",
    ),
    spec::<PrmCode>(
        "prm-code",
        Kind::AsCoded,
        SteeringKind::Point,
        "PRM exactly as the paper's original code behaves (200 samples, edges unchecked)",
    ),
    spec::<Dccppa>(
        "dccppa",
        Kind::Fair,
        SteeringKind::Point,
        "DCCPPA as the paper describes it, defects fixed: exact checks, directional search",
    ),
    spec::<Rrt>(
        "rrt",
        Kind::Fair,
        SteeringKind::Point,
        "standard RRT: exact edge checks, goal test, stops at the first solution",
    ),
    spec::<Prm>(
        "prm",
        Kind::Fair,
        SteeringKind::Point,
        "standard PRM: k nearest neighbours, exact edge checks, A* query",
    ),
    spec::<RrtConnect<Straight>>(
        "rrt-connect",
        Kind::Standard,
        SteeringKind::Point,
        "RRT-Connect: trees from start and goal grown toward each other, exact edge checks",
    ),
    spec::<RrtStar<Straight>>(
        "rrt-star",
        Kind::Standard,
        SteeringKind::Point,
        "RRT*: RRT that rewires its tree, improving the path until the iteration or time budget \
            ends",
    ),
    spec::<InformedRrtStar<Straight>>(
        "informed-rrt-star",
        Kind::Standard,
        SteeringKind::Point,
        "Informed RRT*: RRT* that, once it has a path, samples only the ellipse where a shorter \
            one can pass",
    ),
    spec::<BitStar>(
        "bit-star",
        Kind::Standard,
        SteeringKind::Point,
        "BIT*: batches of informed samples searched in order of the solutions their edges could \
            give, each edge checked only when it is the most promising",
    ),
    spec::<RrtSpaceTime>(
        "rrt-st",
        Kind::Standard,
        SteeringKind::Point,
        "RRT over space and time among moving obstacles: timed legs no faster than the \
            scenario's speed, waiting allowed",
    ),
    spec::<PrmStar>(
        "prm-star",
        Kind::Standard,
        SteeringKind::Point,
        "PRM*: neighbours growing as log n, the whole sample budget drawn, then the shortest \
            roadmap path",
    ),
    spec::<FmtStar>(
        "fmt-star",
        Kind::Standard,
        SteeringKind::Point,
        "FMT*: a tree marched over a batch of samples in order of cost, checking only each \
            point's cheapest connection",
    ),
    spec::<SteeredRrt<Dubins>>(
        "rrt-dubins",
        Kind::Standard,
        SteeringKind::Dubins,
        "RRT for a car that turns no tighter than the scenario's turning_radius (Dubins curves)",
    ),
    spec::<RrtConnect<Dubins>>(
        "rrt-connect-dubins",
        Kind::Standard,
        SteeringKind::Dubins,
        "RRT-Connect with Dubins curves of the scenario's turning_radius",
    ),
    spec::<RrtStar<Dubins>>(
        "rrt-star-dubins",
        Kind::Standard,
        SteeringKind::Dubins,
        "RRT* with Dubins curves of the scenario's turning_radius",
    ),
    spec::<InformedRrtStar<Dubins>>(
        "informed-rrt-star-dubins",
        Kind::Standard,
        SteeringKind::Dubins,
        "Informed RRT* with Dubins curves: the straight-line ellipse bounds a car's shorter paths",
    ),
    spec::<SteeredPrm<Dubins>>(
        "prm-dubins",
        Kind::Standard,
        SteeringKind::Dubins,
        "PRM with Dubins curves of the scenario's turning_radius, each edge checked in both \
            directions",
    ),
    spec::<DccppaDubins>(
        "dccppa-dubins",
        Kind::Fair,
        SteeringKind::Dubins,
        "DCCPPA whose local steps and jumps are Dubins curves of the scenario's turning_radius",
    ),
    spec::<GridAstar>(
        "grid-astar",
        Kind::Reference,
        SteeringKind::Point,
        "octile A* on a grid map without corner cutting: the Moving AI optimum (an oracle)",
    ),
    spec::<Visibility>(
        "visibility",
        Kind::Reference,
        SteeringKind::Point,
        "the exact Euclidean shortest path of a point robot, for every obstacle kind (an oracle)",
    ),
];

/// The planner that asks a command over a pipe ([`external`]). It is not in [`PLANNERS`], whose
/// planners all run with their defaults, because it needs a `command`; [`find`] and [`all`]
/// know it.
pub const EXTERNAL: PlannerSpec = PlannerSpec {
    id: "external",
    kind: Kind::Standard,
    steering: SteeringKind::Point,
    summary: "a planner in any language: a command that answers JSON requests over a pipe \
        (docs/external-planners.md)",
    list_params: &["command"],
    defaults: external_defaults,
    build: build_external,
    supports: |_| Ok(()),
};

/// Planners a program built on the harness adds to [`PLANNERS`] ([`register`]), leaked so every
/// lookup can hand out `&'static` specs like the built-in ones.
static REGISTERED: RwLock<Vec<&'static PlannerSpec>> = RwLock::new(Vec::new());

/// Why a planner could not be registered: its id is taken.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DuplicateId(pub String);

impl std::fmt::Display for DuplicateId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "a planner with id `{}` is already registered", self.0)
    }
}

impl std::error::Error for DuplicateId {}

/// Adds `spec` to the planners every command knows (`run`, `replay`, `planners`, experiment
/// files): the way in for a user's own planner. Call it before the command line runs.
pub fn register(spec: PlannerSpec) -> Result<(), DuplicateId> {
    let mut registered = REGISTERED.write().unwrap_or_else(|e| e.into_inner());
    if find_in(&registered, spec.id).is_some() {
        return Err(DuplicateId(spec.id.to_string()));
    }
    registered.push(Box::leak(Box::new(spec)));
    Ok(())
}

fn find_in(registered: &[&'static PlannerSpec], id: &str) -> Option<&'static PlannerSpec> {
    PLANNERS
        .iter()
        .chain([&EXTERNAL])
        .find(|p| p.id == id)
        .or_else(|| registered.iter().copied().find(|p| p.id == id))
}

/// Every planner: the built-in ones, `external`, then the registered ones in registration order.
pub fn all() -> Vec<&'static PlannerSpec> {
    let registered = REGISTERED.read().unwrap_or_else(|e| e.into_inner());
    PLANNERS
        .iter()
        .chain([&EXTERNAL])
        .chain(registered.iter().copied())
        .collect()
}

/// The planner with this id, built in or registered.
pub fn find(id: &str) -> Option<&'static PlannerSpec> {
    find_in(&REGISTERED.read().unwrap_or_else(|e| e.into_inner()), id)
}

/// The known ids, comma-separated, for error messages.
pub fn known_ids() -> String {
    all().iter().map(|p| p.id).collect::<Vec<_>>().join(", ")
}

impl PlannerSpec {
    /// The spec of planner type `P`, whose value is its parameters (`Default` their defaults,
    /// serde their names): what [`register`] takes for a user's own planner.
    pub const fn of<P: PlannerConfig>(
        id: &'static str,
        kind: Kind,
        steering: SteeringKind,
        summary: &'static str,
    ) -> Self {
        Self {
            id,
            kind,
            steering,
            summary,
            list_params: &[],
            defaults: with_shared_defaults::<P>,
            build: |params, _| build_as::<P>(params),
            supports: P::supports,
        }
    }

    /// Every parameter with its default value.
    pub fn defaults(&self) -> toml::Table {
        (self.defaults)()
    }

    /// Whether the planner can run on `problem`, or what the problem lacks.
    pub fn supports(&self, problem: &Problem) -> Result<(), &'static str> {
        (self.supports)(problem)
    }

    /// The planner with `params` (a subset of its parameters) over its defaults.
    pub fn build(&self, params: &toml::Table) -> Result<Built, ParamProblem> {
        self.build_in(params, &BuildContext::default())
    }

    /// [`Self::build`] for a run that says where the planner's logs go.
    pub fn build_in(
        &self,
        params: &toml::Table,
        context: &BuildContext,
    ) -> Result<Built, ParamProblem> {
        (self.build)(params, context)
    }
}

/// A planner parameter that is only the fallback for the experiment's `time_limit_ms` (an
/// external planner's, sent in each request when the experiment sets none): where the
/// experiment sets a limit, the planner is given it and records it in its place.
pub const EXPERIMENT_TIME_LIMIT: &str = "time_limit_ms";

/// The parameters every planner has, handled here rather than by each planner: shortcutting the
/// found path ([`planner_core::shortcut`]) with `simplify_attempts` random attempts.
const SIMPLIFY: &str = "simplify";
const SIMPLIFY_ATTEMPTS: &str = "simplify_attempts";
/// Replanning among moving obstacles every so many units of time
/// ([`planner_core::Replanning`]); off, and not recorded, unless given.
const REPLAN_EVERY: &str = "replan_every";
/// The most rounds a replanning planner plans before it gives up with `budget`.
const REPLAN_ROUNDS: u32 = 1000;
const DEFAULT_SIMPLIFY_ATTEMPTS: i64 = 200;

fn with_shared_defaults<P: Default + Serialize>() -> toml::Table {
    let mut table = own_defaults::<P>();
    table.extend(shared_defaults());
    table
}

fn shared_defaults() -> toml::Table {
    toml::Table::from_iter([
        (SIMPLIFY.to_string(), toml::Value::Boolean(false)),
        (
            SIMPLIFY_ATTEMPTS.to_string(),
            toml::Value::Integer(DEFAULT_SIMPLIFY_ATTEMPTS),
        ),
    ])
}

fn own_defaults<P: Default + Serialize>() -> toml::Table {
    toml::Table::try_from(P::default()).expect("planner parameters serialize to a TOML table")
}

/// The `simplify` parameters from `params`, checked: `Some(attempts)` when asked for.
fn simplify_of(params: &toml::Table) -> Result<Option<u64>, ParamProblem> {
    let invalid = |param: &str, message: &str| ParamProblem::Invalid {
        param: param.to_string(),
        message: message.to_string(),
    };
    let on = match params.get(SIMPLIFY) {
        None => false,
        Some(toml::Value::Boolean(b)) => *b,
        Some(_) => return Err(invalid(SIMPLIFY, "must be true or false")),
    };
    let attempts = match params.get(SIMPLIFY_ATTEMPTS) {
        None => DEFAULT_SIMPLIFY_ATTEMPTS as u64,
        Some(toml::Value::Integer(n)) if *n >= 1 => *n as u64,
        Some(_) => {
            return Err(invalid(
                SIMPLIFY_ATTEMPTS,
                "must be a whole number of at least 1",
            ));
        }
    };
    Ok(on.then_some(attempts))
}

/// `replan_every` from `params`, checked: a positive number of time units when given.
fn replan_of(params: &toml::Table) -> Result<Option<f64>, ParamProblem> {
    let every = match params.get(REPLAN_EVERY) {
        None => return Ok(None),
        Some(toml::Value::Float(x)) => *x,
        Some(toml::Value::Integer(n)) => *n as f64,
        Some(_) => f64::NAN,
    };
    if every.is_finite() && every > 0.0 {
        Ok(Some(every))
    } else {
        Err(ParamProblem::Invalid {
            param: REPLAN_EVERY.to_string(),
            message: "must be a positive number of time units".to_string(),
        })
    }
}

fn build_as<P: PlannerConfig>(params: &toml::Table) -> Result<Built, ParamProblem> {
    with_shared(params, |own| {
        let (planner, params) = checked::<P>(own, P::check)?;
        Ok(Built {
            planner: Box::new(planner),
            params,
            simplify_attempts: None,
            steering: None,
        })
    })
}

fn external_defaults() -> toml::Table {
    with_shared_defaults::<ExternalParams>()
}

/// The external planner of `params`, its commands' stderr going where `context` says.
fn build_external(params: &toml::Table, context: &BuildContext) -> Result<Built, ParamProblem> {
    with_shared(params, |own| {
        let (external, params) = checked::<ExternalParams>(own, ExternalParams::check)?;
        let steering = match external.steering {
            external::Steering::Point => SteeringKind::Point,
            external::Steering::Dubins => SteeringKind::Dubins,
        };
        let planner = External::new(external, context.log_file.clone()).map_err(|e| {
            ParamProblem::Invalid {
                param: e.param.to_string(),
                message: e.message,
            }
        })?;
        Ok(Built {
            planner: Box::new(planner),
            params,
            simplify_attempts: None,
            steering: Some(steering),
        })
    })
}

/// Builds with the planner's own parameters by `build_own` and adds the shared ones: the
/// `simplify` keys, checked here and recorded with their defaults.
fn with_shared(
    params: &toml::Table,
    build_own: impl FnOnce(&toml::Table) -> Result<Built, ParamProblem>,
) -> Result<Built, ParamProblem> {
    let simplify = simplify_of(params)?;
    let replan = replan_of(params)?;
    let mut shared = shared_defaults();
    for key in [SIMPLIFY, SIMPLIFY_ATTEMPTS, REPLAN_EVERY] {
        if let Some(value) = params.get(key) {
            shared.insert(key.into(), value.clone());
        }
    }
    let own: toml::Table = params
        .iter()
        .filter(|(k, _)| ![SIMPLIFY, SIMPLIFY_ATTEMPTS, REPLAN_EVERY].contains(&k.as_str()))
        .map(|(k, v)| (k.clone(), v.clone()))
        .collect();
    let mut built = build_own(&own)?;
    built.params.extend(shared);
    built.simplify_attempts = simplify;
    if let Some(every) = replan {
        built.planner = Box::new(planner_core::Replanning {
            inner: built.planner,
            every,
            max_rounds: REPLAN_ROUNDS,
        });
    }
    Ok(built)
}

/// Parameters of type `P` from `params` over `P`'s defaults, checked by `check`, with the full
/// set as recorded; an unknown or ill-typed key is named.
fn checked<P: Default + Serialize + serde::de::DeserializeOwned>(
    params: &toml::Table,
    check: impl FnOnce(&P) -> Result<(), planner_core::ParamError>,
) -> Result<(P, toml::Table), ParamProblem> {
    let defaults = own_defaults::<P>();
    let mut known: Vec<String> = defaults.keys().cloned().collect();
    known.extend([
        SIMPLIFY.to_string(),
        SIMPLIFY_ATTEMPTS.to_string(),
        REPLAN_EVERY.to_string(),
    ]);
    known.sort();
    for key in params.keys() {
        if !defaults.contains_key(key) {
            return Err(ParamProblem::Unknown {
                param: key.clone(),
                suggestion: nearest_name(key, &known),
                known,
            });
        }
    }
    // Each value alone over the defaults, so a type error names its own parameter.
    for (key, value) in params {
        let mut single = defaults.clone();
        single.insert(key.clone(), value.clone());
        if let Err(e) = single.try_into::<P>() {
            return Err(ParamProblem::Invalid {
                param: key.clone(),
                message: e.message().trim_end().to_string(),
            });
        }
    }
    let mut merged = defaults;
    merged.extend(params.iter().map(|(k, v)| (k.clone(), v.clone())));
    let planner: P = merged
        .try_into()
        .map_err(|e: toml::de::Error| ParamProblem::Invalid {
            param: String::new(),
            message: e.message().to_string(),
        })?;
    check(&planner).map_err(|e| ParamProblem::Invalid {
        param: e.param.to_string(),
        message: e.message,
    })?;
    let params =
        toml::Table::try_from(&planner).expect("planner parameters serialize to a TOML table");
    Ok((planner, params))
}

/// The known name closest to `name` by edit distance, if it is within a third of its length.
fn nearest_name(name: &str, known: &[String]) -> Option<String> {
    known
        .iter()
        .map(|k| (edit_distance(name, k), k))
        .min()
        .filter(|(d, _)| *d <= name.chars().count().div_ceil(3).max(1))
        .map(|(_, k)| k.clone())
}

/// Levenshtein distance over characters.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = (above + 1)
                .min(row[j] + 1)
                .min(diagonal + usize::from(ca != cb));
            diagonal = above;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(text: &str) -> toml::Table {
        toml::from_str(text).unwrap()
    }

    #[test]
    fn ids_are_unique_and_every_default_set_builds() {
        for (i, p) in PLANNERS.iter().enumerate() {
            assert!(
                PLANNERS[..i].iter().all(|q| q.id != p.id),
                "duplicate {}",
                p.id
            );
            let built = p
                .build(&toml::Table::new())
                .unwrap_or_else(|e| panic!("{}: {e}", p.id));
            assert_eq!(built.params, p.defaults());
        }
    }

    /// A planner's recorded steering is what it needs: a Dubins planner refuses a problem
    /// without a turning radius and headings, a point planner takes it. The map is one free
    /// grid, so the grid oracle takes it too.
    #[test]
    fn steering_matches_what_each_planner_needs() {
        let free = vec![false; 100];
        let grid = geometry::Grid::new(planner_core::DVec2::ZERO, 1.0, 10, 10, free).unwrap();
        let spec = scenario::Problem {
            bounds: planner_core::Aabb::new(
                planner_core::DVec2::ZERO,
                planner_core::DVec2::splat(10.0),
            ),
            obstacles: vec![planner_core::Obstacle::Grid(grid)],
            start: planner_core::Pose::point(planner_core::DVec2::splat(1.0)),
            goal: planner_core::Pose::point(planner_core::DVec2::splat(9.0)),
            goal_tolerance: 0.1,
            turning_radius: None,
            timing: Some(scenario::Timing {
                speed: 1.0,
                motions: Vec::new(),
            }),
        };
        let problem = Problem::new(&spec);
        for p in PLANNERS {
            let needs_a_car = p.supports(&problem).is_err();
            assert_eq!(needs_a_car, p.steering == SteeringKind::Dubins, "{}", p.id);
        }
    }

    #[test]
    fn values_override_defaults_and_are_recorded() {
        let rrt = find("rrt").unwrap();
        let built = rrt.build(&table("step = 5.0\ngoal_bias = 0.05")).unwrap();
        assert_eq!(built.params["step"].as_float(), Some(5.0));
        assert_eq!(built.params["goal_bias"].as_float(), Some(0.05));
        assert_eq!(
            built.params["max_iterations"],
            rrt.defaults()["max_iterations"]
        );
    }

    #[test]
    fn unknown_parameter_suggests_the_nearest_name() {
        let e = find("rrt")
            .unwrap()
            .build(&table("stpe = 1.0"))
            .err()
            .unwrap();
        assert_eq!(
            e.to_string(),
            "unknown parameter `stpe`; did you mean `step`? (parameters: goal_bias, \
                max_iterations, replan_every, simplify, simplify_attempts, step)"
        );
        let e = find("rrt")
            .unwrap()
            .build(&table("colour = 1"))
            .err()
            .unwrap();
        assert!(
            matches!(
                e,
                ParamProblem::Unknown {
                    suggestion: None,
                    ..
                }
            ),
            "{e}"
        );
    }

    #[test]
    fn wrong_type_and_out_of_range_name_the_parameter() {
        let e = find("prm")
            .unwrap()
            .build(&table("neighbors = \"ten\""))
            .err()
            .unwrap();
        assert_eq!(e.param(), "neighbors");
        let e = find("dccppa")
            .unwrap()
            .build(&table("step = -0.1"))
            .err()
            .unwrap();
        assert_eq!(
            e.to_string(),
            "parameter `step`: must be a positive number, got -0.1"
        );
    }

    #[test]
    fn edit_distances() {
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("step", "step"), 0);
    }

    #[test]
    fn registered_planners_are_found_after_the_built_in_ones_and_ids_stay_unique() {
        let own = PlannerSpec::of::<Rrt>("test-own-rrt", Kind::Standard, SteeringKind::Point, "");
        register(own).unwrap();
        assert_eq!(find("test-own-rrt").map(|p| p.id), Some("test-own-rrt"));
        assert_eq!(all().last().map(|p| p.id), Some("test-own-rrt"));
        assert!(known_ids().ends_with("test-own-rrt"));
        let clash = PlannerSpec::of::<Rrt>("rrt", Kind::Standard, SteeringKind::Point, "");
        assert_eq!(register(clash), Err(DuplicateId("rrt".to_string())));
        let again = PlannerSpec::of::<Rrt>("test-own-rrt", Kind::Standard, SteeringKind::Point, "");
        assert!(register(again).is_err());
        // The built-in planner keeps its id: `find` never returns a registered one in its place.
        assert_eq!(find("rrt").map(|p| p.kind), Some(Kind::Fair));
    }
}
