//! Theta* over grid **vertices** (cell corners), the form of Nash, Daniel, Koenig & Felner (2007).
//!
//! Nodes are the grid vertices that touch a free cell and are not pinch points (two blocked
//! cells meeting diagonally), plus the start and goal points. A vertex's neighbours are the 8
//! surrounding vertices reachable by a valid segment (along a grid edge beside a free cell, or
//! across a free cell's diagonal); the start links to the corners of the free cells that contain
//! it, and the goal to the corners of its cells. As in every Theta*, a node's parent may be its
//! predecessor's parent whenever the exact segment test allows it. Because paths bend at
//! vertices, which is where shortest paths bend, this finds much shorter paths than Theta* over
//! cell centres. Bends at the remaining vertices never squeeze: with pinch vertices removed, the
//! free cells around every node are connected around it.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use super::endpoints::Endpoints;
use crate::geom::{self, Point};
use crate::grid::GridMap;

/// What the vertex search returns: the polyline (grid units) and counters.
pub(crate) struct VertexFound {
    pub points: Option<Vec<Point>>,
    pub expansions: u64,
    pub evaluations: u64,
}

const NONE: u32 = u32::MAX;

fn dist(a: Point, b: Point) -> f64 {
    (a.0 - b.0).hypot(a.1 - b.1)
}

/// Whether vertex `(x, y)` can be a node: some free cell around it, and not a diagonal pinch.
fn usable(map: &GridMap, x: i64, y: i64) -> bool {
    let ne = map.is_free(x, y);
    let nw = map.is_free(x - 1, y);
    let sw = map.is_free(x - 1, y - 1);
    let se = map.is_free(x, y - 1);
    let any = ne || nw || sw || se;
    let pinch = (ne && sw && !nw && !se) || (nw && se && !ne && !sw);
    any && !pinch
}

fn corners(cells: &[((usize, usize), f64)]) -> Vec<(i64, i64)> {
    let mut out = Vec::new();
    for &((i, j), _) in cells {
        for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
            let v = (i as i64 + dx, j as i64 + dy);
            if !out.contains(&v) {
                out.push(v);
            }
        }
    }
    out
}

/// Theta* from `ends.start` to `ends.goal` over the vertices of `map` (clearance 0).
pub(crate) fn theta_vertices(map: &GridMap, ends: &Endpoints) -> VertexFound {
    let (w, h) = (map.width() as i64, map.height() as i64);
    let nv = ((w + 1) * (h + 1)) as usize;
    let (s_id, g_id) = (nv as u32, nv as u32 + 1);
    let n = nv + 2;
    let pos = |id: u32| -> Point {
        if id == s_id {
            ends.start
        } else if id == g_id {
            ends.goal
        } else {
            ((id as i64 % (w + 1)) as f64, (id as i64 / (w + 1)) as f64)
        }
    };
    let vid = |x: i64, y: i64| -> u32 { (y * (w + 1) + x) as u32 };
    let mut evaluations = 0u64;
    let mut valid = |a: Point, b: Point| -> bool {
        evaluations += 1;
        geom::segment_valid(map, a, b)
    };
    let goal_links: Vec<u32> = corners(&ends.goal_cells)
        .into_iter()
        .filter(|&(x, y)| usable(map, x, y))
        .map(|(x, y)| vid(x, y))
        .collect();
    let start_links: Vec<u32> = corners(&ends.start_cells)
        .into_iter()
        .filter(|&(x, y)| usable(map, x, y))
        .map(|(x, y)| vid(x, y))
        .collect();
    let shares_cell = ends
        .start_cells
        .iter()
        .any(|(c, _)| ends.goal_cells.iter().any(|(d, _)| c == d));

    let mut g = vec![f64::INFINITY; n];
    let mut parent = vec![NONE; n];
    let mut closed = vec![false; n];
    let mut heap: BinaryHeap<Reverse<(u64, u32)>> = BinaryHeap::new();
    let goal = ends.goal;
    let key = |f: f64| f.to_bits();
    g[s_id as usize] = 0.0;
    parent[s_id as usize] = s_id;
    heap.push(Reverse((key(dist(ends.start, goal)), s_id)));
    let mut expansions = 0u64;
    let mut succ: Vec<u32> = Vec::with_capacity(9);
    while let Some(Reverse((_, u))) = heap.pop() {
        if closed[u as usize] {
            continue;
        }
        closed[u as usize] = true;
        expansions += 1;
        if u == g_id {
            let mut pts = vec![goal];
            let mut k = u;
            while k != s_id {
                k = parent[k as usize];
                pts.push(pos(k));
            }
            pts.reverse();
            return VertexFound {
                points: Some(pts),
                expansions,
                evaluations,
            };
        }
        let pu = pos(u);
        succ.clear();
        if u == s_id {
            succ.extend(start_links.iter().copied());
            if shares_cell {
                succ.push(g_id);
            }
        } else {
            let (x, y) = (pu.0 as i64, pu.1 as i64);
            for (dx, dy) in [
                (1, 0),
                (-1, 0),
                (0, 1),
                (0, -1),
                (1, 1),
                (1, -1),
                (-1, 1),
                (-1, -1),
            ] {
                let (a, b) = (x + dx, y + dy);
                if a >= 0 && b >= 0 && a <= w && b <= h && usable(map, a, b) {
                    succ.push(vid(a, b));
                }
            }
            if goal_links.contains(&u) {
                succ.push(g_id);
            }
        }
        let par = parent[u as usize];
        let pp = pos(par);
        for &v in &succ {
            if closed[v as usize] {
                continue;
            }
            let pv = pos(v);
            // Theta*'s path 2: straight from the parent, when the segment is valid.
            let (cand, via) = if par != u && valid(pp, pv) {
                (g[par as usize] + dist(pp, pv), par)
            } else if valid(pu, pv) {
                (g[u as usize] + dist(pu, pv), u)
            } else {
                continue;
            };
            if cand < g[v as usize] {
                g[v as usize] = cand;
                parent[v as usize] = via;
                heap.push(Reverse((key(cand + dist(pv, goal)), v)));
            }
        }
    }
    VertexFound {
        points: None,
        expansions,
        evaluations,
    }
}
