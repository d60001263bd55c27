//! The 8-connected cell graph the path encoding lives on: admissible cells (free, centre
//! keeping the clearance), legal steps (Moving AI rule: a diagonal step needs both orthogonal
//! neighbours free; with a clearance every step keeps it), the component reachable from the
//! start cell, and a deterministic A* between two cells (the join's repair).

use crate::geom::{self, Point};
use crate::grid::GridMap;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// A cell `(i, j)`: column `i`, row `j` counted from the bottom (the crate's convention).
pub type Cell = (i64, i64);

/// The eight neighbour offsets, counter-clockwise from east.
pub(crate) const DIRS: [(i64, i64); 8] = [
    (1, 0),
    (1, 1),
    (0, 1),
    (-1, 1),
    (-1, 0),
    (-1, -1),
    (0, -1),
    (1, -1),
];

/// Chebyshev distance between two cells.
#[inline]
pub(crate) fn cheb(a: Cell, b: Cell) -> i64 {
    (a.0 - b.0).abs().max((a.1 - b.1).abs())
}

/// Manhattan distance between two cells.
#[inline]
pub(crate) fn manh(a: Cell, b: Cell) -> i64 {
    (a.0 - b.0).abs() + (a.1 - b.1).abs()
}

/// The centre of cell `c` in grid units.
#[inline]
pub(crate) fn centre(c: Cell) -> Point {
    (c.0 as f64 + 0.5, c.1 as f64 + 0.5)
}

/// Admissible cells, legal steps and the start's component, precomputed once per plan.
#[derive(Debug, Clone)]
pub(crate) struct CellGraph {
    pub w: i64,
    pub h: i64,
    ok: Vec<bool>,
    steps: Vec<u8>,
    comp: Vec<bool>,
}

impl CellGraph {
    /// The graph of `map` with clearance `d` (grid units); the component is that of `start`.
    pub fn new(map: &GridMap, d: f64, start: Cell) -> CellGraph {
        let (w, h) = (map.width() as i64, map.height() as i64);
        let n = (w * h) as usize;
        let mut ok = vec![false; n];
        for j in 0..h {
            for i in 0..w {
                ok[(j * w + i) as usize] = !map.is_blocked(i, j)
                    && (d == 0.0 || geom::point_clear(map, centre((i, j)), d));
            }
        }
        let mut steps = vec![0u8; n];
        for j in 0..h {
            for i in 0..w {
                if !ok[(j * w + i) as usize] {
                    continue;
                }
                let mut mask = 0u8;
                for (k, &(di, dj)) in DIRS.iter().enumerate() {
                    let (ni, nj) = (i + di, j + dj);
                    if ni < 0 || nj < 0 || ni >= w || nj >= h || !ok[(nj * w + ni) as usize] {
                        continue;
                    }
                    if di != 0
                        && dj != 0
                        && (map.is_blocked(i + di, j) || map.is_blocked(i, j + dj))
                    {
                        continue;
                    }
                    if d > 0.0 && !geom::segment_clear(map, centre((i, j)), centre((ni, nj)), d) {
                        continue;
                    }
                    mask |= 1 << k;
                }
                steps[(j * w + i) as usize] = mask;
            }
        }
        let mut g = CellGraph {
            w,
            h,
            ok,
            steps,
            comp: vec![false; n],
        };
        if g.admissible(start) {
            let mut stack = vec![start];
            let s = g.id(start);
            g.comp[s] = true;
            while let Some(c) = stack.pop() {
                let m = g.steps[g.id(c)];
                for (k, &(di, dj)) in DIRS.iter().enumerate() {
                    if m & (1 << k) == 0 {
                        continue;
                    }
                    let nb = (c.0 + di, c.1 + dj);
                    let id = g.id(nb);
                    if !g.comp[id] {
                        g.comp[id] = true;
                        stack.push(nb);
                    }
                }
            }
        }
        g
    }

    /// Dense index of an in-map cell.
    #[inline]
    pub fn id(&self, c: Cell) -> usize {
        (c.1 * self.w + c.0) as usize
    }

    /// The cell of a dense index.
    #[inline]
    pub fn cell(&self, id: usize) -> Cell {
        (id as i64 % self.w, id as i64 / self.w)
    }

    /// Whether `c` lies in the map.
    #[inline]
    pub fn inside(&self, c: Cell) -> bool {
        c.0 >= 0 && c.1 >= 0 && c.0 < self.w && c.1 < self.h
    }

