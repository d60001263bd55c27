//! The shared best-first search over cell centres (A* and Theta*), with a virtual start node
//! (the start point) and a virtual goal node (the goal point).

use super::endpoints::Endpoints;
use super::scratch::{NONE, Scratch, with_scratch};
use crate::geom::{self, Point};
use crate::grid::GridMap;
use std::cmp::{Ordering, Reverse};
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

/// The 8 neighbour offsets `(dx, dy)`: E, N, W, S, then NE, NW, SW, SE.
pub(crate) const OFFSETS8: [(isize, isize); 8] = [
    (1, 0),
    (0, 1),
    (-1, 0),
    (0, -1),
    (1, 1),
    (-1, 1),
    (-1, -1),
    (1, -1),
];

thread_local! {
    static SCRATCH: std::cell::RefCell<Scratch<Reverse<u128>>> = std::cell::RefCell::new(Scratch::default());
}

/// Runs A* or Theta* from `ends.start` to `ends.goal`.
pub(crate) fn grid_search(map: &GridMap, ends: &Endpoints, mode: Mode) -> Found {
    if mode == Mode::AStar && ends.d == 0.0 {
        return with_scratch(&SCRATCH, |sc| astar_fast(map, ends, sc));
    }
    grid_search_general(map, ends, mode)
}

/// A min-heap key: `f` first (non-negative `f64`s order like their bits), then the larger `g`
/// (its top 32 bits), then the node.
#[inline(always)]
fn key(f: f64, g: f64, node: u32) -> Reverse<u128> {
    let gk = !(g.to_bits() >> 32) & 0xFFFF_FFFF;
    Reverse(((f.to_bits() as u128) << 64) | ((gk as u128) << 32) | node as u128)
}

/// 8-connected A* without clearance, on reused generation-stamped buffers indexed by the
/// padded cell index (the blocked border ring makes every neighbour index valid). Same pops
/// and relaxations as [`grid_search_general`] up to ties in `f` (so the same lengths).
fn astar_fast(map: &GridMap, ends: &Endpoints, sc: &mut Scratch<Reverse<u128>>) -> Found {
    let stride = map.stride();
    let pad = map.padded();
    let n = pad.len();
    let (start, goal) = (n as u32, n as u32 + 1);
    let mut q = sc.query(n + 2);
    let mut goal_link: Vec<(usize, f64)> = ends
        .goal_cells
        .iter()
        .map(|&((i, j), c)| (map.padded_index(i as i64, j as i64), c))
        .collect();
    goal_link.sort_by_key(|a| a.0);
    let goal_cells: Vec<(f64, f64, f64)> = goal_link
        .iter()
        .map(|&(k, c)| ((k % stride) as f64 - 0.5, (k / stride) as f64 - 0.5, c))
        .collect();
    let single = (goal_cells.len() == 1).then(|| goal_cells[0]);
    // octile distance to the goal through its linked cells (same float ops as the general path)
    let h = |px: f64, py: f64| -> f64 {
        let oct = |&(x, y, c): &(f64, f64, f64)| {
            let (dx, dy) = ((x - px).abs(), (y - py).abs());
            let (lo, hi) = if dx < dy { (dx, dy) } else { (dy, dx) };
            hi - lo + SQRT2 * lo + c
        };
        match single {
            Some(gc) => f64::INFINITY.min(oct(&gc)),
            None => goal_cells.iter().map(oct).fold(f64::INFINITY, f64::min),
        }
    };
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
    let mut expansions = 0u64;
    let hs = if goal_cells.is_empty() {
        f64::INFINITY
    } else {
        h(ends.start.0, ends.start.1)
    };
    q.relax(start as usize, 0.0, NONE, |g| key(hs, g, start));
    let s = stride as isize;
    // orthogonal offsets E, N, W, S then diagonals NE, NW, SW, SE (the general order)
    let orth = [1isize, s, -1, -s];
    let mut result = None;
    // Relaxes v with tentative cost `best` from u; `hv` computes h(v) lazily.
    macro_rules! relax {
        ($v:expr, $best:expr, $u:expr, $hv:expr) => {{
            let v = $v as usize;
            q.relax(v, $best, $u, |g| key(g + $hv, g, v as u32));
        }};
    }
    while let Some((u, su)) = q.pop(|e| e.0 as u32) {
        expansions += 1;
        if u == goal {
            let mut pts = Vec::new();
            let mut k = goal;
            while k != NONE {
                pts.push(point(k));
                k = q.nodes[k as usize].parent;
            }
            pts.reverse();
            result = Some(pts);
            break;
        }
        let gu = su.g;
        if u == start {
            for &((i, j), c) in &ends.start_cells {
                let v = map.padded_index(i as i64, j as i64);
                let (px, py) = ((v % stride) as f64 - 0.5, (v / stride) as f64 - 0.5);
                relax!(v, gu + c, u, h(px, py));
            }
            continue;
        }
        let k = u as usize;
        let link = match goal_link.len() {
            0 => None,
            1 => (goal_link[0].0 == k).then_some(goal_link[0].1),
            _ => goal_link
                .binary_search_by_key(&k, |a| a.0)
                .ok()
                .map(|p| goal_link[p].1),
        };
        if let Some(c) = link {
            relax!(goal, gu + c, u, 0.0);
        }
        let (ux, uy) = ((k % stride) as f64 - 0.5, (k / stride) as f64 - 0.5);
        let mut free = [false; 4];
        for (dir, &o) in orth.iter().enumerate() {
            let v = (k as isize + o) as usize;
            free[dir] = !pad[v];
        }
        const ODX: [f64; 4] = [1.0, 0.0, -1.0, 0.0];
        const ODY: [f64; 4] = [0.0, 1.0, 0.0, -1.0];
        for dir in 0..4 {
            if free[dir] {
                let v = (k as isize + orth[dir]) as usize;
                relax!(v, gu + 1.0, u, h(ux + ODX[dir], uy + ODY[dir]));
            }
        }
        // diagonal (ox, oy) needs both orthogonal neighbours (ox, 0) and (0, oy) free
        const DIAG: [(usize, usize, f64, f64); 4] = [
            (0, 1, 1.0, 1.0),
            (2, 1, -1.0, 1.0),
            (2, 3, -1.0, -1.0),
            (0, 3, 1.0, -1.0),
        ];
        for &(a, b, dx, dy) in &DIAG {
            if free[a] && free[b] {
                let v = (k as isize + orth[a] + orth[b]) as usize;
                if !pad[v] {
                    relax!(v, gu + SQRT2, u, h(ux + dx, uy + dy));
                }
            }
        }
    }
    Found {
        points: result,
        expansions,
        evaluations: 0,
    }
}

/// Runs A* or Theta* from `ends.start` to `ends.goal` (fresh buffers, any clearance).
fn grid_search_general(map: &GridMap, ends: &Endpoints, mode: Mode) -> Found {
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
    let offs = OFFSETS8;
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
