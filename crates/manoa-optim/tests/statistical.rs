//! Every algorithm beats random search at equal FEs on shifted functions (median over 20
//! seeds).

use std::collections::BTreeMap;

use manoa_optim::{Termination, UniformInit, derive_seed, functions, minimize, registry};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    (v[v.len() / 2 - 1] + v[v.len() / 2]) / 2.0
}

fn medians(alg: &str, func: &str) -> f64 {
    let params = BTreeMap::from([("pop_size".to_string(), 20.0)]);
    let costs = (0..20)
        .map(|trial| {
            let seed = derive_seed(0, &["statistical", func, &trial.to_string()]);
            let f = functions::by_name(func, 10, seed).unwrap();
            let mut o = registry::optimizer(alg, &params).unwrap();
            let run = minimize(
                &f,
                &mut *o,
                &UniformInit,
                &Termination::evaluations(2_000),
                seed,
            );
            run.unwrap().best.cost
        })
        .collect();
    median(costs)
}

#[test]
fn every_algorithm_beats_random_search() {
    for func in [
        "shifted_sphere",
        "shifted_rastrigin",
        "shifted_rotated_bent_cigar",
    ] {
        let random = medians("random", func);
        for alg in registry::ALGORITHMS.iter().filter(|a| **a != "random") {
            let m = medians(alg, func);
            assert!(
                m < random,
                "{alg} on {func}: median {m} vs random search {random}"
            );
        }
    }
}
