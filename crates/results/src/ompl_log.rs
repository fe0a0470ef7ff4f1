//! OMPL's benchmark log format, read: the file `ompl::tools::Benchmark` writes and
//! `ompl_benchmark_statistics.py` reads into its database.
//!
//! Design choice: the reader follows the reading rules of OMPL's own parser
//! (`ompl/_benchmark_statistics.py`) line for line: optional lines (experiment properties, the
//! second `<<<|` block, runs per planner, enum types, progress properties) are recognised by the
//! same words, run values are split on `"; "` and progress samples on `;` and `,`, and `nan`,
//! `inf` and empty values are missing. It only reads; what the values mean for our rows is
//! `ompl_import`'s business. Every problem names the file and line.

use std::path::Path;

/// One experiment of a log.
#[derive(Clone, Debug, PartialEq)]
pub struct Log {
    /// The library and its version (`OMPL 2.0.1`; `OMPL, version not recorded` for a log
    /// whose first line names none, as OMPL 1.5.2 writes it).
    pub version: String,
    /// The date the benchmark started, as the log writes it.
    pub started: String,
    /// The problem as the setup block prints it, where it does.
    pub setup: Setup,
    /// The experiment's name (OMPL's `Benchmark(setup, name)`).
    pub experiment: String,
    /// The random seed, as written.
    pub seed: String,
    /// The time limit per run, seconds.
    pub time_limit_s: f64,
    /// The enum types by name: `status` and its values in order.
    pub enums: Vec<(String, Vec<String>)>,
    /// The planners, in order.
    pub planners: Vec<LoggedPlanner>,
}

/// What the setup block (`SimpleSetup::print`) says of the problem: the first two coordinates
/// of the state space's bounds, of the start and of the goal, and the goal's threshold; `None`
/// where it does not say.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Setup {
    /// The bounds' low corner.
    pub min: Option<[f64; 2]>,
    /// The bounds' high corner.
    pub max: Option<[f64; 2]>,
    /// The (first) start state.
    pub start: Option<[f64; 2]>,
    /// The goal state.
    pub goal: Option<[f64; 2]>,
    /// The goal's threshold.
    pub threshold: Option<f64>,
}

impl Setup {
    /// Reads the setup block's text.
    fn of(text: &str) -> Self {
        let lines: Vec<&str> = text.lines().map(str::trim).collect();
        let pair = |words: &str| -> Option<[f64; 2]> {
            let numbers: Vec<f64> = words
                .split(|c: char| c.is_whitespace() || c == '[' || c == ']' || c == ',')
                .filter_map(|w| w.parse().ok())
                .collect();
            (numbers.len() >= 2).then(|| [numbers[0], numbers[1]])
        };
        let after = |prefix: &str| lines.iter().position(|l| l.starts_with(prefix));
        // The first state printed after a heading (a compound SE(2) state prints its
        // RealVectorState first).
        let state_after = |heading: usize| {
            lines[heading..]
                .iter()
                .find_map(|l| l.strip_prefix("RealVectorState").and_then(pair))
        };
        let bounds = after("Real vector state space");
        let bound = |key: &str| {
            let from = bounds?;
            lines[from..]
                .iter()
                .find_map(|l| l.strip_prefix(key))
                .and_then(pair)
        };
        let goal = after("Goal state");
        Self {
            min: bound("- min:"),
            max: bound("- max:"),
            start: after("Start states:").and_then(state_after),
            goal: goal.and_then(state_after),
            threshold: goal.and_then(|g| {
                let line = lines[g];
                let at = line.find("threshold = ")? + "threshold = ".len();
                line[at..].split(',').next()?.trim().parse().ok()
            }),
        }
    }
}

/// One planner of a log, with its runs.
#[derive(Clone, Debug, PartialEq)]
pub struct LoggedPlanner {
    /// As OMPL names it (`geometric_RRTConnect`).
    pub name: String,
    /// Its settings: name and value of each common property.
    pub settings: Vec<(String, String)>,
    /// The run properties' names (words joined by spaces) and types.
    pub properties: Vec<(String, String)>,
    /// Each run's values, in property order; `None` where missing.
    pub runs: Vec<Vec<Option<String>>>,
    /// The progress properties' names and types (empty when the planner reports none).
    pub progress_properties: Vec<(String, String)>,
    /// Each run's progress samples, each sample's values in progress-property order.
    pub progress: Vec<Vec<Vec<Option<String>>>>,
}

