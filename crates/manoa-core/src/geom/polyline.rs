//! Polylines: every segment valid (or clear) and no squeezing at bends on grid vertices.

use super::Point;
use super::clearance::segment_clear;
use super::sector::bend_ok;

use crate::grid::GridMap;

/// Whether the polyline `pts` (grid units) is valid under the no-squeezing rule: each segment
/// is valid ([`super::segment_valid`]) and at every interior node on a grid vertex the sector
/// rule holds between the incoming and outgoing directions ([`super::bend_ok`]). Repeated
/// consecutive points are ignored. An empty polyline is invalid; a single point is valid when
/// it lies in the free space.
///
/// ```
/// use manoa_core::{GridMap, geom::polyline_valid};
/// let m = GridMap::from_ascii(&["#.", ".#"]).unwrap();
/// // each segment is fine, but the bend at the pinch vertex (1, 1) squeezes through it
/// assert!(!polyline_valid(&m, &[(0.5, 0.2), (1.0, 1.0), (1.5, 1.8)]));
/// assert!(polyline_valid(&m, &[(0.5, 0.2), (1.0, 1.0), (0.2, 0.5)]));
/// ```
pub fn polyline_valid(map: &GridMap, pts: &[Point]) -> bool {
    polyline_clear(map, pts, 0.0)
}

/// Length of the polyline `pts` (the sum of its segments; 0 for fewer than two points).
///
/// ```
/// use manoa_core::geom::polyline_length;
/// assert_eq!(polyline_length(&[(0.0, 0.0), (3.0, 4.0), (3.0, 5.0)]), 6.0);
/// ```
pub fn polyline_length(pts: &[Point]) -> f64 {
    pts.windows(2).map(|w| super::point_dist(w[0], w[1])).sum()
}

/// Whether the polyline `pts` (grid units) keeps the safety distance `d` (grid units): every
/// segment passes [`super::segment_clear`]; with `d = 0` this is [`polyline_valid`]. (With
/// `d > 0` no node touches an obstacle, so the bend rule holds by itself.)
pub fn polyline_clear(map: &GridMap, pts: &[Point], d: f64) -> bool {
    polyline_clear_by(map, pts, d, segment_clear)
}

/// [`polyline_clear`] with each segment tested by [`super::segment_clear_rects`] (the blocked
/// rectangles near it): the same predicate, faster for many short segments beside a wall (an
/// arc's polygon).
pub fn polyline_clear_rects(map: &GridMap, pts: &[Point], d: f64) -> bool {
    polyline_clear_by(map, pts, d, super::segment_clear_rects)
}

fn polyline_clear_by(
    map: &GridMap,
    pts: &[Point],
    d: f64,
    segment_clear: fn(&GridMap, Point, Point, f64) -> bool,
) -> bool {
    let Some(&first) = pts.first() else {
        return false;
    };
    if pts.len() == 1 {
        return super::point_clear(map, first, d);
    }
    let mut prev: Option<Point> = None;
    let mut cur = first;
    for &next in &pts[1..] {
        if next == cur {
            continue;
        }
        if !segment_clear(map, cur, next, d) {
            return false;
        }
        if d == 0.0
            && let Some(pv) = prev
            && !bend_ok(map, pv, cur, next)
        {
            return false;
        }
        prev = Some(cur);
        cur = next;
    }
    if prev.is_none() {
        return super::point_clear(map, first, d); // all points equal
    }
    true
}
