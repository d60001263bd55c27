//! Convergence history of a run and the population diversity measure.

use crate::problem::{Agent, Bounds};
use crate::scratch::Scratch;

/// One improvement of the best-so-far point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Improvement {
    /// Evaluations used when the improvement was found (1-based count).
    pub fes: u64,
    /// Best-so-far cost after it.
    pub cost: f64,
    /// Best-so-far violation after it.
    pub violation: f64,
}

/// The state after one pass (pass 0 = after the initial population).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PassRecord {
    /// Pass index (0 = initial population).
    pub iteration: u64,
    /// Evaluations used at the end of the pass.
    pub fes: u64,
    /// Best-so-far cost.
    pub best_cost: f64,
    /// Best-so-far violation.
    pub best_violation: f64,
    /// Population diversity, see [`diversity`].
    pub diversity: f64,
}

/// Best-so-far cost against FEs used: one row per improvement and one row per pass.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct History {
    /// One row each time the best-so-far point improved, in FE order.
    pub improvements: Vec<Improvement>,
    /// One row per pass.
    pub passes: Vec<PassRecord>,
}

impl History {
    /// `(fes, best_cost)` after each pass: the convergence curve sampled per pass.
    pub fn curve(&self) -> Vec<(u64, f64)> {
        self.passes.iter().map(|p| (p.fes, p.best_cost)).collect()
    }
}

/// Diversity of a population: the mean over agents of the Euclidean distance to the
/// centroid, each coordinate divided by its bound width (so 0 = collapsed; a uniform
/// population in D dimensions has about `sqrt(D/12)`).
///
/// ```
/// use manoa_optim::{Agent, Bounds, Evaluation, diversity};
/// let b = Bounds::uniform(1, 0.0, 2.0).unwrap();
/// let pop = [0.0, 2.0].map(|v| Agent { x: vec![v], eval: Evaluation::feasible(0.0) });
/// assert_eq!(diversity(&pop, &b), 0.5);
/// ```
pub fn diversity(pop: &[Agent], bounds: &Bounds) -> f64 {
    if pop.is_empty() {
        return 0.0;
    }
    let n = pop.len() as f64;
    let dim = bounds.dim();
    let mut centroid_buf = Scratch::zeroed(dim);
    let centroid = centroid_buf.as_mut();
    for a in pop {
        for (c, v) in centroid.iter_mut().zip(&a.x) {
            *c += v;
        }
    }
    for c in centroid.iter_mut() {
        *c /= n;
    }
    // One reciprocal width per dimension instead of a division per coordinate.
    let mut inv_buf = Scratch::zeroed(dim);
    let inv = inv_buf.as_mut();
    for (j, w) in inv.iter_mut().enumerate() {
        *w = 1.0 / bounds.width(j);
    }
    let mut total = 0.0;
    for a in pop {
        let d2: f64 =
            a.x.iter()
                .zip(centroid.iter())
                .zip(inv.iter())
                .map(|((x, c), w)| {
                    let q = (x - c) * w;
                    q * q
                })
                .sum();
        total += d2.sqrt();
    }
    total / n
}
