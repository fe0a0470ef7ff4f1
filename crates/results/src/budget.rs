//! Shared budgets: the limits an experiment gives every planner alike (`[budget]` in its file,
//! `budget` in `meta.json`), and the `stopped_by` column's vocabulary, what ended each trial's
//! planning.
//!
//! Design choice: a budget is a cap on a count every planner already keeps (iterations,
//! samples, collision checks) or on the CPU time of `plan`; planning stops at the first cap
//! reached, checked where the planner checks its own. The three counts make a budget
//! deterministic (the same rows on any machine, thread count or shard); CPU time does not, and
//! is named machine-dependent wherever it is reported.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

/// The limits every planner of an experiment shares; `None` sets no limit of that kind.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Limits {
    /// CPU time of `plan`, milliseconds (machine-dependent).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_ms: Option<f64>,
    /// Collision checks, as the `collision_checks` column counts them.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub collision_checks: Option<u64>,
    /// Samples drawn, as the `samples` column counts them.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub samples: Option<u64>,
    /// Iterations of the planner's main loop, as the `iterations` column counts them.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub iterations: Option<u64>,
}

impl Limits {
    /// Whether no limit is set.
    pub fn is_empty(&self) -> bool {
        *self == Self::default()
    }

    /// Whether every limit set is a count (so rows do not depend on the machine).
    pub fn is_deterministic(&self) -> bool {
        self.time_ms.is_none()
    }

    /// Fails naming the first limit that is not positive.
    pub fn check(&self) -> Result<(), String> {
        if let Some(ms) = self.time_ms
            && !(ms.is_finite() && ms > 0.0)
        {
            return Err(format!("`time_ms` must be a positive number, got {ms}"));
        }
        for (name, value) in [
            ("collision_checks", self.collision_checks),
            ("samples", self.samples),
            ("iterations", self.iterations),
        ] {
            if value == Some(0) {
                return Err(format!("`{name}` must be at least 1, got 0"));
            }
        }
        Ok(())
    }

    /// The limits as `kind value` phrases (`10000 collision checks, 100 ms of CPU`).
    pub fn describe(&self) -> String {
        let mut parts = Vec::new();
        if let Some(n) = self.iterations {
            parts.push(format!("{n} iterations"));
        }
        if let Some(n) = self.samples {
            parts.push(format!("{n} samples"));
        }
        if let Some(n) = self.collision_checks {
            parts.push(format!("{n} collision checks"));
        }
        if let Some(ms) = self.time_ms {
            parts.push(format!("{ms} ms of CPU"));
        }
        parts.join(", ")
    }
}

/// A kind of limit: a planner's own cap or a shared one of the same count.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Limit {
    /// Iterations of the main loop.
    Iterations,
    /// Samples drawn.
    Samples,
    /// Collision checks.
    CollisionChecks,
    /// CPU time of `plan`.
    CpuTime,
}

/// What ended a trial's planning: the `stopped_by` column.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StoppedBy {
    /// The planner had its answer (a first-solution planner's path, an exact planner's end).
    Solution,
    /// A limit was reached: the planner's own cap or the shared budget.
    Limit(Limit),
    /// The per-trial wall-clock limit (`time_limit_ms`), a safety net rather than a budget.
    TimeLimit,
    /// The planner gave up for a reason of its own (the `failure` column's).
    Failure,
}

impl fmt::Display for StoppedBy {
    /// `solution`, `iterations`, `samples`, `collision_checks`, `cpu_time`, `time_limit` or
    /// `failure`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Solution => "solution",
            Self::Limit(Limit::Iterations) => "iterations",
            Self::Limit(Limit::Samples) => "samples",
            Self::Limit(Limit::CollisionChecks) => "collision_checks",
            Self::Limit(Limit::CpuTime) => "cpu_time",
            Self::TimeLimit => "time_limit",
            Self::Failure => "failure",
        })
    }
}

/// A `stopped_by` value that names nothing known.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "unknown stopped_by {0:?}; expected solution, iterations, samples, collision_checks, \
     cpu_time, time_limit or failure"
)]
pub struct UnknownStop(pub String);

impl FromStr for StoppedBy {
    type Err = UnknownStop;

    /// The inverse of `Display`.
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        Ok(match text {
            "solution" => Self::Solution,
            "iterations" => Self::Limit(Limit::Iterations),
            "samples" => Self::Limit(Limit::Samples),
            "collision_checks" => Self::Limit(Limit::CollisionChecks),
            "cpu_time" => Self::Limit(Limit::CpuTime),
            "time_limit" => Self::TimeLimit,
            "failure" => Self::Failure,
            _ => return Err(UnknownStop(text.to_string())),
        })
    }
}

impl Serialize for StoppedBy {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

impl<'de> Deserialize<'de> for StoppedBy {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let text = String::deserialize(deserializer)?;
        text.parse().map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_stop_reads_back_as_written() {
        let all = [
            StoppedBy::Solution,
            StoppedBy::Limit(Limit::Iterations),
            StoppedBy::Limit(Limit::Samples),
            StoppedBy::Limit(Limit::CollisionChecks),
            StoppedBy::Limit(Limit::CpuTime),
            StoppedBy::TimeLimit,
            StoppedBy::Failure,
        ];
        for stop in all {
            assert_eq!(stop.to_string().parse::<StoppedBy>(), Ok(stop));
        }
        assert!("budget".parse::<StoppedBy>().is_err());
    }

    #[test]
    fn limits_read_from_a_budget_table_and_refuse_unknown_or_zero_ones() {
        let limits: Limits = toml::from_str("collision_checks = 10000\ntime_ms = 5.0").unwrap();
        assert_eq!(limits.collision_checks, Some(10_000));
        assert!(!limits.is_deterministic());
        assert_eq!(limits.describe(), "10000 collision checks, 5 ms of CPU");
        assert!(toml::from_str::<Limits>("checks = 1").is_err());
        let zero: Limits = toml::from_str("samples = 0").unwrap();
        assert_eq!(
            zero.check(),
            Err("`samples` must be at least 1, got 0".into())
        );
        assert!(Limits::default().is_empty());
    }
}
