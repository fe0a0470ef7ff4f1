//! Hardening: the experiment loader never panics on mutated files, per-trial time limits end
//! trials with `timeout`, and a run killed at many moments (of a thousand trials, of a million)
//! and resumed each time ends with the same files as an uninterrupted run and no temporary file
//! left.
//!
//! `cargo test` runs 500 seeded mutations and the thousand-trial run; `cargo xtask stress-check`
//! (in CI) runs 10 000 mutations (`FUZZ_CASES`) and the million trials, which take minutes.

mod common;

use std::path::Path;
use std::process::Stdio;
use std::time::{Duration, Instant};

use common::{
    check, flag_run, harness, rows_written, scenario, scratch, wait_while_running, without_timing,
    without_timing_of,
};

use harness::experiment::Experiment;
use planner_core::sampling::uniform;
use planner_core::seed::trial_rng;
use proptest::prelude::*;
use proptest::test_runner::RngSeed;

fn base_experiment() -> String {
    format!(
        "name = \"fuzz\"\nseed = 3\ntrials = 5\nbeta = 1.0\nscenarios = \
            [\"{}\"]\n\n[[planners]]\nid = \"rrt\"\nstep = 0.5\n\n[[planners]]\nid = \
        \"dccppa\"\nlabel = \"D\"\ncone_deg = 30\n",
        scenario("paper-code").display()
    )
}

/// Seeded mutations per fuzz test: `FUZZ_CASES`, else 500.
fn fuzz_cases() -> u32 {
    std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(500)
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: fuzz_cases(),
        rng_seed: RngSeed::Fixed(0xE4E),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    /// Bytes flipped, inserted or deleted anywhere in a valid experiment file: it loads or it
    /// fails with errors that name a file, and it never panics.
    #[test]
    fn mutated_experiments_load_or_fail_without_panicking(
        edits in prop::collection::vec((any::<usize>(), any::<u8>(), 0..3u8), 1..4),
    ) {
        let dir = scratch("exp-fuzz");
        let mut bytes = base_experiment().into_bytes();
        for (at, byte, kind) in edits {
            let i = at % bytes.len();
            match kind {
                0 => bytes[i] = byte,
                1 => bytes.insert(i, byte),
                _ => { bytes.remove(i); }
            }
        }
        let file = dir.join("e.toml");
        std::fs::write(&file, &bytes).unwrap();
        if let Err(errors) = Experiment::load(&file) {
            prop_assert!(!errors.is_empty());
            // Each error opens with the file it is about: the experiment, or its scenario.
            let named = [file.clone(), scenario("paper-code")]
                .map(|f| format!("{}:", f.display()));
            for e in errors {
                let text = e.to_string();
                prop_assert!(
                    named.iter().any(|n| text.starts_with(n.as_str())),
                    "the error names no file: {}",
                    text
                );
            }
        }
    }
}

