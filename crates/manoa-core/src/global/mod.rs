//! Global planners on grid maps behind one [`GlobalPlanner`] trait.
//!
//! Every planner answers a [`PlanRequest`] (start and goal in world metres, a clearance) with a
//! [`Plan`]. Bad input (a start or goal that is not finite, outside the map, inside an obstacle,
//! or closer than the clearance to one; a negative clearance) is an [`Error`]; an unreachable
//! goal is a plan with [`PlanStatus::NoPath`]. Planners are created by name from the
//! [`registry`] ([`planner_by_name`]).
//!
//! Cell-based planners (A*, Theta*, A* + shortcut) search over cell centres; the start point is
//! linked to the centre of its cell and the goal cell's centre to the goal point (no link when
//! the point is that centre). Their diagonal steps follow the Moving AI rule: both orthogonal
//! neighbours free.
//!
//! ```
//! use manoa_core::{GridMap, rng_from_seed};
//! use manoa_core::global::{planner_by_name, PlanRequest, PlanStatus};
//! let map = GridMap::from_ascii(&["....", ".##.", "...."]).unwrap();
//! let req = PlanRequest::new((0.5, 0.5), (3.5, 2.5), 0.0);
//! let mut rng = rng_from_seed(1);
//! let astar = planner_by_name("astar").unwrap().plan(&map, &req, &mut rng).unwrap();
//! let best = planner_by_name("optimal").unwrap().plan(&map, &req, &mut rng).unwrap();
//! assert_eq!(astar.status, PlanStatus::Ok);
//! assert!(best.length_m <= astar.length_m + 1e-12 && best.exact);
//! assert!(best.path.is_valid(&map, 0.0));
//! ```

mod along;
mod anyangle;
mod astar;
mod endpoints;
mod frame;
mod jps;
pub mod meta;
mod optimal;
pub mod options;
pub mod registry;
mod scratch;
mod search;
mod shortcut;
mod tangent;
mod tangent_arcs;
mod tangent_buckets;
mod theta;
mod theta_clear;
mod theta_jump;
mod theta_mesh;
mod theta_sight;
mod theta_taut;
mod theta_vertex;
mod visibility;

pub use astar::{AStar, ExactStepsAStar, PlainAStar};
pub use endpoints::{Endpoints, validate_request};
pub use frame::{check_inside, path_to_map_frame, plan_in_map_frame};
pub use meta::{MetaConfig, MetaheuristicPlanner};
pub use optimal::Optimal;
pub use registry::{
    OptionSpec, OptionValue, PlannerEntry, PlannerOptions, PlannerRegistry, planner_by_name,
    planner_with_options,
};
pub use shortcut::{Shortcut, simplify, simplify_grid};
pub use theta::{JUMP_MIN_CELLS, ThetaStar};
pub use visibility::convex_corners;

use crate::Rng;
use crate::error::Error;
use crate::grid::GridMap;
use crate::path::Path;

/// A planning query: start and goal in world metres and the safety distance to keep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanRequest {
    /// Start point, world metres.
    pub start: (f64, f64),
    /// Goal point, world metres.
    pub goal: (f64, f64),
    /// Distance (metres) the path must keep from every obstacle and the map border;
    /// 0 = pure geometry (grazing allowed).
    pub clearance_m: f64,
}

impl PlanRequest {
    /// A request from `start` to `goal` (world metres) keeping `clearance_m`.
    pub fn new(start: (f64, f64), goal: (f64, f64), clearance_m: f64) -> Self {
        PlanRequest {
            start,
            goal,
            clearance_m,
        }
    }
}

/// Outcome of a search.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlanStatus {
    /// A path was found.
    Ok,
    /// The goal cannot be reached (under the planner's motion model and the clearance).
    NoPath,
}

