//! The Euclidean distance field of a map: the clearance of any point, computed once per map.
//!
//! The field stores, per cell, the exact Euclidean distance transform over cell centres
//! (Felzenszwalb & Huttenlocher's linear-time algorithm), with the outside of the map counted
//! as blocked. From it, every cell gets a guaranteed lower bound on the clearance of any point
//! inside it; [`DistanceField::clearance`] and [`DistanceField::clearance_capped`] then return the
//! **exact** distance from a point to the nearest blocked square (or the map border) by scanning
//! only the cells that could be nearer.
//!
//! The field also holds the *boundary* squares (blocked cells with a free 4-neighbour inside the
//! map: the point of a blocked region nearest to a free point lies on one of them) as a few
//! axis-aligned rectangles ([`DistanceField::boundary_rects`]): each row's maximal runs of
//! boundary squares, merged with the runs of the rows below that span the same columns. The
//! distance from a point to a rectangle is the minimum of its distances to the rectangle's
//! squares, so a clearance over the rectangles is the clearance over the squares; but a wall, a
//! pillar or a door frame is at most four rectangles at any resolution, where it is hundreds of
//! squares on a fine map.

use super::cells::Cells;

/// √2/2: the distance from a cell centre to its corners, in grid units.
const HALF_DIAG: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// Distance field of one [`GridMap`](crate::grid::GridMap), in grid units (cell side = 1).
#[derive(Debug, Clone)]
pub struct DistanceField {
    width: usize,
    height: usize,
    /// Squared distance from each cell centre to the nearest blocked cell centre (outside
    /// counted as blocked), bottom row first.
    centre_d2: Vec<f64>,
    /// A lower bound on the clearance of every point of each cell (0 for blocked cells).
    cell_lower: Vec<f64>,
    /// The boundary squares as rectangles `[i0, j0, i1, j1]` (inclusive cell ranges), by `j0`.
    rects: Vec<[u32; 4]>,
    /// The blocked cells as rectangles, the same way.
    filled: Vec<[u32; 4]>,
    /// `filled` in buckets, built on first use.
    filled_index: std::sync::OnceLock<super::rect_index::RectIndex>,
    /// [`DistanceField::proven_near`]'s bit grids, by threshold (the most recent first).
    near: NearCache,
}

/// The kept bit grids of [`DistanceField::proven_near`]; a clone starts empty.
#[derive(Debug, Default)]
struct NearCache(std::sync::Mutex<Vec<(u64, std::sync::Arc<NearBits>)>>);

impl Clone for NearCache {
    fn clone(&self) -> Self {
        NearCache::default()
    }
}

/// One bit per cell: whether [`DistanceField::upper_bound`] of the cell's centre distance is
/// below a threshold `t`, i.e. every point of the cell is proved nearer than `t` to a blocked
/// square. The same answers as the field's `cell_bounds` test, from 1/64 of the memory (a
/// search that probes many scattered points stays in cache).
#[derive(Debug)]
pub struct NearBits {
    width: usize,
    height: usize,
    bits: Vec<u64>,
}

impl NearBits {
    /// Whether the point `(gx, gy)` (grid units) lies in a cell whose every point is proved
    /// nearer than the threshold to a blocked square; `false` outside the map, as
    /// [`DistanceField::cell_bounds`] gives nothing there.
    #[inline]
    pub fn proves(&self, gx: f64, gy: f64) -> bool {
        if !(gx >= 0.0 && gy >= 0.0 && gx <= self.width as f64 && gy <= self.height as f64) {
            return false;
        }
        let (i, j) = (
            (gx as usize).min(self.width - 1),
            (gy as usize).min(self.height - 1),
        );
        let k = j * self.width + i;
        self.bits[k >> 6] >> (k & 63) & 1 == 1
    }
}

/// How many thresholds' bit grids a field keeps.
const NEAR_KEEP: usize = 2;

