//! Our refinement (beyond the paper): move waypoints off cell centres onto convex obstacle
//! corners (offset by the clearance), re-simplify, and repeat until no improvement.

use crate::geom::{self, Point};
use crate::global::{convex_corners, simplify_grid};
use crate::grid::GridMap;

/// Convex corners by vertex, with the point a waypoint may take there.
pub struct CornerIndex {
    w: i64,
    h: i64,
    at: Vec<Option<Point>>,
}

impl CornerIndex {
    /// The convex corners of `map` ([`convex_corners`]), each moved away from its blocked cell
    /// along the diagonal by the clearance `d` (grid units), so that the point keeps `d` from
    /// that cell (other obstacles are checked when a segment is tested).
    pub fn new(map: &GridMap, d: f64) -> CornerIndex {
        let (w, h) = (map.width() as i64, map.height() as i64);
        let mut at = vec![None; ((w + 1) * (h + 1)) as usize];
        let t = if d > 0.0 {
            d * (1.0 + 1e-9) + 1e-12
        } else {
            0.0
        };
        let s = t / std::f64::consts::SQRT_2;
        for c in convex_corners(map) {
            // away from the blocked quadrant (0 NE, 1 NW, 2 SW, 3 SE)
            let (ux, uy) = match c.quadrant {
                0 => (-1.0, -1.0),
                1 => (1.0, -1.0),
                2 => (1.0, 1.0),
                _ => (-1.0, 1.0),
            };
            let p = (c.at.0 + ux * s, c.at.1 + uy * s);
            let (x, y) = (c.at.0 as i64, c.at.1 as i64);
            at[(y * (w + 1) + x) as usize] = Some(p);
        }
        CornerIndex { w, h, at }
    }

    /// The corner points whose vertex lies within Chebyshev distance `r` of `p`.
    fn near(&self, p: Point, r: i64, out: &mut Vec<Point>) {
        out.clear();
        let (cx, cy) = (p.0.round() as i64, p.1.round() as i64);
        for y in (cy - r).max(0)..=(cy + r).min(self.h) {
            for x in (cx - r).max(0)..=(cx + r).min(self.w) {
                if let Some(q) = self.at[(y * (self.w + 1) + x) as usize] {
                    out.push(q);
                }
            }
        }
    }
}

#[inline]
fn dist(a: Point, b: Point) -> f64 {
    (a.0 - b.0).hypot(a.1 - b.1)
}

/// Whether the window `pts[lo..=hi]` keeps the clearance (segments and, at `d = 0`, bends).
fn window_ok(map: &GridMap, pts: &[Point], lo: usize, hi: usize, d: f64) -> bool {
    geom::polyline_clear(map, &pts[lo..=hi], d)
}

/// Refines a valid polyline (grid units): each interior waypoint in turn moves to the corner
/// point within `radius` cells that shortens its two segments most while the path around it
/// stays valid with clearance `d` ([`geom::polyline_clear`] on the changed window, which
/// checks every changed segment with [`geom::segment_clear`]); then [`simplify_grid`]; repeated
/// until the length stops decreasing (at most `max_rounds`). A valid input gives a valid
/// output that is never longer.
pub fn refine(
    map: &GridMap,
    index: &CornerIndex,
    pts: &[Point],
    d: f64,
    radius: i64,
    max_rounds: usize,
) -> Vec<Point> {
    let mut cur = pts.to_vec();
    let mut buf = Vec::new();
    let length = |p: &[Point]| p.windows(2).map(|s| dist(s[0], s[1])).sum::<f64>();
    let mut best_len = length(&cur);
    for _ in 0..max_rounds {
        for k in 1..cur.len().saturating_sub(1) {
            let (a, b) = (cur[k - 1], cur[k + 1]);
            let mut best = dist(a, cur[k]) + dist(cur[k], b);
            let mut choice = None;
            index.near(cur[k], radius, &mut buf);
            for &q in &buf {
                let l = dist(a, q) + dist(q, b);
                if l < best - 1e-12 {
                    let old = cur[k];
                    cur[k] = q;
                    let lo = k.saturating_sub(2);
                    let hi = (k + 2).min(cur.len() - 1);
                    if window_ok(map, &cur, lo, hi, d) {
                        best = l;
                        choice = Some(q);
                    }
                    cur[k] = old;
                }
            }
            if let Some(q) = choice {
                cur[k] = q;
            }
        }
        cur = simplify_grid(map, &cur, d);
        let l = length(&cur);
        if l < best_len - 1e-12 {
            best_len = l;
        } else {
            break;
        }
    }
    cur
}
