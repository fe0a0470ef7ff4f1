//! SVG charts of a report, drawn with plotters: maps, DCCPPA's construction, Table III as bars,
//! box plots, overlaid paths, anytime planners' convergence and sweeps.
//!
//! Design choices: every chart has a caption, axis descriptions with units and a legend in its
//! own strip; a planner's colour is a function of its label alone ([`planner_colour`]), so it is
//! the same in every chart of every results folder whatever the experiment's order, and every
//! colour keeps a contrast of at least 3:1 against the white background.

use std::path::Path;

use anyhow::anyhow;
use plotters::coord::Shift;
use plotters::coord::combinators::{BindKeyPoints, LogCoord, WithKeyPoints};
use plotters::prelude::*;

mod arena;
mod compact;
mod distributions;
mod lines;
mod maps;
mod scatter;

pub use arena::{BudgetLine, BudgetPanel, BudgetPoint, arena};
pub use distributions::{
    Bars, BoxSeries, BoxStats, DOT_PLOT_BELOW, Estimate, RateSeries, Table3Panel, box_plot, rates,
    table3_panels,
};
pub use lines::{Convergence, Reference, SweepLine, SweepPoint, convergence, sweep};
pub use maps::{DrawnPath, PlannerPaths, dccppa_construction, paths_overlay, scenario_map};
pub use scatter::{EffortPoint, Quartiles, effort_quality};

/// The registered planners' colours: a hue per family (DCCPPA orange, RRT blue, RRT-Connect
/// magenta, RRT* purple, PRM green, PRM* ochre, references grey and black), darker for the
/// as-coded version, lighter for the Dubins one.
const NAMED: [(&str, RGBColor); 16] = [
    ("dccppa-code", RGBColor(0x8c, 0x2d, 0x04)),
    ("dccppa", RGBColor(0xe6, 0x55, 0x0d)),
    ("dccppa-dubins", RGBColor(0xc2, 0x41, 0x0c)),
    ("rrt-code", RGBColor(0x08, 0x30, 0x6b)),
    ("rrt", RGBColor(0x21, 0x71, 0xb5)),
    ("rrt-dubins", RGBColor(0x3a, 0x86, 0xc8)),
    ("rrt-connect", RGBColor(0xc5, 0x1b, 0x7d)),
    ("rrt-connect-dubins", RGBColor(0xd0, 0x55, 0x9b)),
    ("rrt-star", RGBColor(0x6a, 0x3d, 0x9a)),
    ("rrt-star-dubins", RGBColor(0x8b, 0x64, 0xb8)),
    ("prm-code", RGBColor(0x00, 0x44, 0x1b)),
    ("prm", RGBColor(0x23, 0x8b, 0x45)),
    ("prm-dubins", RGBColor(0x2e, 0x9a, 0x50)),
    ("prm-star", RGBColor(0x8a, 0x65, 0x00)),
    ("grid-astar", RGBColor(0x4d, 0x4d, 0x4d)),
    ("visibility", RGBColor(0x00, 0x00, 0x00)),
];

/// Colours for labels that name no registered planner (a user's own), picked by a hash of the
/// label: Okabe-Ito and Tol colours dark enough for a white background.
const OTHERS: [RGBColor; 8] = [
    RGBColor(0x00, 0x72, 0xb2),
    RGBColor(0xd5, 0x5e, 0x00),
    RGBColor(0x00, 0x9e, 0x73),
    RGBColor(0xcc, 0x79, 0xa7),
    RGBColor(0x88, 0x22, 0x55),
    RGBColor(0x33, 0x22, 0x88),
    RGBColor(0x11, 0x77, 0x33),
    RGBColor(0xaa, 0x44, 0x99),
];

/// How far a variant of a registered planner with a non-numeric suffix (`rrt-star-first`) moves
/// from its base colour: toward black (negative) or white (positive), picked by a hash.
const SHADES: [f64; 6] = [-0.35, 0.35, -0.2, 0.25, 0.45, -0.1];

/// The colour of a variant of `base` whose suffix is ` key=value` with a number: its place among
/// values (monotone in the value's logarithm) turns the hue up to 45° either way and darkens the
/// smaller values, so the values of one sweep get distinct colours of the base's family, in order.
fn numeric_variant(base: RGBColor, rest: &str) -> Option<RGBColor> {
    let value: f64 = rest.rsplit_once('=')?.1.parse().ok()?;
    let place = if value > 0.0 {
        ((value.log2() / 3.0).tanh() + 1.0) / 2.0
    } else {
        0.0
    };
    let turned = rotate_hue(base, (place - 0.5) * 90.0);
    Some(shade(turned, -0.35 * (1.0 - place)))
}

