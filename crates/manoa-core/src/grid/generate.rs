//! Random maps with a target obstacle coverage that stay solvable.
//!
//! Uniform random maps at 40 % coverage sit at the percolation threshold and are almost never
//! connected corner to corner, whereas the paper's 40 % maps are solvable. So the generator
//! keeps the free space **connected by construction**: it proposes obstacles (single cells, or
//! small rectangles) in seeded random order and accepts one only if the free cells of the ring
//! around it stay connected *within that ring*. Any free path through the new obstacle can then
//! be rerouted around it, so the free space stays one 4-connected component (under the
//! no-squeezing rule a diagonal step needs both orthogonal neighbours free, so 4-connectivity is
//! exactly path connectivity). Cells listed in `keep_free` are never blocked. The test is local
//! (O(ring) per proposal), so a 1000×1000 map at 40 % takes a fraction of a second.
//!
//! Same spec, same seed → same map, on any machine.

use crate::error::{Error, Result};
use crate::grid::{Cell, GridMap};
use crate::limits::{MAX_GENERATOR_CELL_TESTS, MAX_GENERATOR_PROPOSALS};
use manoa_optim::{Rng, rng_from_seed};
use rand::RngExt;

/// What obstacles the generator proposes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ObstacleStyle {
    /// Single cells in a random order (uniform random maps, made solvable).
    Cells,
    /// Axis-aligned rectangles with sides drawn uniformly in `1..=max_side` cells (gentler,
    /// "blocky" maps like the paper's figures).
    Blocks {
        /// Largest rectangle side in cells (≥ 1).
        max_side: usize,
    },
}

/// A random-map request.
#[derive(Debug, Clone, PartialEq)]
pub struct RandomMapSpec {
    /// Width in cells.
    pub width: usize,
    /// Height in cells.
    pub height: usize,
    /// Target fraction of blocked cells, in `[0, 0.9]`.
    pub coverage: f64,
    /// Obstacle shape.
    pub style: ObstacleStyle,
    /// Cells that stay free (e.g. start and goal).
    pub keep_free: Vec<Cell>,
    /// Metres per cell.
    pub resolution_m: f64,
    /// Seed of the generator.
    pub seed: u64,
}

impl RandomMapSpec {
    /// A spec with start and goal in opposite corners (lower-left, upper-right) kept free.
    pub fn corners(
        width: usize,
        height: usize,
        coverage: f64,
        style: ObstacleStyle,
        seed: u64,
    ) -> Self {
        RandomMapSpec {
            width,
            height,
            coverage,
            style,
            keep_free: vec![(0, 0), (width.saturating_sub(1), height.saturating_sub(1))],
            resolution_m: 1.0,
            seed,
        }
    }
}

/// Whether the free cells on the ring around the rectangle `[x0, x1] × [y0, y1]` (inclusive)
/// form one contiguous arc, so that blocking the rectangle keeps the free space connected.
fn ring_stays_connected(
    map: &GridMap,
    x0: i64,
    y0: i64,
    x1: i64,
    y1: i64,
    ring: &mut Vec<bool>,
) -> bool {
    ring.clear();
    // Walk the ring counter-clockwise starting at the lower-left corner (x0−1, y0−1).
    for x in x0 - 1..=x1 {
        ring.push(map.is_free(x, y0 - 1));
    }
    for y in y0 - 1..=y1 {
        ring.push(map.is_free(x1 + 1, y));
    }
    for x in (x0..=x1 + 1).rev() {
        ring.push(map.is_free(x, y1 + 1));
    }
    for y in (y0..=y1 + 1).rev() {
        ring.push(map.is_free(x0 - 1, y));
    }
    // Corner cells touch the rectangle only diagonally, but they connect the sides along the
    // ring, which is a 4-connected cycle; count maximal runs of free cells cyclically.
    let n = ring.len();
    let free = ring.iter().filter(|&&f| f).count();
    if free == 0 || free == n {
        return true;
    }
    let runs = (0..n)
        .filter(|&k| ring[k] && !ring[(k + n - 1) % n])
        .count();
    runs <= 1
}

