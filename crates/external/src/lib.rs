//! Planners in any language: a command that reads one JSON request per line on its stdin and
//! writes one JSON reply per line on its stdout (`docs/external-planners.md`).
//!
//! - [`protocol`]: the request the harness writes and the reply it reads.
//! - [`process`]: one running command, asked with a deadline, killed when it misbehaves.
//!
//! Design choice: [`External`] keeps a pool of idle processes. A trial takes one (starting the
//! command when none is idle) and puts it back after a good reply, so a run starts the command
//! once per worker thread and keeps it for many trials; a process that faults (exits, hangs past
//! its time limit, writes something that is not a reply) is dropped, and the next trial starts a
//! fresh one. Every fault is a failed trial whose reason says what happened, never a failed run.

pub mod process;
pub mod protocol;

use std::path::PathBuf;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use planner_core::{
    ChaCha8Rng, Counters, Failure, Outcome, ParamError, PlanOptions, Planner, Problem,
};
use serde::{Deserialize, Serialize};

pub use process::Process;
pub use protocol::Steering;

/// An external planner's parameters, as an experiment's `[[planners]]` table gives them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ExternalParams {
    /// The program and its arguments: `["python3", "my_planner.py"]`.
    pub command: Vec<String>,
    /// The directory the command runs in, so relative paths in it resolve there; an experiment
    /// file sets it to its own directory unless given.
    pub working_dir: String,
    /// Passed through, as JSON, in every request's `params`.
    pub params: toml::Table,
    /// How the harness joins the reply's poses: `point` (straight segments) or `dubins`.
    pub steering: Steering,
    /// The time limit sent with each request when the experiment sets none, in milliseconds.
    pub time_limit_ms: u64,
    /// How long past the time limit a reply may take before the process is killed.
    pub grace_ms: u64,
}

impl Default for ExternalParams {
    fn default() -> Self {
        Self {
            command: Vec::new(),
            working_dir: ".".to_string(),
            params: toml::Table::new(),
            steering: Steering::Point,
            time_limit_ms: 10_000,
            grace_ms: 1_000,
        }
    }
}

impl ExternalParams {
    /// Checks that there is a command and the limits are positive.
    pub fn check(&self) -> Result<(), ParamError> {
        if self
            .command
            .first()
            .is_none_or(|program| program.is_empty())
        {
            return Err(ParamError {
                param: "command",
                message: "must name the program to run and its arguments, as in \
                    [\"python3\", \"my_planner.py\"]"
                    .to_string(),
            });
        }
        ParamError::at_least_one("time_limit_ms", self.time_limit_ms)?;
        ParamError::at_least_one("grace_ms", self.grace_ms)
    }
}

/// A planner that asks a command over a pipe.
pub struct External {
    params: ExternalParams,
    /// `params.params` as the JSON every request carries.
    params_json: String,
    /// Where the commands' stderr goes (appended); none: this process's stderr.
    log: Option<PathBuf>,
    idle: Mutex<Vec<Process>>,
}

impl External {
    /// The planner of `params` (checked), its commands' stderr appended to `log`.
    pub fn new(params: ExternalParams, log: Option<PathBuf>) -> Result<Self, ParamError> {
        params.check()?;
        let params_json = serde_json::to_string(&params.params).map_err(|e| ParamError {
            param: "params",
            message: format!("cannot be written as JSON: {e}"),
        })?;
        Ok(Self {
            params,
            params_json,
            log,
            idle: Mutex::new(Vec::new()),
        })
    }

    fn take_process(&self) -> Result<Process, String> {
        let idle = self.idle.lock().unwrap_or_else(|e| e.into_inner()).pop();
        match idle {
            Some(process) => Ok(process),
            None => Process::start(
                &self.params.command,
                self.params.working_dir.as_ref(),
                self.log.as_deref(),
            ),
        }
    }

    fn put_back(&self, process: Process) {
        self.idle
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(process);
    }
}

impl Planner for External {
    fn plan(&self, problem: &Problem, _: &mut ChaCha8Rng, options: &PlanOptions) -> Outcome {
        let fault = |why: String| Outcome::failed(Failure::External(why), Counters::default());
        let now = Instant::now();
        let limit = options.deadline.map_or(
            Duration::from_millis(self.params.time_limit_ms),
            |deadline| deadline.saturating_duration_since(now),
        );
        // The deadline was set a moment ago: round, so a 300 ms limit is sent as 300.
        let limit_ms = limit.as_micros().div_ceil(1000) as u64;
        let request = protocol::request(problem, options, &self.params_json, limit_ms);
        let mut process = match self.take_process() {
            Ok(process) => process,
            Err(why) => return fault(why),
        };
        let cpu_before = process.cpu_time();
        let grace = Duration::from_millis(self.params.grace_ms);
        let line = match process.ask(request, now + limit + grace) {
            Ok(line) => line,
            Err(Some(why)) => return fault(why),
            Err(None) => {
                return fault(format!(
                    "no reply within the time limit of {limit_ms} ms and {} ms grace; killed",
                    grace.as_millis()
                ));
            }
        };
        let cpu = cpu_before
            .zip(process.cpu_time())
            .map(|(before, after)| after.saturating_sub(before));
        match protocol::outcome(&line, problem, self.params.steering) {
            Ok((mut outcome, events)) => {
                self.put_back(process);
                // The planner's own account of its CPU time, when it gives one, else the
                // process's as measured from outside.
                outcome.process_cpu = outcome.process_cpu.or(cpu);
                if let Some(trace) = &options.trace {
                    events.into_iter().for_each(|e| trace.push(e));
                }
                outcome
            }
            // Whatever it wrote, the process is out of step with the protocol: start afresh.
            Err(why) => fault(why),
        }
    }
}
