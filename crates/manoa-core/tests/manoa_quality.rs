//! Quality of MANOA against the exact optimum on seeded random maps (20–50 cells, 30–40 %
//! coverage, "cells" and "blocks" styles). Ignored by default (slow in the dev profile); run
//! `cargo test --release -p manoa-core --test manoa_quality -- --ignored --nocapture`.
//! `MANOA_SEEDS=lo..hi` picks the map seeds (training 0..40, held-out 1000..1040).

use manoa_core::global::{
    PlanRequest, PlanStatus, PlannerOptions, planner_by_name, planner_with_options,
};
use manoa_core::grid::generate::{ObstacleStyle, RandomMapSpec, random_map, random_query};
use manoa_core::{GridMap, rng_from_seed};

fn instance(seed: u64) -> (GridMap, (f64, f64), (f64, f64), String) {
    let sizes = [20usize, 30, 40, 50];
    let covs = [0.30, 0.35, 0.40];
    let n = sizes[(seed % 4) as usize];
    let cov = covs[((seed / 4) % 3) as usize];
    let blocks = (seed / 12).is_multiple_of(2);
    let style = if blocks {
        ObstacleStyle::Blocks { max_side: 3 }
    } else {
        ObstacleStyle::Cells
    };
    let corners = !(seed / 24).is_multiple_of(2);
    let mut spec = RandomMapSpec::corners(n, n, cov, style, seed);
    if !corners {
        spec.keep_free.clear();
    }
    let m = random_map(&spec).unwrap();
    let (s, g) = if corners {
        ((0.5, 0.5), (n as f64 - 0.5, n as f64 - 0.5))
    } else {
        let (a, b) = random_query(&m, seed, 0.5 * n as f64).unwrap();
        (
            (a.0 as f64 + 0.5, a.1 as f64 + 0.5),
            (b.0 as f64 + 0.5, b.1 as f64 + 0.5),
        )
    };
    let name = format!(
        "{}{}-{n}-{}",
        if blocks { "blocks" } else { "cells" },
        (cov * 100.0) as u32,
        if corners { "corners" } else { "random" }
    );
    (m, s, g, name)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    if v.is_empty() {
        return f64::NAN;
    }
    let k = v.len() / 2;
    if v.len() % 2 == 1 {
        v[k]
    } else {
        0.5 * (v[k - 1] + v[k])
    }
}

#[test]
#[ignore]
fn ratio_to_optimum() {
    let range = std::env::var("MANOA_SEEDS").unwrap_or_else(|_| "0..40".into());
    let (lo, hi) = range.split_once("..").unwrap();
    let (lo, hi): (u64, u64) = (lo.parse().unwrap(), hi.parse().unwrap());
    let configs: Vec<(&str, &str, PlannerOptions)> = vec![
        ("manoa (paper)", "manoa", PlannerOptions::new()),
        ("manoa-plus", "manoa-plus", PlannerOptions::new()),
        (
            "plus -corridor",
            "manoa-plus",
            PlannerOptions::new().with_f64("corridor", 0.0),
        ),
        (
            "plus -seed",
            "manoa-plus",
            PlannerOptions::new().with_bool("seed_astar", false),
        ),
        (
            "plus init only",
            "manoa-plus",
            PlannerOptions::new().with_f64("fe_budget", 30.0),
        ),
        ("shortcut", "shortcut", PlannerOptions::new()),
        ("theta", "theta", PlannerOptions::new()),
    ];
    let opt = planner_by_name("optimal").unwrap();
    let mut ratios = vec![Vec::new(); configs.len()];
    let mut times = vec![Vec::new(); configs.len()];
    let mut fails = vec![0; configs.len()];
    for seed in lo..hi {
        let (m, s, g, name) = instance(seed);
        let req = PlanRequest::new(s, g, 0.0);
        let best = opt.plan(&m, &req, &mut rng_from_seed(0)).unwrap();
        assert_eq!(best.status, PlanStatus::Ok);
        let mut line = format!("{seed:5} {name:24} opt {:8.3}", best.length_m);
        for (k, (label, planner, o)) in configs.iter().enumerate() {
            let p = planner_with_options(planner, o).unwrap();
            let plan = p.plan(&m, &req, &mut rng_from_seed(7)).unwrap();
            if plan.status != PlanStatus::Ok || !plan.path.is_valid(&m, 0.0) {
                fails[k] += 1;
                line += &format!("  {label} FAIL");
                continue;
            }
            let r = plan.length_m / best.length_m;
            ratios[k].push(r);
            times[k].push(plan.wall_time_s * 1e3);
            line += &format!("  {label} {r:.4}");
        }
        println!("{line}");
    }
    for (k, (label, _, _)) in configs.iter().enumerate() {
        println!(
            "{label:16} median ratio {:.4}  mean {:.4}  max {:.4}  fails {}  median ms {:.2}",
            median(ratios[k].clone()),
            ratios[k].iter().sum::<f64>() / ratios[k].len() as f64,
            ratios[k].iter().cloned().fold(0.0, f64::max),
            fails[k],
            median(times[k].clone())
        );
    }
}

#[test]
#[ignore]
fn timing_30() {
    for (label, o) in [
        ("default", PlannerOptions::new()),
        ("fe100", PlannerOptions::new().with_f64("fe_budget", 100.0)),
        (
            "uniform",
            PlannerOptions::new().with_bool("grid_init", false),
        ),
        ("norefine", PlannerOptions::new().with_bool("refine", false)),
        (
            "nosimplify",
            PlannerOptions::new()
                .with_bool("simplify", false)
                .with_bool("refine", false),
        ),
    ] {
        let p = planner_with_options("manoa-plus", &o).unwrap();
        let mut ts = Vec::new();
        for seed in 0..10u64 {
            let m = random_map(&RandomMapSpec::corners(
                30,
                30,
                0.4,
                ObstacleStyle::Blocks { max_side: 3 },
                seed,
            ))
            .unwrap();
            let req = PlanRequest::new((0.5, 0.5), (29.5, 29.5), 0.0);
            let t = std::time::Instant::now();
            p.plan(&m, &req, &mut rng_from_seed(7)).unwrap();
            ts.push(t.elapsed().as_secs_f64() * 1e3);
        }
        println!("{label:12} median ms {:.2}", median(ts));
    }
}
