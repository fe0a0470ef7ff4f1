//! Progress bars with time estimates for the long commands (`run`, `merge`, `report`), drawn on
//! stderr only when it is a terminal, so logs and pipes get none.
//!
//! Design choice: one constructor per kind of count (trials, steps), both hidden off a terminal
//! or with `--quiet`, so no command decides on its own when to draw.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

fn drawn(total: u64, template: &str, quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template(template)
            .expect("a valid template")
            .progress_chars("=> "),
    );
    bar
}

/// A bar over `total` trials, `done` of them already finished (a resumed run).
pub fn trials(total: u64, done: u64, quiet: bool) -> ProgressBar {
    let bar = drawn(
        total,
        "{bar:40} {pos}/{len} trials  {per_sec}  ETA {eta}",
        quiet,
    );
    bar.set_position(done);
    bar
}

/// A bar over the `total` maps whose optimum a run computes before its trials, each named as
/// it starts.
pub fn optima(total: u64, quiet: bool) -> ProgressBar {
    drawn(
        total,
        "{bar:30} {pos}/{len} optima (exact shortest paths)  {msg}  {elapsed} elapsed",
        quiet,
    )
}

/// A bar over `total` steps of a command, each named by the bar's message as it starts.
pub fn steps(total: u64) -> ProgressBar {
    drawn(
        total,
        "{bar:30} {pos}/{len} {msg}  {elapsed} elapsed, ETA {eta}",
        false,
    )
}
