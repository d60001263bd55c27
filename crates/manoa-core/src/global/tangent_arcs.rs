//! Where a corner circle of the tangent graph (`global::tangent`) keeps its clearance: the
//! angles of its exterior quadrant arc that come nearer than `d` to a blocked square or the map
//! border, computed once per circle as intervals, so that each later test of a piece of the arc
//! is a look-up instead of a pass over the blocked rectangles nearby.
//!
//! A point is nearer than `d` to an axis-aligned box exactly when it lies in the box widened by
//! `d` along x, or along y, or in the disc of radius `d` round one of the box's corners. On a
//! quadrant arc (the quadrants are axis-aligned) both coordinates are monotone, so the arc meets
//! each widened box in one interval of angles; it meets a disc in one interval (the law of
//! cosines). The outside of the map counts as four large boxes.
//!
//! The intervals are computed with trigonometric functions, whose rounding can move an end by
//! up to about 1e-8 rad (near a tangency, `acos` of a value near ±1). So a test answers only when
//! the piece keeps [`MARGIN`] from every end: clear when it is that far from every interval
//! widened by the margin, blocked when it overlaps an interval narrowed by it. Otherwise — the
//! piece's end within the margin of an interval's end, which a tangency makes rare — the caller
//! runs the exact test ([`super::tangent::arc_clear`]), so every answer is the exact test's.

use crate::grid::GridMap;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// Angular margin (radians) within which an interval's end is not trusted.
const MARGIN: f64 = 1e-7;

/// Slack (grid units, or relative for a cosine) by which a box counts as near: a box exactly
/// `d` away touches the arc, and the exact test, whose rounding may call that a contact, decides.
const SLACK: f64 = 1e-9;

/// The blocked angles of one corner circle's quadrant arc, relative to the quadrant's start
/// (`[0, π/2]`), as intervals widened (`maybe`) and narrowed (`sure`) by [`MARGIN`].
#[derive(Debug, Clone, Default)]
pub(crate) struct ArcSet {
    maybe: Vec<(f64, f64)>,
    sure: Vec<(f64, f64)>,
}

impl ArcSet {
    /// The blocked angles of the arc of radius `r` round the grid point `c`, over the quadrant
    /// `[q·π/2, (q + 1)·π/2]`, at clearance `d` (grid units), from the blocked rectangles within
    /// `r + d` of `c` and the map border.
    pub(crate) fn new(map: &GridMap, c: (f64, f64), r: f64, q: u8, d: f64) -> ArcSet {
        let mut set = ArcSet {
            maybe: Vec::with_capacity(16),
            sure: Vec::with_capacity(16),
        };
        // the quadrant arc's box, widened by d: a box that misses it is farther than d
        let (sx, sy) = [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)][q as usize & 3];
        let (ex, ey) = (c.0 + sx * r, c.1 + sy * r);
        // (widened a little: a box exactly `d` away is a touch, which the exact test decides)
        let dz = d + SLACK;
        let zone = [
            c.0.min(ex) - dz,
            c.1.min(ey) - dz,
            c.0.max(ex) + dz,
            c.1.max(ey) + dz,
        ];
        let index = map.distance_field().blocked_rect_index();
        let (w, h) = (map.width() as f64, map.height() as f64);
        const BIG: f64 = 1e9;
        let border = [
            [-BIG, -BIG, 0.0, h + BIG],
            [w, -BIG, w + BIG, h + BIG],
            [-BIG, -BIG, w + BIG, 0.0],
            [-BIG, h, w + BIG, h + BIG],
        ];
        for bx in index.boxes_near(zone[0], zone[1], zone[2], zone[3]) {
            if bx[0] >= zone[2] || bx[2] <= zone[0] || bx[1] >= zone[3] || bx[3] <= zone[1] {
                continue;
            }
            // A box in the closed quadrant opposite the arc's (the circle's own box, at a
            // convex corner) is nearest to every arc point at `c`: `r > d` away.
            let behind_x = if sx > 0.0 { bx[2] <= c.0 } else { bx[0] >= c.0 };
            let behind_y = if sy > 0.0 { bx[3] <= c.1 } else { bx[1] >= c.1 };
            if !(behind_x && behind_y) {
                set.add_box(c, r, q, d, bx);
            }
        }
        for bx in &border {
            set.add_box(c, r, q, d, bx);
        }
        set.maybe = merge(std::mem::take(&mut set.maybe));
        set.sure = merge(std::mem::take(&mut set.sure));
        set
    }

    /// Whether the piece `[lo, hi]` of the arc (relative angles, `0 ≤ lo ≤ hi ≤ π/2`) keeps the
    /// clearance: `Some` when the intervals decide it, `None` when an end is too near to tell.
    pub(crate) fn piece(&self, lo: f64, hi: f64) -> Option<bool> {
        if self.sure.iter().any(|&(a, b)| a <= hi && b >= lo) {
            return Some(false);
        }
        if self.maybe.iter().all(|&(a, b)| a > hi || b < lo) {
            return Some(true);
        }
        None
    }

    /// Adds the angles where the arc comes nearer than `d` to the box `bx` (`[x0, y0, x1, y1]`).
    fn add_box(&mut self, c: (f64, f64), r: f64, q: u8, d: f64, bx: &[f64; 4]) {
        let [x0, y0, x1, y1] = *bx;
        // far: every arc point is within r of c
        let dx = (x0 - c.0).max(c.0 - x1).max(0.0);
        let dy = (y0 - c.1).max(c.1 - y1).max(0.0);
        let reach = r + d + SLACK;
        if dx * dx + dy * dy >= reach * reach {
            return;
        }
        // the box widened along x, then along y
        for (xa, ya, xb, yb) in [(x0 - d, y0, x1 + d, y1), (x0, y0 - d, x1, y1 + d)] {
            let (tx0, tx1) = level(Axis::X, q, (xa - c.0) / r, (xb - c.0) / r);
            let (ty0, ty1) = level(Axis::Y, q, (ya - c.1) / r, (yb - c.1) / r);
            self.add(tx0.max(ty0), tx1.min(ty1));
        }
        // the discs round the corners
        for (qx, qy) in [(x0, y0), (x1, y0), (x0, y1), (x1, y1)] {
            let (ex, ey) = (qx - c.0, qy - c.1);
            let dist = (ex * ex + ey * ey).sqrt();
            if dist >= reach || dist == 0.0 {
                // out of reach, or the circle's own corner (every point is r > d from it)
                continue;
            }
            let k = (r * r + dist * dist - d * d) / (2.0 * r * dist);
            if k >= 1.0 + SLACK {
                continue;
            }
            let alpha = if k <= -1.0 { PI } else { k.min(1.0).acos() };
            let mid = ey.atan2(ex) - q as f64 * FRAC_PI_2;
            for shift in [-TAU, 0.0, TAU] {
                let m = mid + shift;
                self.add((m - alpha).max(0.0), (m + alpha).min(FRAC_PI_2));
            }
        }
    }

    /// Whether the intervals surely blocked cover the whole quadrant arc but its ends' margins,
    /// `[MARGIN, π/2 − MARGIN]`, without a gap (the caller tests the two end pieces exactly).
    pub(crate) fn blocked_inside(&self) -> bool {
        let mut sure = self.sure.clone();
        sure.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
        let mut reach = MARGIN;
        for (a, b) in sure {
            if a > reach {
                return false;
            }
            reach = reach.max(b);
        }
        reach >= FRAC_PI_2 - MARGIN
    }

    /// The width (radians) of the end pieces that [`ArcSet::blocked_inside`] leaves out.
    pub(crate) const END: f64 = MARGIN;

    /// Adds the blocked interval `[a, b]` (possibly empty, `a > b`), clipped to the quadrant.
    fn add(&mut self, a: f64, b: f64) {
        if b - a > -2.0 * MARGIN && a <= FRAC_PI_2 + MARGIN && b >= -MARGIN {
            self.maybe.push((a - MARGIN, b + MARGIN));
        }
        if b - a > 2.0 * MARGIN {
            let (a, b) = (a.max(0.0) + MARGIN, b.min(FRAC_PI_2) - MARGIN);
            if a <= b {
                self.sure.push((a, b));
            }
        }
    }
}

