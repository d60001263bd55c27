//! 8-connected A* over cell centres (octile costs, no corner cutting: the Moving AI rule).

use super::jps::jps_search;
use super::search::{Mode, grid_search};
use super::{Endpoints, GlobalPlanner, Plan, PlanRequest};
use crate::Rng;
use crate::error::Error;
use crate::grid::GridMap;
use crate::path::Path;

/// 8-connected A* on cell centres: steps of cost 1 and √2, a diagonal step needs both
/// orthogonal neighbours free; with a clearance every step keeps it. Its lengths equal the
/// Moving AI `.scen` optima.
///
/// Without a clearance it searches by jump points (`global::jps`): the same optimal
/// lengths as [`PlainAStar`], the path through every cell centre, far fewer expansions
/// (`expansions` counts jump points).
#[derive(Debug, Clone, Default)]
pub struct AStar;

impl GlobalPlanner for AStar {
    fn name(&self) -> &str {
        "astar"
    }

    fn search(
        &self,
        map: &GridMap,
        _req: &PlanRequest,
        ends: &Endpoints,
        _rng: &mut Rng,
    ) -> Result<Plan, Error> {
        let found = if ends.d == 0.0 {
            jps_search(map, ends)
        } else {
            grid_search(map, ends, Mode::AStar)
        };
        Ok(finish(
            map,
            found.points,
            found.expansions,
            found.evaluations,
        ))
    }
}

/// The plain 8-connected A* over every cell (no jump points): the reference that
/// [`AStar`]'s lengths are tested against, and a peer in the benchmarks. Not registered.
#[derive(Debug, Clone, Default)]
pub struct PlainAStar;

impl GlobalPlanner for PlainAStar {
    fn name(&self) -> &str {
        "astar-plain"
    }

    fn search(
        &self,
        map: &GridMap,
        _req: &PlanRequest,
        ends: &Endpoints,
        _rng: &mut Rng,
    ) -> Result<Plan, Error> {
        let found = grid_search(map, ends, Mode::AStar);
        Ok(finish(
            map,
            found.points,
            found.expansions,
            found.evaluations,
        ))
    }
}

/// A plan from a polyline in grid units (or none).
pub(crate) fn finish(
    map: &GridMap,
    pts: Option<Vec<crate::geom::Point>>,
    expansions: u64,
    evaluations: u64,
) -> Plan {
    match pts {
        Some(p) => Plan::found(Path::from_grid(map, &dedup(p)), expansions, evaluations),
        None => Plan::no_path(expansions, evaluations),
    }
}

/// Removes consecutive repeated points (e.g. a start at its cell's centre).
pub(crate) fn dedup(mut p: Vec<crate::geom::Point>) -> Vec<crate::geom::Point> {
    p.dedup();
    p
}
