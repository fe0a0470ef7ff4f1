//! An external planner among moving obstacles: its request carries the top speed and each
//! obstacle's motion, and a reply with times is judged as timed. Hand-computed on the shipped
//! crossing (unit disks from (5, 1) rising and from (7, 9) falling at speed 1; the robot from
//! (1, 5) to (9, 5) at speed 1): driving at once, the robot meets the rising disk; waiting 3
//! first, it is at (t − 2, 5) from t = 3, nearest the rising disk (5, 1 + t) at t = 5.5, at
//! 3/√2 − 1 from its edge, and nearest the falling one at t = 6.5, at 5/√2 − 1; it arrives at
//! 3 + 8 = 11.

use std::collections::BTreeMap;
use std::path::Path;

/// `harness replay` of the pipe planner run with `args` on the shipped crossing: its row.
fn replay_row(args: &[&str]) -> BTreeMap<String, String> {
    let mut command = vec![env!("CARGO_BIN_EXE_pipe-planner")];
    command.extend(args);
    let scenario =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/moving-crossing.toml");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_pipe-harness"))
        .args(["replay", "--planner", "external", "--seed", "1", "--param"])
        .arg(format!("command={command:?}"))
        .arg("--scenario")
        .arg(scenario)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    let mut lines = text.lines();
    let (header, row) = (lines.next().unwrap(), lines.next().unwrap());
    header
        .split(',')
        .map(str::to_string)
        .zip(row.split(',').map(str::to_string))
        .collect()
}

fn number(row: &BTreeMap<String, String>, column: &str) -> f64 {
    row[column].parse().unwrap()
}

#[test]
fn driving_at_once_is_hit_and_waiting_first_is_clear() {
    let at_once = replay_row(&["wait", "0"]);
    assert_eq!(at_once["status"], "solved");
    assert_eq!(at_once["valid"], "false");
    let waited = replay_row(&["wait", "3"]);
    assert_eq!(waited["valid"], "true", "{waited:?}");
    assert_eq!(number(&waited, "arrival_time"), 11.0);
    let clearance = 3.0 / 2f64.sqrt() - 1.0;
    assert!((number(&waited, "min_clearance") - clearance).abs() < 1e-9);
    // The untimed straight line is driven at top speed from t = 0, as at once.
    assert_eq!(replay_row(&[])["valid"], "false");
}