/// The boundary squares of `map` (blocked, with a free 4-neighbour inside the map) as
/// rectangles `[i0, j0, i1, j1]` (inclusive): each row's maximal runs, a run extending the
/// rectangle of the row below when that one spans the same columns.
fn boundary_rects(map: &impl Cells) -> Vec<[u32; 4]> {
    let (w, h) = (map.width() as i64, map.height() as i64);
    let free = |i: i64, j: i64| i >= 0 && j >= 0 && i < w && j < h && !map.is_blocked(i, j);
    rects_of(map, |i, j| {
        map.is_blocked(i, j)
            && (free(i - 1, j) || free(i + 1, j) || free(i, j - 1) || free(i, j + 1))
    })
}

/// The cells of `map` where `on` holds, as rectangles `[i0, j0, i1, j1]` (inclusive): each row's
/// maximal runs, a run extending the rectangle of the row below when that one spans the same
/// columns; sorted by `(j0, i0)`.
fn rects_of(map: &impl Cells, on: impl Fn(i64, i64) -> bool) -> Vec<[u32; 4]> {
    let (w, h) = (map.width() as i64, map.height() as i64);
    let mut done: Vec<[u32; 4]> = Vec::new();
    let mut open: Vec<[u32; 4]> = Vec::new(); // ending at the previous row, by i0
    let mut next: Vec<[u32; 4]> = Vec::new();
    for j in 0..h {
        next.clear();
        let mut k = 0; // into `open`
        let mut i = 0;
        while i < w {
            if !on(i, j) {
                i += 1;
                continue;
            }
            let i0 = i;
            while i < w && on(i, j) {
                i += 1;
            }
            let (a, b) = (i0 as u32, (i - 1) as u32);
            while k < open.len() && open[k][0] < a {
                done.push(open[k]);
                k += 1;
            }
            if k < open.len() && open[k][0] == a && open[k][2] == b {
                let mut r = open[k];
                r[3] = j as u32;
                next.push(r);
                k += 1;
            } else {
                next.push([a, j as u32, b, j as u32]);
            }
        }
        done.extend_from_slice(&open[k..]);
        std::mem::swap(&mut open, &mut next);
    }
    done.extend_from_slice(&open);
    done.sort_by_key(|r| (r[1], r[0]));
    done
}

/// Stand-in for "infinitely far" in the transform (every padded column has blocked ends, so
/// all values are finite after the first pass).
const FAR: f64 = 1e30;

/// One pass of the 1-D squared Euclidean distance transform (Felzenszwalb & Huttenlocher 2012).
fn edt_1d(f: &[f64], out: &mut [f64], v: &mut [usize], z: &mut [f64]) {
    let n = f.len();
    let mut k = 0usize;
    v[0] = 0;
    z[0] = f64::NEG_INFINITY;
    z[1] = f64::INFINITY;
    for q in 1..n {
        let fq = f[q] + (q * q) as f64;
        let mut s;
        loop {
            let p = v[k];
            s = (fq - (f[p] + (p * p) as f64)) / (2.0 * (q as f64 - p as f64));
            if s <= z[k] {
                k -= 1; // z[0] = −∞, so k never underflows
            } else {
                break;
            }
        }
        k += 1;
        v[k] = q;
        z[k] = s;
        z[k + 1] = f64::INFINITY;
    }
    k = 0;
    for (q, o) in out.iter_mut().enumerate() {
        while z[k + 1] < q as f64 {
            k += 1;
        }
        let d = q as f64 - v[k] as f64;
        *o = d * d + f[v[k]];
    }
}

