//! Charts on the map: the scenario, DCCPPA's construction, and planners' paths over it.
//!
//! Design choice: obstacles are drawn as outlines sampled finely enough to look exact; that
//! sampling is for the eye only, while the edges marked as crossing an obstacle are the ones the
//! run recorded as such by the judge's exact predicates. Many trials' paths are drawn
//! translucent over each other, so where they agree the line darkens; a rejected path's pieces
//! that meet an obstacle are marked.

use std::path::Path;

use geometry::{Aabb, DVec2, Grid, Obstacle};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use results::EdgeKind;
use results::figures::Construction;
use scenario::Problem;

use super::{
    Area, CROSSING, FONT, GOAL, Mark, OBSTACLE_FILL, OBSTACLE_SHADE, START, err, finish,
    planner_colour, plural, side_legend, tick, with_legend,
};

/// DCCPPA's construction: local steps and jumps, in greys (no planner's colour), its points in
/// the planner's own colour.
const STEP_COLOUR: RGBColor = RGBColor(0x22, 0x22, 0x22);
const JUMP_COLOUR: RGBColor = RGBColor(0x80, 0x80, 0x80);

/// Pixel size of a map panel `width` wide, keeping the bounds' aspect ratio (plus room for
/// caption and axes).
fn map_size(bounds: &Aabb, width: u32) -> (u32, u32) {
    let size = bounds.size();
    let plot = f64::from(width - 90);
    (width, (plot * size.y / size.x) as u32 + 110)
}

/// The obstacle as filled outlines at `px_per_unit` pixels a world unit: one for a shape (a disk
/// as a polygon whose sides stray a quarter of a pixel from the circle at most,
/// [`circle_vertices`]); none for a grid, which the map draws as rectangles of blocked cells
/// ([`blocked_rectangles`]: a 512 x 512 map as hundreds of them, not as each cell or row).
fn outlines(obstacle: &Obstacle, px_per_unit: f64) -> Vec<Vec<(f64, f64)>> {
    let corners = |r: &Aabb| r.corners().iter().map(|p| (p.x, p.y)).collect();
    match obstacle {
        Obstacle::Circle(c) => {
            let n = circle_vertices(c.radius * px_per_unit);
            vec![
                (0..n)
                    .map(|i| {
                        let turn = i as f64 / n as f64 * std::f64::consts::TAU;
                        let p = c.center + c.radius * DVec2::from_angle(turn);
                        (p.x, p.y)
                    })
                    .collect(),
            ]
        }
        Obstacle::Rect(r) => vec![corners(r)],
        Obstacle::Polygon(p) => vec![p.points().iter().map(|p| (p.x, p.y)).collect()],
        // Drawn as rectangles of blocked cells by the map itself.
        Obstacle::Grid(_) => Vec::new(),
    }
}

/// How far a drawn disk's sides may stray inside its circle, pixels: below what the eye sees.
const SAGITTA_PX: f64 = 0.25;

/// The vertices of a regular polygon drawing a circle of `radius_px` pixels whose sides stray
/// at most [`SAGITTA_PX`] from it: r (1 − cos(π/n)) ≈ r π² / (2 n²) ≤ s, so n ≥ π √(r / 2s);
/// between 12 (a dot still reads as round) and 96.
fn circle_vertices(radius_px: f64) -> usize {
    let n = (std::f64::consts::PI * (radius_px / (2.0 * SAGITTA_PX)).sqrt()).ceil();
    (n as usize).clamp(12, 96)
}

/// The horizontal runs of blocked cells of each row, as (first, last) columns.
fn blocked_runs(g: &Grid, row: i64) -> Vec<(i64, i64)> {
    let mut runs = Vec::new();
    let mut col = 0;
    while col < g.width() as i64 {
        if !g.is_blocked(col, row) {
            col += 1;
            continue;
        }
        let first = col;
        while g.is_blocked(col, row) {
            col += 1;
        }
        runs.push((first, col - 1));
    }
    runs
}

