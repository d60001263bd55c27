//! The planning lattice of prioritized planning: a square grid of points over the map, the
//! points and 8-connected moves a disc robot may use (its centre keeps a clearance from every
//! blocked cell and the border), and the static shortest distance to a goal (the search's
//! heuristic).
//!
//! **Step** (chosen, `docs/paper-notes.md`, "Prioritized planning"): near a target `t` (0.15 m):
//! on a map coarser than `t` the cell is divided into `k` parts, `k` the largest odd number
//! ≤ `res / t` (odd, so that every cell centre is a lattice point: a one-cell corridor of a
//! Moving AI map stays passable); on a finer map `m = ⌊t / res⌋` cells make one step (a
//! lattice point is the centre of an `m × m` block).

use crate::grid::GridMap;
use crate::local::context::dist;
use std::cmp::Ordering;
use std::collections::{BTreeMap, BinaryHeap};
use std::sync::{Arc, Mutex};

/// Most heuristic tables a lattice keeps ([`Lattice::distances_cached`]); past it the cache
/// starts afresh.
const MAX_CACHED_TABLES: usize = 64;

/// The heuristic tables of a lattice by their sources (point, initial distance's bits).
type Tables = BTreeMap<Vec<(usize, u64)>, Arc<Vec<f64>>>;

/// The lattice of one map for one clearance.
#[derive(Debug)]
pub struct Lattice {
    /// Step between neighbouring points, m.
    pub step_m: f64,
    /// Points per row.
    pub nx: usize,
    /// Rows.
    pub ny: usize,
    /// Offset of point `(0, 0)` from the map's lower-left corner, m (half a step).
    offset_m: f64,
    /// Whether each point keeps the clearance.
    free: Vec<bool>,
    /// Per point, a bit per move direction (see [`DIRS`]): the move keeps the clearance.
    moves: Vec<u8>,
    /// [`Lattice::distances_from`]'s tables already computed (a re-planning asks for the same
    /// goals again).
    tables: Mutex<Tables>,
}

impl Clone for Lattice {
    fn clone(&self) -> Self {
        Lattice {
            step_m: self.step_m,
            nx: self.nx,
            ny: self.ny,
            offset_m: self.offset_m,
            free: self.free.clone(),
            moves: self.moves.clone(),
            tables: Mutex::new(self.tables.lock().map(|t| t.clone()).unwrap_or_default()),
        }
    }
}

/// The 8 move directions `(di, dj)`, counter-clockwise from east (the grid planners' own).
pub const DIRS: [(i64, i64); 8] = crate::global::meta::cells::DIRS;

/// The lattice step on a map of resolution `res_m` for the target step `target_m` (see the
/// module docs).
///
/// ```
/// use manoa_core::fleet::lattice::step_for;
/// assert!((step_for(1.0, 0.15) - 0.2).abs() < 1e-12); // 5 parts
/// assert!((step_for(0.5, 0.15) - 0.5 / 3.0).abs() < 1e-12);
/// assert!((step_for(0.1, 0.15) - 0.1).abs() < 1e-12);
/// assert!((step_for(0.05, 0.15) - 0.15).abs() < 1e-12); // 3 cells
/// ```
pub fn step_for(res_m: f64, target_m: f64) -> f64 {
    if res_m >= target_m {
        let mut k = (res_m / target_m + 1e-9).floor() as usize;
        if k.is_multiple_of(2) {
            k -= 1;
        }
        res_m / k.max(1) as f64
    } else {
        res_m * ((target_m / res_m + 1e-9).floor()).max(1.0)
    }
}

/// Tolerance of the clearance test, m (a point exactly at the clearance is free).
const EPS_M: f64 = 1e-9;

