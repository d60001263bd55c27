//! MANOA planner tests: the grid-insertion initializer, the simplification, the success rate
//! at the default budget (OMPL-style statistical test), and encoding corner cases.

use manoa_core::geom::polyline_clear;
use manoa_core::global::meta::{GridInsertion, PathProblem};
use manoa_core::global::{
    PlanRequest, PlanStatus, PlannerOptions, planner_by_name, planner_with_options, simplify_grid,
};
use manoa_core::grid::generate::{ObstacleStyle, RandomMapSpec, random_map};
use manoa_core::{GridMap, rng_from_seed};
use manoa_optim::Problem;

fn map(n: usize, cov: f64, seed: u64, blocks: bool) -> GridMap {
    let style = if blocks {
        ObstacleStyle::Blocks { max_side: 3 }
    } else {
        ObstacleStyle::Cells
    };
    random_map(&RandomMapSpec::corners(n, n, cov, style, seed)).unwrap()
}

fn corner_problem(m: &GridMap, d: f64) -> PathProblem<'_> {
    let n = m.width() as i64;
    PathProblem::new(
        m,
        (0.5, 0.5),
        (n as f64 - 0.5, n as f64 - 0.5),
        (0, 0),
        (n - 1, n - 1),
        d,
        true,
    )
    .unwrap()
}

#[test]
fn initializer_yields_continuous_valid_paths_or_fails_after_its_cap() {
    for seed in 0..20 {
        let m = map(20, 0.4, seed, seed % 2 == 0);
        let p = corner_problem(&m, 0.0);
        let init = GridInsertion::new(&p);
        let mut rng = rng_from_seed(seed);
        let (mut ok, mut failed) = (0, 0);
        for _ in 0..50 {
            match init.individual(&mut rng) {
                Some((x, cells)) => {
                    ok += 1;
                    assert!(
                        p.continuous(&cells),
                        "seed {seed}: discontinuous joined path"
                    );
                    assert_eq!(cells.first(), Some(&p.encoding().start));
                    assert_eq!(cells.last(), Some(&p.encoding().goal));
                    let e = p.evaluate(&x);
                    assert_eq!(e.violation, 0.0);
                    let dec = p.decode(&x);
                    assert!(p.continuous(&dec.cells));
                    assert!(polyline_clear(&m, &dec.points, 0.0));
                }
                None => failed += 1,
            }
        }
        assert_eq!(ok + failed, 50);
        // the cap: at most 20 draws per requested agent, never more positions than asked
        let xs = manoa_optim::Initializer::positions(&init, p.bounds(), 10, &mut rng).unwrap();
        assert!(xs.len() <= 10);
        for x in &xs {
            assert_eq!(p.evaluate(x).violation, 0.0);
        }
    }
    // a blocked-off goal: no problem at all (the planner reports no path)
    let m = GridMap::from_ascii(&["..#..", "..#..", "..#.."]).unwrap();
    assert!(PathProblem::new(&m, (0.5, 0.5), (4.5, 0.5), (0, 0), (4, 0), 0.0, true).is_none());
}

#[test]
fn simplification_never_makes_a_path_invalid_or_longer() {
    let len = |p: &[(f64, f64)]| {
        p.windows(2)
            .map(|s| (s[1].0 - s[0].0).hypot(s[1].1 - s[0].1))
            .sum::<f64>()
    };
    for seed in 0..20 {
        let m = map(20, 0.35, seed, seed % 2 == 1);
        for d in [0.0, 0.2] {
            let mut p = corner_problem(&m, d);
            p.simplify = false;
            let mut rng = rng_from_seed(seed);
            for _ in 0..20 {
                let x = manoa_optim::UniformInit::draw(p.bounds(), &mut rng);
                let raw = p.decode(&x).points;
                assert!(polyline_clear(&m, &raw, d), "decoded path invalid");
                let s = simplify_grid(&m, &raw, d);
                assert!(polyline_clear(&m, &s, d));
                assert!(len(&s) <= len(&raw) + 1e-9);
            }
        }
    }
}