impl DistanceField {
    /// Computes the field of `map` (O(cells)).
    pub fn compute(map: &impl Cells) -> DistanceField {
        // Work on the padded grid so the outside ring counts as blocked.
        let (pw, ph) = (map.width() + 2, map.height() + 2);
        let pad = map.padded();
        let mut g: Vec<f64> = pad.iter().map(|&b| if b { 0.0 } else { FAR }).collect();
        let n = pw.max(ph);
        let (mut f, mut out) = (vec![0.0; n], vec![0.0; n]);
        let (mut v, mut z) = (vec![0usize; n], vec![0.0; n + 1]);
        for x in 0..pw {
            for y in 0..ph {
                f[y] = g[y * pw + x];
            }
            edt_1d(&f[..ph], &mut out[..ph], &mut v, &mut z);
            for y in 0..ph {
                g[y * pw + x] = out[y];
            }
        }
        for y in 0..ph {
            f[..pw].copy_from_slice(&g[y * pw..(y + 1) * pw]);
            edt_1d(&f[..pw], &mut out[..pw], &mut v, &mut z);
            g[y * pw..(y + 1) * pw].copy_from_slice(&out[..pw]);
        }
        let (w, h) = (map.width(), map.height());
        let mut centre_d2 = vec![0.0; w * h];
        let mut cell_lower = vec![0.0; w * h];
        for j in 0..h {
            for i in 0..w {
                let d2 = g[(j + 1) * pw + i + 1];
                centre_d2[j * w + i] = d2;
                // Any point p of the cell is within √2/2 of the centre, and any blocked square
                // is within √2/2 of its own centre: clearance(p) ≥ d − √2.
                cell_lower[j * w + i] = if d2 == 0.0 {
                    0.0
                } else {
                    (d2.sqrt() - 2.0 * HALF_DIAG).max(0.0)
                };
            }
        }
        DistanceField::with_rects(map, centre_d2, cell_lower)
    }

    /// The field of `map` from its per-cell values, with `map`'s rectangles.
    fn with_rects(map: &impl Cells, centre_d2: Vec<f64>, cell_lower: Vec<f64>) -> DistanceField {
        DistanceField {
            width: map.width(),
            height: map.height(),
            centre_d2,
            cell_lower,
            rects: boundary_rects(map),
            filled: rects_of(map, |i, j| map.is_blocked(i, j)),
            filled_index: std::sync::OnceLock::new(),
            near: NearCache::default(),
        }
    }

    /// The field of `map`, the transpose of the map this field was computed for (cell `(i, j)`
    /// of one is `(j, i)` of the other): the squared distances transposed, which are exact
    /// whole numbers and so the same as [`DistanceField::compute`]'s on `map`, without its
    /// passes; the rectangles are `map`'s own.
    pub(crate) fn transposed_for(&self, map: &impl Cells) -> DistanceField {
        let (w, h) = (map.width(), map.height());
        debug_assert!(w == self.height && h == self.width);
        let mut centre_d2 = vec![0.0; w * h];
        let mut cell_lower = vec![0.0; w * h];
        for j in 0..h {
            for i in 0..w {
                // (i, j) here is (j, i) there, whose row is `i`, `self.width` (= h) cells long
                centre_d2[j * w + i] = self.centre_d2[i * h + j];
                cell_lower[j * w + i] = self.cell_lower[i * h + j];
            }
        }
        DistanceField::with_rects(map, centre_d2, cell_lower)
    }

    /// The cells whose every point is proved nearer than `t` (grid units) to a blocked square
    /// (`upper_bound(centre_d2) < t`) as one bit per cell, built on first use for each `t` and
    /// kept (the last two thresholds).
    pub fn proven_near(&self, t: f64) -> std::sync::Arc<NearBits> {
        let key = t.to_bits();
        {
            let kept = self.near.0.lock().unwrap_or_else(|e| e.into_inner());
            if let Some(e) = kept.iter().find(|e| e.0 == key) {
                return e.1.clone();
            }
        }
        let mut bits = vec![0u64; self.centre_d2.len().div_ceil(64)];
        for (k, &c2) in self.centre_d2.iter().enumerate() {
            if Self::upper_bound(c2) < t {
                bits[k >> 6] |= 1 << (k & 63);
            }
        }
        let built = std::sync::Arc::new(NearBits {
            width: self.width,
            height: self.height,
            bits,
        });
        let mut kept = self.near.0.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(e) = kept.iter().find(|e| e.0 == key) {
            return e.1.clone();
        }
        kept.insert(0, (key, built.clone()));
        kept.truncate(NEAR_KEEP);
        built
    }

