//! A small cache of a map's inflated copies ([`super::GridMap::inflated`]): the configuration
//! space of a disc robot, which the cell-centre planners search when a clearance is asked for.

use super::GridMap;
use std::sync::{Arc, Mutex, OnceLock};

/// The connected components of `map`'s free cells (4-connected), per cell row-major from the
/// bottom ([`NOT_FREE`] for a blocked cell): the free runs of each row, joined to the runs of
/// the row below that share a column (union–find over runs), then each run's cells filled with
/// its root's label. Linear in the cells, with one look-up per cell.
pub(crate) fn label_components(map: &GridMap) -> Vec<u32> {
    let (w, h) = (map.width(), map.height());
    let pad = map.padded();
    let stride = map.stride();
    // every run as (row, first column, one past the last), and its parent
    let mut runs: Vec<(u32, u32, u32)> = Vec::new();
    let mut parent: Vec<u32> = Vec::new();
    fn root(parent: &mut [u32], mut a: u32) -> u32 {
        while parent[a as usize] != a {
            let up = parent[parent[a as usize] as usize];
            parent[a as usize] = up;
            a = up;
        }
        a
    }
    let mut below = 0..0; // the previous row's runs
    for j in 0..h {
        let row = &pad[(j + 1) * stride + 1..(j + 1) * stride + 1 + w];
        let first = runs.len();
        let mut i = 0;
        while i < w {
            if row[i] {
                i += 1;
                continue;
            }
            let i0 = i;
            while i < w && !row[i] {
                i += 1;
            }
            parent.push(runs.len() as u32);
            runs.push((j as u32, i0 as u32, i as u32));
        }
        // join the runs sharing a column with the row below (a merge walk of both lists)
        let (mut a, mut b) = (below.start, first);
        while a < below.end && b < runs.len() {
            let (ra, rb) = (runs[a], runs[b]);
            if ra.1.max(rb.1) < ra.2.min(rb.2) {
                let (x, y) = (root(&mut parent, a as u32), root(&mut parent, b as u32));
                if x != y {
                    parent[x.max(y) as usize] = x.min(y);
                }
            }
            if ra.2 < rb.2 { a += 1 } else { b += 1 }
        }
        below = first..runs.len();
    }
    let mut label = vec![NOT_FREE; w * h];
    let mut compact = vec![NOT_FREE; runs.len()];
    let mut next = 0u32;
    for (k, &(j, i0, i1)) in runs.iter().enumerate() {
        let r = root(&mut parent, k as u32) as usize;
        if compact[r] == NOT_FREE {
            compact[r] = next;
            next += 1;
        }
        let at = j as usize * w;
        label[at + i0 as usize..at + i1 as usize].fill(compact[r]);
    }
    label
}

/// Labels over the cells of `map` that join at least what the exact steps at clearance `d`
/// (grid units) can join: the side-connected components of the cells whose centre may keep
/// `d` — a free cell whose distance to the nearest blocked centre, less ½, is at least
/// `d − 1e-9` (a centre's distance to a blocked square is at most that), a superset of the
/// centres that keep `d` to the last bit — joined across each diagonal step between two such
/// cells whose cells beside it are both free on the map but neither such a cell (the steps'
/// no-corner-cutting rule; the step's own segment test is not made). Every step of the exact
/// search joins two cells of one label: an orthogonal step between clear centres directly, a
/// diagonal one directly or through a cell beside it. [`NOT_FREE`] for the other cells.
pub(crate) fn reach_labels(map: &GridMap, d: f64) -> Vec<u32> {
    let (w, h) = (map.width(), map.height());
    let field = map.distance_field();
    let Ok(loose) = GridMap::from_fn(w, h, 1.0, |i, j| {
        map.is_blocked(i as i64, j as i64) || field.centre_distance(i, j) - 0.5 < d - 1e-9
    }) else {
        // (a map that exists has a size that a copy of it has too)
        return vec![0; w * h];
    };
    let mut label = label_components(&loose);
    let n = label
        .iter()
        .filter(|&&l| l != NOT_FREE)
        .max()
        .map_or(0, |&m| m as usize + 1);
    let mut parent: Vec<u32> = (0..n as u32).collect();
    fn root(parent: &mut [u32], mut a: u32) -> u32 {
        while parent[a as usize] != a {
            let up = parent[parent[a as usize] as usize];
            parent[a as usize] = up;
            a = up;
        }
        a
    }
    let mut joined = false;
    for j in 0..h.saturating_sub(1) {
        for i in 0..w.saturating_sub(1) {
            let (a, b) = (label[j * w + i], label[j * w + i + 1]);
            let (c, e) = (label[(j + 1) * w + i], label[(j + 1) * w + i + 1]);
            // two diagonal cells of the block, the other two not such cells but free on the map
            let across = |p: u32, q: u32, x: (usize, usize), y: (usize, usize)| {
                p != NOT_FREE
                    && q != NOT_FREE
                    && !map.is_blocked(x.0 as i64, x.1 as i64)
                    && !map.is_blocked(y.0 as i64, y.1 as i64)
            };
            let mut link = |p: u32, q: u32| {
                let (x, y) = (root(&mut parent, p), root(&mut parent, q));
                if x != y {
                    parent[x.max(y) as usize] = x.min(y);
                    joined = true;
                }
            };
            if b == NOT_FREE && c == NOT_FREE {
                if across(a, e, (i + 1, j), (i, j + 1)) {
                    link(a, e);
                }
            } else if a == NOT_FREE && e == NOT_FREE && across(b, c, (i, j), (i + 1, j + 1)) {
                link(b, c);
            }
        }
    }
    if joined {
        for l in label.iter_mut().filter(|l| **l != NOT_FREE) {
            *l = root(&mut parent, *l);
        }
    }
    label
}

