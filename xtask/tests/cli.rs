//! The xtask's command line: an unknown flag or value is named, with the command it was given
//! to, and the help lists every chore.

use std::process::Command;

fn xtask(args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_xtask"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn an_unknown_flag_is_named_not_the_command() {
    let (code, _, stderr) = xtask(&["view-check", "--x"]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("unexpected argument '--x'"), "{stderr}");
    assert!(stderr.contains("cargo xtask view-check"), "{stderr}");
    let (code, _, stderr) = xtask(&["bench-trials", "--suite", "nope"]);
    assert_eq!(code, Some(2));
    assert!(
        stderr.contains("invalid value 'nope' for '--suite <SUITE>'")
            && stderr.contains("paper, curvature, maps, moving"),
        "{stderr}"
    );
    let (code, _, stderr) = xtask(&["bench-trials", "--trials", "0"]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("'--trials <N>'"), "{stderr}");
}

#[test]
fn the_help_lists_every_chore() {
    let (code, stdout, _) = xtask(&["--help"]);
    assert_eq!(code, Some(0));
    for chore in [
        "bench-trials",
        "bench-report",
        "bench-scale",
        "movingai-check",
        "numpy-check",
        "ompl-check",
        "external-check",
        "slurm-check",
        "view-check",
        "stress-check",
        "check-all",
    ] {
        assert!(stdout.contains(chore), "{chore} is not in the help");
    }
}
