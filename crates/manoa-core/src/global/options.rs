//! Planner options and registry entries: the named, typed options a planner accepts
//! ([`OptionSpec`]), the values given ([`PlannerOptions`]) and a planner's entry
//! ([`PlannerEntry`]: name, description, options, factory). Apart from the registry
//! ([`super::registry`]) so that planner families (the metaheuristic presets) can describe
//! their entries without depending on the registry that lists them.

use super::GlobalPlanner;
use crate::error::{Error, Result, fmt_num};
use std::collections::BTreeMap;

/// A boxed planner that can be shared between threads.
pub type BoxedPlanner = Box<dyn GlobalPlanner + Send + Sync>;

/// The value of one named option.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum OptionValue {
    /// A number (integers such as a population size are given as whole numbers).
    F64(f64),
    /// A switch.
    Bool(bool),
}

/// Named planner options (deterministic order).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PlannerOptions {
    values: BTreeMap<String, OptionValue>,
}

impl PlannerOptions {
    /// No options (every option at its default).
    pub fn new() -> Self {
        Self::default()
    }

    /// Sets option `name` to `value`.
    pub fn set(&mut self, name: &str, value: OptionValue) -> &mut Self {
        self.values.insert(name.to_string(), value);
        self
    }

    /// With the number option `name = value`.
    pub fn with_f64(mut self, name: &str, value: f64) -> Self {
        self.set(name, OptionValue::F64(value));
        self
    }

    /// With the switch `name = value`.
    pub fn with_bool(mut self, name: &str, value: bool) -> Self {
        self.set(name, OptionValue::Bool(value));
        self
    }

    /// The options as given, in name order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &OptionValue)> {
        self.values.iter().map(|(k, v)| (k.as_str(), v))
    }

    /// The number option `name`, or the spec's default. Call after [`OptionSpec::validate_all`].
    pub fn f64_or(&self, name: &str, default: f64) -> f64 {
        match self.values.get(name) {
            Some(OptionValue::F64(x)) => *x,
            _ => default,
        }
    }

    /// The switch `name`, or `default`.
    pub fn bool_or(&self, name: &str, default: bool) -> bool {
        match self.values.get(name) {
            Some(OptionValue::Bool(b)) => *b,
            _ => default,
        }
    }
}

/// The declaration of one option a planner accepts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OptionSpec {
    /// Option name.
    pub name: &'static str,
    /// Default value (its variant fixes the option's type).
    pub default: OptionValue,
    /// Smallest accepted number (numbers only).
    pub min: f64,
    /// Largest accepted number (numbers only).
    pub max: f64,
    /// Whether the number must be a whole number.
    pub integer: bool,
    /// One line of help.
    pub help: &'static str,
}

impl OptionSpec {
    /// Checks `opts` against `specs`: every option known, of the right type and in range.
    pub fn validate_all(planner: &str, specs: &[OptionSpec], opts: &PlannerOptions) -> Result<()> {
        for (name, value) in opts.iter() {
            let Some(spec) = specs.iter().find(|s| s.name == name) else {
                let known: Vec<&str> = specs.iter().map(|s| s.name).collect();
                return Err(Error::param(
                    name,
                    fmt_value(value),
                    format!(
                        "unknown option for planner {planner} (known: {})",
                        if known.is_empty() {
                            "none".to_string()
                        } else {
                            known.join(", ")
                        }
                    ),
                ));
            };
            match (spec.default, value) {
                (OptionValue::F64(_), OptionValue::F64(x)) => {
                    if !(x.is_finite() && *x >= spec.min && *x <= spec.max) {
                        return Err(Error::param(
                            name,
                            x,
                            format!("must be in [{}, {}]", fmt_num(spec.min), fmt_num(spec.max)),
                        ));
                    }
                    if spec.integer && x.fract() != 0.0 {
                        return Err(Error::param(name, x, "must be a whole number"));
                    }
                }
                (OptionValue::Bool(_), OptionValue::Bool(_)) => {}
                (OptionValue::F64(_), _) => {
                    return Err(Error::param(name, fmt_value(value), "must be a number"));
                }
                (OptionValue::Bool(_), _) => {
                    return Err(Error::param(
                        name,
                        fmt_value(value),
                        "must be true or false",
                    ));
                }
            }
        }
        Ok(())
    }
}

fn fmt_value(v: &OptionValue) -> String {
    match v {
        OptionValue::F64(x) => fmt_num(*x),
        OptionValue::Bool(b) => b.to_string(),
    }
}

/// A registered planner: name, description, options and factory (the options are validated
/// against `options` before the factory is called).
#[derive(Debug, Clone, Copy)]
pub struct PlannerEntry {
    /// Registry name.
    pub name: &'static str,
    /// One line of description.
    pub description: &'static str,
    /// Accepted options.
    pub options: &'static [OptionSpec],
    /// Builds the planner from validated options.
    pub factory: fn(&PlannerOptions) -> Result<BoxedPlanner>,
}
