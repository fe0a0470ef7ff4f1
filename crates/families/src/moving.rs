//! The moving families: disks that cross the robot's line (`crossing`) and a forest of drifting
//! disks (`traffic`), each written with the robot's top speed and every disk's velocity.

use std::f64::consts::TAU;

use geometry::sampling::uniform;
use geometry::{ChaCha8Rng, DVec2, Obstacle};

use crate::layouts::{TOLERANCE, bounds, count, ends, param};
use crate::{Family, Layout, Options, round, rounded};

const SIDE: f64 = 1e4;

const ROBOT_SPEED: crate::Param = param(
    "speed",
    1.0,
    1e-3,
    1e3,
    "the robot's top speed (world units per unit of time)",
);

const OBSTACLE_SPEED: crate::Param = param(
    "obstacle_speed",
    0.5,
    0.0,
    1e3,
    "every disk's speed (world units per unit of time)",
);

pub(crate) const CROSSING: Family = Family {
    name: "crossing",
    about: "disks crossing the line from start to goal, up and down in turn, each when the robot \
            driving straight at top speed would be there, give or take the phase",
    params: &[
        count(
            "disks",
            3.0,
            100.0,
            "disks crossing, evenly spaced along the line",
        ),
        param("radius", 0.75, 0.01, 1e3, "disk radius"),
        OBSTACLE_SPEED,
        param(
            "phase",
            1.0,
            0.0,
            1e3,
            "largest offset of a disk's crossing from the robot's passing (units of time)",
        ),
        ROBOT_SPEED,
        param("width", 20.0, 1.0, SIDE, "map width"),
        param("height", 10.0, 1.0, SIDE, "map height"),
        TOLERANCE,
    ],
    layout: crossing,
};

pub(crate) const TRAFFIC: Family = Family {
    name: "traffic",
    about: "a forest of disks drifting in random directions at one speed",
    params: &[
        count("disks", 12.0, 1000.0, "disks"),
        param("radius_min", 0.5, 0.01, 1e3, "smallest disk radius"),
        param("radius_max", 1.0, 0.01, 1e3, "largest disk radius"),
        OBSTACLE_SPEED,
        ROBOT_SPEED,
        param("width", 20.0, 1.0, SIDE, "map width"),
        param("height", 20.0, 1.0, SIDE, "map height"),
        TOLERANCE,
    ],
    layout: traffic,
};

/// Disk k at x_k, k + 1 of n + 1 along the line, moving up (k even) or down at the obstacle
/// speed, its centre on the line at t_k: the robot's time there at top speed, plus a phase drawn
/// from [−phase, phase].
fn crossing(o: &Options, rng: &mut ChaCha8Rng) -> Result<Layout, String> {
    let map = bounds(o.get("width"), o.get("height"));
    let (start, goal) = ends(&map);
    let (n, r, v) = (o.count("disks"), o.get("radius"), o.get("obstacle_speed"));
    let spacing = (goal.x - start.x) / (n + 1) as f64;
    if r + o.get("goal_tolerance") >= spacing {
        return Err(format!(
            "disks of radius {r} do not fit between start and goal {spacing} apart"
        ));
    }
    let mut obstacles = Vec::new();
    let mut motions = Vec::new();
    for k in 0..n {
        let x = start.x + spacing * (k + 1) as f64;
        let up = if k % 2 == 0 { 1.0 } else { -1.0 };
        let passing = (x - start.x) / o.get("speed");
        let when = passing + uniform(rng, -o.get("phase"), o.get("phase"));
        let center = rounded(DVec2::new(x, start.y - up * v * when));
        obstacles.push(Obstacle::circle(center, round(r)));
        motions.push((k, rounded(DVec2::new(0.0, up * v))));
    }
    Ok(Layout {
        bounds: map,
        start,
        goal,
        obstacles,
        speed: Some(o.get("speed")),
        motions,
    })
}

/// Disks placed as a forest's are (each clear of the others, the start and the goal by 0.2),
/// each drifting at the obstacle speed in a direction drawn uniformly.
fn traffic(o: &Options, rng: &mut ChaCha8Rng) -> Result<Layout, String> {
    let (r_min, r_max) = (o.get("radius_min"), o.get("radius_max"));
    if r_min > r_max {
        return Err(format!("radius_min {r_min} exceeds radius_max {r_max}"));
    }
    let map = bounds(o.get("width"), o.get("height"));
    let size = map.max - map.min;
    let (start, goal) = ends(&map);
    const GAP: f64 = 0.2;
    const DRAWS: u32 = 100_000;
    let mut disks: Vec<(DVec2, f64)> = Vec::new();
    for _ in 0..DRAWS {
        if disks.len() == o.count("disks") {
            break;
        }
        let r = round(uniform(rng, r_min, r_max));
        let reach = r + GAP;
        if 2.0 * reach > size.min_element() {
            return Err(format!("disks of radius {r} do not fit the map"));
        }
        let c = rounded(DVec2::new(
            uniform(rng, reach, size.x - reach),
            uniform(rng, reach, size.y - reach),
        ));
        let clear = |p: DVec2, room: f64| (c - p).length() > room;
        if clear(start, reach)
            && clear(goal, reach)
            && disks.iter().all(|&(d, s)| clear(d, reach + s))
        {
            disks.push((c, r));
        }
    }
    if disks.len() < o.count("disks") {
        return Err(format!(
            "only {} of {} disks fit in {DRAWS} draws; fewer or smaller disks",
            disks.len(),
            o.count("disks")
        ));
    }
    let motions = (0..disks.len())
        .map(|k| {
            let heading = uniform(rng, 0.0, TAU);
            (
                k,
                rounded(DVec2::from_angle(heading) * o.get("obstacle_speed")),
            )
        })
        .collect();
    Ok(Layout {
        bounds: map,
        start,
        goal,
        obstacles: disks
            .into_iter()
            .map(|(c, r)| Obstacle::circle(c, r))
            .collect(),
        speed: Some(o.get("speed")),
        motions,
    })
}
