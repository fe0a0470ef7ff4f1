//! `cargo xtask slurm-check`: the SLURM array job of docs/cluster.md, scheduled by a real SLURM.
//!
//! It installs Debian's `slurm-wlm` and `munge` when they are missing (as root), starts `munged`
//! unless a working one answers, writes a one-node configuration for this machine (its hostname
//! and CPUs; process tracking by `/proc` and no task plugin, so neither systemd nor cgroups are
//! needed) under `target/xtask/slurm-check/`, starts `slurmctld` and `slurmd` on ports of their
//! own, submits that page's job script with `sbatch`, waits for it with `squeue`, checks every
//! array task completed (`scontrol`), runs its merge command, and checks the merged
//! `trials.csv` (timing aside) and `figures.json` equal the same experiment run whole. The
//! daemons it started are stopped by their process ids, on failure too. Nothing runs the shards
//! but SLURM: a job that is not scheduled fails the check.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use anyhow::{Context, bail, ensure};

/// The page, and its section, the job script and the merge command are read from.
const PAGE: &str = "docs/cluster.md";
const SECTION: &str = "## Running across machines (shards)";
/// How long the array job may take, queueing included.
const JOB_TIMEOUT: Duration = Duration::from_secs(900);

pub fn run(root: &Path) -> anyhow::Result<()> {
    let started = Instant::now();
    let scratch = crate::tools::target_dir(root)?.join("xtask/slurm-check");
    let _ = std::fs::remove_dir_all(&scratch);
    std::fs::create_dir_all(scratch.join("slurm/state"))?;
    std::fs::create_dir_all(scratch.join("slurm/spool"))?;
    let (script, merge) = page_commands(&root.join(PAGE))?;
    install_when_missing()?;
    let bin = build_harness(root)?;
    let mut daemons = Daemons::default();
    start_munge(&mut daemons)?;
    let conf = write_config(&scratch.join("slurm"))?;
    daemons.start("slurmctld", &conf, &scratch.join("slurm/slurmctld.pid"))?;
    daemons.start("slurmd", &conf, &scratch.join("slurm/slurmd.pid"))?;
    wait_for_idle_node(&conf)?;

    std::os::unix::fs::symlink(root.join("scenarios"), scratch.join("scenarios"))?;
    std::fs::write(scratch.join("job.sh"), &script)?;
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let job = submit(&scratch, &conf, &path)?;
    wait_for_job(&conf, &job)?;
    check_tasks_completed(&conf, &job)?;
    let mut merging = Command::new("sh");
    merging
        .args(["-c", &merge])
        .current_dir(&scratch)
        .env("PATH", &path);
    crate::tools::run(&mut merging, &format!("{PAGE}'s merge command `{merge}`"))?;

    let whole = scratch.join("whole");
    let mut single = Command::new(bin.join("harness"));
    single
        .args(whole_run_args(&script)?)
        .arg("--out")
        .arg(&whole)
        .current_dir(&scratch);
    crate::tools::run(&mut single, "the same experiment run whole")?;
    let big = scratch.join("results/big");
    let merged = crate::tools::without_timing(&big.join("trials.csv"))?;
    ensure!(
        merged == crate::tools::without_timing(&whole.join("trials.csv"))?,
        "the merged shards' trials.csv differs from the whole run's (timing aside)"
    );
    let figures = |dir: &Path| std::fs::read(dir.join("figures.json"));
    ensure!(
        figures(&big)? == figures(&whole)?,
        "the merged shards' figures.json differs from the whole run's"
    );
    daemons.stop_all();
    println!(
        "slurm-check: job {job} ran through SLURM, {} merged rows equal the whole run ({:.0} s)",
        merged.lines().count().saturating_sub(1),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

/// The job script (the first `sh` block of the page's shards section) and the merge command
/// (the second).
fn page_commands(page: &Path) -> anyhow::Result<(String, String)> {
    let text = std::fs::read_to_string(page)?;
    let section = text
        .split_once(SECTION)
        .with_context(|| format!("{PAGE} has no section {SECTION:?}"))?
        .1;
    let section = section.split("\n## ").next().unwrap_or(section);
    let blocks: Vec<&str> = section
        .split("```sh\n")
        .skip(1)
        .filter_map(|b| b.split_once("```").map(|(code, _)| code))
        .collect();
    match blocks[..] {
        [script, merge, ..] => Ok((script.to_string(), merge.trim().to_string())),
        _ => bail!("{PAGE}'s section {SECTION:?} needs a job script and a merge command"),
    }
}

/// The script's `harness` command without its shard, output and thread options: the same
/// experiment, run whole.
fn whole_run_args(script: &str) -> anyhow::Result<Vec<String>> {
    let joined = script.replace("\\\n", " ");
    let line = joined
        .lines()
        .find(|l| l.trim_start().starts_with("harness run"))
        .context("the job script runs no `harness run`")?;
    let words: Vec<&str> = line.split_whitespace().skip(1).collect();
    let mut args = Vec::new();
    let mut rest = words.iter();
    while let Some(word) = rest.next() {
        if ["--shard", "--out", "--threads"].contains(word) {
            rest.next();
        } else {
            args.push(word.trim_matches('"').to_string());
        }
    }
    Ok(args)
}

/// Installs SLURM and munge with apt when any of their programs is missing.
fn install_when_missing() -> anyhow::Result<()> {
    let programs = [
        "slurmctld",
        "slurmd",
        "sbatch",
        "squeue",
        "scontrol",
        "munged",
        "munge",
    ];
    crate::tools::apt_install_missing(&programs, &["slurm-wlm", "munge"])
}

fn build_harness(root: &Path) -> anyhow::Result<PathBuf> {
    let mut build = crate::tools::cargo(root);
    build.args(["build", "--quiet", "--release", "--package", "harness"]);
    crate::tools::run(&mut build, "cargo build --release -p harness")?;
    Ok(crate::tools::target_dir(root)?.join("release"))
}

/// The daemons this check started, stopped by process id when it ends (or fails).
#[derive(Default)]
struct Daemons {
    started: Vec<(String, u32)>,
}

impl Daemons {
    /// Starts SLURM daemon `name` with configuration `conf` and records the process id it writes
    /// to `pid_file`.
    fn start(&mut self, name: &str, conf: &Path, pid_file: &Path) -> anyhow::Result<()> {
        let mut daemon = Command::new(name);
        daemon.arg("-f").arg(conf);
        crate::tools::run(&mut daemon, name)?;
        let pid = read_pid(pid_file).with_context(|| format!("{name} wrote no process id"))?;
        self.started.push((name.to_string(), pid));
        Ok(())
    }

    fn stop_all(&mut self) {
        for (name, pid) in self.started.drain(..).rev() {
            let _ = Command::new("kill").arg(pid.to_string()).status();
            let gone = Instant::now();
            while Path::new(&format!("/proc/{pid}")).exists() && !is_zombie(pid) {
                if gone.elapsed() > Duration::from_secs(10) {
                    eprintln!("slurm-check: {name} ({pid}) ignored SIGTERM; killing it");
                    let _ = Command::new("kill").args(["-9", &pid.to_string()]).status();
                    break;
                }
                std::thread::sleep(Duration::from_millis(50));
            }
        }
    }
}

impl Drop for Daemons {
    fn drop(&mut self) {
        self.stop_all();
    }
}

fn is_zombie(pid: u32) -> bool {
    std::fs::read_to_string(format!("/proc/{pid}/stat"))
        .ok()
        .and_then(|s| {
            s.rsplit_once(')')
                .map(|(_, rest)| rest.trim_start().starts_with('Z'))
        })
        .unwrap_or(true)
}

/// The process id in `file`, waiting up to 10 s for the daemon to write it.
fn read_pid(file: &Path) -> Option<u32> {
    let waiting = Instant::now();
    while waiting.elapsed() < Duration::from_secs(10) {
        if let Some(pid) = std::fs::read_to_string(file)
            .ok()
            .and_then(|t| t.trim().parse().ok())
        {
            return Some(pid);
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    None
}

/// Uses a munged that answers, or starts one as the `munge` user.
fn start_munge(daemons: &mut Daemons) -> anyhow::Result<()> {
    if munge_answers() {
        return Ok(());
    }
    ensure!(
        crate::tools::is_root(),
        "no munged answers and starting one needs root"
    );
    std::fs::create_dir_all("/run/munge")?;
    let mut own = Command::new("chown");
    own.args(["munge:munge", "/run/munge"]);
    crate::tools::run(&mut own, "chown munge:munge /run/munge")?;
    if !Path::new("/etc/munge/munge.key").exists() {
        let mut key = Command::new("runuser");
        key.args(["-u", "munge", "--", "mungekey", "--create"]);
        crate::tools::run(&mut key, "mungekey --create")?;
    }
    let pid_file = Path::new("/run/munge/munged.pid");
    let _ = std::fs::remove_file(pid_file);
    let mut munged = Command::new("runuser");
    munged.args(["-u", "munge", "--", "munged"]);
    crate::tools::run(&mut munged, "munged")?;
    let pid = read_pid(pid_file).context("munged wrote no process id")?;
    daemons.started.push(("munged".to_string(), pid));
    ensure!(munge_answers(), "munged started but does not answer");
    Ok(())
}

fn munge_answers() -> bool {
    Command::new("sh")
        .args(["-c", "munge -n | unmunge"])
        .output()
        .is_ok_and(|o| o.status.success())
}

fn output(command: &mut Command, what: &str) -> anyhow::Result<String> {
    let out = command
        .output()
        .with_context(|| format!("cannot start {what}"))?;
    ensure!(
        out.status.success(),
        "{what} failed: {}",
        String::from_utf8_lossy(&out.stderr).trim()
    );
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// A one-node cluster of this machine, its files under `dir`.
fn write_config(dir: &Path) -> anyhow::Result<PathBuf> {
    let host = output(Command::new("hostname").arg("-s"), "hostname -s")?
        .trim()
        .to_string();
    let cpus = std::thread::available_parallelism().map_or(1, |n| n.get());
    let d = dir.display();
    let text = format!(
        "ClusterName=harness-check\nSlurmctldHost={host}\nSlurmUser=root\nSlurmdUser=root\n\
         AuthType=auth/munge\nProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n\
         SelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\nSchedulerType=sched/backfill\n\
         JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n\
         JobCompType=jobcomp/none\nMpiDefault=none\nReturnToService=2\n\
         StateSaveLocation={d}/state\nSlurmdSpoolDir={d}/spool\n\
         SlurmctldPidFile={d}/slurmctld.pid\nSlurmdPidFile={d}/slurmd.pid\n\
         SlurmctldLogFile={d}/slurmctld.log\nSlurmdLogFile={d}/slurmd.log\n\
         SlurmctldPort=6917\nSlurmdPort=6918\n\
         NodeName={host} CPUs={cpus} State=UNKNOWN\n\
         PartitionName=check Nodes={host} Default=YES MaxTime=INFINITE State=UP\n"
    );
    let conf = dir.join("slurm.conf");
    std::fs::write(&conf, text)?;
    Ok(conf)
}

fn slurm(program: &str, conf: &Path) -> Command {
    let mut command = Command::new(program);
    command.env("SLURM_CONF", conf);
    command
}

fn wait_for_idle_node(conf: &Path) -> anyhow::Result<()> {
    let waiting = Instant::now();
    loop {
        let state = output(slurm("sinfo", conf).args(["-h", "-o", "%T"]), "sinfo")?;
        if state.trim() == "idle" {
            return Ok(());
        }
        ensure!(
            waiting.elapsed() < Duration::from_secs(60),
            "the node did not come up (state {:?}); see {}",
            state.trim(),
            conf.with_file_name("slurmd.log").display()
        );
        std::thread::sleep(Duration::from_millis(250));
    }
}

/// Submits `job.sh` from `dir` with the harness on `path`; returns the job id.
fn submit(dir: &Path, conf: &Path, path: &str) -> anyhow::Result<String> {
    let id = output(
        slurm("sbatch", conf)
            .args(["--parsable", "--output", "slurm-%A_%a.out", "job.sh"])
            .current_dir(dir)
            .env("PATH", path),
        "sbatch job.sh",
    )?;
    Ok(id.trim().to_string())
}

fn wait_for_job(conf: &Path, job: &str) -> anyhow::Result<()> {
    let waiting = Instant::now();
    loop {
        let queued = output(slurm("squeue", conf).args(["-h", "-j", job]), "squeue")?;
        if queued.trim().is_empty() {
            return Ok(());
        }
        ensure!(
            waiting.elapsed() < JOB_TIMEOUT,
            "job {job} still queued or running after {} s:\n{queued}",
            JOB_TIMEOUT.as_secs()
        );
        std::thread::sleep(Duration::from_millis(500));
    }
}

/// Every task of array job `job` ended `COMPLETED` with exit code 0, as `scontrol` records it.
fn check_tasks_completed(conf: &Path, job: &str) -> anyhow::Result<()> {
    let shown = output(
        slurm("scontrol", conf).args(["show", "job", job]),
        "scontrol show job",
    )?;
    let states: Vec<&str> = shown
        .split_whitespace()
        .filter_map(|w| w.strip_prefix("JobState="))
        .collect();
    let codes: Vec<&str> = shown
        .split_whitespace()
        .filter_map(|w| w.strip_prefix("ExitCode="))
        .collect();
    ensure!(
        !states.is_empty() && states.iter().all(|s| *s == "COMPLETED"),
        "job {job}'s tasks ended {states:?}"
    );
    ensure!(
        codes.iter().all(|c| *c == "0:0"),
        "job {job}'s tasks exited {codes:?}"
    );
    Ok(())
}
