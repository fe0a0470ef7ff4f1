//! Effort against quality: one point per planner at its median CPU time and median path length
//! (or length over the optimum), with its quartiles as a cross of whiskers.
//!
//! Design choice: medians and quartiles, not means: CPU times are skewed by a few long trials,
//! and the chart should show where a typical trial of each planner lands.

use std::path::Path;

use plotters::prelude::*;

use super::{
    BOLD_GRID, FONT, LIGHT_GRID, Mark, err, finish, log_axis, planner_colour, side_legend, tick,
    value_range, with_legend,
};

/// Quartiles of one quantity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quartiles {
    /// First quartile.
    pub q1: f64,
    /// Median.
    pub median: f64,
    /// Third quartile.
    pub q3: f64,
}

/// One planner's point: CPU time and path quality, each as quartiles.
pub struct EffortPoint {
    /// Planner label.
    pub label: String,
    /// CPU time per trial, µs.
    pub cpu: Quartiles,
    /// Path length or length over the optimum, over valid paths.
    pub quality: Quartiles,
}

/// `cpu-length-<name>.svg`: CPU time (log axis) against `y_desc`, a point per planner at its
/// medians with whiskers to its quartiles; down and to the left is better.
pub fn effort_quality(
    file: &Path,
    caption: &str,
    y_desc: &str,
    points: &[EffortPoint],
) -> anyhow::Result<()> {
    let entries: Vec<(String, Mark)> = points
        .iter()
        .map(|p| (p.label.clone(), Mark::Dot(planner_colour(&p.label))))
        .collect();
    let (root, plot, side) = with_legend(file, (760, 520), &entries)?;
    let (x0, x1) = value_range(points.iter().flat_map(|p| [p.cpu.q1, p.cpu.q3]), true);
    let (y0, y1) = value_range(
        points.iter().flat_map(|p| [p.quality.q1, p.quality.q3]),
        false,
    );
    let mut chart = ChartBuilder::on(&plot)
        .caption(caption, (FONT, 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(log_axis(x0.max(1e-3), x1), y0..y1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .bold_line_style(BOLD_GRID)
        .light_line_style(LIGHT_GRID)
        .label_style((FONT, 13))
        .axis_desc_style((FONT, 15))
        .x_desc("CPU time of plan per trial (µs, log scale; machine-dependent)")
        .y_desc(y_desc)
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .draw()
        .map_err(err)?;
    for p in points {
        let colour = planner_colour(&p.label);
        let (x, y) = (p.cpu.median, p.quality.median);
        let style = colour.stroke_width(2);
        chart
            .draw_series([
                PathElement::new([(p.cpu.q1, y), (p.cpu.q3, y)], style).into_dyn(),
                PathElement::new([(x, p.quality.q1), (x, p.quality.q3)], style).into_dyn(),
                Circle::new((x, y), 6, colour.filled()).into_dyn(),
            ])
            .map_err(err)?;
    }
    side_legend(&side, &entries)?;
    finish(root, file)
}
