//! Survey of the Experiment 4 scene (`sim::fig6`) on training seeds (not the suite's): per stack
//! and robot count, the run success (every robot reached), the robot success rate, collisions,
//! holds and waiting time, the deviation from the global paths.
//!
//! `cargo run --release -p manoa-core --example fig6_survey [trials]`

#[path = "scenes/mod.rs"]
mod scenes;

use manoa_core::derive_seed;
use manoa_core::sim::coordination::CoordinationParams;
use scenes::fig6::{FIG6_STACKS, fig6_map, fig6_trial_with};

fn main() {
    let trials: u64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(10);
    println!("map:\n{}", fig6_map().unwrap().to_ascii_rows().join("\n"));
    // COORD="horizon_s,margin_m,tau_s,hold_buffer_m" overrides the defaults; STACKS filters
    let mut cp = CoordinationParams::default();
    if let Ok(v) = std::env::var("COORD") {
        let x: Vec<f64> = v.split(',').map(|t| t.parse().unwrap()).collect();
        (cp.horizon_s, cp.margin_m, cp.tau_s, cp.hold_buffer_m) = (x[0], x[1], x[2], x[3]);
    }
    cp.keep_out = std::env::var("KEEP_OUT").is_ok_and(|v| v == "1");
    let only = std::env::var("STACKS").ok();
    println!(
        "{:<26} {:>6} {:>7} {:>7} {:>6} {:>6} {:>7} {:>8} {:>7}",
        "stack", "robots", "all", "robot", "coll", "tout", "yields", "wait_s", "dev_m"
    );
    for (label, ..) in FIG6_STACKS {
        if only
            .as_deref()
            .is_some_and(|o| !o.split(',').any(|x| x == label))
        {
            continue;
        }
        for n in [4usize, 8] {
            let recs: Vec<_> = (0..trials)
                .map(|k| {
                    let seed = derive_seed(k, &["fig6", "train", &n.to_string()]);
                    fig6_trial_with(label, n, seed, false, &cp).unwrap().0
                })
                .collect();
            let m = |f: &dyn Fn(&scenes::fig6::Fig6Record) -> f64| {
                let v: Vec<f64> = recs.iter().map(f).filter(|x| x.is_finite()).collect();
                v.iter().sum::<f64>() / v.len().max(1) as f64
            };
            println!(
                "{:<26} {:>6} {:>7.2} {:>7.2} {:>6.1} {:>6.1} {:>7.1} {:>8.1} {:>7.2}",
                label,
                n,
                m(&|r| (r.status == "reached") as u8 as f64),
                m(&|r| r.robot_success_rate),
                m(&|r| r.collisions as f64),
                m(&|r| r.timeouts as f64),
                m(&|r| r.yields as f64),
                m(&|r| r.wait_time_s),
                m(&|r| r.mean_deviation_m),
            );
        }
    }
}
