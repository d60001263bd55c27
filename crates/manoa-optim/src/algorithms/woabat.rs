//! WOABAT — a hybrid of the whale optimization algorithm (WOA) and the bat algorithm (BA):
//! BAT moves for exploration, the WOA spiral for exploitation.
//!
//! **Source.** The WOA–BAT hybrid surveyed by Mohammed, Umar & Rashid, "A systematic and
//! meta-analysis survey of whale optimization algorithm", Computational Intelligence and
//! Neuroscience 2019, 8718571. No public code; this file is **our reading** of the
//! survey's pseudocode, built from WOA (Mirjalili & Lewis, Advances in Engineering Software
//! 95 (2016)) and BA (Yang, NICSO 2010).
//!
//! **Equations.** WOA: `a = 2 − 2t/T`, `A = 2a·r1 − a`, `l ∈ U[−1, 1]`, `p ∈ U[0, 1]`,
//! spiral `X ← |X* − X|·e^{b·l}·cos(2πl) + X*` (WOA Eq. 2.5, b = 1). BA: frequency
//! `f = f_min + (f_max − f_min)·β` (BA Eq. 2), velocity `v ← v + (X − X_ref)·f` (Eq. 3),
//! position `X ← X + v` (Eq. 4), local walk `X ← X* + ε·A_loud`, `ε ∈ U[−1, 1]` when
//! `U > r_pulse` (Eq. 5), acceptance `f(X_new) ≤ f(X)` and `U < A_loud`.
//!
//! **Deviations and interpretations (our reading).**
//! - Per agent: draw `A` (from a) and `p`; if `p < ½`: BAT move, toward `X*` (the best) if
//!   `|A| < 1`, else toward a random agent `X_rand` (the BAT velocity update with `X_rand`
//!   in place of `X*`); if `p ≥ ½`: the WOA spiral. The survey also lists WOA's `C = 2·r2`,
//!   which neither branch of this reading uses, so it is not drawn.
//! - The pulse-rate local walk applies only in the `|A| < 1` (toward `X*`) branch.
//! - BAT candidates are accepted by BA's rule (better or equal, and `U < A_loud`); spiral
//!   moves are always accepted, as in WOA. Loudness and pulse rate stay constant
//!   (A = 0.5, r = 0.5, as in Yang's `bat.m`); `f ∈ [0, 2]`.
//! - Velocities start at 0 and are not bounded; positions are clipped to the bounds.
//! - `t/T` is the fraction of the FE budget used; `X*` is updated after each agent.

use crate::algorithms::util::best_index;
use crate::error::OptimError;
use crate::optimizer::{Context, Optimizer, Stop};
use crate::params;
use crate::problem::{Agent, compare};

/// WOABAT parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WoaBatConfig {
    /// Number of agents (30).
    pub pop_size: usize,
    /// Minimum bat frequency (0).
    pub f_min: f64,
    /// Maximum bat frequency (2).
    pub f_max: f64,
    /// Loudness A (0.5).
    pub loudness: f64,
    /// Pulse rate r (0.5).
    pub pulse_rate: f64,
    /// Spiral constant b (1).
    pub spiral_b: f64,
}

impl Default for WoaBatConfig {
    fn default() -> Self {
        Self::original()
    }
}

/// Names accepted by [`WoaBatConfig::set`].
pub const WOABAT_PARAMS: &[&str] = &[
    "pop_size",
    "f_min",
    "f_max",
    "loudness",
    "pulse_rate",
    "spiral_b",
];

impl WoaBatConfig {
    /// Defaults of WOA and BA.
    pub fn original() -> Self {
        Self {
            pop_size: 30,
            f_min: 0.0,
            f_max: 2.0,
            loudness: 0.5,
            pulse_rate: 0.5,
            spiral_b: 1.0,
        }
    }

    /// Sets one named parameter.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), OptimError> {
        match name {
            "pop_size" => self.pop_size = params::count(name, value, 1)?,
            "f_min" => self.f_min = params::in_range(name, value, 0.0, 100.0)?,
            "f_max" => self.f_max = params::in_range(name, value, 0.0, 100.0)?,
            "loudness" => self.loudness = params::probability(name, value)?,
            "pulse_rate" => self.pulse_rate = params::probability(name, value)?,
            "spiral_b" => self.spiral_b = params::in_range(name, value, 0.0, 10.0)?,
            _ => return Err(params::unknown("woabat", name, WOABAT_PARAMS)),
        }
        if self.f_min > self.f_max {
            return Err(OptimError::InvalidParameter {
                name: "f_min".into(),
                value: self.f_min,
                expected: format!("at most f_max = {}", self.f_max),
            });
        }
        Ok(())
    }
}

