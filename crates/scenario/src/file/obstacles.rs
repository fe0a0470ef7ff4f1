//! The obstacles of a scenario file: each kind's keys, its shape (circles, rectangles, polygons,
//! grids inline or read from a Moving AI or ROS map beside the file) and how it moves
//! (`velocity` or `waypoints`).
//!
//! Design choice: the same checker reports every problem with its line, column and field; a map
//! file read for a grid is recorded, relative to the scenario file, so a results directory can
//! copy it.

use std::path::{Path, PathBuf};

use glam::DVec2;
use toml::Spanned;

use geometry::{Grid, Obstacle, Polygon, Trajectory};

use super::{Checker, RawObstacle, RawWaypoints, normalized};
use crate::movingai::GridMap;

const OBSTACLE_KINDS: &str = "\"circle\", \"rect\", \"polygon\" or \"grid\"";

/// The keys of the kinds that may move (`velocity` or `waypoints`).
const CIRCLE_KEYS: [&str; 4] = ["center", "radius", "velocity", "waypoints"];
const RECT_KEYS: [&str; 4] = ["min", "max", "velocity", "waypoints"];
const POLYGON_KEYS: [&str; 3] = ["points", "velocity", "waypoints"];

/// The keys a grid obstacle takes: where its cells come from (exactly one of the last three),
/// and for inline and Moving AI cells their placement.
const GRID_KEYS: [&str; 5] = ["origin", "cell", "cells", "movingai", "ros"];

