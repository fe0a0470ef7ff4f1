//! An external planner's step-through page: its command is asked for its events
//! (`"trace": true`) and the page carries them; a command that sends none is refused clearly,
//! and one whose events do not replay fails its trial naming the event.

use std::path::{Path, PathBuf};
use std::process::Output;

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `harness replay --html PAGE` of the pipe planner run with `args`, trial 0 with seed 123 on
/// forest-12.
fn replay_html(args: &[&str], page: &Path) -> Output {
    let mut command = vec![env!("CARGO_BIN_EXE_pipe-planner")];
    command.extend(args);
    let scenario = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/forest-12.toml");
    std::process::Command::new(env!("CARGO_BIN_EXE_pipe-harness"))
        .args([
            "replay",
            "--planner",
            "external",
            "--seed",
            "123",
            "--param",
        ])
        .arg(format!("command={command:?}"))
        .arg("--scenario")
        .arg(scenario)
        .arg("--html")
        .arg(page)
        .output()
        .unwrap()
}

/// The trial document embedded in a page.
fn document(page: &str) -> serde_json::Value {
    harness::replay_view::embedded_document(page).expect("the page embeds its trial as JSON")
}

#[test]
fn an_external_planners_events_reach_its_page_and_tally_to_its_row() {
    let dir = scratch("replay-external");
    let page = dir.join("external.html");
    let out = replay_html(&[], &page);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc = document(&std::fs::read_to_string(&page).unwrap());
    // The pipe planner's counts: samples = seed mod 1000, one collision check.
    assert_eq!(
        (
            doc["row"]["samples"].as_str(),
            doc["row"]["collision_checks"].as_str()
        ),
        (Some("123"), Some("1"))
    );
    let events = harness::replay_view::events_of(&doc);
    let kind = |name: &str| events.iter().filter(|e| e["event"] == name).count();
    assert_eq!((kind("sample"), kind("check"), kind("path")), (123, 1, 1));
    assert_eq!(events.len(), 125);
}

#[test]
fn a_command_that_sends_no_events_is_refused_clearly() {
    let dir = scratch("replay-external-silent");
    let page = dir.join("silent.html");
    let out = replay_html(&["silent", "0"], &page);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("external recorded no decisions to play back")
            && stderr.contains(r#"sends them as `events` when a request says `"trace": true`"#),
        "{stderr}"
    );
    assert!(!page.exists());
}

#[test]
fn events_that_do_not_replay_fail_the_trial_naming_the_event() {
    let dir = scratch("replay-external-broken");
    let page = dir.join("broken.html");
    let out = replay_html(&["bad-events", "0"], &page);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(
            "its trial failed: external: sent events that do not replay: event 124: names \
             vertex 0, which no vertex event added"
        ),
        "{stderr}"
    );
    assert!(!page.exists());
}

/// A run's report names what a planner that recorded no decisions must send, and promises no
/// page `harness replay --html` would refuse to write.
#[test]
fn a_report_says_what_a_silent_command_must_send() {
    let dir = scratch("report-external-silent");
    let scenario = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/forest-12.toml");
    let experiment = dir.join("silent.toml");
    let command = [env!("CARGO_BIN_EXE_pipe-planner"), "silent", "0"];
    std::fs::write(
        &experiment,
        format!(
            "name = \"silent\"\nseed = 3\ntrials = 2\nscenarios = [{:?}]\n\n[[planners]]\n\
             id = \"external\"\ncommand = {command:?}\n",
            scenario.display().to_string()
        ),
    )
    .unwrap();
    let out = dir.join("out");
    let harness = |args: &[&std::ffi::OsStr]| {
        let status = std::process::Command::new(env!("CARGO_BIN_EXE_pipe-harness"))
            .args(args)
            .output()
            .unwrap();
        assert!(
            status.status.success(),
            "{}",
            String::from_utf8_lossy(&status.stderr)
        );
    };
    harness(&[
        "run".as_ref(),
        "--quiet".as_ref(),
        "--experiment".as_ref(),
        experiment.as_ref(),
        "--out".as_ref(),
        out.as_ref(),
    ]);
    harness(&["report".as_ref(), out.as_ref()]);
    let readme = std::fs::read_to_string(out.join("README.md")).unwrap();
    let line = readme
        .lines()
        .find(|l| l.starts_with("Step-through views"))
        .unwrap();
    assert!(!line.contains("writes one on request"), "{line}");
    assert!(
        line.contains("No page for external: it recorded no decisions")
            && line.contains(r#"when a request carries `"trace": true`"#),
        "{line}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
