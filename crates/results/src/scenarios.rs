//! The scenario files a run read, copied into its results directory (`scenarios/<name>.toml`
//! with the map files beside it), and the digest `meta.json` records of each.
//!
//! Design choice: a copy is checked against its digest before anything reads it, so a report
//! draws the map the trials ran on or says that it cannot; the digest is of bytes alone, so
//! checking it needs no parser.

use std::fs;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::Context;

pub use crate::directory::SCENARIOS_DIR;
use crate::directory::{ScenarioIdentity, write_atomically};

/// FNV-1a, 64 bits: a stable digest (unlike std's hasher, it never changes between releases).
pub fn fnv1a64(bytes: &[u8]) -> String {
    let hash = bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    });
    format!("{hash:016x}")
}

/// FNV-1a 64 digest of a scenario: of its text alone when it reads no other file, otherwise of
/// the text and, for each file it reads, a zero byte, the file's relative path, a zero byte and
/// the file's bytes.
pub fn scenario_digest(text: &str, files: &[(PathBuf, Arc<[u8]>)]) -> String {
    let mut bytes = text.as_bytes().to_vec();
    for (relative, content) in files {
        bytes.push(0);
        bytes.extend_from_slice(relative.to_string_lossy().as_bytes());
        bytes.push(0);
        bytes.extend_from_slice(content);
    }
    fnv1a64(&bytes)
}

/// The copy of scenario `scenario` in results directory `dir`, when it and every map file it
/// reads are there and are the bytes the run read (their digest is the recorded one); else why
/// not.
pub fn verified_copy(dir: &Path, scenario: &ScenarioIdentity) -> Result<PathBuf, String> {
    let path = scenario_copy(dir, &scenario.name);
    let text = fs::read_to_string(&path).map_err(|e| {
        format!(
            "no copy of the scenario file: cannot read {}: {e}",
            path.display()
        )
    })?;
    let folder = path.parent().unwrap_or(dir);
    let files = scenario
        .files
        .iter()
        .map(|relative| Ok((relative.clone(), fs::read(folder.join(relative))?.into())))
        .collect::<std::io::Result<Vec<(PathBuf, Arc<[u8]>)>>>()
        .map_err(|e| format!("no copy of a map file it reads: {e}"))?;
    if scenario_digest(&text, &files) != scenario.digest {
        return Err(format!("{} is not the file the run read", path.display()));
    }
    Ok(path)
}

/// `path` with `.` dropped and each `..` folded into the part before it.
fn folded(path: &Path) -> PathBuf {
    use std::path::Component;
    let mut out = PathBuf::new();
    for part in path.components() {
        match part {
            Component::ParentDir
                if matches!(out.components().next_back(), Some(Component::Normal(_))) =>
            {
                out.pop();
            }
            Component::CurDir => {}
            other => out.push(other),
        }
    }
    out
}

/// The copy of scenario `name` in a results directory.
pub fn scenario_copy(dir: &Path, name: &str) -> PathBuf {
    dir.join(SCENARIOS_DIR).join(format!("{name}.toml"))
}

/// Copies the scenario copies of one results directory into another.
pub fn copy_scenario_copies(
    from: &Path,
    to: &Path,
    identity: &crate::Identity,
) -> anyhow::Result<()> {
    for scenario in &identity.scenarios {
        let source = scenario_copy(from, &scenario.name);
        let text =
            fs::read(&source).with_context(|| format!("cannot read {}", source.display()))?;
        let files: Vec<(PathBuf, std::sync::Arc<[u8]>)> = scenario
            .files
            .iter()
            .filter_map(|relative| {
                let copy = from.join(SCENARIOS_DIR).join(relative);
                fs::read(copy)
                    .ok()
                    .map(|bytes| (relative.clone(), bytes.into()))
            })
            .collect();
        write_scenario_copy(to, &scenario.name, &text, &files)?;
    }
    Ok(())
}

/// Writes the copy of scenario `name`: its file's `text` as `scenarios/<name>.toml` and the map
/// files it reads beside it at the same relative paths. A map file whose relative path leaves
/// the results directory is not copied (the report then draws no map for that scenario and
/// says why); two scenarios whose map files share a path must share their bytes too.
pub fn write_scenario_copy(
    dir: &Path,
    name: &str,
    text: &[u8],
    files: &[(PathBuf, std::sync::Arc<[u8]>)],
) -> anyhow::Result<()> {
    let folder = dir.join(SCENARIOS_DIR);
    fs::create_dir_all(&folder).with_context(|| format!("cannot create {}", folder.display()))?;
    write_atomically(&folder, &format!("{name}.toml"), |out| {
        use std::io::Write;
        Ok(out.write_all(text)?)
    })?;
    for (relative, bytes) in files {
        let Some(target) = inside(dir, &folder.join(relative)) else {
            continue;
        };
        if let Ok(existing) = fs::read(&target) {
            anyhow::ensure!(
                existing[..] == bytes[..],
                "{} is the copy of another scenario's map file of the same name and different \
                    bytes; give the map files distinct names",
                target.display()
            );
            continue;
        }
        let parent = target.parent().unwrap_or(dir);
        fs::create_dir_all(parent)
            .with_context(|| format!("cannot create {}", parent.display()))?;
        let file = target.file_name().unwrap_or_default().to_string_lossy();
        write_atomically(parent, &file, |out| {
            use std::io::Write;
            Ok(out.write_all(bytes)?)
        })?;
    }
    Ok(())
}

/// `path` with `..` folded, when it stays inside `dir`.
fn inside(dir: &Path, path: &Path) -> Option<PathBuf> {
    let folded = folded(path);
    let within = folded.strip_prefix(self::folded(dir)).ok()?;
    let escapes = within
        .components()
        .any(|c| matches!(c, std::path::Component::ParentDir));
    (!escapes).then_some(folded)
}