#[derive(Clone, Copy)]
enum Axis {
    X,
    Y,
}

/// The relative angles `t ∈ [0, π/2]` where the arc's coordinate along `axis`, divided by `r`
/// and taken from the centre, lies between `lo` and `hi`: on quadrant `q` that coordinate is
/// `cos(qπ/2 + t)` (x) or `sin(qπ/2 + t)` (y), which is `±cos t` or `±sin t`, monotone in `t`.
/// Empty as `(a, b)` with `a > b`.
fn level(axis: Axis, q: u8, lo: f64, hi: f64) -> (f64, f64) {
    // the coordinate as `sign · f(t)`, f = cos or sin
    let (cosine, sign) = match (axis, q) {
        (Axis::X, 0) => (true, 1.0),
        (Axis::X, 1) => (false, -1.0),
        (Axis::X, 2) => (true, -1.0),
        (Axis::X, _) => (false, 1.0),
        (Axis::Y, 0) => (false, 1.0),
        (Axis::Y, 1) => (true, 1.0),
        (Axis::Y, 2) => (false, -1.0),
        (Axis::Y, _) => (true, -1.0),
    };
    // f(t) ∈ (flo, fhi)
    let (flo, fhi) = if sign > 0.0 { (lo, hi) } else { (-hi, -lo) };
    // (a range that only touches [0, 1] gives a point, which the margins make undecided)
    if fhi < -1e-12 || flo > 1.0 + 1e-12 {
        return (1.0, 0.0);
    }
    let (flo, fhi) = (flo.max(0.0), fhi.min(1.0));
    if cosine {
        // cos decreases from 1 to 0
        (fhi.acos(), flo.acos())
    } else {
        // sin increases from 0 to 1
        (flo.asin(), fhi.asin())
    }
}

/// The union of `v`'s intervals, sorted, overlapping ones merged.
fn merge(mut v: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    // (unstable: intervals with the same start merge to the same union in either order)
    v.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(v.len());
    for (a, b) in v {
        match out.last_mut() {
            Some(last) if a <= last.1 => last.1 = last.1.max(b),
            _ => out.push((a, b)),
        }
    }
    out
}