/// Radius (cells) of the bounded search that accepts a cell whose ring test failed.
const LOCAL_SEARCH_RADIUS: i64 = 5;

/// Scratch space of [`neighbours_connected_nearby`] (generation-stamped, never cleared).
struct LocalSearch {
    stamp: Vec<u32>,
    generation: u32,
    stack: Vec<(i64, i64)>,
}

impl LocalSearch {
    fn new() -> Self {
        let side = (2 * LOCAL_SEARCH_RADIUS + 1) as usize;
        LocalSearch {
            stamp: vec![0; side * side],
            generation: 0,
            stack: Vec::new(),
        }
    }
}

/// Whether the free 4-neighbours of `(i, j)` stay connected to each other, within a box of
/// radius [`LOCAL_SEARCH_RADIUS`] around it, when `(i, j)` is blocked. Only 4-neighbours matter:
/// a path through a cell enters and leaves it through them. A sufficient test (a connection
/// outside the box is not seen), so accepting on it keeps the free space connected.
fn neighbours_connected_nearby(map: &GridMap, i: i64, j: i64, s: &mut LocalSearch) -> bool {
    let r = LOCAL_SEARCH_RADIUS;
    let side = 2 * r + 1;
    let nbrs: Vec<(i64, i64)> = [(1, 0), (-1, 0), (0, 1), (0, -1)]
        .iter()
        .map(|&(a, b)| (i + a, j + b))
        .filter(|&(a, b)| map.is_free(a, b))
        .collect();
    if nbrs.len() <= 1 {
        return true;
    }
    s.generation = s.generation.wrapping_add(1);
    if s.generation == 0 {
        s.stamp.fill(0);
        s.generation = 1;
    }
    let key = |a: i64, b: i64| ((b - j + r) * side + (a - i + r)) as usize;
    let g = s.generation;
    s.stamp[key(i, j)] = g; // the cell being blocked
    s.stack.clear();
    s.stack.push(nbrs[0]);
    s.stamp[key(nbrs[0].0, nbrs[0].1)] = g;
    while let Some((a, b)) = s.stack.pop() {
        for (da, db) in [(1, 0), (-1, 0), (0, 1), (0, -1)] {
            let (x, y) = (a + da, b + db);
            if (x - i).abs() > r || (y - j).abs() > r || !map.is_free(x, y) {
                continue;
            }
            let k = key(x, y);
            if s.stamp[k] != g {
                s.stamp[k] = g;
                s.stack.push((x, y));
            }
        }
    }
    nbrs[1..].iter().all(|&(a, b)| s.stamp[key(a, b)] == g)
}

