//! The exact segment test (no squeezing), by a cell-to-cell walk (Amanatides–Woo).
//!
//! Decisions "which grid line is crossed next / exactly through a vertex" are orientation
//! tests of the segment against a grid vertex: exact with `robust::orient2d` for any `f64`
//! points, and exact in plain integer arithmetic for points on the half grid (doubled
//! coordinates), which is the fast path. Axis-aligned segments are handled by exact `f64`
//! comparisons. No epsilons anywhere.

use super::Point;
use super::round;
use crate::grid::GridMap;

/// Whether `p` lies in the map and in the union of the closed free cells.
///
/// ```
/// use manoa_core::{GridMap, geom::point_in_free_space};
/// let m = GridMap::from_ascii(&[".#"]).unwrap();
/// assert!(point_in_free_space(&m, (1.0, 0.5))); // on the edge of the free cell
/// assert!(!point_in_free_space(&m, (1.5, 0.5)));
/// assert!(!point_in_free_space(&m, (f64::NAN, 0.5)));
/// ```
pub fn point_in_free_space(map: &GridMap, p: Point) -> bool {
    if !in_bounds(map, p) {
        return false;
    }
    let (i0, i1) = cell_range_1d(p.0);
    let (j0, j1) = cell_range_1d(p.1);
    for j in j0..=j1 {
        for i in i0..=i1 {
            if !map.is_blocked(i, j) {
                return true;
            }
        }
    }
    false
}

/// Cells whose closed extent contains coordinate `c` along one axis.
#[inline]
fn cell_range_1d(c: f64) -> (i64, i64) {
    let f = round::floor(c);
    if f == c {
        (c as i64 - 1, c as i64)
    } else {
        (f as i64, f as i64)
    }
}

/// Whether `p` is finite and inside the closed map rectangle.
#[inline]
pub(crate) fn in_bounds(map: &GridMap, p: Point) -> bool {
    p.0 >= 0.0 && p.1 >= 0.0 && p.0 <= map.width() as f64 && p.1 <= map.height() as f64
}

/// Whether both coordinates of `p` are multiples of ½ (cell centres, corners, edge midpoints).
#[inline]
pub fn is_half_grid(p: Point) -> bool {
    let (a, b) = (2.0 * p.0, 2.0 * p.1);
    round::is_integral(a) && round::is_integral(b) && a.abs() < 1e15 && b.abs() < 1e15
}

/// Whether the segment `p → q` (grid units) is valid under the no-squeezing rule.
///
/// Decomposing the segment at its crossings of grid lines:
/// - every open piece inside a cell interior lies in a free cell;
/// - every open piece along a grid edge has at least one free cell beside that edge;
/// - every grid vertex passed through in the segment's interior satisfies the sector rule
///   ([`super::sector_ok`]): for a diagonal pass the two cells on the path are free and at
///   least one of the two side cells is free; for a pass along a grid line both cells on one
///   side are free;
/// - the endpoints lie in the map and in the closed free space.
///
/// Uses the exact integer fast path when all four coordinates are on the half grid and the
/// exact robust path otherwise; both give the same answer.
///
/// ```
/// use manoa_core::{GridMap, geom::segment_valid};
/// let m = GridMap::from_ascii(&["...", "#.#", "..."]).unwrap();
/// // along the grid line x = 1 between a blocked cell (left) and a free one (right): fine
/// assert!(segment_valid(&m, (1.0, 0.5), (1.0, 2.5)));
/// // a horizontal pass along y = 1 with blocked cells on both sides at the start: rejected
/// let n = GridMap::from_ascii(&["#..", "#.."]).unwrap();
/// assert!(!segment_valid(&n, (0.0, 1.0), (2.0, 1.0)));
/// ```
#[inline]
pub fn segment_valid(map: &GridMap, p: Point, q: Point) -> bool {
    if is_half_grid(p) && is_half_grid(q) {
        segment_valid_half_grid(map, p, q)
    } else {
        segment_valid_general(map, p, q)
    }
}

/// [`segment_valid`] with the exact robust orientation test (any `f64` points).
pub fn segment_valid_general(map: &GridMap, p: Point, q: Point) -> bool {
    walk(map, p, q, |x, y| {
        let o = robust::orient2d(
            robust::Coord { x: p.0, y: p.1 },
            robust::Coord { x: q.0, y: q.1 },
            robust::Coord {
                x: x as f64,
                y: y as f64,
            },
        );
        if o > 0.0 {
            1
        } else if o < 0.0 {
            -1
        } else {
            0
        }
    })
}

/// [`segment_valid`] for points on the half grid, in exact integer arithmetic on doubled
/// coordinates. For points off the half grid it falls back to [`segment_valid_general`].
pub fn segment_valid_half_grid(map: &GridMap, p: Point, q: Point) -> bool {
    if !(is_half_grid(p) && is_half_grid(q)) {
        return segment_valid_general(map, p, q);
    }
    let (px, py) = ((2.0 * p.0) as i64, (2.0 * p.1) as i64);
    let (dx, dy) = ((2.0 * q.0) as i64 - px, (2.0 * q.1) as i64 - py);
    walk(map, p, q, |x, y| {
        (dx * (2 * y - py) - dy * (2 * x - px)).signum()
    })
}

