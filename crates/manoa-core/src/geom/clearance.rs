//! Segment clearance: the segment keeps a safety distance `d` from every blocked square and
//! from the map border (squared distances compared; only cells near the segment are scanned,
//! after quick accepts from the map's distance field).

use super::Point;
use super::segment::{in_bounds, segment_valid};
use crate::grid::GridMap;

/// Whether the point `p` (grid units) has clearance ≥ `d` (grid units): it lies in the free
/// space and its distance to every blocked square and to the map border is at least `d`.
/// `d = 0` means [`super::point_in_free_space`]; a negative or NaN `d` gives `false`.
///
/// ```
/// use manoa_core::{GridMap, geom::point_clear};
/// let m = GridMap::from_ascii(&["...", "...", "..."]).unwrap();
/// assert!(point_clear(&m, (1.5, 1.5), 1.5));
/// assert!(!point_clear(&m, (1.5, 1.5), 1.6));
/// ```
pub fn point_clear(map: &GridMap, p: Point, d: f64) -> bool {
    if d.is_nan() || d < 0.0 {
        return false;
    }
    if d == 0.0 {
        return super::point_in_free_space(map, p);
    }
    if !in_bounds(map, p) {
        return false;
    }
    map.distance_field().clearance_capped(map, p.0, p.1, d) >= d
}

/// Whether the segment `p → q` (grid units) keeps the safety distance `d` (grid units): its
/// distance to every blocked square and to the map border is ≥ `d`. `d = 0` is exactly
/// [`segment_valid`]; a negative or NaN `d` gives `false`.
///
/// ```
/// use manoa_core::{GridMap, geom::segment_clear};
/// let m = GridMap::from_ascii(&[".....", "..#..", "....."]).unwrap();
/// // passes 0.5 above the blocked cell (its top edge is y = 2)
/// assert!(segment_clear(&m, (0.5, 2.5), (4.5, 2.5), 0.5));
/// assert!(!segment_clear(&m, (0.5, 2.5), (4.5, 2.5), 0.51));
/// assert!(segment_clear(&m, (0.5, 2.5), (4.5, 2.5), 0.0));
/// ```
pub fn segment_clear(map: &GridMap, p: Point, q: Point, d: f64) -> bool {
    if d.is_nan() || d < 0.0 {
        return false;
    }
    if d == 0.0 {
        return segment_valid(map, p, q);
    }
    let (w, h) = (map.width() as f64, map.height() as f64);
    // The map rectangle is convex: the endpoints' border distances bound the segment's.
    for r in [p, q] {
        if !(r.0 >= d && r.1 >= d && r.0 <= w - d && r.1 <= h - d) {
            return false;
        }
    }
    // A segment that enters a blocked interior (or squeezes) is rejected cheaply; afterwards
    // it meets no blocked square's interior, so the vertex formula of the distance is exact.
    if !segment_valid(map, p, q) {
        return false;
    }
    let len = ((q.0 - p.0).powi(2) + (q.1 - p.1).powi(2)).sqrt();
    piece_clear(map, p, q, len, 0.0, 1.0, d)
}

/// [`segment_clear`] for `d > 0` by the blocked rectangles near the segment
/// ([`crate::grid::DistanceField::blocked_rect_index`]) instead of a scan of the cells near it:
/// the same predicate (squared distances to the blocked squares, whose union the rectangles
/// cover, and to the border), faster for long segments that run close to walls. `d ≤ 0` or NaN
/// defers to [`segment_clear`].
pub fn segment_clear_rects(map: &GridMap, p: Point, q: Point, d: f64) -> bool {
    if d.is_nan() || d <= 0.0 {
        return segment_clear(map, p, q, d);
    }
    let (w, h) = (map.width() as f64, map.height() as f64);
    for r in [p, q] {
        if !(r.0 >= d && r.1 >= d && r.0 <= w - d && r.1 <= h - d) {
            return false;
        }
    }
    map.distance_field()
        .blocked_rect_index()
        .segment_far(p, q, d)
}

