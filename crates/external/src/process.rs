//! One running planner command: started with piped stdin and stdout, asked one line at a time,
//! killed when it misbehaves.
//!
//! Design choice: a thread per process owns both pipes and does the blocking writes and reads, so
//! the trial's thread only waits on a channel with a deadline. A command that hangs, stops
//! reading its input or never ends its line is then just a missed deadline: the process is
//! killed, which closes its pipes and lets the thread end. The CPU time a trial used is read from
//! `/proc` before and after it (Linux), as the sum over the process's threads.

use std::fs::File;
use std::io::{BufRead, BufReader, Write};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender};
use std::time::{Duration, Instant};

/// What the I/O thread hands back for one request: the reply line, the end of the command's
/// output, or an error writing the request or reading the reply.
enum Answer {
    Line(String),
    End,
    /// The output ended with the request still unread in the command's input.
    Untaken,
    WriteFailed(std::io::Error),
    ReadFailed(std::io::Error),
}

/// A started command.
pub struct Process {
    child: Child,
    requests: Option<Sender<String>>,
    answers: Receiver<Answer>,
}

/// How long a command has to exit after its input ends before it is killed.
const EXIT_GRACE: Duration = Duration::from_secs(2);

impl Process {
    /// Starts `command` (program and arguments) in `dir`, its stderr appended to `log` (or
    /// passed through when there is none).
    pub fn start(command: &[String], dir: &Path, log: Option<&Path>) -> Result<Self, String> {
        let (program, args) = command.split_first().ok_or("the command is empty")?;
        let stderr = match log {
            Some(path) => Stdio::from(
                File::options()
                    .create(true)
                    .append(true)
                    .open(path)
                    .map_err(|e| format!("cannot open its log {}: {e}", path.display()))?,
            ),
            None => Stdio::inherit(),
        };
        let mut child = Command::new(program)
            .args(args)
            .current_dir(dir)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(stderr)
            .spawn()
            .map_err(|e| format!("cannot start {program:?} in {}: {e}", dir.display()))?;
        let stdin = child.stdin.take().expect("stdin is piped");
        let stdout = child.stdout.take().expect("stdout is piped");
        let (requests, inbox) = mpsc::channel::<String>();
        let (outbox, answers) = mpsc::channel();
        std::thread::Builder::new()
            .name(format!("pipe-{}", child.id()))
            .spawn(move || serve(stdin, BufReader::new(stdout), &inbox, &outbox))
            .map_err(|e| format!("cannot start its I/O thread: {e}"))?;
        Ok(Self {
            child,
            requests: Some(requests),
            answers,
        })
    }

    /// Writes `request` as one line and waits for one line back until `deadline` (killing the
    /// process when it passes, which the error names as `None`), or says what went wrong. After
    /// an error the process is of no further use: drop it.
    pub fn ask(&mut self, request: String, deadline: Instant) -> Result<String, Option<String>> {
        let sent = self.requests.as_ref().map(|r| r.send(request));
        if !matches!(sent, Some(Ok(()))) {
            return Err(Some(self.ended("stopped before the request was sent")));
        }
        let wait = deadline.saturating_duration_since(Instant::now());
        Err(Some(match self.answers.recv_timeout(wait) {
            Ok(Answer::Line(line)) => return Ok(line),
            Ok(Answer::End) => self.ended("closed its output before replying"),
            Ok(Answer::Untaken) => {
                self.ended("did not take the request (it ended with the request unread)")
            }
            Ok(Answer::WriteFailed(e)) => self.ended(&format!("did not take the request ({e})")),
            Ok(Answer::ReadFailed(e)) => format!("reply could not be read: {e}"),
            Err(RecvTimeoutError::Timeout) => {
                self.kill();
                return Err(None);
            }
            Err(RecvTimeoutError::Disconnected) => self.ended("lost its I/O thread"),
        }))
    }

    /// `what` happened, with how the process ended (waiting briefly for it to).
    fn ended(&mut self, what: &str) -> String {
        match self.wait_for_exit(EXIT_GRACE) {
            Some(status) => format!("{what}: {status}"),
            None => {
                self.kill();
                format!("{what}; still running, killed")
            }
        }
    }