impl Lattice {
    /// The lattice of `map` with the step [`step_for`]`(res, target_m)` for a robot whose
    /// centre keeps `clearance_m` from every blocked cell and the border.
    pub fn new(map: &GridMap, target_m: f64, clearance_m: f64) -> Self {
        let step = step_for(map.resolution_m(), target_m);
        let (w, h) = map.size_m();
        let nx = ((w / step) + 1e-9).floor() as usize;
        let ny = ((h / step) + 1e-9).floor() as usize;
        let offset = step / 2.0;
        let mut free = vec![false; nx * ny];
        for j in 0..ny {
            for i in 0..nx {
                let (x, y) = (offset + i as f64 * step, offset + j as f64 * step);
                free[j * nx + i] = map.clearance_capped_m(x, y, clearance_m) + EPS_M >= clearance_m;
            }
        }
        let mut lat = Lattice {
            step_m: step,
            nx,
            ny,
            offset_m: offset,
            free,
            moves: vec![0; nx * ny],
            tables: Mutex::new(BTreeMap::new()),
        };
        // a move keeps the clearance if its end points do and the points between them, every
        // quarter of a cell or less, do too (the clearance capped at the one needed: the same
        // test, scanning only the cells within it)
        let samples =
            ((step * std::f64::consts::SQRT_2 / (map.resolution_m() / 4.0)).ceil() as usize).max(2);
        for id in 0..nx * ny {
            if !lat.free[id] {
                continue;
            }
            let a = lat.point(id);
            let mut bits = 0u8;
            for (d, _) in DIRS.iter().enumerate() {
                let Some(n) = lat.neighbour(id, d) else {
                    continue;
                };
                if !lat.free[n] {
                    continue;
                }
                let b = lat.point(n);
                let ok = (1..samples).all(|s| {
                    let f = s as f64 / samples as f64;
                    let (x, y) = (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]));
                    map.clearance_capped_m(x, y, clearance_m) + EPS_M >= clearance_m
                });
                if ok {
                    bits |= 1 << d;
                }
            }
            lat.moves[id] = bits;
        }
        lat
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.nx * self.ny
    }

    /// Whether the lattice has no point.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The world position of point `id`, m.
    pub fn point(&self, id: usize) -> [f64; 2] {
        let (i, j) = (id % self.nx, id / self.nx);
        [
            self.offset_m + i as f64 * self.step_m,
            self.offset_m + j as f64 * self.step_m,
        ]
    }

    /// Whether point `id` keeps the clearance.
    pub fn is_free(&self, id: usize) -> bool {
        self.free[id]
    }

    /// The neighbour of `id` in direction `d` (an index of [`DIRS`]), if inside the lattice.
    pub fn neighbour(&self, id: usize, d: usize) -> Option<usize> {
        let (i, j) = ((id % self.nx) as i64, (id / self.nx) as i64);
        let (di, dj) = DIRS[d];
        let (a, b) = (i + di, j + dj);
        (a >= 0 && b >= 0 && (a as usize) < self.nx && (b as usize) < self.ny)
            .then(|| b as usize * self.nx + a as usize)
    }

    /// The free moves from `id`: neighbour and length, m.
    pub fn moves_from(&self, id: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let bits = self.moves[id];
        (0..8).filter(move |d| bits & (1 << d) != 0).map(move |d| {
            let n = self.neighbour(id, d).expect("a free move stays inside");
            let l = if d % 2 == 0 {
                self.step_m
            } else {
                self.step_m * std::f64::consts::SQRT_2
            };
            (n, l)
        })
    }

    /// The free points within `radius_m` of `p` that the straight segment from `p` reaches
    /// keeping `clearance_m` (checked on `map` every quarter cell), nearest first.
    pub fn attach(
        &self,
        map: &GridMap,
        p: [f64; 2],
        radius_m: f64,
        clearance_m: f64,
    ) -> Vec<(usize, f64)> {
        let r = (radius_m / self.step_m).ceil() as i64 + 1;
        let ci = ((p[0] - self.offset_m) / self.step_m).round() as i64;
        let cj = ((p[1] - self.offset_m) / self.step_m).round() as i64;
        let mut out = Vec::new();
        for j in (cj - r).max(0)..=(cj + r).min(self.ny as i64 - 1) {
            for i in (ci - r).max(0)..=(ci + r).min(self.nx as i64 - 1) {
                let id = j as usize * self.nx + i as usize;
                let q = self.point(id);
                let d = dist(p, q);
                if d <= radius_m && self.free[id] && segment_clear(map, p, q, clearance_m) {
                    out.push((id, d));
                }
            }
        }
        out.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
        out
    }

    /// [`Lattice::distances_from`], computed once per set of sources and kept (the same
    /// table).
    pub fn distances_cached(&self, sources: &[(usize, f64)]) -> Arc<Vec<f64>> {
        let key: Vec<(usize, u64)> = sources.iter().map(|&(s, d)| (s, d.to_bits())).collect();
        if let Some(t) = self.tables.lock().ok().and_then(|t| t.get(&key).cloned()) {
            return t;
        }
        let table = Arc::new(self.distances_from(sources));
        if let Ok(mut t) = self.tables.lock() {
            if t.len() >= MAX_CACHED_TABLES {
                t.clear();
            }
            t.insert(key, table.clone());
        }
        table
    }

    /// The shortest lattice distance from every point to the nearest of `sources` (point,
    /// initial distance), m (`∞` where unreachable): Dijkstra over the free moves (they are
    /// symmetric).
    pub fn distances_from(&self, sources: &[(usize, f64)]) -> Vec<f64> {
        let mut d = vec![f64::INFINITY; self.len()];
        let mut heap = BinaryHeap::new();
        for &(s, d0) in sources {
            if d0 < d[s] {
                d[s] = d0;
                heap.push(Entry(d0, s));
            }
        }
        while let Some(Entry(ds, u)) = heap.pop() {
            if ds > d[u] {
                continue;
            }
            for (v, l) in self.moves_from(u) {
                let nd = ds + l;
                if nd < d[v] {
                    d[v] = nd;
                    heap.push(Entry(nd, v));
                }
            }
        }
        d
    }
}

/// Whether the segment `a → b` keeps `clearance_m` on `map` (checked every quarter cell).
pub fn segment_clear(map: &GridMap, a: [f64; 2], b: [f64; 2], clearance_m: f64) -> bool {
    let n = ((dist(a, b) / (map.resolution_m() / 4.0)).ceil() as usize).max(1);
    (0..=n).all(|s| {
        let f = s as f64 / n as f64;
        let (x, y) = (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]));
        map.clearance_capped_m(x, y, clearance_m) + EPS_M >= clearance_m
    })
}

/// A min-heap entry (distance, point).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Entry(f64, usize);

impl Eq for Entry {}

impl Ord for Entry {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_one_cell_corridor_stays_passable_and_walls_are_kept_clear() {
        // 1 m cells, a corridor one cell wide along row 1
        let map = GridMap::from_ascii(&["#####", ".....", "#####"]).unwrap();
        let lat = Lattice::new(&map, 0.15, 0.4);
        assert!((lat.step_m - 0.2).abs() < 1e-12);
        // the corridor's centre line y = 1.5 is free, 0.3 m off it is not
        let on = lat.attach(&map, [2.5, 1.5], 0.01, 0.4);
        assert_eq!(on.len(), 1);
        let id = on[0].0;
        assert!(lat.is_free(id));
        assert!(!lat.is_free(id + lat.nx));
        let d = lat.distances_from(&[(id, 0.0)]);
        let end = lat.attach(&map, [0.5, 1.5], 0.01, 0.4)[0].0;
        assert!((d[end] - 2.0).abs() < 1e-9, "{}", d[end]);
    }
}