    /// The boundary squares (blocked cells with a free 4-neighbour inside the map) as rectangles
    /// `[i0, j0, i1, j1]` (inclusive cell ranges; together they cover exactly the boundary
    /// squares, without overlap), sorted by `(j0, i0)`.
    ///
    /// ```
    /// use manoa_core::GridMap;
    /// let mut m = GridMap::new(8, 8, 0.5).unwrap();
    /// for j in 1..5 {
    ///     for i in 2..6 {
    ///         m.set_blocked(i, j, true); // a 4 × 4 block: its ring of 12 boundary squares
    ///     }
    /// }
    /// let r = m.distance_field().boundary_rects();
    /// assert_eq!(r, &[[2, 1, 5, 1], [2, 2, 2, 3], [5, 2, 5, 3], [2, 4, 5, 4]]);
    /// ```
    pub fn boundary_rects(&self) -> &[[u32; 4]] {
        &self.rects
    }

    /// The blocked cells as rectangles `[i0, j0, i1, j1]` (inclusive cell ranges, no overlap),
    /// sorted by `(j0, i0)`: for a point outside every blocked square, the minimum distance to
    /// them is its clearance (the nearest blocked square is a boundary square), from fewer
    /// rectangles than [`DistanceField::boundary_rects`] (a block is one, not its ring of four).
    ///
    /// ```
    /// use manoa_core::GridMap;
    /// let mut m = GridMap::new(8, 8, 0.5).unwrap();
    /// for j in 1..5 {
    ///     for i in 2..6 {
    ///         m.set_blocked(i, j, true);
    ///     }
    /// }
    /// assert_eq!(m.distance_field().blocked_rects(), &[[2, 1, 5, 4]]);
    /// ```
    pub fn blocked_rects(&self) -> &[[u32; 4]] {
        &self.filled
    }

    /// [`DistanceField::blocked_rects`] in square buckets, built once on first use.
    pub fn blocked_rect_index(&self) -> &super::rect_index::RectIndex {
        self.filled_index.get_or_init(|| {
            super::rect_index::RectIndex::new(self.width, self.height, &self.filled)
        })
    }

    /// Distance in grid units from the centre of cell `(i, j)` to the nearest blocked cell
    /// **centre** (the outside counted as blocked); 0 for a blocked cell.
    pub fn centre_distance(&self, i: usize, j: usize) -> f64 {
        self.centre_d2[j * self.width + i].sqrt()
    }

    /// A lower bound (grid units) on the clearance of every point of cell `(i, j)`.
    #[inline]
    pub fn cell_lower_bound(&self, i: usize, j: usize) -> f64 {
        self.cell_lower[j * self.width + i]
    }

    /// Bounds on the clearance of the point `(gx, gy)` (grid units) from the distance transform,
    /// two look-ups: `(lower, centre_d2)`, or `None` outside the map. `lower` is
    /// [`DistanceField::cell_lower_bound`] (0 in a blocked cell); `centre_d2` the squared distance
    /// from the point's cell centre to the nearest blocked centre (the outside counted as
    /// blocked), of which [`DistanceField::upper_bound`] makes an upper bound on the clearance.
    #[inline]
    pub fn cell_bounds(&self, gx: f64, gy: f64) -> Option<(f64, f64)> {
        let (i, j) = self.cell_of(gx, gy)?;
        let k = j * self.width + i;
        Some((self.cell_lower[k], self.centre_d2[k]))
    }

    /// An upper bound (grid units) on the clearance of any point of a cell whose centre is
    /// `√centre_d2` from the nearest blocked centre: the point is within √2/2 of its cell's
    /// centre, and that blocked square (or the border, before an outside square) is no farther
    /// than its centre; with a little slack for rounding.
    #[inline]
    pub fn upper_bound(centre_d2: f64) -> f64 {
        centre_d2.sqrt() + HALF_DIAG + 1e-9
    }

    /// Exact clearance in grid units of the point `(gx, gy)` (grid units): the distance to the
    /// nearest blocked square or to the map border; 0 inside a blocked cell or outside the map.
    pub fn clearance(&self, map: &impl Cells, gx: f64, gy: f64) -> f64 {
        let Some((i, j)) = self.cell_of(gx, gy) else {
            return 0.0;
        };
        // The nearest blocked centre is within √(d2) + √2/2 of the point, and its square nearer.
        let upper = Self::upper_bound(self.centre_d2[j * self.width + i]);
        self.clearance_capped(map, gx, gy, upper)
    }

