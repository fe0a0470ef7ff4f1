//! Helpers shared by the harness's integration tests: the binary, scratch directories, runs from
//! flags, waiting on a live run, and CSV comparison without the timing columns.
//!
//! Each test file uses a different subset, so unused ones are expected.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output};
use std::time::{Duration, Instant};

/// The `harness` binary under test.
pub fn harness() -> Command {
    Command::new(env!("CARGO_BIN_EXE_harness"))
}

/// A shipped scenario file.
pub fn scenario(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../scenarios/{name}.toml"))
}

/// A fresh, empty directory for one test, removed with everything in it when the test ends
/// (passing or failing: the guard is dropped as the test unwinds).
pub fn scratch(name: &str) -> Scratch {
    let dir = std::env::temp_dir().join(format!("harness-test-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    Scratch(dir)
}

/// A test's scratch directory ([`scratch`]); it derefs to its path.
pub struct Scratch(PathBuf);

impl std::ops::Deref for Scratch {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

impl AsRef<Path> for Scratch {
    fn as_ref(&self) -> &Path {
        &self.0
    }
}

impl AsRef<std::ffi::OsStr> for Scratch {
    fn as_ref(&self) -> &std::ffi::OsStr {
        self.0.as_os_str()
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// `harness run --quiet` on one shipped scenario from flags, into `out`; more flags may follow.
pub fn flag_run(
    scenario_name: &str,
    planners: &str,
    trials: u32,
    seed: u32,
    out: &Path,
) -> Command {
    let mut c = harness();
    c.args(["run", "--quiet", "--planner", planners])
        .args(["--trials", &trials.to_string(), "--seed", &seed.to_string()])
        .arg("--scenario")
        .arg(scenario(scenario_name))
        .arg("--out")
        .arg(out);
    c
}

/// Asserts the command succeeded, showing its output if not.
pub fn check(out: Output) -> Output {
    assert!(
        out.status.success(),
        "exit {:?}\nstdout: {}\nstderr: {}",
        out.status.code(),
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Rows of `trials.csv` a run in progress in `dir` has written so far (with its header line).
pub fn rows_written(dir: &Path) -> usize {
    std::fs::read_to_string(dir.join("trials.csv.partial")).map_or(0, |t| t.lines().count())
}

/// Waits until `ready()` while `child` is still running; fails if it ends first or after a minute.
pub fn wait_while_running(child: &mut Child, what: &str, mut ready: impl FnMut() -> bool) {
    let started = Instant::now();
    while !ready() {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run ended before {what}"
        );
        assert!(
            started.elapsed() < Duration::from_secs(60),
            "no progress toward {what}"
        );
        std::thread::sleep(Duration::from_millis(2));
    }
}

/// A CSV file's text with the timing columns removed.
pub fn without_timing(file: &Path) -> String {
    without_timing_of(&std::fs::read(file).unwrap())
}

/// CSV text with the timing columns removed.
pub fn without_timing_of(csv_text: &[u8]) -> String {
    let mut reader = csv::Reader::from_reader(csv_text);
    let headers = reader.headers().unwrap().clone();
    let keep: Vec<usize> = (0..headers.len())
        .filter(|&i| !results::record::TIMING_COLUMNS.contains(&&headers[i]))
        .collect();
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer
        .write_record(keep.iter().map(|&i| &headers[i]))
        .unwrap();
    for row in reader.records() {
        let row = row.unwrap();
        writer.write_record(keep.iter().map(|&i| &row[i])).unwrap();
    }
    String::from_utf8(writer.into_inner().unwrap()).unwrap()
}

/// The planner `spec` with small budgets from `budgets` (TOML), keeping only the parameters it
/// has, so a planner with other parameters runs on its defaults instead of being refused.
pub fn with_budgets(
    spec: &harness::registry::PlannerSpec,
    budgets: &str,
) -> harness::registry::Built {
    let wanted: toml::Table = toml::from_str(budgets).unwrap();
    let own = spec.defaults();
    let params = wanted
        .into_iter()
        .filter(|(name, _)| own.contains_key(name))
        .collect();
    spec.build(&params).unwrap()
}

/// The rows of a CSV file, each a map from its header's names to the row's values.
pub fn csv_rows(file: &Path) -> Vec<std::collections::BTreeMap<String, String>> {
    let mut reader = csv::Reader::from_path(file).unwrap();
    let headers = reader.headers().unwrap().clone();
    reader
        .records()
        .map(|r| {
            let r = r.unwrap();
            headers
                .iter()
                .zip(r.iter())
                .map(|(h, v)| (h.to_string(), v.to_string()))
                .collect()
        })
        .collect()
}
