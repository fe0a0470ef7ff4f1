//! The machine a run's timings were measured on (`meta.json`'s `machine`): CPU, cores,
//! operating system, and what compiled the harness.
//!
//! Design choice: this is a record, not an identity: two runs on different machines are the same
//! experiment, and every timing a report prints names the machine it comes from.

use serde::{Deserialize, Serialize};

/// Where and with what a run was measured.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Machine {
    /// The CPU's model name (`/proc/cpuinfo`), or `unknown`.
    pub cpu: String,
    /// The cores the run could use.
    pub cores: usize,
    /// The operating system and its kernel.
    pub os: String,
    /// The compiler that built the harness (`rustc --version`).
    pub rustc: String,
    /// The target it compiled for.
    pub target: String,
    /// The target features it compiled with (`sse2`, `avx2`, ...).
    pub target_features: Vec<String>,
}

impl Machine {
    /// One line naming it: `AMD EPYC 7B13, 2 cores, Debian 12 (Linux 6.1); rustc 1.95.0 for
    /// x86_64-unknown-linux-gnu`.
    pub fn describe(&self) -> String {
        format!(
            "{}, {} cores, {}; {} for {}",
            self.cpu, self.cores, self.os, self.rustc, self.target
        )
    }
}
