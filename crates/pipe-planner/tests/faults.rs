//! How the harness takes an external planner: every fault a command can commit is a failed row
//! naming it, the run goes on (the process restarted), stderr lands in the planner's log, CPU
//! time is the command's, and a deterministic command gives the same rows for any thread count,
//! shard split or resume.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn scenario(name: &str) -> String {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../scenarios/{name}.toml"));
    file.to_string_lossy().into_owned()
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// An experiment file in `dir` with one external planner per `(label, arguments)`.
fn experiment(dir: &Path, trials: u64, planners: &[(&str, &[&str])], extra: &str) -> PathBuf {
    let mut text = format!(
        "name = \"pipe\"\nseed = 11\ntrials = {trials}\ntime_limit_ms = 300\n\
            scenarios = [{:?}, {:?}]\n",
        scenario("paper-code"),
        scenario("forest-12")
    );
    for (label, args) in planners {
        let mut command = vec![env!("CARGO_BIN_EXE_pipe-planner")];
        command.extend(args.iter());
        text += &format!(
            "\n[[planners]]\nid = \"external\"\nlabel = {label:?}\ncommand = {command:?}\n\
                grace_ms = 200\n{extra}"
        );
    }
    let file = dir.join("experiment.toml");
    std::fs::write(&file, text).unwrap();
    file
}

fn harness(args: &[&str], out: &Path) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_pipe-harness"));
    c.args(args).arg("--quiet").arg("--out").arg(out);
    c
}

fn check(out: Output) -> Output {
    assert!(
        out.status.success(),
        "the harness failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn run(experiment: &Path, out: &Path, flags: &[&str]) {
    let mut args = vec!["run", "--experiment", experiment.to_str().unwrap()];
    args.extend(flags);
    check(harness(&args, out).output().unwrap());
}

/// `trials.csv` as rows of column name to value.
fn rows(dir: &Path) -> Vec<BTreeMap<String, String>> {
    let mut reader = csv::Reader::from_path(dir.join("trials.csv")).unwrap();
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

/// `trials.csv` without its timing columns.
fn without_timing(dir: &Path) -> String {
    let mut text = String::new();
    for row in rows(dir) {
        let kept: Vec<&str> = row
            .iter()
            .filter(|(k, _)| !["cpu_us", "wall_us"].contains(&k.as_str()))
            .map(|(_, v)| v.as_str())
            .collect();
        text += &kept.join(",");
        text.push('\n');
    }
    text
}

#[test]
fn a_well_behaved_command_is_judged_like_any_planner_and_logs_its_stderr() {
    let dir = scratch("well");
    let file = experiment(&dir, 6, &[("straight", &[])], "");
    let out = dir.join("out");
    run(&file, &out, &["--threads", "2"]);
    let rows = rows(&out);
    assert_eq!(rows.len(), 12);
    for row in &rows {
        assert_eq!(row["status"], "solved", "{row:?}");
        let seed: u64 = row["seed"].parse().unwrap();
        assert_eq!(row["samples"], (seed % 1000).to_string());
        assert_eq!(row["iterations"], row["trial"]);
        assert_eq!(row["path_nodes"], "2");
        // paper-code's straight line is free; forest-12's crosses its first circle.
        let free = row["scenario"] == "paper-code";
        assert_eq!(row["valid"], free.to_string(), "{row:?}");
    }
    let log = std::fs::read_to_string(out.join("external-straight.log")).unwrap();
    // Each trial is asked once per scenario, and asked again for the report's figures, which
    // replay trials 0-9; trial 0 once more, traced, for its step-through page.
    for trial in 0..6 {
        let said = log
            .lines()
            .filter(|l| *l == format!("trial {trial}"))
            .count();
        let expected = if trial == 0 { 6 } else { 4 };
        assert_eq!(said, expected, "trial {trial} in the log:\n{log}");
    }
    // The experiment's 300 ms is what each request carried, and what meta.json and the report
    // record as the planner's time limit (not its fallback of 10 000 when none is set).
    let sent: Vec<u64> = log
        .lines()
        .filter_map(|l| l.strip_prefix("time_limit_ms "))
        .map(|ms| ms.parse().unwrap())
        .collect();
    assert!(
        !sent.is_empty() && sent.iter().all(|&ms| (1..=300).contains(&ms)),
        "{sent:?}"
    );
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("meta.json")).unwrap()).unwrap();
    let recorded = &meta["identity"]["planners"][0]["params"]["time_limit_ms"];
    assert_eq!(recorded.as_u64(), Some(300), "meta.json: {recorded}");
    check(
        Command::new(env!("CARGO_BIN_EXE_pipe-harness"))
            .arg("report")
            .arg(&out)
            .output()
            .unwrap(),
    );
    let report = std::fs::read_to_string(out.join("README.md")).unwrap();
    assert!(
        report.contains("time_limit_ms 300") && !report.contains("time_limit_ms 10000"),
        "the report's parameters do not say 300"
    );
}

