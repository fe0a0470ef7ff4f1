//! Charts of one metric's distribution per planner: Table III's bars, box and dot plots, and the
//! success and validity rates with their intervals.
//!
//! Design choices: boxes follow Tukey (quartiles, whiskers within 1.5 IQR, dots beyond) and are
//! computed by [`BoxStats`], so a test can check the drawn numbers without reading pixels; below
//! [`DOT_PLOT_BELOW`] values every value is drawn instead, since quartiles of a handful of values
//! mislead. Rejected paths (solved, but the judge refuses them) are drawn apart, as crosses beside
//! the box, never inside it.

use std::path::Path;

use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::{
    Area, BOLD_GRID, CROSSING, FONT, LIGHT_GRID, Mark, PAPER_COLOUR, Scale, err, finish, log_axis,
    planner_colour, scaled_tick, side_legend, value_range, with_legend,
};

/// Below this many values a distribution is drawn as its dots, not as a box.
pub const DOT_PLOT_BELOW: usize = 20;

type Chart<'a, 'b, Y> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, Y>>;

/// One bar series of a Table III panel: a planner's (or the paper's) count per trial, `None`
/// for a failed trial.
pub struct Bars {
    /// Legend text.
    pub label: String,
    /// Whether these are the paper's printed values (drawn grey) rather than a planner's.
    pub paper: bool,
    /// One value per trial.
    pub values: Vec<Option<f64>>,
}

/// One panel of the Table III chart: one count definition, the paper's column beside ours.
pub struct Table3Panel {
    /// The panel's title (the definition).
    pub title: String,
    /// Its bars.
    pub bars: Vec<Bars>,
}

/// `trials-<name>.svg`: Table III as grouped bars, one panel per count definition (each with its
/// own linear axis), one group per trial; a failed trial is a cross on the axis, not a bar.
pub fn table3_panels(file: &Path, caption: &str, panels: &[Table3Panel]) -> anyhow::Result<()> {
    let mut entries: Vec<(String, Mark)> = Vec::new();
    for bars in panels.iter().flat_map(|p| &p.bars) {
        if !entries.iter().any(|(l, _)| *l == bars.label) {
            entries.push((bars.label.clone(), Mark::Fill(bar_colour(bars).to_rgba())));
        }
    }
    entries.push(("failed trial".to_string(), Mark::Cross(CROSSING)));
    let height = 60 + 260 * panels.len() as u32;
    let (root, plot, side) = with_legend(file, (860, height), &entries)?;
    let (title, body) = plot.split_vertically(40);
    title.titled(caption, (FONT, 18)).map_err(err)?;
    for (area, panel) in body
        .split_evenly((panels.len().max(1), 1))
        .iter()
        .zip(panels)
    {
        table3_panel(area, panel)?;
    }
    side_legend(&side, &entries)?;
    finish(root, file)
}

fn bar_colour(bars: &Bars) -> RGBColor {
    if bars.paper {
        PAPER_COLOUR
    } else {
        planner_colour(&bars.label)
    }
}

fn table3_panel(area: &Area<'_>, panel: &Table3Panel) -> anyhow::Result<()> {
    let trials = panel.bars.iter().map(|b| b.values.len()).max().unwrap_or(0);
    let top = panel
        .bars
        .iter()
        .flat_map(|b| b.values.iter().flatten())
        .fold(1.0_f64, |m, &v| m.max(v));
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, (FONT, 15))
        .margin(8)
        .x_label_area_size(34)
        .y_label_area_size(60)
        .build_cartesian_2d(-0.5..trials as f64 - 0.5, 0.0..top * 1.08)
        .map_err(err)?;
    chart
        .configure_mesh()
        .bold_line_style(BOLD_GRID)
        .light_line_style(LIGHT_GRID)
        .label_style((FONT, 12))
        .axis_desc_style((FONT, 13))
        .x_desc("trial")
        .y_desc("count")
        .x_labels(trials.max(1))
        .x_label_formatter(&|x| format!("{}", x.round() as i64))
        .y_label_formatter(&|y| {
            let counts = Scale {
                log: false,
                counts: true,
            };
            scaled_tick(*y, counts)
        })
        .disable_x_mesh()
        .draw()
        .map_err(err)?;
    let width = 0.8 / panel.bars.len().max(1) as f64;
    for (k, bars) in panel.bars.iter().enumerate() {
        let colour = bar_colour(bars);
        let x0 = |t: usize| t as f64 - 0.4 + k as f64 * width;
        chart
            .draw_series(bars.values.iter().enumerate().filter_map(|(t, v)| {
                let v = (*v)?;
                Some(Rectangle::new(
                    [(x0(t), 0.0), (x0(t) + width * 0.92, v)],
                    colour.filled(),
                ))
            }))
            .map_err(err)?;
        chart
            .draw_series(
                bars.values
                    .iter()
                    .enumerate()
                    .filter(|(_, v)| v.is_none())
                    .map(|(t, _)| {
                        Cross::new((x0(t) + width * 0.46, 0.0), 6, CROSSING.stroke_width(2))
                    }),
            )
            .map_err(err)?;
    }
    Ok(())
}

