//! The paper's configurations (and ours) as values of [`MetaConfig`], and the registry
//! entries of the six metaheuristic planners.

use super::planner::{DEFAULT_FE_BUDGET, DEFAULT_POPULATION, MetaConfig, MetaheuristicPlanner};
use crate::error::Result;
use crate::global::options::{BoxedPlanner, OptionSpec, OptionValue, PlannerEntry, PlannerOptions};

/// MANOA exactly as the paper describes it: NOA + grid-insertion initialization + simplified
/// path nodes + chaotic inertia weight, nothing of ours.
pub fn manoa() -> MetaConfig {
    MetaConfig {
        grid_init: true,
        simplify: true,
        inertia: true,
        ..MetaConfig::plain("manoa", "noa")
    }
}

/// Default corridor radius of MANOA+, cells (see [`super::corridor`](mod@super::corridor)).
pub const MANOA_PLUS_CORRIDOR: usize = 3;
/// Default number of MANOA+'s candidates: the best distinct paths of the run that go through the
/// refinement and the corridor step.
pub const MANOA_PLUS_CANDIDATES: usize = 8;

/// MANOA+ (ours): [`manoa`] + one A* individual in the initial population (`seed_astar`) + the
/// corner refinement (`refine`) + the corridor step (`corridor`, radius
/// [`MANOA_PLUS_CORRIDOR`] cells) applied to the [`MANOA_PLUS_CANDIDATES`] best distinct paths
/// of the run (`candidates`); each addition a named option.
pub fn manoa_plus() -> MetaConfig {
    MetaConfig {
        name: "manoa-plus".to_string(),
        refine: true,
        seed_astar: true,
        corridor: MANOA_PLUS_CORRIDOR,
        candidates: MANOA_PLUS_CANDIDATES,
        ..manoa()
    }
}

/// Plain NOA on the path problem (uniform initialization, no simplification, weight 1).
pub fn noa() -> MetaConfig {
    MetaConfig::plain("noa", "noa")
}

/// A comparison optimizer (`hho`, `woabat`, `fho`, `so`) on the same problem as [`noa`].
pub fn comparison(name: &str) -> MetaConfig {
    MetaConfig::plain(name, name)
}

const fn num(
    name: &'static str,
    default: f64,
    min: f64,
    max: f64,
    help: &'static str,
) -> OptionSpec {
    OptionSpec {
        name,
        default: OptionValue::F64(default),
        min,
        max,
        integer: true,
        help,
    }
}

const fn switch(name: &'static str, default: bool, help: &'static str) -> OptionSpec {
    OptionSpec {
        name,
        default: OptionValue::Bool(default),
        min: 0.0,
        max: 0.0,
        integer: false,
        help,
    }
}

/// Largest FE budget of a metaheuristic planner: 2,000 FEs take about 0.1 s on a 40 × 40 map, so
/// 200,000 take about 10 s there (and grow with the map); beyond that a plan would run for minutes.
pub const MAX_PLANNER_FES: f64 = 200_000.0;

const POP: OptionSpec = num(
    "population",
    DEFAULT_POPULATION as f64,
    4.0,
    1000.0,
    "population size",
);
const FE: OptionSpec = num(
    "fe_budget",
    DEFAULT_FE_BUDGET as f64,
    4.0,
    MAX_PLANNER_FES,
    "fitness-evaluation budget (initial population included)",
);

/// The strategy switches, each written once; `d` is the planner's default.
const fn grid_init(d: bool) -> OptionSpec {
    switch(
        "grid_init",
        d,
        "grid-insertion initialization (Table 1); false = uniform",
    )
}
const fn simplify(d: bool) -> OptionSpec {
    switch("simplify", d, "simplified path nodes")
}
const fn inertia(d: bool) -> OptionSpec {
    switch("inertia", d, "chaotic inertia weight (Eqs. 23-25)")
}
const fn refine(d: bool) -> OptionSpec {
    switch("refine", d, "corner refinement (ours, beyond the paper)")
}
const fn corridor(d: usize) -> OptionSpec {
    num(
        "corridor",
        d as f64,
        0.0,
        1000.0,
        "corridor step's radius in cells, 0 = off (ours, beyond the paper)",
    )
}
const fn candidates(d: usize) -> OptionSpec {
    num(
        "candidates",
        d as f64,
        1.0,
        64.0,
        "best distinct paths polished by refine/corridor, the shortest kept (ours)",
    )
}
/// `coarse_side`: the same default for every metaheuristic planner.
const COARSE: OptionSpec = num(
    "coarse_side",
    super::coarse::DEFAULT_COARSE_SIDE as f64,
    0.0,
    crate::limits::MAX_SIDE_CELLS as f64,
    "longest map side in cells planned on directly; larger maps run on a coarse grid, 0 = never (ours)",
);
const fn seed_astar(d: bool) -> OptionSpec {
    switch(
        "seed_astar",
        d,
        "one initial individual from A* (ours, beyond the paper)",
    )
}

