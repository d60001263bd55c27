//! MANOA+'s corridor step (ours, beyond the paper): the shortest path through the convex
//! corners near the optimizer's path.
//!
//! The optimizer chooses *which way round* the obstacles the path goes; within that choice a
//! grid path is still longer than the taut string. The corridor step marks every cell within
//! `radius` cells (Chebyshev) of the cells the path crosses and runs the exact visibility-graph
//! search of [`Optimal::restricted`] over the convex corners in those cells, bounded by the
//! path's own length; the new path becomes the next corridor's centre, until the length stops
//! falling. The result is never longer than the input and keeps its clearance (the search
//! tests every edge with the exact segment test). With every corner in the corridor it is the
//! exact optimum; with a narrow corridor, the shortest path in the optimizer's neighbourhood.

use crate::geom::Point;
use crate::global::{Endpoints, Optimal};
use crate::grid::GridMap;

/// What one corridor step spent.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct CorridorWork {
    /// Visibility-graph searches run.
    pub searches: u64,
    /// Search expansions.
    pub expansions: u64,
    /// Segment tests.
    pub tests: u64,
}

/// The cells within `radius` (Chebyshev, cells) of the cells the polyline `pts` (grid units)
/// crosses, as a row-major mask `w × h` (row 0 at the bottom).
pub fn corridor_mask(map: &GridMap, pts: &[Point], radius: usize) -> Vec<bool> {
    let (w, h) = (map.width(), map.height());
    let mut on = vec![false; w * h];
    let mut mark = |x: f64, y: f64| {
        let i = (x.floor().max(0.0) as usize).min(w - 1);
        let j = (y.floor().max(0.0) as usize).min(h - 1);
        on[j * w + i] = true;
    };
    for s in pts.windows(2) {
        let (a, b) = (s[0], s[1]);
        let n = ((b.0 - a.0).abs().max((b.1 - a.1).abs()) * 4.0)
            .ceil()
            .max(1.0) as usize;
        for k in 0..=n {
            let t = k as f64 / n as f64;
            mark(a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
        }
    }
    if pts.len() == 1 {
        mark(pts[0].0, pts[0].1);
    }
    // dilate: rows then columns (a Chebyshev ball is a square)
    let r = radius as i64;
    let rows = dilate_lines(&on, h, w, |line, k| line * w + k, r);
    dilate_lines(&rows, w, h, |line, k| k * w + line, r)
}

/// Marks every cell within `r` of a marked cell along each of `lines` lines of `len` cells
/// (`at(line, k)` is the index of cell `k` of a line): one forward and one backward pass.
fn dilate_lines(
    on: &[bool],
    lines: usize,
    len: usize,
    at: impl Fn(usize, usize) -> usize,
    r: i64,
) -> Vec<bool> {
    let mut out = vec![false; on.len()];
    for line in 0..lines {
        let mut last: i64 = i64::MIN / 2;
        for k in 0..len {
            if on[at(line, k)] {
                last = k as i64;
            }
            if k as i64 - last <= r {
                out[at(line, k)] = true;
            }
        }
        let mut next: i64 = i64::MAX / 2;
        for k in (0..len).rev() {
            if on[at(line, k)] {
                next = k as i64;
            }
            if next - k as i64 <= r {
                out[at(line, k)] = true;
            }
        }
    }
    out
}

fn length(p: &[Point]) -> f64 {
    p.windows(2)
        .map(|s| (s[1].0 - s[0].0).hypot(s[1].1 - s[0].1))
        .sum()
}

/// The corridor step on the valid polyline `pts` (grid units, from `ends.start` to
/// `ends.goal`), at most `rounds` searches: returns the improved polyline (or `pts` itself) and
/// the work spent. `radius` 0 returns `pts` unchanged.
pub fn corridor(
    map: &GridMap,
    ends: &Endpoints,
    pts: &[Point],
    radius: usize,
    rounds: usize,
) -> (Vec<Point>, CorridorWork) {
    let mut work = CorridorWork::default();
    let mut cur = pts.to_vec();
    if radius == 0 || cur.len() < 2 {
        return (cur, work);
    }
    let (w, h) = (map.width(), map.height());
    let mut len = length(&cur);
    for _ in 0..rounds {
        let mask = corridor_mask(map, &cur, radius);
        // a corner point (grid units, possibly moved by the clearance) is kept when one of the
        // four cells meeting at its vertex is in the corridor
        let keep = |p: Point| {
            let (x, y) = (p.0.round() as i64, p.1.round() as i64);
            [(x - 1, y - 1), (x, y - 1), (x - 1, y), (x, y)]
                .iter()
                .any(|&(i, j)| {
                    i >= 0
                        && j >= 0
                        && (i as usize) < w
                        && (j as usize) < h
                        && mask[j as usize * w + i as usize]
                })
        };
        let (best, e, t) = Optimal::restricted(map, ends, len, &keep);
        work.searches += 1;
        work.expansions += e;
        work.tests += t;
        match best {
            Some(b) if length(&b) < len - 1e-9 => {
                len = length(&b);
                cur = b;
            }
            _ => break,
        }
    }
    (cur, work)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::global::validate_request;
    use crate::global::{GlobalPlanner, PlanRequest};

    #[test]
    fn mask_covers_the_path_and_its_neighbourhood_only() {
        let map = GridMap::new(10, 10, 1.0).unwrap();
        let m = corridor_mask(&map, &[(0.5, 0.5), (0.5, 9.5)], 1);
        assert!(m[0] && m[1] && !m[2]); // row 0: columns 0, 1 in; 2 out
        assert!(m[9 * 10] && m[9 * 10 + 1] && !m[9 * 10 + 2]);
    }

    #[test]
    fn a_grid_path_becomes_the_taut_optimum_with_a_wide_corridor() {
        let map = GridMap::from_ascii(&[
            "..........",
            "...##.....",
            "...##..#..",
            ".......#..",
            "..##......",
        ])
        .unwrap();
        let req = PlanRequest::new((0.5, 0.5), (9.5, 4.5), 0.0);
        let ends = validate_request(&map, &req).unwrap();
        let astar = crate::global::AStar
            .plan(&map, &req, &mut crate::rng_from_seed(0))
            .unwrap();
        let pts = astar.path.points.clone();
        let (out, work) = corridor(&map, &ends, &pts, 10, 4);
        let opt = Optimal::default()
            .plan(&map, &req, &mut crate::rng_from_seed(0))
            .unwrap();
        assert!((length(&out) - opt.length_m).abs() < 1e-9);
        assert!(work.searches >= 1);
        assert!(crate::geom::polyline_valid(&map, &out));
    }
}
