//! Small helpers shared by the algorithms.

use crate::problem::{Agent, compare};

/// Index of the best agent under the feasibility-first order (first one on ties).
pub(crate) fn best_index(pop: &[Agent]) -> usize {
    let mut b = 0;
    for (i, a) in pop.iter().enumerate().skip(1) {
        if a.eval.better_than(&pop[b].eval) {
            b = i;
        }
    }
    b
}

/// Index of the worst agent (first one on ties).
pub(crate) fn worst_index(pop: &[Agent]) -> usize {
    let mut w = 0;
    for (i, a) in pop.iter().enumerate().skip(1) {
        if compare(&a.eval, &pop[w].eval) == std::cmp::Ordering::Greater {
            w = i;
        }
    }
    w
}

/// Per-dimension mean of the population, written into `out`.
pub(crate) fn column_mean(pop: &[Agent], out: &mut [f64]) {
    out.fill(0.0);
    for a in pop {
        for (o, v) in out.iter_mut().zip(&a.x) {
            *o += v;
        }
    }
    let n = pop.len() as f64;
    for o in out.iter_mut() {
        *o /= n;
    }
}
