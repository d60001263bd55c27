//! Hand-computed cases and properties of the exact segment and polyline tests.

use manoa_core::GridMap;
use manoa_core::geom::{
    bend_ok, point_clear, polyline_clear, polyline_valid, sector_ok, segment_clear, segment_valid,
    segment_valid_general, segment_valid_half_grid,
};
use proptest::prelude::*;

fn map(rows: &[&str]) -> GridMap {
    GridMap::from_ascii(rows).unwrap()
}

fn both(m: &GridMap, p: (f64, f64), q: (f64, f64)) -> bool {
    let a = segment_valid_general(m, p, q);
    let b = segment_valid_half_grid(m, p, q);
    let c = segment_valid_general(m, q, p);
    assert_eq!(a, b, "general vs half-grid {p:?}->{q:?}");
    assert_eq!(a, c, "direction matters {p:?}->{q:?}");
    a
}

#[test]
fn diagonal_pinch_rejected() {
    // blocked (0,1) and (1,0): they touch at the vertex (1,1)
    let m = map(&["#.", ".#"]);
    assert!(!both(&m, (0.5, 0.5), (1.5, 1.5)));
    assert!(!both(&m, (0.0, 0.0), (2.0, 2.0)));
    // along the other diagonal the segment would enter blocked cells
    assert!(!both(&m, (0.5, 1.5), (1.5, 0.5)));
}

#[test]
fn grazing_a_corner_accepted() {
    let m = map(&["..", ".#"]);
    assert!(both(&m, (0.5, 0.5), (1.5, 1.5)));
    assert!(both(&m, (0.0, 0.0), (2.0, 2.0)));
    // off the half grid: a line touching the corner (1, 1) exactly
    assert!(both(&m, (0.25, 0.25), (1.75, 1.75)));
    let m3 = map(&["...", "...", ".#."]);
    // grazing the top-left corner (1,1) of the blocked cell (1,0) at a shallow angle
    assert!(both(&m3, (0.0, 0.5), (2.0, 1.5)));
    assert!(!both(&m3, (0.0, 0.4), (2.0, 1.5)));
}

#[test]
fn along_edge_between_blocked_rejected_beside_free_accepted() {
    // the edge y = 1 between rows 0 and 1, x ∈ [1, 2]: blocked above and below
    let m = map(&[".#.", ".#."]);
    assert!(!both(&m, (0.5, 1.0), (2.5, 1.0)));
    // the vertical edge x = 1 has the free column 0 beside it: fine
    assert!(both(&m, (1.0, 0.0), (1.0, 2.0)));
    let n = map(&["...", ".#.", "..."]);
    assert!(both(&n, (0.0, 1.0), (3.0, 1.0)));
    assert!(both(&n, (1.0, 0.0), (1.0, 3.0)));
    // inside the blocked cell's row: rejected
    assert!(!both(&n, (0.0, 1.5), (3.0, 1.5)));
    // horizontal pass through a pinch along a grid line: NW, SE blocked at (1,1)
    let p = map(&["#..", ".#.", "..."]);
    assert!(!both(&p, (0.5, 2.0), (2.5, 2.0)) || !p.is_blocked(0, 2));
    let q = map(&["#.", ".#"]);
    assert!(!both(&q, (0.0, 1.0), (2.0, 1.0)));
    assert!(!both(&q, (1.0, 0.0), (1.0, 2.0)));
}

#[test]
fn vertex_with_three_free_quadrants_accepted() {
    for rows in [["#.", ".."], [".#", ".."], ["..", "#."], ["..", ".#"]] {
        let m = map(&rows);
        let ok1 = both(&m, (0.5, 0.5), (1.5, 1.5));
        let ok2 = both(&m, (0.5, 1.5), (1.5, 0.5));
        let ok3 = both(&m, (0.0, 1.0), (2.0, 1.0));
        let ok4 = both(&m, (1.0, 0.0), (1.0, 2.0));
        // exactly one diagonal enters the blocked cell; the axis passes graze it
        assert!(ok1 != ok2, "{rows:?}");
        assert!(ok3 && ok4, "{rows:?}");
    }
}

