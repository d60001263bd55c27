//! `theta`'s taut pass (option `taut`, on by default at clearance 0): on seeded random maps of
//! single cells and of blocks, the taut path is valid, starts and ends where asked, is never
//! longer than Lazy Theta*'s own path nor shorter than the optimum, and is shorter on some
//! queries (the pass does not just fall back).

use manoa_core::global::{GlobalPlanner, Optimal, PlanRequest, PlanStatus, ThetaStar};
use manoa_core::rng_from_seed;

mod planner_common;
use planner_common::{queries, random_block_map as random_map};

#[test]
fn taut_paths_are_valid_never_longer_and_sometimes_shorter() {
    let mut rng = rng_from_seed(12);
    let raw = ThetaStar {
        taut: false,
        ..ThetaStar::default()
    };
    let (mut compared, mut shorter) = (0, 0);
    for seed in 0..80u64 {
        let (w, h) = (6 + (seed as usize * 7) % 41, 5 + (seed as usize * 11) % 37);
        let cov = [0.1, 0.2, 0.3, 0.4][seed as usize % 4];
        let block = 1 + (seed as usize / 4) % 3;
        let map = random_map(seed, w, h, cov, block);
        for (q, s, g) in queries(&map, &mut rng, 12) {
            let req = PlanRequest::new(s, g, 0.0);
            let Ok(t) = ThetaStar::default().plan(&map, &req, &mut rng_from_seed(0)) else {
                continue; // a point the request refuses
            };
            let r = raw.plan(&map, &req, &mut rng_from_seed(0)).unwrap();
            assert_eq!(t.status, r.status, "seed {seed} query {q}");
            if t.status != PlanStatus::Ok {
                continue;
            }
            let o = Optimal::default()
                .plan(&map, &req, &mut rng_from_seed(0))
                .unwrap();
            assert!(
                t.path.is_valid(&map, 0.0),
                "seed {seed} query {q}: {:?}",
                t.path.points
            );
            assert_eq!(t.path.points.first(), Some(&s));
            assert_eq!(t.path.points.last(), Some(&g));
            assert!(t.length_m <= r.length_m + 1e-9, "seed {seed} query {q}");
            assert!(o.length_m <= t.length_m + 1e-9, "seed {seed} query {q}");
            compared += 1;
            shorter += usize::from(t.length_m < r.length_m - 1e-9);
        }
    }
    eprintln!("taut shorter on {shorter} of {compared} queries");
    assert!(compared > 500, "compared {compared}");
    assert!(
        shorter * 40 > compared,
        "shorter on {shorter} of {compared}"
    );
}