/// The blocked cells of a grid as rectangles covering exactly them: each row's runs, a run
/// carried down while the next row has the same run. A wall one cell wide is then one
/// rectangle, however long.
fn blocked_rectangles(g: &Grid) -> Vec<Aabb> {
    let close = |(first, last, top): (i64, i64, i64), bottom: i64| {
        g.cell_box(first, top).union(&g.cell_box(last, bottom))
    };
    let mut done = Vec::new();
    let mut open: Vec<(i64, i64, i64)> = Vec::new();
    for row in 0..g.height() as i64 {
        let runs = blocked_runs(g, row);
        let mut next = Vec::with_capacity(runs.len());
        for (first, last) in runs {
            let top = open
                .iter()
                .find(|&&(f, l, _)| (f, l) == (first, last))
                .map_or(row, |&(_, _, top)| top);
            next.push((first, last, top));
        }
        for &ended in open
            .iter()
            .filter(|o| !next.iter().any(|n| (n.0, n.1) == (o.0, o.1)))
        {
            done.push(close(ended, row - 1));
        }
        open = next;
    }
    let last_row = g.height() as i64 - 1;
    done.extend(open.into_iter().map(|o| close(o, last_row)));
    done
}

/// A chart of the map on `area`: bounds as axes, obstacles, start, goal and its tolerance, under
/// its caption (text and colour: a planner's panel is captioned in the planner's colour).
/// A chart over a map's bounds, in world units.
type MapChart<'a, 'b> =
    ChartContext<'b, SVGBackend<'a>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

fn map_chart<'a, 'b>(
    area: &'b Area<'a>,
    problem: &Problem,
    caption: (&str, RGBColor),
) -> anyhow::Result<MapChart<'a, 'b>> {
    let b = &problem.bounds;
    let mut chart = ChartBuilder::on(area)
        .caption(caption.0, (FONT, 18).into_font().color(&caption.1))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(48)
        .build_cartesian_2d(b.min.x..b.max.x, b.min.y..b.max.y)
        .map_err(err)?;
    chart
        .configure_mesh()
        .label_style((FONT, 13))
        .axis_desc_style((FONT, 15))
        .x_desc("x (world units)")
        .y_desc("y (world units)")
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        // No grid lines on a map: on a grid map they would read as walls.
        .disable_mesh()
        .draw()
        .map_err(err)?;
    // Filled and outlined, so a wall one cell thick on a 512-cell map still shows as a line.
    // Opaque, so the compacted SVG draws every obstacle's fill as one path and every outline
    // as another: all fills first, then all outlines, each over the map's white.
    let fill = OBSTACLE_SHADE.filled();
    let edge = OBSTACLE_FILL.stroke_width(1);
    let (plot_width, _) = chart.plotting_area().dim_in_pixel();
    let px_per_unit = f64::from(plot_width) / b.size().x;
    // Rectangles of blocked cells, not polygons: `<rect>` is the shortest an SVG says a box in.
    // One under two pixels across is outlined, so a wall one cell thick shows; the rest are
    // filled.
    let cells: Vec<(Aabb, bool)> = problem
        .obstacles
        .iter()
        .filter_map(|o| match o {
            Obstacle::Grid(g) => Some(blocked_rectangles(g)),
            _ => None,
        })
        .flatten()
        .map(|r| (r, r.size().min_element() * px_per_unit < 2.0))
        .collect();
    let shapes: Vec<Vec<(f64, f64)>> = problem
        .obstacles
        .iter()
        .flat_map(|o| outlines(o, px_per_unit))
        .collect();
    let rectangle =
        |r: &Aabb, style| Rectangle::new([(r.min.x, r.min.y), (r.max.x, r.max.y)], style);
    chart
        .draw_series(
            cells
                .iter()
                .filter(|c| !c.1)
                .map(|(r, _)| rectangle(r, fill)),
        )
        .map_err(err)?;
    chart
        .draw_series(shapes.iter().map(|o| Polygon::new(o.clone(), fill)))
        .map_err(err)?;
    chart
        .draw_series(
            cells
                .iter()
                .filter(|c| c.1)
                .map(|(r, _)| rectangle(r, edge)),
        )
        .map_err(err)?;
    chart
        .draw_series(shapes.iter().map(|o| {
            let mut closed = o.clone();
            closed.extend(o.first().copied());
            PathElement::new(closed, edge)
        }))
        .map_err(err)?;
    let (s, g) = (problem.start.position, problem.goal.position);
    let tolerance: Vec<(f64, f64)> = (0..=64)
        .map(|i| {
            let p = g + problem.goal_tolerance
                * DVec2::from_angle(i as f64 / 64.0 * std::f64::consts::TAU);
            (p.x, p.y)
        })
        .collect();
    chart
        .draw_series(LineSeries::new(tolerance, GOAL.stroke_width(1)))
        .map_err(err)?;
    chart
        .draw_series(std::iter::once(Circle::new((s.x, s.y), 6, START.filled())))
        .map_err(err)?;
    chart
        .draw_series(std::iter::once(TriangleMarker::new(
            (g.x, g.y),
            7,
            GOAL.filled(),
        )))
        .map_err(err)?;
    // A Dubins map's poses have headings: an arrow a twentieth of the map long shows each.
    let length = b.size().max_element() / 20.0;
    for (pose, colour) in [(&problem.start, START), (&problem.goal, GOAL)] {
        if let Some(heading) = pose.heading {
            let from = pose.position;
            let to = from + length * DVec2::from_angle(heading);
            let side = length * 0.3 * DVec2::from_angle(heading + 2.6);
            let other = length * 0.3 * DVec2::from_angle(heading - 2.6);
            let style = colour.stroke_width(2);
            chart
                .draw_series([
                    PathElement::new([(from.x, from.y), (to.x, to.y)], style),
                    PathElement::new([(to.x, to.y), ((to + side).x, (to + side).y)], style),
                    PathElement::new([(to.x, to.y), ((to + other).x, (to + other).y)], style),
                ])
                .map_err(err)?;
        }
    }
    Ok(chart)
}