impl LoggedPlanner {
    /// The value of property `name` in run `run`, if the planner has it and the run gives it.
    pub fn value(&self, run: usize, name: &str) -> Option<&str> {
        let index = self.properties.iter().position(|(n, _)| n == name)?;
        self.runs.get(run)?.get(index)?.as_deref()
    }
}

impl Log {
    /// The values of enum type `name` in order (OMPL stores a run's enum as an index into it).
    pub fn enum_values(&self, name: &str) -> Option<&[String]> {
        self.enums
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, values)| values.as_slice())
    }
}

/// The lines of a log with a cursor, for errors that name the line.
struct Lines<'a> {
    file: &'a Path,
    lines: Vec<&'a str>,
    next: usize,
}

impl<'a> Lines<'a> {
    fn error(&self, message: impl std::fmt::Display) -> anyhow::Error {
        anyhow::anyhow!("{}:{}: {message}", self.file.display(), self.next.max(1))
    }

    fn peek(&self) -> Option<&'a str> {
        self.lines.get(self.next).copied()
    }

    fn take(&mut self, what: &str) -> anyhow::Result<&'a str> {
        let line = self
            .peek()
            .ok_or_else(|| anyhow::anyhow!("{}: ends before {what}", self.file.display()))?;
        self.next += 1;
        Ok(line)
    }

    /// The next line's tokens if `matches` accepts them; else the line stays unread.
    fn take_if(&mut self, matches: impl Fn(&[&str]) -> bool) -> Option<Vec<&'a str>> {
        let tokens: Vec<&str> = self.peek()?.split_whitespace().collect();
        matches(&tokens).then(|| {
            self.next += 1;
            tokens
        })
    }

    /// The first token of a required line that ends with `words`, as a number.
    fn count_before(&mut self, words: &[&str]) -> anyhow::Result<usize> {
        let what = format!("`N {}`", words.join(" "));
        let line = self.take(&what)?;
        let tokens: Vec<&str> = line.split_whitespace().collect();
        if !tokens.ends_with(words) {
            self.next -= 1;
            return Err(self.error(format!("expected {what}, got {line:?}")));
        }
        tokens
            .first()
            .and_then(|t| t.parse().ok())
            .ok_or_else(|| self.error(format!("expected {what}, got {line:?}")))
    }

    /// A `<<<|` ... `|>>>` block's text, when the next line opens one.
    fn block(&mut self) -> anyhow::Result<Option<String>> {
        if !self.peek().is_some_and(|l| l.starts_with("<<<|")) {
            return Ok(None);
        }
        self.next += 1;
        let mut text = String::new();
        loop {
            let line = self.take("the `|>>>` that closes a `<<<|` block")?;
            if line.starts_with("|>>>") {
                return Ok(Some(text));
            }
            text.push_str(line);
            text.push('\n');
        }
    }

    /// `N` lines of `name words TYPE`, as (name, type).
    fn typed_names(&mut self, n: usize) -> anyhow::Result<Vec<(String, String)>> {
        (0..n)
            .map(|_| {
                let line = self.take("a property's name and type")?;
                match line.split_whitespace().collect::<Vec<_>>().split_last() {
                    Some((kind, name)) if !name.is_empty() => {
                        Ok((name.join(" "), kind.to_string()))
                    }
                    _ => Err(self.error(format!("expected `name TYPE`, got {line:?}"))),
                }
            })
            .collect()
    }
}

/// A value as OMPL's parser stores it: `nan`, `inf` and empty are missing.
fn value(text: &str) -> Option<String> {
    let text = text.trim();
    (!(text.is_empty() || text == "nan" || text == "inf")).then(|| text.to_string())
}

