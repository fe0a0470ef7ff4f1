//! Fuzzing the scenario loader: mutated scenario files (bytes flipped, inserted, deleted, lines
//! duplicated or dropped, numbers replaced by extreme values) must load or fail with an error,
//! never panic. 500 seeded cases under `cargo test`; `cargo xtask stress-check` (in CI) runs
//! 10 000 (`FUZZ_CASES`).

use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use scenario::{Scenario, SourceFile};

const BASE: &str = r#"name = "fuzz"
bounds = { min = [0.0, 0.0], max = [10.0, 10.0] }
start = [1.0, 1.0, 0.5]
goal = [9.0, 9.0]
goal_tolerance = 0.1

[[obstacles]]
type = "circle"
center = [5.0, 5.0]
radius = 1.0

[[obstacles]]
type = "rect"
min = [2.0, 6.0]
max = [3.0, 8.0]

[[obstacles]]
type = "polygon"
points = [[6.0, 1.0], [8.0, 1.0], [7.0, 3.0]]
"#;

const EXTREMES: [&str; 12] = [
    "nan",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "5e-324",
    "0",
    "-0.0",
    "9223372036854775807",
    "-1",
    "\"x\"",
    "[]",
];

#[derive(Clone, Debug)]
enum Edit {
    Flip(usize, u8),
    Insert(usize, u8),
    Delete(usize),
    DropLine(usize),
    DuplicateLine(usize),
    Number(usize, usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (any::<usize>(), any::<u8>()).prop_map(|(i, b)| Edit::Flip(i, b)),
        (any::<usize>(), any::<u8>()).prop_map(|(i, b)| Edit::Insert(i, b)),
        any::<usize>().prop_map(Edit::Delete),
        any::<usize>().prop_map(Edit::DropLine),
        any::<usize>().prop_map(Edit::DuplicateLine),
        (any::<usize>(), 0..EXTREMES.len()).prop_map(|(i, k)| Edit::Number(i, k)),
    ]
}

fn apply(text: &str, edit: &Edit) -> Vec<u8> {
    let mut bytes = text.as_bytes().to_vec();
    let lines: Vec<&str> = text.lines().collect();
    match *edit {
        Edit::Flip(i, b) => {
            let i = i % bytes.len();
            bytes[i] = b;
        }
        Edit::Insert(i, b) => bytes.insert(i % (bytes.len() + 1), b),
        Edit::Delete(i) => {
            bytes.remove(i % bytes.len());
        }
        Edit::DropLine(i) => {
            let keep: Vec<&str> = lines
                .iter()
                .enumerate()
                .filter(|(k, _)| *k != i % lines.len())
                .map(|(_, l)| *l)
                .collect();
            bytes = keep.join("\n").into_bytes();
        }
        Edit::DuplicateLine(i) => {
            let mut all = lines.clone();
            all.insert(i % lines.len(), lines[i % lines.len()]);
            bytes = all.join("\n").into_bytes();
        }
        Edit::Number(i, k) => {
            // Replace the i-th number-looking token.
            let mut out = String::new();
            let mut count = 0;
            let mut chars = text.chars().peekable();
            while let Some(c) = chars.next() {
                if c.is_ascii_digit() {
                    let mut token = c.to_string();
                    while chars
                        .peek()
                        .is_some_and(|d| d.is_ascii_digit() || *d == '.')
                    {
                        token.push(chars.next().unwrap());
                    }
                    let total = text.matches(|ch: char| ch.is_ascii_digit()).count().max(1);
                    out.push_str(if count == i % total {
                        EXTREMES[k]
                    } else {
                        &token
                    });
                    count += 1;
                } else {
                    out.push(c);
                }
            }
            bytes = out.into_bytes();
        }
    }
    bytes
}

/// Seeded mutations: `FUZZ_CASES`, else 500.
fn fuzz_cases() -> u32 {
    std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(500)
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: fuzz_cases(),
        rng_seed: RngSeed::Fixed(0xF022),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn mutated_scenarios_load_or_fail_without_panicking(
        edits in prop::collection::vec(edit(), 1..4),
    ) {
        let mut text = BASE.to_string();
        for e in &edits {
            text = String::from_utf8_lossy(&apply(&text, e)).into_owned();
        }
        let loaded = Scenario::from_source(&SourceFile::new("fuzz.toml", text.clone()));
        if let Err(e) = loaded {
            // Every error names the file.
            prop_assert!(e.to_string().starts_with("fuzz.toml"), "{e}");
        }
    }
}
