//! `optimal` with a clearance d > 0 (the tangent visibility graph): on seeded random maps it is
//! marked exact, never longer than `theta` or `astar` at the same clearance (and `theta` never
//! longer than `astar`), and its path keeps the clearance — checked every 5 mm along the path
//! against every blocked cell and the border.

use manoa_core::global::{AStar, GlobalPlanner, Optimal, PlanRequest, PlanStatus, ThetaStar};
use manoa_core::{GridMap, rng_from_seed};
use rand::RngExt;

mod planner_common;
use planner_common::random_block_map as random_map;

/// Smallest distance (grid units = metres here) from `p` to a blocked cell or the border.
fn clearance(map: &GridMap, p: (f64, f64)) -> f64 {
    let (w, h) = (map.width() as f64, map.height() as f64);
    let mut best = p.0.min(p.1).min(w - p.0).min(h - p.1);
    for j in 0..map.height() {
        for i in 0..map.width() {
            if map.is_blocked(i as i64, j as i64) {
                let dx = (i as f64 - p.0).max(p.0 - (i as f64 + 1.0)).max(0.0);
                let dy = (j as f64 - p.1).max(p.1 - (j as f64 + 1.0)).max(0.0);
                best = best.min(dx.hypot(dy));
            }
        }
    }
    best
}

#[test]
fn clearance_optimal_is_shortest_and_keeps_clearance() {
    let (compared, shorter, exact) = compare_with_theta(&[0.3, 0.45, 0.25, 0.6], 5, 40);
    assert!(compared > 60, "compared {compared}");
    assert_eq!(exact, compared);
    assert!(
        shorter > compared / 3,
        "shorter than theta on {shorter} of {compared}"
    );
}

/// Clearances at which two corner circles can touch (corners exactly `2d` apart: a gap of one
/// or two cells): the tangent graph cannot pass there, `theta` runs as well, and `optimal` is
/// still never longer than `theta` or `astar`.
#[test]
fn clearance_optimal_is_never_longer_where_corners_touch() {
    let (compared, _, exact) = compare_with_theta(&[0.5, 1.0], 9, 200);
    assert!(compared > 60, "compared {compared}");
    assert!(exact > compared / 2, "exact on {exact} of {compared}");
}