/// Reads the log in `text` (from `file`, for errors).
pub fn parse(file: &Path, text: &str) -> anyhow::Result<Log> {
    let mut lines = Lines {
        file,
        lines: text.lines().collect(),
        next: 0,
    };
    let version = match lines.take_if(|t| t.get(1) == Some(&"version")) {
        Some(t) if t.len() > 2 => format!("{} {}", t[0], t[t.len() - 1]),
        Some(t) => format!("{}, version not recorded", t[0]),
        None => "OMPL, version not recorded".to_string(),
    };
    let experiment = lines
        .take_if(|t| t.first() == Some(&"Experiment"))
        .and_then(|t| t.last().map(|s| s.to_string()))
        .ok_or_else(|| lines.error("expected `Experiment <name>`"))?;
    let properties = lines
        .take_if(|t| t.ends_with(&["experiment", "properties"]))
        .and_then(|t| t[0].parse::<usize>().ok())
        .unwrap_or(0);
    for _ in 0..properties {
        lines.take("an experiment property")?;
    }
    lines
        .take_if(|t| t.first() == Some(&"Running"))
        .ok_or_else(|| lines.error("expected `Running on <host>`"))?;
    let started = lines
        .take_if(|t| t.first() == Some(&"Starting"))
        .ok_or_else(|| lines.error("expected `Starting at <date>`"))?
        .get(2..)
        .map(|date| date.join(" "))
        .unwrap_or_default();
    let Some(setup) = lines.block()? else {
        return Err(lines.error("expected the setup block, `<<<|`"));
    };
    let setup = Setup::of(&setup);
    lines.block()?;
    let seed = lines
        .take_if(|t| t.ends_with(&["random", "seed"]))
        .map(|t| t[0].to_string())
        .ok_or_else(|| lines.error("expected `<seed> is the random seed`"))?;
    let time_limit_s = lines
        .take_if(|t| t.ends_with(&["seconds", "per", "run"]))
        .and_then(|t| t[0].parse::<f64>().ok())
        .ok_or_else(|| lines.error("expected `<T> seconds per run`"))?;
    lines
        .take_if(|t| t.ends_with(&["MB", "per", "run"]))
        .ok_or_else(|| lines.error("expected `<M> MB per run`"))?;
    lines.take_if(|t| t.ends_with(&["runs", "per", "planner"]));
    lines
        .take_if(|t| t.ends_with(&["collect", "the", "data"]))
        .ok_or_else(|| lines.error("expected `<T> seconds spent to collect the data`"))?;
    let enum_count = lines
        .take_if(|t| t.len() >= 2 && t[t.len() - 2] == "enum")
        .and_then(|t| t[0].parse::<usize>().ok())
        .unwrap_or(0);
    let mut enums = Vec::new();
    for _ in 0..enum_count {
        let line = lines.take("an enum type")?;
        let mut parts = line.split('|').map(str::to_string);
        let name = parts.next().unwrap_or_default();
        enums.push((name, parts.collect()));
    }
    let planner_count = lines.count_before(&["planners"])?;
    let planners = (0..planner_count)
        .map(|_| planner(&mut lines))
        .collect::<anyhow::Result<_>>()?;
    Ok(Log {
        version,
        started,
        setup,
        experiment,
        seed,
        time_limit_s,
        enums,
        planners,
    })
}

fn planner(lines: &mut Lines<'_>) -> anyhow::Result<LoggedPlanner> {
    let name = lines.take("a planner's name")?.trim().to_string();
    let common = lines.count_before(&["common", "properties"])?;
    let settings = (0..common)
        .map(|_| {
            let line = lines.take("a common property")?;
            let (key, value) = line.split_once(" = ").unwrap_or((line, ""));
            Ok((key.trim().to_string(), value.trim().to_string()))
        })
        .collect::<anyhow::Result<_>>()?;
    let count = lines.count_before(&["properties", "for", "each", "run"])?;
    let properties = lines.typed_names(count)?;
    let run_count = lines.count_before(&["runs"])?;
    let mut runs = Vec::with_capacity(run_count);
    for _ in 0..run_count {
        let line = lines.take("a run")?;
        let mut values: Vec<&str> = line.split("; ").collect();
        values.pop(); // the text after the last "; "
        if values.len() != properties.len() {
            return Err(lines.error(format!(
                "a run of {name} has {} values for {} properties",
                values.len(),
                properties.len()
            )));
        }
        runs.push(values.into_iter().map(value).collect());
    }
    let mut progress_properties = Vec::new();
    let mut progress = Vec::new();
    if lines.peek().map(str::trim) != Some(".") {
        let count = lines.count_before(&["progress", "properties", "for", "each", "run"])?;
        progress_properties = lines.typed_names(count)?;
        let series = lines.count_before(&["runs"])?;
        for _ in 0..series {
            let line = lines.take("a run's progress")?;
            let mut samples: Vec<&str> = line.split(';').collect();
            samples.pop();
            progress.push(
                samples
                    .into_iter()
                    .map(|sample| {
                        let mut values: Vec<&str> = sample.split(',').collect();
                        values.pop();
                        values.into_iter().map(value).collect()
                    })
                    .collect(),
            );
        }
    }
    match lines.take("the `.` that ends a planner")?.trim() {
        "." => Ok(LoggedPlanner {
            name,
            settings,
            properties,
            runs,
            progress_properties,
            progress,
        }),
        other => Err(lines.error(format!("expected `.` after {name}'s runs, got {other:?}"))),
    }
}