/// The answer to a [`PlanRequest`].
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// Whether a path was found.
    pub status: PlanStatus,
    /// The path in world metres, start first and goal last; empty for [`PlanStatus::NoPath`].
    pub path: Path,
    /// Path length in metres (`f64::INFINITY` for no path).
    pub length_m: f64,
    /// Search nodes expanded (popped and processed).
    pub expansions: u64,
    /// Segment tests (line-of-sight / clearance evaluations) performed.
    pub evaluations: u64,
    /// Wall-clock time of the `plan` call, seconds.
    pub wall_time_s: f64,
    /// Whether `length_m` is the proven optimum of the any-angle problem (only the `optimal`
    /// planner sets this: with clearance 0, and with a clearance, where `length_m` is the exact
    /// length of the segments and arcs and the path a polygon within 1 mm outside the arcs).
    pub exact: bool,
    /// Convergence history of metaheuristic planners: `(FEs used, best fitness)` after each
    /// pass of the optimizer; empty for graph searches.
    pub convergence: Vec<(u64, f64)>,
    /// Work beyond the FEs (metaheuristic planners; 0 for graph searches, whose work is
    /// `expansions` and `evaluations`): graph searches run — the A* of the A* individual, the
    /// A* repairs of joins that insertion could not make, the corridor step's visibility
    /// searches.
    pub searches: u64,
    /// Metaheuristic planners: joins of consecutive must-pass cells computed by the Table-1
    /// insertion (each a repair of the decoded path; cached joins are not counted again).
    pub repairs: u64,
    /// Metaheuristic planners: the side, in map cells, of the cells the optimizer ran on — 1 on
    /// the map itself (the paper's method), `k > 1` on a grid coarsened `k × k`
    /// ([`meta::coarse`]); 0 for graph searches.
    pub coarse_factor: u32,
    /// Metaheuristic planners: the coarse grid (of `coarse_factor`) had no path, so the path is
    /// the grid A* path, simplified (and polished as configured) — not the optimizer's
    /// ([`meta::coarse`]); with `NoPath`, A* found none either.
    pub fallback: bool,
}

impl Plan {
    /// A plan without a path.
    pub fn no_path(expansions: u64, evaluations: u64) -> Plan {
        Plan {
            status: PlanStatus::NoPath,
            path: Path::default(),
            length_m: f64::INFINITY,
            expansions,
            evaluations,
            wall_time_s: 0.0,
            exact: false,
            convergence: Vec::new(),
            searches: 0,
            repairs: 0,
            coarse_factor: 0,
            fallback: false,
        }
    }

    /// A plan along `path` (world metres).
    pub fn found(path: Path, expansions: u64, evaluations: u64) -> Plan {
        Plan {
            status: PlanStatus::Ok,
            length_m: path.length(),
            path,
            expansions,
            evaluations,
            wall_time_s: 0.0,
            exact: false,
            convergence: Vec::new(),
            searches: 0,
            repairs: 0,
            coarse_factor: 0,
            fallback: false,
        }
    }
}

/// A global planner: from a start to a goal on a grid map.
///
/// A planner implements [`GlobalPlanner::search`] on endpoints already validated; callers use
/// the provided [`GlobalPlanner::plan`], which validates the request and times the call, so
/// that every planner refuses bad input with the same messages and reports `wall_time_s` the
/// same way.
pub trait GlobalPlanner {
    /// The planner's registry name (`"astar"`, `"theta"`, …).
    fn name(&self) -> &str;

    /// The search itself, on the endpoints [`validate_request`] made of `req` (in grid units,
    /// with the clearance). Returns the plan (its `wall_time_s` is set by [`GlobalPlanner::plan`]);
    /// an `Err` only for a limit the planner checks (e.g. the metaheuristics' work guard).
    fn search(
        &self,
        map: &GridMap,
        req: &PlanRequest,
        ends: &Endpoints,
        rng: &mut Rng,
    ) -> Result<Plan, Error>;

    /// Plans a path. Bad input is an `Err` naming the point or value; an unreachable goal is
    /// `Ok` with [`PlanStatus::NoPath`]. Deterministic planners ignore `rng`.
    fn plan(&self, map: &GridMap, req: &PlanRequest, rng: &mut Rng) -> Result<Plan, Error> {
        let t = std::time::Instant::now();
        let ends = validate_request(map, req)?;
        let mut plan = self.search(map, req, &ends, rng)?;
        plan.wall_time_s = t.elapsed().as_secs_f64();
        Ok(plan)
    }
}