    fn cell_of(&self, gx: f64, gy: f64) -> Option<(usize, usize)> {
        if !(gx >= 0.0 && gy >= 0.0 && gx <= self.width as f64 && gy <= self.height as f64) {
            return None;
        }
        // (both are ≥ 0 here, so truncation is the floor: `floor` is a libm call on some targets)
        Some((
            (gx as usize).min(self.width - 1),
            (gy as usize).min(self.height - 1),
        ))
    }

    /// `min(clearance(gx, gy), cap)`, exact, in grid units; one look-up when the point is far
    /// from every obstacle, else a scan of the ring of cells where the nearest blocked square
    /// can be.
    ///
    /// The ring, from the distance transform: with `d` the distance from the point's cell centre
    /// to the nearest blocked centre (the outside counted as blocked), no blocked centre lies
    /// within `d − √2/2` of the point (the point is within √2/2 of its cell's centre), so those
    /// cells are skipped unread; and the nearest blocked square (or the border) is within
    /// `d + √2/2`, so the scan stops there. The ring is a few cells wide, so a point far from
    /// every obstacle costs a scan in proportion to its clearance, not to its square. The result
    /// is the minimum over the same squares as a scan of the whole disc, bit for bit.
    pub fn clearance_capped(&self, map: &impl Cells, gx: f64, gy: f64, cap: f64) -> f64 {
        let Some((ci, cj)) = self.cell_of(gx, gy) else {
            return 0.0;
        };
        let k = cj * self.width + ci;
        if map.is_blocked(ci as i64, cj as i64) {
            return 0.0; // inside (or on the boundary of) a blocked square
        } else if self.cell_lower[k] >= cap {
            return cap;
        }
        let border = gx
            .min(gy)
            .min(self.width as f64 - gx)
            .min(self.height as f64 - gy);
        let dc = self.centre_d2[k].sqrt();
        // (the slack keeps the nearest square strictly inside, rounding included)
        let upper = Self::upper_bound(self.centre_d2[k]);
        let inner = dc - HALF_DIAG - 1e-9;
        let mut best2 = border.min(cap).min(upper).powi(2);
        let r = best2.sqrt();
        let i0 = ((gx - r).floor() as i64).max(0);
        let i1 = ((gx + r).ceil() as i64).min(self.width as i64) - 1;
        let j0 = ((gy - r).floor() as i64).max(0);
        let j1 = ((gy + r).ceil() as i64).min(self.height as i64) - 1;
        for j in j0..=j1 {
            let dy = axis_gap(gy, j);
            let dy2 = dy * dy;
            if dy2 >= best2 {
                continue;
            }
            // the cells of this row whose centre is within `inner` of the point: free, skipped
            let dyc = (j as f64 + 0.5) - gy;
            let (skip_lo, skip_hi) = if inner > 0.0 && dyc * dyc < inner * inner {
                let half = (inner * inner - dyc * dyc).sqrt() - 1e-9;
                (
                    (gx - half - 0.5).ceil() as i64,
                    (gx + half - 0.5).floor() as i64,
                )
            } else {
                (i1 + 1, i1)
            };
            let mut scan = |i: i64| {
                if !map.is_blocked(i, j) {
                    return;
                }
                let dx = axis_gap(gx, i);
                let d2 = dx * dx + dy2;
                if d2 < best2 {
                    best2 = d2;
                }
            };
            if skip_lo > skip_hi {
                (i0..=i1).for_each(&mut scan);
            } else {
                (i0..=i1.min(skip_lo - 1)).for_each(&mut scan);
                ((skip_hi + 1).max(i0)..=i1).for_each(&mut scan);
            }
        }
        best2.sqrt()
    }

