//! Calibration of Experiment 2 (paper Table 3): success rates of DWA and IDWA at 20/40/60
//! moving obstacles, on training seeds (used to choose IDWA's weights) and test seeds.
//!
//! `cargo run --release -p manoa-core --example table3_calibrate [runs] [search]`
//! With `search`, also grid-searches IDWA's α4…α6 on the training seeds.

use manoa_core::local::PlannerParams;
use manoa_core::sim::table3::{table3_test_seed, table3_training_seed, table3_trial_with};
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

fn rate(planner: &str, params: &PlannerParams, n: usize, seeds: &[u64]) -> Stats {
    let recs: Vec<_> = seeds
        .par_iter()
        .map(|&s| table3_trial_with(planner, params, n, s, false).unwrap().0)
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
    let p = PlannerParams::default();
    println!(
        "| split | obstacles | planner | success | collisions | timeouts | length (m) | time (s) | smoothness (rad/m) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for (split, seeds) in [("train", &train), ("test", &test)] {
        for n in [20, 40, 60] {
            for planner in ["DWA", "IDWA"] {
                let s = rate(planner, &p, n, seeds);
                println!(
                    "| {split} | {n} | {planner} | {:.2} | {} | {} | {:.2} | {:.1} | {:.3} |",
                    s.success, s.collisions, s.timeouts, s.length, s.time, s.smooth
                );
            }
        }
    }
}
