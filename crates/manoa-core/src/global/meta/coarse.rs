//! Ours, beyond the paper: the metaheuristic planners on large maps, in bounded time.
//!
//! The paper's encoding has one decision variable per lane (row or column) between the start
//! and the goal, and every fitness evaluation joins consecutive must-pass cells across the map.
//! On the paper's 20–40-cell maps a plan takes ~0.1 s; on a SLAM map of 604 × 307 cells (Nav2's
//! depot) the same 2 000 FEs have ~300 variables and joins hundreds of cells long (A* repairs
//! over 185 000 cells), and a plan took 92 s to over 5 minutes.
//!
//! So a map whose longer side exceeds the planner's `coarse_side` (default
//! [`DEFAULT_COARSE_SIDE`] cells) is planned on a **coarse grid**: blocks of `k × k` cells, `k`
//! the smallest whole factor that brings the longer side to at most `coarse_side`
//! ([`factor`]). A coarse cell is blocked when *any* of its cells is blocked or lies outside the
//! map ([`coarsen`]), so the coarse free space is a subset of the map's free space and every
//! path valid on the coarse grid (with clearance `d / k`) is valid on the map (with clearance
//! `d`). The start and the goal link to the nearest admissible coarse cell centre within
//! [`ANCHOR_RADIUS`] coarse cells that they reach by a straight segment keeping the clearance on
//! the map ([`anchors`]). The optimizer then runs unchanged (same encoding, insertion, fitness,
//! budget) on the coarse problem; its path is scaled back and, when the planner simplifies,
//! simplified again on the map itself, and MANOA+'s refinement and corridor step run on the map.
//!
//! What is lost: a passage narrower than about `2k − 1` cells (plus twice the clearance) may be
//! closed on the coarse grid. Then the planner returns the grid A* path, simplified (and polished
//! as configured), with `fallback` set on the plan: never a silent `no_path` for a reachable goal,
//! never minutes. (A second, finer coarse grid was tried and dropped: on the depot `k = 4` took
//! 2–4 s, beyond the 2 s target.)

use super::cells::Cell;
use crate::error::Result;
use crate::geom::{self, Point};
use crate::grid::GridMap;

/// Default `coarse_side`: the longest map side, in cells, the optimizer works on directly
/// (the paper's maps are 20–40 cells, Moving AI's `*-32-32-*` 32 and `bench/bench_manoa.py`'s
/// 100: all within it, so their plans are exactly the paper's method). On Nav2's depot
/// (604 × 307) it gives `k = 7`: an 87 × 44 coarse grid, 0.2–0.7 s per plan with MANOA at the
/// default budget (1.5–2 s at 128, 0.1–0.4 s at 64; lengths within a few per cent of each other,
/// `bench/README.md`).
pub const DEFAULT_COARSE_SIDE: usize = 100;

/// How far (Chebyshev, in coarse cells) the start and goal look for a coarse cell to link to.
pub const ANCHOR_RADIUS: i64 = 3;

/// The coarsening factor for `map` under `coarse_side` (0 = never coarsen): 1 when the longer
/// side is at most `coarse_side`, else `⌈longer side / coarse_side⌉`.
///
/// ```
/// use manoa_core::{GridMap, global::meta::coarse::factor};
/// assert_eq!(factor(&GridMap::new(100, 100, 1.0).unwrap(), 100), 1);
/// assert_eq!(factor(&GridMap::new(604, 307, 0.05).unwrap(), 100), 7);
/// assert_eq!(factor(&GridMap::new(604, 307, 0.05).unwrap(), 0), 1);
/// ```
pub fn factor(map: &GridMap, coarse_side: usize) -> usize {
    let side = map.width().max(map.height());
    if coarse_side == 0 || side <= coarse_side {
        1
    } else {
        side.div_ceil(coarse_side)
    }
}

