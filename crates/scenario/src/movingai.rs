//! Moving AI grid benchmark files: `.map` occupancy grids and `.scen` problem lists (Sturtevant,
//! "Benchmarks for Grid-Based Pathfinding", 2012).
//!
//! `.map`: the header lines `type octile`, `height H`, `width W`, `map`, then H rows of W
//! characters; `.`, `G` and `S` are passable, every other character blocked. Cell (x, y) is
//! column x of row y, y counting down from the top row. `.scen`: `version 1` (or `version 0`,
//! whose lines lack the map's width and height), then one problem a line, tab-separated:
//! bucket, map, map width, map height, start x, start y, goal x, goal y, optimal length.
//!
//! Design choice: both parsers keep the file's own coordinates (cells, y down) and report every
//! problem with the file and line it is on; placing the grid in the world (the square
//! [x, x + 1] × [H − 1 − y, H − y] for cell (x, y)) is the scenario's business, not the format's.
//! Line ends may be `\n` or `\r\n` (one of the shared maps has the latter; `str::lines` takes
//! both).

use std::fmt;
use std::path::{Path, PathBuf};

use geometry::{Grid, GridError};

/// A problem in a map or scenario-list file, with where it is.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{}{}: {message}", file.display(), line_suffix(*line))]
pub struct FormatError {
    /// The file.
    pub file: PathBuf,
    /// The line, from 1; 0 when the problem is the file as a whole (it cannot be read).
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

/// `:line`, or nothing for line 0 (the file as a whole).
fn line_suffix(line: usize) -> String {
    if line > 0 {
        format!(":{line}")
    } else {
        String::new()
    }
}

impl FormatError {
    pub(crate) fn at(file: &Path, line: usize, message: String) -> Self {
        Self {
            file: file.to_path_buf(),
            line,
            message,
        }
    }
}

/// An occupancy grid read from a `.map` file.
#[derive(Clone, PartialEq, Eq)]
pub struct GridMap {
    /// Columns.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// Row-major from the top row, `true` where the cell is blocked.
    blocked: Vec<bool>,
}

impl fmt::Debug for GridMap {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let blocked = self.blocked.iter().filter(|&&b| b).count();
        write!(
            f,
            "GridMap({} x {}, {blocked} blocked)",
            self.width, self.height
        )
    }
}

impl GridMap {
    /// Whether cell (x, y) (y counting down from the top row) is inside the map and passable.
    pub fn passable(&self, x: i64, y: i64) -> bool {
        let inside = (0..self.width as i64).contains(&x) && (0..self.height as i64).contains(&y);
        inside && !self.blocked[y as usize * self.width + x as usize]
    }

    /// The grid of this map with cells of side `cell` from `origin`: Moving AI's cell (x, y),
    /// y counting down, becomes the grid's column x of row H − 1 − y, so with unit cells from
    /// (0, 0) it is the world square [x, x + 1] × [H − 1 − y, H − y].
    pub fn to_grid(&self, origin: glam::DVec2, cell: f64) -> Result<Grid, GridError> {
        let rows: Vec<Vec<bool>> = self
            .blocked
            .chunks(self.width)
            .map(<[bool]>::to_vec)
            .collect();
        Grid::from_top_rows(origin, cell, self.width, &rows)
    }

    /// Reads a `.map` file.
    pub fn load(path: &Path) -> Result<Self, FormatError> {
        let text = read(path)?;
        Self::parse(path, &text)
    }

    /// Parses `.map` text; `path` names it in errors.
    pub fn parse(path: &Path, text: &str) -> Result<Self, FormatError> {
        let error = |line, message| FormatError::at(path, line, message);
        let mut lines = text.lines().enumerate();
        let mut header = |want: &str| -> Result<String, FormatError> {
            let (n, line) = lines
                .next()
                .ok_or_else(|| error(0, format!("the file ends before its `{want}` line")))?;
            let (key, value) = line.split_once(' ').unwrap_or((line, ""));
            if key != want {
                return Err(error(n + 1, format!("expected `{want}`, found {line:?}")));
            }
            Ok(value.trim().to_string())
        };
        let kind = header("type")?;
        if kind != "octile" {
            return Err(error(
                1,
                format!("unknown map type {kind:?}; expected `octile`"),
            ));
        }
        let size = |value: String, what: &str, line: usize| {
            value
                .parse::<usize>()
                .ok()
                .filter(|&n| n > 0)
                .ok_or_else(|| {
                    error(
                        line,
                        format!("{what} must be a positive whole number, got {value:?}"),
                    )
                })
        };
        let height = size(header("height")?, "height", 2)?;
        let width = size(header("width")?, "width", 3)?;
        header("map")?;
        let mut blocked = Vec::with_capacity(width * height);
        let mut rows = 0;
        for (n, row) in lines {
            if rows == height {
                if row.trim().is_empty() {
                    continue;
                }
                return Err(error(
                    n + 1,
                    format!("more than the {height} rows the header gives"),
                ));
            }
            let cells = row.chars().count();
            if cells != width {
                return Err(error(
                    n + 1,
                    format!("row {rows} has {cells} cells, the header gives width {width}"),
                ));
            }
            blocked.extend(row.chars().map(|c| !matches!(c, '.' | 'G' | 'S')));
            rows += 1;
        }
        if rows < height {
            let last = text.lines().count();
            return Err(error(
                last,
                format!("{rows} rows, the header gives height {height}"),
            ));
        }
        Ok(Self {
            width,
            height,
            blocked,
        })
    }
}