/// Generates a random map whose free space is one connected component.
///
/// At most [`MAX_GENERATOR_PROPOSALS`] obstacles are proposed, and blocks covering at most
/// [`MAX_GENERATOR_CELL_TESTS`] cells in all (bounds on the time a large map at an unreachable
/// coverage takes); a coverage not reached by then is an error.
///
/// ```
/// use manoa_core::grid::generate::{random_map, ObstacleStyle, RandomMapSpec};
/// let spec = RandomMapSpec::corners(30, 30, 0.4, ObstacleStyle::Cells, 7);
/// let m = random_map(&spec).unwrap();
/// assert!((m.coverage() - 0.4).abs() < 0.01);
/// assert_eq!(m, random_map(&spec).unwrap()); // same seed, same map
/// ```
pub fn random_map(spec: &RandomMapSpec) -> Result<GridMap> {
    if !(spec.coverage.is_finite() && (0.0..=0.9).contains(&spec.coverage)) {
        return Err(Error::param(
            "coverage",
            spec.coverage,
            "must be a fraction in [0, 0.9]",
        ));
    }
    let mut map = GridMap::new(spec.width, spec.height, spec.resolution_m)?;
    for &(i, j) in &spec.keep_free {
        if i >= spec.width || j >= spec.height {
            return Err(Error::param(
                "keep_free",
                format!("({i}, {j})"),
                "cell outside the map",
            ));
        }
    }
    let (w, h) = (spec.width, spec.height);
    let target = (spec.coverage * (w * h) as f64).round() as usize;
    let mut keep = vec![false; w * h];
    for &(i, j) in &spec.keep_free {
        keep[j * w + i] = true;
    }
    let mut rng: Rng = rng_from_seed(spec.seed);
    let mut blocked = 0usize;
    let mut ring = Vec::new();
    match spec.style {
        ObstacleStyle::Cells => {
            let mut order: Vec<u32> = (0..(w * h) as u32).collect();
            let mut visit = LocalSearch::new();
            let mut proposals = 0usize;
            'passes: for pass in 0..4 {
                // Fisher–Yates with the seeded stream (a fresh order each pass).
                for k in (1..order.len()).rev() {
                    let r = rng.random_range(0..=k);
                    order.swap(k, r);
                }
                let before = blocked;
                for &c in &order {
                    if blocked >= target {
                        break;
                    }
                    proposals += 1;
                    if proposals > MAX_GENERATOR_PROPOSALS {
                        break 'passes;
                    }
                    let (i, j) = ((c as usize) % w, (c as usize) / w);
                    if keep[c as usize] || map.is_blocked(i as i64, j as i64) {
                        continue;
                    }
                    if ring_stays_connected(&map, i as i64, j as i64, i as i64, j as i64, &mut ring)
                        || neighbours_connected_nearby(&map, i as i64, j as i64, &mut visit)
                    {
                        map.set_blocked(i, j, true);
                        blocked += 1;
                    }
                }
                if blocked >= target || (pass > 0 && blocked == before) {
                    break;
                }
            }
        }
        ObstacleStyle::Blocks { max_side } => {
            if max_side == 0 {
                return Err(Error::param("max_side", max_side, "must be ≥ 1 cell"));
            }
            let attempts = (50 * w * h + 1000).min(MAX_GENERATOR_PROPOSALS);
            let mut cells_examined = 0usize;
            for _ in 0..attempts {
                if blocked >= target {
                    break;
                }
                let bw = rng.random_range(1..=max_side.min(w));
                let bh = rng.random_range(1..=max_side.min(h));
                cells_examined += bw * bh;
                if cells_examined > MAX_GENERATOR_CELL_TESTS {
                    break; // large blocks near the target: bounded work, a `coverage` error
                }
                let x0 = rng.random_range(0..=w - bw);
                let y0 = rng.random_range(0..=h - bh);
                let (x1, y1) = (x0 + bw - 1, y0 + bh - 1);
                let mut new = 0usize;
                let mut ok = true;
                'cells: for y in y0..=y1 {
                    for x in x0..=x1 {
                        if keep[y * w + x] {
                            ok = false;
                            break 'cells;
                        }
                        new += usize::from(map.is_free(x as i64, y as i64));
                    }
                }
                // Do not overshoot the target by more than half a block.
                if !ok || new == 0 || blocked + new > target + new / 2 {
                    continue;
                }
                if ring_stays_connected(&map, x0 as i64, y0 as i64, x1 as i64, y1 as i64, &mut ring)
                {
                    for y in y0..=y1 {
                        for x in x0..=x1 {
                            map.set_blocked(x, y, true);
                        }
                    }
                    blocked += new;
                }
            }
        }
    }
    let reached = blocked as f64 / (w * h) as f64;
    if (target as f64 - blocked as f64) > 0.01 * (w * h) as f64 + 1.0 {
        return Err(Error::param(
            "coverage",
            spec.coverage,
            format!("only {reached:.3} could be reached while keeping the free space connected"),
        ));
    }
    Ok(map)
}