#[test]
fn manoa_succeeds_on_solvable_maps_in_at_least_99_percent_of_seeds() {
    // OMPL style: 100 seeded trials; with p = 0.99 the chance of ≥ 3 failures is < 8 %, so
    // we allow at most 2 (each trial is a distinct map and planner seed).
    let planner = planner_by_name("manoa").unwrap();
    let mut failures = 0;
    for seed in 0..100u64 {
        let m = map(20, 0.4, 10_000 + seed, seed % 2 == 0);
        let req = PlanRequest::new((0.5, 0.5), (19.5, 19.5), 0.0);
        let plan = planner.plan(&m, &req, &mut rng_from_seed(seed)).unwrap();
        if plan.status != PlanStatus::Ok || !plan.path.is_valid(&m, 0.0) {
            failures += 1;
        } else {
            assert!((plan.path.length() - plan.length_m).abs() < 1e-9);
        }
    }
    assert!(failures <= 2, "{failures} failures in 100 seeds");
}

fn plan_ok(m: &GridMap, s: (f64, f64), g: (f64, f64), d: f64, planner: &str) -> f64 {
    let p =
        planner_with_options(planner, &PlannerOptions::new().with_f64("fe_budget", 200.0)).unwrap();
    let plan = p
        .plan(m, &PlanRequest::new(s, g, d), &mut rng_from_seed(3))
        .unwrap();
    assert_eq!(plan.status, PlanStatus::Ok, "{planner} {s:?} → {g:?}");
    assert!(plan.path.is_valid(m, d), "{planner} invalid path");
    assert_eq!(plan.path.points.first(), Some(&s));
    assert_eq!(plan.path.points.last(), Some(&g));
    plan.length_m
}

#[test]
fn encoding_corner_cases() {
    let open = GridMap::from_ascii(&["........", "........", "........", "........"]).unwrap();
    for planner in ["manoa", "noa", "hho", "woabat", "fho", "so"] {
        // same cell, same row, neighbouring rows, a column-major query
        plan_ok(&open, (0.5, 0.5), (0.5, 0.5), 0.0, planner);
        plan_ok(&open, (0.5, 1.5), (7.5, 1.5), 0.0, planner);
        plan_ok(&open, (0.5, 1.5), (7.5, 2.5), 0.0, planner);
        plan_ok(&open, (3.5, 0.5), (4.5, 3.5), 0.0, planner);
    }
    // same row, wall in between: the path must leave the start's row (and the band)
    let wall = GridMap::from_ascii(&["........", "...#....", "...#....", "...#...."]).unwrap();
    let l = plan_ok(&wall, (0.5, 0.5), (7.5, 0.5), 0.0, "manoa");
    assert!(l > 7.0);
    // a detour outside the band between the start and goal rows
    let u = GridMap::from_ascii(&[
        ".........",
        ".#######.",
        ".#.....#.",
        ".#.###.#.",
        ".#.#...#.",
        ".#.#.###.",
        "...#.....",
    ])
    .unwrap();
    for planner in ["manoa", "noa"] {
        plan_ok(&u, (4.5, 2.5), (2.5, 4.5), 0.0, planner);
    }
    // with a clearance
    let l2 = plan_ok(&wall, (0.5, 0.5), (7.5, 0.5), 0.3, "manoa");
    assert!(l2 >= l - 1e-9);
    // the refinement never lengthens the path
    let m = map(30, 0.35, 5, true);
    let s = (0.5, 0.5);
    let g = (29.5, 29.5);
    let with = planner_by_name("manoa")
        .unwrap()
        .plan(&m, &PlanRequest::new(s, g, 0.0), &mut rng_from_seed(1))
        .unwrap();
    let without = planner_with_options("manoa", &PlannerOptions::new().with_bool("refine", false))
        .unwrap()
        .plan(&m, &PlanRequest::new(s, g, 0.0), &mut rng_from_seed(1))
        .unwrap();
    assert!(with.length_m <= without.length_m + 1e-9);
    // reproducible per seed, with a convergence history
    let again = planner_by_name("manoa")
        .unwrap()
        .plan(&m, &PlanRequest::new(s, g, 0.0), &mut rng_from_seed(1))
        .unwrap();
    assert_eq!(with.path, again.path);
    assert!(!with.convergence.is_empty());
    assert!(
        with.convergence
            .windows(2)
            .all(|w| w[0].0 <= w[1].0 && w[1].1 <= w[0].1)
    );
    // options are validated
    let e = planner_with_options("manoa", &PlannerOptions::new().with_f64("population", 2.5))
        .err()
        .unwrap();
    assert!(e.to_string().contains("population"));
    assert!(
        planner_with_options("hho", &PlannerOptions::new().with_bool("inertia", true)).is_err()
    );
}
