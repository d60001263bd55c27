//! A critic's parameters as data: the values a preset or a scenario gives it, each with the key
//! it came from, and the typed reads a critic's own file makes of them (errors name that key).
//!
//! A critic declares its parameters in its [`CriticDef`](super::CriticDef) and reads them in its
//! `build` function with [`CriticParams::number`] / [`CriticParams::flag`]; a missing parameter
//! takes the critic's own default, a preset line supplies the values where the presets differ.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// A parameter value in a preset or a scenario: a number or a switch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum ParamValue {
    /// A switch.
    Bool(bool),
    /// A number.
    Number(f64),
}

impl std::fmt::Display for ParamValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ParamValue::Bool(b) => write!(f, "{b}"),
            ParamValue::Number(x) => write!(f, "{x}"),
        }
    }
}

/// The parameters of one critic: name → (value, the key it came from, e.g.
/// `planner.critics.clearance.extension_s`, `planner.gate.extension_s` or `preset idwa-plus`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CriticParams {
    values: BTreeMap<String, (ParamValue, String)>,
}

impl CriticParams {
    /// Sets `name` to `value`, given by `key` (a later set replaces an earlier one).
    pub fn set(&mut self, name: &str, value: ParamValue, key: impl Into<String>) {
        self.values.insert(name.to_string(), (value, key.into()));
    }

    /// The value of `name` and the key that gave it, if set.
    pub fn get(&self, name: &str) -> Option<(ParamValue, &str)> {
        self.values.get(name).map(|(v, k)| (*v, k.as_str()))
    }

    /// The key that gave `name`, if set.
    pub fn key(&self, name: &str) -> Option<&str> {
        self.values.get(name).map(|(_, k)| k.as_str())
    }

    /// The names set, ascending.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.values.keys().map(String::as_str)
    }

    /// Number `name` (or `default` if unset); `check` returns the reason a value is refused.
    /// Errors name the key that gave the value.
    pub fn number(
        &self,
        name: &str,
        default: f64,
        check: fn(f64) -> Option<&'static str>,
    ) -> crate::Result<f64> {
        match self.get(name) {
            None => Ok(default),
            Some((ParamValue::Number(x), key)) => match check(x) {
                None => Ok(x),
                Some(reason) => Err(crate::Error::param(key, x, reason)),
            },
            Some((v @ ParamValue::Bool(_), key)) => {
                Err(crate::Error::param(key, v, "expected a number"))
            }
        }
    }

    /// Switch `name` (or `default` if unset); errors name the key that gave the value.
    pub fn flag(&self, name: &str, default: bool) -> crate::Result<bool> {
        match self.get(name) {
            None => Ok(default),
            Some((ParamValue::Bool(b), _)) => Ok(b),
            Some((v @ ParamValue::Number(_), key)) => {
                Err(crate::Error::param(key, v, "expected true or false"))
            }
        }
    }
}

/// [`CriticParams::number`]'s check: finite and ≥ 0.
pub fn non_negative(x: f64) -> Option<&'static str> {
    (!(x.is_finite() && x >= 0.0)).then_some("must be finite and ≥ 0")
}

/// [`CriticParams::number`]'s check: finite.
pub fn finite(x: f64) -> Option<&'static str> {
    (!x.is_finite()).then_some("must be finite")
}

/// [`CriticParams::number`]'s check: finite and > 0.
pub fn positive(x: f64) -> Option<&'static str> {
    (!(x.is_finite() && x > 0.0)).then_some("must be > 0")
}
