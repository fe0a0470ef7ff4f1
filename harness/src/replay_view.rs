//! `harness replay ... --html FILE`: one trial played back decision by decision, in one
//! self-contained HTML page (inline script and style, nothing fetched, opens from `file://`).
//!
//! Design choice: the page is a fixed template (`replay_view.html`, compiled in) and one JSON
//! document of the trial: the map in the external protocol's problem format, the planner's
//! events ([`planner_core::trace`]), the row's counts, the path and the judge's verdict, and, when
//! the trace holds DCCPPA's local steps, its κ field on a grid at the threshold they name; where
//! obstacles move (the map then gives the top speed and how each obstacle moves from where it
//! draws it, at t = 0), the time at each point of the path, so the page can play the trial in
//! time. Rust only serialises; everything shown is computed by the page from that document, so
//! what the page counts can be checked against the row.

use planner_core::{Event, Pose, Problem};
use serde_json::{Value, json};

use crate::trial::run_traced_trial;
use crate::trial::{TracedTrial, TrialInput};
use anyhow::Context;
use results::directory::write_atomically;
use results::record::{TrialRecord, TrialStatus};
use results::views::{MAX_VIEW_EVENTS, VIEWS_DIR, View};
use std::io::Write;
use std::path::Path;

/// The page template; `TITLE`, `HEADING` and `TRIAL_JSON` are filled in.
const TEMPLATE: &str = include_str!("replay_view.html");

/// Cells per side of the κ grid drawn for DCCPPA.
const KAPPA_CELLS: usize = 120;

/// Everything the page shows of one trial.
pub struct TrialView<'a> {
    /// Scenario name.
    pub scenario: &'a str,
    /// Planner label.
    pub planner: &'a str,
    /// The problem as planned.
    pub problem: &'a Problem,
    /// The trial's row.
    pub record: &'a TrialRecord,
    /// The planner's events, in order.
    pub events: &'a [Event],
    /// The returned path's poses.
    pub path: &'a [Pose],
    /// The points it is drawn through (along its curves for a curved path: `paths.csv`'s).
    pub drawn: Vec<Pose>,
    /// The time at each drawn point as the judge drives the path, where time matters.
    pub times: Option<Vec<f64>>,
    /// The judge's reason for rejecting the path.
    pub verdict: Option<judge::Violation>,
}

/// The κ threshold a DCCPPA trace compared its local steps with (the page then shades κ and
/// draws its contour); `None` for other planners' traces.
fn kappa_threshold(events: &[Event]) -> Option<f64> {
    events.iter().find_map(|e| match e {
        Event::LocalStep { threshold, .. } => Some(*threshold),
        _ => None,
    })
}

/// The page of a traced trial: its row, its path and the judge's verdict on it, its events.
pub fn trial_page(input: &TrialInput<'_>, traced: &TracedTrial) -> anyhow::Result<String> {
    let outcome = &traced.outcome;
    let solved = traced.result.record.status == TrialStatus::Solved;
    let verdict = solved
        .then(|| crate::trial::verdict(input.spec, outcome).err())
        .flatten();
    page(&TrialView {
        scenario: input.scenario,
        planner: input.planner_label,
        problem: input.problem,
        record: &traced.result.record,
        events: &traced.events,
        path: &outcome.path,
        drawn: crate::trial::drawn_poses(outcome),
        times: crate::trial::drawn_times(input.spec, outcome),
        verdict,
    })
}

/// Where a page holds its trial document: the inside of this script element.
const DOCUMENT_OPEN: &str = r#"<script type="application/json" id="trial">"#;

/// The trial document a page written by [`page`] embeds, for tools and tests that read it back.
pub fn embedded_document(page: &str) -> Option<Value> {
    let start = page.find(DOCUMENT_OPEN)? + DOCUMENT_OPEN.len();
    let end = start + page[start..].find("</script>")?;
    serde_json::from_str(&page[start..end]).ok()
}

/// The page of `view`.
pub fn page(view: &TrialView<'_>) -> anyhow::Result<String> {
    let document = trial_json(view)?;
    // Inside a script element, "</" would end it: JSON may write "/" as "\/".
    let embedded = document.replace("</", "<\\/");
    let r = view.record;
    let title = format!("{} on {}, trial {}", view.planner, view.scenario, r.trial);
    // Written here, not by the page's script: the seed is a 64-bit integer, which a JavaScript
    // number would round past 2^53.
    let heading = format!(
        "{title} (seed {}): {}{}",
        r.seed,
        status_word(r.status),
        r.failure
            .as_ref()
            .map(|f| format!(" ({f})"))
            .unwrap_or_default()
    );
    Ok(TEMPLATE
        .replacen("TITLE", &html_escape(&title), 1)
        .replacen("HEADING", &html_escape(&heading), 1)
        .replacen("TRIAL_JSON", &embedded, 1))
}