    /// [`DistanceField::clearance_capped`] by a scan of every cell within the cap (the
    /// reference of the tests).
    #[cfg(test)]
    fn clearance_capped_scan(&self, map: &impl Cells, gx: f64, gy: f64, cap: f64) -> f64 {
        let Some((ci, cj)) = self.cell_of(gx, gy) else {
            return 0.0;
        };
        if map.is_blocked(ci as i64, cj as i64) {
            return 0.0;
        }
        let border = gx
            .min(gy)
            .min(self.width as f64 - gx)
            .min(self.height as f64 - gy);
        let mut best2 = border.min(cap).powi(2);
        let r = best2.sqrt();
        let i0 = ((gx - r).floor() as i64).max(0);
        let i1 = ((gx + r).ceil() as i64).min(self.width as i64) - 1;
        let j0 = ((gy - r).floor() as i64).max(0);
        let j1 = ((gy + r).ceil() as i64).min(self.height as i64) - 1;
        for j in j0..=j1 {
            for i in i0..=i1 {
                if !map.is_blocked(i, j) {
                    continue;
                }
                let dx = axis_gap(gx, i);
                let dy = axis_gap(gy, j);
                best2 = best2.min(dx * dx + dy * dy);
            }
        }
        best2.sqrt()
    }
}

