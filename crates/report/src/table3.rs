//! The paper's own numbers: its Table III, the only figures of the paper a report types in.
//!
//! Design choice: they are data, quoted as printed and tested like ours; every other number of
//! a report comes from `trials.csv`.

/// The paper's Table III, scenario I: nodes per trial for DCCPPA, PRM and RRT, as printed.
pub const PAPER_TABLE3: [[f64; 3]; 10] = [
    [47.0, 204.0, 37.0],
    [28.0, 321.0, 53.0],
    [23.0, 318.0, 37.0],
    [78.0, 184.0, 44.0],
    [50.0, 264.0, 88.0],
    [74.0, 261.0, 40.0],
    [33.0, 417.0, 50.0],
    [60.0, 287.0, 55.0],
    [44.0, 293.0, 49.0],
    [43.0, 294.0, 78.0],
];
