//! The rows of `trials.csv` and `paths.csv`, exactly as `docs/formats.md` fixes their columns.
//!
//! Design choice: a row is a plain serde struct whose field order is the column order, so the
//! CSV header, the writer, the reader used by `merge` and the resume journal can never disagree.
//! Numbers are written in Rust's shortest round-trip form, so a value read back and written again
//! is byte-identical.

use crate::{Failure, StoppedBy};
use serde::{Deserialize, Serialize};

/// The `status` column: whether the planner claims a solution (the `valid` column says whether
/// the judge agrees).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrialStatus {
    /// The planner returned a path it calls a solution.
    Solved,
    /// The planner gave up; the `failure` column says why.
    Failed,
}

/// One row of `trials.csv`: one (scenario, planner, trial).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrialRecord {
    /// Scenario name.
    pub scenario: String,
    /// Planner label (its id unless the experiment renamed it).
    pub planner: String,
    /// Trial index, from 0.
    pub trial: u64,
    /// The trial's seed, `trial_seed(master, trial)`.
    pub seed: u64,
    /// `solved` or `failed`.
    pub status: TrialStatus,
    /// Why it failed (`budget`, `no_sample`, `disconnected`, `timeout`, `panic: ...`,
    /// `unsupported: ...`); empty when solved.
    pub failure: Option<Failure>,
    /// What ended planning ([`StoppedBy`]: `solution`, a limit's kind, `time_limit` or
    /// `failure`). Absent in files written before it existed.
    #[serde(default)]
    pub stopped_by: Option<StoppedBy>,
    /// The count the planner's own publication reports.
    pub reported_nodes: u64,
    /// Points in the returned path; empty without one (a failed trial).
    pub path_nodes: Option<u64>,
    /// Path length; empty without a path.
    pub path_length: Option<f64>,
    /// Samples drawn; empty when the planner did not say (a run imported from OMPL).
    pub samples: Option<u64>,
    /// Vertices of the planner's structure.
    pub vertices: u64,
    /// Edges stored.
    pub edges: u64,
    /// Collision queries; empty when the planner did not say.
    pub collision_checks: Option<u64>,
    /// Main-loop iterations; empty when the planner did not say.
    pub iterations: Option<u64>,
    /// The independent validator's verdict on the path.
    pub valid: bool,
    /// Smallest distance from the path to an obstacle.
    pub min_clearance: Option<f64>,
    /// Largest heading change between segments, degrees.
    pub max_turn_deg: Option<f64>,
    /// Largest discrete (Menger) curvature.
    pub max_curvature: Option<f64>,
    /// Largest paper κ over the path's points.
    pub paper_kappa_max: Option<f64>,
    /// The paper's objective J with the experiment's β.
    pub objective_j: Option<f64>,
    /// CPU time of the planning thread during `plan`, microseconds (nanosecond resolution);
    /// empty where the platform has no thread clock.
    pub cpu_us: Option<f64>,
    /// Wall time of `plan`, microseconds (nanosecond resolution).
    pub wall_us: f64,
    /// Length of the path after shortcutting, when the planner's `simplify` is on and it solved.
    pub path_length_simplified: Option<f64>,
    /// The scenario's optimum: the point robot's shortest path to the goal region (`visibility`;
    /// for a car only a lower bound); empty when no path exists. Absent in results written
    /// before the column existed.
    #[serde(default)]
    pub optimal_length: Option<f64>,
    /// The optimum from the start to this path's own last point (the same reference, its
    /// obstacle graph reused), so a path that ends at the goal's centre is not charged the
    /// tolerance it did not use; empty without a path or where the map's optimum is.
    #[serde(default)]
    pub endpoint_optimal_length: Option<f64>,
    /// `path_length / endpoint_optimal_length`, when both exist and the optimum is positive
    /// (over `optimal_length` in results written before the endpoint optimum existed).
    #[serde(default)]
    pub length_ratio: Option<f64>,
    /// When the robot reaches its path's end, in the scenario's units of time: the path's own
    /// last time, or its length over the top `speed`; empty without a `speed` or a path.
    #[serde(default)]
    pub arrival_time: Option<f64>,
    /// `arrival_time` over its lower bound, the straight-line distance from the start to the
    /// path's own last point over the top speed, when that bound is positive (to the goal
    /// region in results written before the endpoint optimum existed).
    #[serde(default)]
    pub arrival_ratio: Option<f64>,
}

