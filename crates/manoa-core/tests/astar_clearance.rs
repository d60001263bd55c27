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

/// A goal the cached components prove unreachable is answered at once (`global::astar`'s
/// `ends_may_join`): on crowded random maps, where many goals cannot be reached, at clearance 0
/// and at radii around the distances a blocked square can have from a centre, every planner
/// whose status is `astar`'s has the status of [`PlainAStar`] (which never asks the components)
/// and [`ExactStepsAStar`] that of the exact steps (the plain A* on cell centres joined by every
/// step that passes the exact segment test, which its labels must never wrongly cut).
#[test]
fn a_goal_the_components_cut_off_is_no_path_for_every_planner_and_only_then() {
    use manoa_core::global::{Optimal, ThetaStar};
    let mut rng = rng_from_seed(21);
    let (mut no_path, mut ok) = (0u32, 0u32);
    for seed in 0..200u64 {
        let (w, h) = (8 + (seed as usize * 7) % 30, 7 + (seed as usize * 5) % 26);
        let map = random_map(seed, w, h, [0.25, 0.3, 0.35, 0.4][seed as usize % 4]);
        for (q, s, g) in queries(&map, &mut rng, 10) {
            let c_m = [0.0, 0.3, 0.5, std::f64::consts::FRAC_1_SQRT_2, 0.75, 1.12][q as usize % 6];
            let req = PlanRequest::new(s, g, c_m);
            let Ok(plain) = PlainAStar.plan(&map, &req, &mut rng_from_seed(0)) else {
                continue; // a point closer than the clearance to an obstacle
            };
            let at = format!("seed {seed} query {q}: {s:?} → {g:?} at {c_m}");
            let status =
                |p: &dyn GlobalPlanner| p.plan(&map, &req, &mut rng_from_seed(0)).unwrap().status;
            assert_eq!(status(&AStar), plain.status, "astar, {at}");
            assert_eq!(status(&ThetaStar::default()), plain.status, "theta, {at}");
            assert_eq!(status(&Optimal::default()), plain.status, "optimal, {at}");
            let reached = if exact_steps_join(&map, s, g, c_m) {
                PlanStatus::Ok
            } else {
                PlanStatus::NoPath
            };
            assert_eq!(status(&ExactStepsAStar), reached, "exact steps, {at}");
            match plain.status {
                PlanStatus::Ok => ok += 1,
                _ => no_path += 1,
            }
        }
    }
    assert!(no_path > 150 && ok > 150, "{no_path} no_path, {ok} ok");
}

/// Whether the exact steps join `s` and `g` at clearance `c_m` (1 m cells), by a flood over cell
/// centres written from their definition: a start links to the free cells of the 3 × 3 around
/// it whose centre it sees with the clearance (at clearance 0, the cells it touches), a step
/// joins 8-neighbour free cells without cutting a blocked corner and passes the exact segment
/// test, and the goal links as the start does.
fn exact_steps_join(map: &GridMap, s: (f64, f64), g: (f64, f64), c_m: f64) -> bool {
    let (w, h) = (map.width() as i64, map.height() as i64);
    let free = |i: i64, j: i64| i >= 0 && j >= 0 && i < w && j < h && !map.is_blocked(i, j);
    let centre = |i: i64, j: i64| (i as f64 + 0.5, j as f64 + 0.5);
    let links = |p: (f64, f64)| -> Vec<(i64, i64)> {
        let (ci, cj) = (p.0.floor() as i64, p.1.floor() as i64);
        let mut out = Vec::new();
        for j in cj - 1..=cj + 1 {
            for i in ci - 1..=ci + 1 {
                let touches = p.0 >= i as f64
                    && p.0 <= (i + 1) as f64
                    && p.1 >= j as f64
                    && p.1 <= (j + 1) as f64;
                let ok = if c_m == 0.0 {
                    touches && manoa_core::geom::segment_valid(map, p, centre(i, j))
                } else {
                    segment_clear(map, p, centre(i, j), c_m)
                };
                if free(i, j) && ok {
                    out.push((i, j));
                }
            }
        }
        out
    };
    let goals = links(g);
    let mut seen = vec![false; (w * h) as usize];
    let mut stack = links(s);
    for &(i, j) in &stack {
        seen[(j * w + i) as usize] = true;
    }
    while let Some((i, j)) = stack.pop() {
        if goals.contains(&(i, j)) {
            return true;
        }
        for (dx, dy) in [
            (1, 0),
            (0, 1),
            (-1, 0),
            (0, -1),
            (1, 1),
            (-1, 1),
            (-1, -1),
            (1, -1),
        ] {
            let (ni, nj) = (i + dx, j + dy);
            if !free(ni, nj) || seen[(nj * w + ni) as usize] {
                continue;
            }
            if dx != 0 && dy != 0 && !(free(i + dx, j) && free(i, j + dy)) {
                continue;
            }
            if c_m > 0.0 && !segment_clear(map, centre(i, j), centre(ni, nj), c_m) {
                continue;
            }
            seen[(nj * w + ni) as usize] = true;
            stack.push((ni, nj));
        }
    }
    false
}

/// A passage only a diagonal exact step crosses: the cells beside the step are too close to a
/// wall for their centres to keep 0.6 m, the step itself keeps 0.707 m. The labels that prove a
/// goal unreachable must join across it (`grid::inflated::reach_labels`).
#[test]
fn a_diagonal_exact_step_between_two_walls_is_not_cut_off() {
    // two walls, at i = 4 (rows 0–2) and i = 1 (rows 3–6); the step (2, 2) → (3, 3) between them
    let map = GridMap::from_fn(7, 7, 1.0, |i, j| (i == 4 && j <= 2) || (i == 1 && j >= 3)).unwrap();
    let req = PlanRequest::new((2.5, 1.5), (4.5, 4.5), 0.6);
    assert!(exact_steps_join(&map, req.start, req.goal, 0.6));
    for p in [&AStar as &dyn GlobalPlanner, &ExactStepsAStar, &PlainAStar] {
        let plan = p.plan(&map, &req, &mut rng_from_seed(0)).unwrap();
        assert_eq!(plan.status, PlanStatus::Ok, "{}", p.name());
        assert!(plan.path.is_valid(&map, 0.6));
    }
    // at 0.75 m the step does not keep the clearance: no path, for the flood too
    let req = PlanRequest::new((2.5, 1.5), (4.5, 4.5), 0.75);
    assert!(!exact_steps_join(&map, req.start, req.goal, 0.75));
    let plan = ExactStepsAStar
        .plan(&map, &req, &mut rng_from_seed(0))
        .unwrap();
    assert_eq!(plan.status, PlanStatus::NoPath);
}
