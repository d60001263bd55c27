//! The jump-point `astar` against the plain A* over every cell: same status, same optimal
//! length, a valid path through cell centres, on seeded random maps and points anywhere in a
//! cell (centres, edges, corners: several start and goal cells).

use manoa_core::global::{AStar, GlobalPlanner, PlainAStar, PlanRequest, PlanStatus};
use manoa_core::{GridMap, rng_from_seed};

mod planner_common;
use planner_common::{queries, random_map};

#[test]
fn jps_lengths_equal_plain_astar() {
    let mut rng = rng_from_seed(7);
    let mut compared = 0;
    for seed in 0..72u64 {
        // small maps, then maps wider and taller than 64 cells (several bit words a line)
        let (w, h) = if seed < 60 {
            (5 + (seed as usize * 7) % 40, 4 + (seed as usize * 11) % 35)
        } else {
            (
                60 + (seed as usize * 13) % 90,
                62 + (seed as usize * 7) % 80,
            )
        };
        let cov = [0.0, 0.1, 0.2, 0.3, 0.4][seed as usize % 5];
        let map = random_map(seed, w, h, cov);
        for (q, s, g) in queries(&map, &mut rng, 20) {
            let req = PlanRequest::new(s, g, 0.0);
            let Ok(a) = AStar.plan(&map, &req, &mut rng_from_seed(0)) else {
                continue; // a point the request refuses (e.g. a corner between two blocked cells)
            };
            let b = PlainAStar.plan(&map, &req, &mut rng_from_seed(0)).unwrap();
            assert_eq!(a.status, b.status, "seed {seed} query {q}: {s:?} → {g:?}");
            if a.status == PlanStatus::Ok {
                assert!(
                    (a.length_m - b.length_m).abs() < 1e-9,
                    "seed {seed} query {q}: {s:?} → {g:?}: jps {} vs plain {}",
                    a.length_m,
                    b.length_m
                );
                assert!(a.path.is_valid(&map, 0.0), "seed {seed} query {q}");
                assert_eq!(a.path.points.first(), Some(&s));
                assert_eq!(a.path.points.last(), Some(&g));
                // every step between cell centres is one 8-connected step
                let n = a.path.points.len();
                let inner = &a.path.points[1.min(n)..n.saturating_sub(1).max(1.min(n))];
                for w in inner.windows(2) {
                    let (dx, dy) = ((w[1].0 - w[0].0).abs(), (w[1].1 - w[0].1).abs());
                    assert!(
                        dx <= 1.0 && dy <= 1.0 && dx + dy > 0.0,
                        "seed {seed}: step {w:?}"
                    );
                }
            }
            compared += 1;
        }
    }
    assert!(compared > 600, "compared {compared}");
}

#[test]
fn jps_open_map_and_walls() {
    // a long corridor with a gap: the jump scans cross the whole map
    let mut rows = vec![".".repeat(300); 200];
    rows[100] = format!("{}.{}", "#".repeat(150), "#".repeat(149));
    let refs: Vec<&str> = rows.iter().map(|s| s.as_str()).collect();
    let map = GridMap::from_ascii(&refs).unwrap();
    for (s, g) in [
        ((0.5, 0.5), (299.5, 199.5)),
        ((10.0, 10.0), (250.0, 190.0)),
        ((150.5, 50.5), (150.5, 150.5)),
    ] {
        let req = PlanRequest::new(s, g, 0.0);
        let a = AStar.plan(&map, &req, &mut rng_from_seed(0)).unwrap();
        let b = PlainAStar.plan(&map, &req, &mut rng_from_seed(0)).unwrap();
        assert!((a.length_m - b.length_m).abs() < 1e-9, "{s:?} → {g:?}");
        assert!(
            a.expansions < b.expansions / 10,
            "{} vs {}",
            a.expansions,
            b.expansions
        );
    }
}