/// The coarse grid of `map` with `k × k` blocks: `⌈w / k⌉ × ⌈h / k⌉` cells of `k` times the
/// resolution, a cell blocked when any cell of its block is blocked or outside the map.
///
/// ```
/// use manoa_core::{GridMap, global::meta::coarse::coarsen};
/// let m = GridMap::from_ascii(&["....", "...#", "....", "...."]).unwrap();
/// let c = coarsen(&m, 2).unwrap();
/// assert_eq!((c.width(), c.height()), (2, 2));
/// assert!(c.is_blocked(1, 1) && !c.is_blocked(0, 1) && !c.is_blocked(1, 0));
/// let odd = coarsen(&GridMap::new(3, 2, 1.0).unwrap(), 2).unwrap();
/// assert!(!odd.is_blocked(0, 0) && odd.is_blocked(1, 0)); // half outside the map
/// ```
pub fn coarsen(map: &GridMap, k: usize) -> Result<GridMap> {
    let k = k.max(1);
    let (w, h) = (map.width(), map.height());
    let (cw, ch) = (w.div_ceil(k), h.div_ceil(k));
    let mut c = GridMap::new(cw, ch, map.resolution_m() * k as f64)?;
    c.set_origin_m(map.origin_m())?;
    // per coarse column of each fine row: whether any cell of that row's block part is blocked
    let mut row_any = vec![false; cw];
    for cj in 0..ch {
        row_any.iter_mut().for_each(|b| *b = false);
        for j in cj * k..(cj + 1) * k {
            for (ci, any) in row_any.iter_mut().enumerate() {
                if *any {
                    continue;
                }
                *any = (ci * k..(ci + 1) * k).any(|i| map.is_blocked(i as i64, j as i64));
            }
        }
        for (ci, &any) in row_any.iter().enumerate() {
            if any {
                c.set_blocked(ci, cj, true);
            }
        }
    }
    Ok(c)
}

/// The coarse cells the point `p` (grid units of `map`) may link to, nearest first, with the
/// link length in coarse units: cells within [`ANCHOR_RADIUS`] of `p`'s coarse cell that are
/// free on `coarse`, whose centre keeps `d / k` on `coarse` and is reached from `p` by a
/// straight segment keeping `d` (grid units of `map`) on `map` itself.
pub fn anchors(
    map: &GridMap,
    coarse: &GridMap,
    k: usize,
    p: Point,
    d: f64,
) -> Vec<((usize, usize), f64)> {
    let kf = k as f64;
    let (ci, cj) = ((p.0 / kf).floor() as i64, (p.1 / kf).floor() as i64);
    let mut out = Vec::new();
    for j in cj - ANCHOR_RADIUS..=cj + ANCHOR_RADIUS {
        for i in ci - ANCHOR_RADIUS..=ci + ANCHOR_RADIUS {
            if coarse.is_blocked(i, j) {
                continue;
            }
            let cc = (i as f64 + 0.5, j as f64 + 0.5);
            if d > 0.0 && !geom::point_clear(coarse, cc, d / kf) {
                continue;
            }
            let fine = (cc.0 * kf, cc.1 * kf);
            let ok = if d > 0.0 {
                geom::segment_clear(map, p, fine, d)
            } else {
                geom::segment_valid(map, p, fine)
            };
            if ok {
                let l = (fine.0 - p.0).hypot(fine.1 - p.1) / kf;
                out.push(((i as usize, j as usize), l));
            }
        }
    }
    out.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
    out
}

/// A coarse polyline (coarse units, from the coarse start anchor's link point to the goal's)
/// on the map: every point scaled by `k`, the first and last replaced by the map's own start
/// and goal (`start`, `goal`, grid units of the map).
pub fn to_fine(pts: &[Point], k: usize, start: Point, goal: Point) -> Vec<Point> {
    let kf = k as f64;
    let mut out: Vec<Point> = Vec::with_capacity(pts.len() + 2);
    out.push(start);
    if pts.len() > 2 {
        out.extend(pts[1..pts.len() - 1].iter().map(|&(x, y)| (x * kf, y * kf)));
    }
    out.push(goal);
    out.dedup();
    out
}

/// The coarse cell of a fine cell (for tests and diagnostics).
pub fn coarse_cell(c: Cell, k: usize) -> Cell {
    (c.0.div_euclid(k as i64), c.1.div_euclid(k as i64))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coarse_free_space_is_inside_the_maps() {
        use crate::grid::generate::{ObstacleStyle, RandomMapSpec, random_map};
        let style = ObstacleStyle::Cells;
        let map = random_map(&RandomMapSpec::corners(53, 41, 0.2, style, 5)).unwrap();
        for k in [2, 3, 5] {
            let c = coarsen(&map, k).unwrap();
            for j in 0..map.height() as i64 {
                for i in 0..map.width() as i64 {
                    let (ci, cj) = coarse_cell((i, j), k);
                    if map.is_blocked(i, j) {
                        assert!(c.is_blocked(ci, cj), "k {k}: ({i}, {j})");
                    }
                }
            }
        }
    }

    #[test]
    fn anchors_are_nearest_first_and_reachable() {
        let map = GridMap::from_ascii(&["........", "........", "..##....", "..##...."]).unwrap();
        let c = coarsen(&map, 2).unwrap();
        let a = anchors(&map, &c, 2, (0.5, 0.5), 0.0);
        assert_eq!(a[0].0, (0, 0));
        assert!(
            a.iter()
                .all(|&((i, j), _)| !c.is_blocked(i as i64, j as i64))
        );
        assert!(a.windows(2).all(|w| w[0].1 <= w[1].1));
    }
}
