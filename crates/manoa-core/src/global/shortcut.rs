//! A* + greedy string pulling, and the reusable simplification.

use super::astar::{astar_search, finish};
use super::search::{Mode, grid_search};
use super::{Endpoints, GlobalPlanner, Plan, PlanRequest};
use crate::Rng;
use crate::error::Error;
use crate::geom::{self, Point};
use crate::grid::GridMap;
use crate::path::Path;

/// Greedy string pulling on a polyline in grid units, keeping the clearance `d` (grid units):
/// a = first node; b, c the next two; if the segment a–c is valid with the clearance (and, at
/// `d = 0`, the bends at a and c still satisfy the sector rule) b is deleted and a stays,
/// otherwise a ← b. If the input is valid the output is valid, and it is never longer.
///
/// ```
/// use manoa_core::{GridMap, global::simplify_grid};
/// let m = GridMap::from_ascii(&["...", "...", "..."]).unwrap();
/// let p = simplify_grid(&m, &[(0.5, 0.5), (1.5, 0.5), (2.5, 1.5), (2.5, 2.5)], 0.0);
/// assert_eq!(p, vec![(0.5, 0.5), (2.5, 2.5)]);
/// ```
pub fn simplify_grid(map: &GridMap, pts: &[Point], d: f64) -> Vec<Point> {
    simplify_with(map, pts, d, geom::segment_clear)
}

/// [`simplify_grid`] with the segments tested on the blocked rectangles
/// ([`geom::segment_clear_rects`], the same predicate; faster on long segments near walls, as
/// on a large map's any-angle paths).
pub(crate) fn simplify_grid_rects(map: &GridMap, pts: &[Point], d: f64) -> Vec<Point> {
    simplify_with(map, pts, d, geom::segment_clear_rects)
}

fn simplify_with(
    map: &GridMap,
    pts: &[Point],
    d: f64,
    segment_clear: fn(&GridMap, Point, Point, f64) -> bool,
) -> Vec<Point> {
    let n = pts.len();
    if n <= 2 {
        return pts.to_vec();
    }
    let mut out = Vec::with_capacity(n);
    out.push(pts[0]);
    let mut i = 1;
    while i + 1 < n {
        let a = out[out.len() - 1];
        let (b, c) = (pts[i], pts[i + 1]);
        let mut ok = segment_clear(map, a, c, d);
        if ok && d == 0.0 {
            if out.len() >= 2 {
                ok = geom::bend_ok(map, out[out.len() - 2], a, c);
            }
            if ok && let Some(&nc) = pts.get(i + 2) {
                ok = geom::bend_ok(map, a, c, nc);
            }
        }
        if !ok {
            out.push(b);
        }
        i += 1;
    }
    out.push(pts[n - 1]);
    out
}

/// [`simplify_grid`] on a world path with the clearance in metres — MANOA's "simplified path
/// nodes" strategy.
pub fn simplify(map: &GridMap, path: &Path, clearance_m: f64) -> Path {
    let pts = path.to_grid(map);
    Path::from_grid(
        map,
        &simplify_grid(map, &pts, clearance_m / map.resolution_m()),
    )
}

/// A* followed by [`simplify_grid`] with the request's clearance (its segments tested on the
/// blocked rectangles, the same predicate).
#[derive(Debug, Clone, Default)]
pub struct Shortcut;

impl Shortcut {
    /// The shortcut path in grid units (or `None`) with the search counters.
    pub(crate) fn solve(
        map: &GridMap,
        ends: &super::Endpoints,
    ) -> Result<(Option<Vec<Point>>, u64, u64), Error> {
        // with a clearance: `astar`'s search (jump points on the inflated map)
        let found = if ends.d == 0.0 {
            grid_search(map, ends, Mode::AStar)
        } else {
            astar_search(map, ends)?
        };
        let pts = found.points.map(|p| {
            let mut p = p;
            p.dedup();
            simplify_grid_rects(map, &p, ends.d)
        });
        Ok((pts, found.expansions, found.evaluations))
    }
}

impl GlobalPlanner for Shortcut {
    fn name(&self) -> &str {
        "shortcut"
    }

    fn search(
        &self,
        map: &GridMap,
        _req: &PlanRequest,
        ends: &Endpoints,
        _rng: &mut Rng,
    ) -> Result<Plan, Error> {
        let (pts, e, v) = Shortcut::solve(map, ends)?;
        Ok(finish(map, pts, e, v))
    }
}