#[test]
fn every_fault_fails_its_trial_names_what_happened_and_the_run_goes_on() {
    let dir = scratch("faults");
    let missing = dir.join("no-such-planner");
    let file = experiment(
        &dir,
        5,
        &[
            ("exit", &["exit", "2"]),
            ("hang", &["hang", "2"]),
            ("garbage", &["garbage", "2"]),
            ("unknown-key", &["unknown-key", "2"]),
            ("refuse", &["refuse", "2"]),
        ],
        "",
    );
    let mut text = std::fs::read_to_string(&file).unwrap();
    for (label, command) in [
        (
            "quit",
            format!("{:?}", [env!("CARGO_BIN_EXE_pipe-planner"), "quit"]),
        ),
        ("missing", format!("{:?}", [missing.to_str().unwrap()])),
    ] {
        text +=
            &format!("\n[[planners]]\nid = \"external\"\nlabel = {label:?}\ncommand = {command}\n");
    }
    std::fs::write(&file, text).unwrap();
    let out = dir.join("out");
    let started = Instant::now();
    run(&file, &out, &["--threads", "2"]);
    // Two hangs, each killed 300 ms + 200 ms in: the run does not wait for them.
    assert!(started.elapsed() < Duration::from_secs(60));

    let expected = [
        (
            "exit",
            "external: closed its output before replying: exit status: 3",
        ),
        ("hang", "external: no reply within"),
        ("garbage", "external: wrote something that is not a reply"),
        (
            "unknown-key",
            "external: wrote something that is not a reply (unknown field `colision_checks`",
        ),
        ("refuse", "external: reported: refused"),
    ];
    let rows = rows(&out);
    for (label, failure) in expected {
        for row in rows.iter().filter(|r| r["planner"] == label) {
            if row["trial"] == "2" {
                assert_eq!(row["status"], "failed", "{row:?}");
                assert!(
                    row["failure"].starts_with(failure),
                    "{label}: {}",
                    row["failure"]
                );
                assert_eq!(row["valid"], "false");
            } else {
                // The faulty process was replaced; the other trials are solved as usual.
                assert_eq!(row["status"], "solved", "{label}: {row:?}");
            }
        }
    }
    assert!(
        rows.iter()
            .any(|r| r["planner"] == "hang" && r["failure"].ends_with("killed"))
    );
    // It exits before reading: whether its input was closed before the request was written
    // (the write fails) or after (it ends with the request unread), it did not take it.
    for row in rows.iter().filter(|r| r["planner"] == "quit") {
        assert_eq!(row["status"], "failed");
        assert!(
            row["failure"].starts_with("external: did not take the request (")
                && row["failure"].ends_with("exit status: 4"),
            "{}",
            row["failure"]
        );
    }
    for row in rows.iter().filter(|r| r["planner"] == "missing") {
        assert!(
            row["failure"].starts_with("external: cannot start"),
            "{}",
            row["failure"]
        );
    }
    assert_eq!(rows.len(), 7 * 2 * 5);
}

#[test]
fn cpu_time_is_the_commands_own() {
    let dir = scratch("cpu");
    let file = experiment(&dir, 3, &[("busy", &["busy", "40"])], "");
    // 40 ms of the command's own CPU may take far longer on a loaded machine: a limit of 10 s,
    // not the faults' 300 ms, so only the accounting is under test.
    let text = std::fs::read_to_string(&file).unwrap();
    std::fs::write(
        &file,
        text.replace("time_limit_ms = 300", "time_limit_ms = 10000"),
    )
    .unwrap();
    let out = dir.join("out");
    run(&file, &out, &["--threads", "1"]);
    for row in rows(&out) {
        assert_eq!(row["status"], "solved", "{row:?}");
        let cpu: f64 = row["cpu_us"].parse().unwrap();
        let wall: f64 = row["wall_us"].parse().unwrap();
        // 40 ms spun in the command; the harness's thread only waited. The account is exact
        // where the kernel keeps run times in nanoseconds, to a 10 ms tick where it does not.
        assert!(cpu >= 25_000.0, "cpu {cpu} µs for 40 ms of spinning");
        assert!(
            wall >= 40_000.0 && cpu <= wall + 10_000.0,
            "cpu {cpu} wall {wall}"
        );
    }
}

#[test]
fn rows_do_not_depend_on_threads_shards_or_resume() {
    let dir = scratch("identity");
    let file = experiment(
        &dir,
        40,
        &[("straight", &[]), ("refuse", &["refuse", "7"])],
        "",
    );
    let whole = dir.join("whole");
    run(&file, &whole, &["--threads", "1"]);
    let expected = without_timing(&whole);

    let two = dir.join("two");
    run(&file, &two, &["--threads", "2"]);
    assert_eq!(without_timing(&two), expected);

    for k in 1..=3 {
        run(
            &file,
            &dir.join(format!("shard{k}")),
            &["--shard", &format!("{k}/3")],
        );
    }
    let merged = dir.join("merged");
    let mut merge = Command::new(env!("CARGO_BIN_EXE_pipe-harness"));
    merge.arg("merge");
    for k in 1..=3 {
        merge.arg(dir.join(format!("shard{k}")));
    }
    check(merge.arg("--out").arg(&merged).output().unwrap());
    assert_eq!(without_timing(&merged), expected);

    // A slow command, killed mid-run, then resumed.
    let slow = dir.join("slow");
    std::fs::create_dir_all(&slow).unwrap();
    let slow_file = experiment(
        &slow,
        40,
        &[("straight", &["busy", "5"]), ("refuse", &["refuse", "7"])],
        "",
    );
    let slow_whole = slow.join("whole");
    run(&slow_file, &slow_whole, &[]);
    let cut = slow.join("cut");
    let mut child = harness(&["run", "--experiment", slow_file.to_str().unwrap()], &cut)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let started = Instant::now();
    while std::fs::read_to_string(cut.join("trials.csv.partial")).map_or(0, |t| t.lines().count())
        < 30
    {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run ended before it was cut"
        );
        assert!(started.elapsed() < Duration::from_secs(60), "no progress");
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(!cut.join("trials.csv").exists());
    run(&slow_file, &cut, &["--resume"]);
    assert_eq!(without_timing(&cut), without_timing(&slow_whole));
}
