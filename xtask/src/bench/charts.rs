//! The charts of `results/bench/`: how the benchmarks scale, on log-log axes.
//!
//! Design choice: each line is one criterion benchmark family read from the medians the report
//! already holds; the planners' lines take the colours the harness gives those planners in every
//! other chart (`harness::charts::planner_colour`, checked by the harness's test of committed
//! charts), and each axis is labelled at 1-2-5 steps within its decades.

use std::path::Path;

use anyhow::anyhow;
use plotters::coord::combinators::{BindKeyPoints, LogCoord, WithKeyPoints};
use plotters::prelude::*;

/// `rrt` and `prm` as the harness draws them; the segment test and the nearest queries, which
/// are not planners, in greys.
const RRT: RGBColor = RGBColor(0x21, 0x71, 0xb5);
const PRM: RGBColor = RGBColor(0x23, 0x8b, 0x45);
const GREYS: [RGBColor; 3] = [
    RGBColor(0x00, 0x00, 0x00),
    RGBColor(0x55, 0x55, 0x55),
    RGBColor(0x99, 0x99, 0x99),
];

/// A line: its legend text, its colour and its (size, median ns) points.
pub struct Line {
    pub label: String,
    pub colour: RGBColor,
    pub points: Vec<(f64, f64)>,
}

/// The lines of the families `scaling/<kind>/<n>` and `nearest/<kind>/<n>` in `by_id`.
pub fn lines(by_id: &std::collections::BTreeMap<&str, f64>, family: &str) -> Vec<Line> {
    let mut kinds: Vec<&str> = by_id
        .keys()
        .filter_map(|id| {
            id.strip_prefix(family)?
                .strip_prefix('/')?
                .split('/')
                .next()
        })
        .collect();
    kinds.dedup();
    let mut greys = GREYS.iter().cycle();
    kinds
        .into_iter()
        .map(|kind| {
            let mut points: Vec<(f64, f64)> = by_id
                .iter()
                .filter_map(|(id, &ns)| {
                    let n = id.strip_prefix(&format!("{family}/{kind}/"))?;
                    Some((n.parse().ok()?, ns))
                })
                .collect();
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            let (label, colour) = match kind {
                "rrt" => ("rrt (to the first solution)".to_string(), RRT),
                "prm" => ("prm (to the first solution)".to_string(), PRM),
                other => (format!("{family}/{other}"), *greys.next().expect("cycles")),
            };
            Line {
                label,
                colour,
                points,
            }
        })
        .collect()
}

/// A log axis over `lo..hi` labelled at 1, 2 and 5 times each power of ten.
fn log_axis(lo: f64, hi: f64) -> WithKeyPoints<LogCoord<f64>> {
    let mut bold = Vec::new();
    let mut power = 10f64.powf(lo.log10().floor());
    while power <= hi {
        bold.extend(
            [1.0, 2.0, 5.0]
                .map(|m| m * power)
                .into_iter()
                .filter(|v| *v >= lo && *v <= hi),
        );
        power *= 10.0;
    }
    (lo..hi).log_scale().with_key_points(bold)
}

fn tick(v: f64) -> String {
    if v >= 1.0 && (v - v.round()).abs() < 1e-9 {
        format!("{}", v.round() as i64)
    } else {
        format!("{v}")
    }
}

/// Draws `lines` on log-log axes into `file`, times in µs.
pub fn draw(file: &Path, caption: &str, x_desc: &str, lines: &[Line]) -> anyhow::Result<()> {
    let err = |e: &dyn std::fmt::Debug| anyhow!("drawing {} failed: {e:?}", file.display());
    let points = || lines.iter().flat_map(|l| l.points.iter());
    let fold = |f: fn(f64, f64) -> f64, start: f64, get: fn(&(f64, f64)) -> f64| {
        points().map(get).fold(start, f)
    };
    let (x0, x1) = (
        fold(f64::min, f64::INFINITY, |p| p.0),
        fold(f64::max, 0.0, |p| p.0),
    );
    let (y0, y1) = (
        fold(f64::min, f64::INFINITY, |p| p.1 / 1000.0),
        fold(f64::max, 0.0, |p| p.1 / 1000.0),
    );
    if !(x0.is_finite() && y0.is_finite() && x0 > 0.0 && y0 > 0.0) {
        return Err(anyhow!("no points to draw in {}", file.display()));
    }
    let root = SVGBackend::new(file, (900, 500)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(log_axis(x0 / 1.5, x1 * 1.5), log_axis(y0 / 1.5, y1 * 1.5))
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 15))
        .x_desc(x_desc)
        .y_desc("median time (µs, log scale)")
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .draw()
        .map_err(|e| err(&e))?;
    for line in lines {
        let scaled: Vec<(f64, f64)> = line.points.iter().map(|&(x, y)| (x, y / 1000.0)).collect();
        let style = line.colour.stroke_width(2);
        chart
            .draw_series(LineSeries::new(scaled.iter().copied(), style))
            .map_err(|e| err(&e))?
            .label(line.label.clone())
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], style));
        chart
            .draw_series(
                scaled
                    .iter()
                    .map(|&p| Circle::new(p, 3, line.colour.filled())),
            )
            .map_err(|e| err(&e))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font(("sans-serif", 13))
        .draw()
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))
}
