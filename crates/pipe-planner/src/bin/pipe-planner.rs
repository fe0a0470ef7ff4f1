//! A planner over the pipe protocol (`docs/external-planners.md`) for testing the harness: it
//! answers every request with the straight line from start to goal, deterministically, unless
//! told to misbehave on one trial.
//!
//! Usage: `pipe-planner [BEHAVIOUR TRIAL]`, where BEHAVIOUR is one of
//! - `exit`: exit with status 3 on that trial instead of replying;
//! - `hang`: never reply on that trial;
//! - `garbage`: write a line that is not JSON on that trial;
//! - `unknown-key`: reply with a misspelt counter on that trial;
//! - `refuse`: reply `failed` with the reason "refused" on that trial;
//! - `busy`: spin for TRIAL milliseconds on every trial before replying;
//! - `quit`: exit at once, before reading anything, when the process starts;
//! - `silent`: never send events, even when asked for them;
//! - `bad-events`: when asked for events on that trial, send an edge between vertices never
//!   added;
//! - `wait`: on every trial, wait TRIAL units of time at the start (a number, here), then drive
//!   the straight line at the request's top speed, and reply with the times.
//!
//! Every trial also writes `trial N` and `time_limit_ms M` (the request's) to stderr. The
//! counts in a reply are functions of the trial and seed alone (`samples` = seed mod 1000,
//! `iterations` = trial), so reruns agree exactly. Asked for its events (`"trace": true`), it
//! sends one `sample` per sample (at the goal), its one collision check (the straight line,
//! free) and its path, so they tally to its counts.

use std::io::{BufRead, Write};
use std::time::{Duration, Instant};

use serde_json::Value;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let behaviour = args.first().map_or("", String::as_str);
    let at: u64 = args.get(1).and_then(|t| t.parse().ok()).unwrap_or(u64::MAX);
    if behaviour == "quit" {
        std::process::exit(4);
    }
    let stdin = std::io::stdin();
    let mut stdout = std::io::stdout().lock();
    for line in stdin.lock().lines() {
        let request: Value = serde_json::from_str(&line.expect("stdin is readable"))
            .expect("the harness writes JSON");
        let trial = request["trial"].as_u64().expect("a trial index");
        let seed = request["seed"].as_u64().expect("a seed");
        // One write per line: the processes of a run share one log.
        let limit = &request["time_limit_ms"];
        let _ = std::io::stderr()
            .write_all(format!("trial {trial}\ntime_limit_ms {limit}\n").as_bytes());
        if behaviour == "busy" {
            spin(Duration::from_millis(at));
        }
        let reply = match behaviour {
            "exit" if trial == at => std::process::exit(3),
            "hang" if trial == at => loop {
                std::thread::sleep(Duration::from_secs(60));
            },
            "garbage" if trial == at => "this is not a reply".to_string(),
            "unknown-key" if trial == at => r#"{"status":"solved","colision_checks":1}"#.into(),
            "refuse" if trial == at => r#"{"status":"failed","failure":"refused"}"#.into(),
            "wait" => {
                let wait = args.get(1).and_then(|w| w.parse().ok()).unwrap_or(0.0);
                waited(&request["problem"], wait)
            }
            _ => {
                let traced = request["trace"] == true && behaviour != "silent";
                let broken = behaviour == "bad-events" && trial == at;
                straight(&request["problem"], trial, seed, traced, broken)
            }
        };
        writeln!(stdout, "{reply}").expect("stdout is writable");
        stdout.flush().expect("stdout is writable");
    }
}

/// The straight line from start to goal as a solved reply, with its events when `traced`
/// (broken ones when `broken`).
fn straight(problem: &Value, trial: u64, seed: u64, traced: bool, broken: bool) -> String {
    let (start, goal) = (&problem["start"], &problem["goal"]);
    let mut reply = serde_json::json!({
        "status": "solved",
        "path": [start, goal],
        "samples": seed % 1000,
        "iterations": trial,
        "collision_checks": 1,
    });
    if traced {
        let ends = [&start[0], &start[1], &goal[0], &goal[1]];
        let [x0, y0, x1, y1] = ends.map(|v| v.as_f64().expect("coordinates are numbers"));
        let mut events: Vec<Value> = (0..seed % 1000)
            .map(|_| serde_json::json!({"event": "sample", "at": [x1, y1]}))
            .collect();
        events.push(serde_json::json!({"event": "check", "shape": "segment",
            "from": [x0, y0], "to": [x1, y1], "free": true}));
        if broken {
            events.push(serde_json::json!({"event": "edge", "from": 0, "to": 7,
                "kind": "connection"}));
        }
        let cost = (x1 - x0).hypot(y1 - y0);
        events.push(
            serde_json::json!({"event": "path", "points": [[x0, y0], [x1, y1]],
            "cost": cost}),
        );
        reply["events"] = Value::Array(events);
    }
    reply.to_string()
}

/// The straight line driven after a wait at the start, as a timed reply.
fn waited(problem: &Value, wait: f64) -> String {
    let (start, goal) = (&problem["start"], &problem["goal"]);
    let speed = problem["speed"].as_f64().unwrap_or(1.0);
    let coordinate = |v: &Value, i: usize| v[i].as_f64().expect("coordinates are numbers");
    let run = (coordinate(goal, 0) - coordinate(start, 0))
        .hypot(coordinate(goal, 1) - coordinate(start, 1));
    serde_json::json!({
        "status": "solved",
        "path": [start, start, goal],
        "times": [0.0, wait, wait + run / speed],
        "collision_checks": 0,
    })
    .to_string()
}

/// Spins until this thread has run for `cpu` (its own CPU time, so a loaded machine that
/// gives it less of the processor makes it spin longer, not use less).
fn spin(cpu: Duration) {
    let start = Instant::now();
    let ran_from = thread_cpu();
    let mut x = 0u64;
    loop {
        let ran = match (ran_from, thread_cpu()) {
            (Some(a), Some(b)) => b.saturating_sub(a),
            _ => start.elapsed(),
        };
        if ran >= cpu {
            break;
        }
        for _ in 0..1000 {
            x = std::hint::black_box(x.wrapping_mul(31).wrapping_add(7));
        }
    }
}

/// This thread's time on the processor so far (Linux's schedstat; `None` elsewhere, where
/// `spin` counts wall time).
fn thread_cpu() -> Option<Duration> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let nanos: u64 = text.split_whitespace().next()?.parse().ok()?;
    Some(Duration::from_nanos(nanos))
}
