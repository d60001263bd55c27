//! The metaheuristic planners on maps above their `coarse_side` (`global::meta::coarse`): the
//! path is valid with its clearance on the map itself and ends exactly at the request's points,
//! the coarse grid is reported, a passage the coarse grid closes falls back visibly (never a false
//! `no_path`), an unreachable goal stays `no_path`, and maps at or below the threshold are
//! planned exactly as before (`coarse_side = 0` gives the same plan). Small budgets keep it fast.

use manoa_core::global::{PlanRequest, PlanStatus, PlannerOptions, planner_with_options};
use manoa_core::grid::generate::{ObstacleStyle, RandomMapSpec, random_map};
use manoa_core::{GridMap, rng_from_seed};

fn plan(
    name: &str,
    m: &GridMap,
    s: (f64, f64),
    g: (f64, f64),
    d: f64,
    opts: PlannerOptions,
) -> manoa_core::global::Plan {
    planner_with_options(name, &opts.with_f64("fe_budget", 300.0))
        .unwrap()
        .plan(m, &PlanRequest::new(s, g, d), &mut rng_from_seed(4))
        .unwrap()
}

fn blocks(w: usize, h: usize, seed: u64) -> GridMap {
    let style = ObstacleStyle::Blocks { max_side: 6 };
    random_map(&RandomMapSpec::corners(w, h, 0.15, style, seed)).unwrap()
}

#[test]
fn a_large_map_is_planned_on_a_coarse_grid_and_the_path_is_valid_on_the_map() {
    let m = blocks(200, 120, 2);
    let (s, g) = ((0.5, 0.5), (199.5, 119.5));
    for (name, d) in [
        ("manoa", 0.0),
        ("manoa", 0.4),
        ("manoa-plus", 0.4),
        ("hho", 0.0),
    ] {
        {
            let p = plan(name, &m, s, g, d, PlannerOptions::new());
            assert_eq!(p.status, PlanStatus::Ok, "{name} d {d}");
            assert!(p.path.is_valid(&m, d), "{name} d {d}: invalid on the map");
            assert_eq!(p.path.points.first(), Some(&s));
            assert_eq!(p.path.points.last(), Some(&g));
            assert!(
                p.coarse_factor == 2 || p.fallback,
                "{name}: k {}",
                p.coarse_factor
            );
        }
    }
}

#[test]
fn a_passage_the_coarse_grid_closes_falls_back_visibly() {
    // a wall across a 300 × 60 map with a one-cell door: closed on every coarse grid
    let m = GridMap::from_fn(300, 60, 1.0, |i, j| i == 150 && j != 31).unwrap();
    let p = plan(
        "manoa",
        &m,
        (10.5, 30.5),
        (290.5, 30.5),
        0.0,
        PlannerOptions::new(),
    );
    assert_eq!(p.status, PlanStatus::Ok);
    assert!(p.fallback && p.path.is_valid(&m, 0.0));
    // no door: no path at all, also after the fallback
    let shut = GridMap::from_fn(300, 60, 1.0, |i, _| i == 150).unwrap();
    let p = plan(
        "manoa",
        &shut,
        (10.5, 30.5),
        (290.5, 30.5),
        0.0,
        PlannerOptions::new(),
    );
    assert_eq!(p.status, PlanStatus::NoPath);
}

#[test]
fn maps_within_coarse_side_are_planned_on_the_map_itself() {
    let m = blocks(60, 60, 5);
    let (s, g) = ((0.5, 0.5), (59.5, 59.5));
    let with_side = |side: f64| {
        let o = PlannerOptions::new().with_f64("coarse_side", side);
        plan("manoa", &m, s, g, 0.0, o)
    };
    let default = plan("manoa", &m, s, g, 0.0, PlannerOptions::new());
    let off = with_side(0.0);
    assert_eq!(default.coarse_factor, 1);
    assert!(!default.fallback);
    assert_eq!(default.path, off.path);
    // a lower coarse_side coarsens the same map
    let coarse = with_side(30.0);
    assert_eq!(coarse.coarse_factor, 2);
    assert!(coarse.path.is_valid(&m, 0.0));
}

#[test]
fn the_papers_method_at_full_size_on_a_large_map_is_refused_before_it_starts() {
    let m = GridMap::new(700, 20, 1.0).unwrap();
    let req = PlanRequest::new((0.5, 10.5), (699.5, 10.5), 0.0);
    let off = PlannerOptions::new().with_f64("coarse_side", 0.0);
    let t = std::time::Instant::now();
    let e = planner_with_options("manoa", &off)
        .unwrap()
        .plan(&m, &req, &mut rng_from_seed(0))
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("fe_budget = 2000: on a grid of 700 cells a side"),
        "{e}"
    );
    assert!(t.elapsed().as_secs_f64() < 0.5);
    // the default coarse grid (7 × 7 blocks, 100 cells a side) plans it
    let p = planner_with_options("manoa", &PlannerOptions::new())
        .unwrap()
        .plan(&m, &req, &mut rng_from_seed(0))
        .unwrap();
    assert_eq!((p.status, p.coarse_factor), (PlanStatus::Ok, 7));
}
