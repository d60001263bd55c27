//! SO — Snake Optimizer.
//!
//! **Source.** Hashim & Hussien, "Snake Optimizer: A novel meta-heuristic optimization
//! algorithm", Knowledge-Based Systems 242 (2022) 108320; authors' `SO.m`, port
//! `abcdvvvv/MetaheuristicsAlgorithms.jl` `src/algo/SO.jl`. Defaults: Threshold = 0.25,
//! Threshold2 = 0.6, C1 = 0.5, C2 = 0.05, C3 = 2; N = 30 split into males (first
//! `round(N/2)`) and females.
//!
//! **Equations** (SO paper numbering). Eq. 4 (`Temp = exp(−t/T)`); Eq. 5
//! (`Q = C1·exp((t − T)/T)`); Eqs. 6–9 (exploration, no food: random leader, `A = exp(−f_rand/f_i)`);
//! Eq. 10 (exploitation, hot: move toward food); Eqs. 11–14 (cold, fight mode, `FM`, `FF`);
//! Eqs. 15–18 (cold, mating mode, `Mm`, `Mf`); Eq. 19 (egg: worst male and female
//! replaced); greedy replacement per individual.
//!
//! **Deviations and interpretations.**
//! - `t/T` is the fraction of the FE budget used at the start of the pass.
//! - `SO.m` draws `rand < 0.5`-type flags as `floor(2·rand + 1)`; here a coin (same law).
//! - Mating pairs male `i` with female `i mod N_f` and female `i` with male `i mod N_m`:
//!   `SO.m` indexes `Xf(i)` for `i ≤ N_m`, out of range when N is odd.
//! - The worst male and female replaced on egg are drawn as a new random point
//!   `lb + U·(ub − lb)` with one scalar U, as coded, and then pass through the greedy test
//!   like every other new position (as in `SO.m`).
//! - The exponential factors `exp(−f_a/(f_b + eps))` assume positive costs (as the source
//!   does); they are kept as written; NaN factors are replaced by 0.
//! - Males are evaluated before females, each in index order; the food (best) and the best
//!   male/female are updated at the end of the pass, as coded.
//! - Requires N ≥ 2 (one male and one female).

use crate::algorithms::util::{best_index, worst_index};
use crate::error::OptimError;
use crate::optimizer::{Context, Optimizer, Stop};
use crate::params;
use crate::problem::{Agent, Bounds};
use crate::random::Random;

/// SO parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SoConfig {
    /// Number of snakes (30), at least 2.
    pub pop_size: usize,
    /// Food threshold on Q (0.25).
    pub threshold: f64,
    /// Temperature threshold (0.6).
    pub threshold2: f64,
    /// C1 (0.5).
    pub c1: f64,
    /// C2 (0.05).
    pub c2: f64,
    /// C3 (2).
    pub c3: f64,
}

impl Default for SoConfig {
    fn default() -> Self {
        Self::original()
    }
}

/// Names accepted by [`SoConfig::set`].
pub const SO_PARAMS: &[&str] = &["pop_size", "threshold", "threshold2", "c1", "c2", "c3"];

impl SoConfig {
    /// The paper's defaults.
    pub fn original() -> Self {
        Self {
            pop_size: 30,
            threshold: 0.25,
            threshold2: 0.6,
            c1: 0.5,
            c2: 0.05,
            c3: 2.0,
        }
    }

    /// Sets one named parameter.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), OptimError> {
        match name {
            "pop_size" => self.pop_size = params::count(name, value, 2)?,
            "threshold" => self.threshold = params::probability(name, value)?,
            "threshold2" => self.threshold2 = params::probability(name, value)?,
            "c1" => self.c1 = params::in_range(name, value, 0.0, 10.0)?,
            "c2" => self.c2 = params::in_range(name, value, 0.0, 10.0)?,
            "c3" => self.c3 = params::in_range(name, value, 0.0, 10.0)?,
            _ => return Err(params::unknown("so", name, SO_PARAMS)),
        }
        Ok(())
    }
}

/// The Snake Optimizer. The population is males (`0..n_m`) then females.
#[derive(Debug, Clone)]
pub struct So {
    /// Parameters.
    pub config: SoConfig,
    pop: Vec<Agent>,
    n_m: usize,
    new: Vec<Vec<f64>>,
    food: Agent,
    best_m: Agent,
    best_f: Agent,
}

fn expf(a: f64, b: f64) -> f64 {
    let v = (-a / (b + f64::EPSILON)).exp();
    if v.is_nan() { 0.0 } else { v }
}

fn flag(rng: &mut dyn Random) -> f64 {
    if rng.coin() { 1.0 } else { -1.0 }
}

impl So {
    /// A Snake Optimizer.
    pub fn new(config: SoConfig) -> Self {
        let empty = Agent {
            x: Vec::new(),
            eval: crate::Evaluation::worst(),
        };
        Self {
            config,
            pop: Vec::new(),
            n_m: 0,
            new: Vec::new(),
            food: empty.clone(),
            best_m: empty.clone(),
            best_f: empty,
        }
    }