/// `c` with its hue turned by `degrees`, saturation and value kept (HSV).
fn rotate_hue(c: RGBColor, degrees: f64) -> RGBColor {
    let Some((h, d, min)) = hsv(c) else {
        return c;
    };
    let h = (h + degrees / 60.0).rem_euclid(6.0);
    let x = d * (1.0 - ((h % 2.0) - 1.0).abs());
    let (r, g, b) = match h as u32 {
        0 => (d, x, 0.0),
        1 => (x, d, 0.0),
        2 => (0.0, d, x),
        3 => (0.0, x, d),
        4 => (x, 0.0, d),
        _ => (d, 0.0, x),
    };
    let channel = |v: f64| ((v + min) * 255.0).round() as u8;
    RGBColor(channel(r), channel(g), channel(b))
}

/// A colour's hue in sextants (0 to 6), its chroma and its smallest channel, channels in 0..1;
/// `None` for a grey, which has no hue.
fn hsv(c: RGBColor) -> Option<(f64, f64, f64)> {
    let [r, g, b] = [c.0, c.1, c.2].map(|v| f64::from(v) / 255.0);
    let (max, min) = (r.max(g).max(b), r.min(g).min(b));
    let d = max - min;
    if d == 0.0 {
        return None;
    }
    let h = if max == r {
        ((g - b) / d).rem_euclid(6.0)
    } else if max == g {
        (b - r) / d + 2.0
    } else {
        (r - g) / d + 4.0
    };
    Some((h, d, min))
}

/// The least contrast against white a drawn colour keeps (WCAG's 3:1 for graphics).
const MIN_CONTRAST: f64 = 3.0;

/// FNV-1a of a label: a stable hash, the same on every machine and in every run.
fn label_hash(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// WCAG relative luminance of a colour.
fn luminance(c: RGBColor) -> f64 {
    let channel = |v: u8| {
        let v = f64::from(v) / 255.0;
        if v <= 0.04045 {
            v / 12.92
        } else {
            ((v + 0.055) / 1.055).powf(2.4)
        }
    };
    0.2126 * channel(c.0) + 0.7152 * channel(c.1) + 0.0722 * channel(c.2)
}

/// Contrast ratio of a colour against white.
pub fn contrast_on_white(c: RGBColor) -> f64 {
    1.05 / (luminance(c) + 0.05)
}

/// `c` moved a share `t` toward black (t < 0) or white (t > 0).
fn shade(c: RGBColor, t: f64) -> RGBColor {
    let target = if t < 0.0 { 0.0 } else { 255.0 };
    let mix = |v: u8| (f64::from(v) + (target - f64::from(v)) * t.abs()).round() as u8;
    RGBColor(mix(c.0), mix(c.1), mix(c.2))
}

/// The colour of the planner labelled `label`, in every chart: a registered planner's own; a
/// variant of one (its label starts with the id and a space or `-`) a shade of it; any other a
/// colour picked by the label's hash. Darkened until it keeps [`MIN_CONTRAST`] on white.
pub fn planner_colour(label: &str) -> RGBColor {
    let base = NAMED
        .iter()
        .filter(|(id, _)| {
            label == *id
                || label
                    .strip_prefix(id)
                    .is_some_and(|rest| rest.starts_with([' ', '-']))
        })
        .max_by_key(|(id, _)| id.len());
    let mut colour = match base {
        Some((id, c)) if label == *id => *c,
        Some((id, c)) => {
            let rest = &label[id.len()..];
            numeric_variant(*c, rest)
                .unwrap_or_else(|| shade(*c, SHADES[label_hash(rest) as usize % SHADES.len()]))
        }
        None => OTHERS[label_hash(label) as usize % OTHERS.len()],
    };
    while contrast_on_white(colour) < MIN_CONTRAST {
        colour = shade(colour, -0.1);
    }
    colour
}

const OBSTACLE_FILL: RGBColor = RGBColor(0x9a, 0x9a, 0x9a);
/// An obstacle's inside: [`OBSTACLE_FILL`] at 55 % on white, opaque.
const OBSTACLE_SHADE: RGBColor = RGBColor(0xc7, 0xc7, 0xc7);

const START: RGBColor = RGBColor(0x1b, 0x9e, 0x3e);

const GOAL: RGBColor = RGBColor(0xc0, 0x1c, 0x28);

const CROSSING: RGBColor = RGBColor(0xd0, 0x00, 0x00);

/// The paper's own printed values, beside ours.
const PAPER_COLOUR: RGBColor = RGBColor(0x80, 0x80, 0x80);

const FONT: &str = "sans-serif";
/// Grid lines as the greys plotters' default black at 20 % and 10 % makes on white, but opaque,
/// so a chart's grid is one path ([`compact`]) rather than a line element each.
const BOLD_GRID: RGBColor = RGBColor(0xcc, 0xcc, 0xcc);
const LIGHT_GRID: RGBColor = RGBColor(0xe6, 0xe6, 0xe6);

/// A value axis: linear or logarithmic, for a count (integer ticks) or a measurement.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scale {
    /// Logarithmic.
    pub log: bool,
    /// The values are counts: ticks between integers stay unlabelled.
    pub counts: bool,
}

