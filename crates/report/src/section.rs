//! The report's optional sections (`paper`, `peers`), which appear because the experiment asks
//! for them (`report = ["paper", "peers"]`), never because of planner ids: each behind the one
//! small trait [`Section`], whose hooks the report calls where the section has something to
//! add.
//!
//! Design choice: a hook has a default that adds nothing, so a section implements only the
//! parts it has; the report's own parts never test for a section by name.

use crate::charts;
use crate::inputs::Inputs;

/// One optional section of a report.
pub(crate) trait Section: Sync {
    /// Whether this run's report has the section (the experiment asks for it, and it has
    /// something to say).
    fn active(&self, cx: &Inputs<'_>) -> bool;

    /// The numbers it types in rather than computes, as the preamble names them.
    fn typed(&self) -> &'static str;

    /// Its sentence at the head of the answer, if it has one.
    fn answer(&self, _cx: &Inputs<'_>) -> Option<String> {
        None
    }

    /// Its tables and text, after the preamble.
    fn results(&self, cx: &Inputs<'_>, md: &mut String);

    /// Its charts of scenario `si`, as (file, caption) pairs appended to `out`.
    fn charts(
        &self,
        _cx: &Inputs<'_>,
        _si: usize,
        _out: &mut Vec<(String, String)>,
    ) -> anyhow::Result<()> {
        Ok(())
    }

    /// Its reference lines on scenario `si`'s convergence chart, for the planners `plotted`.
    fn references(
        &self,
        _cx: &Inputs<'_>,
        _si: usize,
        _plotted: &[&str],
        _out: &mut Vec<charts::Reference>,
    ) {
    }

    /// Its part of the timing section.
    fn timing(&self, _cx: &Inputs<'_>, _md: &mut String) {}

    /// Its part after the definitions.
    fn after_definitions(&self, _md: &mut String) {}
}