fn map_legend(problem: &Problem) -> Vec<(String, Mark)> {
    let mut entries = vec![
        ("obstacle".to_string(), Mark::Fill(OBSTACLE_SHADE.into())),
        ("start".to_string(), Mark::Dot(START)),
        ("goal (circle: tolerance)".to_string(), Mark::Triangle(GOAL)),
    ];
    if problem.start.heading.is_some() || problem.goal.heading.is_some() {
        entries.push(("heading at start / goal".to_string(), Mark::Line(START, 2)));
    }
    entries
}

/// `scenario-<name>.svg`: the map (the paper's Fig. 2).
pub fn scenario_map(file: &Path, name: &str, problem: &Problem) -> anyhow::Result<()> {
    let entries = map_legend(problem);
    let (root, plot, side) = with_legend(file, map_size(&problem.bounds, 620), &entries)?;
    map_chart(&plot, problem, (&format!("Scenario {name}"), BLACK))?;
    side_legend(&side, &entries)?;
    finish(root, file)
}

/// `dccppa-path-<name>.svg`: DCCPPA's path as constructed, one panel per variant, local steps and
/// jumps drawn differently and edges through obstacles marked (the paper's Fig. 3).
pub fn dccppa_construction(
    file: &Path,
    name: &str,
    problem: &Problem,
    panels: &[(&str, &Construction)],
) -> anyhow::Result<()> {
    let mut entries = map_legend(problem);
    entries.extend([
        ("local step".to_string(), Mark::Line(STEP_COLOUR, 3)),
        (
            "jump (global search)".to_string(),
            Mark::Dashed(JUMP_COLOUR, 2),
        ),
        (
            "edge through an obstacle".to_string(),
            Mark::Line(CROSSING, 6),
        ),
        (
            "path point (the planner's colour)".to_string(),
            Mark::Dot(STEP_COLOUR),
        ),
    ]);
    let (w, h) = map_size(&problem.bounds, 560);
    let count = panels.len().max(1);
    let (root, plot, side) = with_legend(file, (w * count as u32, h + 30), &entries)?;
    let (title, body) = plot.split_vertically(30);
    title
        .titled(
            &format!("DCCPPA paths as constructed on {name} (trial 0)"),
            (FONT, 20),
        )
        .map_err(err)?;
    let cells = body.split_evenly((1, count));
    for (panel, (label, graph)) in cells.iter().zip(panels) {
        construction_panel(panel, problem, label, graph)?;
    }
    side_legend(&side, &entries)?;
    finish(root, file)
}