fn status_word(status: TrialStatus) -> &'static str {
    match status {
        TrialStatus::Solved => "solved",
        TrialStatus::Failed => "failed",
    }
}

/// A 64-bit integer as the page document holds it: a string, exact at any size (a JavaScript
/// number holds 53 bits).
fn exact(n: u64) -> Value {
    Value::String(n.to_string())
}

/// The trial as the page reads it.
fn trial_json(view: &TrialView<'_>) -> anyhow::Result<String> {
    let problem: Value = serde_json::from_str(&external::protocol::problem_json(view.problem))?;
    let r = view.record;
    let xy = |poses: &[Pose]| -> Vec<[f64; 2]> {
        poses.iter().map(|p| [p.position.x, p.position.y]).collect()
    };
    let document = json!({
        "scenario": view.scenario,
        "planner": view.planner,
        "trial": exact(r.trial),
        "seed": exact(r.seed),
        "problem": problem,
        "row": {
            "status": r.status,
            "failure": r.failure.as_ref().map(ToString::to_string),
            "samples": r.samples.map(exact),
            "vertices": exact(r.vertices),
            "edges": exact(r.edges),
            "collision_checks": r.collision_checks.map(exact),
            "path_nodes": r.path_nodes.map(exact),
            "valid": r.valid,
        },
        "events": event_table(rounded(serde_json::to_value(view.events)?)),
        "path": rounded(serde_json::to_value(xy(&view.drawn))?),
        "path_poses": rounded(serde_json::to_value(xy(view.path))?),
        "verdict": view.verdict.as_ref().map(|v| json!({
            "message": v.to_string(),
            "segment": v.place(),
            "time": match v {
                judge::Violation::MovingCollision { time, .. } => Some(*time),
                _ => None,
            },
        })),
        "kappa": kappa_threshold(view.events).map(|t| kappa_grid(view.problem, t)),
        "times": view.times.as_ref().map(|t| rounded(json!(t))),
    });
    Ok(serde_json::to_string(&document)?)
}

/// κ at the centres of a [`KAPPA_CELLS`]-square grid over the bounds, row by row from the
/// bottom, one character a cell ([`kappa_level`]).
fn kappa_grid(problem: &Problem, threshold: f64) -> Value {
    let field = dccppa::KappaField::new(problem.world.obstacles());
    let bounds = problem.world.bounds();
    let size = bounds.max - bounds.min;
    let n = KAPPA_CELLS;
    let levels: String = (0..n * n)
        .map(|k| {
            let (i, j) = (k % n, k / n);
            let at = bounds.min
                + planner_core::DVec2::new(
                    (i as f64 + 0.5) * size.x / n as f64,
                    (j as f64 + 0.5) * size.y / n as f64,
                );
            char::from(KAPPA_ALPHABET[kappa_level(field.at(at), threshold)])
        })
        .collect();
    json!({ "threshold": threshold, "nx": n, "ny": n, "levels": levels })
}

/// The characters of κ's 64 levels, level 0 first.
const KAPPA_ALPHABET: &[u8; 64] =
    b"0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz-_";

/// κ as one of 64 levels of [0, 2 × threshold] (the page shades anything past 2× the threshold
/// alike): 0 to 31 at or below the threshold, 32 to 63 above it, so the page's contour (level
/// 32 and up) is the exact comparison, and its shading within 1/64 of the range.
fn kappa_level(kappa: f64, threshold: f64) -> usize {
    let bucket = |x: f64| ((x * 32.0).floor().max(0.0) as usize).min(31);
    if kappa > threshold {
        32 + bucket((kappa - threshold) / threshold)
    } else {
        bucket(kappa / threshold)
    }
}

/// Events as the page holds them: `{"shapes": [[name, key, ...], ...], "rows": [[shape, value,
/// ...], ...]}`, each event a row of its values in the order of its shape's keys, its shape
/// naming the event. Key and event names would otherwise be most of an event's bytes.
/// [`events_of`] reads it back.
fn event_table(events: Value) -> Value {
    let mut shapes: Vec<Vec<Value>> = Vec::new();
    let rows: Vec<Value> = match events {
        Value::Array(events) => events
            .into_iter()
            .map(|e| event_row(e, &mut shapes))
            .collect(),
        _ => Vec::new(),
    };
    json!({ "shapes": shapes, "rows": rows })
}

fn event_row(event: Value, shapes: &mut Vec<Vec<Value>>) -> Value {
    let Value::Object(mut fields) = event else {
        return json!([]);
    };
    let name = fields.remove("event").unwrap_or(Value::Null);
    let shape: Vec<Value> = std::iter::once(name)
        .chain(fields.keys().map(|k| json!(k)))
        .collect();
    let index = shapes.iter().position(|s| *s == shape).unwrap_or_else(|| {
        shapes.push(shape);
        shapes.len() - 1
    });
    std::iter::once(json!(index))
        .chain(fields.into_iter().map(|(_, v)| v))
        .collect()
}

