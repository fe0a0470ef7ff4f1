//! Why a trial failed: the vocabulary of the `failure` column, shared by the planners that
//! report a failure and every tool that reads one.
//!
//! Design choice: the reason is written as text (`budget`, `panic: <message>`, ...) and read
//! back by the inverse of its `Display`, so one type is both the planners' return value and the
//! column's format, and the two can never drift apart.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

/// Why a planner gave up.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Failure {
    /// A limit ran out: the planner's own cap or the experiment's shared budget (`stopped_by`
    /// says which).
    Budget,
    /// A sampler exhausted its attempts without an acceptable sample.
    NoSample,
    /// The explored graph holds no path from start to goal and cannot grow further.
    Disconnected,
    /// The per-trial time limit passed.
    Timeout,
    /// No path exists: an exact planner searched every way and found none.
    NoPath,
    /// The planner panicked; the harness records the message.
    Panic(String),
    /// The problem lacks what the planner needs (a Dubins planner without a turning radius).
    Unsupported(String),
    /// A planner in another process failed to answer, or answered with its own reason: the
    /// message says which.
    External(String),
}

impl fmt::Display for Failure {
    /// The `failure` column of `trials.csv`: `budget`, `no_sample`, `disconnected`, `timeout`,
    /// `no_path`, `panic: <message>`, `unsupported: <message>` or `external: <message>`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Budget => f.write_str("budget"),
            Self::NoSample => f.write_str("no_sample"),
            Self::Disconnected => f.write_str("disconnected"),
            Self::Timeout => f.write_str("timeout"),
            Self::NoPath => f.write_str("no_path"),
            Self::Panic(message) => write!(f, "panic: {message}"),
            Self::Unsupported(message) => write!(f, "unsupported: {message}"),
            Self::External(message) => write!(f, "external: {message}"),
        }
    }
}

/// A `failure` column value that names no known reason.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "unknown failure reason {0:?}; expected budget, no_sample, disconnected, timeout, no_path, \
        panic: ..., unsupported: ... or external: ..."
)]
pub struct UnknownFailure(pub String);

impl FromStr for Failure {
    type Err = UnknownFailure;

    /// Reads the `failure` column back: the inverse of `Display`.
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        Ok(match text {
            "budget" => Self::Budget,
            "no_sample" => Self::NoSample,
            "disconnected" => Self::Disconnected,
            "timeout" => Self::Timeout,
            "no_path" => Self::NoPath,
            _ => {
                if let Some(message) = text.strip_prefix("panic: ") {
                    Self::Panic(message.to_string())
                } else if let Some(message) = text.strip_prefix("unsupported: ") {
                    Self::Unsupported(message.to_string())
                } else if let Some(message) = text.strip_prefix("external: ") {
                    Self::External(message.to_string())
                } else {
                    return Err(UnknownFailure(text.to_string()));
                }
            }
        })
    }
}

impl Serialize for Failure {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

impl<'de> Deserialize<'de> for Failure {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let text = String::deserialize(deserializer)?;
        text.parse().map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn failure_reasons_print_as_the_csv_column() {
        assert_eq!(Failure::Budget.to_string(), "budget");
        assert_eq!(Failure::NoSample.to_string(), "no_sample");
        assert_eq!(Failure::Disconnected.to_string(), "disconnected");
        assert_eq!(Failure::Timeout.to_string(), "timeout");
        assert_eq!(
            Failure::Panic("index out of bounds".into()).to_string(),
            "panic: index out of bounds"
        );
    }

    #[test]
    fn failure_reasons_read_back_as_written() {
        for reason in [
            Failure::Budget,
            Failure::NoSample,
            Failure::Disconnected,
            Failure::Timeout,
            Failure::Panic("at step 7: budget".into()),
            Failure::Unsupported("the scenario has no `turning_radius`".into()),
            Failure::External("exited with status 1 before replying".into()),
        ] {
            assert_eq!(reason.to_string().parse::<Failure>(), Ok(reason));
        }
        assert!("out of time".parse::<Failure>().is_err());
    }
}
