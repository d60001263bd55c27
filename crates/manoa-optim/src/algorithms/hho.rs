//! HHO — Harris Hawks Optimization.
//!
//! **Source.** Heidari, Mirjalili, Faris, Aljarah, Mafarja, Chen, "Harris hawks optimization:
//! Algorithm and applications", Future Generation Computer Systems 97 (2019) 849–872;
//! reference code `HHO.m` (`aliasgharheidaricom/Harris-Hawks-Optimization-Algorithm-and-Applications`).
//! Defaults: N = 30; Lévy β = 1.5.
//!
//! **Equations** (HHO paper numbering). Eq. 1 (exploration, `q < ½` and `q ≥ ½`); Eq. 2
//! (per-dimension mean `X_m`); Eq. 3 (escaping energy `E = 2E0(1 − t/T)`, written
//! `E1·(2U − 1)`); Eq. 4 (soft besiege); Eq. 6 (hard besiege); Eqs. 7–10 (soft besiege with
//! progressive rapid dives, `Y`, `Z = Y + S ⊙ LF(D)`); Eqs. 11–13 (hard besiege with
//! rapid dives, `Y` around `X_m`); Eq. 9 (Lévy flight).
//!
//! **Deviations and interpretations.**
//! - `t/T` is the fraction of the FE budget used (at the start of each pass), not the
//!   iteration fraction.
//! - `HHO.m` re-evaluates `X_i` (`fobj(X(i,:))`) for each rapid-dive comparison; the fitness
//!   of `X_i` is cached here, so a pass costs N FEs plus one or two per diving hawk.
//! - Hawks moved by Eqs. 1, 4, 6 are evaluated after the whole pass, as `HHO.m` does at the
//!   top of its next iteration; the rabbit (best) is updated at the end of the pass only, as
//!   in the code, while `X_m` and `X_rand` see in-place moves of earlier hawks.
//! - `Z` is drawn only when `Y` is not kept, as `HHO.m` builds `X2` only in its `else`
//!   branch; it is built on `Y` before `Y`'s repair.
//! - `Y` and `Z` are repaired (clipped) before evaluation; `HHO.m` evaluates them out of
//!   bounds and clips only at the next iteration.
//! - The Lévy step has no 0.01 factor by default (`levy_scale = 1`), as in `HHO.m`; the paper's
//!   Eq. 9 has 0.01 (set `levy_scale = 0.01`).
//! - `X_m` is the per-dimension mean of the population (mealpy's scalar mean over all
//!   coordinates is a deviation and is not copied).
//! - `HHO.m` compares the rabbit by strict `<`; the feasibility-first order is used instead.

use crate::algorithms::util::best_index;
use crate::error::OptimError;
use crate::optimizer::{Context, Optimizer, Stop};
use crate::params;
use crate::problem::Agent;
use crate::strategies::levy::Levy;

/// HHO parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HhoConfig {
    /// Number of hawks (30).
    pub pop_size: usize,
    /// Lévy exponent (1.5).
    pub levy_beta: f64,
    /// Lévy scale (1 as in `HHO.m`; the paper's Eq. 9 uses 0.01).
    pub levy_scale: f64,
}

impl Default for HhoConfig {
    fn default() -> Self {
        Self::original()
    }
}

/// Names accepted by [`HhoConfig::set`].
pub const HHO_PARAMS: &[&str] = &["pop_size", "levy_beta", "levy_scale"];

impl HhoConfig {
    /// The reference code's settings.
    pub fn original() -> Self {
        Self {
            pop_size: 30,
            levy_beta: 1.5,
            levy_scale: 1.0,
        }
    }

    /// Sets one named parameter.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), OptimError> {
        match name {
            "pop_size" => self.pop_size = params::count(name, value, 1)?,
            "levy_beta" => self.levy_beta = params::in_range(name, value, 0.3, 1.99)?,
            "levy_scale" => self.levy_scale = params::in_range(name, value, 0.0, 10.0)?,
            _ => return Err(params::unknown("hho", name, HHO_PARAMS)),
        }
        Ok(())
    }
}

/// The HHO optimizer.
#[derive(Debug, Clone)]
pub struct Hho {
    /// Parameters.
    pub config: HhoConfig,
    pop: Vec<Agent>,
    rabbit: Agent,
    dirty: Vec<bool>,
    sum: Vec<f64>,
    y: Vec<f64>,
    z: Vec<f64>,
    old: Vec<f64>,
}

impl Hho {
    /// An HHO optimizer.
    pub fn new(config: HhoConfig) -> Self {
        Self {
            config,
            pop: Vec::new(),
            rabbit: Agent {
                x: Vec::new(),
                eval: crate::Evaluation::worst(),
            },
            dirty: Vec::new(),
            sum: Vec::new(),
            y: Vec::new(),
            z: Vec::new(),
            old: Vec::new(),
        }
    }

    fn recompute_sum(&mut self) {
        self.sum.fill(0.0);
        for a in &self.pop {
            for (s, v) in self.sum.iter_mut().zip(&a.x) {
                *s += v;
            }
        }
    }