/// The WOABAT optimizer.
#[derive(Debug, Clone)]
pub struct WoaBat {
    /// Parameters.
    pub config: WoaBatConfig,
    pop: Vec<Agent>,
    vel: Vec<Vec<f64>>,
    best: Agent,
    cand: Vec<f64>,
}

impl WoaBat {
    /// A WOABAT optimizer.
    pub fn new(config: WoaBatConfig) -> Self {
        Self {
            config,
            pop: Vec::new(),
            vel: Vec::new(),
            best: Agent {
                x: Vec::new(),
                eval: crate::Evaluation::worst(),
            },
            cand: Vec::new(),
        }
    }
}

impl Optimizer for WoaBat {
    fn name(&self) -> &str {
        "woabat"
    }

    fn population_size(&self) -> usize {
        self.config.pop_size
    }

    fn init(&mut self, agents: Vec<Agent>, ctx: &mut Context<'_>) -> Result<(), Stop> {
        self.best = agents[best_index(&agents)].clone();
        self.vel = vec![vec![0.0; ctx.dim()]; agents.len()];
        self.pop = agents;
        self.cand = vec![0.0; ctx.dim()];
        Ok(())
    }

    fn step(&mut self, ctx: &mut Context<'_>) -> Result<(), Stop> {
        let b = ctx.bounds();
        let (n, d) = (self.pop.len(), b.dim());
        let c = self.config;
        for i in 0..n {
            let a = 2.0 - 2.0 * ctx.progress().fraction(); // WOA: a = 2 − 2t/T
            let big_a = 2.0 * a * ctx.rng.uniform() - a; // WOA: A = 2a·r1 − a
            let p = ctx.rng.uniform();
            if p < 0.5 {
                // BAT move toward X* (|A| < 1) or toward a random agent.
                let toward_best = big_a.abs() < 1.0;
                let r = if toward_best {
                    usize::MAX
                } else {
                    ctx.rng.index(n)
                };
                let f = c.f_min + (c.f_max - c.f_min) * ctx.rng.uniform(); // BA Eq. 2
                for j in 0..d {
                    let xref = if toward_best {
                        self.best.x[j]
                    } else {
                        self.pop[r].x[j]
                    };
                    self.vel[i][j] += (self.pop[i].x[j] - xref) * f; // BA Eq. 3
                    self.cand[j] = self.pop[i].x[j] + self.vel[i][j]; // BA Eq. 4
                }
                if toward_best && ctx.rng.uniform() > c.pulse_rate {
                    // BA Eq. 5: local walk around the best.
                    for j in 0..d {
                        self.cand[j] =
                            self.best.x[j] + (2.0 * ctx.rng.uniform() - 1.0) * c.loudness;
                    }
                }
                b.clamp(&mut self.cand);
                let e = ctx.evaluate(&mut self.cand)?;
                let not_worse = compare(&e, &self.pop[i].eval) != std::cmp::Ordering::Greater;
                if not_worse && ctx.rng.uniform() < c.loudness {
                    self.pop[i].x.copy_from_slice(&self.cand);
                    self.pop[i].eval = e;
                }
            } else {
                // WOA spiral (Eq. 2.5): X ← |X* − X|·e^{bl}·cos(2πl) + X*.
                let l = 2.0 * ctx.rng.uniform() - 1.0;
                let k = (c.spiral_b * l).exp() * (std::f64::consts::TAU * l).cos();
                for j in 0..d {
                    let xs = self.best.x[j];
                    self.cand[j] = (xs - self.pop[i].x[j]).abs() * k + xs;
                }
                b.clamp(&mut self.cand);
                let e = ctx.evaluate(&mut self.cand)?;
                self.pop[i].x.copy_from_slice(&self.cand);
                self.pop[i].eval = e;
            }
            if self.pop[i].eval.better_than(&self.best.eval) {
                self.best.x.copy_from_slice(&self.pop[i].x);
                self.best.eval = self.pop[i].eval;
            }
        }
        Ok(())
    }

    fn population(&self) -> &[Agent] {
        &self.pop
    }
}
