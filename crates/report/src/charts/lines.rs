//! Line charts: the anytime planners' convergence and the sweeps' estimates against a swept
//! value.
//!
//! Design choice: a line is drawn only where its value is finite (a quantile that leans on
//! unsolved trials has none), so a curve starts where that share of trials has a solution.

use std::path::Path;

use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::{
    BOLD_GRID, FONT, LIGHT_GRID, Mark, err, finish, log_axis, needs_log, planner_colour,
    side_legend, tick, value_range, with_legend,
};

/// One anytime planner's best cost over its iterations: at each point of a grid, the quartiles
/// of the best cost over its trials (infinite while fewer than that share of trials has a
/// solution).
pub struct Convergence {
    /// Planner label.
    pub label: String,
    /// The grid's positions on the x axis (iterations, or estimated time).
    pub x: Vec<f64>,
    /// The first quartile, the median and the third quartile at each grid point.
    pub quartiles: [Vec<f64>; 3],
}

/// A horizontal line a convergence chart is read against: the optimum, another planner's
/// median, a peer's figure.
pub struct Reference {
    /// Legend text.
    pub label: String,
    /// Its length.
    pub value: f64,
    /// The planner it is a figure of, whose colour it takes; greys for the others.
    pub planner: Option<String>,
}

impl Reference {
    /// Its line's colour: its planner's, or the `k`-th grey.
    fn colour(&self, k: usize) -> RGBColor {
        match &self.planner {
            Some(label) => planner_colour(label),
            None => reference_colour(k),
        }
    }
}