    fn wait_for_exit(&mut self, grace: Duration) -> Option<std::process::ExitStatus> {
        let until = Instant::now() + grace;
        loop {
            match self.child.try_wait() {
                Ok(Some(status)) => return Some(status),
                Ok(None) if Instant::now() < until => std::thread::sleep(Duration::from_millis(2)),
                _ => return None,
            }
        }
    }

    fn kill(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }

    /// The CPU time the process has used so far, over all its threads, if `/proc` tells.
    pub fn cpu_time(&self) -> Option<Duration> {
        cpu_time(self.child.id())
    }
}

impl Drop for Process {
    /// Ends the command's input, which tells it to exit, and kills it if it does not.
    fn drop(&mut self) {
        self.requests = None;
        if self.wait_for_exit(EXIT_GRACE).is_none() {
            self.kill();
        }
    }
}

/// The I/O thread: for each request, writes it and reads one line back.
fn serve(
    mut stdin: std::process::ChildStdin,
    mut stdout: BufReader<std::process::ChildStdout>,
    inbox: &Receiver<String>,
    outbox: &Sender<Answer>,
) {
    for mut request in inbox {
        request.push('\n');
        if let Err(e) = stdin
            .write_all(request.as_bytes())
            .and_then(|()| stdin.flush())
        {
            let _ = outbox.send(Answer::WriteFailed(e));
            return;
        }
        let mut line = String::new();
        let answer = match stdout.read_line(&mut line) {
            Ok(0) if unread(&stdin) => Answer::Untaken,
            Ok(0) => Answer::End,
            Ok(_) => Answer::Line(line),
            Err(e) => Answer::ReadFailed(e),
        };
        let last = !matches!(answer, Answer::Line(_));
        if outbox.send(answer).is_err() || last {
            return;
        }
    }
}

/// Whether bytes written to the command's input are still unread there (a pipe's buffer
/// outlives its reader while the writing end is open).
#[cfg(unix)]
fn unread(stdin: &std::process::ChildStdin) -> bool {
    rustix::io::ioctl_fionread(stdin).is_ok_and(|n| n > 0)
}

#[cfg(not(unix))]
fn unread(_: &std::process::ChildStdin) -> bool {
    false
}

/// Linux's fixed unit of the times in `/proc/<pid>/stat` (`USER_HZ`).
const USER_HZ: u64 = 100;

/// CPU time of process `pid`: the sum of its threads' run times in nanoseconds from
/// `/proc/<pid>/task/*/schedstat`, or, where the kernel keeps no such account, its user and
/// system time in clock ticks from `/proc/<pid>/stat`. (Public for the overhead benchmark.)
pub fn cpu_time(pid: u32) -> Option<Duration> {
    let tasks = std::fs::read_dir(format!("/proc/{pid}/task")).ok()?;
    let mut nanos = 0u64;
    for task in tasks.flatten() {
        let text = std::fs::read_to_string(task.path().join("schedstat")).ok()?;
        nanos += text.split_whitespace().next()?.parse::<u64>().ok()?;
    }
    if nanos > 0 {
        return Some(Duration::from_nanos(nanos));
    }
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // The fields after the command name, which is in parentheses and may hold spaces.
    let fields: Vec<&str> = stat.rsplit_once(')')?.1.split_whitespace().collect();
    let ticks: u64 = fields.get(11)?.parse::<u64>().ok()? + fields.get(12)?.parse::<u64>().ok()?;
    Some(Duration::from_millis(ticks * 1000 / USER_HZ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn this_process_has_used_some_cpu_time() {
        let spent = cpu_time(std::process::id()).expect("/proc is readable");
        let busy = Instant::now();
        let mut x = 0u64;
        while busy.elapsed() < Duration::from_millis(30) {
            x = std::hint::black_box(x.wrapping_add(1));
        }
        let later = cpu_time(std::process::id()).unwrap();
        assert!(later > spent, "{later:?} after {spent:?}");
    }
}
