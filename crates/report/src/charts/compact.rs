//! An SVG as plotters writes it, lighter: each run of consecutive opaque strokes of one colour
//! and width (lines, polylines, unfilled rectangles) becomes one `<path>`, and each run of
//! opaque filled rectangles and polygons of one colour one filled `<path>`, with a subpath per
//! element.
//!
//! Design choice: only opaque elements merge, and only neighbours, so the picture is the same:
//! drawing order is kept, and where opaque shapes of one colour overlap the result is that
//! colour however many times it is painted (translucent ones would darken, so they stay apart).
//! A filled path paints by the nonzero rule, so every filled subpath turns the same way (a
//! polygon turning the other way is written backwards): where two overlap, their windings add
//! and the overlap stays filled, as when each was painted alone.
//! plotters writes one element a line; any line this does not recognise is kept as it is. A
//! dashed line of a thousand dashes is then one element, not a thousand.

use std::fmt::Write;

/// What one recognised element becomes: the style its run shares and its subpath.
#[derive(Debug, PartialEq)]
struct Piece {
    style: Style,
    subpath: String,
}

/// The style a run of merged elements shares.
#[derive(Debug, PartialEq, Clone)]
enum Style {
    /// An opaque stroke: colour and width.
    Stroke(String, String),
    /// An opaque fill: colour.
    Fill(String),
}

/// `svg` with runs of mergeable neighbours as single paths.
pub fn compacted(svg: &str) -> String {
    let mut out = String::with_capacity(svg.len());
    let mut run: Option<(Style, String)> = None;
    for line in svg.lines() {
        match piece(line) {
            Some(p) => match &mut run {
                Some((style, d)) if *style == p.style => d.push_str(&p.subpath),
                _ => {
                    flush(&mut out, run.take());
                    run = Some((p.style, p.subpath));
                }
            },
            None => {
                flush(&mut out, run.take());
                out.push_str(line);
                out.push('\n');
            }
        }
    }
    flush(&mut out, run);
    out
}