fn construction_panel(
    panel: &Area<'_>,
    problem: &Problem,
    label: &str,
    graph: &Construction,
) -> anyhow::Result<()> {
    let segments = graph.segments()?;
    let crossing: Vec<([f64; 2], [f64; 2])> = graph
        .crossing
        .iter()
        .filter_map(|&i| segments.get(i as usize))
        .map(|&(a, b, _)| (a, b))
        .collect();
    let jumps = segments
        .iter()
        .filter(|&&(_, _, kind)| kind == EdgeKind::Jump)
        .count();
    let caption = format!(
        "{label}: {}, {}, {} through obstacles",
        plural(graph.vertices.len(), "point", "points"),
        plural(jumps, "jump", "jumps"),
        crossing.len()
    );
    let mut chart = map_chart(panel, problem, (&caption, planner_colour(label)))?;
    let pixel = world_per_pixel(&chart, problem);
    let xy = |(a, b): ([f64; 2], [f64; 2])| [(a[0], a[1]), (b[0], b[1])];
    for &(a, b, _) in segments.iter().filter(|s| s.2 == EdgeKind::Jump) {
        chart
            .draw_series(DashedLineSeries::new(
                xy((a, b)),
                7,
                5,
                JUMP_COLOUR.stroke_width(2),
            ))
            .map_err(err)?;
    }
    let steps = segments.iter().filter(|s| s.2 == EdgeKind::LocalStep);
    for walk in walks(steps.map(|&(a, b, _)| (a, b))) {
        chart
            .draw_series(LineSeries::new(
                simplified(&walk, STRAY_PX * pixel),
                STEP_COLOUR.stroke_width(3),
            ))
            .map_err(err)?;
    }
    for walk in walks(crossing.iter().copied()) {
        chart
            .draw_series(LineSeries::new(
                simplified(&walk, STRAY_PX * pixel),
                CROSSING.mix(0.6).stroke_width(6),
            ))
            .map_err(err)?;
    }
    let colour = planner_colour(label);
    let points: Vec<(f64, f64)> = graph.vertices.iter().map(|p| (p[0], p[1])).collect();
    chart
        .draw_series(
            // Dots 2 px in radius: one every two pixels shows the walk as it is.
            thinned(&points, 2.0 * pixel)
                .into_iter()
                .map(|p| Circle::new(p, 2, colour.filled())),
        )
        .map_err(err)?;
    Ok(())
}

/// How many world units one pixel of `chart`'s plotting area spans.
fn world_per_pixel(chart: &MapChart<'_, '_>, problem: &Problem) -> f64 {
    let (width, _) = chart.plotting_area().dim_in_pixel();
    problem.bounds.size().x / f64::from(width.max(1))
}

/// Pieces as polylines: each run of pieces where one ends as the next begins.
fn walks(pieces: impl IntoIterator<Item = ([f64; 2], [f64; 2])>) -> Vec<Vec<(f64, f64)>> {
    let mut walks: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut end = None;
    for (a, b) in pieces {
        match walks.last_mut() {
            Some(walk) if end == Some(a) => walk.push((b[0], b[1])),
            _ => walks.push(vec![(a[0], a[1]), (b[0], b[1])]),
        }
        end = Some(b);
    }
    walks
}