    /// Replaces hawk `i`'s position by `self.y` (keeping the running column sum).
    fn move_to_y(&mut self, i: usize) {
        for ((s, x), y) in self.sum.iter_mut().zip(&mut self.pop[i].x).zip(&self.y) {
            *s += y - *x;
            *x = *y;
        }
    }
}

impl Optimizer for Hho {
    fn name(&self) -> &str {
        "hho"
    }

    fn population_size(&self) -> usize {
        self.config.pop_size
    }

    fn init(&mut self, agents: Vec<Agent>, ctx: &mut Context<'_>) -> Result<(), Stop> {
        let d = ctx.dim();
        self.rabbit = agents[best_index(&agents)].clone();
        self.dirty = vec![false; agents.len()];
        self.pop = agents;
        self.sum = vec![0.0; d];
        self.y = vec![0.0; d];
        self.z = vec![0.0; d];
        self.old = vec![0.0; d];
        Ok(())
    }

    fn step(&mut self, ctx: &mut Context<'_>) -> Result<(), Stop> {
        let b = ctx.bounds();
        let (n, d) = (self.pop.len(), b.dim());
        let levy = Levy::new(self.config.levy_beta, self.config.levy_scale);
        let e1 = 2.0 * (1.0 - ctx.progress().fraction()); // Eq. 3, E1 = 2(1 − t/T)
        self.recompute_sum();
        for i in 0..n {
            let e = e1 * (2.0 * ctx.rng.uniform() - 1.0); // Eq. 3, E = E1·E0
            let nf = n as f64;
            if e.abs() >= 1.0 {
                // Eq. 1: exploration.
                let q = ctx.rng.uniform();
                if q < 0.5 {
                    let r = ctx.rng.index(n);
                    let (r1, r2) = (ctx.rng.uniform(), ctx.rng.uniform());
                    for j in 0..d {
                        let xr = self.pop[r].x[j];
                        self.y[j] = xr - r1 * (xr - 2.0 * r2 * self.pop[i].x[j]).abs();
                    }
                } else {
                    let (r3, r4) = (ctx.rng.uniform(), ctx.rng.uniform());
                    for j in 0..d {
                        let xm = self.sum[j] / nf; // Eq. 2
                        self.y[j] = (self.rabbit.x[j] - xm) - r3 * (b.width(j) * r4 + b.low()[j]);
                    }
                }
                b.clamp(&mut self.y);
                self.move_to_y(i);
                self.dirty[i] = true;
                continue;
            }
            let r = ctx.rng.uniform();
            if r >= 0.5 {
                if e.abs() < 0.5 {
                    // Eq. 6: hard besiege.
                    for j in 0..d {
                        let xr = self.rabbit.x[j];
                        self.y[j] = xr - e * (xr - self.pop[i].x[j]).abs();
                    }
                } else {
                    // Eq. 4: soft besiege, J = 2(1 − r5).
                    let jump = 2.0 * (1.0 - ctx.rng.uniform());
                    for j in 0..d {
                        let (xr, x) = (self.rabbit.x[j], self.pop[i].x[j]);
                        self.y[j] = (xr - x) - e * (jump * xr - x).abs();
                    }
                }
                b.clamp(&mut self.y);
                self.move_to_y(i);
                self.dirty[i] = true;
                continue;
            }
            // Rapid dives: Eq. 7 (soft, around X_i) or Eq. 12 (hard, around X_m).
            let jump = 2.0 * (1.0 - ctx.rng.uniform());
            let soft = e.abs() >= 0.5;
            for j in 0..d {
                let xr = self.rabbit.x[j];
                let base = if soft {
                    self.pop[i].x[j]
                } else {
                    self.sum[j] / nf
                };
                self.y[j] = xr - e * (jump * xr - base).abs();
            }
            // Y before its repair: Z of Eq. 8 / 13 is built on it, as `HHO.m` builds X2.
            self.old.copy_from_slice(&self.y);
            let ey = ctx.evaluate(&mut self.y)?;
            if ey.better_than(&self.pop[i].eval) {
                // Eq. 10 / 11, first case.
                self.move_to_y(i);
                self.pop[i].eval = ey;
            } else {
                // Eq. 8 / 13: Z = Y + S ⊙ LF(D), drawn only when Y was not kept.
                levy.add_weighted(&self.old, &mut self.z, ctx.rng);
                let ez = ctx.evaluate(&mut self.z)?;
                if ez.better_than(&self.pop[i].eval) {
                    // Eq. 10 / 11, second case.
                    std::mem::swap(&mut self.y, &mut self.z);
                    self.move_to_y(i);
                    self.pop[i].eval = ez;
                }
            }
        }
        // HHO.m's top-of-loop evaluation of the hawks moved by Eqs. 1, 4, 6.
        for i in 0..n {
            if self.dirty[i] {
                self.old.copy_from_slice(&self.pop[i].x);
                let e = ctx.evaluate(&mut self.old)?;
                self.pop[i].eval = e;
                self.dirty[i] = false;
            }
        }
        for a in &self.pop {
            if a.eval.better_than(&self.rabbit.eval) {
                self.rabbit.x.copy_from_slice(&a.x);
                self.rabbit.eval = a.eval;
            }
        }
        Ok(())
    }

    fn population(&self) -> &[Agent] {
        &self.pop
    }
}
