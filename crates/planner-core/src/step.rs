//! Lengths a planner's parameters may give outright or leave to the map: a step or range that
//! is `"auto"` becomes a share of the map's longest side when the planner meets the map.
//!
//! Design choice: a fixed default step suits one map size only (0.5 crosses a 10 × 10 map in 20
//! steps and a 512 × 512 one in a thousand), so the defaults follow the map, as OMPL's do (its
//! range is 0.2 of the space's maximum extent). The rule here is a share of the bounds' longest
//! side, which each planner names beside its parameter; a number given in the experiment is used
//! as it is. In TOML and in `meta.json` the parameter reads `"auto"` or a number.

use std::fmt;

use serde::de::{self, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::{ParamError, World};

/// The word that leaves a length to the map.
pub const AUTO: &str = "auto";

/// A step or range: a length given outright, or a share of the map's longest side.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Step {
    /// A share of the map's longest side, the share being the planner's rule.
    Auto,
    /// This length, in world units.
    Fixed(f64),
}

impl Step {
    /// The length on `world`: the fixed one, or `share` of the bounds' longest side.
    pub fn on(self, world: &World, share: f64) -> f64 {
        match self {
            Self::Auto => share * world.bounds().size().max_element(),
            Self::Fixed(length) => length,
        }
    }

    /// Fails unless the step is `"auto"` or a positive number.
    pub fn check(self, param: &'static str) -> Result<(), ParamError> {
        match self {
            Self::Auto => Ok(()),
            Self::Fixed(length) => ParamError::positive(param, length),
        }
    }
}

impl Serialize for Step {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        match self {
            Self::Auto => serializer.serialize_str(AUTO),
            Self::Fixed(length) => serializer.serialize_f64(*length),
        }
    }
}

impl<'de> Deserialize<'de> for Step {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(StepVisitor)
    }
}

struct StepVisitor;

impl Visitor<'_> for StepVisitor {
    type Value = Step;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "a positive number or \"{AUTO}\"")
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Step, E> {
        Ok(Step::Fixed(v))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Step, E> {
        Ok(Step::Fixed(v as f64))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Step, E> {
        Ok(Step::Fixed(v as f64))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Step, E> {
        if v == AUTO {
            Ok(Step::Auto)
        } else {
            Err(E::invalid_value(de::Unexpected::Str(v), &self))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Aabb, DVec2};

    #[derive(Debug, PartialEq, Deserialize, Serialize)]
    struct Params {
        step: Step,
    }

    fn read(json: &str) -> Result<Step, String> {
        serde_json::from_str::<Params>(json)
            .map(|p| p.step)
            .map_err(|e| e.to_string())
    }

    #[test]
    fn reads_a_number_or_auto_and_writes_them_back() {
        assert_eq!(read(r#"{"step": "auto"}"#), Ok(Step::Auto));
        assert_eq!(read(r#"{"step": 5}"#), Ok(Step::Fixed(5.0)));
        assert_eq!(read(r#"{"step": 0.25}"#), Ok(Step::Fixed(0.25)));
        let wrong = read(r#"{"step": "big"}"#).unwrap_err();
        assert!(wrong.contains("a positive number or \"auto\""), "{wrong}");
        for step in [Step::Auto, Step::Fixed(0.25)] {
            let json = serde_json::to_string(&Params { step }).unwrap();
            assert_eq!(read(&json), Ok(step), "{json}");
        }
    }

    /// On a 20 × 8 map, "auto" at share 0.2 is 4 (of the longer side); a fixed step is itself.
    #[test]
    fn auto_is_a_share_of_the_longest_side() {
        let world = World::new(Aabb::new(DVec2::ZERO, DVec2::new(20.0, 8.0)), Vec::new());
        assert_eq!(Step::Auto.on(&world, 0.2), 4.0);
        assert_eq!(Step::Fixed(0.5).on(&world, 0.2), 0.5);
        assert!(Step::Fixed(-1.0).check("step").is_err());
        assert!(Step::Auto.check("step").is_ok());
    }
}
