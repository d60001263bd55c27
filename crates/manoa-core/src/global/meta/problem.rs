//! The path problem every metaheuristic planner optimizes (the same for all six optimizers):
//! decode = round/repair → join by insertion (A* repair) → erase loops → simplify (when on) →
//! evaluate a feasibility-first fitness of normalized length, smoothness and node count.

use super::cells::{Cell, CellGraph, centre};
use super::encoding::Encoding;
use super::join::{Orient, join};
use crate::geom::Point;
use crate::global::simplify_grid;
use crate::grid::GridMap;
use manoa_optim::{Bounds, Evaluation, Problem};
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

/// The weights of the fitness (paper: "three normalized criteria", no weights given; ours).
///
/// `f = w_length · L / L₀ + w_smooth · Θ / π + w_nodes · (N − 2)` where `L` is the path length
/// and `L₀` the straight start–goal distance (grid units; 1 if they coincide), `Θ` the total
/// absolute heading change (rad, so `Θ / π` counts half-turns) and `N` the number of path
/// nodes. Length dominates: with the defaults one extra bend of 90° costs as much as 0.5 % of
/// `L₀`, one extra node 0.5 %.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitnessWeights {
    /// Weight of the normalized length `L / L₀` (default 1).
    pub length: f64,
    /// Weight of the turning `Θ / π` (default 0.01).
    pub smooth: f64,
    /// Weight of the interior node count `N − 2` (default 0.005).
    pub nodes: f64,
}

impl Default for FitnessWeights {
    fn default() -> Self {
        FitnessWeights {
            length: 1.0,
            smooth: 0.01,
            nodes: 0.005,
        }
    }
}

/// A decoded individual.
#[derive(Debug, Clone, PartialEq)]
pub struct Decoded {
    /// The must-pass cells after repair, one per lane.
    pub must_pass: Vec<Cell>,
    /// The joined, loop-erased cell path from the start cell to the goal cell.
    pub cells: Vec<Cell>,
    /// The polyline in grid units, start point to goal point (simplified when that strategy
    /// is on).
    pub points: Vec<Point>,
    /// Consecutive pairs that could not be joined (0 on every solvable query).
    pub unjoined: usize,
}

/// The path problem on one query.
///
/// Decision variable `k` is a real secondary coordinate of lane `k` (see [`Encoding`]) in
/// `[0, lane_len)`. Decoding is pure: joins use the deterministic insertion of
/// [`super::insertion`] (vertical trials first) and, when insertion fails, an A* between the
/// two cells over the whole map; joins are cached (a pure function of the pair).
///
/// Feasibility first: the violation is the number of pairs that could not be joined (joined
/// by a straight segment for the cost). With must-pass cells repaired into the start's
/// component this is 0 whenever the goal is reachable, so every decoded path is continuous
/// and valid with the request's clearance.
pub struct PathProblem<'m> {
    map: &'m GridMap,
    graph: CellGraph,
    enc: Encoding,
    bounds: Bounds,
    start: Point,
    goal: Point,
    d: f64,
    l0: f64,
    /// Whether the simplified-path-node strategy is applied in decoding.
    pub simplify: bool,
    /// The fitness weights.
    pub weights: FitnessWeights,
    cache: JoinCache,
    joins: AtomicU64,
    astar_joins: AtomicU64,
    /// Size of the archive of the best distinct decoded paths (0 = no archive).
    archive_size: usize,
    archive: Mutex<Vec<(f64, Vec<Point>)>>,
    /// The first `initial_evals` evaluations (the initial population) also fill `initial`.
    initial_evals: u64,
    evals: AtomicU64,
    initial: Mutex<Vec<(f64, Vec<Point>)>>,
}

/// The join cache: packed `(from id, to id)` → the join's cells (a pure function of the pair,
/// so caching never changes a result; never iterated).
type JoinCache = Mutex<BTreeMap<u64, Option<Arc<[Cell]>>>>;