/// Reads a padded flag; anything out of the storage counts as blocked.
#[inline(always)]
fn blocked_at(pad: &[bool], k: usize) -> bool {
    match pad.get(k) {
        Some(&b) => b,
        None => true,
    }
}

/// The walk shared by both orientation oracles. `orient(x, y)` is the sign of
/// `orient2d(p, q, (x, y))` (positive: the vertex lies left of `p → q`).
#[inline(always)]
fn walk(map: &GridMap, p: Point, q: Point, orient: impl Fn(i64, i64) -> i64) -> bool {
    if !(in_bounds(map, p) && in_bounds(map, q)) {
        return false;
    }
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    if dx == 0.0 && dy == 0.0 {
        return point_in_free_space(map, p);
    }
    let pad = map.padded();
    let stride = map.stride();
    if dy == 0.0 {
        let (a, b) = if dx > 0.0 { (p.0, q.0) } else { (q.0, p.0) };
        return axis_run(map, pad, a, b, p.1, 1, stride);
    }
    if dx == 0.0 {
        let (a, b) = if dy > 0.0 { (p.1, q.1) } else { (q.1, p.1) };
        return axis_run(map, pad, a, b, p.0, stride, 1);
    }
    let sx: i64 = if dx > 0.0 { 1 } else { -1 };
    let sy: i64 = if dy > 0.0 { 1 } else { -1 };
    let s = sx * sy;
    // The cell entered just after p and the cell left just before q.
    let first = |c: f64, sgn: i64| -> i64 {
        if sgn > 0 {
            round::floor(c) as i64
        } else {
            round::ceil(c) as i64 - 1
        }
    };
    let last = |c: f64, sgn: i64| -> i64 {
        if sgn > 0 {
            round::ceil(c) as i64 - 1
        } else {
            round::floor(c) as i64
        }
    };
    let (mut i, mut j) = (first(p.0, sx), first(p.1, sy));
    let (ie, je) = (last(q.0, sx), last(q.1, sy));
    let mut k = map.padded_index(i, j);
    if blocked_at(pad, k) {
        return false;
    }
    let kx = sx as isize;
    let ky = sy as isize * stride as isize;
    let mut budget = (ie - i).abs() + (je - j).abs();
    while i != ie || j != je {
        if budget < 0 {
            return false; // unreachable with exact predicates; never loop forever
        }
        let x = if sx > 0 { i + 1 } else { i };
        let y = if sy > 0 { j + 1 } else { j };
        let t = s * orient(x, y);
        if t > 0 {
            i += sx;
            k = k.wrapping_add_signed(kx);
            budget -= 1;
        } else if t < 0 {
            j += sy;
            k = k.wrapping_add_signed(ky);
            budget -= 1;
        } else {
            // Exactly through the vertex (x, y): one side cell must be free.
            if blocked_at(pad, k.wrapping_add_signed(kx))
                && blocked_at(pad, k.wrapping_add_signed(ky))
            {
                return false;
            }
            i += sx;
            j += sy;
            k = k.wrapping_add_signed(kx + ky);
            budget -= 2;
        }
        if blocked_at(pad, k) {
            return false;
        }
    }
    true
}

/// An axis-aligned run from coordinate `a` to `b` (`a < b`) along the axis whose padded
/// step is `step`, at constant cross coordinate `c`; `side` is the padded step across.
#[inline]
fn axis_run(map: &GridMap, pad: &[bool], a: f64, b: f64, c: f64, step: usize, side: usize) -> bool {
    let k0 = round::floor(a) as i64;
    let k1 = round::ceil(b) as i64 - 1;
    let along_x = step == 1;
    let idx = |t: i64, u: i64| -> usize {
        if along_x {
            map.padded_index(t, u)
        } else {
            map.padded_index(u, t)
        }
    };
    if round::floor(c) != c {
        // Inside a row (column) of cells: every cell met must be free.
        let u = round::floor(c) as i64;
        let mut k = idx(k0, u);
        for _ in k0..=k1 {
            if blocked_at(pad, k) {
                return false;
            }
            k = k.wrapping_add(step);
        }
        return true;
    }
    // On the grid line: cells on the high side (index u) and low side (u − 1).
    let u = c as i64;
    let mut k = idx(k0, u);
    let (mut prev_hi, mut prev_lo) = (false, false);
    for t in k0..=k1 {
        let hi = blocked_at(pad, k);
        let lo = blocked_at(pad, k.wrapping_sub(side));
        if hi && lo {
            return false;
        }
        if t > k0 && (prev_hi || hi) && (prev_lo || lo) {
            return false; // sector rule at the vertex between the two edges
        }
        prev_hi = hi;
        prev_lo = lo;
        k = k.wrapping_add(step);
    }
    true
}