#[test]
fn outside_and_degenerate() {
    let m = map(&["..", ".."]);
    assert!(both(&m, (0.0, 0.0), (2.0, 2.0)));
    assert!(!both(&m, (-0.1, 0.0), (2.0, 2.0)));
    assert!(!segment_valid(&m, (f64::NAN, 0.0), (1.0, 1.0)));
    assert!(!segment_valid(&m, (0.5, 0.5), (f64::INFINITY, 1.0)));
    // along the border: the outside is blocked, the inside free
    assert!(both(&m, (0.0, 0.0), (2.0, 0.0)));
    assert!(both(&m, (2.0, 2.0), (2.0, 0.0)));
    assert!(both(&m, (1.0, 1.0), (1.0, 1.0)));
    let b = map(&["#."]);
    assert!(!both(&b, (0.5, 0.5), (0.5, 0.5)));
    assert!(both(&b, (1.0, 0.5), (1.0, 0.5)));
}

#[test]
fn sector_rule_cases() {
    // [NE, NW, SW, SE]
    let all = [true; 4];
    assert!(sector_ok(all, (-1.0, 0.0), (1.0, 0.0), 0.0));
    // horizontal pass: (NW and NE) or (SW and SE)
    assert!(sector_ok(
        [true, true, false, false],
        (-1.0, 0.0),
        (1.0, 0.0),
        0.0
    ));
    assert!(!sector_ok(
        [true, false, true, false],
        (-1.0, 0.0),
        (1.0, 0.0),
        0.0
    ));
    // a right-angle bend from W to N through the NW quadrant
    assert!(sector_ok(
        [false, true, false, false],
        (-1.0, 0.0),
        (0.0, 1.0),
        -1.0
    ));
}

#[test]
fn bends_at_pinch_vertices() {
    let m = map(&["#.", ".#"]);
    assert!(!polyline_valid(&m, &[(0.5, 0.5), (1.0, 1.0), (1.5, 1.5)]));
    assert!(!polyline_valid(
        &m,
        &[(0.5, 0.5), (1.0, 1.0), (1.0, 1.0), (1.5, 1.5)]
    ));
    assert!(polyline_valid(&m, &[(0.5, 0.5), (1.0, 1.0), (0.6, 0.9)]));
    assert!(!bend_ok(&m, (0.0, 0.0), (1.0, 1.0), (2.0, 2.0)));
    let g = map(&["..", ".#"]);
    assert!(polyline_valid(&g, &[(0.5, 0.5), (1.0, 1.0), (1.5, 1.5)]));
    // bending round the convex corner (1, 1) of the blocked cell (1, 0)
    assert!(polyline_valid(&g, &[(1.5, 1.5), (1.0, 1.0), (0.5, 0.0)]));
    assert!(!polyline_valid(&g, &[]));
}

#[test]
fn clearance_cases() {
    let m = map(&[".....", "..#..", "....."]);
    assert!(segment_clear(&m, (0.5, 2.5), (4.5, 2.5), 0.5));
    assert!(!segment_clear(&m, (0.5, 2.5), (4.5, 2.5), 0.500001));
    // diagonal past the corner (3, 2): distance = |(3,2) − line|
    // diagonal past the top-right corner (3, 2) of the blocked cell: distance 0.5/√5·…
    let (p, q): ((f64, f64), (f64, f64)) = ((2.5, 2.9), (4.2, 2.05));
    // distance from (3, 2) to the line through p, q
    let d = ((q.0 - p.0) * (2.0 - p.1) - (q.1 - p.1) * (3.0 - p.0)).abs()
        / (q.0 - p.0).hypot(q.1 - p.1);
    let m4 = map(&[".....", ".....", "..#..", "....."]);
    assert!(segment_clear(&m4, p, q, d - 1e-9));
    assert!(!segment_clear(&m4, p, q, d + 1e-9));
    assert!(!segment_clear(&m, p, q, 0.2));
    assert!(!segment_clear(&m, (0.5, 2.5), (4.5, 2.5), -1.0));
    assert!(!segment_clear(&m, (0.5, 2.5), (4.5, 2.5), f64::NAN));
    assert!(point_clear(&m, (0.5, 0.5), 0.5));
    assert!(polyline_clear(
        &m,
        &[(0.5, 0.5), (0.5, 2.5), (4.5, 2.5)],
        0.5
    ));
    assert!(!polyline_clear(
        &m,
        &[(0.5, 0.5), (2.5, 0.5), (4.5, 2.5)],
        0.5
    ));
}

