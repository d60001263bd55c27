//! `astar` with a clearance: jump points on the inflated map. Every step it may take between
//! clear cell centres keeps the clearance along its whole length (the exact segment test), and
//! its lengths equal the plain A* on the same configuration space.

use manoa_core::geom::segment_clear;
use manoa_core::global::{
    AStar, ExactStepsAStar, GlobalPlanner, PlainAStar, PlanRequest, PlanStatus,
};
use manoa_core::{GridMap, rng_from_seed};
use rand::RngExt;

mod planner_common;
use planner_common::{queries, random_map};

/// Radii (grid units) at and around the distances a blocked square can have from a centre.
const RADII: [f64; 10] = [
    0.3,
    0.5,
    0.6,
    std::f64::consts::FRAC_1_SQRT_2,
    0.75,
    1.0,
    1.12,
    1.5,
    1.58,
    2.3,
];

#[test]
fn every_step_between_clear_centres_keeps_the_clearance() {
    let mut checked = 0u64;
    for seed in 0..60u64 {
        let (w, h) = (6 + (seed as usize * 7) % 20, 5 + (seed as usize * 5) % 18);
        let map = random_map(seed, w, h, [0.05, 0.1, 0.2, 0.3][seed as usize % 4]);
        for &r in &RADII {
            // the planners' space: widened by 1e-9 (a centre exactly at the clearance, to the
            // last bit, may fail the segment test's squared comparison)
            let space = map.inflate(r + 1e-9).unwrap();
            let free = |i: i64, j: i64| !space.is_blocked(i, j);
            for j in 0..h as i64 {
                for i in 0..w as i64 {
                    if !free(i, j) {
                        continue;
                    }
                    let a = (i as f64 + 0.5, j as f64 + 0.5);
                    for (dx, dy) in [(1, 0), (0, 1), (1, 1), (-1, 1)] {
                        let (ni, nj) = (i + dx, j + dy);
                        let allowed = free(ni, nj)
                            && (dx == 0 || dy == 0 || (free(i + dx, j) && free(i, j + dy)));
                        if !allowed {
                            continue;
                        }
                        let b = (ni as f64 + 0.5, nj as f64 + 0.5);
                        assert!(
                            segment_clear(&map, a, b, r),
                            "seed {seed}, radius {r}: step {a:?} → {b:?}"
                        );
                        checked += 1;
                    }
                }
            }
        }
    }
    assert!(checked > 50_000, "{checked} steps checked");
}

#[test]
fn lengths_equal_plain_astar_on_the_same_space_and_paths_keep_the_clearance() {
    let mut rng = rng_from_seed(3);
    let (mut compared, mut shorter) = (0, 0);
    for seed in 0..40u64 {
        let (w, h) = if seed < 30 {
            (8 + (seed as usize * 7) % 40, 7 + (seed as usize * 11) % 35)
        } else {
            (
                70 + (seed as usize * 13) % 60,
                66 + (seed as usize * 7) % 50,
            )
        };
        let map = random_map(seed, w, h, [0.02, 0.05, 0.1, 0.15][seed as usize % 4]);
        for (q, s, g) in queries(&map, &mut rng, 12) {
            let c_m = [0.2, 0.5, 0.9, 1.3][q as usize % 4];
            let req = PlanRequest::new(s, g, c_m);
            let Ok(a) = AStar.plan(&map, &req, &mut rng_from_seed(0)) else {
                continue; // a point closer than the clearance to an obstacle
            };
            let b = PlainAStar.plan(&map, &req, &mut rng_from_seed(0)).unwrap();
            assert_eq!(a.status, b.status, "seed {seed} query {q}: {s:?} → {g:?}");
            if a.status == PlanStatus::Ok {
                assert!(
                    (a.length_m - b.length_m).abs() < 1e-9,
                    "seed {seed} query {q}: jps {} vs plain {}",
                    a.length_m,
                    b.length_m
                );
                assert!(a.path.is_valid(&map, c_m), "seed {seed} query {q}");
                assert_eq!(a.path.points.first(), Some(&s));
                assert_eq!(a.path.points.last(), Some(&g));
                // the older graph (every step that keeps the clearance) contains the space's
                let e = ExactStepsAStar
                    .plan(&map, &req, &mut rng_from_seed(0))
                    .unwrap();
                assert_eq!(e.status, PlanStatus::Ok, "seed {seed} query {q}");
                assert!(e.length_m <= a.length_m + 1e-9, "seed {seed} query {q}");
                assert!(e.path.is_valid(&map, c_m), "seed {seed} query {q}");
                shorter += (e.length_m < a.length_m - 1e-9) as usize;
                compared += 1;
            }
        }
    }
    assert!(compared > 100, "{compared} paths compared");
    // the two graphs differ (diagonal steps beside a centre too close to an obstacle)
    assert!(
        shorter > 0,
        "exact steps shorter on {shorter} of {compared}"
    );
}

#[test]
fn the_inflated_copy_is_cached_and_forgotten_when_the_map_changes() {
    let mut map = GridMap::from_ascii(&["......", "......", "......", "......"]).unwrap();
    let req = PlanRequest::new((0.5, 0.5), (5.5, 3.5), 0.4);
    let a = AStar.plan(&map, &req, &mut rng_from_seed(0)).unwrap();
    assert_eq!(a.status, PlanStatus::Ok);
    // a wall across the map: the cached copy must not be reused
    for j in 0..4 {
        map.set_blocked(3, j, true);
    }
    let b = AStar.plan(&map, &req, &mut rng_from_seed(0)).unwrap();
    assert_eq!(b.status, PlanStatus::NoPath);
}

/// The dual of the clearance space (`grid::ClearSpace::dual`, rebuilt here by its definition):
/// every point of a square spanned by four clear centres keeps the clearance.
#[test]
fn every_point_between_four_clear_centres_keeps_the_clearance() {
    let mut rng = rng_from_seed(11);
    let mut checked = 0u64;
    for seed in 0..40u64 {
        let (w, h) = (6 + (seed as usize * 7) % 20, 5 + (seed as usize * 5) % 18);
        let map = random_map(seed, w, h, [0.05, 0.1, 0.2, 0.3][seed as usize % 4]);
        for &r in &RADII {
            let space = map.inflate(r + 1e-9).unwrap();
            for j in 0..h as i64 - 1 {
                for i in 0..w as i64 - 1 {
                    let free = [(0, 0), (1, 0), (0, 1), (1, 1)]
                        .iter()
                        .all(|&(a, b)| !space.is_blocked(i + a, j + b));
                    if !free {
                        continue;
                    }
                    let (x0, y0) = (i as f64 + 0.5, j as f64 + 0.5);
                    let mut pts = vec![(0.5, 0.5), (0.5, 0.0), (0.0, 0.5), (1.0, 0.5), (0.5, 1.0)];
                    pts.extend(
                        (0..6).map(|_| (rng.random_range(0.0..1.0), rng.random_range(0.0..1.0))),
                    );
                    for (u, v) in pts {
                        let c = map.clearance_m(x0 + u, y0 + v);
                        assert!(
                            c >= r - 1e-9,
                            "seed {seed}, radius {r}: ({}, {}) has clearance {c}",
                            x0 + u,
                            y0 + v
                        );
                        checked += 1;
                    }
                }
            }
        }
    }
    assert!(checked > 20_000, "{checked} points checked");
}
