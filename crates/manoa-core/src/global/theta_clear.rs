//! Theta* with a clearance `d > 0`: Lazy Theta* over the rectangle mesh of the clearance
//! space's dual (`grid::ClearSpace::dual`), whose free cells are squares spanned by four clear
//! cell centres, so that a path at clearance 0 there keeps `d` on the map. The same fast searches
//! as at clearance 0, on a map shifted by half a cell: over the dual's jump points with the taut
//! pass (`global::theta_jump`) on a dual of at least `jump_min_cells` cells, else over its mesh's
//! vertices (`global::theta_mesh`).
//!
//! The dual is a little narrower than the clear space (a corridor one clear centre wide has no
//! free dual cell): when the dual has no path, or a start or goal cannot be joined to it, the
//! search falls back to Theta* over the clear cell centres (the slow form).
//!
//! Why both ways: on a lattice of shelves, with many routes of nearly equal length, the lazy
//! search's choice depends on its direction. On the warehouse×13 map at clearance 0.15 m one
//! direction alone came out up to 1.9 % above the optimum and longer than `astar` on 2 of 5
//! queries; the shorter of both ways was below `astar` on all of them (`docs/paper-notes.md`).
//! That was the mesh search. Where the dual's jump search runs (`astar_guard`, on by default),
//! one way gave the same lengths on Nav2's maps, within about 1 % elsewhere, so it runs one way
//! and `astar` after it: the other way only where the path is longer than `astar`'s, and
//! `astar`'s path string-pulled where both are. Never longer than `astar`, at about two thirds
//! of both ways' cost.
//!
//! Option `slide_bends` (off by default) slides the bends out to the clearance boundary
//! ([`relax_bends`]): a little shorter, but guides that hug door posts brought fewer robots of a
//! fleet through a doorway.

use super::PlanRequest;
use super::astar::{astar_search, clear_space};
use super::endpoints::{Endpoints, validate_request};
use super::search::{Found, Mode, grid_search};
use super::shortcut::simplify_grid_rects;
use super::theta::ZeroSearch;
use crate::error::Error;
use crate::geom::{self, Point};
use crate::grid::GridMap;

/// Which ways [`theta_clear`] searches the dual.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Ways {
    /// From the start only.
    One,
    /// From both ends, the shorter path kept.
    Both,
    /// From the start, and from the goal too only where that path is longer than `astar`'s at
    /// the same clearance; where both are, `astar`'s path string-pulled (when shorter). Never
    /// longer than `astar`'s path.
    Guarded,
}

/// Theta* from `ends.start` to `ends.goal` keeping the clearance `ends.d > 0` (grid units).
/// Where `dual_search` runs its jump search on the dual and `astar_guard` holds: from the start,
/// and from the goal too only where that path is longer than `astar`'s ([`Ways::Guarded`]);
/// elsewhere with `both_ways` also from the goal to the start, the shorter path kept. With
/// `slide_bends` the bends slid out to the clearance boundary ([`relax_bends`]).
pub(crate) fn theta_clear(
    map: &GridMap,
    ends: &Endpoints,
    both_ways: bool,
    astar_guard: bool,
    slide_bends: bool,
    dual_search: ZeroSearch,
) -> Result<Found, Error> {
    let Some(dual) = on_dual(map, ends, (both_ways, astar_guard), dual_search)? else {
        return Ok(grid_search(map, ends, Mode::Theta));
    };
    let mut found = dual.found;
    if dual.joined_at_cell && !dual.astar_compared {
        // An end joined the dual through a cell centre (it lies where the dual has no free
        // square: within a clear centre's reach of a wall, e.g. where a gap is exactly `2d`
        // wide) constrains the path to that centre; `astar`'s path, string-pulled, may then be
        // shorter, and `theta` is never longer than `astar`.
        let a = astar_search(map, ends)?;
        found.expansions += a.expansions;
        found.evaluations += a.evaluations;
        if let (Some(p), Some(q)) = (&found.points, a.points)
            && geom::polyline_length(&q) < geom::polyline_length(p)
        {
            // (string-pulled only then: the pull's segment tests cost more than the search)
            found.points = Some(simplify_grid_rects(map, &q, ends.d));
        }
    }
    // the bends slid after the choice, so that sliding never lengthens `theta`'s path
    if slide_bends && let Some(pts) = &found.points {
        let mut slid = pts.clone();
        if relax_bends(map, &mut slid, ends.d) {
            let slid = simplify_grid_rects(map, &slid, ends.d);
            // (checked like the dual's path; kept only when clear)
            if geom::polyline_clear_rects(map, &slid, ends.d) {
                found.points = Some(slid);
            }
        }
    }
    Ok(found)
}