#[test]
fn time_limits_end_trials_with_timeout() {
    let dir = scratch("timeout");
    let experiment = dir.join("tl.toml");
    std::fs::write(
        &experiment,
        format!(
            "name = \"tl\"\nseed = 1\ntrials = 3\ntime_limit_ms = 20\nscenarios = \
                [\"{}\"]\n\n[[planners]]\nid = \"rrt\"\nmax_iterations = \
            1000000000\n\n[[planners]]\nid = \"prm\"\nmax_samples = 1000000000\n",
            scenario("walled-goal").display()
        ),
    )
    .unwrap();
    let started = Instant::now();
    let out = harness()
        .args(["run", "--quiet", "--experiment"])
        .arg(&experiment)
        .arg("--out")
        .arg(dir.join("out"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Without the limit these budgets would take minutes.
    assert!(started.elapsed() < Duration::from_secs(60));
    let rows = std::fs::read_to_string(dir.join("out/trials.csv")).unwrap();
    assert_eq!(
        rows.lines()
            .skip(1)
            .filter(|l| l.contains(",failed,timeout,"))
            .count(),
        6,
        "{rows}"
    );
}

#[test]
fn killed_ten_times_and_resumed_matches_an_uninterrupted_run() {
    let dir = scratch("kills");
    let run = |out: &Path| {
        let mut c = flag_run("paper-figure", "rrt-code,prm-code", 1200, 9, out);
        c.arg("--paths");
        c
    };
    let whole = dir.join("whole");
    assert!(run(&whole).status().unwrap().success());

    let cut = dir.join("cut");
    let mut rng = trial_rng(10);
    let mut kills = 0;
    for attempt in 0..10 {
        // Kill after a random wait (seeded), resuming from whatever the journal holds.
        let wait = Duration::from_millis(uniform(&mut rng, 20.0, 400.0) as u64);
        let mut child = run(&cut);
        if attempt > 0 {
            child.arg("--resume");
        }
        let mut child = child
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(wait);
        if child.try_wait().unwrap().is_none() {
            child.kill().unwrap();
            kills += 1;
        }
        child.wait().unwrap();
        if cut.join("trials.csv").exists() && !cut.join("journal.jsonl").exists() {
            break;
        }
    }
    eprintln!("kills: {kills}");
    assert!(kills >= 3, "only {kills} kills landed mid-run");
    check(run(&cut).arg("--resume").output().unwrap());
    assert_eq!(
        without_timing(&whole.join("trials.csv")),
        without_timing(&cut.join("trials.csv"))
    );
    assert_eq!(
        std::fs::read(whole.join("paths.csv")).unwrap(),
        std::fs::read(cut.join("paths.csv")).unwrap()
    );
    let leftovers: Vec<String> = std::fs::read_dir(&cut)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| {
            n.ends_with(".tmp") || n.ends_with(".partial") || n == ".lock" || n == "journal.jsonl"
        })
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

/// A million trials, killed at four moments (each after a seeded share of the table is written)
/// and resumed each time: the tables are streamed, so every resume continues from the last
/// checkpoint, and the files end identical to an uninterrupted run's.
#[test]
#[ignore = "a million trials take minutes: `cargo xtask stress-check` runs it, in CI"]
fn a_million_trials_killed_four_times_and_resumed_match_an_uninterrupted_run() {
    let dir = scratch("million");
    let run = |out: &Path| {
        let mut c = flag_run("paper-code", "dccppa-code", 1_000_000, 12, out);
        c.args(["--threads", "2"]);
        c
    };
    let whole = dir.join("whole");
    check(run(&whole).output().unwrap());
    let full_size = std::fs::metadata(whole.join("trials.csv")).unwrap().len() as f64;

    let cut = dir.join("cut");
    let partial = cut.join("trials.csv.partial");
    let mut rng = trial_rng(1_000_000);
    let mut share = 0.0;
    for attempt in 0..4 {
        share += uniform(&mut rng, 0.05, 0.2);
        let mut command = run(&cut);
        if attempt > 0 {
            command.arg("--resume");
        }
        let mut child = command.spawn().unwrap();
        let written = || std::fs::metadata(&partial).map_or(0, |m| m.len()) as f64;
        wait_while_running(&mut child, "it could be killed", || {
            written() >= share * full_size
        });
        child.kill().unwrap();
        child.wait().unwrap();
        assert!(!cut.join("trials.csv").exists(), "killed at {share:.2}");
    }
    check(run(&cut).arg("--resume").output().unwrap());
    assert!(
        without_timing(&whole.join("trials.csv")) == without_timing(&cut.join("trials.csv")),
        "trials.csv differs"
    );
    assert_eq!(
        std::fs::read(whole.join("figures.json")).unwrap(),
        std::fs::read(cut.join("figures.json")).unwrap()
    );
    assert!(!partial.exists() && !cut.join("journal.jsonl").exists());
}

#[test]
fn an_output_path_that_cannot_be_a_directory_is_a_clear_error() {
    let out = flag_run("paper-code", "rrt", 1, 1, Path::new("/dev/full/results"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("cannot create the results directory /dev/full/results"),
        "{stderr}"
    );
    assert!(!stderr.contains("panicked"));
}

/// A full disk while a run writes its last files: the run fails with a clear error, the previous
/// table of the same experiment is left as it was, no temporary file remains, and `--resume`
/// finishes the run from its journal, without running a trial again, once there is room. The
/// full disk is `/dev/full`, put where the figures' temporary file will be created once the run
/// is under way. Then a disk full from the first write of the tables: the run fails and the
/// directory keeps its complete results.
#[test]
fn a_full_disk_keeps_the_previous_results_and_resume_recovers() {
    let dir = scratch("full");
    let run = |out: &Path| flag_run("paper-code", "rrt-code", 1500, 4, out);
    // The same run, saying on stderr how many trials it ran.
    let told = |out: &Path| {
        let mut c = harness();
        c.args([
            "run",
            "--planner",
            "rrt-code",
            "--trials",
            "1500",
            "--seed",
            "4",
        ])
        .arg("--scenario")
        .arg(scenario("paper-code"))
        .arg("--out")
        .arg(out);
        c
    };
    let out = dir.join("out");
    assert!(run(&out).status().unwrap().success());
    let before = std::fs::read(out.join("trials.csv")).unwrap();

    let mut child = run(&out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    wait_while_running(&mut child, "the disk could fill", || {
        rows_written(&out) >= 50
    });
    std::os::unix::fs::symlink("/dev/full", out.join(".figures.json.tmp")).unwrap();
    let failed = child.wait_with_output().unwrap();
    assert_full_disk_error(&failed, "figures.json");
    assert_eq!(
        std::fs::read(out.join("trials.csv")).unwrap(),
        before,
        "the previous table is intact"
    );
    assert!(
        !out.join(".figures.json.tmp").exists(),
        "no temporary file is left"
    );

    let resumed = check(told(&out).arg("--resume").output().unwrap());
    let said = String::from_utf8_lossy(&resumed.stderr);
    assert!(said.contains("(0 run now, 1500 resumed)"), "{said}");
    assert_eq!(
        without_timing(&out.join("trials.csv")),
        without_timing_of(&before)
    );

    let finished = std::fs::read(out.join("trials.csv")).unwrap();
    let partial = out.join("trials.csv.partial");
    std::os::unix::fs::symlink("/dev/full", &partial).unwrap();
    assert_full_disk_error(&run(&out).output().unwrap(), "trials.csv.partial");
    std::fs::remove_file(&partial).unwrap();
    assert_eq!(std::fs::read(out.join("trials.csv")).unwrap(), finished);
    let again = check(told(&out).arg("--resume").output().unwrap());
    assert!(String::from_utf8_lossy(&again.stderr).contains("(0 run now"));
}

/// Asserts the run failed on a full disk, naming `file`, without a panic.
fn assert_full_disk_error(failed: &std::process::Output, file: &str) {
    assert_eq!(failed.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&failed.stderr);
    assert!(
        stderr.contains(file) && stderr.contains("No space left"),
        "{stderr}"
    );
    assert!(!stderr.contains("panicked"));
}
