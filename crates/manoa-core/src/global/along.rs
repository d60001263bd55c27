//! The mesh along the query (option `along_query` of `theta` and `optimal`, ours).
//!
//! The rectangle mesh ([`crate::grid::mesh::RectMesh`]) merges row runs, so a corridor whose
//! side walls are ragged (every SLAM map's) becomes a stack of rectangles one row high. A search
//! along such a corridor crosses every row of the stack; a search across it crosses few. So a
//! query that runs mostly along the columns (`|Δy| > |Δx|`) is searched on the map's
//! [`GridMap::transposed`] copy, whose row mesh is this map's mesh of columns, and its path is
//! swapped back. Transposing changes no geometry: lengths, the no-squeezing rule and every
//! cell's state are the same, so `optimal` stays exact; `theta`'s nodes (the mesh's vertices)
//! are another set, so its path may differ.

use super::Endpoints;
use crate::geom::Point;
use crate::grid::GridMap;

/// Whether the query runs mostly along the columns: `|Δy| > |Δx|` in grid units.
fn mostly_vertical(ends: &Endpoints) -> bool {
    (ends.goal.1 - ends.start.1).abs() > (ends.goal.0 - ends.start.0).abs()
}

/// `ends` in the frame of `map.transposed()`: every point and cell with its coordinates swapped.
fn transposed_ends(ends: &Endpoints) -> Endpoints {
    let cells = |v: &[((usize, usize), f64)]| v.iter().map(|&((i, j), l)| ((j, i), l)).collect();
    Endpoints {
        start: swap(ends.start),
        goal: swap(ends.goal),
        d: ends.d,
        start_cells: cells(&ends.start_cells),
        goal_cells: cells(&ends.goal_cells),
    }
}

/// Runs `search` on the map along the query: on `map` itself, or (when `along` and the query is
/// mostly vertical) on its transpose with the query swapped, the path's points swapped back.
pub(crate) fn along_query<T>(
    map: &GridMap,
    ends: &Endpoints,
    along: bool,
    search: impl FnOnce(&GridMap, &Endpoints) -> T,
    points: impl FnOnce(&mut T) -> Option<&mut Vec<Point>>,
) -> T {
    if !(along && mostly_vertical(ends)) {
        return search(map, ends);
    }
    let mut out = search(map.transposed(), &transposed_ends(ends));
    if let Some(pts) = points(&mut out) {
        for p in pts.iter_mut() {
            *p = swap(*p);
        }
    }
    out
}

#[inline]
fn swap(p: Point) -> Point {
    (p.1, p.0)
}