/// One row of `paths.csv`: one point of one trial's path.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PathRow {
    /// Scenario name.
    pub scenario: String,
    /// Planner label.
    pub planner: String,
    /// Trial index.
    pub trial: u64,
    /// Point index along the path, from 0.
    pub index: u64,
    /// x coordinate.
    pub x: f64,
    /// y coordinate.
    pub y: f64,
    /// Heading in radians, when the path has one.
    pub heading: Option<f64>,
    /// When the robot is there: the path's own time, or its length so far over the top speed;
    /// empty without a `speed`. Absent in files written before it existed.
    #[serde(default)]
    pub time: Option<f64>,
}

/// One row of `convergence.csv`: a planner's best path cost at its first solution and at each
/// improvement during one trial, with its counts by then (a first-solution planner has one).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TraceRow {
    /// Scenario name.
    pub scenario: String,
    /// Planner label.
    pub planner: String,
    /// Trial index.
    pub trial: u64,
    /// The planner's iteration at which its best cost fell.
    pub iteration: u64,
    /// The best cost (path length) from then on.
    pub cost: f64,
    /// CPU microseconds from the start of planning (machine-dependent; wall-clock in files
    /// written before the shared budgets); empty in files written before it was recorded.
    #[serde(default)]
    pub elapsed_us: Option<f64>,
    /// Collision checks made by then; empty in files written before it was recorded.
    #[serde(default)]
    pub collision_checks: Option<u64>,
    /// Samples drawn by then; empty in files written before it was recorded.
    #[serde(default)]
    pub samples: Option<u64>,
}

/// The columns that depend on the machine, not on the experiment.
pub const TIMING_COLUMNS: [&str; 3] = ["cpu_us", "wall_us", "elapsed_us"];

/// Writes rows as CSV with a header (an empty table still gets its header).
pub fn write_csv<T: Serialize>(
    rows: &[T],
    header: &[&str],
    out: impl std::io::Write,
) -> csv::Result<()> {
    let mut writer = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(out);
    writer.write_record(header)?;
    for row in rows {
        writer.serialize(row)?;
    }
    writer.flush()?;
    Ok(())
}

/// The `trials.csv` header.
pub const TRIAL_HEADER: [&str; 29] = [
    "scenario",
    "planner",
    "trial",
    "seed",
    "status",
    "failure",
    "stopped_by",
    "reported_nodes",
    "path_nodes",
    "path_length",
    "samples",
    "vertices",
    "edges",
    "collision_checks",
    "iterations",
    "valid",
    "min_clearance",
    "max_turn_deg",
    "max_curvature",
    "paper_kappa_max",
    "objective_j",
    "cpu_us",
    "wall_us",
    "path_length_simplified",
    "optimal_length",
    "endpoint_optimal_length",
    "length_ratio",
    "arrival_time",
    "arrival_ratio",
];

/// The `convergence.csv` header.
pub const TRACE_HEADER: [&str; 8] = [
    "scenario",
    "planner",
    "trial",
    "iteration",
    "cost",
    "elapsed_us",
    "collision_checks",
    "samples",
];

/// The `paths.csv` header.
pub const PATH_HEADER: [&str; 8] = [
    "scenario", "planner", "trial", "index", "x", "y", "heading", "time",
];

/// Rows as CSV text without a header, one line per row.
pub fn csv_lines<T: Serialize>(rows: &[T]) -> String {
    if rows.is_empty() {
        return String::new();
    }
    // A small buffer: the default 8 KiB, zeroed for every call, cost more than the encoding.
    let mut writer = csv::WriterBuilder::new()
        .has_headers(false)
        .buffer_capacity(512)
        .from_writer(Vec::new());
    for row in rows {
        writer.serialize(row).expect("rows serialize to CSV");
    }
    String::from_utf8(writer.into_inner().expect("writing to memory cannot fail"))
        .expect("CSV of UTF-8 fields")
}