/// One problem of a `.scen` file.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenProblem {
    /// The line it is on, from 1.
    pub line: usize,
    /// Its bucket (problems of similar length share one).
    pub bucket: u32,
    /// The map column as written (match it by its basename).
    pub map: String,
    /// The map's width and height as the scenario states them (version 1; `None` in version 0).
    pub size: Option<(usize, usize)>,
    /// Start cell (x, y), y counting down from the top row.
    pub start: (i64, i64),
    /// Goal cell.
    pub goal: (i64, i64),
    /// The published optimal octile length.
    pub optimal: f64,
    /// Decimals the optimum is printed with (a 6-significant-digit file gives fewer).
    pub optimal_decimals: usize,
}

impl ScenProblem {
    /// The basename of the map column.
    pub fn map_name(&self) -> &str {
        self.map.rsplit(['/', '\\']).next().unwrap_or(&self.map)
    }
}

/// Reads a `.scen` file.
pub fn load_scen(path: &Path) -> Result<Vec<ScenProblem>, FormatError> {
    let text = read(path)?;
    parse_scen(path, &text)
}

/// Parses `.scen` text; `path` names it in errors.
pub fn parse_scen(path: &Path, text: &str) -> Result<Vec<ScenProblem>, FormatError> {
    let error = |line, message| FormatError::at(path, line, message);
    let mut lines = text.lines().enumerate();
    let fields = match lines.next() {
        Some((_, "version 1" | "version 1.0")) => 9,
        Some((_, "version 0" | "version 0.0")) => 7,
        Some((_, other)) => return Err(error(1, format!("expected `version 1`, found {other:?}"))),
        None => return Err(error(1, "the file is empty".to_string())),
    };
    let mut problems = Vec::new();
    for (n, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        let parts: Vec<&str> = line.split('\t').collect();
        if parts.len() != fields {
            return Err(error(
                n + 1,
                format!("{} tab-separated fields, expected {fields}", parts.len()),
            ));
        }
        let number = |k: usize, what: &str| {
            parts[k].trim().parse::<i64>().map_err(|_| {
                error(
                    n + 1,
                    format!("{what} must be a whole number, got {:?}", parts[k]),
                )
            })
        };
        let size = if fields == 9 {
            let (w, h) = (number(2, "map width")?, number(3, "map height")?);
            Some((w.max(0) as usize, h.max(0) as usize))
        } else {
            None
        };
        let at = fields - 5;
        let optimal_text = parts[fields - 1].trim();
        let optimal: f64 = optimal_text
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite() && *v >= 0.0)
            .ok_or_else(|| {
                error(
                    n + 1,
                    format!("optimal length must be a number ≥ 0, got {optimal_text:?}"),
                )
            })?;
        problems.push(ScenProblem {
            line: n + 1,
            bucket: number(0, "bucket")?.max(0) as u32,
            map: parts[1].to_string(),
            size,
            start: (number(at, "start x")?, number(at + 1, "start y")?),
            goal: (number(at + 2, "goal x")?, number(at + 3, "goal y")?),
            optimal,
            optimal_decimals: optimal_text.split_once('.').map_or(0, |(_, d)| d.len()),
        });
    }
    Ok(problems)
}

/// Checks that `problem` fits `map`: its stated size is the map's, and its start and goal are
/// passable cells of it.
pub fn check_fits(problem: &ScenProblem, map: &GridMap, file: &Path) -> Result<(), FormatError> {
    let error = |message| FormatError::at(file, problem.line, message);
    if let Some((w, h)) = problem.size
        && (w, h) != (map.width, map.height)
    {
        return Err(error(format!(
            "the problem states a {w} x {h} map, but {} is {} x {}",
            problem.map_name(),
            map.width,
            map.height
        )));
    }
    for (what, (x, y)) in [("start", problem.start), ("goal", problem.goal)] {
        if !map.passable(x, y) {
            return Err(error(format!(
                "the {what} ({x}, {y}) is outside the map or on a blocked cell"
            )));
        }
    }
    Ok(())
}

