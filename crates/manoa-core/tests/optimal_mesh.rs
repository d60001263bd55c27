//! `optimal` at clearance 0 (the interval search on the rectangle mesh) against the
//! visibility-graph search it replaced (`mesh = false`, kept as the reference): same status,
//! the same optimal length, a valid path from the start to the goal, on seeded random maps of
//! single cells and of blocks, with points anywhere in a cell (centres, edges, corners).

use manoa_core::global::{GlobalPlanner, Optimal, PlanRequest, PlanStatus, ThetaStar};
use manoa_core::{GridMap, rng_from_seed};
use rand::RngExt;

fn random_map(seed: u64, w: usize, h: usize, coverage: f64, block: usize) -> GridMap {
    let mut rng = rng_from_seed(seed);
    let cells: Vec<bool> = (0..(w / block + 1) * (h / block + 1))
        .map(|_| rng.random_range(0.0..1.0) < coverage)
        .collect();
    GridMap::from_fn(w, h, 1.0, |i, j| {
        cells[(j / block) * (w / block + 1) + i / block]
    })
    .unwrap()
}

/// A free point of `map`: a cell centre, an edge midpoint, a corner or an odd point, by `kind`.
fn point(map: &GridMap, rng: &mut manoa_core::Rng, kind: u32) -> Option<(f64, f64)> {
    for _ in 0..50 {
        let (i, j) = (
            rng.random_range(0..map.width()),
            rng.random_range(0..map.height()),
        );
        if map.is_blocked(i as i64, j as i64) {
            continue;
        }
        let (x, y) = (i as f64, j as f64);
        return Some(match kind {
            0 => (x + 0.5, y + 0.5),
            1 => (x, y + 0.5),
            2 => (x + 0.5, y),
            3 => (x, y),
            _ => (x + 0.25, y + 0.75),
        });
    }
    None
}

#[test]
fn mesh_lengths_equal_visibility_graph() {
    let mut rng = rng_from_seed(11);
    let mesh = Optimal::default();
    let graph = Optimal {
        prune: true,
        mesh: false,
    };
    let mut compared = 0;
    for seed in 0..80u64 {
        let (w, h) = (4 + (seed as usize * 7) % 37, 3 + (seed as usize * 11) % 31);
        let cov = [0.0, 0.1, 0.2, 0.3, 0.4][seed as usize % 5];
        let block = 1 + (seed as usize / 5) % 3;
        let map = random_map(seed, w, h, cov, block);
        for q in 0..12u32 {
            let (Some(s), Some(g)) = (
                point(&map, &mut rng, q % 5),
                point(&map, &mut rng, (q / 5) % 5),
            ) else {
                continue;
            };
            let req = PlanRequest::new(s, g, 0.0);
            let Ok(a) = mesh.plan(&map, &req, &mut rng_from_seed(0)) else {
                continue; // a point the request refuses
            };
            let b = graph.plan(&map, &req, &mut rng_from_seed(0)).unwrap();
            assert_eq!(a.status, b.status, "seed {seed} query {q}: {s:?} → {g:?}");
            if a.status == PlanStatus::Ok {
                assert!(
                    (a.length_m - b.length_m).abs() < 1e-9 * (1.0 + b.length_m),
                    "seed {seed} query {q}: {s:?} → {g:?}: mesh {} vs graph {}\n{:?}\n{:?}",
                    a.length_m,
                    b.length_m,
                    a.path.points,
                    b.path.points
                );
                assert!(a.exact);
                assert!(
                    a.path.is_valid(&map, 0.0),
                    "seed {seed} query {q}: {:?}",
                    a.path.points
                );
                assert_eq!(a.path.points.first(), Some(&s));
                assert_eq!(a.path.points.last(), Some(&g));
                let th = ThetaStar::default()
                    .plan(&map, &req, &mut rng_from_seed(0))
                    .unwrap();
                assert!(a.length_m <= th.length_m + 1e-9, "seed {seed} query {q}");
            }
            compared += 1;
        }
    }
    assert!(compared > 500, "compared {compared}");
}