/// `points` without those within `pixel` of the last one kept (the last point always kept):
/// enough dots to show a walk, without the dots a pixel apart that only weigh the file.
fn thinned(points: &[(f64, f64)], pixel: f64) -> Vec<(f64, f64)> {
    let mut kept: Vec<(f64, f64)> = Vec::with_capacity(points.len());
    for (i, &p) in points.iter().enumerate() {
        let last = i + 1 == points.len();
        let far = kept
            .last()
            .is_none_or(|&(x, y)| (p.0 - x).hypot(p.1 - y) >= pixel);
        if far || last {
            kept.push(p);
        }
    }
    kept
}

/// How far a drawn line may stray from the line it draws, pixels: half a pixel, less than the
/// width of the thinnest line drawn.
const STRAY_PX: f64 = 0.5;

/// A line through some of `points` that strays from the polyline through all of them by at
/// most `tolerance` (Ramer-Douglas-Peucker: keep the point farthest from the chord of a stretch
/// if it lies beyond `tolerance`, and split there). The ends are always kept.
fn simplified(points: &[(f64, f64)], tolerance: f64) -> Vec<(f64, f64)> {
    if points.len() < 3 {
        return points.to_vec();
    }
    let mut keep = vec![false; points.len()];
    keep[0] = true;
    keep[points.len() - 1] = true;
    let mut stretches = vec![(0, points.len() - 1)];
    while let Some((first, last)) = stretches.pop() {
        let farthest = (first + 1..last)
            .map(|i| (i, distance_to_piece(points[i], points[first], points[last])))
            .max_by(|a, b| a.1.total_cmp(&b.1));
        if let Some((i, _)) = farthest.filter(|&(_, d)| d > tolerance) {
            keep[i] = true;
            stretches.extend([(first, i), (i, last)]);
        }
    }
    points
        .iter()
        .zip(keep)
        .filter_map(|(&p, k)| k.then_some(p))
        .collect()
}