impl Checker<'_> {
    /// How obstacle `field` (already parsed as `shape`) moves, if it does: `velocity` or
    /// `waypoints` (`[t, x, y]` positions of its reference point at strictly increasing times
    /// t ≥ 0), stored as offsets from where `shape` is drawn.
    pub(super) fn motion(
        &mut self,
        o: &RawObstacle,
        field: &str,
        shape: &Obstacle,
    ) -> Option<Trajectory> {
        match (&o.velocity, &o.waypoints) {
            (None, None) => None,
            (Some(_), Some(w)) => {
                let why = "give `velocity` or `waypoints`, not both".to_string();
                self.report(w, &format!("{field}.waypoints"), why);
                None
            }
            (Some(v), None) => Some(Trajectory::Velocity(
                self.point(v, &format!("{field}.velocity"))?,
            )),
            (None, Some(w)) => {
                let reference = shape.reference_point();
                let knots = self.waypoints(w, &format!("{field}.waypoints"))?;
                let offsets = knots.into_iter().map(|(t, p)| (t, p - reference));
                Some(Trajectory::Knots(offsets.collect()))
            }
        }
    }

    /// `[[t, x, y], ...]`: at least one, every number finite, t ≥ 0 and strictly increasing.
    fn waypoints(&mut self, raw: &RawWaypoints, field: &str) -> Option<Vec<(f64, DVec2)>> {
        if raw.get_ref().is_empty() {
            self.report(raw, field, "needs at least one [t, x, y]".into());
            return None;
        }
        let mut knots: Vec<(f64, DVec2)> = Vec::new();
        let mut fine = true;
        for (k, w) in raw.get_ref().iter().enumerate() {
            let at = format!("{field}[{k}]");
            if w.get_ref().len() != 3 {
                let why = format!("must be [t, x, y], got {} numbers", w.get_ref().len());
                self.report(w, &at, why);
                fine = false;
                continue;
            }
            let numbers: Vec<Option<f64>> = (0..3)
                .map(|i| self.finite(&w.get_ref()[i], &format!("{at}[{i}]")))
                .collect();
            let [Some(t), Some(x), Some(y)] = numbers[..] else {
                fine = false;
                continue;
            };
            match knots.last() {
                _ if t < 0.0 => {
                    self.report(w, &format!("{at}[0]"), format!("time must be ≥ 0, got {t}"));
                    fine = false;
                }
                Some(&(before, _)) if t <= before => {
                    let why = format!("times must increase: {t} follows {before}");
                    self.report(w, &format!("{at}[0]"), why);
                    fine = false;
                }
                _ => knots.push((t, DVec2::new(x, y))),
            }
        }
        fine.then_some(knots)
    }

    /// A moving obstacle needs the robot's `speed`.
    pub(super) fn motion_allowed(&mut self, o: &RawObstacle, field: &str, speed: bool) {
        let (key, span) = match (&o.velocity, &o.waypoints) {
            (Some(v), _) => ("velocity", v.span()),
            (None, Some(w)) => ("waypoints", w.span()),
            (None, None) => return,
        };
        let refuse = |checker: &mut Self, why: &str| {
            let d = checker.source.diagnostic_at(
                span.clone(),
                format!("{field}.{key}"),
                why.to_string(),
            );
            checker.diagnostics.push(d);
        };
        if !speed {
            refuse(
                self,
                "a moving obstacle needs the robot's top `speed` (world units per unit of time) \
                 at the top of the file",
            );
        }
    }

    pub(super) fn obstacle(&mut self, raw: &Spanned<RawObstacle>, field: &str) -> Option<Obstacle> {
        let o = raw.get_ref();
        let kind = o.kind.get_ref().as_str();
        let (needed, allowed): (&[&str], _) = match kind {
            "circle" => (&["center", "radius"], CIRCLE_KEYS.as_slice()),
            "rect" => (&["min", "max"], RECT_KEYS.as_slice()),
            "polygon" => (&["points"], POLYGON_KEYS.as_slice()),
            "grid" => (&[], GRID_KEYS.as_slice()),
            other => {
                self.report(
                    &o.kind,
                    &format!("{field}.type"),
                    format!("unknown obstacle type {other:?}; expected {OBSTACLE_KINDS}"),
                );
                return None;
            }
        };
        if !self.obstacle_keys(raw, field, kind, needed, allowed) {
            return None;
        }
        match kind {
            "grid" => self.grid(raw, field),
            "circle" => {
                let center = self.point(o.center.as_ref()?, &format!("{field}.center"));
                let radius = self.positive(o.radius.as_ref()?, &format!("{field}.radius"));
                Some(Obstacle::circle(center?, radius?))
            }
            "rect" => {
                let min = self.point(o.min.as_ref()?, &format!("{field}.min"));
                let max = self.point(o.max.as_ref()?, &format!("{field}.max"));
                let (min, max) = (min?, max?);
                if min.x < max.x && min.y < max.y {
                    Some(Obstacle::rect(min, max))
                } else {
                    self.report(
                        raw,
                        field,
                        format!(
                            "a rect needs min below and left of max, got min ({}, {}) and max \
                                ({}, {})",
                            min.x, min.y, max.x, max.y
                        ),
                    );
                    None
                }
            }
            _ => {
                let raw_points = o.points.as_ref()?;
                let points: Vec<Option<DVec2>> = raw_points
                    .get_ref()
                    .iter()
                    .enumerate()
                    .map(|(i, p)| self.point(p, &format!("{field}.points[{i}]")))
                    .collect();
                let points: Vec<DVec2> = points.into_iter().collect::<Option<_>>()?;
                match Polygon::new(points) {
                    Ok(polygon) => Some(Obstacle::Polygon(polygon)),
                    Err(e) => {
                        self.report(raw_points, &format!("{field}.points"), e.to_string());
                        None
                    }
                }
            }
        }
    }

    /// A grid obstacle: its cells from exactly one of `cells` (rows of text, top row first),
    /// `movingai` (a `.map` file) or `ros` (a map_server YAML file), files relative to the
    /// scenario file; `origin` (default [0, 0]) and `cell` (default 1) place inline and Moving AI
    /// cells, a ROS map places itself.
    fn grid(&mut self, raw: &Spanned<RawObstacle>, field: &str) -> Option<Obstacle> {
        let o = raw.get_ref();
        let sources = [o.cells.is_some(), o.movingai.is_some(), o.ros.is_some()];
        if sources.iter().filter(|&&s| s).count() != 1 {
            self.report(
                raw,
                field,
                "a grid obstacle needs exactly one of `cells`, `movingai` or `ros`".into(),
            );
            return None;
        }
        if let Some(ros) = &o.ros {
            if o.origin.is_some() || o.cell.is_some() {
                self.report(
                    raw,
                    field,
                    "a `ros` grid takes its origin and cell size from its map_server YAML file; \
                        remove `origin` and `cell`"
                        .into(),
                );
                return None;
            }
            let map = match crate::ros::load(&self.read_beside(ros)) {
                Ok(map) => {
                    let yaml_dir = self.files[self.files.len() - 1].parent();
                    let image = normalized(&yaml_dir.unwrap_or(Path::new("")).join(&map.image));
                    self.files.push(image);
                    map
                }
                Err(e) => {
                    self.report(ros, &format!("{field}.ros"), e.to_string());
                    return None;
                }
            };
            return self.built(
                raw,
                field,
                Grid::from_top_rows(map.origin, map.resolution, map.width, &map.rows),
            );
        }
        let origin = match &o.origin {
            Some(p) => self.point(p, &format!("{field}.origin")),
            None => Some(DVec2::ZERO),
        };
        let cell = match &o.cell {
            Some(c) => self.positive(c, &format!("{field}.cell")),
            None => Some(1.0),
        };
        let (origin, cell) = (origin?, cell?);
        if let Some(map) = &o.movingai {
            let grid = match GridMap::load(&self.read_beside(map)) {
                Ok(grid_map) => grid_map.to_grid(origin, cell),
                Err(e) => {
                    self.report(map, &format!("{field}.movingai"), e.to_string());
                    return None;
                }
            };
            return self.built(raw, field, grid);
        }
        let rows = o.cells.as_ref()?;
        let width = rows
            .get_ref()
            .first()
            .map_or(0, |r| r.get_ref().chars().count());
        let mut cells = Vec::new();
        for (i, row) in rows.get_ref().iter().enumerate() {
            let count = row.get_ref().chars().count();
            if count != width {
                self.report(
                    row,
                    &format!("{field}.cells[{i}]"),
                    format!("has {count} cells, the first row has {width}"),
                );
                return None;
            }
            cells.push(
                row.get_ref()
                    .chars()
                    .map(|c| !matches!(c, '.' | 'G' | 'S'))
                    .collect(),
            );
        }
        self.built(raw, field, Grid::from_top_rows(origin, cell, width, &cells))
    }

    /// The file a path in the scenario file names (relative to the file's folder), noted among
    /// the files the scenario reads.
    fn read_beside(&mut self, name: &Spanned<String>) -> PathBuf {
        let relative = normalized(Path::new(name.get_ref()));
        let dir = self.source.path().parent().unwrap_or(Path::new(""));
        let path = normalized(&dir.join(&relative));
        self.files.push(relative);
        path
    }

    fn built(
        &mut self,
        raw: &Spanned<RawObstacle>,
        field: &str,
        grid: Result<Grid, geometry::GridError>,
    ) -> Option<Obstacle> {
        match grid {
            Ok(grid) => Some(Obstacle::Grid(grid)),
            Err(e) => {
                self.report(raw, field, e.to_string());
                None
            }
        }
    }

    /// Reports every key the obstacle has but its kind does not take, and every key its kind
    /// needs but it lacks; whether it has exactly what it needs.
    fn obstacle_keys(
        &mut self,
        raw: &Spanned<RawObstacle>,
        field: &str,
        kind: &str,
        needed: &[&str],
        allowed: &[&str],
    ) -> bool {
        let o = raw.get_ref();
        let present = [
            ("center", o.center.as_ref().map(|v| v.span())),
            ("radius", o.radius.as_ref().map(|v| v.span())),
            ("min", o.min.as_ref().map(|v| v.span())),
            ("max", o.max.as_ref().map(|v| v.span())),
            ("points", o.points.as_ref().map(|v| v.span())),
            ("origin", o.origin.as_ref().map(|v| v.span())),
            ("cell", o.cell.as_ref().map(|v| v.span())),
            ("cells", o.cells.as_ref().map(|v| v.span())),
            ("movingai", o.movingai.as_ref().map(|v| v.span())),
            ("ros", o.ros.as_ref().map(|v| v.span())),
            ("velocity", o.velocity.as_ref().map(|v| v.span())),
            ("waypoints", o.waypoints.as_ref().map(|v| v.span())),
        ];
        let mut complete = true;
        for (key, span) in present {
            match span {
                Some(span) if !allowed.contains(&key) => {
                    complete = false;
                    let d = self.source.diagnostic_at(
                        span,
                        format!("{field}.{key}"),
                        format!(
                            "a {kind} obstacle has no `{key}`; it takes {}",
                            allowed
                                .iter()
                                .map(|k| format!("`{k}`"))
                                .collect::<Vec<_>>()
                                .join(", ")
                        ),
                    );
                    self.diagnostics.push(d);
                }
                None if needed.contains(&key) => {
                    complete = false;
                    self.report(
                        raw,
                        &format!("{field}.{key}"),
                        format!("a {kind} obstacle needs `{key}`"),
                    );
                }
                _ => {}
            }
        }
        complete
    }
}
