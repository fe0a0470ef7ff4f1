//! The harness's command line, built in this package so its tests can run, kill and resume the
//! harness beside the `pipe-planner` binary they point it at.

fn main() -> std::process::ExitCode {
    harness::cli::main()
}
