//! A spatial index for neighbour queries in one simulation step: a uniform grid of buckets
//! over the map (counting sort by cell), built in `O(n)` and queried in `O(k)` for the `k`
//! points in the cells a query's square overlaps, so one fleet step is linear in robots at a
//! fixed density.

/// Points bucketed by a uniform grid of square cells (points outside the map go to the
/// nearest border cell).
#[derive(Debug, Clone, Default)]
pub struct SpatialIndex {
    cell_m: f64,
    nx: usize,
    ny: usize,
    /// `start[c]..start[c + 1]` are cell `c`'s entries of `items`.
    start: Vec<u32>,
    /// Point indices, by cell, ascending within a cell.
    items: Vec<u32>,
}

impl SpatialIndex {
    /// Buckets `points` over a `width_m × height_m` map in cells of `cell_m` (> 0).
    ///
    /// ```
    /// use manoa_core::sim::spatial::SpatialIndex;
    /// let idx = SpatialIndex::build(&[[1.0, 1.0], [9.0, 9.0], [1.5, 1.2]], 10.0, 10.0, 2.0);
    /// let mut near = Vec::new();
    /// idx.near([1.0, 1.0], 1.0, &mut near);
    /// assert_eq!(near, vec![0, 2]);
    /// ```
    pub fn build(points: &[[f64; 2]], width_m: f64, height_m: f64, cell_m: f64) -> Self {
        let cell_m = cell_m.max(1e-9);
        let nx = ((width_m / cell_m).ceil() as usize).clamp(1, 4096);
        let ny = ((height_m / cell_m).ceil() as usize).clamp(1, 4096);
        let mut idx = SpatialIndex {
            cell_m,
            nx,
            ny,
            start: Vec::new(),
            items: Vec::new(),
        };
        let cells: Vec<usize> = points.iter().map(|&p| idx.cell_of(p)).collect();
        (idx.start, idx.items) = crate::csr::group_by_bucket(&cells, nx * ny, 0);
        idx
    }

    fn axis(&self, v: f64, n: usize) -> usize {
        let k = (v / self.cell_m).floor();
        if k.is_nan() || k < 0.0 {
            0
        } else {
            (k as usize).min(n - 1)
        }
    }

    fn cell_of(&self, p: [f64; 2]) -> usize {
        self.axis(p[1], self.ny) * self.nx + self.axis(p[0], self.nx)
    }

    /// Appends to `out` (cleared first), ascending, the index of every point in the cells the
    /// square of half-side `radius_m` around `p` overlaps — a superset of the points within
    /// `radius_m` of `p`; the caller tests the distance.
    pub fn near(&self, p: [f64; 2], radius_m: f64, out: &mut Vec<usize>) {
        out.clear();
        let (i0, i1) = (
            self.axis(p[0] - radius_m, self.nx),
            self.axis(p[0] + radius_m, self.nx),
        );
        let (j0, j1) = (
            self.axis(p[1] - radius_m, self.ny),
            self.axis(p[1] + radius_m, self.ny),
        );
        for j in j0..=j1 {
            let row = j * self.nx;
            let (a, b) = (
                self.start[row + i0] as usize,
                self.start[row + i1 + 1] as usize,
            );
            out.extend(self.items[a..b].iter().map(|&k| k as usize));
        }
        if j1 > j0 || i1 > i0 {
            out.sort_unstable();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::local::context::dist;
    use rand::RngExt;

    #[test]
    fn near_holds_every_point_within_the_radius_in_index_order() {
        let mut rng = crate::rng_from_seed(3);
        let pts: Vec<[f64; 2]> = (0..300)
            .map(|_| [rng.random_range(-1.0..21.0), rng.random_range(-1.0..21.0)])
            .collect();
        let idx = SpatialIndex::build(&pts, 20.0, 20.0, 3.0);
        let mut out = Vec::new();
        for _ in 0..50 {
            let p = [rng.random_range(0.0..20.0), rng.random_range(0.0..20.0)];
            let r = rng.random_range(0.1..6.0);
            idx.near(p, r, &mut out);
            assert!(out.windows(2).all(|w| w[0] < w[1]));
            for (k, &q) in pts.iter().enumerate() {
                if dist(p, q) <= r {
                    assert!(out.contains(&k), "{k} missing");
                }
            }
        }
    }
}
