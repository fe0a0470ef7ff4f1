//! Every committed results folder is what this code reports: each folder under `results/` that
//! holds a run (`meta.json`) is copied to a scratch folder and reported again there, and every
//! file the report writes (`README.md`, `summary.csv`, `comparisons.csv`, every chart) must
//! equal the committed one byte for byte. The only words allowed to differ are the commit the
//! report names itself written at, since the copy is reported by whatever commit runs the test.
//!
//! So a change to the report, the trial table or the figures the run records shows up here until
//! `cargo xtask bench-trials` regenerates the committed folders with it.

use std::path::{Path, PathBuf};

fn repository() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .unwrap()
        .to_path_buf()
}

/// Every folder under `results/` holding a run, nested ones included.
fn runs(dir: &Path, out: &mut Vec<PathBuf>) {
    if dir.join("meta.json").is_file() {
        out.push(dir.to_path_buf());
    }
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            runs(&path, out);
        }
    }
}

fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let path = entry.unwrap().path();
        let target = to.join(path.file_name().unwrap());
        if path.is_dir() {
            copy_tree(&path, &target);
        } else {
            std::fs::copy(&path, &target).unwrap();
        }
    }
}

/// `README.md` with the commit that wrote the report cut from its provenance sentence: the copy
/// is reported at the commit under test, the committed one at the commit that regenerated it,
/// and both name the commit the trials ran at.
fn provenance(text: &str) -> String {
    const LATER: &str = " (`meta.json`); this report written at commit `";
    text.lines()
        .map(|line| {
            let line = line.replace(
                "Trials and report produced by harness",
                "Trials run by harness",
            );
            match line.find(LATER) {
                Some(at) => {
                    let rest = &line[at + LATER.len()..];
                    let close = rest.find('`').map_or(rest.len(), |c| c + 1);
                    format!("{}{}", &line[..at], &rest[close..])
                }
                None => line,
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn the_provenance_sentence_is_compared_without_the_reports_commit() {
    let whole = "x. Trials and report produced by harness 0.1.0 at commit `abc`. Every number";
    let later = "x. Trials run by harness 0.1.0 at commit `abc` (`meta.json`); this report written \
                 at commit `def`. Every number";
    assert_eq!(provenance(whole), provenance(later));
    let other = "x. Trials run by harness 0.1.0 at commit `abd` (`meta.json`); this report written \
                 at commit `def`. Every number";
    assert_ne!(provenance(whole), provenance(other));
}

#[test]
fn every_committed_results_folder_reports_as_committed() {
    let mut found = Vec::new();
    runs(&repository().join("results"), &mut found);
    found.sort();
    assert!(found.len() >= 4, "found only {found:?}");
    let scratch = std::env::temp_dir().join(format!("committed-reports-{}", std::process::id()));
    let mut differ = Vec::new();
    for (n, dir) in found.iter().enumerate() {
        let copy = scratch.join(n.to_string());
        copy_tree(dir, &copy);
        let output = report::report(&copy).unwrap_or_else(|e| panic!("{}: {e:#}", dir.display()));
        for file in &output.files {
            let (ours, theirs) = (
                std::fs::read(copy.join(file)),
                std::fs::read(dir.join(file)),
            );
            let same = match (ours, theirs) {
                (Ok(a), Ok(b)) if file == "README.md" => {
                    let (a, b) = (String::from_utf8_lossy(&a), String::from_utf8_lossy(&b));
                    provenance(&a) == provenance(&b)
                }
                (Ok(a), Ok(b)) => a == b,
                _ => false,
            };
            if !same {
                differ.push(format!("{}/{file}", dir.display()));
            }
        }
    }
    std::fs::remove_dir_all(&scratch).unwrap();
    assert!(
        differ.is_empty(),
        "reported again, these differ from the committed files (regenerate with `cargo xtask \
         bench-trials`): {differ:#?}"
    );
}
