//! `harness validate` end to end: the real binary on the shipped scenarios and on a catalogue of
//! broken files, each of which states on its first line (`# expect: ...`) the message it must
//! produce after its own path.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn harness(args: &[&Path]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_harness"))
        .arg("validate")
        .args(args)
        .output()
        .expect("the harness binary runs")
}

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

#[test]
fn shipped_scenarios_are_valid() {
    let dir = workspace().join("scenarios");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 3);
    let refs: Vec<&Path> = files.iter().map(PathBuf::as_path).collect();
    let out = harness(&refs);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        stdout.lines().filter(|l| l.starts_with("ok  ")).count(),
        files.len()
    );
    for name in ["paper-code", "paper-figure", "forest-12"] {
        assert!(stdout.contains(&format!("scenario \"{name}\"")), "{stdout}");
    }
}

#[test]
fn valid_experiment_is_described() {
    let file =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/valid/small-experiment.toml");
    let out = harness(&[&file]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("experiment \"small\", 2 scenarios x 2 planners x 3 trials"),
        "{stdout}"
    );
}

#[test]
fn every_broken_file_fails_with_its_message() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/invalid");
    let mut checked = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        let expect = text
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("# expect: "))
            .unwrap_or_else(|| panic!("{} has no `# expect:` line", path.display()));
        let out = harness(&[&path]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{}: {stderr}", path.display());
        assert!(!stderr.contains("panicked"), "{}: {stderr}", path.display());
        let wanted = if expect.starts_with(':') {
            format!("{}{expect}", path.display())
        } else {
            expect.to_string()
        };
        let first_line = stderr.lines().next().unwrap_or_default();
        assert!(
            first_line.contains(&wanted),
            "{}:\nwanted {wanted}\n   got {first_line}",
            path.display()
        );
        assert!(stderr.starts_with(&path.display().to_string()), "{stderr}");
        checked += 1;
    }
    assert!(checked >= 28, "only {checked} fixtures");
}

#[test]
fn one_bad_file_among_good_ones_fails_the_run() {
    let good = workspace().join("scenarios/paper-code.toml");
    let bad = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/invalid/zero-radius.toml");
    let out = harness(&[&good, &bad]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stdout).contains("paper-code"));
}

#[test]
fn missing_file_and_usage_errors() {
    let out = harness(&[Path::new("no/such/file.toml")]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.starts_with("no/such/file.toml: cannot read the file:"),
        "{stderr}"
    );

    let out = harness(&[]);
    assert_eq!(
        out.status.code(),
        Some(2),
        "clap reports usage errors with exit 2"
    );
}

/// A moving obstacle that covers the goal later is allowed (a path may arrive before) but
/// warned about, with the time it first covers it (hand-computed: t = 3).
#[test]
fn a_goal_covered_later_is_a_warning_with_its_time() {
    let file =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/warned/goal-covered-later.toml");
    let out = harness(&[&file]);
    assert_eq!(out.status.code(), Some(0));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        stderr.trim_end(),
        format!(
            "warning: {}: obstacles[0] moves over the goal at t = 3.0000; a path must arrive \
             before",
            file.display()
        )
    );
}
