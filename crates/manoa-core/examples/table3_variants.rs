//! Success of every Table 3 row (DWA, DWA+pred, IDWA, IDWA+, the oracle and the ablation of
//! IDWA+'s parts) on training and test seeds, or on the Python suite's held-out master seeds.
//!
//! `cargo run --release -p manoa-core --example table3_variants [runs] [heldout MASTER...]`
//!
//! Without `heldout`: `runs` training seeds ([`table3_training_seed`]) and `runs` test seeds
//! ([`table3_test_seed`]) per obstacle count. With `heldout`: the trial seeds of
//! `manoa experiment table3 --seed MASTER --runs runs` for each master seed given.
//!
//! Tuning on training seeds: `X_EXT`, `X_TOL` (the gate's `extension_s`, `tier_tolerance_s`) and
//! `X_W_<critic>` (a weight) change every IDWA+ row; `COUNTS=40` picks the obstacle counts.

#[path = "scenes/mod.rs"]
mod scenes;

use rayon::prelude::*;
use scenes::table3::{
    TABLE3_PLANNERS, Table3Scene, table3_test_seed, table3_training_seed, table3_trial,
    table3_trial_with, table3_variant,
};

/// A split's trial seed: `(obstacles, trial) → seed`.
type SeedOf = Box<dyn Fn(usize, u64) -> u64 + Sync>;

fn env(name: &str) -> Option<f64> {
    std::env::var(name).ok().and_then(|v| v.parse().ok())
}

/// One trial's status; IDWA+ rows take the `X_…` overrides.
fn trial(label: &str, n: usize, seed: u64) -> String {
    let (kind, mut p) = table3_variant(label).unwrap();
    if kind != manoa_core::local::PlannerKind::IdwaPlus {
        return table3_trial(label, n, seed, false).unwrap().0.status;
    }
    if let Some(v) = env("X_EXT") {
        p.gate.extension_s = Some(v);
    }
    if let Some(v) = env("X_GROWTH") {
        p.gate.growth_mps = Some(v);
    }
    if let Some(v) = env("X_TOL") {
        p.gate.tier_tolerance_s = Some(v);
    }
    for c in manoa_core::local::PlannerKind::IdwaPlus.critic_names() {
        if let Some(v) = env(&format!("X_W_{c}")) {
            p.weights.insert(c.to_string(), v);
        }
    }
    table3_trial_with("idwa-plus", &p, &Table3Scene::default(), n, seed, false)
        .unwrap()
        .0
        .status
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let runs: u64 = args.first().and_then(|a| a.parse().ok()).unwrap_or(40);
    let only: Option<Vec<String>> = std::env::var("ONLY")
        .ok()
        .map(|v| v.split(',').map(str::to_string).collect());
    let labels: Vec<&str> = TABLE3_PLANNERS
        .iter()
        .copied()
        .filter(|l| only.as_ref().is_none_or(|o| o.iter().any(|x| x == l)))
        .collect();
    let splits: Vec<(String, SeedOf)> = if let Some(k) = args.iter().position(|a| a == "heldout") {
        args[k + 1..]
            .iter()
            .map(|m| {
                let master: u64 = m.parse().expect("a master seed");
                let f: SeedOf = Box::new(move |n, t| {
                    manoa_core::derive_seed(master, &["table3", &n.to_string(), &t.to_string()])
                });
                (format!("master {master}"), f)
            })
            .collect()
    } else {
        vec![
            (
                "train".to_string(),
                Box::new(|_, t| table3_training_seed(t)) as Box<_>,
            ),
            ("test".to_string(), Box::new(|_, t| table3_test_seed(t))),
        ]
    };
    let counts: Vec<usize> = std::env::var("COUNTS")
        .map(|v| v.split(',').map(|x| x.parse().unwrap()).collect())
        .unwrap_or_else(|_| vec![20, 40, 60]);
    println!("| split | obstacles | planner | success | collisions | timeouts |");
    println!("|---|---|---|---|---|---|");
    for (split, seed) in &splits {
        for &n in &counts {
            for &label in &labels {
                let rows: Vec<String> = (0..runs)
                    .into_par_iter()
                    .map(|t| trial(label, n, seed(n, t)))
                    .collect();
                let count = |s: &str| rows.iter().filter(|r| *r == s).count();
                println!(
                    "| {split} | {n} | {label} | {:.3} | {} | {} |",
                    count("reached") as f64 / runs as f64,
                    count("collision"),
                    count("timeout")
                );
            }
        }
    }
}