/// The goal tolerance of a scenario made from a `.scen` problem unless the experiment sets one:
/// half a cell, so the goal region lies within the goal cell.
pub const DEFAULT_GOAL_TOLERANCE: f64 = 0.5;

/// A `.scen` problem as a scenario on its map in unit cells from (0, 0): the bounds are the map,
/// the one obstacle its grid, start and goal the centres of their cells (cell (x, y), y down, is
/// the square [x, x + 1] × [H − 1 − y, H − y]). Named `<map stem>-<index>`, `index` counting the
/// file's problems from 0.
///
/// Returns the scenario and the text of the scenario file that states it (its grid read from the
/// map file by basename, beside the `.scen`): loading that text from the `.scen` file's folder
/// gives the same scenario, so a copy of it can stand in for the problem anywhere.
pub fn scen_scenario(
    problem: &ScenProblem,
    index: usize,
    map: &GridMap,
    grid: &Grid,
    goal_tolerance: f64,
) -> (crate::Scenario, String) {
    let map_file = problem.map_name();
    let stem = map_file.strip_suffix(".map").unwrap_or(map_file);
    let name = format!("{stem}-{index}");
    let centre = |(x, y): (i64, i64)| {
        glam::DVec2::new(x as f64 + 0.5, (map.height as i64 - 1 - y) as f64 + 0.5)
    };
    let (start, goal) = (centre(problem.start), centre(problem.goal));
    let description = format!(
        "Moving AI problem {index} (line {}, bucket {}) on {map_file}: cell ({}, {}) to ({}, {}), \
            optimal octile length {}",
        problem.line,
        problem.bucket,
        problem.start.0,
        problem.start.1,
        problem.goal.0,
        problem.goal.1,
        problem.optimal
    );
    let quoted = |text: &str| toml::Value::String(text.to_string()).to_string();
    let text = format!(
        "name = {}\ndescription = {}\n\
            bounds = {{ min = [0, 0], max = [{}, {}] }}\n\
            start = [{:?}, {:?}]\ngoal = [{:?}, {:?}]\ngoal_tolerance = {goal_tolerance:?}\n\n\
            [[obstacles]]\ntype = \"grid\"\nmovingai = {}\n",
        quoted(&name),
        quoted(&description),
        map.width,
        map.height,
        start.x,
        start.y,
        goal.x,
        goal.y,
        quoted(map_file)
    );
    let scenario = crate::Scenario {
        name,
        description,
        problem: crate::Problem {
            bounds: geometry::Aabb::new(
                glam::DVec2::ZERO,
                glam::DVec2::new(map.width as f64, map.height as f64),
            ),
            obstacles: vec![geometry::Obstacle::Grid(grid.clone())],
            start: geometry::Pose::point(start),
            goal: geometry::Pose::point(goal),
            goal_tolerance,
            turning_radius: None,
            timing: None,
        },
        files: vec![PathBuf::from(map_file)],
    };
    (scenario, text)
}