/// A tick label on a `scale` axis: [`tick`], or nothing at a count axis's fractional ticks.
fn scaled_tick(v: f64, scale: Scale) -> String {
    if scale.counts && (v - v.round()).abs() > 1e-9 {
        String::new()
    } else {
        tick(v)
    }
}

/// A logarithmic axis over `lo..hi` labelled at 1, 2 and 5 times each power of ten (only the
/// powers themselves past four decades), with light lines at the other multiples: plotters'
/// own log axis labels powers of ten only, two or three labels on most charts.
fn log_axis(lo: f64, hi: f64) -> WithKeyPoints<LogCoord<f64>> {
    let decades = (hi / lo).log10();
    let steps: &[f64] = if decades > 4.0 {
        &[1.0]
    } else {
        &[1.0, 2.0, 5.0]
    };
    let mut bold = Vec::new();
    let mut light = Vec::new();
    let mut power = 10f64.powf(lo.log10().floor());
    while power <= hi {
        for m in 1..10 {
            let v = power * f64::from(m);
            if v >= lo && v <= hi {
                if steps.contains(&f64::from(m)) {
                    bold.push(v);
                } else {
                    light.push(v);
                }
            }
        }
        power *= 10.0;
    }
    (lo..hi)
        .log_scale()
        .with_key_points(bold)
        .with_light_points(light)
}

/// A tick label: an integer without a decimal point, otherwise at most 4 significant digits
/// with trailing zeros dropped.
fn tick(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    if (v - v.round()).abs() < 1e-9 * v.abs().max(1.0) && v.abs() < 1e15 {
        return format!("{}", v.round() as i64);
    }
    let digits = (3 - v.abs().log10().floor() as i32).clamp(0, 12) as usize;
    let text = format!("{v:.digits$}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    text.to_string()
}

/// The colour as `#RRGGBB`, the form plotters writes into SVG attributes.
pub fn hex(colour: RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", colour.0, colour.1, colour.2)
}

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

fn err<E: std::fmt::Debug>(e: E) -> anyhow::Error {
    anyhow!("drawing failed: {e:?}")
}

/// Width of the legend strip for `entries`: the longest text at about 7.5 px per character at
/// the legend's 13 px font, plus the mark, within bounds.
fn legend_width(entries: &[(String, Mark)]) -> u32 {
    let longest = entries
        .iter()
        .map(|(t, _)| t.chars().count())
        .max()
        .unwrap_or(0);
    (longest as u32 * 15 / 2 + 44).clamp(90, 420)
}

/// How a legend entry is drawn.
#[derive(Clone, Copy)]
pub enum Mark {
    /// A filled square.
    Fill(RGBAColor),
    /// A filled dot.
    Dot(RGBColor),
    /// A filled triangle.
    Triangle(RGBColor),
    /// A solid line of a width.
    Line(RGBColor, u32),
    /// A dashed line of a width.
    Dashed(RGBColor, u32),
    /// A cross (a failed trial, a rejected path, a crossing).
    Cross(RGBColor),
}

/// The legend, drawn in its own strip so it never hides data.
fn side_legend(area: &Area<'_>, entries: &[(String, Mark)]) -> anyhow::Result<()> {
    let (x, mut y) = (8, 56);
    for (label, mark) in entries {
        match *mark {
            Mark::Fill(c) => area.draw(&Rectangle::new([(x, y - 6), (x + 16, y + 6)], c.filled())),
            Mark::Dot(c) => area.draw(&Circle::new((x + 8, y), 5, c.filled())),
            Mark::Triangle(c) => area.draw(&TriangleMarker::new((x + 8, y), 6, c.filled())),
            Mark::Line(c, w) => {
                area.draw(&PathElement::new([(x, y), (x + 18, y)], c.stroke_width(w)))
            }
            Mark::Dashed(c, w) => {
                area.draw(&PathElement::new([(x, y), (x + 6, y)], c.stroke_width(w)))
                    .map_err(err)?;
                area.draw(&PathElement::new(
                    [(x + 11, y), (x + 18, y)],
                    c.stroke_width(w),
                ))
            }
            Mark::Cross(c) => area.draw(&Cross::new((x + 8, y), 5, c.stroke_width(2))),
        }
        .map_err(err)?;
        area.draw(&Text::new(
            label.clone(),
            (x + 26, y - 7),
            (FONT, 13).into_font(),
        ))
        .map_err(err)?;
        y += 22;
    }
    Ok(())
}

/// A figure of `size` (without the legend) with a strip on its right as wide as the legend
/// `entries` need: (root, plot, legend).
fn with_legend<'a>(
    file: &'a Path,
    size: (u32, u32),
    entries: &[(String, Mark)],
) -> anyhow::Result<(Area<'a>, Area<'a>, Area<'a>)> {
    let width = legend_width(entries);
    let root = SVGBackend::new(file, (size.0 + width, size.1)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let (plot, side) = root.split_horizontally(size.0);
    Ok((root, plot, side))
}

/// Writes the figure `root` draws to `file`, then rewrites it lighter ([`compact::compacted`]).
fn finish(root: Area<'_>, file: &Path) -> anyhow::Result<()> {
    root.present().map_err(err)?;
    drop(root);
    let svg = std::fs::read_to_string(file)
        .map_err(|e| anyhow!("reading back {}: {e}", file.display()))?;
    std::fs::write(file, compact::compacted(&svg))
        .map_err(|e| anyhow!("writing {}: {e}", file.display()))
}

fn plural(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

/// A value axis that covers `values` (positive for a log axis) with a little margin.
fn value_range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite() && (!log || *v > 0.0))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return if log { (0.1, 10.0) } else { (0.0, 1.0) };
    }
    if log {
        (lo / 1.6, hi * 1.6)
    } else {
        let pad = ((hi - lo) * 0.06).max(hi.abs() * 0.05).max(1e-9);
        ((lo - pad).min(0.0_f64.max(lo - pad)), hi + pad)
    }
}

