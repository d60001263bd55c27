//! The blocked cells' rectangles ([`super::DistanceField::blocked_rects`]) in square buckets, for
//! an exact segment and arc clearance that reads a few rectangles instead of scanning cells: what
//! the tangent graph of `optimal` with a clearance tests its edges and arcs with.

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

impl RectIndex {
    /// The boxes (`[x0, y0, x1, y1]`, grid units) of the buckets that meet the box
    /// `[x0, x1] × [y0, y1]`: every rectangle that meets it, some more than once, and some that
    /// only share a bucket with it.
    pub fn boxes_near(
        &self,
        x0: f64,
        y0: f64,
        x1: f64,
        y1: f64,
    ) -> impl Iterator<Item = &[f64; 4]> {
        let b = SIDE as f64;
        let cx = |v: f64| ((v / b).floor().max(0.0) as usize).min(self.bw - 1);
        let cy = |v: f64| ((v / b).floor().max(0.0) as usize).min(self.bh - 1);
        let (bx0, bx1, by0, by1) = (cx(x0), cx(x1), cy(y0), cy(y1));
        (by0..=by1).flat_map(move |by| {
            (bx0..=bx1).flat_map(move |bx| {
                let k = by * self.bw + bx;
                self.items[self.start[k] as usize..self.start[k + 1] as usize]
                    .iter()
                    .map(|&id| &self.boxes[id as usize])
            })
        })
    }

    /// Whether every point of the circular arc of radius `r` round `c` from angle `a0`
    /// counter-clockwise over `span` (radians, `0 ≤ span ≤ π`; 0 for one point) is at least
    /// `d > 0` from every rectangle and from the border of the `w × h` map (squared distances
    /// compared; the border from the arc's bounding box). Exact up to rounding: between the angles where the circle crosses a box's
    /// side lines, the distance from a circle point to the box is the distance to one corner
    /// (least towards that corner) or to one side line (least at an axis angle), so its
    /// minimum over the arc is attained at an end, an axis angle, a corner's angle or a crossing.
    pub fn arc_far(
        &self,
        c: (f64, f64),
        r: f64,
        a0: f64,
        span: f64,
        d: f64,
        (w, h): (f64, f64),
    ) -> bool {
        let arc = Arc::new(c, r, a0, span);
        let [x0, y0, x1, y1] = arc.bbox;
        // the border, from the arc's box (the map rectangle is convex)
        if x0 < d || y0 < d || x1 > w - d || y1 > h - d {
            return false;
        }
        let b = SIDE as f64;
        let clamp_x = |v: f64| ((v / b).floor().max(0.0) as usize).min(self.bw - 1);
        let clamp_y = |v: f64| ((v / b).floor().max(0.0) as usize).min(self.bh - 1);
        let (bx0, bx1) = (clamp_x(x0 - d), clamp_x(x1 + d));
        let (by0, by1) = (clamp_y(y0 - d), clamp_y(y1 + d));
        let d2 = d * d;
        // a box spanning several buckets is met once per bucket: the test is cheap and exact
        for by in by0..=by1 {
            for bx in bx0..=bx1 {
                let k = by * self.bw + bx;
                for &id in &self.items[self.start[k] as usize..self.start[k + 1] as usize] {
                    if arc.box_near(&self.boxes[id as usize], d, d2) {
                        return false;
                    }
                }
            }
        }
        true
    }
}

/// The bounding box `[x0, y0, x1, y1]` of the arc of radius `r` round `c` from angle `a0`
/// counter-clockwise over `span` (`0 ≤ span ≤ π`): from its ends and the axis angles it passes.
pub fn arc_box(c: (f64, f64), r: f64, a0: f64, span: f64) -> [f64; 4] {
    Arc::new(c, r, a0, span).bbox
}

