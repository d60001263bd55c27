//! 8-connected A* over cell centres (octile costs, no corner cutting: the Moving AI rule).

use super::jps::jps_search;
use super::search::{Found, Mode, grid_search};
use super::{Endpoints, GlobalPlanner, Plan, PlanRequest};
use crate::Rng;
use crate::error::Error;
use crate::grid::{GridMap, NOT_FREE};
use crate::path::Path;

/// 8-connected A* on cell centres: steps of cost 1 and √2, a diagonal step needs both
/// orthogonal neighbours free. Its lengths equal the Moving AI `.scen` optima.
///
/// With a clearance `d` it is the same search on the configuration space of a disc of radius
/// `d`: the cells whose centre keeps `d` from every blocked cell and the border
/// ([`GridMap::inflate`], cached on the map), a diagonal step needing both orthogonal
/// neighbours' centres clear too. Every such step keeps the clearance along its whole length
/// (the nearest point of a blocked square to a step between clear centres is never nearer than
/// to one of the four centres around it; property-tested against the exact segment test).
///
/// When the clearance space has no path, the search runs again over cell centres with the
/// exact segment test per step, whose diagonal steps may pass beside a centre too close to an
/// obstacle: the status (and then the path) is that of the exact steps.
///
/// It searches by jump points (`global::jps`): the same optimal lengths as [`PlainAStar`], the
/// path through every cell centre, far fewer expansions (`expansions` counts jump points).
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
        let found = astar_search(map, ends)?;
        Ok(finish_found(map, found))
    }
}

/// `astar` with option `exact_steps`: with a clearance, the older graph — cell centres joined by
/// every 8-connected step that passes the exact segment test at the clearance (a diagonal step
/// may pass beside an orthogonal neighbour whose own centre is too close to an obstacle, which
/// the clearance space of [`AStar`] does not allow), searched by the plain A*. Its paths are
/// never longer than [`AStar`]'s (0–0.6 % shorter on Nav2-size maps at 5 cells' clearance, more
/// on coarse maps) and its search visits every cell within the path's ellipse. Without a
/// clearance it is [`AStar`].
#[derive(Debug, Clone, Default)]
pub struct ExactStepsAStar;

impl GlobalPlanner for ExactStepsAStar {
    fn name(&self) -> &str {
        "astar"
    }

    fn search(
        &self,
        map: &GridMap,
        req: &PlanRequest,
        ends: &Endpoints,
        rng: &mut Rng,
    ) -> Result<Plan, Error> {
        if ends.d == 0.0 {
            return AStar.search(map, req, ends, rng);
        }
        if !ends_may_join(map, ends)? {
            return Ok(Plan::no_path(0, 0));
        }
        let found = grid_search(map, ends, Mode::AStar);
        Ok(finish_found(map, found))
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
        let found = match clear_space(map, ends)? {
            None => grid_search(map, ends, Mode::AStar),
            Some((space, ends0)) => {
                or_exact_steps(map, ends, grid_search(&space.cells, &ends0, Mode::AStar))
            }
        };
        Ok(finish_found(map, found))
    }
}

/// How much the clearance space is widened (grid units): a centre whose clearance equals `d`
/// to the last bit may fail the exact segment test's squared comparison; such a centre is left
/// out instead, so every step of the space passes that test.
pub(crate) const SPACE_SLACK: f64 = 1e-9;

/// With a clearance (`ends.d > 0`): the map inflated by it (cached on `map`) and the request
/// with clearance 0 on it, its links restricted to the cells free there (the links of `ends`
/// were checked at the clearance on `map`; only a centre within [`SPACE_SLACK`] of the
/// clearance can drop out). `None` without a clearance.
pub(crate) fn clear_space(
    map: &GridMap,
    ends: &Endpoints,
) -> Result<Option<(std::sync::Arc<crate::grid::ClearSpace>, Endpoints)>, Error> {
    if ends.d == 0.0 {
        return Ok(None);
    }
    let space = map.inflated(ends.d + SPACE_SLACK)?;
    let mut ends0 = ends.clone();
    ends0.d = 0.0;
    let free = |c: &((usize, usize), f64)| !space.cells.is_blocked(c.0.0 as i64, c.0.1 as i64);
    ends0.start_cells.retain(free);
    ends0.goal_cells.retain(free);
    Ok(Some((space, ends0)))
}