/// Whether a metric's values span enough orders of magnitude to need a log axis.
pub fn needs_log(values: impl Iterator<Item = f64>) -> bool {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    lo > 0.0 && hi / lo > 50.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn registered_planners_have_distinct_colours_with_contrast() {
        for (k, (id, colour)) in NAMED.iter().enumerate() {
            assert_eq!(
                planner_colour(id),
                *colour,
                "{id} is drawn in its own colour"
            );
            assert!(contrast_on_white(*colour) >= MIN_CONTRAST, "{id}");
            assert!(
                NAMED[..k].iter().all(|(_, c)| c != colour),
                "{id} repeats a colour"
            );
        }
        assert!(OTHERS.iter().all(|c| contrast_on_white(*c) >= MIN_CONTRAST));
    }

    #[test]
    fn variants_shade_their_base_and_every_colour_keeps_contrast() {
        let variants = [
            "rrt step=0.5",
            "rrt step=1",
            "rrt-star-first",
            "dccppa threshold=8",
        ];
        for label in variants.iter().chain(&["my-planner", "external"]) {
            let colour = planner_colour(label);
            assert!(contrast_on_white(colour) >= MIN_CONTRAST, "{label}");
            assert_eq!(planner_colour(label), colour, "a label's colour is stable");
        }
        // A variant is not its base, and the values of one sweep differ, darker to lighter.
        let sweep = [
            "dccppa threshold=0.5",
            "dccppa threshold=2",
            "dccppa threshold=8",
        ];
        let shades: Vec<f64> = sweep.iter().map(|l| luminance(planner_colour(l))).collect();
        assert!(shades.windows(2).all(|w| w[0] < w[1]), "{shades:?}");
        assert_ne!(planner_colour("rrt step=0.5"), planner_colour("rrt"));
        assert_ne!(planner_colour("rrt step=0.5"), planner_colour("rrt step=1"));
        // The longest registered prefix decides: `rrt-star-first` is a shade of RRT*'s purple
        // (the same hue), not of RRT's blue.
        let hue_of = |label: &str| hue(planner_colour(label));
        assert!((hue_of("rrt-star-first") - hue_of("rrt-star")).abs() < 3.0);
        assert!((hue_of("rrt-star-first") - hue_of("rrt")).abs() > 30.0);
    }

    /// The HSV hue of a colour, degrees.
    fn hue(c: RGBColor) -> f64 {
        hsv(c).expect("a coloured planner").0 * 60.0
    }

    #[test]
    fn ticks_print_integers_plainly_and_trim_zeros() {
        assert_eq!(tick(1000.0), "1000");
        assert_eq!(tick(2.5), "2.5");
        assert_eq!(tick(0.125), "0.125");
        assert_eq!(tick(1.05), "1.05");
        assert_eq!(tick(0.0), "0");
    }
}
