//! Line of sight by walking the rectangle mesh ([`crate::grid::mesh::RectMesh`]) instead of the
//! cells: a segment that enters a rectangle stays in it (the rectangle is free and convex)
//! until it leaves through the rectangle's top or bottom side, and it may leave only through a
//! piece shared with the next rectangle (the left and right sides are walls). So the walk
//! costs one step per rectangle crossed, not one per cell.
//!
//! Exact for any `f64` points: where the segment crosses a horizontal grid line is decided by
//! the robust orientation test against the grid vertices beside the crossing (as
//! [`crate::geom::segment_valid`] decides its steps). It gives the same answer as that cell
//! walk (tested below on random maps); the cases it does not decide by itself — a segment
//! along a row or a grid line, a pass through a grid vertex that is not surrounded by free
//! cells, a point off the map — go to the cell walk.

use crate::geom::{self, Point, round};
use crate::grid::GridMap;
use crate::grid::mesh::RectMesh;

/// Whether the segment `p → q` (grid units) is valid under the no-squeezing rule: the same
/// answer as [`geom::segment_valid`], by the mesh walk where it can decide.
#[inline]
pub(crate) fn mesh_sight(map: &GridMap, mesh: &RectMesh, p: Point, q: Point) -> bool {
    match walk(map, mesh, p, q) {
        Some(ok) => ok,
        None => geom::segment_valid(map, p, q),
    }
}

/// The mesh walk: `Some(valid)` when decided, `None` for the cases left to the cell walk.
fn walk(map: &GridMap, mesh: &RectMesh, p: Point, q: Point) -> Option<bool> {
    let (w, h) = (map.width() as f64, map.height() as f64);
    let inside = |a: Point| a.0 >= 0.0 && a.1 >= 0.0 && a.0 <= w && a.1 <= h;
    if !(inside(p) && inside(q)) {
        return None; // not finite, or off the map: the cell walk says why
    }
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    if dy == 0.0 || (dx == 0.0 && round::is_integral(p.0)) {
        return None; // along a row or a grid line: the cell walk's axis run
    }
    let up = dy > 0.0;
    // sign of (crossing of line y) − a, exactly: the side of (a, y) as seen along p → q
    let cmp = |a: f64, y: f64| -> i8 {
        let o = robust::orient2d(
            robust::Coord { x: p.0, y: p.1 },
            robust::Coord { x: q.0, y: q.1 },
            robust::Coord { x: a, y },
        );
        let s = if o > 0.0 {
            1
        } else if o < 0.0 {
            -1
        } else {
            0
        };
        if up { s } else { -s }
    };
    // the cell the segment enters just after p
    let first = |c: f64, forward: bool| -> i64 {
        if forward {
            round::floor(c) as i64
        } else {
            round::ceil(c) as i64 - 1
        }
    };
    let mut i = if dx == 0.0 {
        round::floor(p.0) as i64
    } else {
        first(p.0, dx > 0.0)
    };
    let mut j = first(p.1, up);
    let (wi, hi) = (map.width() as i64, map.height() as i64);
    let slope = dx / dy;
    loop {
        if i < 0 || j < 0 || i >= wi || j >= hi {
            return Some(false);
        }
        let Some(r) = mesh.rect_of(i as usize, j as usize) else {
            return Some(false);
        };
        let rect = mesh.rects[r as usize];
        let (x0, x1) = (rect.x0 as i64, rect.x1 as i64);
        let y = if up { rect.y1 } else { rect.y0 } as f64;
        if (up && q.1 <= y) || (!up && q.1 >= y) {
            // q is within the rectangle's rows: inside it, or the segment leaves by a wall
            return Some(x0 as f64 <= q.0 && q.0 <= x1 as f64);
        }
        // the crossing X of line y: column c with c ≤ X < c + 1, from a rounded guess
        let run = (y - p.1) * slope;
        let guess = p.0 + run;
        if !guess.is_finite() {
            return None;
        }
        let next_row = if up { y as i64 } else { y as i64 - 1 };
        // Fast path: a guess farther from every integer than its rounding error can be (a few
        // ulps of the terms; `GUESS_TOL` is a million times that) is strictly inside column
        // `floor(guess)`, which is what the orientation tests below would find.
        let fl = guess.floor();
        let tol = GUESS_TOL * (1.0 + p.0.abs() + run.abs());
        if guess - fl > tol && fl + 1.0 - guess > tol {
            let c = fl as i64;
            if !pass_piece(mesh, r, up, c, x0, x1) {
                return Some(false);
            }
            i = c;
            j = next_row;
            continue;
        }
        let mut c = round::floor(guess.clamp(-1.0, w + 1.0)) as i64;
        // the guess is off by at most one column; a few steps more are a safety margin
        let mut steps = 0;
        while cmp(c as f64, y) < 0 && steps < 4 {
            c -= 1;
            steps += 1;
        }
        while cmp((c + 1) as f64, y) >= 0 && steps < 8 {
            c += 1;
            steps += 1;
        }
        if steps >= 4 && !(cmp(c as f64, y) >= 0 && cmp((c + 1) as f64, y) < 0) {
            return None;
        }
        if cmp(c as f64, y) == 0 {
            // through the grid vertex (c, y): decided here only when its four cells are free
            if c < x0 || c > x1 {
                return Some(false);
            }
            let (yi, free) = (y as i64, |a: i64, b: i64| map.is_free(a, b));
            if !(free(c - 1, yi - 1) && free(c, yi - 1) && free(c - 1, yi) && free(c, yi)) {
                return None;
            }
            i = if dx > 0.0 { c } else { c - 1 };
            j = next_row;
            continue;
        }
        // strictly inside column c: through a shared piece, or into a wall
        if !pass_piece(mesh, r, up, c, x0, x1) {
            return Some(false);
        }
        i = c;
        j = next_row;
    }
}