// ---------- an independent reference straight from the definition (exact rationals) ----------

/// Sign of the sector rule for a straight pass with direction `d` at vertex `(x, y)`.
fn straight_ok(m: &GridMap, x: i64, y: i64, d: (i128, i128)) -> bool {
    let free = [
        !m.is_blocked(x, y),
        !m.is_blocked(x - 1, y),
        !m.is_blocked(x - 1, y - 1),
        !m.is_blocked(x, y - 1),
    ];
    sector_ok(
        free,
        (-d.0 as f64, -d.1 as f64),
        (d.0 as f64, d.1 as f64),
        0.0,
    )
}

fn reference(m: &GridMap, p: (f64, f64), q: (f64, f64)) -> bool {
    let inside = |r: (f64, f64)| {
        r.0 >= 0.0 && r.1 >= 0.0 && r.0 <= m.width() as f64 && r.1 <= m.height() as f64
    };
    if !inside(p) || !inside(q) || !manoa_core::geom::point_in_free_space(m, p) {
        return false;
    }
    if !manoa_core::geom::point_in_free_space(m, q) {
        return false;
    }
    let (px, py) = ((2.0 * p.0) as i128, (2.0 * p.1) as i128);
    let (dx, dy) = ((2.0 * q.0) as i128 - px, (2.0 * q.1) as i128 - py);
    if dx == 0 && dy == 0 {
        return true;
    }
    // parameters t = s / l of crossings of even doubled coordinates (grid lines)
    let l: i128 = dx.abs().max(1) * dy.abs().max(1) * 2;
    let mut ts: Vec<i128> = vec![0, l];
    for (p0, d) in [(px, dx), (py, dy)] {
        if d == 0 {
            continue;
        }
        let (lo, hi) = (p0.min(p0 + d), p0.max(p0 + d));
        for c in lo..=hi {
            if c % 2 == 0 {
                let s = (c - p0) * l / d;
                if s > 0 && s < l {
                    ts.push(s);
                }
            }
        }
    }
    ts.sort();
    ts.dedup();
    // point at parameter s / l in doubled coordinates times l: (px·l + s·dx, py·l + s·dy)
    let coord = |s: i128| (px * l + s * dx, py * l + s * dy);
    // a doubled·l coordinate: on a grid line iff divisible by 2l; cell index = floor(v / 2l)
    let on_line = |v: i128| v.rem_euclid(2 * l) == 0;
    let cell = |v: i128| v.div_euclid(2 * l) as i64;
    for w in ts.windows(2) {
        // midpoint of the piece: parameter (s0 + s1) / 2; use the doubled sums
        let (ax, ay) = coord(w[0]);
        let (bx, by) = coord(w[1]);
        let (mx2, my2) = (ax + bx, ay + by); // = 2 × midpoint coordinate (doubled·l)
        let (lx, ly) = (on_line_2(mx2, l), on_line_2(my2, l));
        let (cx, cy) = (mx2.div_euclid(4 * l) as i64, my2.div_euclid(4 * l) as i64);
        let ok = match (lx, ly) {
            (false, false) => !m.is_blocked(cx, cy),
            (true, false) => !m.is_blocked(cx, cy) || !m.is_blocked(cx - 1, cy),
            (false, true) => !m.is_blocked(cx, cy) || !m.is_blocked(cx, cy - 1),
            (true, true) => unreachable!(),
        };
        if !ok {
            return false;
        }
    }
    for &s in &ts[1..ts.len() - 1] {
        let (x, y) = coord(s);
        if on_line(x) && on_line(y) && !straight_ok(m, cell(x), cell(y), (dx, dy)) {
            return false;
        }
    }
    true
}

