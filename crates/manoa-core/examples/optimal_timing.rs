//! Times the parts of `optimal` on 100×100 maps: `cargo run --release -p manoa-core --example optimal_timing`.
use manoa_core::global::{PlanRequest, planner_by_name};
use manoa_core::grid::generate::{ObstacleStyle, RandomMapSpec, random_map};
use manoa_core::rng_from_seed;
use std::time::Instant;

fn main() {
    for style in [ObstacleStyle::Cells, ObstacleStyle::Blocks { max_side: 3 }] {
        let cov = if style == ObstacleStyle::Cells {
            0.4
        } else {
            0.35
        };
        for q in 0..3 {
            let m =
                random_map(&RandomMapSpec::corners(100, 100, cov, style, 1000 + q)).expect("map");
            let req = PlanRequest::new((0.5, 0.5), (99.5, 99.5), 0.0);
            let mut rng = rng_from_seed(0);
            let mut line = format!("{style:?} {q}:");
            for name in ["shortcut", "theta", "optimal"] {
                let p = planner_by_name(name).expect("planner");
                let mut best = f64::INFINITY;
                let mut plan = None;
                for _ in 0..5 {
                    let t = Instant::now();
                    let r = p.plan(&m, &req, &mut rng).expect("plan");
                    best = best.min(t.elapsed().as_secs_f64() * 1e3);
                    plan = Some(r);
                }
                let r = plan.expect("plan");
                line += &format!(
                    " {name} {best:.2} ms (exp {}, seg {})",
                    r.expansions, r.evaluations
                );
            }
            println!("{line}");
        }
    }
}