/// An arc of a circle (see [`RectIndex::arc_far`]) with the angles every box test shares: its
/// ends and the axis angles it passes, and its bounding box.
struct Arc {
    c: (f64, f64),
    r: f64,
    a0: f64,
    span: f64,
    /// The arc's ends and the axis angles inside it (the first `n`).
    base: [f64; 6],
    n: usize,
    /// `[x0, y0, x1, y1]`.
    bbox: [f64; 4],
}

impl Arc {
    fn new(c: (f64, f64), r: f64, a0: f64, span: f64) -> Arc {
        let mut a = Arc {
            c,
            r,
            a0,
            span,
            base: [a0, a0 + span, 0.0, 0.0, 0.0, 0.0],
            n: 2,
            bbox: [
                f64::INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NEG_INFINITY,
            ],
        };
        for k in 0..4 {
            if let Some(t) = a.inside(k as f64 * std::f64::consts::FRAC_PI_2) {
                a.base[a.n] = t;
                a.n += 1;
            }
        }
        for i in 0..a.n {
            let p = a.at(a.base[i]);
            a.bbox = [
                a.bbox[0].min(p.0),
                a.bbox[1].min(p.1),
                a.bbox[2].max(p.0),
                a.bbox[3].max(p.1),
            ];
        }
        a
    }

    /// The angle `phi` (mod 2π) as an angle of the arc, when the arc passes it.
    #[inline]
    fn inside(&self, phi: f64) -> Option<f64> {
        let t = (phi - self.a0).rem_euclid(std::f64::consts::TAU);
        let t = if t >= std::f64::consts::TAU { 0.0 } else { t };
        (t <= self.span).then_some(self.a0 + t)
    }

    #[inline]
    fn at(&self, a: f64) -> (f64, f64) {
        (self.c.0 + self.r * a.cos(), self.c.1 + self.r * a.sin())
    }

    /// Whether some point of the arc is nearer than `d` (`d2 = d²`) to the box `bx`.
    fn box_near(&self, bx: &[f64; 4], d: f64, d2: f64) -> bool {
        // the box widened by d misses the arc's bounding box, or the whole circle: far
        if self.bbox[2] <= bx[0] - d
            || self.bbox[0] >= bx[2] + d
            || self.bbox[3] <= bx[1] - d
            || self.bbox[1] >= bx[3] + d
        {
            return false;
        }
        let rd = self.r + d;
        if point_box_d2(self.c, bx) >= rd * rd {
            return false;
        }
        let near = |a: f64| point_box_d2(self.at(a), bx) < d2;
        if self.base[..self.n].iter().any(|&a| near(a)) {
            return true;
        }
        if self.span == 0.0 {
            // one point: every other candidate angle is that point or outside the arc
            return false;
        }
        let (cx, cy) = self.c;
        for (qx, qy) in [
            (bx[0], bx[1]),
            (bx[2], bx[1]),
            (bx[0], bx[3]),
            (bx[2], bx[3]),
        ] {
            if let Some(a) = self.inside((qy - cy).atan2(qx - cx))
                && near(a)
            {
                return true;
            }
        }
        for x in [bx[0], bx[2]] {
            let u = (x - cx) / self.r;
            if u.abs() <= 1.0 {
                let a = u.acos();
                if self.inside(a).is_some_and(near) || self.inside(-a).is_some_and(near) {
                    return true;
                }
            }
        }
        for y in [bx[1], bx[3]] {
            let u = (y - cy) / self.r;
            if u.abs() <= 1.0 {
                let a = u.asin();
                if self.inside(a).is_some_and(near)
                    || self.inside(std::f64::consts::PI - a).is_some_and(near)
                {
                    return true;
                }
            }
        }
        false
    }
}

/// Squared distance from `p` to the box `bx` (0 inside).
#[inline]
fn point_box_d2(p: (f64, f64), bx: &[f64; 4]) -> f64 {
    let dx = (bx[0] - p.0).max(p.0 - bx[2]).max(0.0);
    let dy = (bx[1] - p.1).max(p.1 - bx[3]).max(0.0);
    dx * dx + dy * dy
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