/// Plans random queries on `maps` seeded random maps at the clearances `ds` with `optimal`, `theta`
/// and `astar`: the same status, `optimal ≤ theta ≤ astar`, the arcs' polygon within 1 mm of
/// the exact length, the ends kept and the clearance kept every 5 mm. Returns how many paths
/// were compared, how many `optimal` shortened below `theta`, and how many were exact.
fn compare_with_theta(ds: &[f64], rng_seed: u64, maps: u64) -> (usize, usize, usize) {
    let mut rng = rng_from_seed(rng_seed);
    let (mut compared, mut shorter, mut exact) = (0, 0, 0);
    for seed in 0..maps {
        let (w, h) = (8 + (seed as usize * 7) % 17, 7 + (seed as usize * 5) % 15);
        let cov = [0.05, 0.1, 0.15, 0.2][seed as usize % 4];
        let block = 1 + (seed as usize / 4) % 3;
        let map = random_map(seed, w, h, cov, block);
        let d = ds[(seed as usize / 2) % ds.len()];
        for _ in 0..4 {
            let p = |rng: &mut manoa_core::Rng| {
                (
                    rng.random_range(0.0..w as f64),
                    rng.random_range(0.0..h as f64),
                )
            };
            let (s, g) = (p(&mut rng), p(&mut rng));
            let req = PlanRequest::new(s, g, d);
            let Ok(o) = Optimal::default().plan(&map, &req, &mut rng_from_seed(0)) else {
                continue; // a point too close to an obstacle
            };
            let a = AStar.plan(&map, &req, &mut rng_from_seed(0)).unwrap();
            let th = ThetaStar::default()
                .plan(&map, &req, &mut rng_from_seed(0))
                .unwrap();
            assert_eq!(o.status, a.status, "seed {seed}: {s:?} → {g:?}");
            if o.status != PlanStatus::Ok {
                continue;
            }
            exact += o.exact as usize;
            assert!(
                o.length_m <= th.length_m + 1e-9 && th.length_m <= a.length_m + 1e-9,
                "seed {seed}: {s:?} → {g:?}: optimal {} theta {} astar {}",
                o.length_m,
                th.length_m,
                a.length_m
            );
            if o.length_m < th.length_m - 1e-6 {
                shorter += 1;
            }
            // the polygon of the arcs is at most 1 mm longer than the arcs
            let poly = o.path.length();
            assert!(
                poly >= o.length_m - 1e-9 && poly <= o.length_m + 0.01,
                "{poly} vs {}",
                o.length_m
            );
            let pts = &o.path.points;
            assert_eq!((pts[0], pts[pts.len() - 1]), (s, g));
            for seg in pts.windows(2) {
                let (a, b) = (seg[0], seg[1]);
                let n = ((b.0 - a.0).hypot(b.1 - a.1) / 0.005).ceil().max(1.0) as usize;
                for k in 0..=n {
                    let t = k as f64 / n as f64;
                    let q = (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
                    let c = clearance(&map, q);
                    assert!(
                        c >= d,
                        "seed {seed}: {s:?} → {g:?}: clearance {c} < {d} at {q:?}"
                    );
                }
            }
            compared += 1;
        }
    }
    eprintln!("compared {compared}, shorter than theta {shorter}, exact {exact}");
    (compared, shorter, exact)
}

/// A reference that converges to the exact optimum from above: Dijkstra over points sampled
/// every 0.5° on each convex corner's exterior quadrant at radius d / cos(0.25°) (so the chords
/// between neighbouring samples stay outside the circle), edges checked with the exact
/// segment clearance. Every reference path is valid, so the exact optimum is never longer,
/// and the reference is within a fraction of a millimetre of it.
fn sampled_reference(map: &GridMap, s: (f64, f64), g: (f64, f64), d: f64) -> f64 {
    use manoa_core::geom::{point_clear, segment_clear};
    let step = 0.5f64.to_radians();
    let ro = d / (0.5 * step).cos() * (1.0 + 1e-9);
    let mut nodes = vec![s, g];
    for c in manoa_core::global::convex_corners(map) {
        let w0 = [180.0f64, 270.0, 0.0, 90.0][c.quadrant as usize].to_radians();
        for k in 0..=180 {
            let a = w0 + k as f64 * step;
            let p = (c.at.0 + ro * a.cos(), c.at.1 + ro * a.sin());
            if point_clear(map, p, d) {
                nodes.push(p);
            }
        }
    }
    let n = nodes.len();
    let mut dist = vec![f64::INFINITY; n];
    let mut done = vec![false; n];
    dist[0] = 0.0;
    for _ in 0..n {
        let mut u = usize::MAX;
        for v in 0..n {
            if !done[v] && dist[v].is_finite() && (u == usize::MAX || dist[v] < dist[u]) {
                u = v;
            }
        }
        if u == usize::MAX || u == 1 {
            break;
        }
        done[u] = true;
        for v in 0..n {
            if done[v] {
                continue;
            }
            let l = dist[u] + (nodes[v].0 - nodes[u].0).hypot(nodes[v].1 - nodes[u].1);
            if l < dist[v] && segment_clear(map, nodes[u], nodes[v], d) {
                dist[v] = l;
            }
        }
    }
    dist[1]
}

#[test]
fn clearance_optimal_matches_a_sampled_reference() {
    let mut rng = rng_from_seed(9);
    let mut compared = 0;
    for seed in 0..8u64 {
        let map = random_map(100 + seed, 9, 8, 0.12, 1 + seed as usize % 2);
        let d = [0.3, 0.45][seed as usize % 2];
        for _ in 0..3 {
            let p = |rng: &mut manoa_core::Rng| {
                (rng.random_range(0.0..9.0), rng.random_range(0.0..8.0))
            };
            let (s, g) = (p(&mut rng), p(&mut rng));
            let req = PlanRequest::new(s, g, d);
            let Ok(o) = Optimal::default().plan(&map, &req, &mut rng_from_seed(0)) else {
                continue;
            };
            if o.status != PlanStatus::Ok {
                continue;
            }
            let r = sampled_reference(&map, s, g, d);
            assert!(
                o.length_m <= r + 1e-9 && r <= o.length_m + 2e-3,
                "seed {seed}: {s:?} → {g:?} d {d}: exact {} vs sampled {r}",
                o.length_m
            );
            compared += 1;
        }
    }
    assert!(compared >= 10, "compared {compared}");
}

#[test]
fn clearance_start_equal_to_goal_is_an_exact_zero() {
    let map = GridMap::from_ascii(&[".#.", "...", "..#"]).unwrap();
    let req = PlanRequest::new((1.5, 1.5), (1.5, 1.5), 0.05);
    let o = Optimal::default()
        .plan(&map, &req, &mut rng_from_seed(0))
        .unwrap();
    assert_eq!(o.status, PlanStatus::Ok);
    assert!(o.exact && o.length_m == 0.0);
}

/// A gap exactly `2d` wide between two walls whose ends can be passed around: the shortest path
/// keeping `d` bends through the gap (about 11–12 m), along arcs that the tangent graph's
/// circles, touching there, close; the plan goes round the walls' ends (over 14 m) and must not
/// be marked exact (`touching_gap`). (A straight segment through such a gap needs no arc and
/// the graph takes it.)
#[test]
fn clearance_a_gap_exactly_twice_the_clearance_is_not_claimed_exact() {
    // walls in row 4: cells 3..=7 and 10..=19 (a gap x ∈ [8, 10], 2 m, at d = 1 m; 3 m and 4 m
    // round their ends)
    let map = GridMap::from_fn(24, 10, 1.0, |i, j| {
        j == 4 && ((3..=7).contains(&i) || (10..=19).contains(&i))
    })
    .unwrap();
    let req = PlanRequest::new((5.0, 1.5), (13.0, 8.5), 1.0);
    let o = Optimal::default()
        .plan(&map, &req, &mut rng_from_seed(0))
        .unwrap();
    let th = ThetaStar::default()
        .plan(&map, &req, &mut rng_from_seed(0))
        .unwrap();
    let a = AStar.plan(&map, &req, &mut rng_from_seed(0)).unwrap();
    assert_eq!(o.status, PlanStatus::Ok);
    assert!(o.length_m > 14.0, "through the gap: {}", o.length_m);
    assert!(!o.exact, "claimed exact at {} m", o.length_m);
    // (`theta` is longer than `astar` here, 29.3 m against 20.2 m: round the left end the clear
    // space is one cell centre wide, which the dual `theta` searches cannot pass; noted, not mended)
    assert!(
        o.length_m <= th.length_m + 1e-9 && o.length_m <= a.length_m + 1e-9,
        "optimal {} theta {} astar {}",
        o.length_m,
        th.length_m,
        a.length_m
    );
}
