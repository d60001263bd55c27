//! `theta` with a clearance (Lazy Theta* on the clearance space's dual, over the dual's mesh
//! vertices and, with `jump_min_cells = 0`, over its jump points): its paths keep the
//! clearance, are never shorter than the exact optimum, and a corridor the dual cannot pass
//! (one clear centre wide) is still planned (the fallback over cell centres).

use manoa_core::global::{AStar, GlobalPlanner, Optimal, PlanRequest, PlanStatus, ThetaStar};
use manoa_core::{GridMap, rng_from_seed};

mod planner_common;
use planner_common::{queries, random_map};

#[test]
fn paths_keep_the_clearance_and_are_no_shorter_than_the_optimum() {
    let mut rng = rng_from_seed(5);
    let (mut compared, mut jump_sum, mut above_astar) = (0, 0.0, 0);
    for seed in 0..40u64 {
        let (w, h) = (10 + (seed as usize * 7) % 40, 9 + (seed as usize * 11) % 35);
        let map = random_map(seed, w, h, [0.02, 0.05, 0.1, 0.15][seed as usize % 4]);
        for (q, s, g) in queries(&map, &mut rng, 12) {
            let c_m = [0.2, 0.5, 0.9, 1.3][q as usize % 4];
            let req = PlanRequest::new(s, g, c_m);
            let Ok(t) = ThetaStar::default().plan(&map, &req, &mut rng_from_seed(0)) else {
                continue; // a point closer than the clearance to an obstacle
            };
            let o = Optimal::default()
                .plan(&map, &req, &mut rng_from_seed(0))
                .unwrap();
            if t.status != PlanStatus::Ok {
                // theta searches cell centres: a passage no centre path passes is no path
                assert_eq!(o.status, PlanStatus::NoPath, "seed {seed} query {q}");
                continue;
            }
            assert!(
                t.path.is_valid(&map, c_m),
                "seed {seed} query {q}: {s:?} → {g:?}"
            );
            assert_eq!(t.path.points.first(), Some(&s));
            assert_eq!(t.path.points.last(), Some(&g));
            assert_eq!(o.status, PlanStatus::Ok, "seed {seed} query {q}");
            assert!(
                t.length_m >= o.length_m * (1.0 - 1e-9),
                "seed {seed} query {q} {s:?} → {g:?} clearance {c_m}: theta {} below the optimum {} (exact {})",
                t.length_m,
                o.length_m,
                o.exact
            );
            // the bends slid out: still clear, never longer
            let slid = ThetaStar {
                slide_bends: true,
                ..ThetaStar::default()
            };
            let t2 = slid.plan(&map, &req, &mut rng_from_seed(0)).unwrap();
            assert!(t2.path.is_valid(&map, c_m), "seed {seed} query {q} (slid)");
            assert!(
                t2.length_m <= t.length_m + 1e-9,
                "seed {seed} query {q} (slid)"
            );
            assert!(
                t2.length_m >= o.length_m * (1.0 - 1e-9),
                "seed {seed} query {q} (slid)"
            );
            // the jump search on the dual (these maps are below its default size): clear,
            // where asked, never below the optimum, and (`astar_guard`, on by default there)
            // never longer than `astar`; both ways instead (no guard): clear too
            let a = AStar.plan(&map, &req, &mut rng_from_seed(0)).unwrap();
            let both = ThetaStar {
                jump_min_cells: 0,
                astar_guard: false,
                ..ThetaStar::default()
            };
            let t4 = both.plan(&map, &req, &mut rng_from_seed(0)).unwrap();
            assert!(
                t4.path.is_valid(&map, c_m),
                "seed {seed} query {q} (both ways)"
            );
            let jump = ThetaStar {
                jump_min_cells: 0,
                ..ThetaStar::default()
            };
            let t3 = jump.plan(&map, &req, &mut rng_from_seed(0)).unwrap();
            assert_eq!(t3.status, PlanStatus::Ok, "seed {seed} query {q} (jump)");
            assert!(t3.path.is_valid(&map, c_m), "seed {seed} query {q} (jump)");
            assert_eq!(t3.path.points.first(), Some(&s));
            assert_eq!(t3.path.points.last(), Some(&g));
            assert!(
                t3.length_m >= o.length_m * (1.0 - 1e-9),
                "seed {seed} query {q} (jump)"
            );
            assert_eq!(a.status, PlanStatus::Ok, "seed {seed} query {q} (astar)");
            assert!(
                t3.length_m <= a.length_m * (1.0 + 1e-12),
                "seed {seed} query {q} (jump): theta {} above astar {}",
                t3.length_m,
                a.length_m
            );
            above_astar += usize::from(t4.length_m > a.length_m * (1.0 + 1e-12));
            jump_sum += t3.length_m / t.length_m;
            compared += 1;
        }
    }
    println!(
        "jump over mesh length, mean: {:.4} ({compared} paths); both ways without the guard \
         above astar on {above_astar}",
        jump_sum / compared as f64
    );
    assert!(compared > 100, "{compared} paths compared");
}

#[test]
fn a_corridor_one_clear_centre_wide_is_planned_by_the_fallback() {
    // a corridor 3 cells high: at clearance 1.0 only its middle row of centres is clear, so the
    // dual (squares of four clear centres) has no free cell in it
    let map = GridMap::from_ascii(&[
        "##########",
        "..........",
        "..........",
        "..........",
        "##########",
    ])
    .unwrap();
    let req = PlanRequest::new((1.5, 2.5), (8.5, 2.5), 1.0);
    let t = ThetaStar::default()
        .plan(&map, &req, &mut rng_from_seed(0))
        .unwrap();
    assert_eq!(t.status, PlanStatus::Ok);
    assert!(t.path.is_valid(&map, 1.0));
    assert!((t.length_m - 7.0).abs() < 1e-9, "{}", t.length_m);
}