/// Distance from `p` to the piece from `a` to `b` (to `a` when the piece is a point).
fn distance_to_piece(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let length2 = dx * dx + dy * dy;
    let t = if length2 > 0.0 {
        (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / length2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p.0 - a.0 - t * dx).hypot(p.1 - a.1 - t * dy)
}

/// One trial's path as drawn (through points along its curves, for a curved path), with the
/// judge's verdict.
pub struct DrawnPath {
    /// Points along the path.
    pub points: Vec<DVec2>,
    /// Whether the judge accepts the path.
    pub valid: bool,
    /// The pieces (`i`: from `points[i]` to `points[i + 1]`) the run recorded as meeting an
    /// obstacle.
    pub crossing: Vec<u32>,
}

/// The paths of one planner's first trials.
pub struct PlannerPaths {
    /// Planner label.
    pub label: String,
    /// Its drawn trials, in trial order.
    pub paths: Vec<DrawnPath>,
}

/// Panels per row of a paths chart.
const PANELS_PER_ROW: usize = 3;

/// `paths-<name>.svg`: a panel per planner with its first trials' paths drawn translucent over
/// the map (darker where trials agree), rejected paths dashed, and their pieces through an
/// obstacle marked with a red band and cross.
pub fn paths_overlay(
    file: &Path,
    name: &str,
    problem: &Problem,
    planners: &[PlannerPaths],
) -> anyhow::Result<()> {
    let mut entries = map_legend(problem);
    entries.extend([
        (
            "valid path (translucent)".to_string(),
            Mark::Line(RGBColor(0x80, 0x80, 0x80), 2),
        ),
        ("rejected path".to_string(), Mark::Dashed(BLACK, 1)),
        (
            "piece through an obstacle".to_string(),
            Mark::Cross(CROSSING),
        ),
    ]);
    let columns = planners.len().clamp(1, PANELS_PER_ROW);
    let rows = planners.len().div_ceil(columns).max(1);
    let (w, h) = map_size(&problem.bounds, 440);
    let size = (w * columns as u32, h * rows as u32 + 36);
    let (root, plot, side) = with_legend(file, size, &entries)?;
    let (title, body) = plot.split_vertically(36);
    title
        .titled(
            &format!("Paths of the first recorded trials on {name}, one panel per planner"),
            (FONT, 20),
        )
        .map_err(err)?;
    for (panel, planner) in body.split_evenly((rows, columns)).iter().zip(planners) {
        paths_panel(panel, problem, planner)?;
    }
    side_legend(&side, &entries)?;
    finish(root, file)
}

fn paths_panel(panel: &Area<'_>, problem: &Problem, planner: &PlannerPaths) -> anyhow::Result<()> {
    let rejected = planner.paths.iter().filter(|p| !p.valid).count();
    let caption = format!(
        "{}: {} solved, {rejected} rejected",
        planner.label,
        planner.paths.len()
    );
    let mut chart = map_chart(panel, problem, (&caption, planner_colour(&planner.label)))?;
    let colour = planner_colour(&planner.label);
    // One path is drawn solid; many translucent, so agreement shows as depth of colour.
    let alpha = if planner.paths.len() > 1 { 0.3 } else { 1.0 };
    let pixel = world_per_pixel(&chart, problem);
    let xy = |points: &[DVec2]| {
        let points: Vec<(f64, f64)> = points.iter().map(|p| (p.x, p.y)).collect();
        simplified(&points, STRAY_PX * pixel)
    };
    for path in &planner.paths {
        if path.valid {
            chart
                .draw_series(LineSeries::new(
                    xy(&path.points),
                    colour.mix(alpha).stroke_width(2),
                ))
                .map_err(err)?;
        } else {
            chart
                .draw_series(DashedLineSeries::new(
                    xy(&path.points),
                    5,
                    4,
                    colour.stroke_width(1),
                ))
                .map_err(err)?;
        }
    }
    for path in planner.paths.iter().filter(|p| !p.valid) {
        let pieces = path.crossing.iter().filter_map(|&i| {
            let i = i as usize;
            Some((*path.points.get(i)?, *path.points.get(i + 1)?))
        });
        for (a, b) in pieces {
            let mid = (a + b) / 2.0;
            chart
                .draw_series([
                    PathElement::new([(a.x, a.y), (b.x, b.y)], CROSSING.mix(0.35).stroke_width(5))
                        .into_dyn(),
                    Cross::new((mid.x, mid.y), 5, CROSSING.stroke_width(2)).into_dyn(),
                ])
                .map_err(err)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use rand::RngExt;

    use super::*;

    /// Every blocked cell lies in exactly one rectangle and no free cell in any, on seeded
    /// random grids of every density.
    #[test]
    fn rectangles_cover_exactly_the_blocked_cells() {
        let mut rng = geometry::seed::trial_rng(7);
        for case in 0..60 {
            let (w, h) = (1 + case % 13, 1 + case % 7 * 3);
            let density = f64::from(case as u32 % 5) / 4.0;
            let blocked: Vec<bool> = (0..w * h).map(|_| rng.random::<f64>() < density).collect();
            let g = Grid::new(DVec2::new(-2.0, 3.0), 0.5, w, h, blocked).unwrap();
            let rects = blocked_rectangles(&g);
            for row in 0..h as i64 {
                for col in 0..w as i64 {
                    let centre = g.cell_box(col, row).center();
                    let covering = rects.iter().filter(|r| r.contains(centre)).count();
                    let want = usize::from(g.is_blocked(col, row));
                    assert_eq!(covering, want, "case {case}: cell ({col}, {row})");
                }
            }
            assert!(rects.len() <= g.blocked_count(), "case {case}");
        }
    }

    /// A wall one cell wide and many long is one rectangle.
    #[test]
    fn a_long_wall_is_one_rectangle() {
        let (w, h) = (5, 40);
        let blocked = (0..w * h).map(|i| i % w == 2).collect();
        let g = Grid::new(DVec2::ZERO, 1.0, w, h, blocked).unwrap();
        let rects = blocked_rectangles(&g);
        assert_eq!(rects.len(), 1);
        assert_eq!(
            rects[0],
            Aabb::new(DVec2::new(2.0, 0.0), DVec2::new(3.0, 40.0))
        );
    }

    /// A disk's polygon strays from the circle by at most the sagitta it is built for, and
    /// keeps between 12 and 96 sides.
    #[test]
    fn drawn_disks_stay_within_a_quarter_pixel() {
        for radius_px in [0.5, 3.0, 12.0, 50.0, 200.0, 5000.0] {
            let n = circle_vertices(radius_px);
            assert!((12..=96).contains(&n), "{radius_px}: {n}");
            let sagitta = radius_px * (1.0 - (std::f64::consts::PI / n as f64).cos());
            assert!(
                sagitta <= SAGITTA_PX || n == 96,
                "{radius_px} px: {sagitta} px"
            );
        }
    }

    /// Thinning keeps the ends and drops only points within a pixel of the last one kept.
    #[test]
    fn thinning_keeps_the_ends_and_points_a_pixel_apart() {
        let line: Vec<(f64, f64)> = (0..=100).map(|i| (f64::from(i) * 0.1, 0.0)).collect();
        let kept = thinned(&line, 1.0);
        assert_eq!(kept.first(), Some(&(0.0, 0.0)));
        assert_eq!(kept.last(), Some(&(10.0, 0.0)));
        assert!(kept.len() <= 12, "{}", kept.len());
        assert!(
            kept.windows(2)
                .rev()
                .skip(1)
                .all(|w| (w[1].0 - w[0].0) >= 1.0 - 1e-12)
        );
        assert_eq!(thinned(&line, 0.01), line);
    }

    /// Every point left out lies within the tolerance of the simplified line, the ends are
    /// kept, a straight run shrinks to its ends and a zigzag wider than the tolerance stays.
    #[test]
    fn simplified_lines_stray_at_most_the_tolerance() {
        let mut rng = geometry::seed::trial_rng(11);
        for case in 0..200 {
            let n = 2 + case % 60;
            let line: Vec<(f64, f64)> = (0..n)
                .map(|i| {
                    (
                        i as f64 * 0.3,
                        rng.random::<f64>() * f64::from(case as u32 % 4),
                    )
                })
                .collect();
            let tolerance = 0.05 + f64::from(case as u32 % 7) * 0.1;
            let kept = simplified(&line, tolerance);
            assert_eq!(kept.first(), line.first(), "case {case}");
            assert_eq!(kept.last(), line.last(), "case {case}");
            for &p in &line {
                let near = kept
                    .windows(2)
                    .map(|w| distance_to_piece(p, w[0], w[1]))
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    near <= tolerance + 1e-12,
                    "case {case}: {p:?} is {near} away"
                );
            }
        }
        let straight: Vec<(f64, f64)> = (0..100)
            .map(|i| (f64::from(i), 2.0 * f64::from(i)))
            .collect();
        assert_eq!(simplified(&straight, 0.5), [(0.0, 0.0), (99.0, 198.0)]);
        let zigzag: Vec<(f64, f64)> = (0..20).map(|i| (f64::from(i), f64::from(i % 2))).collect();
        assert_eq!(simplified(&zigzag, 0.4), zigzag);
    }

    /// Pieces that chain are one walk; a gap (where a jump was) starts another.
    #[test]
    fn local_steps_chain_into_walks() {
        let (a, b, c, d) = ([0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [5.0, 5.0]);
        let walks = walks([(a, b), (b, c), (d, a)]);
        assert_eq!(walks.len(), 2);
        assert_eq!(walks[0], [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)]);
        assert_eq!(walks[1], [(5.0, 5.0), (0.0, 0.0)]);
    }
}
