//! Theta* with the exact line of sight: over grid vertices (Nash et al.'s form, the default)
//! or over cell centres (option `centres`, and always when a clearance is asked for).

use super::astar::finish;
use super::search::{Mode, grid_search};
use super::theta_vertex::theta_vertices;
use super::{GlobalPlanner, Plan, PlanRequest, validate_request};
use crate::Rng;
use crate::error::Error;
use crate::grid::GridMap;

/// Theta* (Nash et al.): a node's parent may be its neighbour's parent whenever the exact
/// segment test ([`crate::geom::segment_clear`]) allows it; the start and goal points take part
/// in the line-of-sight tests.
///
/// With clearance 0 and `centres == false` (the default) the nodes are the grid vertices, as in
/// the original Theta*; otherwise the nodes are cell centres with A*'s neighbours (vertices touch
/// obstacles, so they cannot keep a clearance).
#[derive(Debug, Clone, Default)]
pub struct ThetaStar {
    /// Search over cell centres instead of grid vertices.
    pub centres: bool,
}

impl GlobalPlanner for ThetaStar {
    fn name(&self) -> &str {
        "theta"
    }

    fn plan(&self, map: &GridMap, req: &PlanRequest, _rng: &mut Rng) -> Result<Plan, Error> {
        let t = std::time::Instant::now();
        let ends = validate_request(map, req)?;
        let mut plan = if self.centres || ends.d > 0.0 {
            let found = grid_search(map, &ends, Mode::Theta);
            finish(map, found.points, found.expansions, found.evaluations)
        } else {
            let found = theta_vertices(map, &ends);
            finish(map, found.points, found.expansions, found.evaluations)
        };
        plan.wall_time_s = t.elapsed().as_secs_f64();
        Ok(plan)
    }
}