/// The component label of a blocked cell ([`ClearSpace::components`]).
pub(crate) const NOT_FREE: u32 = u32::MAX;

/// How many radii are kept (the most recently used first).
const KEEP: usize = 2;

/// A map inflated by a radius `d` (grid units): the cells whose centre keeps `d` from every
/// blocked cell and the border are free.
#[derive(Debug)]
pub(crate) struct ClearSpace {
    /// The inflated map (same size, resolution and origin).
    pub(crate) cells: GridMap,
    dual: OnceLock<Option<GridMap>>,
    components: OnceLock<Vec<u32>>,
    reach: OnceLock<Vec<u32>>,
    dead_corners: OnceLock<Vec<bool>>,
    dead_corners_thinner: OnceLock<Vec<bool>>,
}

impl ClearSpace {
    /// Per convex corner of the map's mesh (by id), whether its circle at this clearance can
    /// never carry a path (`global::tangent`), built by `make` on first use and kept here.
    pub(crate) fn dead_corners(&self, make: impl FnOnce() -> Vec<bool>) -> &[bool] {
        self.dead_corners.get_or_init(make)
    }

    /// The same for circles keeping a hair less than this clearance (the lower-bound search of
    /// `global::optimal`), built by `make` on first use and kept here.
    pub(crate) fn dead_corners_thinner(&self, make: impl FnOnce() -> Vec<bool>) -> &[bool] {
        self.dead_corners_thinner.get_or_init(make)
    }

    /// The free cells' connected components, built once on first use: per cell (row-major from
    /// the bottom) a label shared by the cells joined by steps between free cells sharing a side
    /// ([`NOT_FREE`] for a blocked cell). Under the no-corner-cutting rule a diagonal step
    /// needs both cells beside it free, so the 8-connected search reaches exactly the cells of
    /// its start's component.
    pub(crate) fn components(&self) -> &[u32] {
        self.components
            .get_or_init(|| label_components(&self.cells))
    }

    /// Labels that join at least the cells that the exact steps at this space's clearance `d`
    /// (grid units; the search over cell centres whose every step passes the exact segment test,
    /// `global::search`) can join, built once on first use ([`reach_labels`] of `map`, the map
    /// this space inflates). Different labels for a start cell and a goal cell prove that no
    /// such search joins them.
    pub(crate) fn reach(&self, map: &GridMap, d: f64) -> &[u32] {
        self.reach.get_or_init(|| reach_labels(map, d))
    }

