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

pub use super::options::{BoxedPlanner, OptionSpec, OptionValue, PlannerEntry, PlannerOptions};
use super::{AStar, ExactStepsAStar, JUMP_MIN_CELLS, Optimal, Shortcut, ThetaStar};
use crate::error::{Error, Result};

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

const ASTAR_OPTIONS: &[OptionSpec] = &[OptionSpec {
    name: "exact_steps",
    default: OptionValue::Bool(false),
    min: 0.0,
    max: 0.0,
    integer: false,
    help: "with a clearance: every step that keeps it (the plain A*, slow on large maps) instead of jump points on the clearance space (the map inflated by it)",
}];

/// `theta`'s and `optimal`'s option `along_query` (`global::along`).
const ALONG_QUERY: OptionSpec = OptionSpec {
    name: "along_query",
    default: OptionValue::Bool(true),
    min: 0.0,
    max: 0.0,
    integer: false,
    help: "the mesh searches (clearance 0; theta with a clearance too, on the clearance space's dual): a mostly vertical query searches the map's transpose, whose mesh of rectangles runs along it (faster where ragged walls stack thin rectangles; optimal stays exact)",
};

const THETA_OPTIONS: &[OptionSpec] = &[
    OptionSpec {
        name: "centres",
        default: OptionValue::Bool(false),
        min: 0.0,
        max: 0.0,
        integer: false,
        help: "search over cell centres instead of grid vertices (with a clearance: instead of the clearance space's dual; slow on large maps)",
    },
    OptionSpec {
        name: "mesh",
        default: OptionValue::Bool(true),
        min: 0.0,
        max: 0.0,
        integer: false,
        help: "clearance 0: Lazy Theta* over the rectangle mesh's vertices; off: Theta* over every grid vertex (the older, slow form)",
    },
    OptionSpec {
        name: "both_ways",
        default: OptionValue::Bool(true),
        min: 0.0,
        max: 0.0,
        integer: false,
        help: "clearance > 0: search from the goal to the start as well and keep the shorter path (where astar_guard does not decide)",
    },
    OptionSpec {
        name: "astar_guard",
        default: OptionValue::Bool(true),
        min: 0.0,
        max: 0.0,
        integer: false,
        help: "clearance > 0, where the dual's jump search runs (maps of at least jump_min_cells): one way, the other too only where that path is longer than astar's; never longer than astar (overrides both_ways there)",
    },
    OptionSpec {
        name: "slide_bends",
        default: OptionValue::Bool(false),
        min: 0.0,
        max: 0.0,
        integer: false,
        help: "clearance > 0: slide the bends out to the clearance boundary (a little shorter; guides hug corners)",
    },
    OptionSpec {
        name: "taut",
        default: OptionValue::Bool(true),
        min: 0.0,
        max: 0.0,
        integer: false,
        help: "clearance 0, mesh: pull the path taut through the rectangles it crosses (the funnel algorithm; never longer)",
    },
    ALONG_QUERY,
    OptionSpec {
        name: "jump",
        default: OptionValue::Bool(true),
        min: 0.0,
        max: 0.0,
        integer: false,
        help: "clearance 0, mesh: Lazy Theta* over the jump points of jump point search on maps of at least jump_min_cells cells (far fewer nodes than the mesh's vertices on ragged SLAM walls); off: over the mesh's vertices",
    },
    OptionSpec {
        name: "jump_min_cells",
        default: OptionValue::F64(JUMP_MIN_CELLS as f64),
        min: 0.0,
        max: 1e15,
        integer: true,
        help: "the smallest map (width × height, cells) that jump applies to (below it the mesh search: a little shorter paths, microseconds either way)",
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
    ALONG_QUERY,
];

/// The built-in planners: `astar`, `theta`, `shortcut`, `optimal`, and the metaheuristic
/// planners `manoa`, `noa`, `hho`, `woabat`, `fho`, `so` ([`super::meta::presets::entries`]).
pub fn builtin_entries() -> Vec<PlannerEntry> {
    let mut v = vec![
        PlannerEntry {
            name: "astar",
            description: "8-connected A*, octile costs, no corner cutting (Moving AI rule); with a clearance on the clearance space (the map inflated by it)",
            options: ASTAR_OPTIONS,
            factory: |o| {
                Ok(if o.bool_or("exact_steps", false) {
                    Box::new(ExactStepsAStar)
                } else {
                    Box::new(AStar)
                })
            },
        },
        PlannerEntry {
            name: "theta",
            description: "Lazy Theta* over jump point search's jump points, pulled taut (or over the rectangle mesh's vertices; with a clearance: of the clearance space's dual; or Theta* over all grid vertices, or cell centres) with the exact line of sight",
            options: THETA_OPTIONS,
            factory: |o| {
                Ok(Box::new(ThetaStar {
                    centres: o.bool_or("centres", false),
                    mesh: o.bool_or("mesh", true),
                    both_ways: o.bool_or("both_ways", true),
                    astar_guard: o.bool_or("astar_guard", true),
                    slide_bends: o.bool_or("slide_bends", false),
                    taut: o.bool_or("taut", true),
                    along_query: o.bool_or("along_query", true),
                    jump: o.bool_or("jump", true),
                    jump_min_cells: o.f64_or("jump_min_cells", JUMP_MIN_CELLS as f64) as u64,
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
                    along_query: o.bool_or("along_query", true),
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
