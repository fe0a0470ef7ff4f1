//! The bench report's scale section: `harness run`, `merge` and `report` at 10^5 to 4·10^6
//! trials of `dccppa-code` on `paper-code`, each process's wall time and peak resident memory
//! as GNU time (`/usr/bin/time`) measures them, against the targets.
//!
//! Design choice: every figure is one process measured from outside, so the harness's own
//! accounting cannot flatter it; memory is the kernel's peak resident set of that process.

use std::fmt::Write as _;
use std::path::Path;
use std::process::Command;

use anyhow::{Context, bail};

/// Wall seconds and peak resident MB of one process.
struct Measured {
    seconds: f64,
    peak_mb: f64,
}

/// Runs `harness args...` under `/usr/bin/time`.
fn measure(root: &Path, args: &[&str]) -> anyhow::Result<Measured> {
    let out = Command::new("/usr/bin/time")
        .args(["-f", "%e %M"])
        .arg(root.join("target/release/harness"))
        .args(args)
        .current_dir(root)
        .output()
        .context("cannot start /usr/bin/time (GNU time: apt-get install time)")?;
    if !out.status.success() {
        bail!(
            "harness {} failed: {}",
            args.join(" "),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let stderr = String::from_utf8_lossy(&out.stderr);
    let last = stderr.lines().last().unwrap_or_default();
    let mut fields = last.split_whitespace();
    let seconds: f64 = fields
        .next()
        .and_then(|f| f.parse().ok())
        .context("no time")?;
    let kib: f64 = fields
        .next()
        .and_then(|f| f.parse().ok())
        .context("no memory")?;
    Ok(Measured {
        seconds,
        peak_mb: kib / 1024.0,
    })
}

fn run_args<'a>(trials: &'a str, out: &'a str, shard: Option<&'a str>) -> Vec<&'a str> {
    let mut args = vec![
        "run",
        "--scenario",
        "scenarios/paper-code.toml",
        "--planner",
        "dccppa-code",
        "--trials",
        trials,
        "--seed",
        "1",
        "--threads",
        "2",
        "--quiet",
        "--force",
        "--out",
        out,
    ];
    if let Some(shard) = shard {
        args.extend(["--shard", shard]);
    }
    args
}

fn row(md: &mut String, what: &str, m: &Measured, max_s: Option<f64>, max_mb: Option<f64>) {
    let met = max_s.is_none_or(|s| m.seconds <= s) && max_mb.is_none_or(|mb| m.peak_mb <= mb);
    let target = match (max_s, max_mb) {
        (Some(s), Some(mb)) => format!("≤ {s} s, ≤ {mb} MB"),
        (None, Some(mb)) => format!("≤ {mb} MB"),
        _ => "–".to_string(),
    };
    let _ = writeln!(
        md,
        "| {what} | {:.1} s | {:.0} MB | {target} | {} |",
        m.seconds,
        m.peak_mb,
        if met { "yes" } else { "no" }
    );
}

/// The scale section, its runs in `scratch`.
pub fn section(root: &Path, scratch: &Path, md: &mut String) -> anyhow::Result<()> {
    let _ = writeln!(md, "## At scale\n");
    let _ = writeln!(
        md,
        "`dccppa-code` on `paper-code`, 2 threads; each figure one process measured by GNU time \
         (wall time, peak resident memory). Memory should not grow with the number of trials.\n"
    );
    let _ = writeln!(md, "| measurement | wall | peak memory | target | met |");
    let _ = writeln!(md, "| --- | ---: | ---: | ---: | :---: |");
    let dir = |name: &str| scratch.join(name).to_string_lossy().into_owned();
    for (trials, label) in [
        ("100000", "10^5"),
        ("1000000", "10^6"),
        ("4000000", "4·10^6"),
    ] {
        let out = dir(&format!("run-{trials}"));
        let m = measure(root, &run_args(trials, &out, None))?;
        let target = (trials == "1000000").then_some(10.0);
        row(
            md,
            &format!("`harness run`, {label} trials"),
            &m,
            target,
            Some(100.0),
        );
        if trials != "1000000" {
            std::fs::remove_dir_all(&out)?;
        }
    }
    let mut shards = Vec::new();
    for k in 1..=8 {
        let out = dir(&format!("shard-{k}"));
        let shard = format!("{k}/8");
        measure(root, &run_args("1000000", &out, Some(&shard)))?;
        shards.push(out);
    }
    let merged = dir("merged");
    let mut merge: Vec<&str> = vec!["merge"];
    merge.extend(shards.iter().map(String::as_str));
    merge.extend(["--out", &merged]);
    let m = measure(root, &merge)?;
    row(
        md,
        "`harness merge`, 8 shards of 125 000 trials",
        &m,
        Some(5.0),
        Some(100.0),
    );
    let m = measure(root, &["report", &dir("run-1000000")])?;
    row(
        md,
        "`harness report`, 10^6 trials",
        &m,
        Some(30.0),
        Some(500.0),
    );
    md.push('\n');
    Ok(())
}
