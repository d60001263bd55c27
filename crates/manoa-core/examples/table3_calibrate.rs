//! Calibration of Experiment 2 (paper Table 3): success rates of DWA and IDWA at 20/40/60
//! moving obstacles, on training seeds (used to choose IDWA's weights) and test seeds.
//!
//! `cargo run --release -p manoa-core --example table3_calibrate [runs] [search]`
//! With `search`, also grid-searches IDWA's α4…α6 on the training seeds.

use manoa_core::local::PlannerParams;
use manoa_core::sim::table3::{
    Table3Scene, table3_test_seed, table3_training_seed, table3_trial_with,
};
use rayon::prelude::*;
use std::collections::BTreeMap;

struct Stats {
    success: f64,
    collisions: usize,
    timeouts: usize,
    length: f64,
    time: f64,
    smooth: f64,
}

fn env(name: &str) -> Option<f64> {
    std::env::var(name).ok().and_then(|v| v.parse().ok())
}

fn scene() -> Table3Scene {
    let d = Table3Scene::default();
    Table3Scene {
        obstacle_radius_m: env("SCENE_R").unwrap_or(d.obstacle_radius_m),
        obstacle_speed_mps: [
            env("SCENE_VLO").unwrap_or(d.obstacle_speed_mps[0]),
            env("SCENE_VHI").unwrap_or(d.obstacle_speed_mps[1]),
        ],
    }
}

fn rate(planner: &str, params: &PlannerParams, n: usize, seeds: &[u64]) -> Stats {
    let sc = scene();
    let recs: Vec<_> = seeds
        .par_iter()
        .map(|&s| {
            table3_trial_with(planner, params, &sc, n, s, false)
                .unwrap()
                .0
        })
        .collect();
    let ok: Vec<_> = recs.iter().filter(|r| r.status == "reached").collect();
    let k = ok.len().max(1) as f64;
    Stats {
        success: ok.len() as f64 / recs.len() as f64,
        collisions: recs.iter().filter(|r| r.status == "collision").count(),
        timeouts: recs.iter().filter(|r| r.status == "timeout").count(),
        length: ok.iter().map(|r| r.path_length_m).sum::<f64>() / k,
        time: ok.iter().map(|r| r.moving_time_s).sum::<f64>() / k,
        smooth: ok.iter().map(|r| r.smoothness).sum::<f64>() / k,
    }
}

fn weights(w: &[(&str, f64)]) -> PlannerParams {
    PlannerParams {
        weights: w
            .iter()
            .map(|(k, v)| (k.to_string(), *v))
            .collect::<BTreeMap<_, _>>(),
        ..Default::default()
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let runs: u64 = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(20);
    let search = args.iter().any(|a| a == "search");
    let train: Vec<u64> = (0..runs).map(table3_training_seed).collect();
    let test: Vec<u64> = (0..runs).map(table3_test_seed).collect();
    if search {
        let mut best = (f64::NEG_INFINITY, String::new());
        for &a4 in &[0.0, 0.5, 1.0] {
            for &a5 in &[0.5, 1.0, 2.0] {
                for &a6 in &[0.0, 0.5, 1.0, 2.0] {
                    let p = weights(&[
                        ("path_following", a4),
                        ("goal_distance", a5),
                        ("danger_zone", a6),
                    ]);
                    let s20 = rate("IDWA", &p, 20, &train).success;
                    let s40 = rate("IDWA", &p, 40, &train).success;
                    let score = s20 + s40;
                    println!("train a4={a4} a5={a5} a6={a6}: 20 → {s20:.2}, 40 → {s40:.2}");
                    if score > best.0 {
                        best = (score, format!("a4={a4} a5={a5} a6={a6}"));
                    }
                }
            }
        }
        println!("best on training seeds: {} (sum {:.2})", best.1, best.0);
    }
    // environment overrides of the weights (W_<critic> for IDWA, D_<critic> for DWA)
    let mut p = PlannerParams::default();
    let mut pi = PlannerParams::default();
    for name in [
        "heading",
        "clearance",
        "velocity",
        "path_following",
        "goal_distance",
        "danger_zone",
    ] {
        if let Some(w) = env(&format!("W_{name}")) {
            pi.weights.insert(name.to_string(), w);
        }
        if let Some(w) = env(&format!("D_{name}")) {
            p.weights.insert(name.to_string(), w);
        }
    }
    let only = std::env::var("ONLY").ok();
    println!("scene: {:?}", scene());
    println!(
        "| split | obstacles | planner | success | collisions | timeouts | length (m) | time (s) | smoothness (rad/m) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for (split, seeds) in [("train", &train), ("test", &test)] {
        for n in [20, 40, 60] {
            for planner in ["DWA", "IDWA"] {
                if only.as_deref().is_some_and(|o| o != planner) {
                    continue;
                }
                let s = rate(planner, if planner == "DWA" { &p } else { &pi }, n, seeds);
                println!(
                    "| {split} | {n} | {planner} | {:.2} | {} | {} | {:.2} | {:.1} | {:.3} |",
                    s.success, s.collisions, s.timeouts, s.length, s.time, s.smooth
                );
            }
        }
    }
}
