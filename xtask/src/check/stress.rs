//! `cargo xtask stress-check`: the tests too long for `cargo test`, at full strength: 10 000
//! seeded mutations each of experiment and scenario files (`FUZZ_CASES`), and a million trials
//! killed four times and resumed, which must end byte-identical to an uninterrupted run.

use crate::tools::{self, cargo, workspace_root};

/// The fuzz cases `cargo test` runs 500 of.
const FUZZ_CASES: &str = "10000";

pub fn run() -> anyhow::Result<()> {
    let root = workspace_root();
    let mut scenarios = cargo(&root);
    scenarios.env("FUZZ_CASES", FUZZ_CASES).args([
        "test",
        "--locked",
        "--package",
        "scenario",
        "--test",
        "loader_fuzz",
    ]);
    tools::run(&mut scenarios, "10 000 mutated scenario files")?;
    let mut hardening = cargo(&root);
    hardening
        .env("FUZZ_CASES", FUZZ_CASES)
        .args([
            "test",
            "--locked",
            "--package",
            "harness",
            "--test",
            "hardening",
        ])
        .args(["--", "--include-ignored"]);
    tools::run(
        &mut hardening,
        "10 000 mutated experiment files and a million trials killed and resumed",
    )
}
