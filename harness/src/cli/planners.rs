//! `harness planners`: every planner id with its kind, steering, summary and parameter
//! defaults, built-in ones and registered ones alike.
//!
//! Design choice: the list is the registry's, so a planner is listed by being registered.

use std::io::Write;
use std::process::ExitCode;

use crate::registry;

/// `harness planners`: every id with its kind, steering, summary and parameter defaults.
pub(super) fn list_planners(out: &mut impl Write) -> anyhow::Result<ExitCode> {
    for p in registry::all() {
        writeln!(
            out,
            "{} ({}, {})\n    {}",
            p.id,
            p.kind.name(),
            p.steering.name(),
            p.summary
        )?;
        for (name, default) in p.defaults() {
            writeln!(out, "    {name} = {default}")?;
        }
        writeln!(out)?;
    }
    Ok(ExitCode::SUCCESS)
}