fn read(path: &Path) -> Result<String, FormatError> {
    std::fs::read_to_string(path)
        .map_err(|e| FormatError::at(path, 0, format!("cannot read the file: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    const MAP: &str = "type octile\nheight 3\nwidth 4\nmap\n.@..\n..T.\nG.S@\n";

    fn map(text: &str) -> Result<GridMap, FormatError> {
        GridMap::parse(Path::new("t.map"), text)
    }

    /// The scenario text of a problem loads, from the `.scen` file's folder, into the very
    /// scenario built directly.
    #[test]
    fn a_scen_problem_is_the_scenario_its_text_states() {
        let dir = std::env::temp_dir().join(format!("scen-scenario-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("t.map"), MAP).unwrap();
        let m = map(MAP).unwrap();
        let grid = m.to_grid(glam::DVec2::ZERO, 1.0).unwrap();
        let scen = "version 1\n0\tmaps/dao/t.map\t4\t3\t0\t0\t3\t0\t3.41421356\n";
        let problems = parse_scen(Path::new("t.map.scen"), scen).unwrap();
        let (scenario, text) = scen_scenario(&problems[0], 0, &m, &grid, 0.25);
        assert_eq!(scenario.name, "t-0");
        // Cell (0, 0) is the top-left square [0, 1] x [2, 3]; (3, 0) is [3, 4] x [2, 3].
        assert_eq!(scenario.problem.start.position, glam::DVec2::new(0.5, 2.5));
        assert_eq!(scenario.problem.goal.position, glam::DVec2::new(3.5, 2.5));
        let source = crate::SourceFile::new(dir.join("t-0.toml"), text);
        assert_eq!(crate::Scenario::from_source(&source).unwrap(), scenario);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_map_reads_with_its_passable_letters() {
        let m = map(MAP).unwrap();
        assert_eq!((m.width, m.height), (4, 3));
        let row = |y: i64| (0..4).map(|x| m.passable(x, y)).collect::<Vec<_>>();
        assert_eq!(row(0), [true, false, true, true]);
        assert_eq!(row(1), [true, true, false, true]);
        assert_eq!(row(2), [true, true, true, false]);
        assert!(!m.passable(-1, 0) && !m.passable(4, 0) && !m.passable(0, 3));
        // CRLF line ends read the same.
        assert_eq!(map(&MAP.replace('\n', "\r\n")).unwrap(), m);
    }

    #[test]
    fn bad_maps_name_the_line() {
        let cases = [
            (
                "type hex\nheight 1\nwidth 1\nmap\n.\n",
                "t.map:1: unknown map type",
            ),
            (
                "type octile\nwidth 1\nheight 1\nmap\n.\n",
                "t.map:2: expected `height`",
            ),
            (
                "type octile\nheight 0\nwidth 1\nmap\n",
                "t.map:2: height must be a positive",
            ),
            (
                "type octile\nheight 2\nwidth 2\nmap\n..\n...\n",
                "t.map:6: row 1 has 3 cells",
            ),
            (
                "type octile\nheight 2\nwidth 2\nmap\n..\n",
                "t.map:5: 1 rows, the header gives height 2",
            ),
            (
                "type octile\nheight 1\nwidth 2\nmap\n..\n..\n",
                "t.map:6: more than the 1 rows",
            ),
        ];
        for (text, want) in cases {
            let got = map(text).unwrap_err().to_string();
            assert!(got.starts_with(want), "{got:?} should start with {want:?}");
        }
    }

    #[test]
    fn scenarios_read_in_both_versions() {
        let v1 = "version 1\n0\tmaps/dao/t.map\t4\t3\t0\t0\t3\t1\t3.41421356\n\n\
                  3\tt.map\t4\t3\t0\t2\t2\t2\t2\n";
        let problems = parse_scen(Path::new("t.scen"), v1).unwrap();
        assert_eq!(problems.len(), 2);
        assert_eq!(problems[0].map_name(), "t.map");
        assert_eq!((problems[0].start, problems[0].goal), ((0, 0), (3, 1)));
        assert_eq!(
            (problems[0].optimal_decimals, problems[1].optimal_decimals),
            (8, 0)
        );
        assert_eq!((problems[1].line, problems[1].bucket), (4, 3));
        let v0 = "version 0\n1\tt.map\t0\t0\t1\t0\t1\n";
        let old = parse_scen(Path::new("t.scen"), v0).unwrap();
        assert_eq!(
            (old[0].size, old[0].goal, old[0].optimal),
            (None, (1, 0), 1.0)
        );
    }

    #[test]
    fn bad_scenarios_name_the_line() {
        let cases = [
            ("version 2\n", "t.scen:1: expected `version 1`"),
            (
                "version 1\n0\tt.map\t4\t3\t0\t0\t3\n",
                "t.scen:2: 7 tab-separated fields, expected 9",
            ),
            (
                "version 1\n0\tt.map\t4\t3\tx\t0\t3\t1\t1\n",
                "t.scen:2: start x must be a whole number",
            ),
            (
                "version 1\n0\tt.map\t4\t3\t0\t0\t3\t1\tNaN\n",
                "t.scen:2: optimal length must be",
            ),
        ];
        for (text, want) in cases {
            let got = parse_scen(Path::new("t.scen"), text)
                .unwrap_err()
                .to_string();
            assert!(got.starts_with(want), "{got:?} should start with {want:?}");
        }
    }

    #[test]
    fn a_problem_must_fit_its_map() {
        let m = map(MAP).unwrap();
        let file = Path::new("t.scen");
        let problem = |text: &str| {
            parse_scen(file, &format!("version 1\n{text}\n"))
                .unwrap()
                .remove(0)
        };
        assert_eq!(
            check_fits(&problem("0\tt.map\t4\t3\t0\t0\t3\t1\t4"), &m, file),
            Ok(())
        );
        let wrong_size = check_fits(&problem("0\tt.map\t5\t3\t0\t0\t3\t1\t4"), &m, file);
        assert!(
            wrong_size
                .unwrap_err()
                .message
                .contains("states a 5 x 3 map")
        );
        let blocked = check_fits(&problem("0\tt.map\t4\t3\t1\t0\t3\t1\t4"), &m, file);
        assert!(blocked.unwrap_err().message.contains("the start (1, 0)"));
        let outside = check_fits(&problem("0\tt.map\t4\t3\t0\t0\t4\t1\t4"), &m, file);
        assert!(outside.unwrap_err().message.contains("the goal (4, 1)"));
    }
}
