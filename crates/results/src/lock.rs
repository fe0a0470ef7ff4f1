//! One live run per results directory: a lock file holding the run's process id.

use std::fs::{self, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};

use crate::directory::remove_if_present;

/// The lock file a run holds in its directory.
pub const LOCK_FILE: &str = ".lock";

/// Exclusive use of a results directory by one live run: a lock file holding the run's process
/// id, created atomically, removed when the run ends. A lock left by a process that no longer
/// runs (killed, crashed) is taken over with a warning.
pub struct DirLock {
    path: PathBuf,
}

impl DirLock {
    /// Takes the lock of `dir`, or says which live run holds it.
    pub fn acquire(dir: &Path) -> anyhow::Result<Self> {
        let path = dir.join(LOCK_FILE);
        for _ in 0..2 {
            match OpenOptions::new().write(true).create_new(true).open(&path) {
                Ok(mut file) => {
                    write!(file, "{}", std::process::id())?;
                    return Ok(Self { path });
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    let holder = fs::read_to_string(&path)
                        .ok()
                        .and_then(|t| t.trim().parse::<u32>().ok());
                    match holder {
                        Some(pid) if process_is_harness(pid) => bail!(
                            "{} is in use by another harness run (process {pid}); wait for it, or \
                                choose another --out",
                            dir.display()
                        ),
                        _ => {
                            eprintln!(
                                "warning: {} was locked by a run that is no longer running ({}); \
                                    taking it over",
                                dir.display(),
                                holder.map_or("unreadable lock".to_string(), |p| format!(
                                    "process {p}"
                                ))
                            );
                            remove_if_present(&path)?;
                        }
                    }
                }
                Err(e) => {
                    return Err(e).with_context(|| format!("cannot create {}", path.display()));
                }
            }
        }
        bail!(
            "{} keeps being locked; is another run starting there?",
            dir.display()
        )
    }
}

impl Drop for DirLock {
    fn drop(&mut self) {
        let _ = fs::remove_file(&self.path);
    }
}

/// Whether process `pid` is alive and is a harness (so a reused pid is not mistaken for one).
/// Where `/proc` is missing, any lock is taken as live.
fn process_is_harness(pid: u32) -> bool {
    if !Path::new("/proc/self").exists() {
        return true;
    }
    fs::read(format!("/proc/{pid}/cmdline"))
        .is_ok_and(|cmd| String::from_utf8_lossy(&cmd).contains("harness"))
}