fn on_line_2(v2: i128, l: i128) -> bool {
    v2.rem_euclid(4 * l) == 0
}

fn arb_map() -> impl Strategy<Value = GridMap> {
    (1usize..7, 1usize..7, 0.0f64..0.6, any::<u64>()).prop_map(|(w, h, cov, seed)| {
        let mut s = seed | 1;
        GridMap::from_fn(w, h, 1.0, |_, _| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s % 1000) as f64 / 1000.0 < cov
        })
        .unwrap()
    })
}

fn arb_half(m: &GridMap) -> impl Strategy<Value = (f64, f64)> + use<> {
    let (w, h) = (m.width() as i64, m.height() as i64);
    (-1i64..=2 * w + 1, -1i64..=2 * h + 1).prop_map(|(a, b)| (a as f64 / 2.0, b as f64 / 2.0))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn half_grid_matches_general_and_reference(
        (m, p, q) in arb_map().prop_flat_map(|m| { let a = arb_half(&m); let b = arb_half(&m); (Just(m), a, b) })
    ) {
        let g = segment_valid_general(&m, p, q);
        prop_assert_eq!(g, segment_valid_half_grid(&m, p, q));
        prop_assert_eq!(g, segment_valid(&m, q, p));
        prop_assert_eq!(g, reference(&m, p, q), "reference {:?} -> {:?}\n{:?}", p, q, m.to_ascii_rows());
    }

    #[test]
    fn general_points_symmetric_and_scaled(
        (m, a, b, c, d) in arb_map().prop_flat_map(|m| {
            let (w, h) = (m.width() as f64, m.height() as f64);
            (Just(m), 0.0..=w, 0.0..=h, 0.0..=w, 0.0..=h)
        })
    ) {
        let (p, q) = ((a, b), (c, d));
        let g = segment_valid_general(&m, p, q);
        prop_assert_eq!(g, segment_valid_general(&m, q, p));
        // a valid segment keeps its sub-segments valid
        if g {
            let mid = (0.5 * (a + c), 0.5 * (b + d));
            prop_assert!(segment_valid_general(&m, p, mid) || mid.0 * 2.0 != a + c);
        }
        // clearance 0 is the exact test
        prop_assert_eq!(g, segment_clear(&m, p, q, 0.0));
    }

    #[test]
    fn clearance_is_monotone_and_matches_sampling(
        (m, p, q, d) in arb_map().prop_flat_map(|m| { let a = arb_half(&m); let b = arb_half(&m); (Just(m), a, b, 0.01f64..1.0) })
    ) {
        let c = segment_clear(&m, p, q, d);
        if c {
            prop_assert!(segment_valid(&m, p, q));
            prop_assert!(segment_clear(&m, p, q, d * 0.5));
            // sampled points all have clearance ≥ d
            for k in 0..=50 {
                let t = k as f64 / 50.0;
                let r = (p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1));
                prop_assert!(m.clearance_m(r.0, r.1) >= d - 1e-9, "{:?} {}", r, m.clearance_m(r.0, r.1));
            }
        } else if segment_valid(&m, p, q) {
            // some point on the segment is closer than d: find it by dense sampling
            let mut best = f64::INFINITY;
            for k in 0..=2000 {
                let t = k as f64 / 2000.0;
                let r = (p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1));
                best = best.min(m.clearance_m(r.0, r.1));
            }
            prop_assert!(best < d + 1e-3, "best {} d {}", best, d);
        }
    }
}
