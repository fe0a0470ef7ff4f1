//! `grid_astar` against the Moving AI benchmarks' published optima: every problem of every
//! `.scen` file in the folder `MOVINGAI_DIR` names, its map found beside it by the basename of
//! its map column, must come out at the printed optimum (within 1e-3 for files printed with 6
//! significant digits, 1e-6 for those printed with 8 decimals).
//!
//! The benchmark files are test data that may not be shipped with this repository, so this test
//! is ignored by `cargo test` and run by `cargo xtask movingai-check [DIR]`, which sets
//! `MOVINGAI_DIR`; run without it, the test fails rather than pass on nothing.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use reference::grid_astar::shortest_path;
use scenario::movingai::{GridMap, check_fits, load_scen};

/// The tolerance for an optimum printed with `decimals` decimals.
fn tolerance(decimals: usize) -> f64 {
    if decimals >= 8 { 1e-6 } else { 1e-3 }
}

#[test]
#[ignore = "needs the Moving AI files: run `cargo xtask movingai-check`"]
fn grid_astar_reproduces_every_published_optimum() {
    let dir = PathBuf::from(
        std::env::var_os("MOVINGAI_DIR")
            .expect("MOVINGAI_DIR names the folder of .map and .scen files"),
    );
    let mut scens: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "scen"))
        .collect();
    scens.sort();
    assert!(!scens.is_empty(), "no .scen file in {}", dir.display());
    let mut maps: BTreeMap<String, GridMap> = BTreeMap::new();
    let mut total = 0;
    for scen in &scens {
        let problems = load_scen(scen).unwrap_or_else(|e| panic!("{e}"));
        let (mut worst, mut count) = (0.0f64, 0);
        for problem in &problems {
            let name = problem.map_name().to_string();
            let map = maps.entry(name.clone()).or_insert_with(|| {
                GridMap::load(&dir.join(&name)).unwrap_or_else(|e| panic!("{e}"))
            });
            check_fits(problem, map, scen).unwrap_or_else(|e| panic!("{e}"));
            let path = shortest_path(map, problem.start, problem.goal)
                .unwrap_or_else(|| panic!("{}:{}: no path", scen.display(), problem.line));
            let error = (path.length - problem.optimal).abs();
            assert!(
                error <= tolerance(problem.optimal_decimals),
                "{}:{}: octile A* finds {}, the file says {}",
                scen.display(),
                problem.line,
                path.length,
                problem.optimal
            );
            worst = worst.max(error);
            count += 1;
        }
        println!(
            "{}: {count} of {count} optima reproduced, largest difference {worst:.2e}",
            name_of(scen)
        );
        total += count;
    }
    println!("{total} problems in {} files", scens.len());
}

fn name_of(path: &Path) -> String {
    path.file_name().unwrap().to_string_lossy().into_owned()
}
