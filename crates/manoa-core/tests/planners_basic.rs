//! Hand-computed planner cases, request validation and the registry.

use manoa_core::global::{PlanRequest, PlanStatus, planner_by_name, simplify};
use manoa_core::path::Path;
use manoa_core::{Error, GridMap, rng_from_seed};

const NAMES: [&str; 4] = ["astar", "theta", "shortcut", "optimal"];

fn plan(name: &str, m: &GridMap, s: (f64, f64), g: (f64, f64), c: f64) -> manoa_core::global::Plan {
    planner_by_name(name)
        .unwrap()
        .plan(m, &PlanRequest::new(s, g, c), &mut rng_from_seed(0))
        .unwrap()
}

#[test]
fn open_map_straight_line() {
    let m = GridMap::new(10, 10, 1.0).unwrap();
    let a = plan("astar", &m, (0.5, 0.5), (9.5, 3.5), 0.0);
    assert!((a.length_m - (6.0 + 3.0 * 2f64.sqrt())).abs() < 1e-12);
    for n in ["theta", "shortcut", "optimal"] {
        let p = plan(n, &m, (0.5, 0.5), (9.5, 3.5), 0.0);
        assert!((p.length_m - 90f64.sqrt()).abs() < 1e-12, "{n}");
        assert_eq!(p.path.nodes(), 2, "{n}");
    }
}

#[test]
fn around_a_wall_optimum_is_exact() {
    // wall in column 2 rows 0..=2 (from the bottom); go round its top corner (3, 3)
    let m = GridMap::from_ascii(&[".....", ".....", "..#..", "..#..", "..#.."]).unwrap();
    let o = plan("optimal", &m, (0.5, 0.5), (4.5, 0.5), 0.0);
    let want = 2.0 * (1.5f64.powi(2) + 2.5f64.powi(2)).sqrt() + 1.0;
    assert!(
        (o.length_m - want).abs() < 1e-12,
        "{} vs {want}",
        o.length_m
    );
    assert!(o.exact && o.path.is_valid(&m, 0.0));
    for n in NAMES {
        let p = plan(n, &m, (0.5, 0.5), (4.5, 0.5), 0.0);
        assert!(p.path.is_valid(&m, 0.0), "{n}");
        assert!(p.length_m >= want - 1e-12, "{n}");
    }
}

#[test]
fn pinch_blocks_the_diagonal() {
    // the only connection between the two halves is the diagonal pinch at (1, 1)
    let m = GridMap::from_ascii(&["#.", ".#"]).unwrap();
    for n in NAMES {
        let p = plan(n, &m, (0.5, 0.5), (1.5, 1.5), 0.0);
        assert_eq!(p.status, PlanStatus::NoPath, "{n}");
        assert!(p.path.is_empty() && p.length_m.is_infinite());
    }
}

#[test]
fn enclosed_goal_is_no_path_not_error() {
    let m = GridMap::from_ascii(&[".....", ".###.", ".#.#.", ".###.", "....."]).unwrap();
    for n in NAMES {
        assert_eq!(
            plan(n, &m, (0.5, 0.5), (2.5, 2.5), 0.0).status,
            PlanStatus::NoPath
        );
    }
}

#[test]
fn arbitrary_start_and_goal_points() {
    let m = GridMap::from_ascii(&["....", ".#..", "...."]).unwrap();
    for n in NAMES {
        let p = plan(n, &m, (0.1, 0.2), (3.9, 2.7), 0.0);
        assert_eq!(p.path.points.first(), Some(&(0.1, 0.2)));
        assert_eq!(p.path.points.last(), Some(&(3.9, 2.7)));
        assert!(p.path.is_valid(&m, 0.0), "{n} {:?}", p.path);
        // a start on a corner of the blocked cell
        let q = plan(n, &m, (1.0, 1.0), (3.5, 0.5), 0.0);
        assert_eq!(q.status, PlanStatus::Ok);
        assert!(q.path.is_valid(&m, 0.0), "{n} {:?}", q.path);
    }
}

#[test]
fn clearance_paths_keep_it() {
    let m = GridMap::from_ascii(&["......", "......", "..##..", "......", "......"]).unwrap();
    for n in NAMES {
        let p = plan(n, &m, (0.5, 2.5), (5.5, 2.5), 0.3);
        assert_eq!(p.status, PlanStatus::Ok, "{n}");
        assert!(p.path.is_valid(&m, 0.3), "{n} {:?}", p.path);
        // only `optimal` proves its length, with a clearance too (the tangent graph)
        assert_eq!(p.exact, n == "optimal", "{n}");
    }
}

#[test]
fn bad_input_is_an_error_naming_it() {
    let m = GridMap::from_ascii(&["..", ".#"]).unwrap();
    for n in NAMES {
        let pl = planner_by_name(n).unwrap();
        let mut rng = rng_from_seed(0);
        let mut run = |s, g, c| pl.plan(&m, &PlanRequest::new(s, g, c), &mut rng);
        let e = run((f64::NAN, 0.5), (0.5, 0.5), 0.0).unwrap_err();
        assert!(
            matches!(&e, Error::InvalidPoint { name, .. } if name == "start"),
            "{e}"
        );
        let e = run((0.5, 0.5), (5.0, 0.5), 0.0).unwrap_err();
        assert!(e.to_string().starts_with("goal (5, 0.5)"), "{e}");
        let e = run((1.5, 0.5), (0.5, 0.5), 0.0).unwrap_err();
        assert!(e.to_string().contains("blocked"), "{e}");
        let e = run((0.5, 0.5), (0.5, 1.5), 0.6).unwrap_err();
        assert!(e.to_string().starts_with("start (0.5, 0.5)"), "{e}");
        let e = run((0.5, 0.5), (0.5, 1.5), -1.0).unwrap_err();
        assert!(matches!(&e, Error::InvalidParameter { name, .. } if name == "clearance"));
        let e = run((0.5, 0.5), (0.5, 1.5), f64::NAN).unwrap_err();
        assert!(e.to_string().starts_with("clearance"), "{e}");
        assert!(run((0.5, 0.5), (f64::INFINITY, 1.5), 0.0).is_err());
    }
}

#[test]
fn simplify_never_longer_never_invalid() {
    let m = GridMap::from_ascii(&["....", ".#..", "...."]).unwrap();
    let p = Path::new(vec![
        (0.5, 0.5),
        (0.5, 1.5),
        (0.5, 2.5),
        (1.5, 2.5),
        (2.5, 2.5),
        (3.5, 0.5),
    ]);
    assert!(p.is_valid(&m, 0.0));
    let s = simplify(&m, &p, 0.0);
    assert!(s.is_valid(&m, 0.0) && s.length() <= p.length());
    // hand-traced greedy: (0.5,1.5) and (1.5,2.5) go; (0.5,0.5)→(2.5,2.5) and (0.5,2.5)→(3.5,0.5) cut the block
    assert_eq!(
        s.points,
        vec![(0.5, 0.5), (0.5, 2.5), (2.5, 2.5), (3.5, 0.5)]
    );
}

#[test]
fn registry_names() {
    for n in NAMES {
        assert_eq!(planner_by_name(n).unwrap().name(), n);
    }
    let e = planner_by_name("rrt").err().unwrap();
    assert!(
        e.to_string().contains("astar, theta, shortcut, optimal"),
        "{e}"
    );
}
