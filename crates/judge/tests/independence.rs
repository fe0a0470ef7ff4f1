//! The judge decides collisions with its own predicates only.
//!
//! Cargo keeps the `collision` crate out of reach (the judge does not depend on it). What Cargo
//! cannot stop is a call into the predicates that `geometry` carries for the planners' fast path
//! (an arc's `meets_segment`, `spans` or `distance_to_point`, a shape's `contains`, a box's
//! `contains` or `overlaps`, the segment primitives): this test reads the judge's source and
//! fails on any of them, so the judge uses geometry's data (shapes, arcs, curves, their points
//! and boxes) but none of its verdicts.

use std::path::Path;

/// Calls of geometry's predicates, as they would be written.
const FORBIDDEN: [&str; 10] = [
    ".meets_segment(",
    ".spans(",
    ".distance_to_point(",
    ".contains(p",
    ".contains(a",
    ".overlaps(",
    "segments_intersect",
    "segment_intersects_aabb",
    "point_on_segment",
    "orient(",
];

#[test]
fn the_judge_calls_none_of_geometrys_predicates() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = 0;
    for entry in std::fs::read_dir(&src).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        files += 1;
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            for call in FORBIDDEN {
                assert!(
                    !code.contains(call),
                    "{}:{}: calls `{call}`, a predicate the planners share; the judge has its own",
                    path.display(),
                    n + 1
                );
            }
        }
    }
    assert!(files >= 4, "read {files} source files");
}

/// The manifest names no crate that holds the collision world or a planner.
#[test]
fn the_judge_depends_on_geometry_and_scenarios_only() {
    let manifest =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml")).unwrap();
    let table: toml::Table = toml::from_str(&manifest).unwrap();
    let deps: Vec<&String> = table["dependencies"].as_table().unwrap().keys().collect();
    assert_eq!(deps, ["geometry", "scenario"]);
}