const MANOA_OPTIONS: &[OptionSpec] = &[
    POP,
    FE,
    grid_init(true),
    simplify(true),
    inertia(true),
    refine(false),
    seed_astar(false),
    corridor(0),
    COARSE,
];
const MANOA_PLUS_OPTIONS: &[OptionSpec] = &[
    POP,
    FE,
    grid_init(true),
    simplify(true),
    inertia(true),
    refine(true),
    seed_astar(true),
    corridor(MANOA_PLUS_CORRIDOR),
    candidates(MANOA_PLUS_CANDIDATES),
    COARSE,
];
const NOA_OPTIONS: &[OptionSpec] = &[
    POP,
    FE,
    grid_init(false),
    simplify(false),
    inertia(false),
    refine(false),
    seed_astar(false),
    corridor(0),
    COARSE,
];
/// The comparison optimizers have no inertia weight to switch.
const OTHER_OPTIONS: &[OptionSpec] = &[
    POP,
    FE,
    grid_init(false),
    simplify(false),
    refine(false),
    seed_astar(false),
    corridor(0),
    COARSE,
];

/// `base` with the options applied (already validated against the entry's specs).
pub fn configure(mut base: MetaConfig, o: &PlannerOptions) -> MetaConfig {
    base.population = o.f64_or("population", base.population as f64) as usize;
    base.fe_budget = o.f64_or("fe_budget", base.fe_budget as f64) as u64;
    base.grid_init = o.bool_or("grid_init", base.grid_init);
    base.simplify = o.bool_or("simplify", base.simplify);
    base.inertia = o.bool_or("inertia", base.inertia);
    base.refine = o.bool_or("refine", base.refine);
    base.seed_astar = o.bool_or("seed_astar", base.seed_astar);
    base.corridor = o.f64_or("corridor", base.corridor as f64) as usize;
    base.candidates = o.f64_or("candidates", base.candidates as f64) as usize;
    base.coarse_side = o.f64_or("coarse_side", base.coarse_side as f64) as usize;
    base
}

fn boxed(c: MetaConfig) -> Result<BoxedPlanner> {
    Ok(Box::new(MetaheuristicPlanner::new(c)))
}

/// The registry entries `manoa`, `manoa-plus`, `noa`, `hho`, `woabat`, `fho`, `so`.
pub fn entries() -> Vec<PlannerEntry> {
    vec![
        PlannerEntry {
            name: "manoa",
            description: "MANOA as the paper describes it: NOA + grid insertion + simplified nodes + inertia weight",
            options: MANOA_OPTIONS,
            factory: |o| boxed(configure(manoa(), o)),
        },
        PlannerEntry {
            name: "manoa-plus",
            description: "MANOA+ (ours): MANOA + an A* individual + corner refinement + the corridor step",
            options: MANOA_PLUS_OPTIONS,
            factory: |o| boxed(configure(manoa_plus(), o)),
        },
        PlannerEntry {
            name: "noa",
            description: "NOA on the paper's path encoding (uniform init, no simplification)",
            options: NOA_OPTIONS,
            factory: |o| boxed(configure(noa(), o)),
        },
        PlannerEntry {
            name: "hho",
            description: "Harris hawks optimization on the same path problem as noa",
            options: OTHER_OPTIONS,
            factory: |o| boxed(configure(comparison("hho"), o)),
        },
        PlannerEntry {
            name: "woabat",
            description: "WOA-BAT hybrid on the same path problem as noa",
            options: OTHER_OPTIONS,
            factory: |o| boxed(configure(comparison("woabat"), o)),
        },
        PlannerEntry {
            name: "fho",
            description: "Fire hawk optimizer on the same path problem as noa",
            options: OTHER_OPTIONS,
            factory: |o| boxed(configure(comparison("fho"), o)),
        },
        PlannerEntry {
            name: "so",
            description: "Snake optimizer on the same path problem as noa",
            options: OTHER_OPTIONS,
            factory: |o| boxed(configure(comparison("so"), o)),
        },
    ]
}
