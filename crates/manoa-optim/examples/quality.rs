//! Quality check against the spec's reference table: D = 30, population 30, 15,000 FEs,
//! 10 seeds, shifted-rotated Bent Cigar (F1-like) and Rastrigin (F4-like, no 5.12/100
//! scaling), bounds [-100, 100]. Prints median errors (f(x) − 0) beside the reference.
//!
//! `cargo run --release -p manoa-optim --example quality`

use std::collections::BTreeMap;
use std::time::Instant;

use manoa_optim::{Termination, UniformInit, derive_seed, functions, minimize, registry};

fn main() {
    let algorithms = registry::ALGORITHMS;
    let reference: BTreeMap<&str, (&str, &str)> = BTreeMap::from([
        ("so", ("6.0e6", "183")),
        ("noa", ("7.8e6", "294")),
        ("hho", ("4.4e8", "1417")),
        ("woabat", ("WOA 4.5e9 / BA 7.7e10", "WOA 6488 / BA 1.05e5")),
        ("fho", ("4.2e10 (buggy code)", "5.6e4 (buggy code)")),
    ]);
    let params = BTreeMap::from([("pop_size".to_string(), 30.0)]);
    let (dim, budget, seeds) = (30, 15_000, 10);
    println!("D = {dim}, N = 30, {budget} FEs, {seeds} seeds; median best error");
    println!(
        "{:<13} {:>12} {:>26} {:>10} {:>22} {:>9}",
        "algorithm", "F1 (ours)", "F1 (reference)", "F4 (ours)", "F4 (reference)", "ms/run"
    );
    for alg in algorithms {
        let mut cells = Vec::new();
        let mut ms = 0.0;
        for func in ["shifted_rotated_bent_cigar", "shifted_rotated_rastrigin"] {
            let mut errs: Vec<f64> = (0..seeds)
                .map(|s| {
                    let fseed = derive_seed(2017, &[func, &s.to_string()]);
                    let f = functions::by_name(func, dim, fseed).unwrap();
                    let mut o = registry::optimizer(alg, &params).unwrap();
                    let t0 = Instant::now();
                    let term = Termination::evaluations(budget);
                    let run = minimize(
                        &f,
                        &mut *o,
                        &UniformInit,
                        &term,
                        derive_seed(1, &[alg, &s.to_string()]),
                    )
                    .unwrap();
                    ms += t0.elapsed().as_secs_f64() * 1e3;
                    assert_eq!(run.nfev, budget);
                    run.best.cost
                })
                .collect();
            errs.sort_by(f64::total_cmp);
            cells.push((errs[seeds / 2 - 1] + errs[seeds / 2]) / 2.0);
        }
        let (r1, r4) = reference.get(alg).copied().unwrap_or(("-", "-"));
        println!(
            "{:<13} {:>12.3e} {:>26} {:>10.1} {:>22} {:>9.2}",
            alg,
            cells[0],
            r1,
            cells[1],
            r4,
            ms / (2 * seeds) as f64
        );
    }
}
