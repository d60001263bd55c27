//! Metaheuristic global planners: MANOA and the paper's comparison optimizers on the paper's
//! grid path encoding.
//!
//! A [`MetaheuristicPlanner`] is a [`PathProblem`] (the encoding of [`Encoding`]: one
//! must-pass cell per lane, joined by the Table-1 insertion of [`insertion`], simplified when
//! that strategy is on, a feasibility-first fitness of [`FitnessWeights`]) + an optimizer from
//! `manoa_optim::registry` + an initializer ([`GridInsertion`] or uniform) + an FE budget, and
//! optionally our corner refinement ([`refine()`]). MANOA's three strategies are switches of
//! [`MetaConfig`]: `grid_init`, `simplify`, `inertia` (plus `refine`, ours); the ablations
//! NOA, NOA + init, NOA + simplify, NOA + weight and MANOA are configurations
//! ([`presets`]).
//!
//! ```
//! use manoa_core::{GridMap, rng_from_seed};
//! use manoa_core::global::{planner_by_name, PlanRequest, PlanStatus};
//! let map = GridMap::from_ascii(&["......", ".##...", "...##.", "......"]).unwrap();
//! let req = PlanRequest::new((0.5, 0.5), (5.5, 3.5), 0.0);
//! let plan = planner_by_name("manoa").unwrap().plan(&map, &req, &mut rng_from_seed(7)).unwrap();
//! assert_eq!(plan.status, PlanStatus::Ok);
//! assert!(plan.path.is_valid(&map, 0.0));
//! assert!(!plan.convergence.is_empty());
//! ```

pub(crate) mod cells;
pub mod coarse;
pub mod corridor;
pub mod encoding;
pub mod insertion;
pub mod join;
pub mod planner;
pub mod presets;
pub mod problem;
pub mod refine;

pub use cells::Cell;
pub use corridor::{CorridorWork, corridor};
pub use encoding::{Axis, Encoding};
pub use insertion::GridInsertion;
pub use planner::{DEFAULT_FE_BUDGET, DEFAULT_POPULATION, MetaConfig, MetaheuristicPlanner};
pub use problem::{Decoded, FitnessWeights, PathProblem};
pub use refine::{CornerIndex, refine};
