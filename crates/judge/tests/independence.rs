//! The judge decides collisions with its own predicates only, by construction: the planners'
//! exact tests (segments against segments and boxes, arcs against points and segments, every
//! obstacle's `Intersects`) are the `collision` crate's, and `geometry` holds shapes, arcs and
//! curves as data with their points, boxes and point containment. The judge may depend on
//! `geometry` and `scenario` alone, so it cannot call a planner's fast path; this test keeps its
//! manifest so.

use std::path::Path;

/// The manifest names no crate that holds the collision world or a planner.
#[test]
fn the_judge_depends_on_geometry_and_scenarios_only() {
    let manifest =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml")).unwrap();
    let table: toml::Table = toml::from_str(&manifest).unwrap();
    let deps: Vec<&String> = table["dependencies"].as_table().unwrap().keys().collect();
    assert_eq!(deps, ["geometry", "scenario"]);
}