fn flush(out: &mut String, run: Option<(Style, String)>) {
    let Some((style, d)) = run else { return };
    let _ = match style {
        Style::Stroke(colour, width) => writeln!(
            out,
            r#"<path fill="none" stroke="{colour}" stroke-width="{width}" d="{d}"/>"#
        ),
        Style::Fill(colour) => writeln!(out, r#"<path fill="{colour}" d="{d}"/>"#),
    };
}

/// The element on `line` as a piece of a path, if it is one plotters writes opaque.
fn piece(line: &str) -> Option<Piece> {
    let (name, attributes) = element(line)?;
    let get = |key: &str| attribute(attributes, key);
    if get("opacity")? != "1" {
        return None;
    }
    match name {
        "polyline" if get("fill")? == "none" => {
            let points = get("points")?.trim();
            Some(Piece {
                style: Style::Stroke(get("stroke")?.to_string(), get("stroke-width")?.to_string()),
                subpath: format!("M{points}"),
            })
        }
        "line" => Some(Piece {
            style: Style::Stroke(get("stroke")?.to_string(), get("stroke-width")?.to_string()),
            subpath: format!(
                "M{},{} {},{}",
                get("x1")?,
                get("y1")?,
                get("x2")?,
                get("y2")?
            ),
        }),
        "polygon" if get("fill")? != "none" => {
            let points = get("points")?;
            Some(Piece {
                style: Style::Fill(get("fill")?.to_string()),
                subpath: format!("M{}z", turning_as_rectangles(points)?.join(" ")),
            })
        }
        "rect" => {
            let (x, y, w, h) = (get("x")?, get("y")?, get("width")?, get("height")?);
            let subpath = format!("M{x},{y}h{w}v{h}h-{w}z");
            let style = match (get("fill")?, get("stroke")?) {
                ("none", "none") => return None,
                ("none", colour) => Style::Stroke(
                    colour.to_string(),
                    get("stroke-width").unwrap_or("1").into(),
                ),
                (colour, "none") => Style::Fill(colour.to_string()),
                _ => return None,
            };
            Some(Piece { style, subpath })
        }
        _ => None,
    }
}

/// A polygon's `x,y` points in the order that turns as [`piece`]'s rectangles do (clockwise on
/// the screen, y down: a positive shoelace sum).
fn turning_as_rectangles(points: &str) -> Option<Vec<&str>> {
    let mut pairs: Vec<&str> = points.split_whitespace().collect();
    let xy: Vec<(f64, f64)> = pairs
        .iter()
        .map(|p| {
            let (x, y) = p.split_once(',')?;
            Some((x.parse().ok()?, y.parse().ok()?))
        })
        .collect::<Option<_>>()?;
    let twice_area: f64 = xy
        .iter()
        .zip(xy.iter().cycle().skip(1))
        .map(|(a, b)| a.0 * b.1 - b.0 * a.1)
        .sum();
    if twice_area < 0.0 {
        pairs.reverse();
    }
    Some(pairs)
}

/// A self-closing element alone on its line: its name and attribute text.
fn element(line: &str) -> Option<(&str, &str)> {
    let inner = line.strip_prefix('<')?.strip_suffix("/>")?;
    let (name, attributes) = inner.split_once(' ')?;
    Some((name, attributes))
}

/// The value of attribute `key` in `attributes` (`key="value"` pairs).
fn attribute<'a>(attributes: &'a str, key: &str) -> Option<&'a str> {
    let mut rest = attributes;
    while let Some((name, after)) = rest.split_once("=\"") {
        let (value, tail) = after.split_once('"')?;
        if name.trim() == key {
            return Some(value);
        }
        rest = tail;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    const DASHES: &str = concat!(
        r##"<polyline fill="none" opacity="1" stroke="#2171B5" stroke-width="1" "##,
        "points=\"1,2 3,4 \"/>\n",
        r##"<polyline fill="none" opacity="1" stroke="#2171B5" stroke-width="1" "##,
        "points=\"5,6 7,8 \"/>\n",
        r##"<line opacity="1" stroke="#2171B5" stroke-width="1" "##,
        "x1=\"9\" y1=\"10\" x2=\"11\" y2=\"12\"/>\n",
    );

    /// Neighbouring opaque strokes of one style become one path through the same points.
    #[test]
    fn dashes_of_one_line_become_one_path() {
        assert_eq!(
            compacted(DASHES),
            "<path fill=\"none\" stroke=\"#2171B5\" stroke-width=\"1\" \
             d=\"M1,2 3,4M5,6 7,8M9,10 11,12\"/>\n"
        );
    }

    /// Rectangles become closed subpaths; outlines and fills of each colour merge apart.
    #[test]
    fn rectangles_become_closed_subpaths_by_style() {
        let svg = concat!(
            r##"<rect x="0" y="0" width="10" height="5" "##,
            r##"opacity="1" fill="#DDDDDD" stroke="none"/>"##,
            "\n",
            r##"<rect x="20" y="0" width="1" height="8" "##,
            r##"opacity="1" fill="#DDDDDD" stroke="none"/>"##,
            "\n",
            r##"<rect x="30" y="2" width="4" height="1" "##,
            r##"opacity="1" fill="none" stroke="#9A9A9A"/>"##,
            "\n",
        );
        assert_eq!(
            compacted(svg),
            "<path fill=\"#DDDDDD\" d=\"M0,0h10v5h-10zM20,0h1v8h-1z\"/>\n\
             <path fill=\"none\" stroke=\"#9A9A9A\" stroke-width=\"1\" d=\"M30,2h4v1h-4z\"/>\n"
        );
    }

    /// Polygons join the fills of their colour, each turning as a rectangle does: one drawn the
    /// other way round is written backwards.
    #[test]
    fn polygons_join_fills_turning_one_way() {
        let svg = concat!(
            r##"<rect x="0" y="0" width="2" height="2" "##,
            r##"opacity="1" fill="#C7C7C7" stroke="none"/>"##,
            "\n",
            r##"<polygon opacity="1" fill="#C7C7C7" points="0,0 4,0 4,4 "/>
<polygon opacity="1" fill="#C7C7C7" points="0,0 4,4 4,0 "/>
<polygon opacity="0.5" fill="#C7C7C7" points="0,0 4,4 4,0 "/>
"##,
        );
        let out = compacted(svg);
        let lines: Vec<&str> = out.lines().collect();
        assert_eq!(
            lines[0],
            "<path fill=\"#C7C7C7\" d=\"M0,0h2v2h-2zM0,0 4,0 4,4zM4,0 4,4 0,0z\"/>"
        );
        assert!(lines[1].starts_with("<polygon opacity=\"0.5\""));
        assert_eq!(lines.len(), 2);
    }

    /// Translucent elements, other colours or widths, and anything unrecognised end a run and
    /// are kept as written, in order.
    #[test]
    fn translucent_and_unknown_elements_stay_and_keep_the_order() {
        let translucent = concat!(
            r##"<polyline fill="none" opacity="0.3" stroke="#2171B5" "##,
            r##"stroke-width="2" points="0,0 1,1 "/>"##
        );
        let wider = concat!(
            r##"<line opacity="1" stroke="#2171B5" stroke-width="2" "##,
            r##"x1="0" y1="0" x2="1" y2="1"/>"##
        );
        let text = "<text x=\"1\" y=\"2\">\nlabel\n</text>";
        let svg = format!("{DASHES}{translucent}\n{text}\n{DASHES}{wider}\n");
        let out = compacted(&svg);
        let lines: Vec<&str> = out.lines().collect();
        assert_eq!(lines.len(), 7, "{out}");
        assert!(lines[0].starts_with("<path"));
        assert_eq!(lines[1], translucent);
        assert_eq!(&lines[2..5], ["<text x=\"1\" y=\"2\">", "label", "</text>"]);
        assert!(lines[5].starts_with("<path"));
        assert!(lines[6].starts_with("<path") && lines[6].contains("stroke-width=\"2\""));
    }
}
