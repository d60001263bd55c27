//! Planners by name, with named options validated per planner.
//!
//! Every planner is a [`PlannerEntry`]: a name, a description, the options it accepts
//! ([`OptionSpec`]: name, type, default, range) and a factory. The metaheuristic planners
//! register the same way (e.g. options `population`, `fe_budget`): add their entries to
//! [`builtin_entries`] or call [`PlannerRegistry::register`].
//!
//! ```
//! use manoa_core::global::{planner_by_name, planner_with_options, PlannerOptions};
//! assert_eq!(planner_by_name("theta").unwrap().name(), "theta");
//! let e = planner_by_name("dijkstra").err().unwrap();
//! assert!(e.to_string().contains("astar, theta, shortcut, optimal"));
//! let opts = PlannerOptions::new().with_bool("prune", false);
//! assert!(planner_with_options("optimal", &opts).is_ok());
//! let bad = PlannerOptions::new().with_f64("population", 30.0);
//! assert!(planner_with_options("astar", &bad).err().unwrap().to_string().contains("population"));
//! ```

use super::{AStar, GlobalPlanner, Optimal, Shortcut, ThetaStar};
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

/// A list of planners by name.
#[derive(Debug, Clone)]
pub struct PlannerRegistry {
    entries: Vec<PlannerEntry>,
}

impl Default for PlannerRegistry {
    /// The registry with every built-in planner ([`builtin_entries`]).
    fn default() -> Self {
        PlannerRegistry {
            entries: builtin_entries(),
        }
    }
}

impl PlannerRegistry {
    /// An empty registry.
    pub fn empty() -> Self {
        PlannerRegistry {
            entries: Vec::new(),
        }
    }

    /// Adds (or replaces, by name) a planner.
    pub fn register(&mut self, entry: PlannerEntry) {
        match self.entries.iter_mut().find(|e| e.name == entry.name) {
            Some(e) => *e = entry,
            None => self.entries.push(entry),
        }
    }

    /// The registered planners, in registration order.
    pub fn entries(&self) -> &[PlannerEntry] {
        &self.entries
    }

    /// The registered names, in registration order.
    pub fn names(&self) -> Vec<&'static str> {
        self.entries.iter().map(|e| e.name).collect()
    }

    /// Builds planner `name` with `opts`; unknown names and options are errors naming them.
    pub fn create(&self, name: &str, opts: &PlannerOptions) -> Result<BoxedPlanner> {
        let Some(e) = self.entries.iter().find(|e| e.name == name) else {
            return Err(Error::param(
                "planner",
                name,
                format!("unknown planner (known: {})", self.names().join(", ")),
            ));
        };
        OptionSpec::validate_all(e.name, e.options, opts)?;
        (e.factory)(opts)
    }
}

const THETA_OPTIONS: &[OptionSpec] = &[
    OptionSpec {
        name: "centres",
        default: OptionValue::Bool(false),
        min: 0.0,
        max: 0.0,
        integer: false,
        help: "search over cell centres instead of grid vertices (always so with a clearance)",
    },
    OptionSpec {
        name: "mesh",
        default: OptionValue::Bool(true),
        min: 0.0,
        max: 0.0,
        integer: false,
        help: "clearance 0: Lazy Theta* over the rectangle mesh's vertices; off: Theta* over every grid vertex (the older, slow form)",
    },
];

const OPTIMAL_OPTIONS: &[OptionSpec] = &[
    OptionSpec {
        name: "prune",
        default: OptionValue::Bool(true),
        min: 0.0,
        max: 0.0,
        integer: false,
        help: "taut/tangent pruning of the visibility graph (exact either way; off is slower)",
    },
    OptionSpec {
        name: "mesh",
        default: OptionValue::Bool(true),
        min: 0.0,
        max: 0.0,
        integer: false,
        help: "the rectangle mesh (clearance 0) and the tangent graph (clearance > 0); off: the older visibility-graph searches",
    },
];

/// The built-in planners: `astar`, `theta`, `shortcut`, `optimal`, and the metaheuristic
/// planners `manoa`, `noa`, `hho`, `woabat`, `fho`, `so` ([`super::meta::presets::entries`]).
pub fn builtin_entries() -> Vec<PlannerEntry> {
    let mut v = vec![
        PlannerEntry {
            name: "astar",
            description: "8-connected A*, octile costs, no corner cutting (Moving AI rule)",
            options: &[],
            factory: |_| Ok(Box::new(AStar)),
        },
        PlannerEntry {
            name: "theta",
            description: "Lazy Theta* over the rectangle mesh's vertices (or Theta* over all grid vertices, or cell centres) with the exact line of sight",
            options: THETA_OPTIONS,
            factory: |o| {
                Ok(Box::new(ThetaStar {
                    centres: o.bool_or("centres", false),
                    mesh: o.bool_or("mesh", true),
                }))
            },
        },
        PlannerEntry {
            name: "shortcut",
            description: "A* + greedy string pulling (the MANOA simplification)",
            options: &[],
            factory: |_| Ok(Box::new(Shortcut)),
        },
        PlannerEntry {
            name: "optimal",
            description: "exact any-angle optimum: interval search on the free-space rectangle mesh (clearance 0), tangent visibility graph of the corner circles (clearance > 0)",
            options: OPTIMAL_OPTIONS,
            factory: |o| {
                Ok(Box::new(Optimal {
                    prune: o.bool_or("prune", true),
                    mesh: o.bool_or("mesh", true),
                }))
            },
        },
    ];
    v.extend(super::meta::presets::entries());
    v
}

/// The built-in planner `name` with default options.
pub fn planner_by_name(name: &str) -> Result<BoxedPlanner> {
    planner_with_options(name, &PlannerOptions::new())
}

/// The built-in planner `name` with `opts`.
pub fn planner_with_options(name: &str, opts: &PlannerOptions) -> Result<BoxedPlanner> {
    PlannerRegistry::default().create(name, opts)
}
