//! The sector rule at a grid vertex: how a path may turn (or pass straight) at a vertex
//! without squeezing between blocked cells.

use super::Point;
use crate::grid::GridMap;

/// Direction class of a non-zero vector: 0 = +x axis, 1 = open NE quadrant, 2 = +y axis,
/// 3 = NW, 4 = −x axis, 5 = SW, 6 = −y axis, 7 = SE.
#[inline]
fn class(x: f64, y: f64) -> u8 {
    match (x > 0.0, x < 0.0, y > 0.0, y < 0.0) {
        (true, _, false, false) => 0,
        (true, _, true, _) => 1,
        (false, false, true, _) => 2,
        (_, true, true, _) => 3,
        (_, true, false, false) => 4,
        (_, true, _, true) => 5,
        (false, false, _, true) => 6,
        _ => 7,
    }
}

/// The sector rule at a vertex whose four quadrant cells are free or not
/// (`free = [NE, NW, SW, SE]`), between the ray `a` (pointing back along the incoming path) and
/// the ray `b` (along the outgoing path). `cross_sign` is the sign of `a × b`.
///
/// Going round the vertex from `a` to `b` counter-clockwise or clockwise, every quadrant whose
/// open 90° sector meets the open arc must be free, for at least one of the two senses. A zero
/// ray (degenerate input) imposes nothing.
///
/// ```
/// use manoa_core::geom::sector_ok;
/// // straight diagonal pass SW → NE with NE, SW free: needs NW or SE free
/// assert!(sector_ok([true, false, true, true], (-1.0, -1.0), (1.0, 1.0), 0.0));
/// assert!(!sector_ok([true, false, true, false], (-1.0, -1.0), (1.0, 1.0), 0.0));
/// ```
pub fn sector_ok(free: [bool; 4], a: Point, b: Point, cross_sign: f64) -> bool {
    if (a.0 == 0.0 && a.1 == 0.0) || (b.0 == 0.0 && b.1 == 0.0) {
        return true;
    }
    let ca = class(a.0, a.1);
    let cb = class(b.0, b.1);
    ccw_ok(free, ca, cb, cross_sign) || ccw_ok(free, cb, ca, -cross_sign)
}

/// Counter-clockwise sweep from class `ca` to class `cb`; `cr` = sign of `a × b`.
#[inline]
fn ccw_ok(free: [bool; 4], ca: u8, cb: u8, cr: f64) -> bool {
    if ca == cb {
        if ca.is_multiple_of(2) || cr == 0.0 {
            return true; // the same ray: empty arc
        }
        if cr > 0.0 {
            return free[(ca / 2) as usize]; // a short arc inside one quadrant
        }
        return free.iter().all(|&f| f); // all the way round
    }
    let mut c = ca;
    loop {
        if c % 2 == 1 && !free[(c / 2) as usize] {
            return false;
        }
        if c == cb {
            return true;
        }
        c = (c + 1) % 8;
    }
}

/// Whether a polyline bending at `v` (coming from `prev`, going on to `next`) satisfies the
/// sector rule at `v`. Always true when `v` is not a grid vertex (both coordinates integers).
///
/// ```
/// use manoa_core::{GridMap, geom::bend_ok};
/// // pinch at (1, 1): blocked NW and SE cells
/// let m = GridMap::from_ascii(&["#.", ".#"]).unwrap();
/// assert!(!bend_ok(&m, (0.5, 0.5), (1.0, 1.0), (1.5, 1.5))); // squeezes
/// assert!(bend_ok(&m, (0.5, 0.5), (1.0, 1.0), (0.5, 0.8)));  // touches and returns
/// ```
pub fn bend_ok(map: &GridMap, prev: Point, v: Point, next: Point) -> bool {
    if v.0.floor() != v.0 || v.1.floor() != v.1 || !v.0.is_finite() || !v.1.is_finite() {
        return true;
    }
    let (x, y) = (v.0 as i64, v.1 as i64);
    let free = [
        !map.is_blocked(x, y),
        !map.is_blocked(x - 1, y),
        !map.is_blocked(x - 1, y - 1),
        !map.is_blocked(x, y - 1),
    ];
    if free.iter().all(|&f| f) {
        return true;
    }
    let a = (prev.0 - v.0, prev.1 - v.1);
    let b = (next.0 - v.0, next.1 - v.1);
    let cr = robust::orient2d(
        robust::Coord { x: v.0, y: v.1 },
        robust::Coord {
            x: prev.0,
            y: prev.1,
        },
        robust::Coord {
            x: next.0,
            y: next.1,
        },
    );
    sector_ok(free, a, b, cr)
}