/// Clearance of the piece `t ∈ [t0, t1]` of `p → q`: quick accept from the distance field's
/// per-cell lower bound at the piece's midpoint, bisection, then an exact band scan.
fn piece_clear(map: &GridMap, p: Point, q: Point, len: f64, t0: f64, t1: f64, d: f64) -> bool {
    let tm = 0.5 * (t0 + t1);
    let m = (p.0 + tm * (q.0 - p.0), p.1 + tm * (q.1 - p.1));
    let half = 0.5 * (t1 - t0) * len;
    if let Some((i, j)) = cell_of(map, m)
        && map.distance_field().cell_lower_bound(i, j) - half >= d
    {
        return true;
    }
    if (t1 - t0) * len <= 2.0 {
        return band_scan(map, p, q, t0, t1, d);
    }
    piece_clear(map, p, q, len, t0, tm, d) && piece_clear(map, p, q, len, tm, t1, d)
}

fn cell_of(map: &GridMap, m: Point) -> Option<(usize, usize)> {
    if !in_bounds(map, m) {
        return None;
    }
    Some((
        (m.0.floor() as usize).min(map.width() - 1),
        (m.1.floor() as usize).min(map.height() - 1),
    ))
}

/// Scans, row by row, the blocked cells within `d` of the piece `t ∈ [t0, t1]` of `p → q`
/// and compares each one's squared distance to the whole segment with `d²`.
fn band_scan(map: &GridMap, p: Point, q: Point, t0: f64, t1: f64, d: f64) -> bool {
    const SLACK: f64 = 1e-7; // widens the scanned region only; the test itself is exact
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let a = (p.0 + t0 * dx, p.1 + t0 * dy);
    let b = (p.0 + t1 * dx, p.1 + t1 * dy);
    let (w, h) = (map.width() as i64, map.height() as i64);
    let d2 = d * d;
    let ylo = a.1.min(b.1) - d - SLACK;
    let yhi = a.1.max(b.1) + d + SLACK;
    let j0 = (ylo.floor() as i64).max(0);
    let j1 = (yhi.ceil() as i64 - 1).min(h - 1);
    let pad = map.padded();
    for j in j0..=j1 {
        // x-range of the piece where y ∈ [j − d, j + 1 + d].
        let (lo, hi) = (j as f64 - d - SLACK, (j + 1) as f64 + d + SLACK);
        let (xa, xb) = if a.1 == b.1 {
            (a.0.min(b.0), a.0.max(b.0))
        } else {
            let (ta, tb) = ((lo - a.1) / (b.1 - a.1), (hi - a.1) / (b.1 - a.1));
            let (ta, tb) = (ta.min(tb).max(0.0), ta.max(tb).min(1.0));
            if ta > tb {
                continue;
            }
            let x0 = a.0 + ta * (b.0 - a.0);
            let x1 = a.0 + tb * (b.0 - a.0);
            (x0.min(x1), x0.max(x1))
        };
        let i0 = ((xa - d - SLACK).floor() as i64).max(0);
        let i1 = ((xb + d + SLACK).ceil() as i64 - 1).min(w - 1);
        if i0 > i1 {
            continue;
        }
        let row = map.padded_index(0, j);
        for i in i0..=i1 {
            if pad[row + i as usize] && seg_box_d2(p, q, i as f64, j as f64) < d2 {
                return false;
            }
        }
    }
    true
}

/// Squared distance from the segment `p → q` to the unit square with lower-left corner
/// `(x, y)`, valid when the segment does not enter the square's interior.
#[inline]
fn seg_box_d2(p: Point, q: Point, x: f64, y: f64) -> f64 {
    let pb = |r: Point| {
        let ex = (x - r.0).max(r.0 - (x + 1.0)).max(0.0);
        let ey = (y - r.1).max(r.1 - (y + 1.0)).max(0.0);
        ex * ex + ey * ey
    };
    let mut best = pb(p).min(pb(q));
    for c in [(x, y), (x + 1.0, y), (x, y + 1.0), (x + 1.0, y + 1.0)] {
        best = best.min(point_seg_d2(c, p, q));
    }
    best
}

/// Squared distance from `c` to the segment `p → q`.
#[inline]
pub(crate) fn point_seg_d2(c: Point, p: Point, q: Point) -> f64 {
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let l2 = dx * dx + dy * dy;
    let t = if l2 > 0.0 {
        (((c.0 - p.0) * dx + (c.1 - p.1) * dy) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (ex, ey) = (p.0 + t * dx - c.0, p.1 + t * dy - c.1);
    ex * ex + ey * ey
}
