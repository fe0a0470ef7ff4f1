//! Planner Arena's curves: four panels, success and cost against a CPU-time budget and against
//! a collision-check budget, every planner on each, log x.
//!
//! Design choice: each line carries its 95 % band drawn translucent beneath it (Wilson's for a
//! share, the distribution-free one for a median), and a line stops where its planner's run
//! stops telling (the budget past which one of its trials was cut off by a limit).

use std::path::Path;

use plotters::prelude::*;

use super::{
    Area, BOLD_GRID, FONT, LIGHT_GRID, Mark, err, finish, log_axis, planner_colour, side_legend,
    tick, value_range, with_legend,
};

/// One planner's estimate at a budget, with its 95 % interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BudgetPoint {
    /// The budget (x).
    pub budget: f64,
    /// The estimate.
    pub value: f64,
    /// Its interval's low end.
    pub low: f64,
    /// Its interval's high end.
    pub high: f64,
}

/// One planner's line on a panel.
pub struct BudgetLine {
    /// Planner label.
    pub label: String,
    /// Its points by increasing budget; none where it has no estimate.
    pub points: Vec<BudgetPoint>,
}

/// One panel: its title, axes and lines.
pub struct BudgetPanel {
    /// Panel title.
    pub title: String,
    /// x axis text.
    pub x_desc: String,
    /// y axis text.
    pub y_desc: String,
    /// Whether y is a share (0 to 1).
    pub share: bool,
    /// The lines.
    pub lines: Vec<BudgetLine>,
}

/// `arena-<name>.svg`: `panels` in two columns under `caption`, one legend for every planner.
pub fn arena(file: &Path, caption: &str, panels: &[BudgetPanel]) -> anyhow::Result<()> {
    let mut labels: Vec<&str> = Vec::new();
    for line in panels.iter().flat_map(|p| &p.lines) {
        if !labels.contains(&line.label.as_str()) {
            labels.push(&line.label);
        }
    }
    let entries: Vec<(String, Mark)> = labels
        .iter()
        .map(|l| (l.to_string(), Mark::Line(planner_colour(l), 2)))
        .collect();
    let rows = panels.len().div_ceil(2).max(1) as u32;
    let (root, plot, side) = with_legend(file, (1100, 380 * rows + 40), &entries)?;
    let (title, body) = plot.split_vertically(40);
    title.titled(caption, (FONT, 20)).map_err(err)?;
    for (area, panel) in body.split_evenly((rows as usize, 2)).iter().zip(panels) {
        draw_panel(area, panel)?;
    }
    side_legend(&side, &entries)?;
    finish(root, file)
}

fn draw_panel(area: &Area<'_>, panel: &BudgetPanel) -> anyhow::Result<()> {
    let points = || panel.lines.iter().flat_map(|l| l.points.iter());
    let (x0, x1) = points().fold((f64::INFINITY, 0.0f64), |(a, b), p| {
        (a.min(p.budget), b.max(p.budget))
    });
    let (x0, x1) = if x0.is_finite() && x0 > 0.0 && x1 > x0 {
        (x0, x1)
    } else {
        (1.0, 10.0)
    };
    let (y0, y1) = if panel.share {
        (0.0, 1.05)
    } else {
        value_range(points().flat_map(|p| [p.low, p.high]), false)
    };
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, (FONT, 15))
        .margin(10)
        .x_label_area_size(38)
        .y_label_area_size(56)
        .build_cartesian_2d(log_axis(x0, x1), y0..y1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .bold_line_style(BOLD_GRID)
        .light_line_style(LIGHT_GRID)
        .label_style((FONT, 12))
        .axis_desc_style((FONT, 13))
        .x_desc(panel.x_desc.as_str())
        .y_desc(panel.y_desc.as_str())
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .draw()
        .map_err(err)?;
    for line in &panel.lines {
        let colour = planner_colour(&line.label);
        let band: Vec<(f64, f64)> = line
            .points
            .iter()
            .map(|p| (p.budget, p.high))
            .chain(line.points.iter().rev().map(|p| (p.budget, p.low)))
            .collect();
        chart
            .draw_series([Polygon::new(band, colour.mix(0.12).filled())])
            .map_err(err)?;
        chart
            .draw_series(LineSeries::new(
                line.points.iter().map(|p| (p.budget, p.value)),
                colour.stroke_width(2),
            ))
            .map_err(err)?;
    }
    Ok(())
}