/// What [`on_dual`] found.
struct OnDual {
    /// The path (string-pulled, bends not slid) and the work done.
    found: Found,
    /// Whether an end was joined to the dual through a cell centre rather than at its own point.
    joined_at_cell: bool,
    /// Whether the path was already compared with `astar`'s ([`Ways::Guarded`]).
    astar_compared: bool,
}

/// The search on the dual, the ways asked for; `None` when it gives no path (the caller falls
/// back).
/// Whether the search on the clearance space's dual runs the jump search (`dual_search` on a
/// dual of at least its `jump_min_cells`): there the query is searched on `map` itself, as the
/// jump points do not follow the mesh (`along_query` only pays for the mesh search).
pub(crate) fn dual_jumps(
    map: &GridMap,
    ends: &Endpoints,
    dual_search: ZeroSearch,
) -> Result<bool, Error> {
    Ok(match clear_space(map, ends)? {
        Some((space, _)) => space.dual().is_some_and(|dual| dual_search.jumps_on(dual)),
        None => false,
    })
}

fn on_dual(
    map: &GridMap,
    ends: &Endpoints,
    (both_ways, astar_guard): (bool, bool),
    dual_search: ZeroSearch,
) -> Result<Option<OnDual>, Error> {
    let Some((space, _)) = clear_space(map, ends)? else {
        return Ok(None);
    };
    let Some(dual) = space.dual() else {
        return Ok(None);
    };
    let (Some((s, s_cell)), Some((g, g_cell))) = (
        join(dual, ends.start, &ends.start_cells),
        join(dual, ends.goal, &ends.goal_cells),
    ) else {
        return Ok(None);
    };
    let Ok(dual_ends) = validate_request(dual, &PlanRequest::new(s, g, 0.0)) else {
        return Ok(None);
    };
    let ways = if astar_guard && dual_search.jumps_on(dual) {
        Ways::Guarded
    } else if both_ways {
        Ways::Both
    } else {
        Ways::One
    };
    let (mut expansions, mut evaluations) = (0, 0);
    // one way's path on the map: string-pulled, checked (the dual's lemma makes the check hold;
    // a few exact segment tests)
    let mut way = |from: Point, to: Point, back: bool| -> Option<Vec<Point>> {
        let e = if back {
            validate_request(dual, &PlanRequest::new(to, from, 0.0)).ok()?
        } else {
            dual_ends.clone()
        };
        let f = dual_search.run(dual, &e);
        expansions += f.expansions;
        evaluations += f.evaluations;
        let mut inner = f.points?;
        if back {
            inner.reverse();
        }
        let mut pts: Vec<Point> = Vec::with_capacity(inner.len() + 2);
        pts.push(ends.start);
        pts.extend(inner.iter().map(|p| (p.0 + 0.5, p.1 + 0.5)));
        pts.push(ends.goal);
        pts.dedup();
        let pts = simplify_grid_rects(map, &pts, ends.d);
        geom::polyline_clear_rects(map, &pts, ends.d).then_some(pts)
    };
    let len = |p: &Option<Vec<Point>>| {
        p.as_ref()
            .map_or(f64::INFINITY, |p| geom::polyline_length(p))
    };
    let shorter = |a: Option<Vec<Point>>, b: Option<Vec<Point>>| {
        if len(&b) < len(&a) { b } else { a }
    };
    let mut pts = way(s, g, false);
    let mut astar_compared = false;
    match ways {
        Ways::One => {}
        Ways::Both => pts = shorter(pts, way(s, g, true)),
        Ways::Guarded => {
            // (no path one way: the other, as both ways would; no path either way: the caller's
            // fallback, as before)
            let mut back_done = false;
            if pts.is_none() {
                pts = way(s, g, true);
                back_done = true;
            }
            if pts.is_some() {
                let a = astar_search(map, ends)?;
                let (ae, av) = (a.expansions, a.evaluations);
                let la = len(&a.points);
                if len(&pts) > la && !back_done {
                    pts = shorter(pts, way(s, g, true));
                }
                if len(&pts) > la {
                    let pulled = a.points.map(|q| simplify_grid_rects(map, &q, ends.d));
                    pts = shorter(pts, pulled);
                }
                expansions += ae;
                evaluations += av;
                astar_compared = true;
            }
        }
    }
    let Some(pts) = pts else {
        return Ok(None);
    };
    Ok(Some(OnDual {
        found: Found {
            points: Some(pts),
            expansions,
            evaluations,
        },
        joined_at_cell: s_cell || g_cell,
        astar_compared,
    }))
}

