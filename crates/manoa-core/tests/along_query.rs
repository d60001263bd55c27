//! Option `along_query` of `theta` and `optimal` (`global::along`): a mostly vertical query is
//! searched on the map's transpose and its path swapped back. On seeded random maps, with
//! points anywhere in a cell: the plan is, point for point, the swapped plan of the swapped
//! query on [`GridMap::transposed`] with the option off (so the swap is exact both ways);
//! `optimal`'s length is the same with the option on and off; a query that is not mostly
//! vertical is planned as without the option.

use manoa_core::global::{GlobalPlanner, Optimal, Plan, PlanRequest, PlanStatus, ThetaStar};
use manoa_core::rng_from_seed;

mod planner_common;
use planner_common::{queries, random_block_map as random_map};

fn swapped(p: &Plan) -> Vec<(f64, f64)> {
    p.path.points.iter().map(|&(x, y)| (y, x)).collect()
}

#[test]
fn along_query_is_the_transposed_search_swapped_back() {
    let mut rng = rng_from_seed(5);
    let planners: [(Box<dyn GlobalPlanner>, Box<dyn GlobalPlanner>); 2] = [
        (
            Box::new(ThetaStar::default()),
            Box::new(ThetaStar {
                along_query: false,
                ..ThetaStar::default()
            }),
        ),
        (
            Box::new(Optimal::default()),
            Box::new(Optimal {
                along_query: false,
                ..Optimal::default()
            }),
        ),
    ];
    let (mut vertical, mut other) = (0, 0);
    for seed in 0..60u64 {
        let (w, h) = (4 + (seed as usize * 7) % 29, 3 + (seed as usize * 11) % 31);
        let cov = [0.0, 0.1, 0.2, 0.3, 0.4][seed as usize % 5];
        let map = random_map(seed, w, h, cov, 1 + (seed as usize / 5) % 3);
        let t = map.transposed();
        for (q, s, g) in queries(&map, &mut rng, 10) {
            let req = PlanRequest::new(s, g, 0.0);
            let treq = PlanRequest::new((s.1, s.0), (g.1, g.0), 0.0);
            let is_vertical = (g.1 - s.1).abs() > (g.0 - s.0).abs();
            for (on, off) in &planners {
                let Ok(a) = on.plan(&map, &req, &mut rng_from_seed(0)) else {
                    continue; // a point the request refuses
                };
                let b = off.plan(&map, &req, &mut rng_from_seed(0)).unwrap();
                let c = off.plan(t, &treq, &mut rng_from_seed(0)).unwrap();
                let at = format!("{} seed {seed} query {q}: {s:?} → {g:?}", on.name());
                assert_eq!(a.status, b.status, "{at}");
                assert_eq!(a.status, c.status, "{at}");
                if a.status != PlanStatus::Ok {
                    continue;
                }
                if is_vertical {
                    vertical += 1;
                    assert_eq!(a.path.points, swapped(&c), "{at}");
                } else {
                    other += 1;
                    assert_eq!(a.path.points, b.path.points, "{at}");
                }
                if on.name() == "optimal" {
                    assert!(
                        (a.length_m - b.length_m).abs() < 1e-9 * (1.0 + b.length_m),
                        "{at}: {} vs {}",
                        a.length_m,
                        b.length_m
                    );
                }
            }
        }
    }
    assert!(vertical > 200 && other > 200, "{vertical} / {other}");
}
