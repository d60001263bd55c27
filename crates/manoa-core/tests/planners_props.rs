//! Properties: `optimal` equals a brute-force visibility graph over all grid vertices;
//! `astar` equals an independent octile Dijkstra; optimal ≤ theta, shortcut ≤ astar; every
//! returned path is valid.

use manoa_core::geom::{Point, segment_valid};
use manoa_core::global::{PlanRequest, PlanStatus, planner_by_name};
use manoa_core::{GridMap, rng_from_seed};
use proptest::prelude::*;

fn random_map(w: usize, h: usize, cov: f64, seed: u64) -> GridMap {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    GridMap::from_fn(w, h, 1.0, |_, _| {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s % 10_000) as f64 / 10_000.0 < cov
    })
    .unwrap()
}

/// Brute force: Dijkstra over start, goal and every grid vertex; a pinch vertex (two blocked
/// cells touching at a corner) is split into one node per free quadrant, reached and left only
/// from inside that quadrant — exactly the polyline bend rule.
fn brute_force(m: &GridMap, s: Point, g: Point) -> f64 {
    if s == g {
        return 0.0;
    }
    let mut nodes: Vec<(Point, Option<u8>)> = vec![(s, None), (g, None)];
    for y in 0..=m.height() as i64 {
        for x in 0..=m.width() as i64 {
            let q = [
                m.is_blocked(x, y),
                m.is_blocked(x - 1, y),
                m.is_blocked(x - 1, y - 1),
                m.is_blocked(x, y - 1),
            ];
            let p = (x as f64, y as f64);
            if q == [true, false, true, false] || q == [false, true, false, true] {
                for k in 0..4u8 {
                    if !q[k as usize] {
                        nodes.push((p, Some(k)));
                    }
                }
            } else if q.iter().any(|b| !b) {
                nodes.push((p, None));
            }
        }
    }
    // does the ray from v towards w leave v inside the closed quadrant k?
    let in_quadrant = |v: Point, w: Point, k: u8| {
        let (dx, dy) = (w.0 - v.0, w.1 - v.1);
        match k {
            0 => dx >= 0.0 && dy >= 0.0,
            1 => dx <= 0.0 && dy >= 0.0,
            2 => dx <= 0.0 && dy <= 0.0,
            _ => dx >= 0.0 && dy <= 0.0,
        }
    };
    let n = nodes.len();
    let mut dist = vec![f64::INFINITY; n];
    let mut done = vec![false; n];
    dist[0] = 0.0;
    loop {
        let mut u = usize::MAX;
        for i in 0..n {
            if !done[i] && dist[i].is_finite() && (u == usize::MAX || dist[i] < dist[u]) {
                u = i;
            }
        }
        if u == usize::MAX {
            return f64::INFINITY;
        }
        if u == 1 {
            return dist[1];
        }
        done[u] = true;
        let (pu, ku) = nodes[u];
        for v in 0..n {
            let (pv, kv) = nodes[v];
            if done[v] || pu == pv {
                continue;
            }
            if ku.is_some_and(|k| !in_quadrant(pu, pv, k))
                || kv.is_some_and(|k| !in_quadrant(pv, pu, k))
            {
                continue;
            }
            let nd = dist[u] + (pv.0 - pu.0).hypot(pv.1 - pu.1);
            if nd < dist[v] && segment_valid(m, pu, pv) {
                dist[v] = nd;
            }
        }
    }
}

/// Independent octile Dijkstra with the Moving AI rule between cell centres.
fn octile_dijkstra(m: &GridMap, s: (i64, i64), g: (i64, i64)) -> f64 {
    let (w, h) = (m.width() as i64, m.height() as i64);
    let idx = |i: i64, j: i64| (j * w + i) as usize;
    let mut dist = vec![f64::INFINITY; (w * h) as usize];
    let mut done = vec![false; (w * h) as usize];
    dist[idx(s.0, s.1)] = 0.0;
    loop {
        let mut best = (f64::INFINITY, 0i64, 0i64);
        for j in 0..h {
            for i in 0..w {
                if !done[idx(i, j)] && dist[idx(i, j)] < best.0 {
                    best = (dist[idx(i, j)], i, j);
                }
            }
        }
        let (du, i, j) = best;
        if du.is_infinite() {
            return du;
        }
        if (i, j) == g {
            return du;
        }
        done[idx(i, j)] = true;
        for dj in -1..=1i64 {
            for di in -1..=1i64 {
                let (a, b) = (i + di, j + dj);
                if (di, dj) == (0, 0) || m.is_blocked(a, b) {
                    continue;
                }
                if di != 0 && dj != 0 && (m.is_blocked(i + di, j) || m.is_blocked(i, j + dj)) {
                    continue;
                }
                let c = if di != 0 && dj != 0 { 2f64.sqrt() } else { 1.0 };
                if du + c < dist[idx(a, b)] {
                    dist[idx(a, b)] = du + c;
                }
            }
        }
    }
}