/// At most this many passes of [`relax_bends`].
const RELAX_PASSES: usize = 8;

/// Moves each bend of `pts` (grid units, cell centres between the fixed ends) to a neighbouring
/// centre whenever that shortens its two segments and both pass the exact test at clearance
/// `d`, the shortest such move first, for at most [`RELAX_PASSES`] passes. The dual's free
/// space meets a rounded clearance boundary (round an obstacle corner) in a staircase a little
/// inside it, and the lazy search bends at the staircase's corners; this slides those bends
/// out to the boundary. Returns whether a bend moved. Only ever shortens; every segment it
/// keeps passed the exact test.
fn relax_bends(map: &GridMap, pts: &mut [Point], d: f64) -> bool {
    let n = pts.len();
    // a bend is looked at again only when it or a neighbour moved in the last pass
    let mut dirty = vec![true; n];
    let mut any = false;
    for _ in 0..RELAX_PASSES {
        let mut next = vec![false; n];
        let mut moved = false;
        for i in 1..n.saturating_sub(1) {
            if !dirty[i] {
                continue;
            }
            let (a, b, c) = (pts[i - 1], pts[i], pts[i + 1]);
            let base = geom::point_dist(a, b) + geom::point_dist(b, c);
            let mut cands: Vec<(f64, Point)> = Vec::with_capacity(8);
            for (dx, dy) in super::search::OFFSETS8 {
                let q = (b.0 + dx as f64, b.1 + dy as f64);
                let l = geom::point_dist(a, q) + geom::point_dist(q, c);
                if l < base - 1e-12 {
                    cands.push((l, q));
                }
            }
            cands.sort_by(|x, y| x.0.total_cmp(&y.0));
            let clear = |q: Point| {
                geom::segment_clear_rects(map, a, q, d) && geom::segment_clear_rects(map, q, c, d)
            };
            if let Some(&(_, q)) = cands.iter().find(|(_, q)| clear(*q)) {
                pts[i] = q;
                moved = true;
                next[i - 1] = true;
                next[i] = true;
                next[i + 1] = true;
            }
        }
        if !moved {
            break;
        }
        any = true;
        dirty = next;
    }
    any
}

/// Where a start or goal point `p` (map grid units) joins the dual, in the dual's coordinates:
/// `p` itself when it lies in the dual's free space, else the nearest centre it links to
/// (`cells`, reached keeping the clearance) that does, with `true`.
fn join(dual: &GridMap, p: Point, cells: &[((usize, usize), f64)]) -> Option<(Point, bool)> {
    let on_dual = |q: Point| geom::point_in_free_space(dual, q);
    let q = (p.0 - 0.5, p.1 - 0.5);
    if on_dual(q) {
        return Some((q, false));
    }
    let mut by_cost: Vec<&((usize, usize), f64)> = cells.iter().collect();
    by_cost.sort_by(|a, b| a.1.total_cmp(&b.1));
    by_cost
        .into_iter()
        .map(|&((i, j), _)| (i as f64, j as f64))
        .find(|&c| on_dual(c))
        .map(|c| (c, true))
}
