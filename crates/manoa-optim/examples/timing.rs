//! CPU time per run: D = 30, population 30, 15,000 FEs, every algorithm on sphere and
//! shifted-rotated Rastrigin; prints the median CPU ms per run over `REPS` runs (seeds 0..REPS),
//! plus the time of the 15,000 bare evaluations (the objective alone).
//!
//! `cargo run --release -p manoa-optim --example timing [reps]`

use std::collections::BTreeMap;
use std::hint::black_box;

use manoa_optim::{Problem, Termination, UniformInit, functions, minimize, registry};

/// CPU time of this thread, ms (`CLOCK_THREAD_CPUTIME_ID`): other processes share the
/// cores, so wall time would measure the load, not the code.
#[allow(unsafe_code)] // one libc call; std has no thread CPU clock
fn cpu_ms() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 * 1e3 + ts.tv_nsec as f64 * 1e-6
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn main() {
    let reps: u64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(11);
    let (dim, budget) = (30, 15_000u64);
    let params = BTreeMap::from([("pop_size".to_string(), 30.0)]);
    let funcs = ["sphere", "shifted_rotated_rastrigin"];
    println!("D = {dim}, N = 30, {budget} FEs; median CPU ms per run over {reps} runs");
    print!("{:<13}", "algorithm");
    for f in funcs {
        print!(" {f:>27}");
    }
    println!();
    print!("{:<13}", "(objective)");
    for func in funcs {
        let f = functions::by_name(func, dim, 7).unwrap();
        let x: Vec<f64> = (0..dim).map(|j| j as f64 - 15.0).collect();
        let ms = median(
            (0..reps)
                .map(|_| {
                    let t0 = cpu_ms();
                    for _ in 0..budget {
                        black_box(f.evaluate(black_box(&x)));
                    }
                    cpu_ms() - t0
                })
                .collect(),
        );
        print!(" {ms:>27.3}");
    }
    println!();
    let only = std::env::var("ALG").ok();
    for alg in ["noa", "hho", "woabat", "fho", "so", "random"] {
        if only.as_deref().is_some_and(|o| o != alg) {
            continue;
        }
        print!("{alg:<13}");
        for func in funcs {
            let f = functions::by_name(func, dim, 7).unwrap();
            let ms = median(
                (0..reps)
                    .map(|s| {
                        let mut o = registry::optimizer(alg, &params).unwrap();
                        let t0 = cpu_ms();
                        let run = minimize(
                            &f,
                            &mut *o,
                            &UniformInit,
                            &Termination::evaluations(budget),
                            s,
                        )
                        .unwrap();
                        let ms = cpu_ms() - t0;
                        assert_eq!(run.nfev, budget);
                        black_box(run.best.cost);
                        ms
                    })
                    .collect(),
            );
            print!(" {ms:>27.3}");
        }
        println!();
    }
}