impl<'m> PathProblem<'m> {
    /// The problem of going from `start` (in `start_cell`) to `goal` (in `goal_cell`), points
    /// in grid units, clearance `d` in grid units. `None` when the goal cell is not reachable
    /// from the start cell.
    pub fn new(
        map: &'m GridMap,
        start: Point,
        goal: Point,
        start_cell: Cell,
        goal_cell: Cell,
        d: f64,
        simplify: bool,
    ) -> Option<PathProblem<'m>> {
        let graph = CellGraph::new(map, d, start_cell);
        Self::with_graph(map, graph, start, goal, start_cell, goal_cell, d, simplify)
    }

    #[allow(clippy::too_many_arguments)]
    pub(crate) fn with_graph(
        map: &'m GridMap,
        graph: CellGraph,
        start: Point,
        goal: Point,
        start_cell: Cell,
        goal_cell: Cell,
        d: f64,
        simplify: bool,
    ) -> Option<PathProblem<'m>> {
        if !graph.reachable(goal_cell) {
            return None;
        }
        let enc = Encoding::new(&graph, start_cell, goal_cell);
        if !enc.complete() {
            return None;
        }
        let bounds = Bounds::uniform(enc.dim(), 0.0, enc.lane_len as f64 - 1e-9).ok()?;
        let l0 = (goal.0 - start.0).hypot(goal.1 - start.1);
        Some(PathProblem {
            map,
            graph,
            enc,
            bounds,
            start,
            goal,
            d,
            l0: if l0 > 1e-9 { l0 } else { 1.0 },
            simplify,
            weights: FitnessWeights::default(),
            cache: Mutex::new(BTreeMap::new()),
            joins: AtomicU64::new(0),
            astar_joins: AtomicU64::new(0),
            archive_size: 0,
            archive: Mutex::new(Vec::new()),
            initial_evals: 0,
            evals: AtomicU64::new(0),
            initial: Mutex::new(Vec::new()),
        })
    }

    /// The map.
    pub fn map(&self) -> &GridMap {
        self.map
    }

    pub(crate) fn graph(&self) -> &CellGraph {
        &self.graph
    }

    /// The encoding (lanes and repair).
    pub fn encoding(&self) -> &Encoding {
        &self.enc
    }

    /// Work spent by decoding so far: `(joins computed, of which by A*)`; cached joins are
    /// counted once.
    pub fn join_work(&self) -> (u64, u64) {
        (
            self.joins.load(Ordering::Relaxed),
            self.astar_joins.load(Ordering::Relaxed),
        )
    }

    /// Keeps the `k` best distinct feasible decoded paths met during the run (by fitness, ties
    /// to the lexicographically smaller polyline, so the archive does not depend on evaluation
    /// order), and separately the `k` best of the first `initial_evals` evaluations (the initial
    /// population); `k = 0` turns the archive off.
    pub fn keep_archive(&mut self, k: usize, initial_evals: u64) {
        self.archive_size = k;
        self.initial_evals = initial_evals;
    }

    /// The archived paths: the best of the initial population, then the best of the whole run
    /// (each best first, duplicates dropped; see [`PathProblem::keep_archive`]).
    pub fn archive(&self) -> Vec<(f64, Vec<Point>)> {
        let mut out = self.initial.lock().map(|a| a.clone()).unwrap_or_default();
        for c in self.archive.lock().map(|a| a.clone()).unwrap_or_default() {
            if !out.iter().any(|x| x.1 == c.1) {
                out.push(c);
            }
        }
        out
    }

    fn remember(&self, fitness: f64, pts: &[Point]) {
        if self.evals.fetch_add(1, Ordering::Relaxed) < self.initial_evals {
            Self::insert(&self.initial, self.archive_size, fitness, pts);
        }
        Self::insert(&self.archive, self.archive_size, fitness, pts);
    }

    fn insert(archive: &Mutex<Vec<(f64, Vec<Point>)>>, k: usize, fitness: f64, pts: &[Point]) {
        let Ok(mut a) = archive.lock() else {
            return;
        };
        let worse = |x: &(f64, Vec<Point>)| {
            x.0.total_cmp(&fitness)
                .then_with(|| cmp_points(&x.1, pts))
                .is_gt()
        };
        if a.len() >= k && !a.last().is_some_and(worse) {
            return;
        }
        if a.iter().any(|x| x.1 == pts) {
            return;
        }
        let at = a.iter().position(worse).unwrap_or(a.len());
        a.insert(at, (fitness, pts.to_vec()));
        a.truncate(k);
    }

    /// Clearance in grid units.
    pub fn clearance(&self) -> f64 {
        self.d
    }

    /// Whether `cells` is a continuous path of legal steps between admissible cells.
    pub fn continuous(&self, cells: &[Cell]) -> bool {
        self.graph.continuous(cells)
    }

    /// The join of `a → b`: insertion, else A*; the cells after `a` up to `b`.
    fn join_cached(&self, a: Cell, b: Cell) -> Option<Arc<[Cell]>> {
        let key = ((self.graph.id(a) as u64) << 32) | self.graph.id(b) as u64;
        if let Ok(c) = self.cache.lock()
            && let Some(v) = c.get(&key)
        {
            return v.clone();
        }
        let mut out = Vec::new();
        self.joins.fetch_add(1, Ordering::Relaxed);
        let r: Option<Arc<[Cell]>> =
            if join(self.map, &self.graph, a, b, &mut Orient::Fixed, &mut out) {
                Some(out.into())
            } else {
                self.astar_joins.fetch_add(1, Ordering::Relaxed);
                self.graph.astar(a, b).map(|v| v[1..].into())
            };
        if let Ok(mut c) = self.cache.lock() {
            if c.len() > 200_000 {
                c.clear();
            }
            c.insert(key, r.clone());
        }
        r
    }

    /// Decodes `x` (pure).
    pub fn decode(&self, x: &[f64]) -> Decoded {
        let must_pass = self.enc.must_pass(x);
        let mut cells = vec![self.enc.start];
        let mut unjoined = 0;
        let mut prev = self.enc.start;
        for &c in must_pass.iter().chain(std::iter::once(&self.enc.goal)) {
            match self.join_cached(prev, c) {
                Some(v) => cells.extend(v.iter().copied()),
                None => {
                    unjoined += 1;
                    cells.push(c);
                }
            }
            prev = c;
        }
        let cells = erase_loops(&self.graph, cells);
        let mut points = Vec::with_capacity(cells.len() + 2);
        points.push(self.start);
        points.extend(cells.iter().map(|&c| centre(c)));
        points.push(self.goal);
        points.dedup();
        if self.simplify {
            points = simplify_grid(self.map, &points, self.d);
        }
        Decoded {
            must_pass,
            cells,
            points,
            unjoined,
        }
    }

    /// The fitness of a polyline (grid units), see [`FitnessWeights`].
    pub fn fitness(&self, pts: &[Point]) -> f64 {
        let w = &self.weights;
        let mut len = 0.0;
        let mut turn = 0.0;
        let mut last: Option<f64> = None;
        for s in pts.windows(2) {
            let (dx, dy) = (s[1].0 - s[0].0, s[1].1 - s[0].1);
            let l = dx.hypot(dy);
            if l == 0.0 {
                continue;
            }
            len += l;
            let h = dy.atan2(dx);
            if let Some(p) = last {
                let mut dh = (h - p).abs();
                if dh > std::f64::consts::PI {
                    dh = 2.0 * std::f64::consts::PI - dh;
                }
                turn += dh;
            }
            last = Some(h);
        }
        w.length * len / self.l0
            + w.smooth * turn / std::f64::consts::PI
            + w.nodes * pts.len().saturating_sub(2) as f64
    }
}

