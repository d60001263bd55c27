//! The improved population initialization (the paper's Steps 1–10, Table 1,
//! [`GridInsertion`]): individuals whose cells, joined by the insertion join
//! ([`super::join`], where the reading of Table 1 is), make a continuous path.

use super::cells::Cell;
use super::join::{Orient, join};
use super::problem::PathProblem;
use manoa_optim::{Bounds, Initializer, OptimError, Random};

/// The improved population initialization (Steps 1–10, Table 1): each individual draws one
/// reachable admissible cell per lane uniformly, joins start → cells → goal by insertion with
/// a random orientation per insertion, and is kept only if every pair joins; otherwise it is
/// discarded and drawn again, at most `max_attempts_per_agent · n` draws in all. Returns fewer
/// than `n` positions after that cap (`minimize` completes the population uniformly); an
/// empty answer is the initializer's failure report.
pub struct GridInsertion<'p> {
    /// The problem whose encoding the positions use.
    pub problem: &'p PathProblem<'p>,
    /// Draws allowed per requested position before giving up (default 20).
    pub max_attempts_per_agent: usize,
}

impl<'p> GridInsertion<'p> {
    /// The initializer for `problem` with the default cap.
    pub fn new(problem: &'p PathProblem<'p>) -> Self {
        GridInsertion {
            problem,
            max_attempts_per_agent: 20,
        }
    }

    /// One individual: its position and its joined continuous cell path (start cell to goal
    /// cell), or `None` when a pair could not be joined (the individual is discarded).
    pub fn individual(&self, rng: &mut dyn Random) -> Option<(Vec<f64>, Vec<Cell>)> {
        let p = self.problem;
        let enc = p.encoding();
        let mut x = Vec::with_capacity(enc.dim());
        let mut via = Vec::with_capacity(enc.dim() + 2);
        via.push(enc.start);
        for k in 0..enc.dim() {
            let ch = enc.choices(k);
            if ch.is_empty() {
                return None;
            }
            let s = ch[rng.index(ch.len())];
            x.push(s as f64 + 0.5);
            via.push(enc.cell(k, s));
        }
        via.push(enc.goal);
        let mut cells = vec![enc.start];
        let mut orient = Orient::Random(rng);
        for w in via.windows(2) {
            if !join(p.map(), p.graph(), w[0], w[1], &mut orient, &mut cells) {
                return None;
            }
        }
        Some((x, cells))
    }
}

impl Initializer for GridInsertion<'_> {
    fn positions(
        &self,
        _bounds: &Bounds,
        n: usize,
        rng: &mut dyn Random,
    ) -> Result<Vec<Vec<f64>>, OptimError> {
        let mut out = Vec::with_capacity(n);
        let mut attempts = 0;
        while out.len() < n && attempts < self.max_attempts_per_agent * n.max(1) {
            attempts += 1;
            if let Some((x, _)) = self.individual(rng) {
                out.push(x);
            }
        }
        Ok(out)
    }
}
