//! A small cache of a map's inflated copies ([`super::GridMap::inflated`]): the configuration
//! space of a disc robot, which the cell-centre planners search when a clearance is asked for.

use super::GridMap;
use std::sync::{Arc, Mutex, OnceLock};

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
    dead_corners: OnceLock<Vec<bool>>,
}

impl ClearSpace {
    /// Per convex corner of the map's mesh (by id), whether its circle at this clearance can
    /// never carry a path (`global::tangent`), built by `make` on first use and kept here.
    pub(crate) fn dead_corners(&self, make: impl FnOnce() -> Vec<bool>) -> &[bool] {
        self.dead_corners.get_or_init(make)
    }

    /// The free cells' connected components, built once on first use: per cell (row-major from
    /// the bottom) a label shared by the cells joined by steps between free cells sharing a side
    /// ([`NOT_FREE`] for a blocked cell). Under the no-corner-cutting rule a diagonal step
    /// needs both cells beside it free, so the 8-connected search reaches exactly the cells of
    /// its start's component.
    pub(crate) fn components(&self) -> &[u32] {
        self.components.get_or_init(|| {
            let s = &self.cells;
            let (w, h) = (s.width(), s.height());
            let free = |i: usize, j: usize| !s.is_blocked(i as i64, j as i64);
            let mut label = vec![NOT_FREE; w * h];
            let mut stack = Vec::new();
            let mut next = 0u32;
            for j0 in 0..h {
                for i0 in 0..w {
                    if label[j0 * w + i0] != NOT_FREE || !free(i0, j0) {
                        continue;
                    }
                    label[j0 * w + i0] = next;
                    stack.push((i0, j0));
                    while let Some((i, j)) = stack.pop() {
                        let mut visit = |i: usize, j: usize| {
                            if label[j * w + i] == NOT_FREE && free(i, j) {
                                label[j * w + i] = next;
                                stack.push((i, j));
                            }
                        };
                        if i > 0 {
                            visit(i - 1, j);
                        }
                        if i + 1 < w {
                            visit(i + 1, j);
                        }
                        if j > 0 {
                            visit(i, j - 1);
                        }
                        if j + 1 < h {
                            visit(i, j + 1);
                        }
                    }
                    next += 1;
                }
            }
            label
        })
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
            dead_corners: OnceLock::new(),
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