    /// Eqs. 6–9 for one group (`range` of the population).
    fn explore(&mut self, range: std::ops::Range<usize>, b: &Bounds, rng: &mut dyn Random) {
        let (lo, len) = (range.start, range.len());
        for i in range {
            for j in 0..b.dim() {
                let r = lo + rng.index(len);
                let fl = flag(rng);
                let a = expf(self.pop[r].eval.cost, self.pop[i].eval.cost); // Eq. 7 / 9
                let u = rng.uniform();
                // Eq. 6 / 8
                self.new[i][j] =
                    self.pop[r].x[j] + fl * self.config.c2 * a * (b.width(j) * u + b.low()[j]);
            }
        }
    }
}

impl Optimizer for So {
    fn name(&self) -> &str {
        "so"
    }

    fn population_size(&self) -> usize {
        self.config.pop_size
    }

    fn init(&mut self, agents: Vec<Agent>, ctx: &mut Context<'_>) -> Result<(), Stop> {
        let n = agents.len();
        self.n_m = (n as f64 / 2.0).round() as usize; // round(N/2)
        self.new = vec![vec![0.0; ctx.dim()]; n];
        self.pop = agents;
        self.best_m = self.pop[best_index(&self.pop[..self.n_m])].clone();
        self.best_f = self.pop[self.n_m + best_index(&self.pop[self.n_m..])].clone();
        self.food = if self.best_f.eval.better_than(&self.best_m.eval) {
            self.best_f.clone()
        } else {
            self.best_m.clone()
        };
        Ok(())
    }

    fn step(&mut self, ctx: &mut Context<'_>) -> Result<(), Stop> {
        let b = ctx.bounds();
        let (n, d, n_m) = (self.pop.len(), b.dim(), self.n_m);
        let n_f = n - n_m;
        let c = self.config;
        let s = ctx.progress().fraction();
        let temp = (-s).exp(); // Eq. 4
        let q = (c.c1 * (s - 1.0).exp()).min(1.0); // Eq. 5
        if q < c.threshold {
            self.explore(0..n_m, b, ctx.rng);
            self.explore(n_m..n, b, ctx.rng);
        } else if temp > c.threshold2 {
            // Eq. 10: hot, move toward the food.
            for i in 0..n {
                let fl = flag(ctx.rng);
                for j in 0..d {
                    let u = ctx.rng.uniform();
                    self.new[i][j] =
                        self.food.x[j] + c.c3 * fl * temp * u * (self.food.x[j] - self.pop[i].x[j]);
                }
            }
        } else if ctx.rng.uniform() > 0.6 {
            // Eqs. 11–14: fight mode.
            for i in 0..n {
                let opp = if i < n_m { &self.best_f } else { &self.best_m };
                let f = expf(opp.eval.cost, self.pop[i].eval.cost); // Eq. 13 / 14
                for j in 0..d {
                    let u = ctx.rng.uniform();
                    // Eq. 11 / 12
                    self.new[i][j] =
                        self.pop[i].x[j] + c.c3 * f * u * (q * opp.x[j] - self.pop[i].x[j]);
                }
            }
        } else {
            // Eqs. 15–18: mating mode.
            for i in 0..n {
                let mate = if i < n_m {
                    n_m + i % n_f
                } else {
                    (i - n_m) % n_m
                };
                let m = expf(self.pop[mate].eval.cost, self.pop[i].eval.cost); // Eq. 17 / 18
                for j in 0..d {
                    let u = ctx.rng.uniform();
                    // Eq. 15 / 16
                    self.new[i][j] = self.pop[i].x[j]
                        + c.c3 * u * m * (q * self.pop[mate].x[j] - self.pop[i].x[j]);
                }
            }
            if ctx.rng.coin() {
                // Eq. 19: egg hatches, worst male and worst female replaced.
                for range in [0..n_m, n_m..n] {
                    let w = range.start + worst_index(&self.pop[range.clone()]);
                    let u = ctx.rng.uniform();
                    for j in 0..d {
                        self.new[w][j] = b.low()[j] + u * b.width(j);
                    }
                }
            }
        }
        // Clip, evaluate, greedy per individual.
        for i in 0..n {
            b.clamp(&mut self.new[i]);
            let e = ctx.evaluate(&mut self.new[i])?;
            if e.better_than(&self.pop[i].eval) {
                self.pop[i].x.copy_from_slice(&self.new[i]);
                self.pop[i].eval = e;
            }
        }
        let bm = best_index(&self.pop[..n_m]);
        if self.pop[bm].eval.better_than(&self.best_m.eval) {
            self.best_m = self.pop[bm].clone();
        }
        let bf = n_m + best_index(&self.pop[n_m..]);
        if self.pop[bf].eval.better_than(&self.best_f.eval) {
            self.best_f = self.pop[bf].clone();
        }
        self.food = if self.best_f.eval.better_than(&self.best_m.eval) {
            self.best_f.clone()
        } else {
            self.best_m.clone()
        };
        Ok(())
    }

    fn population(&self) -> &[Agent] {
        &self.pop
    }
}
