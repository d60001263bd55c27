//! The blocked cells' rectangles ([`super::DistanceField::blocked_rects`]) in square buckets, for
//! an exact segment clearance that reads a few rectangles instead of scanning cells: what the
//! tangent graph of `optimal` with a clearance tests its edges with.

/// Side of a bucket, cells.
const SIDE: usize = 16;

/// The blocked rectangles as boxes `[x0, y0, x1, y1]` (grid units), listed per bucket (CSR).
#[derive(Debug, Clone)]
pub struct RectIndex {
    bw: usize,
    bh: usize,
    start: Vec<u32>,
    items: Vec<u32>,
    boxes: Vec<[f64; 4]>,
}

impl RectIndex {
    /// Buckets `rects` (`[i0, j0, i1, j1]`, inclusive cell ranges) of a `width × height` map.
    pub fn new(width: usize, height: usize, rects: &[[u32; 4]]) -> RectIndex {
        let (bw, bh) = (width.div_ceil(SIDE).max(1), height.div_ceil(SIDE).max(1));
        let span = |r: &[u32; 4]| {
            (
                r[0] as usize / SIDE..=r[2] as usize / SIDE,
                r[1] as usize / SIDE..=r[3] as usize / SIDE,
            )
        };
        let mut count = vec![0u32; bw * bh + 1];
        for r in rects {
            let (xs, ys) = span(r);
            for by in ys {
                for bx in xs.clone() {
                    count[by * bw + bx + 1] += 1;
                }
            }
        }
        for k in 1..count.len() {
            count[k] += count[k - 1];
        }
        let start = count.clone();
        let mut fill = count;
        let mut items = vec![0u32; *start.last().unwrap_or(&0) as usize];
        for (id, r) in rects.iter().enumerate() {
            let (xs, ys) = span(r);
            for by in ys {
                for bx in xs.clone() {
                    let slot = &mut fill[by * bw + bx];
                    items[*slot as usize] = id as u32;
                    *slot += 1;
                }
            }
        }
        let boxes = rects
            .iter()
            .map(|r| {
                [
                    r[0] as f64,
                    r[1] as f64,
                    (r[2] + 1) as f64,
                    (r[3] + 1) as f64,
                ]
            })
            .collect();
        RectIndex {
            bw,
            bh,
            start,
            items,
            boxes,
        }
    }

    /// Whether every point of the segment `p → q` (grid units) is at least `d > 0` from every
    /// rectangle (squared distances compared; the map border is the caller's).
    pub fn segment_far(&self, p: (f64, f64), q: (f64, f64), d: f64) -> bool {
        let d2 = d * d;
        let (xlo, xhi) = (p.0.min(q.0), p.0.max(q.0));
        let b = SIDE as f64;
        let bx0 = ((xlo - d) / b).floor().max(0.0) as usize;
        let bx1 = (((xhi + d) / b).floor().max(0.0) as usize).min(self.bw - 1);
        for bx in bx0..=bx1 {
            // the segment's y-extent over this bucket column (widened by d)
            let (cx0, cx1) = (
                (bx as f64 * b - d).max(xlo),
                ((bx + 1) as f64 * b + d).min(xhi),
            );
            let (ya, yb) = if q.0 == p.0 {
                (p.1.min(q.1), p.1.max(q.1))
            } else {
                let y_at = |x: f64| p.1 + (q.1 - p.1) * ((x - p.0) / (q.0 - p.0));
                let (a, c) = (y_at(cx0), y_at(cx1));
                (a.min(c), a.max(c))
            };
            let by0 = ((ya - d) / b).floor().max(0.0) as usize;
            let by1 = (((yb + d) / b).floor().max(0.0) as usize).min(self.bh - 1);
            for by in by0..=by1 {
                let k = by * self.bw + bx;
                for &id in &self.items[self.start[k] as usize..self.start[k + 1] as usize] {
                    if seg_box_d2_below(p, q, &self.boxes[id as usize], d, d2) {
                        return false;
                    }
                }
            }
        }
        true
    }
}

/// Whether the squared distance between the segment `p → q` and the box `bx` is below `d2`
/// (`d = √d2`, for the quick rejection).
#[inline]
fn seg_box_d2_below(p: (f64, f64), q: (f64, f64), bx: &[f64; 4], d: f64, d2: f64) -> bool {
    // the box widened by d misses the segment's bounding box: far
    if p.0.max(q.0) <= bx[0] - d
        || p.0.min(q.0) >= bx[2] + d
        || p.1.max(q.1) <= bx[1] - d
        || p.1.min(q.1) >= bx[3] + d
    {
        return false;
    }
    if crosses(p, q, bx) {
        return true;
    }
    // disjoint convex sets: the nearest pair has a vertex of one of them
    let pb = |a: (f64, f64)| {
        let dx = (bx[0] - a.0).max(a.0 - bx[2]).max(0.0);
        let dy = (bx[1] - a.1).max(a.1 - bx[3]).max(0.0);
        dx * dx + dy * dy
    };
    if pb(p) < d2 || pb(q) < d2 {
        return true;
    }
    let (ux, uy) = (q.0 - p.0, q.1 - p.1);
    let uu = ux * ux + uy * uy;
    for c in [
        (bx[0], bx[1]),
        (bx[2], bx[1]),
        (bx[0], bx[3]),
        (bx[2], bx[3]),
    ] {
        let t = if uu > 0.0 {
            (((c.0 - p.0) * ux + (c.1 - p.1) * uy) / uu).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let (ex, ey) = (p.0 + t * ux - c.0, p.1 + t * uy - c.1);
        if ex * ex + ey * ey < d2 {
            return true;
        }
    }
    false
}

/// Whether the segment meets the closed box (Liang–Barsky clipping).
#[inline]
fn crosses(p: (f64, f64), q: (f64, f64), bx: &[f64; 4]) -> bool {
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (den, num) in [
        (-dx, p.0 - bx[0]),
        (dx, bx[2] - p.0),
        (-dy, p.1 - bx[1]),
        (dy, bx[3] - p.1),
    ] {
        if den == 0.0 {
            if num < 0.0 {
                return false;
            }
        } else {
            let t = num / den;
            if den < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
            if t0 > t1 {
                return false;
            }
        }
    }
    true
}