/// Relative bound of the fast path's rounding error (see [`walk`]).
const GUESS_TOL: f64 = 1e-9;

/// Whether a segment crossing rectangle `r`'s top (`up`) or bottom side strictly inside column
/// `c` passes through a piece shared with the next rectangle (not a side wall, `c` outside
/// `x0..x1`, nor a blocked stretch of the side).
#[inline]
fn pass_piece(mesh: &RectMesh, r: u32, up: bool, c: i64, x0: i64, x1: i64) -> bool {
    if c < x0 || c >= x1 {
        return false; // leaves through a side wall before the line
    }
    let pieces = if up { mesh.top(r) } else { mesh.bottom(r) };
    let k = pieces.partition_point(|pc| (pc.x1 as i64) <= c);
    pieces.get(k).is_some_and(|pc| pc.x0 as i64 <= c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng_from_seed;
    use rand::RngExt;

    /// The mesh walk answers exactly as the cell walk on random block maps, for random
    /// half-grid segments (many through vertices, along lines and into walls).
    #[test]
    fn mesh_sight_equals_segment_valid() {
        let mut rng = rng_from_seed(11);
        let mut decided = 0u32;
        for (w, h, cov, blocks) in [
            (9, 7, 0.25, false),
            (24, 17, 0.15, false),
            (40, 30, 0.3, true),
            (33, 50, 0.1, true),
        ] {
            for _ in 0..6 {
                let m = if blocks {
                    // a few rectangular obstacles, so the mesh has large rectangles
                    let rs: Vec<(usize, usize, usize, usize)> = (0..8)
                        .map(|_| {
                            let (a, b) = (rng.random_range(0..w), rng.random_range(0..h));
                            (a, b, a + rng.random_range(1..6), b + rng.random_range(1..6))
                        })
                        .collect();
                    GridMap::from_fn(w, h, 1.0, |i, j| {
                        rs.iter()
                            .any(|&(a, b, c, d)| a <= i && i < c && b <= j && j < d)
                    })
                    .unwrap()
                } else {
                    GridMap::from_fn(w, h, 1.0, |_, _| rng.random_range(0.0..1.0) < cov).unwrap()
                };
                let mesh = m.rect_mesh();
                // half-grid points, and arbitrary ones (as a map-frame query gives)
                let pt = |rng: &mut crate::Rng| -> Point {
                    if rng.random_range(0..3) == 0 {
                        (
                            rng.random_range(0.0..=w as f64),
                            rng.random_range(0.0..=h as f64),
                        )
                    } else {
                        (
                            rng.random_range(0..=2 * w) as f64 / 2.0,
                            rng.random_range(0..=2 * h) as f64 / 2.0,
                        )
                    }
                };
                for _ in 0..3000 {
                    let p = pt(&mut rng);
                    let q = if rng.random_range(0..4) == 0 {
                        // a segment through lattice points: a multiple of a small step
                        let (a, b) = (rng.random_range(-3..=3), rng.random_range(-3..=3));
                        let k = rng.random_range(1..8) as f64;
                        (p.0 + a as f64 * k, p.1 + b as f64 * k)
                    } else {
                        pt(&mut rng)
                    };
                    if !(geom::point_in_free_space(&m, p) && geom::point_in_free_space(&m, q)) {
                        continue;
                    }
                    if walk(&m, mesh, p, q).is_some() {
                        decided += 1;
                    }
                    assert_eq!(
                        mesh_sight(&m, mesh, p, q),
                        geom::segment_valid(&m, p, q),
                        "{w}×{h}: {p:?} → {q:?}"
                    );
                }
            }
        }
        assert!(decided > 10_000, "the walk decided only {decided} segments");
    }
}
