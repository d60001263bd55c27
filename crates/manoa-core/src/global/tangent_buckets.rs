//! The corner circles of one tangent-graph search binned on a coarse grid (ours, session 21), so
//! that an expansion visits only the circles near its ellipse and its cone of departures instead
//! of every circle of the search.

use crate::geom::Point;

/// Circle centres (grid units) in square buckets, rows bottom first (CSR layout).
pub(crate) struct CircleBuckets {
    /// Lower-left corner of bucket (0, 0).
    origin: Point,
    /// A bucket's side (grid units).
    side: f64,
    bw: usize,
    bh: usize,
    /// `start[b]..start[b + 1]` = the slice of `ids` in bucket `b`; `bw·bh + 1` entries.
    start: Vec<u32>,
    ids: Vec<u32>,
}

/// Circles per bucket aimed at.
const PER_BUCKET: f64 = 4.0;

impl CircleBuckets {
    /// The buckets of `centres` (ids are their indices), sized for about [`PER_BUCKET`] centres
    /// each over the centres' bounding box.
    pub(crate) fn new(centres: &[Point]) -> CircleBuckets {
        let (mut lo, mut hi) = (
            (f64::INFINITY, f64::INFINITY),
            (f64::NEG_INFINITY, f64::NEG_INFINITY),
        );
        for &(x, y) in centres {
            lo = (lo.0.min(x), lo.1.min(y));
            hi = (hi.0.max(x), hi.1.max(y));
        }
        if centres.is_empty() {
            (lo, hi) = ((0.0, 0.0), (0.0, 0.0));
        }
        let area = ((hi.0 - lo.0) * (hi.1 - lo.1)).max(1.0);
        let side = (area * PER_BUCKET / centres.len().max(1) as f64)
            .sqrt()
            .max(1.0);
        let bw = ((hi.0 - lo.0) / side).floor() as usize + 1;
        let bh = ((hi.1 - lo.1) / side).floor() as usize + 1;
        let mut b = CircleBuckets {
            origin: lo,
            side,
            bw,
            bh,
            start: Vec::new(),
            ids: Vec::new(),
        };
        let of: Vec<usize> = centres.iter().map(|&c| b.bucket(c)).collect();
        (b.start, b.ids) = crate::csr::group_by_bucket(&of, bw * bh, 0);
        b
    }

    fn col(&self, x: f64) -> usize {
        (((x - self.origin.0) / self.side).max(0.0) as usize).min(self.bw - 1)
    }

    fn row(&self, y: f64) -> usize {
        (((y - self.origin.1) / self.side).max(0.0) as usize).min(self.bh - 1)
    }

    fn bucket(&self, c: Point) -> usize {
        self.row(c.1) * self.bw + self.col(c.0)
    }

    /// Appends to `out` the ids of every centre inside the box `[lo, hi]` (and perhaps some
    /// outside it: whole buckets), bucket by bucket.
    pub(crate) fn in_box(&self, lo: Point, hi: Point, out: &mut Vec<u32>) {
        let end = (
            self.origin.0 + self.bw as f64 * self.side,
            self.origin.1 + self.bh as f64 * self.side,
        );
        if hi.0 < self.origin.0 || hi.1 < self.origin.1 || lo.0 > end.0 || lo.1 > end.1 {
            return;
        }
        let (c0, c1) = (self.col(lo.0), self.col(hi.0));
        for r in self.row(lo.1)..=self.row(hi.1) {
            let (a, b) = (
                self.start[r * self.bw + c0],
                self.start[r * self.bw + c1 + 1],
            );
            out.extend_from_slice(&self.ids[a as usize..b as usize]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_box_gets_every_centre_inside_it() {
        let mut state = 7u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % 10_000) as f64 / 37.0
        };
        for n in [0usize, 1, 2, 17, 300] {
            let centres: Vec<Point> = (0..n).map(|_| (next(), next())).collect();
            let b = CircleBuckets::new(&centres);
            for _ in 0..50 {
                let (x0, y0, x1, y1) = (next() - 20.0, next() - 20.0, next(), next());
                let (lo, hi) = ((x0.min(x1), y0.min(y1)), (x0.max(x1), y0.max(y1)));
                let mut got = Vec::new();
                b.in_box(lo, hi, &mut got);
                let mut seen = vec![false; n];
                for &id in &got {
                    assert!(!seen[id as usize], "an id twice");
                    seen[id as usize] = true;
                }
                for (id, c) in centres.iter().enumerate() {
                    let inside = c.0 >= lo.0 && c.0 <= hi.0 && c.1 >= lo.1 && c.1 <= hi.1;
                    assert!(!inside || seen[id], "{c:?} in {lo:?}..{hi:?} missed");
                }
            }
        }
    }
}