/// The five numbers a box plot draws, with Tukey's whiskers (the furthest values within 1.5 IQR
/// of the box) and the values beyond them.
pub struct BoxStats {
    /// First quartile.
    pub q1: f64,
    /// Median.
    pub median: f64,
    /// Third quartile.
    pub q3: f64,
    /// Lower whisker end.
    pub low: f64,
    /// Upper whisker end.
    pub high: f64,
    /// Values beyond the whiskers.
    pub outliers: Vec<f64>,
}

impl BoxStats {
    /// The box of sorted, finite values (at least one).
    pub fn of(sorted: &[f64]) -> Self {
        use crate::stats::quantile;
        let (q1, median, q3) = (
            quantile(sorted, 0.25),
            quantile(sorted, 0.5),
            quantile(sorted, 0.75),
        );
        let reach = 1.5 * (q3 - q1);
        let inside = |v: &&f64| **v >= q1 - reach && **v <= q3 + reach;
        let low = sorted.iter().find(inside).copied().unwrap_or(q1);
        let high = sorted.iter().rev().find(inside).copied().unwrap_or(q3);
        let outliers = sorted
            .iter()
            .copied()
            .filter(|v| *v < low || *v > high)
            .collect();
        Self {
            q1,
            median,
            q3,
            low,
            high,
            outliers,
        }
    }
}

/// One planner's values of a metric for a box plot: the values it is computed over (sorted,
/// finite) and, drawn apart, the values of its rejected paths.
pub struct BoxSeries {
    /// Planner label.
    pub label: String,
    /// Sorted finite values.
    pub values: Vec<f64>,
    /// Values of the solved paths the judge rejects (empty for metrics not about paths).
    pub rejected: Vec<f64>,
}

/// `box-<metric>-<name>.svg`: one box per planner (its dots below [`DOT_PLOT_BELOW`] values),
/// rejected paths as crosses to its right, on the axis `scale` gives (the report keeps one scale
/// per metric across scenarios).
pub fn box_plot(
    file: &Path,
    caption: &str,
    y_desc: &str,
    series: &[BoxSeries],
    scale: Scale,
) -> anyhow::Result<()> {
    let mut entries: Vec<(String, Mark)> = series
        .iter()
        .map(|s| {
            let text = match s.values.len() {
                0 => format!("{} (no values)", s.label),
                n => format!("{} (n = {n})", s.label),
            };
            (text, Mark::Fill(planner_colour(&s.label).mix(0.75)))
        })
        .collect();
    if series.iter().any(|s| !s.rejected.is_empty()) {
        entries.push(("rejected path".to_string(), Mark::Cross(CROSSING)));
    }
    let (root, plot, side) = with_legend(file, (860, 520), &entries)?;
    let all = || {
        series
            .iter()
            .flat_map(|s| s.values.iter().chain(&s.rejected).copied())
    };
    let (lo, hi) = value_range(all(), scale.log);
    let n = series.len();
    let labels: Vec<String> = series.iter().map(|s| s.label.clone()).collect();
    let caption = if scale.log {
        format!("{caption} (log scale)")
    } else {
        caption.to_string()
    };
    // The two axis kinds are different types, so each branch draws on its own chart.
    if scale.log {
        let mut chart = box_builder(&plot, &caption)
            .build_cartesian_2d(
                -0.5..n as f64 - 0.5,
                log_axis(lo.max(f64::MIN_POSITIVE), hi),
            )
            .map_err(err)?;
        mesh(&mut chart, &labels, y_desc, scale)?;
        draw_boxes(&mut chart, series)?;
    } else {
        let mut chart = box_builder(&plot, &caption)
            .build_cartesian_2d(-0.5..n as f64 - 0.5, lo..hi)
            .map_err(err)?;
        mesh(&mut chart, &labels, y_desc, scale)?;
        draw_boxes(&mut chart, series)?;
    }
    side_legend(&side, &entries)?;
    finish(root, file)
}

