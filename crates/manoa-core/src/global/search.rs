//! The shared best-first search over cell centres (A* and Theta*), with a virtual start node
//! (the start point) and a virtual goal node (the goal point).

use super::endpoints::Endpoints;
use crate::geom::{self, Point};
use crate::grid::GridMap;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

const SQRT2: f64 = std::f64::consts::SQRT_2;

/// A heap entry: smallest `f` first, ties to the larger `g`, then the smaller node id.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Item {
    pub f: f64,
    pub g: f64,
    pub node: u32,
}

impl PartialEq for Item {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl Eq for Item {}
impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Item {
    fn cmp(&self, o: &Self) -> Ordering {
        // BinaryHeap is a max-heap: "greater" = popped first.
        o.f.total_cmp(&self.f)
            .then(self.g.total_cmp(&o.g))
            .then(o.node.cmp(&self.node))
    }
}

/// Which search to run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Mode {
    /// 8-connected A*, octile costs, no corner cutting.
    AStar,
    /// Theta*: A*'s neighbours, parents re-pointed along exact lines of sight.
    Theta,
}

/// Result of a search: the polyline in grid units (start point first) or `None`.
pub(crate) struct Found {
    pub points: Option<Vec<Point>>,
    pub expansions: u64,
    pub evaluations: u64,
}

const NONE: u32 = u32::MAX;

/// Runs A* or Theta* from `ends.start` to `ends.goal`.
pub(crate) fn grid_search(map: &GridMap, ends: &Endpoints, mode: Mode) -> Found {
    let stride = map.stride();
    let pad = map.padded();
    let n = pad.len();
    let (start, goal) = (n as u32, n as u32 + 1);
    let d = ends.d;
    let mut g = vec![f64::INFINITY; n + 2];
    let mut parent = vec![NONE; n + 2];
    let mut closed = vec![false; n + 2];
    // goal link cost per cell (∞ when the cell is not linked to the goal)
    let mut goal_link: Vec<(usize, f64)> = ends
        .goal_cells
        .iter()
        .map(|&((i, j), c)| (map.padded_index(i as i64, j as i64), c))
        .collect();
    goal_link.sort_by_key(|a| a.0);
    // step validity cache for clearance > 0: 0 unknown, 1 ok, 2 bad
    let mut step_cache: Vec<u8> = if d > 0.0 { vec![0; n * 8] } else { Vec::new() };
    let point = |k: u32| -> Point {
        if k == start {
            ends.start
        } else if k == goal {
            ends.goal
        } else {
            let k = k as usize;
            ((k % stride) as f64 - 0.5, (k / stride) as f64 - 0.5)
        }
    };
    let goal_cells: Vec<(f64, f64, f64)> = goal_link
        .iter()
        .map(|&(k, c)| {
            let p = point(k as u32);
            (p.0, p.1, c)
        })
        .collect();
    let h = |k: u32| -> f64 {
        if k == goal {
            return 0.0;
        }
        let p = point(k);
        match mode {
            Mode::AStar => goal_cells
                .iter()
                .map(|&(x, y, c)| {
                    let (dx, dy) = ((x - p.0).abs(), (y - p.1).abs());
                    let (lo, hi) = if dx < dy { (dx, dy) } else { (dy, dx) };
                    hi - lo + SQRT2 * lo + c
                })
                .fold(f64::INFINITY, f64::min),
            Mode::Theta => (ends.goal.0 - p.0).hypot(ends.goal.1 - p.1),
        }
    };
    let mut evaluations = 0u64;
    let mut expansions = 0u64;
    let mut heap = BinaryHeap::with_capacity(1024);
    g[start as usize] = 0.0;
    heap.push(Item {
        f: h(start),
        g: 0.0,
        node: start,
    });
    let offs: [(isize, isize); 8] = [
        (1, 0),
        (0, 1),
        (-1, 0),
        (0, -1),
        (1, 1),
        (-1, 1),
        (-1, -1),
        (1, -1),
    ];
    let s = stride as isize;
    let los = |a: Point, b: Point, ev: &mut u64| -> bool {
        *ev += 1;
        geom::segment_clear(map, a, b, d)
    };
    while let Some(it) = heap.pop() {
        let u = it.node;
        if closed[u as usize] || it.g > g[u as usize] {
            continue;
        }
        closed[u as usize] = true;
        expansions += 1;
        if u == goal {
            let mut pts = Vec::new();
            let mut k = goal;
            while k != NONE {
                pts.push(point(k));
                k = parent[k as usize];
            }
            pts.reverse();
            return Found {
                points: Some(pts),
                expansions,
                evaluations,
            };
        }
        let gu = g[u as usize];
        // Relaxes u → v with step cost `c` (a valid A* edge).
        let mut relax = |v: u32, c: f64, heap: &mut BinaryHeap<Item>, ev: &mut u64| {
            if closed[v as usize] {
                return;
            }
            let (mut best, mut par) = (gu + c, u);
            if mode == Mode::Theta {
                let pu = parent[u as usize];
                if pu != NONE {
                    let (a, b) = (point(pu), point(v));
                    let alt = g[pu as usize] + (b.0 - a.0).hypot(b.1 - a.1);
                    if alt < g[v as usize] && alt <= best && los(a, b, ev) {
                        best = alt;
                        par = pu;
                    }
                }
            }
            if best < g[v as usize] {
                g[v as usize] = best;
                parent[v as usize] = par;
                heap.push(Item {
                    f: best + h(v),
                    g: best,
                    node: v,
                });
            }
        };
        if u == start {
            for &((i, j), c) in &ends.start_cells {
                let v = map.padded_index(i as i64, j as i64) as u32;
                relax(v, c, &mut heap, &mut evaluations);
            }
            continue;
        }
        let k = u as usize;
        if let Ok(pos) = goal_link.binary_search_by_key(&k, |a| a.0) {
            relax(goal, goal_link[pos].1, &mut heap, &mut evaluations);
        }
        for (dir, &(ox, oy)) in offs.iter().enumerate() {
            let v = (k as isize + ox + oy * s) as usize;
            if pad[v] {
                continue;
            }
            let diag = dir >= 4;
            if diag && (pad[(k as isize + ox) as usize] || pad[(k as isize + oy * s) as usize]) {
                continue; // no corner cutting
            }
            if d > 0.0 {
                let slot = k * 8 + dir;
                if step_cache[slot] == 0 {
                    let ok = los(point(u), point(v as u32), &mut evaluations);
                    step_cache[slot] = if ok { 1 } else { 2 };
                }
                if step_cache[slot] == 2 {
                    continue;
                }
            }
            relax(
                v as u32,
                if diag { SQRT2 } else { 1.0 },
                &mut heap,
                &mut evaluations,
            );
        }
    }
    Found {
        points: None,
        expansions,
        evaluations,
    }
}
