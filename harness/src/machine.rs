//! This machine, as a run records it ([`results::machine::Machine`]): the CPU's model and the
//! operating system read from `/proc` and `/etc/os-release` where Linux has them, the cores
//! the run may use, and what `build.rs` recorded of the compiler.

use results::machine::Machine;

/// The machine this process runs on.
pub fn this_machine() -> Machine {
    let features = env!("HARNESS_TARGET_FEATURES");
    Machine {
        cpu: cpu_model().unwrap_or_else(|| "unknown".to_string()),
        cores: std::thread::available_parallelism().map_or(1, |n| n.get()),
        os: os_name(),
        rustc: env!("HARNESS_RUSTC_VERSION").to_string(),
        target: env!("HARNESS_TARGET").to_string(),
        target_features: features
            .split(',')
            .filter(|f| !f.is_empty())
            .map(str::to_string)
            .collect(),
    }
}

fn cpu_model() -> Option<String> {
    let info = std::fs::read_to_string("/proc/cpuinfo").ok()?;
    let line = info.lines().find(|l| l.starts_with("model name"))?;
    Some(line.split_once(':')?.1.trim().to_string())
}

fn os_name() -> String {
    let release = std::fs::read_to_string("/etc/os-release").ok();
    let pretty = release.as_deref().and_then(|text| {
        let line = text.lines().find(|l| l.starts_with("PRETTY_NAME="))?;
        Some(line["PRETTY_NAME=".len()..].trim_matches('"').to_string())
    });
    let kernel = std::fs::read_to_string("/proc/sys/kernel/osrelease")
        .ok()
        .map(|k| format!("{} {}", std::env::consts::OS, k.trim()));
    match (pretty, kernel) {
        (Some(p), Some(k)) => format!("{p} ({k})"),
        (Some(p), None) => p,
        (None, Some(k)) => k,
        (None, None) => std::env::consts::OS.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The record names a CPU, at least one core, the compiler and the target this test was
    /// built for.
    #[test]
    fn this_machine_is_described_in_full() {
        let m = this_machine();
        assert!(m.cores >= 1);
        assert!(m.rustc.starts_with("rustc "), "{}", m.rustc);
        assert!(m.target.contains(std::env::consts::ARCH), "{}", m.target);
        assert!(!m.os.is_empty() && !m.cpu.is_empty());
        assert!(m.describe().contains(&m.target));
    }
}