/// `convergence-<name>.svg` (and `-time`): each anytime planner's median best cost (solid) and
/// quartiles (dashed) against `x_desc` (its iterations, or estimated time on a log axis), each
/// line drawn where it is finite, with reference lines (dotted, grey shades).
pub fn convergence(
    file: &Path,
    caption: &str,
    (x_desc, log_x): (&str, bool),
    series: &[Convergence],
    references: &[Reference],
) -> anyhow::Result<()> {
    let mut entries = Vec::new();
    for s in series {
        let colour = planner_colour(&s.label);
        // A quantile that leans on unsolved trials everywhere has no line: say so.
        let drawn = |k: usize| s.quartiles[k].iter().any(|v| v.is_finite());
        let median = if drawn(1) {
            format!("{} median", s.label)
        } else {
            format!("{} median: never (half its trials unsolved)", s.label)
        };
        let quartiles = if drawn(0) || drawn(2) {
            format!("{} quartiles", s.label)
        } else {
            format!("{} quartiles: never", s.label)
        };
        entries.push((median, Mark::Line(colour, 2)));
        entries.push((quartiles, Mark::Dashed(colour, 1)));
    }
    for (k, r) in references.iter().enumerate() {
        entries.push((r.label.clone(), Mark::Dashed(r.colour(k), 2)));
    }
    let (root, plot, side) = with_legend(file, (860, 480), &entries)?;
    let values = || {
        series
            .iter()
            .flat_map(|s| s.quartiles.iter().flatten().copied())
            .chain(references.iter().map(|r| r.value))
    };
    let (lo, hi) = value_range(values(), false);
    let xs = || {
        series
            .iter()
            .flat_map(|s| s.x.iter().copied())
            .filter(|x| *x > 0.0)
    };
    let last = xs().fold(1.0, f64::max);
    let first = xs().fold(last, f64::min);
    let mut builder = ChartBuilder::on(&plot);
    builder
        .caption(caption, (FONT, 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60);
    if log_x {
        let mut chart = builder
            .build_cartesian_2d(log_axis(first, last * 1.05), lo..hi)
            .map_err(err)?;
        draw_convergence(&mut chart, (x_desc, last), series, references)?;
    } else {
        let mut chart = builder.build_cartesian_2d(0.0..last, lo..hi).map_err(err)?;
        draw_convergence(&mut chart, (x_desc, last), series, references)?;
    }
    side_legend(&side, &entries)?;
    finish(root, file)
}

/// The grey shade of the `k`-th reference line.
fn reference_colour(k: usize) -> RGBColor {
    [
        RGBColor(0, 0, 0),
        RGBColor(0x55, 0x55, 0x55),
        RGBColor(0x88, 0x88, 0x88),
    ][k % 3]
}

fn draw_convergence<X: Ranged<ValueType = f64> + ValueFormatter<f64>>(
    chart: &mut ChartContext<'_, SVGBackend<'_>, Cartesian2d<X, RangedCoordf64>>,
    (x_desc, last): (&str, f64),
    series: &[Convergence],
    references: &[Reference],
) -> anyhow::Result<()> {
    chart
        .configure_mesh()
        .bold_line_style(BOLD_GRID)
        .light_line_style(LIGHT_GRID)
        .label_style((FONT, 13))
        .axis_desc_style((FONT, 15))
        .x_desc(x_desc)
        .y_desc("best path length so far (world units)")
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .draw()
        .map_err(err)?;
    for s in series {
        let colour = planner_colour(&s.label);
        for (k, line) in s.quartiles.iter().enumerate() {
            let points: Vec<(f64, f64)> = s.x.iter().copied().zip(line.iter().copied()).collect();
            // Runs of finite values: a line starts where its quantile first has a solution.
            for run in points
                .split(|p| !p.1.is_finite() || p.0 <= 0.0)
                .filter(|r| !r.is_empty())
            {
                let run = run.iter().copied();
                if k == 1 {
                    chart
                        .draw_series(LineSeries::new(run, colour.stroke_width(2)))
                        .map_err(err)?;
                } else {
                    let style = colour.mix(0.7).stroke_width(1);
                    chart
                        .draw_series(DashedLineSeries::new(run, 6, 4, style))
                        .map_err(err)?;
                }
            }
        }
    }
    let first = series
        .iter()
        .flat_map(|s| s.x.iter().copied())
        .filter(|x| *x > 0.0)
        .fold(last, f64::min);
    for (k, r) in references.iter().enumerate() {
        let style = r.colour(k).stroke_width(2);
        chart
            .draw_series(DashedLineSeries::new(
                [(first, r.value), (last, r.value)],
                3,
                4,
                style,
            ))
            .map_err(err)?;
    }
    Ok(())
}

/// One point of a sweep line: the swept value, the estimate and its interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepPoint {
    /// The swept value.
    pub x: f64,
    /// The estimate (a rate, a median).
    pub y: f64,
    /// The interval's lower end.
    pub low: f64,
    /// The interval's upper end.
    pub high: f64,
}

/// One line of a sweep chart: a planner and its points by swept value.
#[derive(Clone, Debug)]
pub struct SweepLine {
    /// Planner label.
    pub label: String,
    /// Its points, by increasing `x`; a point with no estimate is left out.
    pub points: Vec<SweepPoint>,
}