    /// The **dual** of the space, built once on first use: a `(width − 1) × (height − 1)` map of
    /// resolution 1 whose vertex `(i, j)` is the centre of cell `(i, j)` (its grid coordinates
    /// are the map's minus ½), and whose cell `(i, j)` is free when the four centres at its
    /// corners are free in the space. Every point of a free dual cell keeps the clearance (the
    /// square spanned by four clear centres does; property-tested), so a path that keeps
    /// clearance 0 on the dual keeps `d` on the map. `None` for a map 1 cell wide or high.
    pub(crate) fn dual(&self) -> Option<&GridMap> {
        self.dual
            .get_or_init(|| {
                let s = &self.cells;
                let (w, h) = (s.width(), s.height());
                if w < 2 || h < 2 {
                    return None;
                }
                GridMap::from_fn(w - 1, h - 1, 1.0, |i, j| {
                    let (i, j) = (i as i64, j as i64);
                    s.is_blocked(i, j)
                        || s.is_blocked(i + 1, j)
                        || s.is_blocked(i, j + 1)
                        || s.is_blocked(i + 1, j + 1)
                })
                .ok()
            })
            .as_ref()
    }
}

/// Inflated copies of one map keyed by the radius in grid units (its bits). Cloning a map
/// starts an empty cache (the copy may be edited).
#[derive(Debug, Default)]
pub(crate) struct InflatedCache(Mutex<Vec<(u64, Arc<ClearSpace>)>>);

impl Clone for InflatedCache {
    fn clone(&self) -> Self {
        InflatedCache::default()
    }
}

impl InflatedCache {
    /// The copy for radius `r` (grid units), built by `make` on a miss.
    pub(crate) fn get_or_build(
        &self,
        r: f64,
        make: impl FnOnce() -> crate::error::Result<GridMap>,
    ) -> crate::error::Result<Arc<ClearSpace>> {
        let key = r.to_bits();
        {
            let mut kept = self.0.lock().unwrap_or_else(|e| e.into_inner());
            if let Some(pos) = kept.iter().position(|e| e.0 == key) {
                let hit = kept.remove(pos);
                let out = hit.1.clone();
                kept.insert(0, hit);
                return Ok(out);
            }
        }
        // built outside the lock: another thread asking for another radius is not held up
        let built = Arc::new(ClearSpace {
            cells: make()?,
            dual: OnceLock::new(),
            components: OnceLock::new(),
            reach: OnceLock::new(),
            dead_corners: OnceLock::new(),
            dead_corners_thinner: OnceLock::new(),
        });
        let mut kept = self.0.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(e) = kept.iter().find(|e| e.0 == key) {
            return Ok(e.1.clone());
        }
        kept.insert(0, (key, built.clone()));
        kept.truncate(KEEP);
        Ok(built)
    }

    /// Forgets every copy (the map's cells changed).
    pub(crate) fn clear(&mut self) {
        self.0.get_mut().unwrap_or_else(|e| e.into_inner()).clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The labels by runs split the free cells as a flood fill over side neighbours does.
    #[test]
    fn components_by_runs_equal_a_flood_fill() {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        for m in 0..40usize {
            let (w, h) = (5 + m % 13, 4 + m % 9);
            let density = [0.2, 0.35, 0.5, 0.6][m % 4];
            let map = GridMap::from_fn(w, h, 1.0, |_, _| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state % 1000) as f64 / 1000.0 < density
            })
            .unwrap();
            let got = label_components(&map);
            // the reference: a flood fill from every unlabelled free cell
            let mut want = vec![NOT_FREE; w * h];
            let mut next = 0;
            for k0 in 0..w * h {
                if want[k0] != NOT_FREE || map.is_blocked((k0 % w) as i64, (k0 / w) as i64) {
                    continue;
                }
                let mut stack = vec![k0];
                want[k0] = next;
                while let Some(k) = stack.pop() {
                    let (i, j) = ((k % w) as i64, (k / w) as i64);
                    for (a, b) in [(i - 1, j), (i + 1, j), (i, j - 1), (i, j + 1)] {
                        if !map.is_blocked(a, b) && want[b as usize * w + a as usize] == NOT_FREE {
                            want[b as usize * w + a as usize] = next;
                            stack.push(b as usize * w + a as usize);
                        }
                    }
                }
                next += 1;
            }
            // the same partition: equal labels exactly where the reference's are equal
            for k in 0..w * h {
                assert_eq!(got[k] == NOT_FREE, want[k] == NOT_FREE, "map {m} cell {k}");
                for l in 0..w * h {
                    if want[k] != NOT_FREE && want[l] != NOT_FREE {
                        assert_eq!(
                            got[k] == got[l],
                            want[k] == want[l],
                            "map {m} cells {k}, {l}"
                        );
                    }
                }
            }
        }
    }
}
