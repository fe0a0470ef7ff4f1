//! The benchmark reports: `bench-report` (criterion's medians beside their targets and the
//! peers' figures), its charts, and `bench-scale` (the harness at 10^5 to 4·10^6 trials).

pub mod charts;
pub mod report;
pub mod scale;
