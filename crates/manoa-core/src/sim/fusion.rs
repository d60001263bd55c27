//! The fusion of a global and a local planner (MANOA-IDWA, paper Figure 2 and section "Fusion
//! algorithm"): a global planner plans on the static map; the key nodes of its path become the
//! guide — the matrices of interim start and end points — that the local planner follows among
//! the moving obstacles, switching to the next pair on reaching an interim goal.
//!
//! The key nodes are the plan's polyline with exactly collinear interior points dropped (an A*
//! path's straight runs are one segment); a metaheuristic plan's nodes are its own simplified
//! nodes already.

use crate::geom::Point;
use crate::global::{PlanRequest, PlanStatus, PlannerOptions, planner_with_options};
use crate::grid::GridMap;
use crate::local::GuidePath;
use crate::{Result, rng_from_seed};

/// A global route for the local planner: the key nodes and what the global planner reported.
#[derive(Debug, Clone, PartialEq)]
pub struct GlobalRoute {
    /// The global planner's registry name.
    pub planner: String,
    /// `Ok`, or `NoPath` (then `nodes` is empty and `length_m` NaN).
    pub status: PlanStatus,
    /// Key nodes, world metres, start first and goal last.
    pub nodes: Vec<[f64; 2]>,
    /// Length of the global path, m.
    pub length_m: f64,
    /// The global planner's wall time, s.
    pub wall_time_s: f64,
}

impl GlobalRoute {
    /// The guide through the key nodes (`None` without a path).
    pub fn guide(&self, switch_tolerance_m: f64) -> Option<GuidePath> {
        (self.status == PlanStatus::Ok)
            .then(|| GuidePath::new(self.nodes.clone(), switch_tolerance_m).ok())
            .flatten()
    }
}

/// Plans the global route from `start` to `goal` (metres) with the registry planner `planner`
/// and its `options`, keeping `clearance_m` from the static obstacles; stochastic planners draw
/// from `seed`. An unreachable goal is a route with status `NoPath`; bad input (unknown planner
/// or option, a start or goal in an obstacle or closer than the clearance) is an error.
///
/// ```
/// use manoa_core::{GridMap, global::{PlanStatus, PlannerOptions}};
/// use manoa_core::sim::fusion::plan_route;
/// let map = GridMap::from_ascii(&["....", ".##.", "...."]).unwrap();
/// let r = plan_route(&map, [0.5, 0.5], [3.5, 2.5], "astar", &PlannerOptions::default(), 0.0, 1).unwrap();
/// assert_eq!(r.status, PlanStatus::Ok);
/// assert_eq!(r.nodes.first(), Some(&[0.5, 0.5]));
/// assert_eq!(r.nodes.last(), Some(&[3.5, 2.5]));
/// ```
pub fn plan_route(
    map: &GridMap,
    start: [f64; 2],
    goal: [f64; 2],
    planner: &str,
    options: &PlannerOptions,
    clearance_m: f64,
    seed: u64,
) -> Result<GlobalRoute> {
    let p = planner_with_options(planner, options)?;
    let req = PlanRequest::new((start[0], start[1]), (goal[0], goal[1]), clearance_m);
    let plan = p.plan(map, &req, &mut rng_from_seed(seed))?;
    let ok = plan.status == PlanStatus::Ok;
    Ok(GlobalRoute {
        planner: p.name().to_string(),
        status: plan.status,
        nodes: if ok {
            key_nodes(&plan.path.points)
        } else {
            Vec::new()
        },
        length_m: if ok { plan.length_m } else { f64::NAN },
        wall_time_s: plan.wall_time_s,
    })
}

/// The polyline without repeated points and without exactly collinear interior points that
/// continue in the same direction.
pub fn key_nodes(points: &[Point]) -> Vec<[f64; 2]> {
    let mut out: Vec<[f64; 2]> = Vec::with_capacity(points.len());
    for &(x, y) in points {
        let p = [x, y];
        if out.last() == Some(&p) {
            continue;
        }
        if out.len() >= 2 {
            let (a, b) = (out[out.len() - 2], out[out.len() - 1]);
            let (u, v) = ([b[0] - a[0], b[1] - a[1]], [p[0] - b[0], p[1] - b[1]]);
            let cross = u[0] * v[1] - u[1] * v[0];
            let dot = u[0] * v[0] + u[1] * v[1];
            if cross == 0.0 && dot > 0.0 {
                out.pop();
            }
        }
        out.push(p);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn key_nodes_drop_straight_runs_and_repeats_but_keep_turns() {
        let pts = [
            (0.0, 0.0),
            (1.0, 0.0),
            (1.0, 0.0),
            (2.0, 0.0),
            (3.0, 1.0),
            (4.0, 2.0),
        ];
        assert_eq!(key_nodes(&pts), vec![[0.0, 0.0], [2.0, 0.0], [4.0, 2.0]]);
        // a reversal is a turn, not a straight run
        assert_eq!(
            key_nodes(&[(0.0, 0.0), (2.0, 0.0), (1.0, 0.0)]),
            vec![[0.0, 0.0], [2.0, 0.0], [1.0, 0.0]]
        );
    }

    #[test]
    fn an_unreachable_goal_is_a_route_without_nodes() {
        let map = GridMap::from_ascii(&["..#..", "..#..", "..#.."]).unwrap();
        let r = plan_route(
            &map,
            [0.5, 0.5],
            [4.5, 0.5],
            "astar",
            &PlannerOptions::default(),
            0.0,
            0,
        )
        .unwrap();
        assert_eq!(r.status, PlanStatus::NoPath);
        assert!(r.nodes.is_empty() && r.length_m.is_nan() && r.guide(0.5).is_none());
    }
}