/// Whether the free cells of `map` form one 4-connected component (diagonal squeezing counts
/// as no connection). Used by tests and by callers that build maps by hand.
pub fn free_space_connected(map: &GridMap) -> bool {
    let (w, h) = (map.width(), map.height());
    let Some(first) = (0..w * h).find(|&k| map.is_free((k % w) as i64, (k / w) as i64)) else {
        return true;
    };
    let mut seen = vec![false; w * h];
    let mut stack = vec![first];
    seen[first] = true;
    let mut count = 0usize;
    while let Some(k) = stack.pop() {
        count += 1;
        let (i, j) = ((k % w) as i64, (k / w) as i64);
        for (di, dj) in [(1, 0), (-1, 0), (0, 1), (0, -1)] {
            let (a, b) = (i + di, j + dj);
            if map.is_free(a, b) {
                let n = b as usize * w + a as usize;
                if !seen[n] {
                    seen[n] = true;
                    stack.push(n);
                }
            }
        }
    }
    count == w * h - map.blocked_count()
}

/// A seeded random query: two distinct free cells at least `min_distance` cells apart (centre to
/// centre), drawn uniformly among the free cells; `None` when 10 000 draws find no such pair.
///
/// ```
/// use manoa_core::grid::generate::{random_query, ObstacleStyle, RandomMapSpec, random_map};
/// let m = random_map(&RandomMapSpec::corners(20, 20, 0.3, ObstacleStyle::Cells, 1)).unwrap();
/// let (s, g) = random_query(&m, 5, 10.0).unwrap();
/// assert!(m.is_free(s.0 as i64, s.1 as i64) && m.is_free(g.0 as i64, g.1 as i64));
/// assert_eq!(random_query(&m, 5, 10.0), Some((s, g)));
/// ```
pub fn random_query(map: &GridMap, seed: u64, min_distance: f64) -> Option<(Cell, Cell)> {
    let (w, h) = (map.width(), map.height());
    let free: Vec<Cell> = (0..h)
        .flat_map(|j| (0..w).map(move |i| (i, j)))
        .filter(|&(i, j)| map.is_free(i as i64, j as i64))
        .collect();
    if free.len() < 2 {
        return None;
    }
    let mut rng: Rng = rng_from_seed(seed);
    for _ in 0..10_000 {
        let a = free[rng.random_range(0..free.len())];
        let b = free[rng.random_range(0..free.len())];
        let (dx, dy) = (a.0 as f64 - b.0 as f64, a.1 as f64 - b.1 as f64);
        if a != b && (dx * dx + dy * dy).sqrt() >= min_distance {
            return Some((a, b));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_maps_are_connected_at_forty_percent() {
        for seed in 0..20 {
            for n in [20, 30, 50] {
                let m = random_map(&RandomMapSpec::corners(
                    n,
                    n,
                    0.4,
                    ObstacleStyle::Cells,
                    seed,
                ))
                .unwrap();
                assert!(free_space_connected(&m), "seed {seed} n {n}");
                assert!((m.coverage() - 0.4).abs() <= 0.01 + 1.0 / (n * n) as f64);
                assert!(m.is_free(0, 0) && m.is_free(n as i64 - 1, n as i64 - 1));
            }
        }
    }

    #[test]
    fn block_maps_are_connected() {
        for seed in 0..20 {
            let spec =
                RandomMapSpec::corners(40, 30, 0.35, ObstacleStyle::Blocks { max_side: 3 }, seed);
            let m = random_map(&spec).unwrap();
            assert!(free_space_connected(&m), "seed {seed}");
            assert!((m.coverage() - 0.35).abs() < 0.02, "{}", m.coverage());
        }
    }

    #[test]
    fn bad_coverage_is_an_error() {
        let spec = RandomMapSpec::corners(10, 10, f64::NAN, ObstacleStyle::Cells, 0);
        assert!(
            random_map(&spec)
                .unwrap_err()
                .to_string()
                .starts_with("coverage = NaN")
        );
    }
}