fn box_builder<'a, 'b>(
    area: &'a Area<'b>,
    caption: &str,
) -> ChartBuilder<'a, 'static, SVGBackend<'b>> {
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(caption, (FONT, 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70);
    builder
}

fn mesh<Y: Ranged<ValueType = f64> + ValueFormatter<f64>>(
    chart: &mut Chart<'_, '_, Y>,
    labels: &[String],
    y_desc: &str,
    scale: Scale,
) -> anyhow::Result<()> {
    let labels = labels.to_vec();
    chart
        .configure_mesh()
        .bold_line_style(BOLD_GRID)
        .light_line_style(LIGHT_GRID)
        .label_style((FONT, 13))
        .axis_desc_style((FONT, 15))
        .x_desc("planner")
        .y_desc(y_desc)
        .x_labels(labels.len().max(1))
        .y_labels(10)
        .x_label_formatter(&move |x| {
            let i = x.round();
            if (x - i).abs() < 1e-6 && i >= 0.0 {
                labels.get(i as usize).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        })
        .y_label_formatter(&|y| scaled_tick(*y, scale))
        .disable_x_mesh()
        .draw()
        .map_err(err)
}

/// Where the `i`-th of `n` dots of a dot plot sits across its column: the golden-ratio
/// sequence, spread evenly without following the values' order (sorted values spread by index
/// would draw a slope that looks like a trend), the same in every run.
fn dot_offset(i: usize, n: usize) -> f64 {
    if n <= 1 {
        return 0.0;
    }
    let golden = (i as f64 * 0.618_033_988_75).fract();
    (golden - 0.5) * 0.5
}

fn draw_boxes<Y: Ranged<ValueType = f64>>(
    chart: &mut Chart<'_, '_, Y>,
    series: &[BoxSeries],
) -> anyhow::Result<()> {
    for (k, s) in series.iter().enumerate() {
        let x = k as f64;
        let colour = planner_colour(&s.label);
        let mut shapes: Vec<DynElement<'static, SVGBackend<'_>, (f64, f64)>> = Vec::new();
        if s.values.len() >= DOT_PLOT_BELOW {
            let stats = BoxStats::of(&s.values);
            box_shapes(&mut shapes, x, colour, &stats);
            let outliers = stats.outliers.iter().map(|&v| (x, v));
            shapes.extend(
                on_distinct_pixels(chart, outliers)
                    .map(|at| Circle::new(at, 2, colour.stroke_width(1)).into_dyn()),
            );
        } else if !s.values.is_empty() {
            let median = crate::stats::quantile(&s.values, 0.5);
            shapes.push(
                PathElement::new(
                    [(x - 0.3, median), (x + 0.3, median)],
                    BLACK.stroke_width(2),
                )
                .into_dyn(),
            );
            let n = s.values.len();
            shapes.extend(s.values.iter().enumerate().map(|(i, &v)| {
                Circle::new((x + dot_offset(i, n), v), 4, colour.mix(0.85).filled()).into_dyn()
            }));
        }
        let n = s.rejected.len();
        let rejected =
            (s.rejected.iter().enumerate()).map(|(i, &v)| (x + 0.38 + 0.06 * dot_offset(i, n), v));
        shapes.extend(
            on_distinct_pixels(chart, rejected)
                .map(|at| Cross::new(at, 3, CROSSING.mix(0.6).stroke_width(1)).into_dyn()),
        );
        chart.draw_series(shapes).map_err(err)?;
    }
    Ok(())
}

/// The points that land on pixels no earlier point did: a mark drawn twice at one pixel is the
/// same mark, so a million trials' outliers draw what a few thousand do, in a file of that size.
fn on_distinct_pixels<'a, Y: Ranged<ValueType = f64>>(
    chart: &'a Chart<'_, '_, Y>,
    points: impl Iterator<Item = (f64, f64)> + 'a,
) -> impl Iterator<Item = (f64, f64)> + 'a {
    let mut drawn = std::collections::HashSet::new();
    points.filter(move |at| drawn.insert(chart.backend_coord(at)))
}

