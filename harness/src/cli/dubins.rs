//! The `harness dubins` command: the core's shortest Dubins path between two poses, printed so
//! other tools (or another Dubins implementation) can check it from outside.

use std::io::Write;
use std::process::ExitCode;

use anyhow::bail;
use geometry::dubins;
use planner_core::{Curve, DVec2, State};

/// The shortest path from `[x, y, heading]` to `[x, y, heading]` at turning radius `radius`,
/// after checking every number is finite and the radius positive.
pub fn shortest(from: [f64; 3], to: [f64; 3], radius: f64) -> anyhow::Result<Curve> {
    for (name, value) in ["X0", "Y0", "TH0"]
        .iter()
        .zip(from)
        .chain(["X1", "Y1", "TH1"].iter().zip(to))
    {
        if !value.is_finite() {
            bail!("{name} must be a finite number, got {value}");
        }
    }
    if !(radius.is_finite() && radius > 0.0) {
        bail!("--radius must be a positive finite number, got {radius}");
    }
    let state = |[x, y, heading]: [f64; 3]| State {
        position: DVec2::new(x, y),
        heading,
    };
    Ok(dubins::shortest(state(from), state(to), radius))
}

/// The path as text: `LSR 5.141592653589793 (L 1.5707963267948966, S 2, R 1.5707963267948966)`,
/// or with `csv` a header and one `word,length,seg1,seg2,seg3` row. Lengths are in world units,
/// printed with the fewest digits that read back to the same number.
pub fn render(curve: &Curve, csv: bool) -> String {
    let pieces = curve.pieces();
    if csv {
        let lengths: Vec<String> = pieces.iter().map(|p| p.length.to_string()).collect();
        format!(
            "word,length,seg1,seg2,seg3\n{},{},{}\n",
            curve.word(),
            curve.length(),
            lengths.join(",")
        )
    } else {
        let parts: Vec<String> = pieces
            .iter()
            .map(|p| format!("{} {}", p.motion.letter(), p.length))
            .collect();
        format!(
            "{} {} ({})\n",
            curve.word(),
            curve.length(),
            parts.join(", ")
        )
    }
}

/// The poses and radius of `harness dubins`.
#[derive(clap::Args)]
pub(super) struct DubinsArgs {
    #[arg(allow_negative_numbers = true)]
    x0: f64,
    #[arg(allow_negative_numbers = true)]
    y0: f64,
    #[arg(allow_negative_numbers = true)]
    th0: f64,
    #[arg(allow_negative_numbers = true)]
    x1: f64,
    #[arg(allow_negative_numbers = true)]
    y1: f64,
    #[arg(allow_negative_numbers = true)]
    th1: f64,
    /// Minimum turning radius (positive).
    #[arg(long, allow_negative_numbers = true)]
    radius: f64,
    /// Print `word,length,seg1,seg2,seg3` (a header line, then the row).
    #[arg(long)]
    csv: bool,
}

/// `harness dubins`: prints the shortest word, its length and its pieces.
pub(super) fn dubins(args: &DubinsArgs, out: &mut impl Write) -> anyhow::Result<ExitCode> {
    let (from, to) = ([args.x0, args.y0, args.th0], [args.x1, args.y1, args.th1]);
    let curve = shortest(from, to, args.radius)?;
    write!(out, "{}", render(&curve, args.csv))?;
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_both_ways() {
        let curve = shortest([0.0, 0.0, 0.0], [0.0, 4.0, std::f64::consts::PI], 1.0).unwrap();
        let csv = render(&curve, true);
        let row: Vec<&str> = csv.lines().nth(1).unwrap().split(',').collect();
        assert_eq!(row[0], "LSL");
        let numbers: Vec<f64> = row[1..].iter().map(|v| v.parse().unwrap()).collect();
        assert!((numbers[0] - (std::f64::consts::PI + 2.0)).abs() < 1e-12);
        assert!((numbers[1] + numbers[2] + numbers[3] - numbers[0]).abs() < 1e-12);
        assert!(render(&curve, false).starts_with("LSL 5.14159265358979"));
    }

    #[test]
    fn rejects_bad_numbers() {
        assert!(shortest([0.0; 3], [1.0, 0.0, 0.0], 0.0).is_err());
        assert!(shortest([0.0; 3], [1.0, 0.0, 0.0], f64::NAN).is_err());
        let e = shortest([0.0, f64::INFINITY, 0.0], [1.0, 0.0, 0.0], 1.0).unwrap_err();
        assert!(e.to_string().contains("Y0"));
    }
}
