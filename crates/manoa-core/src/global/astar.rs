//! 8-connected A* over cell centres (octile costs, no corner cutting: the Moving AI rule).

use super::search::{Mode, grid_search};
use super::{GlobalPlanner, Plan, PlanRequest, validate_request};
use crate::Rng;
use crate::error::Error;
use crate::grid::GridMap;
use crate::path::Path;

/// 8-connected A* on cell centres: steps of cost 1 and √2, a diagonal step needs both
/// orthogonal neighbours free; with a clearance every step keeps it. Its lengths equal the
/// Moving AI `.scen` optima.
#[derive(Debug, Clone, Default)]
pub struct AStar;

impl GlobalPlanner for AStar {
    fn name(&self) -> &str {
        "astar"
    }

    fn plan(&self, map: &GridMap, req: &PlanRequest, _rng: &mut Rng) -> Result<Plan, Error> {
        let t = std::time::Instant::now();
        let ends = validate_request(map, req)?;
        let found = grid_search(map, &ends, Mode::AStar);
        let mut plan = finish(map, found.points, found.expansions, found.evaluations);
        plan.wall_time_s = t.elapsed().as_secs_f64();
        Ok(plan)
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
