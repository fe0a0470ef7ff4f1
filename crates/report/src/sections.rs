//! Which optional sections a report has, in the order they appear.
//!
//! Design choice: the list is the one place that names the sections; everything else reaches
//! them through [`crate::section::Section`].

use crate::inputs::Inputs;
use crate::paper::Paper;
use crate::peers::Peers;
use crate::section::Section;

/// Every optional section, in report order.
const SECTIONS: [&dyn Section; 2] = [&Paper, &Peers];

/// The sections this run's report has.
pub(crate) fn active(cx: &Inputs<'_>) -> Vec<&'static dyn Section> {
    SECTIONS.iter().copied().filter(|s| s.active(cx)).collect()
}
