//! Theta* over cell centres with the exact line of sight.

use super::astar::finish;
use super::search::{Mode, grid_search};
use super::{GlobalPlanner, Plan, PlanRequest, validate_request};
use crate::Rng;
use crate::error::Error;
use crate::grid::GridMap;

/// Theta* (Nash et al.): A*'s neighbours, but a node's parent may be its neighbour's parent
/// whenever the exact segment test ([`crate::geom::segment_clear`]) allows it; the start and
/// goal points take part in the line-of-sight tests.
#[derive(Debug, Clone, Default)]
pub struct ThetaStar;

impl GlobalPlanner for ThetaStar {
    fn name(&self) -> &str {
        "theta"
    }

    fn plan(&self, map: &GridMap, req: &PlanRequest, _rng: &mut Rng) -> Result<Plan, Error> {
        let t = std::time::Instant::now();
        let ends = validate_request(map, req)?;
        let found = grid_search(map, &ends, Mode::Theta);
        let mut plan = finish(map, found.points, found.expansions, found.evaluations);
        plan.wall_time_s = t.elapsed().as_secs_f64();
        Ok(plan)
    }
}