fn free_points(m: &GridMap, step: f64) -> Vec<Point> {
    let mut out = Vec::new();
    let (w, h) = (m.width() as f64, m.height() as f64);
    let mut y = 0.0;
    while y <= h {
        let mut x = 0.0;
        while x <= w {
            if manoa_core::geom::point_in_free_space(m, (x, y)) {
                out.push((x, y));
            }
            x += step;
        }
        y += step;
    }
    out
}

fn run(name: &str, m: &GridMap, s: Point, g: Point, c: f64) -> manoa_core::global::Plan {
    planner_by_name(name)
        .unwrap()
        .plan(m, &PlanRequest::new(s, g, c), &mut rng_from_seed(1))
        .unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn optimal_equals_brute_force_and_bounds_the_others(
        w in 2usize..=12, h in 2usize..=12, cov in 0.2f64..0.4, seed in any::<u64>(),
        a in any::<u32>(), b in any::<u32>(), quarter in any::<bool>(),
    ) {
        let m = random_map(w, h, cov, seed);
        let pts = free_points(&m, if quarter { 0.25 } else { 0.5 });
        prop_assume!(pts.len() >= 2);
        let (s, g) = (pts[a as usize % pts.len()], pts[b as usize % pts.len()]);
        let bf = brute_force(&m, s, g);
        let o = run("optimal", &m, s, g, 0.0);
        if bf.is_infinite() {
            prop_assert_eq!(o.status, PlanStatus::NoPath);
        } else {
            prop_assert_eq!(o.status, PlanStatus::Ok);
            prop_assert!((o.length_m - bf).abs() < 1e-9, "optimal {} brute {} {:?} -> {:?}\n{:?}", o.length_m, bf, s, g, m.to_ascii_rows());
            prop_assert!(o.exact);
        }
        for name in ["astar", "theta", "shortcut", "optimal"] {
            let p = run(name, &m, s, g, 0.0);
            prop_assert_eq!(p.status, o.status, "{}", name);
            if p.status == PlanStatus::Ok {
                prop_assert!(p.path.is_valid(&m, 0.0), "{} invalid {:?}", name, p.path);
                prop_assert!(p.length_m >= o.length_m - 1e-9, "{} shorter than optimal", name);
                prop_assert_eq!(p.path.points[0], s);
                prop_assert_eq!(*p.path.points.last().unwrap(), g);
            }
        }
    }

    #[test]
    fn astar_is_the_octile_optimum(
        w in 1usize..=15, h in 1usize..=15, cov in 0.0f64..0.45, seed in any::<u64>(),
        a in any::<u32>(), b in any::<u32>(),
    ) {
        let m = random_map(w, h, cov, seed);
        let cells: Vec<(i64, i64)> = (0..h as i64).flat_map(|j| (0..w as i64).map(move |i| (i, j)))
            .filter(|&(i, j)| !m.is_blocked(i, j)).collect();
        prop_assume!(!cells.is_empty());
        let (s, g) = (cells[a as usize % cells.len()], cells[b as usize % cells.len()]);
        let want = octile_dijkstra(&m, s, g);
        let c = |p: (i64, i64)| (p.0 as f64 + 0.5, p.1 as f64 + 0.5);
        let p = run("astar", &m, c(s), c(g), 0.0);
        if want.is_infinite() {
            prop_assert_eq!(p.status, PlanStatus::NoPath);
        } else {
            prop_assert!((p.length_m - want).abs() < 1e-9, "{} vs {}", p.length_m, want);
            let sc = run("shortcut", &m, c(s), c(g), 0.0);
            prop_assert!(sc.length_m <= p.length_m + 1e-9);
        }
    }

    #[test]
    fn clearance_plans_are_valid(
        w in 3usize..=12, h in 3usize..=12, cov in 0.1f64..0.3, seed in any::<u64>(),
        a in any::<u32>(), b in any::<u32>(), d in 0.05f64..0.45,
    ) {
        let m = random_map(w, h, cov, seed);
        let pts: Vec<Point> = free_points(&m, 0.5).into_iter().filter(|&p| manoa_core::geom::point_clear(&m, p, d)).collect();
        prop_assume!(pts.len() >= 2);
        let (s, g) = (pts[a as usize % pts.len()], pts[b as usize % pts.len()]);
        let sc = run("shortcut", &m, s, g, d);
        let o = run("optimal", &m, s, g, d);
        for (name, p) in [("shortcut", &sc), ("optimal", &o), ("astar", &run("astar", &m, s, g, d)), ("theta", &run("theta", &m, s, g, d))] {
            if p.status == PlanStatus::Ok {
                prop_assert!(p.path.is_valid(&m, d), "{} {:?}", name, p.path);
                // only `optimal` proves its length (the tangent graph's segments and arcs)
                prop_assert_eq!(p.exact, name == "optimal", "{}", name);
            }
        }
        if sc.status == PlanStatus::Ok {
            prop_assert!(o.length_m <= sc.length_m + 1e-9);
        }
    }
}
