//! Moving AI benchmark rows: A* equals the `.scen` optimum; optimal ≤ A*; Theta* ≥ optimal.
//! Reads `../shared/benchmarks/movingai` next to the repository; skips when it is absent.

use manoa_core::global::{PlanRequest, PlanStatus, planner_by_name};
use manoa_core::{GridMap, rng_from_seed};
use std::path::PathBuf;

fn bench_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/benchmarks/movingai")
}

/// Minimal `.map` parser: the rows after the `map` line, top row first.
fn load_map(path: &std::path::Path) -> GridMap {
    let text = std::fs::read_to_string(path).unwrap();
    let rows: Vec<&str> = text
        .lines()
        .skip_while(|l| l.trim() != "map")
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .collect();
    GridMap::from_ascii(&rows).unwrap()
}

#[test]
fn scen_rows_match() {
    let dir = bench_dir();
    let Ok(rd) = std::fs::read_dir(&dir) else {
        eprintln!("skipped: {} not found", dir.display());
        return;
    };
    let mut scens: Vec<PathBuf> = rd
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "scen"))
        .collect();
    scens.sort();
    let (astar, theta, optimal) = (
        planner_by_name("astar").unwrap(),
        planner_by_name("theta").unwrap(),
        planner_by_name("optimal").unwrap(),
    );
    let mut rng = rng_from_seed(0);
    let mut checked = 0;
    let t0 = std::time::Instant::now();
    for scen in scens {
        let text = std::fs::read_to_string(&scen).unwrap();
        let mut map: Option<(String, GridMap)> = None;
        // every 10th row of the small maps; every 40th on the large ones (debug-build time)
        for (k, line) in text.lines().skip(1).enumerate() {
            let f: Vec<&str> = line.split('\t').collect();
            if f.len() < 9 {
                continue;
            }
            if map.as_ref().is_none_or(|(n, _)| n != f[1]) {
                map = Some((f[1].to_string(), load_map(&dir.join(f[1]))));
            }
            let m = &map.as_ref().unwrap().1;
            let every = if m.width() * m.height() > 10_000 {
                40
            } else {
                10
            };
            if k % every != 0 {
                continue;
            }
            let h = m.height() as f64;
            let p = |x: &str, y: &str| {
                let (x, y): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
                (x + 0.5, h - y - 0.5)
            };
            let (s, g) = (p(f[4], f[5]), p(f[6], f[7]));
            let want: f64 = f[8].parse().unwrap();
            let req = PlanRequest::new(s, g, 0.0);
            let a = astar.plan(m, &req, &mut rng).unwrap();
            assert_eq!(a.status, PlanStatus::Ok, "{} row {}", scen.display(), k + 2);
            assert!(
                (a.length_m - want).abs() < 1e-6,
                "{} row {}: astar {} vs {}",
                scen.display(),
                k + 2,
                a.length_m,
                want
            );
            let o = optimal.plan(m, &req, &mut rng).unwrap();
            let t = theta.plan(m, &req, &mut rng).unwrap();
            assert!(o.length_m <= a.length_m + 1e-9 && t.length_m >= o.length_m - 1e-9);
            assert!(o.path.is_valid(m, 0.0) && t.path.is_valid(m, 0.0));
            checked += 1;
        }
    }
    eprintln!("checked {checked} rows in {:?}", t0.elapsed());
}