/// Parses header-less CSV text whose columns are `header` (the inverse of [`csv_lines`]).
pub fn parse_csv_lines<T: serde::de::DeserializeOwned>(
    text: &str,
    header: &[&str],
) -> csv::Result<Vec<T>> {
    let header = csv::StringRecord::from(header.to_vec());
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .from_reader(text.as_bytes());
    reader
        .records()
        .map(|r| r?.deserialize(Some(&header)))
        .collect()
}

/// Reads every row of a CSV file with a header.
pub fn read_csv<T: serde::de::DeserializeOwned>(path: &std::path::Path) -> anyhow::Result<Vec<T>> {
    use anyhow::Context;
    let mut reader =
        csv::Reader::from_path(path).with_context(|| format!("cannot read {}", path.display()))?;
    reader
        .deserialize()
        .enumerate()
        .map(|(i, row)| {
            row.with_context(|| format!("{}: row {} is malformed", path.display(), i + 2))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record() -> TrialRecord {
        TrialRecord {
            scenario: "paper-code".into(),
            planner: "rrt".into(),
            trial: 3,
            seed: 18_446_744_073_709_551_615,
            status: TrialStatus::Failed,
            failure: Some(Failure::Panic("a, b".into())),
            stopped_by: Some(StoppedBy::Failure),
            reported_nodes: 0,
            path_nodes: None,
            path_length: None,
            samples: Some(10),
            vertices: 1,
            edges: 0,
            collision_checks: Some(7),
            iterations: Some(10),
            valid: false,
            min_clearance: Some(f64::INFINITY),
            max_turn_deg: Some(0.1),
            max_curvature: Some(1e-7),
            paper_kappa_max: Some(1.0),
            objective_j: Some(11.313708498984761),
            cpu_us: Some(12.5),
            wall_us: 13.0,
            path_length_simplified: None,
            optimal_length: Some(9.5),
            endpoint_optimal_length: None,
            length_ratio: None,
            arrival_time: None,
            arrival_ratio: None,
        }
    }

    #[test]
    fn header_matches_the_struct_and_rows_round_trip_byte_for_byte() {
        let rows = vec![record()];
        let mut first = Vec::new();
        write_csv(&rows, &TRIAL_HEADER, &mut first).unwrap();
        let text = String::from_utf8(first.clone()).unwrap();
        assert_eq!(
            text.lines().nth(1).unwrap(),
            "paper-code,rrt,3,18446744073709551615,failed,\"panic: a, b\",failure,0,,,10,1,0,7,\
                10,false,inf,0.1,1e-7,1.0,11.313708498984761,12.5,13.0,,9.5,,,,"
        );
        let dir = std::env::temp_dir().join(format!("record-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("t.csv");
        std::fs::write(&file, &first).unwrap();
        let back: Vec<TrialRecord> = read_csv(&file).unwrap();
        assert_eq!(back, rows);
        let mut second = Vec::new();
        write_csv(&back, &TRIAL_HEADER, &mut second).unwrap();
        assert_eq!(first, second);
        // Header-less lines, as the resume journal stores them, round-trip too.
        let lines = csv_lines(&rows);
        assert_eq!(
            parse_csv_lines::<TrialRecord>(&lines, &TRIAL_HEADER).unwrap(),
            rows
        );
        // serde's own header order is the declared one.
        let mut serde_header = csv::Writer::from_writer(Vec::new());
        serde_header.serialize(record()).unwrap();
        let with_header = String::from_utf8(serde_header.into_inner().unwrap()).unwrap();
        assert_eq!(with_header.lines().next().unwrap(), TRIAL_HEADER.join(","));
        std::fs::remove_dir_all(dir).unwrap();
    }
}
