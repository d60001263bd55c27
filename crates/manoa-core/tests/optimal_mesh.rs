//! `optimal` at clearance 0 (the interval search on the rectangle mesh) against the
//! visibility-graph search it replaced (`mesh = false`, kept as the reference): same status,
//! the same optimal length, a valid path from the start to the goal, on seeded random maps of
//! single cells and of blocks, with points anywhere in a cell (centres, edges, corners).

use manoa_core::global::{GlobalPlanner, Optimal, PlanRequest, PlanStatus, ThetaStar};
use manoa_core::rng_from_seed;

mod planner_common;
use planner_common::{queries, random_block_map as random_map};

#[test]
fn mesh_lengths_equal_visibility_graph() {
    let mut rng = rng_from_seed(11);
    let mesh = Optimal::default();
    let graph = Optimal {
        prune: true,
        mesh: false,
        ..Optimal::default()
    };
    let mut compared = 0;
    for seed in 0..80u64 {
        let (w, h) = (4 + (seed as usize * 7) % 37, 3 + (seed as usize * 11) % 31);
        let cov = [0.0, 0.1, 0.2, 0.3, 0.4][seed as usize % 5];
        let block = 1 + (seed as usize / 5) % 3;
        let map = random_map(seed, w, h, cov, block);
        for (q, s, g) in queries(&map, &mut rng, 12) {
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