    /// Whether `c` is in the map, free and its centre keeps the clearance.
    #[inline]
    pub fn admissible(&self, c: Cell) -> bool {
        self.inside(c) && self.ok[self.id(c)]
    }

    /// Whether `c` is admissible and reachable from the start cell.
    #[inline]
    pub fn reachable(&self, c: Cell) -> bool {
        self.inside(c) && self.comp[self.id(c)]
    }

    /// Whether the step `a → b` between 8-neighbours is legal.
    #[inline]
    pub fn step_ok(&self, a: Cell, b: Cell) -> bool {
        if !self.inside(a) || !self.inside(b) || cheb(a, b) != 1 {
            return false;
        }
        let k = DIRS
            .iter()
            .position(|&d| d == (b.0 - a.0, b.1 - a.1))
            .unwrap_or(0);
        self.steps[self.id(a)] & (1 << k) != 0
    }

    /// Whether every consecutive pair of `cells` is a legal step (a continuous cell path).
    pub fn continuous(&self, cells: &[Cell]) -> bool {
        cells.iter().all(|&c| self.admissible(c))
            && cells.windows(2).all(|p| self.step_ok(p[0], p[1]))
    }

    /// Deterministic 8-connected A* from `a` to `b` (octile costs and heuristic, ties to the
    /// smaller cell index); the cells from `a` to `b` inclusive, or `None`.
    pub fn astar(&self, a: Cell, b: Cell) -> Option<Vec<Cell>> {
        if !self.admissible(a) || !self.admissible(b) {
            return None;
        }
        let octile = |c: Cell| {
            let (dx, dy) = ((c.0 - b.0).abs() as f64, (c.1 - b.1).abs() as f64);
            dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy)
        };
        let n = (self.w * self.h) as usize;
        SCRATCH.with(|cell| {
            let mut sc = cell.borrow_mut();
            let sc = &mut *sc;
            if sc.g.len() < n {
                sc.g.resize(n, 0.0);
                sc.parent.resize(n, 0);
                sc.stamp.resize(n, 0);
            }
            sc.generation = sc.generation.wrapping_add(2);
            if sc.generation < 2 {
                sc.stamp.iter_mut().for_each(|s| *s = 0);
                sc.generation = 2;
            }
            let (open, closed) = (sc.generation, sc.generation + 1);
            let (sa, sb) = (self.id(a), self.id(b));
            sc.g[sa] = 0.0;
            sc.stamp[sa] = open;
            sc.heap.clear();
            sc.heap.push(It(octile(a), 0.0, sa));
            while let Some(It(_, gc, id)) = sc.heap.pop() {
                if sc.stamp[id] == closed {
                    continue;
                }
                sc.stamp[id] = closed;
                if id == sb {
                    let mut out = vec![b];
                    let mut k = sb;
                    while k != sa {
                        k = sc.parent[k] as usize;
                        out.push(self.cell(k));
                    }
                    out.reverse();
                    return Some(out);
                }
                let c = self.cell(id);
                let m = self.steps[id];
                for (k, &(di, dj)) in DIRS.iter().enumerate() {
                    if m & (1 << k) == 0 {
                        continue;
                    }
                    let nb = (c.0 + di, c.1 + dj);
                    let nid = self.id(nb);
                    if sc.stamp[nid] == closed {
                        continue;
                    }
                    let ng = gc
                        + if di != 0 && dj != 0 {
                            std::f64::consts::SQRT_2
                        } else {
                            1.0
                        };
                    if sc.stamp[nid] != open || ng < sc.g[nid] {
                        sc.stamp[nid] = open;
                        sc.g[nid] = ng;
                        sc.parent[nid] = id as u32;
                        sc.heap.push(It(ng + octile(nb), ng, nid));
                    }
                }
            }
            None
        })
    }
}

/// A heap entry of the join A*: (f, g, cell id); smallest f first, ties to larger g, then
/// the smaller id.
#[derive(PartialEq)]
struct It(f64, f64, usize);
impl Eq for It {}
impl PartialOrd for It {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for It {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0)
            .then(self.1.total_cmp(&o.1))
            .then(o.2.cmp(&self.2))
    }
}

/// Per-thread A* buffers (stamped, so a query does not clear them).
#[derive(Default)]
struct Scratch {
    g: Vec<f64>,
    parent: Vec<u32>,
    stamp: Vec<u32>,
    generation: u32,
    heap: BinaryHeap<It>,
}

thread_local! {
    static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::new(Scratch::default());
}