fn box_shapes(
    shapes: &mut Vec<DynElement<'static, SVGBackend<'_>, (f64, f64)>>,
    x: f64,
    colour: RGBColor,
    b: &BoxStats,
) {
    let line = BLACK.stroke_width(1);
    shapes.extend([
        Rectangle::new(
            [(x - 0.3, b.q1), (x + 0.3, b.q3)],
            colour.mix(0.75).filled(),
        )
        .into_dyn(),
        Rectangle::new([(x - 0.3, b.q1), (x + 0.3, b.q3)], line).into_dyn(),
        PathElement::new(
            [(x - 0.3, b.median), (x + 0.3, b.median)],
            BLACK.stroke_width(2),
        )
        .into_dyn(),
        PathElement::new([(x, b.q3), (x, b.high)], line).into_dyn(),
        PathElement::new([(x, b.q1), (x, b.low)], line).into_dyn(),
        PathElement::new([(x - 0.12, b.high), (x + 0.12, b.high)], line).into_dyn(),
        PathElement::new([(x - 0.12, b.low), (x + 0.12, b.low)], line).into_dyn(),
    ]);
}

/// An estimate with its 95 % interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    /// The estimate.
    pub value: f64,
    /// Lower end.
    pub low: f64,
    /// Upper end.
    pub high: f64,
}

/// One planner's rates on a scenario.
pub struct RateSeries {
    /// Planner label.
    pub label: String,
    /// Share of trials solved.
    pub solved: Estimate,
    /// Share of trials with a valid path.
    pub valid: Estimate,
}

/// `rates-<name>.svg`: per planner, the share of trials solved (pale) and with a valid path
/// (full colour) as bars, each with its Wilson 95 % interval.
pub fn rates(file: &Path, caption: &str, series: &[RateSeries]) -> anyhow::Result<()> {
    let entries = vec![
        ("solved (pale)".to_string(), Mark::Fill(BLACK.mix(0.25))),
        ("valid path (full)".to_string(), Mark::Fill(BLACK.mix(0.8))),
        ("Wilson 95 % interval".to_string(), Mark::Line(BLACK, 1)),
    ];
    let (root, plot, side) = with_legend(file, (860, 480), &entries)?;
    let n = series.len();
    let labels: Vec<String> = series.iter().map(|s| s.label.clone()).collect();
    let mut chart = box_builder(&plot, caption)
        .build_cartesian_2d(-0.5..n as f64 - 0.5, 0.0..105.0)
        .map_err(err)?;
    let percent = Scale {
        log: false,
        counts: false,
    };
    mesh(&mut chart, &labels, "share of trials (%)", percent)?;
    for (k, s) in series.iter().enumerate() {
        let colour = planner_colour(&s.label);
        let x = k as f64;
        let mut shapes: Vec<DynElement<'static, SVGBackend<'_>, (f64, f64)>> = Vec::new();
        for (dx, e, style) in [
            (-0.2, s.solved, colour.mix(0.35).filled()),
            (0.2, s.valid, colour.filled()),
        ] {
            let at = x + dx;
            shapes.push(
                Rectangle::new([(at - 0.18, 0.0), (at + 0.18, e.value * 100.0)], style).into_dyn(),
            );
            shapes.push(
                PathElement::new(
                    [(at, e.low * 100.0), (at, e.high * 100.0)],
                    BLACK.stroke_width(1),
                )
                .into_dyn(),
            );
            for y in [e.low, e.high] {
                shapes.push(
                    PathElement::new(
                        [(at - 0.06, y * 100.0), (at + 0.06, y * 100.0)],
                        BLACK.stroke_width(1),
                    )
                    .into_dyn(),
                );
            }
        }
        chart.draw_series(shapes).map_err(err)?;
    }
    side_legend(&side, &entries)?;
    finish(root, file)
}
