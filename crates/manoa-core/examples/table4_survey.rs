//! Survey of the Experiment 3 scene (`sim::table4`) on training seeds (not the suite's): per
//! stack, obstacle count and setting, the success rate, the mean growth rate, moving time and
//! smoothness of the successful runs, the share of collisions and timeouts, and the global
//! planner's median time. The numbers behind the scene's entry in `docs/paper-notes.md`.
//!
//! `cargo run --release -p manoa-core --example table4_survey [trials]`

#[path = "scenes/mod.rs"]
mod scenes;

use manoa_core::derive_seed;
use scenes::table4::{TABLE4_STACKS, table4_map, table4_trial};

fn mean(v: &[f64]) -> f64 {
    if v.is_empty() {
        f64::NAN
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

fn main() {
    let trials: u64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(20);
    println!("map:\n{}", table4_map().unwrap().to_ascii_rows().join("\n"));
    println!(
        "{:<12} {:>3} {:>5} {:>7} {:>7} {:>8} {:>7} {:>5} {:>5} {:>5} {:>9}",
        "stack",
        "obs",
        "set",
        "success",
        "growth",
        "time_s",
        "smooth",
        "coll",
        "tout",
        "nopath",
        "global_ms"
    );
    let only = std::env::var("STACKS").ok();
    for (label, _, _) in TABLE4_STACKS {
        if only
            .as_deref()
            .is_some_and(|o| !o.split(',').any(|x| x == label))
        {
            continue;
        }
        for n in [20usize, 40] {
            for setting in ["near", "far"] {
                let recs: Vec<_> = (0..trials)
                    .map(|k| {
                        let seed = derive_seed(k, &["table4", "train", &n.to_string(), setting]);
                        table4_trial(label, n, setting, seed, false).unwrap().0
                    })
                    .collect();
                let ok: Vec<_> = recs.iter().filter(|r| r.status == "reached").collect();
                let count = |s: &str| recs.iter().filter(|r| r.status == s).count();
                let mut gms: Vec<f64> = recs.iter().map(|r| r.global_ms).collect();
                gms.sort_by(f64::total_cmp);
                println!(
                    "{:<12} {:>3} {:>5} {:>7.2} {:>7.3} {:>8.1} {:>7.3} {:>5} {:>5} {:>5} {:>9.1}",
                    label,
                    n,
                    setting,
                    ok.len() as f64 / recs.len() as f64,
                    mean(&ok.iter().map(|r| r.growth_rate).collect::<Vec<_>>()),
                    mean(&ok.iter().map(|r| r.moving_time_s).collect::<Vec<_>>()),
                    mean(&ok.iter().map(|r| r.smoothness).collect::<Vec<_>>()),
                    count("collision"),
                    count("timeout"),
                    count("no_path"),
                    gms[gms.len() / 2]
                );
            }
        }
    }
}