/// The gap along one axis from coordinate `c` to the extent `[i, i + 1]` of cell `i` (0 inside).
#[inline]
fn axis_gap(c: f64, i: i64) -> f64 {
    if c < i as f64 {
        i as f64 - c
    } else if c > (i + 1) as f64 {
        c - (i + 1) as f64
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use crate::grid::GridMap;
    use rand::RngExt;

    fn d2_to(q: &[u32; 4], x: f64, y: f64) -> f64 {
        let (x0, y0, x1, y1) = (q[0] as f64, q[1] as f64, q[2] as f64, q[3] as f64);
        let dx = (x0 - x).max(0.0).max(x - x1 - 1.0);
        let dy = (y0 - y).max(0.0).max(y - y1 - 1.0);
        dx * dx + dy * dy
    }

    #[test]
    fn proven_near_answers_as_the_cell_bounds_test() {
        let mut rng = crate::rng_from_seed(9);
        for trial in 0..30 {
            let (w, h) = (rng.random_range(1..50usize), rng.random_range(1..50usize));
            let p = [0.02, 0.1, 0.3][trial % 3];
            let m = GridMap::from_fn(w, h, 1.0, |_, _| rng.random_bool(p)).unwrap();
            let f = m.distance_field();
            for t in [0.5, 1.0, 2.5, 7.0 * (1.0 - 1e-9)] {
                let bits = f.proven_near(t);
                assert!(std::sync::Arc::ptr_eq(&bits, &f.proven_near(t)), "kept");
                for _ in 0..300 {
                    let (x, y) = (
                        rng.random_range(-1.0..w as f64 + 1.0),
                        rng.random_range(-1.0..h as f64 + 1.0),
                    );
                    let want = f
                        .cell_bounds(x, y)
                        .is_some_and(|(_, c2)| super::DistanceField::upper_bound(c2) < t);
                    assert_eq!(bits.proves(x, y), want, "trial {trial} t {t} at ({x}, {y})");
                }
            }
        }
    }

    #[test]
    fn a_transposed_maps_field_is_the_field_computed_on_it() {
        let mut rng = crate::rng_from_seed(5);
        for trial in 0..40 {
            let (w, h) = (rng.random_range(1..30usize), rng.random_range(1..30usize));
            let p = [0.02, 0.1, 0.3, 0.6][trial % 4];
            let m = GridMap::from_fn(w, h, 1.0, |_, _| rng.random_bool(p)).unwrap();
            let _ = m.distance_field(); // so the transpose takes it over
            let t = m.transposed();
            let fresh = super::DistanceField::compute(t);
            let got = t.distance_field();
            assert_eq!(got.centre_d2, fresh.centre_d2, "trial {trial}");
            assert_eq!(got.cell_lower, fresh.cell_lower, "trial {trial}");
            assert_eq!(got.rects, fresh.rects, "trial {trial}");
            assert_eq!(got.filled, fresh.filled, "trial {trial}");
        }
    }

    #[test]
    fn ring_scan_gives_the_whole_disc_scans_clearance_bit_for_bit() {
        let mut rng = crate::rng_from_seed(17);
        for trial in 0..60 {
            let (w, h) = (rng.random_range(1..40usize), rng.random_range(1..40usize));
            let p = [0.02, 0.1, 0.3][trial % 3];
            let m = GridMap::from_fn(w, h, 1.0, |_, _| rng.random_bool(p)).unwrap();
            let f = m.distance_field();
            for _ in 0..200 {
                let (x, y) = (
                    rng.random_range(-0.5..w as f64 + 0.5),
                    rng.random_range(-0.5..h as f64 + 0.5),
                );
                // points on cell lines and corners too
                let (x, y) = match rng.random_range(0..4) {
                    0 => (x.round(), y),
                    1 => (x, y.round()),
                    2 => (x.round(), y.round()),
                    _ => (x, y),
                };
                for cap in [0.3, 1.0, 2.5, 7.0, 1e9] {
                    let ring = f.clearance_capped(&m, x, y, cap);
                    let disc = f.clearance_capped_scan(&m, x, y, cap);
                    assert_eq!(
                        ring.to_bits(),
                        disc.to_bits(),
                        "{w}×{h} ({x}, {y}) cap {cap}"
                    );
                }
                assert_eq!(
                    f.clearance(&m, x, y).to_bits(),
                    f.clearance_capped_scan(&m, x, y, 1e9).to_bits()
                );
            }
        }
    }

    #[test]
    fn rectangles_cover_their_cells_and_give_the_squares_minimum() {
        let mut rng = crate::rng_from_seed(5);
        for _ in 0..40 {
            let (w, h) = (rng.random_range(1..30), rng.random_range(1..30));
            let mut m = GridMap::new(w, h, 1.0).unwrap();
            for _ in 0..rng.random_range(0..60) {
                let (i, j) = (rng.random_range(0..w), rng.random_range(0..h));
                let (a, b) = (rng.random_range(1..5), rng.random_range(1..5));
                for jj in j..(j + b).min(h) {
                    for ii in i..(i + a).min(w) {
                        m.set_blocked(ii, jj, true);
                    }
                }
            }
            let f = m.distance_field();
            let free = |i: i64, j: i64| m.is_free(i, j);
            let boundary = |i: i64, j: i64| {
                m.is_blocked(i, j)
                    && (free(i - 1, j) || free(i + 1, j) || free(i, j - 1) || free(i, j + 1))
            };
            for (rects, on) in [
                (
                    f.blocked_rects(),
                    &(|i, j| m.is_blocked(i, j)) as &dyn Fn(i64, i64) -> bool,
                ),
                (f.boundary_rects(), &boundary as &dyn Fn(i64, i64) -> bool),
            ] {
                let mut count = vec![0; w * h];
                for q in rects {
                    for j in q[1]..=q[3] {
                        for i in q[0]..=q[2] {
                            count[j as usize * w + i as usize] += 1;
                        }
                    }
                }
                for j in 0..h {
                    for i in 0..w {
                        let want = usize::from(on(i as i64, j as i64));
                        assert_eq!(count[j * w + i], want, "cell ({i}, {j})");
                    }
                }
                // the minimum over a rectangle is the minimum over its squares, bit for bit
                for _ in 0..50 {
                    let (x, y) = (
                        rng.random_range(-1.0..w as f64 + 1.0),
                        rng.random_range(-1.0..h as f64 + 1.0),
                    );
                    let by_rect = rects
                        .iter()
                        .fold(f64::INFINITY, |a, q| a.min(d2_to(q, x, y)));
                    let by_square = rects.iter().fold(f64::INFINITY, |a, q| {
                        let mut a = a;
                        for j in q[1]..=q[3] {
                            for i in q[0]..=q[2] {
                                a = a.min(d2_to(&[i, j, i, j], x, y));
                            }
                        }
                        a
                    });
                    assert_eq!(by_rect.to_bits(), by_square.to_bits());
                }
            }
        }
    }
}
