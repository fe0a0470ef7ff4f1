//! The `harness` command-line tool: the library's command line ([`harness::cli`]) with the
//! built-in planners.

use std::process::ExitCode;

fn main() -> ExitCode {
    harness::cli::main()
}
