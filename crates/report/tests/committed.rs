//! Every committed results folder is what this code reports: each folder under `results/` that
//! holds a run (`meta.json`) is copied to a scratch folder and reported again there, and every
//! file the report writes (`README.md`, `summary.csv`, `comparisons.csv`, every chart) must
//! equal the committed one byte for byte. The only words allowed to differ are the commit the
//! report names itself written at, since the copy is reported by whatever commit runs the test.
//!
//! A derived table the repository leaves out for its weight (listed in `.gitignore`) may be
//! absent from a checkout; where it is present (a folder just regenerated) it is compared too.
//!
//! So a change to the report, the trial table or the figures the run records shows up here until
//! `cargo xtask bench-trials` regenerates the committed folders with it.
//!
//! The Moving AI maps the `maps/` folder's scenarios read are test data this repository may not
//! ship (`.gitignore`), so a fresh checkout lacks their copies; the first test holds every folder
//! whose copies are complete and checks that nothing but those maps is missing, and the second,
//! which `cargo xtask movingai-check` runs with the maps (`MOVINGAI_DIR`), holds the rest.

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

/// The map files a folder's scenarios read that its copies lack.
fn missing_copies(dir: &Path) -> Vec<PathBuf> {
    let meta = results::directory::load_meta(dir).unwrap();
    let copies = dir.join(results::scenarios::SCENARIOS_DIR);
    let mut missing: Vec<PathBuf> = meta
        .identity
        .scenarios
        .iter()
        .flat_map(|s| s.files.iter())
        .filter(|f| !copies.join(f).is_file())
        .cloned()
        .collect();
    missing.sort();
    missing.dedup();
    missing
}

/// The files under `results/` the repository's `.gitignore` leaves out by name (no pattern).
fn left_out() -> Vec<PathBuf> {
    let ignore = std::fs::read_to_string(repository().join(".gitignore")).unwrap();
    ignore
        .lines()
        .filter_map(|line| line.strip_prefix('/'))
        .filter(|path| path.starts_with("results/") && !path.contains('*'))
        .map(|path| repository().join(path))
        .collect()
}

#[test]
fn only_derived_tables_are_left_out() {
    let left_out = left_out();
    assert!(!left_out.is_empty());
    for path in left_out {
        let name = path.file_name().unwrap().to_str().unwrap();
        assert!(
            results::directory::DERIVED_FILES.contains(&name),
            "{} is left out but is not a table the report derives",
            path.display()
        );
    }
}

/// The files of `dir`'s report that differ from the committed ones when `dir` is copied, given
/// `extra` files (relative to the copy, with their bytes), and reported again.
fn differences(dir: &Path, copy: &Path, extra: &[(PathBuf, Vec<u8>)]) -> Vec<String> {
    copy_tree(dir, copy);
    for (relative, bytes) in extra {
        std::fs::write(copy.join(relative), bytes).unwrap();
    }
    let output = report::report(copy).unwrap_or_else(|e| panic!("{}: {e:#}", dir.display()));
    let (left_out, mut differ) = (left_out(), Vec::new());
    for file in &output.files {
        if left_out.contains(&dir.join(file)) && !dir.join(file).exists() {
            continue;
        }
        let (ours, theirs) = (
            std::fs::read(copy.join(file)),
            std::fs::read(dir.join(file)),
        );
        let same = match (ours, theirs) {
            (Ok(a), Ok(b)) if file == "README.md" => {
                provenance(&String::from_utf8_lossy(&a)) == provenance(&String::from_utf8_lossy(&b))
            }
            (Ok(a), Ok(b)) => a == b,
            _ => false,
        };
        if !same {
            differ.push(format!("{}/{file}", dir.display()));
        }
    }
    differ
}

fn scratch(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("committed-{name}-{}", std::process::id()))
}

#[test]
fn every_committed_results_folder_reports_as_committed() {
    let mut found = Vec::new();
    runs(&repository().join("results"), &mut found);
    found.sort();
    assert!(found.len() >= 4, "found only {found:?}");
    let scratch = scratch("reports");
    let (mut differ, mut held) = (Vec::new(), 0);
    for (n, dir) in found.iter().enumerate() {
        let missing = missing_copies(dir);
        if !missing.is_empty() {
            // Only the unshipped Moving AI maps may be absent; the next test reports with them.
            let unshipped = dir.ends_with("results/maps")
                && missing
                    .iter()
                    .all(|f| f.extension().is_some_and(|e| e == "map"));
            assert!(unshipped, "{}: copies missing {missing:?}", dir.display());
            continue;
        }
        held += 1;
        differ.extend(differences(dir, &scratch.join(n.to_string()), &[]));
    }
    let _ = std::fs::remove_dir_all(&scratch);
    assert!(held >= 4, "only {held} folders had every copy");
    assert!(
        differ.is_empty(),
        "reported again, these differ from the committed files (regenerate with `cargo xtask \
         bench-trials`): {differ:#?}"
    );
}

/// `results/maps/` with the Moving AI maps its scenarios read, from `MOVINGAI_DIR`.
#[test]
#[ignore = "needs the Moving AI maps (MOVINGAI_DIR); run by `cargo xtask movingai-check`"]
fn the_maps_folder_reports_as_committed_with_the_moving_ai_maps() {
    let maps = std::env::var_os("MOVINGAI_DIR").expect("MOVINGAI_DIR names the Moving AI maps");
    let dir = repository().join("results/maps");
    let copies = Path::new(results::scenarios::SCENARIOS_DIR);
    let extra: Vec<(PathBuf, Vec<u8>)> = missing_copies(&dir)
        .into_iter()
        .map(|f| {
            let bytes = std::fs::read(Path::new(&maps).join(f.file_name().unwrap()))
                .unwrap_or_else(|e| panic!("{}: {e}", f.display()));
            (copies.join(&f), bytes)
        })
        .collect();
    let scratch = scratch("maps");
    let differ = differences(&dir, &scratch, &extra);
    let _ = std::fs::remove_dir_all(&scratch);
    assert!(differ.is_empty(), "{differ:#?}");
}