/// Lexicographic order of two polylines (coordinates by `total_cmp`, then length).
fn cmp_points(a: &[Point], b: &[Point]) -> std::cmp::Ordering {
    for (p, q) in a.iter().zip(b) {
        let o = p.0.total_cmp(&q.0).then_with(|| p.1.total_cmp(&q.1));
        if o.is_ne() {
            return o;
        }
    }
    a.len().cmp(&b.len())
}

/// Removes loops from a cell path: when a cell repeats, the part between its two visits goes.
fn erase_loops(g: &CellGraph, cells: Vec<Cell>) -> Vec<Cell> {
    const NONE: u32 = u32::MAX;
    let mut pos = vec![NONE; (g.w * g.h) as usize];
    let mut out: Vec<Cell> = Vec::with_capacity(cells.len());
    for c in cells {
        let id = g.id(c);
        let p = pos[id];
        if p != NONE {
            for r in out.drain(p as usize + 1..) {
                pos[g.id(r)] = NONE;
            }
            continue;
        }
        pos[id] = out.len() as u32;
        out.push(c);
    }
    out
}

impl Problem for PathProblem<'_> {
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn evaluate(&self, x: &[f64]) -> Evaluation {
        let d = self.decode(x);
        let cost = self.fitness(&d.points);
        if self.archive_size > 0 && d.unjoined == 0 {
            self.remember(cost, &d.points);
        }
        Evaluation {
            cost,
            violation: d.unjoined as f64,
        }
    }
}
