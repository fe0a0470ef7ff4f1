//! The peers' figures on our maps (OMPL, Rust crates), quoted from `docs/peers.md` as data, so a
//! report can set them beside ours.
//!
//! Design choice: a figure names the scenario and the planner id of ours it is comparable with,
//! and a test on that planner's parameters where only some settings compare (OMPL's RRT* to its
//! first solution is our `rrt-star` with `stop_at_first = true`). A report prints a figure only
//! where an experiment ran that planner on that scenario. These are the only typed numbers
//! besides the paper's Table III; each carries the conditions it was measured under.

/// How the OMPL figures were measured (`docs/peers.md`), for the report to state once.
pub const OMPL_CONDITIONS: &str = "OMPL 1.5.2 (C++, g++ -O2), point robot or Dubins car with \
     ρ = 1, motions checked every 0.5 units, range 5, goal bias 0.05, exact goal, 100 seeded runs \
     to the first solution, each in a fresh process; the Rust crates on the same map, release \
     builds, medians of 200 seeds";

/// One peer's figure.
#[derive(Clone, Copy, Debug)]
pub struct PeerFigure {
    /// Our scenario the figure was measured on.
    pub scenario: &'static str,
    /// Our planner id it compares with.
    pub planner: &'static str,
    /// Whether our planner's parameters are the comparable setting.
    pub applies: fn(&toml::Table) -> bool,
    /// Who measured what: implementation and planner.
    pub peer: &'static str,
    /// Median time to the solution, milliseconds.
    pub time_ms: Option<f64>,
    /// Median vertices of the planner's graph.
    pub vertices: Option<f64>,
    /// Length of the raw path.
    pub path_length: Option<f64>,
    /// Length after the peer's own path simplification.
    pub path_length_simplified: Option<f64>,
    /// What else a reader must know about the path figures.
    pub note: &'static str,
    /// What else a reader must know about the time.
    pub time_note: &'static str,
}

fn any(_: &toml::Table) -> bool {
    true
}

fn first_solution(params: &toml::Table) -> bool {
    params.get("stop_at_first").and_then(toml::Value::as_bool) == Some(true)
}

fn anytime(params: &toml::Table) -> bool {
    !first_solution(params)
}

const fn figure(scenario: &'static str, planner: &'static str, peer: &'static str) -> PeerFigure {
    PeerFigure {
        scenario,
        planner,
        applies: any,
        peer,
        time_ms: None,
        vertices: None,
        path_length: None,
        path_length_simplified: None,
        note: "",
        time_note: "",
    }
}

/// Every figure, in `docs/peers.md`'s order.
pub const PEERS: &[PeerFigure] = &[
    PeerFigure {
        time_ms: Some(0.043),
        vertices: Some(46.0),
        path_length: Some(157.4),
        path_length_simplified: Some(132.7),
        time_note: "quartiles 0.036 / 0.054 ms",
        ..figure("forest-12", "rrt-connect", "OMPL RRTConnect")
    },
    PeerFigure {
        time_ms: Some(0.22),
        vertices: Some(165.0),
        path_length: Some(163.0),
        path_length_simplified: Some(134.7),
        time_note: "quartiles 0.17 / 0.30 ms",
        ..figure("forest-12", "rrt", "OMPL RRT")
    },
    PeerFigure {
        applies: first_solution,
        time_ms: Some(1.9),
        vertices: Some(165.0),
        path_length: Some(153.6),
        time_note: "about 1.9 ms",
        ..figure("forest-12", "rrt-star", "OMPL RRT* (first solution)")
    },
    PeerFigure {
        applies: anytime,
        path_length: Some(130.9),
        note: "after a 1 s budget",
        ..figure("forest-12", "rrt-star", "OMPL RRT* (1 s)")
    },
    PeerFigure {
        time_ms: Some(2.5),
        vertices: Some(303.0),
        path_length: Some(134.6),
        note: "grows its roadmap in a thread, not reproducible per seed",
        time_note: "quartiles 2.1 / 6.6 ms",
        ..figure("forest-12", "prm", "OMPL PRM")
    },
    PeerFigure {
        time_ms: Some(0.10),
        time_note: "edges checked at points every 0.5",
        ..figure("forest-12", "rrt", "oxmpl 0.8.1 RRT")
    },
    PeerFigure {
        time_ms: Some(0.021),
        time_note: "edges checked at points every 0.5",
        ..figure("forest-12", "rrt-connect", "oxmpl 0.8.1 RRTConnect")
    },
    PeerFigure {
        applies: first_solution,
        time_ms: Some(0.16),
        time_note: "edges checked at points every 0.5",
        ..figure("forest-12", "rrt-star", "oxmpl 0.8.1 RRT*")
    },
    PeerFigure {
        time_ms: Some(0.115),
        time_note: "wall-clock budget tuned per seed",
        ..figure("forest-12", "prm", "oxmpl 0.8.1 PRM")
    },
    PeerFigure {
        applies: first_solution,
        time_ms: Some(0.08),
        time_note: "exact checks, f32",
        ..figure("forest-12", "rrt-star", "cu-rrt-star 1.3.1 RRT*")
    },
    PeerFigure {
        time_ms: Some(1.26),
        vertices: Some(120.0),
        ..figure(
            "forest-12-dubins",
            "rrt-connect-dubins",
            "OMPL RRTConnect, Dubins",
        )
    },
    PeerFigure {
        time_ms: Some(19.3),
        vertices: Some(1272.0),
        note: "aborts on an internal assertion in 14 % of runs",
        time_note: "runs that abort left out",
        ..figure("forest-12-dubins", "rrt-dubins", "OMPL RRT, Dubins")
    },
    PeerFigure {
        time_ms: Some(3.36),
        vertices: Some(37.0),
        ..figure("forest-12-dubins", "prm-dubins", "OMPL PRM, Dubins")
    },
    PeerFigure {
        note: "aborts on an internal assertion in 15 % of runs; no exact solution within 1 s",
        ..figure("forest-12-dubins", "rrt-star-dubins", "OMPL RRT*, Dubins")
    },
];

/// The figures comparable with planner `id`, run with `params`, on scenario `scenario`.
pub fn figures_for<'a>(
    scenario: &'a str,
    id: &'a str,
    params: &'a toml::Table,
) -> impl Iterator<Item = &'static PeerFigure> + 'a {
    PEERS
        .iter()
        .filter(move |f| f.scenario == scenario && f.planner == id && (f.applies)(params))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rrt_star_figures_follow_its_stopping_rule() {
        let first: toml::Table = toml::from_str("stop_at_first = true").unwrap();
        let anytime: toml::Table = toml::from_str("stop_at_first = false").unwrap();
        let peers = |p| {
            figures_for("forest-12", "rrt-star", p)
                .map(|f| f.peer)
                .collect::<Vec<_>>()
        };
        assert_eq!(
            peers(&first),
            [
                "OMPL RRT* (first solution)",
                "oxmpl 0.8.1 RRT*",
                "cu-rrt-star 1.3.1 RRT*"
            ]
        );
        assert_eq!(peers(&anytime), ["OMPL RRT* (1 s)"]);
        assert_eq!(
            figures_for("forest-12-dubins", "rrt-star", &first).count(),
            0
        );
    }
}