/// `sweep-<quantity>-<key>.svg`: a line per planner through its estimates at each swept value,
/// each with its interval as a bar; a log axis, for the values and for the swept ones, where
/// they span orders of magnitude (a step swept on maps of different sizes). A log swept axis is
/// drawn as a linear one over log10 of the values, labelled with the values.
pub fn sweep(
    file: &Path,
    caption: &str,
    (x_desc, y_desc): (&str, &str),
    lines: &[SweepLine],
) -> anyhow::Result<()> {
    let log_x = needs_log(lines.iter().flat_map(|l| l.points.iter().map(|p| p.x)));
    let logged: Vec<SweepLine>;
    let (lines, x_desc) = if log_x {
        logged = lines
            .iter()
            .map(|l| SweepLine {
                label: l.label.clone(),
                points: l
                    .points
                    .iter()
                    .map(|p| SweepPoint {
                        x: p.x.log10(),
                        ..*p
                    })
                    .collect(),
            })
            .collect();
        (&logged[..], format!("{x_desc} (log scale)"))
    } else {
        (lines, x_desc.to_string())
    };
    let x_desc = x_desc.as_str();
    let entries: Vec<(String, Mark)> = lines
        .iter()
        .map(|l| (l.label.clone(), Mark::Line(planner_colour(&l.label), 2)))
        .collect();
    let (root, plot, side) = with_legend(file, (860, 480), &entries)?;
    let all = || lines.iter().flat_map(|l| l.points.iter());
    let ys = || all().flat_map(|p| [p.y, p.low, p.high]);
    let log = needs_log(ys());
    let (lo, hi) = value_range(ys(), log);
    let (x0, x1) = all().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
        (a.min(p.x), b.max(p.x))
    });
    let (x0, x1) = if x0 < x1 {
        (x0, x1)
    } else {
        (x0 - 1.0, x0 + 1.0)
    };
    let pad = (x1 - x0) * 0.05;
    let xs = (x0 - pad)..(x1 + pad);
    let caption = if log {
        format!("{caption} (log scale)")
    } else {
        caption.to_string()
    };
    let mut builder = ChartBuilder::on(&plot);
    builder
        .caption(&caption, (FONT, 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70);
    // The two axis kinds are different types, so each branch builds its own chart.
    if log {
        let range = log_axis(lo.max(f64::MIN_POSITIVE), hi);
        let mut chart = builder.build_cartesian_2d(xs, range).map_err(err)?;
        draw_sweep_lines(&mut chart, (x_desc, y_desc), lines, (pad, log_x))?;
    } else {
        let mut chart = builder.build_cartesian_2d(xs, lo..hi).map_err(err)?;
        draw_sweep_lines(&mut chart, (x_desc, y_desc), lines, (pad, log_x))?;
    }
    side_legend(&side, &entries)?;
    finish(root, file)
}

/// The mesh with its axis descriptions, then every line with its points and intervals; with
/// `log_x` the x values are log10 of the swept ones, and the labels show the swept ones.
fn draw_sweep_lines<Y: Ranged<ValueType = f64> + plotters::coord::ranged1d::ValueFormatter<f64>>(
    chart: &mut ChartContext<
        '_,
        SVGBackend<'_>,
        Cartesian2d<plotters::coord::types::RangedCoordf64, Y>,
    >,
    (x_desc, y_desc): (&str, &str),
    lines: &[SweepLine],
    (pad, log_x): (f64, bool),
) -> anyhow::Result<()> {
    chart
        .configure_mesh()
        .bold_line_style(BOLD_GRID)
        .light_line_style(LIGHT_GRID)
        .label_style((FONT, 13))
        .axis_desc_style((FONT, 15))
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_label_formatter(&|v| {
            if log_x {
                // Two significant digits of the value at a log10 position.
                let x = 10f64.powf(*v);
                let unit = 10f64.powf(x.log10().floor() - 1.0);
                tick((x / unit).round() * unit)
            } else {
                tick(*v)
            }
        })
        .y_label_formatter(&|v| tick(*v))
        .draw()
        .map_err(err)?;
    // Lines at one value sit a little apart, so their intervals do not hide each other.
    let spread = pad * 0.3 / lines.len().max(1) as f64;
    for (k, line) in lines.iter().enumerate() {
        let colour = planner_colour(&line.label);
        let shift = (k as f64 - (lines.len() - 1) as f64 / 2.0) * spread;
        let at = |p: &SweepPoint| (p.x + shift, p.y);
        chart
            .draw_series(LineSeries::new(
                line.points.iter().map(at),
                colour.stroke_width(2),
            ))
            .map_err(err)?;
        let mut shapes: Vec<DynElement<'static, SVGBackend<'_>, (f64, f64)>> = Vec::new();
        for p in &line.points {
            let x = p.x + shift;
            shapes.push(Circle::new((x, p.y), 3, colour.filled()).into_dyn());
            shapes.push(
                PathElement::new([(x, p.low), (x, p.high)], colour.stroke_width(1)).into_dyn(),
            );
        }
        chart.draw_series(shapes).map_err(err)?;
    }
    Ok(())
}
