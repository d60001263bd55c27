//! Planning in the **map frame**: a request whose start and goal are given in the user's map
//! frame (a ROS map's `origin` applied), answered with a path in that frame.
//!
//! Planners themselves work in the map's own lower-left frame ([`GridMap::origin_m`]); this
//! is the one boundary where the origin is subtracted on the way in and added on the way out.

use super::{GlobalPlanner, Plan, PlanRequest};
use crate::Rng;
use crate::error::{Error, Result};
use crate::grid::GridMap;
use crate::path::Path;

/// Plans `req` (start and goal in the map frame) with `planner` on `map`; the plan's path is in
/// the map frame, starting exactly at `req.start` and ending exactly at `req.goal`.
///
/// Errors are those of the planner, with the point's map-frame coordinates; a point outside
/// the map names the map-frame bounds.
///
/// ```
/// use manoa_core::{GridMap, rng_from_seed};
/// use manoa_core::global::{AStar, PlanRequest, plan_in_map_frame};
/// let mut m = GridMap::from_ascii(&["...", "..."]).unwrap();
/// m.set_origin_m([-10.0, 5.0]).unwrap();
/// let req = PlanRequest::new((-9.5, 5.5), (-7.5, 6.5), 0.0);
/// let p = plan_in_map_frame(&AStar, &m, &req, &mut rng_from_seed(0)).unwrap();
/// assert_eq!(p.path.points.first(), Some(&(-9.5, 5.5)));
/// assert_eq!(p.path.points.last(), Some(&(-7.5, 6.5)));
/// let err = plan_in_map_frame(&AStar, &m, &PlanRequest::new((0.5, 0.5), (-7.5, 6.5), 0.0),
///     &mut rng_from_seed(0)).unwrap_err();
/// assert_eq!(err.to_string(), "start (0.5, 0.5): outside the map [-10, -7] × [5, 7] m");
/// ```
pub fn plan_in_map_frame(
    planner: &dyn GlobalPlanner,
    map: &GridMap,
    req: &PlanRequest,
    rng: &mut Rng,
) -> Result<Plan> {
    // every planner's working memory scales with the cells: checked against the limit in force
    // now (a map built under a larger `MANOA_MAX_CELLS` is refused here, before any allocation)
    crate::limits::check_cells("map", map.width(), map.height())?;
    for (name, p) in [("start", req.start), ("goal", req.goal)] {
        check_inside(map, name, p)?;
    }
    let local = PlanRequest {
        start: map.map_to_local(req.start.0, req.start.1),
        goal: map.map_to_local(req.goal.0, req.goal.1),
        ..*req
    };
    let mut plan = planner
        .plan(map, &local, rng)
        .map_err(|e| point_to_map_frame(map, req, e))?;
    plan.path = path_to_map_frame(map, &plan.path);
    let pts = &mut plan.path.points;
    if let Some(n) = pts.len().checked_sub(1) {
        pts[0] = req.start; // exact, whatever the rounding of the shift
        pts[n] = req.goal;
    }
    Ok(plan)
}

/// A path in the map's own frame → the map frame.
pub fn path_to_map_frame(map: &GridMap, path: &Path) -> Path {
    Path::new(
        path.points
            .iter()
            .map(|&(x, y)| map.local_to_map(x, y))
            .collect(),
    )
}

/// `Err` naming the map-frame bounds when the finite map-frame point `p` is outside the map
/// (a non-finite point is left to the planner's own check).
pub fn check_inside(map: &GridMap, name: &str, p: (f64, f64)) -> Result<()> {
    if !(p.0.is_finite() && p.1.is_finite()) {
        return Ok(());
    }
    let ([x0, x1], [y0, y1]) = map.bounds_m();
    let (lx, ly) = map.map_to_local(p.0, p.1);
    if (p.0 >= x0 && p.0 <= x1 && p.1 >= y0 && p.1 <= y1) || map.contains_world(lx, ly) {
        return Ok(());
    }
    Err(Error::InvalidPoint {
        name: name.to_string(),
        x: p.0,
        y: p.1,
        reason: format!("outside the map {}", map.bounds_text()),
    })
}

/// A planner's point error with the point's map-frame coordinates (and bounds).
fn point_to_map_frame(map: &GridMap, req: &PlanRequest, e: Error) -> Error {
    match e {
        Error::InvalidPoint { name, reason, .. } if name == "start" || name == "goal" => {
            let p = if name == "start" { req.start } else { req.goal };
            let reason = if reason.starts_with("outside the map") {
                format!("outside the map {}", map.bounds_text())
            } else {
                reason
            };
            Error::InvalidPoint {
                name,
                x: p.0,
                y: p.1,
                reason,
            }
        }
        other => other,
    }
}
