//! Convex obstacle corners and the geometric pruning rules of taut any-angle paths.

use crate::geom::Point;
use crate::grid::GridMap;

/// A convex obstacle corner: a grid vertex with exactly one blocked cell among its four (the
/// outside counting as blocked). `quadrant` names the blocked cell: 0 = NE, 1 = NW, 2 = SW,
/// 3 = SE of the vertex.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Corner {
    /// The vertex, grid units.
    pub at: Point,
    /// Which of the four cells around the vertex is blocked (0 NE, 1 NW, 2 SW, 3 SE).
    pub quadrant: u8,
}

/// All convex obstacle corners of `map`, row by row from the bottom.
///
/// ```
/// use manoa_core::{GridMap, global::convex_corners};
/// let m = GridMap::from_ascii(&["...", ".#.", "..."]).unwrap();
/// let c = convex_corners(&m);
/// assert_eq!(c.len(), 4); // the four corners of the single blocked cell
/// assert_eq!((c[0].at, c[0].quadrant), ((1.0, 1.0), 0));
/// ```
pub fn convex_corners(map: &GridMap) -> Vec<Corner> {
    let mut out = Vec::new();
    for y in 1..map.height() as i64 {
        for x in 1..map.width() as i64 {
            let q = [
                map.is_blocked(x, y),
                map.is_blocked(x - 1, y),
                map.is_blocked(x - 1, y - 1),
                map.is_blocked(x, y - 1),
            ];
            if q.iter().filter(|&&b| b).count() == 1 {
                let quadrant = q.iter().position(|&b| b).unwrap_or(0) as u8;
                out.push(Corner {
                    at: (x as f64, y as f64),
                    quadrant,
                });
            }
        }
    }
    out
}

/// The same corners as [`convex_corners`], in the same order, from the list the map's cached
/// rectangle mesh keeps (no scan of the cells after the first use).
#[cfg(test)]
pub(crate) fn convex_corners_cached(map: &GridMap) -> impl Iterator<Item = Corner> + '_ {
    let mesh = map.rect_mesh();
    (0..mesh.corner_count() as u32).map(move |id| {
        let (x, y) = mesh.corner_at(id);
        Corner {
            at: (x as f64, y as f64),
            quadrant: mesh.corner_quadrant(id),
        }
    })
}

/// The corners of [`convex_corners_cached`] inside the box `lo ≤ at ≤ hi` (grid units), in the
/// same order, each with its id in the map's mesh, found row by row from the mesh without
/// visiting the others.
pub(crate) fn convex_corners_in_box(
    map: &GridMap,
    lo: Point,
    hi: Point,
) -> impl Iterator<Item = (u32, Corner)> + '_ {
    let mesh = map.rect_mesh();
    let clamp = |v: f64, n: usize| v.clamp(0.0, n as f64) as u32;
    let (w, h) = (map.width(), map.height());
    let (x0, y0) = (clamp(lo.0.ceil(), w), clamp(lo.1.ceil(), h));
    let (x1, y1) = (clamp(hi.0.floor(), w), clamp(hi.1.floor(), h));
    let empty = !(lo.0 <= hi.0 && lo.1 <= hi.1);
    mesh.corners_in(x0, x1, y0, if empty { 0 } else { y1 })
        .filter(move |_| !empty)
        .map(move |(id, x, y)| {
            let at = (x as f64, y as f64);
            (
                id,
                Corner {
                    at,
                    quadrant: mesh.corner_quadrant(id),
                },
            )
        })
}

/// `r` rotated so that the blocked quadrant `q` becomes NE.
#[inline]
fn canon(q: u8, r: Point) -> Point {
    match q {
        0 => r,
        1 => (r.1, -r.0),
        2 => (-r.0, -r.1),
        _ => (-r.1, r.0),
    }
}

/// Side of a ray leaving a corner whose blocked cell is (canonically) NE: 1 = below the
/// blocked cell (x > 0, y ≤ 0), 2 = left of it (x ≤ 0, y > 0), 0 = neither (a path along it
/// cannot wrap round the corner).
#[inline]
fn side(r: Point) -> u8 {
    if r.0 > 0.0 && r.1 <= 0.0 {
        1
    } else if r.0 <= 0.0 && r.1 > 0.0 {
        2
    } else {
        0
    }
}

/// Tangent rule: a path arriving at corner `c` from `from` can only bend usefully there if
/// the line from `from` through the corner is tangent to the corner's blocked cell.
#[inline]
pub(crate) fn tangent(c: &Corner, from: Point) -> bool {
    side(canon(c.quadrant, (from.0 - c.at.0, from.1 - c.at.1))) != 0
}

/// Taut rule: a path `from → c → to` bending at corner `c` must wrap round the blocked cell:
/// the two rays lie on opposite sides of it and the turn (less than 180°) goes round it.
#[inline]
pub(crate) fn taut(c: &Corner, from: Point, to: Point) -> bool {
    let a = canon(c.quadrant, (from.0 - c.at.0, from.1 - c.at.1));
    let b = canon(c.quadrant, (to.0 - c.at.0, to.1 - c.at.1));
    let (sa, sb) = (side(a), side(b));
    if sa == 0 || sb == 0 || sa == sb {
        return false;
    }
    let cr = robust::orient2d(
        robust::Coord {
            x: c.at.0,
            y: c.at.1,
        },
        robust::Coord {
            x: from.0,
            y: from.1,
        },
        robust::Coord { x: to.0, y: to.1 },
    );
    // the orientation test is rotation invariant
    if sa == 1 { cr > 0.0 } else { cr < 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cached_corner_list_equals_the_scan() {
        for seed in 0..20u64 {
            let (w, h) = (9 + seed as usize, 7 + (seed as usize * 3) % 11);
            let mut state = seed * 2654435761 + 1;
            let map = GridMap::from_fn(w, h, 1.0, |_, _| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                state % 4 == 0
            })
            .unwrap();
            let all = convex_corners(&map);
            let cached: Vec<Corner> = convex_corners_cached(&map).collect();
            assert_eq!(all, cached, "seed {seed}");
            // a box, its corners among all (sides inclusive) in the same order
            let lo = ((seed % 7) as f64 - 0.5, (seed % 5) as f64);
            let hi = (lo.0 + 6.3, lo.1 + 4.0);
            let inside =
                |c: &&Corner| lo.0 <= c.at.0 && c.at.0 <= hi.0 && lo.1 <= c.at.1 && c.at.1 <= hi.1;
            let want: Vec<Corner> = all.iter().filter(inside).copied().collect();
            let got: Vec<Corner> = convex_corners_in_box(&map, lo, hi).map(|c| c.1).collect();
            assert_eq!(want, got, "seed {seed}");
            assert_eq!(convex_corners_in_box(&map, hi, lo).count(), 0);
        }
    }
}