/// The events of a page's trial document as objects, as the page's script reads them from
/// [`event_table`]'s rows.
pub fn events_of(document: &Value) -> Vec<Value> {
    let shapes = document["events"]["shapes"].as_array();
    let rows = document["events"]["rows"].as_array();
    let (Some(shapes), Some(rows)) = (shapes, rows) else {
        return Vec::new();
    };
    rows.iter()
        .filter_map(|row| {
            let row = row.as_array()?;
            let shape = shapes.get(usize::try_from(row.first()?.as_u64()?).ok()?)?;
            let (name, keys) = shape.as_array()?.split_first()?;
            let fields = keys.iter().zip(&row[1..]);
            let mut event: serde_json::Map<String, Value> = fields
                .filter_map(|(k, v)| Some((k.as_str()?.to_string(), v.clone())))
                .collect();
            event.insert("event".to_string(), name.clone());
            Some(Value::Object(event))
        })
        .collect()
}

/// Every number of `value` to 5 decimals: the view draws them, and a trial of 10⁴ events then
/// stays well under 2 MB.
fn rounded(value: Value) -> Value {
    match value {
        Value::Number(n) if n.is_f64() => json!(round_to(n.as_f64().unwrap_or(0.0), 1e5)),
        Value::Array(items) => Value::Array(items.into_iter().map(rounded).collect()),
        Value::Object(map) => {
            Value::Object(map.into_iter().map(|(k, v)| (k, rounded(v))).collect())
        }
        other => other,
    }
}

fn round_to(x: f64, scale: f64) -> f64 {
    if x.is_finite() {
        (x * scale).round() / scale
    } else {
        x
    }
}

fn html_escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
/// Replays `input` traced and writes its page to `dir/views/name`, unless it recorded no events
/// or more than [`MAX_VIEW_EVENTS`] (`results::views`).
pub fn write_view(dir: &Path, name: &str, input: &TrialInput<'_>) -> anyhow::Result<View> {
    let traced = run_traced_trial(input);
    let events = traced.events.len() as u64;
    let file = if events == 0 || events > MAX_VIEW_EVENTS {
        None
    } else {
        let page = trial_page(input, &traced)?;
        let views = dir.join(VIEWS_DIR);
        std::fs::create_dir_all(&views)
            .with_context(|| format!("cannot create {}", views.display()))?;
        write_atomically(&views, name, |out| Ok(out.write_all(page.as_bytes())?))?;
        Some(format!("{VIEWS_DIR}/{name}"))
    };
    Ok(View {
        scenario: input.scenario.to_string(),
        planner: input.planner_label.to_string(),
        events,
        file,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The table holds each event's fields in rows of shared shapes and reads back to the same
    /// objects, in order.
    #[test]
    fn events_read_back_from_their_table_as_written() {
        let events = json!([
            {"event": "sample", "at": [1.0, 2.0]},
            {"event": "check", "from": [1.0, 2.0], "to": [3.0, 4.0], "free": true,
             "shape": "segment"},
            {"event": "sample", "at": [5.5, 6.0]},
            {"event": "round", "at": [0.0, 0.0], "t": 0.5},
        ]);
        let document = json!({ "events": event_table(events.clone()) });
        assert_eq!(document["events"]["shapes"].as_array().unwrap().len(), 3);
        assert_eq!(document["events"]["shapes"][0], json!(["sample", "at"]));
        assert_eq!(document["events"]["rows"][2], json!([0, [5.5, 6.0]]));
        assert_eq!(Value::Array(events_of(&document)), events);
    }

    /// κ's level is above 31 exactly when κ exceeds the threshold, rises with κ, and stays
    /// within 0 to 63 for κ of 0, past twice the threshold and infinite.
    #[test]
    fn kappa_levels_split_exactly_at_the_threshold() {
        let threshold = 0.5;
        assert_eq!(kappa_level(threshold, threshold), 31);
        assert_eq!(kappa_level(threshold + 1e-12, threshold), 32);
        assert_eq!(kappa_level(0.0, threshold), 0);
        assert_eq!(kappa_level(2.0 * threshold, threshold), 63);
        assert_eq!(kappa_level(f64::INFINITY, threshold), 63);
        let levels: Vec<usize> = (0..=400)
            .map(|i| kappa_level(f64::from(i) * 0.005, threshold))
            .collect();
        assert!(levels.windows(2).all(|w| w[0] <= w[1]));
        assert_eq!(levels[100], 31);
        assert_eq!(levels[101], 32);
    }
}
