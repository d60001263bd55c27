//! Random search: the baseline every algorithm must beat at equal FEs.
//!
//! **Source.** None (uniform sampling, paper Eq. 19 for every point).
//! **Equations.** Eq. 19.
//! **Deviations and interpretations.** None.

use crate::error::OptimError;
use crate::optimizer::{Context, Optimizer, Stop};
use crate::params;
use crate::problem::Agent;

/// Uniform random sampling, `pop_size` points per pass; the population holds the best
/// `pop_size` points seen (for the diversity record).
#[derive(Debug, Clone)]
pub struct RandomSearch {
    /// Points per pass.
    pub pop_size: usize,
    pop: Vec<Agent>,
    cand: Vec<f64>,
}

impl RandomSearch {
    /// Random search with `pop_size` points per pass.
    pub fn new(pop_size: usize) -> Self {
        Self {
            pop_size,
            pop: Vec::new(),
            cand: Vec::new(),
        }
    }

    /// Sets `pop_size`.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), OptimError> {
        match name {
            "pop_size" => self.pop_size = params::count(name, value, 1)?,
            _ => return Err(params::unknown("random", name, &["pop_size"])),
        }
        Ok(())
    }
}

impl Optimizer for RandomSearch {
    fn name(&self) -> &str {
        "random"
    }

    fn population_size(&self) -> usize {
        self.pop_size
    }

    fn init(&mut self, agents: Vec<Agent>, ctx: &mut Context<'_>) -> Result<(), Stop> {
        self.pop = agents;
        self.cand = vec![0.0; ctx.dim()];
        Ok(())
    }

    fn step(&mut self, ctx: &mut Context<'_>) -> Result<(), Stop> {
        let b = ctx.bounds();
        for _ in 0..self.pop.len() {
            for j in 0..b.dim() {
                self.cand[j] = b.low()[j] + ctx.rng.uniform() * b.width(j); // Eq. 19
            }
            let e = ctx.evaluate(&mut self.cand)?;
            let w = crate::algorithms::util::worst_index(&self.pop);
            if e.better_than(&self.pop[w].eval) {
                self.pop[w].x.copy_from_slice(&self.cand);
                self.pop[w].eval = e;
            }
        }
        Ok(())
    }

    fn population(&self) -> &[Agent] {
        &self.pop
    }
}
