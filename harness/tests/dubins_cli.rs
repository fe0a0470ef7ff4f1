//! `harness dubins` from outside: negative numbers as positional arguments, the CSV contract,
//! agreement with the independent implementation's row, and clean failures.

mod common;

use common::{check, harness};

#[test]
fn negative_positionals_and_csv() {
    // The example; the expected row is what Walker's dubins.c prints for these poses.
    let out = check(
        harness()
            .args([
                "dubins", "-3", "-3", "-0.78", "1", "1", "0.78", "--radius", "1", "--csv",
            ])
            .output()
            .unwrap(),
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("word,length,seg1,seg2,seg3"));
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(row[0], "LSR");
    let want = [
        6.330751861014656,
        1.7862687292595476,
        4.3182144024955615,
        0.2262687292595471,
    ];
    for (got, want) in row[1..].iter().zip(want) {
        assert!((got.parse::<f64>().unwrap() - want).abs() < 1e-12, "{text}");
    }
    assert_eq!(lines.next(), None);
}

#[test]
fn plain_output_names_word_and_pieces() {
    let out = check(
        harness()
            .args([
                "dubins",
                "0",
                "0",
                "0",
                "0",
                "-4",
                "3.141592653589793",
                "--radius",
                "1",
            ])
            .output()
            .unwrap(),
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.starts_with("RSR 5.14159265358979"), "{text}");
    assert!(
        text.contains("(R 1.57079632679489") && text.contains(", S 2"),
        "{text}"
    );
}

#[test]
fn bad_input_fails_cleanly() {
    for args in [
        vec!["dubins", "0", "0", "0", "1", "1", "1", "--radius", "-1"],
        vec!["dubins", "0", "0", "0", "1", "1", "1", "--radius", "0"],
        vec!["dubins", "0", "0", "0", "1", "1", "--radius", "1"],
        vec!["dubins", "0", "0", "x", "1", "1", "1", "--radius", "1"],
        vec!["dubins", "0", "0", "0", "1", "inf", "1", "--radius", "1"],
    ] {
        let out = harness().args(&args).output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args:?} succeeded");
        assert!(
            !stderr.contains("panicked") && !stderr.is_empty(),
            "{args:?}: {stderr}"
        );
    }
}