/// Whether [`astar_search`] with a clearance (`ends.d > 0`) surely finds a path, without
/// searching: a start cell and a goal cell linked to the ends lie in one connected component of
/// the clearance space (cached with it). `false` says only that the search would have to find
/// out (the exact steps may still join them).
pub(crate) fn astar_surely_reaches(map: &GridMap, ends: &Endpoints) -> Result<bool, Error> {
    let Some((space, ends0)) = clear_space(map, ends)? else {
        return Ok(false);
    };
    let (label, w) = (space.components(), map.width());
    let of = |c: &((usize, usize), f64)| label[c.0.1 * w + c.0.0];
    Ok(ends0
        .start_cells
        .iter()
        .any(|s| ends0.goal_cells.iter().any(|g| of(s) == of(g))))
}

/// Whether a start cell and a goal cell of `ends` share a label of `label` (per cell,
/// row-major from the bottom, `w` cells a row).
fn joined(label: &[u32], w: usize, ends: &Endpoints) -> bool {
    let of = |c: &((usize, usize), f64)| label[c.0.1 * w + c.0.0];
    ends.start_cells.iter().any(|s| {
        let l = of(s);
        l != NOT_FREE && ends.goal_cells.iter().any(|g| of(g) == l)
    })
}

/// Whether the ends may be joined: `false` proves, from connected components cached with the
/// map (clearance 0) or its clearance space, that [`astar_search`] finds no path — and so that
/// `theta` and `optimal`, whose status is `astar`'s, find none either. Clearance 0: the map's
/// side-connected free cells ([`GridMap::components`]; a path may not squeeze between blocked
/// cells meeting at a corner). A clearance: the labels that join at least what the exact steps
/// join ([`crate::grid::ClearSpace::reach`]). A goal that cannot be reached is then answered at
/// once instead of after a search of everything the start reaches (on the 1.7 M cells of
/// warehouse×13 at 0.3 m, 200 ms for `astar` and 470 ms for `theta`, session 21).
pub(crate) fn ends_may_join(map: &GridMap, ends: &Endpoints) -> Result<bool, Error> {
    let w = map.width();
    Ok(match clear_space(map, ends)? {
        None => joined(map.components(), w, ends),
        Some((space, ends0)) => {
            joined(space.components(), w, &ends0) || joined(space.reach(map, ends.d), w, ends)
        }
    })
}

/// [`AStar`]'s search: jump points on the map, or with a clearance on its clearance space
/// (falling back to the exact steps). Where the components cached with the map or the space
/// prove that no path exists ([`ends_may_join`]), none is searched for; where the clearance
/// space's components do not join the ends the jump search is skipped (it would find no path)
/// and the exact steps run at once.
pub(crate) fn astar_search(map: &GridMap, ends: &Endpoints) -> Result<Found, Error> {
    let none = Found {
        points: None,
        expansions: 0,
        evaluations: 0,
    };
    let w = map.width();
    Ok(match clear_space(map, ends)? {
        None if !joined(map.components(), w, ends) => none,
        None => jps_search(map, ends),
        Some((space, ends0)) => {
            if joined(space.components(), w, &ends0) {
                or_exact_steps(map, ends, jps_search(&space.cells, &ends0))
            } else if joined(space.reach(map, ends.d), w, ends) {
                grid_search(map, ends, Mode::AStar)
            } else {
                none
            }
        }
    })
}

/// `found` on the clearance space, or — when it has no path — the search over cell centres
/// whose every step passes the exact segment test at the clearance (a diagonal step may then
/// pass beside an orthogonal neighbour whose own centre is too close to an obstacle, which the
/// clearance space does not allow): the status is that of the exact steps, as before the
/// clearance space, at the cost of a search over every reachable cell.
pub(crate) fn or_exact_steps(map: &GridMap, ends: &Endpoints, found: Found) -> Found {
    if found.points.is_some() {
        return found;
    }
    let mut exact = grid_search(map, ends, Mode::AStar);
    exact.expansions += found.expansions;
    exact.evaluations += found.evaluations;
    exact
}

/// A plan from a search's result.
pub(crate) fn finish_found(map: &GridMap, found: Found) -> Plan {
    finish(map, found.points, found.expansions, found.evaluations)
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
