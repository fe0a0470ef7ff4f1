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

/// A Dubins planner through `harness run`: every trial solved and valid as driven, curvature at
/// most 1/ρ in the table, and `paths.csv` listing headed points along the curves, from the start
/// pose to the goal pose.
#[test]
fn a_dubins_run_writes_valid_rows_and_headed_paths() {
    use common::{flag_run, scratch};
    let out = scratch("dubins-run");
    check(
        flag_run("forest-12-dubins", "rrt-connect-dubins", 4, 7, &out)
            .arg("--paths")
            .output()
            .unwrap(),
    );
    let trials = std::fs::read_to_string(out.join("trials.csv")).unwrap();
    let mut lines = trials.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let mut rows = 0;
    for line in lines {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(
            (f[col("status")], f[col("valid")]),
            ("solved", "true"),
            "{line}"
        );
        assert!(
            f[col("max_curvature")].parse::<f64>().unwrap() <= 1.0 + 1e-9,
            "{line}"
        );
        rows += 1;
    }
    assert_eq!(rows, 4);
    let paths = std::fs::read_to_string(out.join("paths.csv")).unwrap();
    let trial0: Vec<Vec<f64>> = paths
        .lines()
        .skip(1)
        .filter(|l| l.split(',').nth(2) == Some("0"))
        .map(|l| {
            l.split(',')
                .skip(4)
                .take(3)
                .map(|v| v.parse().unwrap())
                .collect()
        })
        .collect();
    // Points at most ρ/8 apart along curves at least as long as the 127-unit straight line.
    assert!(trial0.len() > 8 * 127, "{} points", trial0.len());
    let (first, last) = (&trial0[0], trial0.last().unwrap());
    let quarter = std::f64::consts::FRAC_PI_4;
    assert!(
        (first[0] - 5.0).abs() < 1e-12
            && (first[1] - 5.0).abs() < 1e-12
            && (first[2] - quarter).abs() < 1e-12
    );
    assert!(
        (last[0] - 95.0).abs() < 1e-9
            && (last[1] - 95.0).abs() < 1e-9
            && (last[2] - quarter).abs() < 1e-9
    );
    for w in trial0.windows(2) {
        let step = ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
        assert!(step <= 1.0 / 8.0 + 1e-9, "points {step} apart");
    }
}
