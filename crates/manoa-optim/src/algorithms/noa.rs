//! NOA — Nutcracker Optimization Algorithm, with the switchable chaotic inertia weight of
//! MANOA.
//!
//! **Source.** Abdel-Basset, Mohamed, Jameel, Abouhawwash, "Nutcracker optimizer",
//! Knowledge-Based Systems 262 (2023) 110248, doi 10.1016/j.knosys.2022.110248; reference code
//! `NOA.m` (`redamohamed8/Nutcracker-Optimization-Algorithm`) as transcribed in
//! `spec/metaheuristics.md`; MANOA paper (seed) Eqs. 1–20 and 23–25.
//!
//! **Equations.** Eq. 19 (initialization, in `init.rs`); Eq. 2 (μ); Eq. 1 (foraging);
//! Eq. 3 (storage); Eq. 4 (choice between them, in the code's direction); Eqs. 6–10
//! (reference points RP1, RP2, as coded); Eq. 11 (α); Eqs. 13, 15, 16 (recovery); Eqs. 12,
//! 14, 17 (cache search); Eq. 18 (choice); Eq. 20 (greedy replacement); Eqs. 23–25 (inertia
//! weight, optional).
//!
//! **Deviations and interpretations.**
//! - `t` counts FEs and `T` is the FE budget, as in `NOA.m` (`Progress::fraction`). `l`,
//!   `α` and `w` are computed once per pass from the FEs used at the start of the pass;
//!   `P_a1 = 1 − t/T` and the test `t < T/2` use the FEs used when agent `i` is updated.
//! - Eq. 4 in the code's direction: Eq. 1 (exploration) when `U < P_a1`; the seed writes
//!   `φ > P_a1`.
//! - A, B, C are drawn with replacement (may equal each other and `i`), as coded; the seed
//!   says "without duplication".
//! - `rand < rand` tests (probability ½) are drawn as one `U < ½`; the three-way choices of
//!   Eq. 2 and Eq. 3 are two such coins (½, ¼, ¼). Same distributions, fewer draws.
//! - The Lévy matrix `RL = 0.05·Levy(N×D)` is drawn lazily: `RL[0][0]` (used by μ) at the
//!   start of each foraging pass, agent `i`'s row only when its update uses it. Unused
//!   entries are never observed, so the distribution is unchanged; cache passes draw none.
//! - Eq. 7/10 as coded: `RP2 = X_i + α·cos θ·ub ⊙ [U_j < P_rp]` (no τ3); the θ = π/2
//!   branches of Eqs. 9–10 are dead code in `NOA.m` (θ is continuous) and are omitted; the
//!   always-true `(rand < 5)` gate is omitted.
//! - Not copied from `NOA.m`: the convergence curve is written by `minimize` every pass (the
//!   code writes it only in foraging passes); the budget is never overshot (a cache-search
//!   agent that needs two FEs with one left evaluates RP1 and stops).
//! - With `inertia = Some(..)` (MANOA), `w` multiplies the `X_i^t` base term of Eq. 3 case 1,
//!   Eqs. 6–7 (RP1, RP2) and Eqs. 13/15 (recovery); with `None`, `w = 1` (plain NOA).

use crate::algorithms::util::best_index;
use crate::error::OptimError;
use crate::optimizer::{Context, Optimizer, Stop};
use crate::params;
use crate::problem::{Agent, Bounds};
use crate::random::Random;
use crate::strategies::inertia::{InertiaReading, InertiaWeight};
use crate::strategies::levy::Levy;

/// NOA parameters (plus the optional MANOA inertia weight).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NoaConfig {
    /// Number of nutcrackers `N` (reference: 25).
    pub pop_size: usize,
    /// δ of Eq. 1 (0.05).
    pub delta: f64,
    /// `P_rp` of Eq. 8 (0.2).
    pub p_rp: f64,
    /// `P_a2` of Eq. 18 (reference code 0.2, seed 0.4).
    pub p_a2: f64,
    /// Lévy exponent β (1.5).
    pub levy_beta: f64,
    /// Lévy scale (0.05).
    pub levy_scale: f64,
    /// The chaotic inertia weight of Eqs. 23–25 (`None` = plain NOA, weight 1).
    pub inertia: Option<InertiaWeight>,
}

impl Default for NoaConfig {
    fn default() -> Self {
        Self::reference()
    }
}

/// Names accepted by [`NoaConfig::set`].
pub const NOA_PARAMS: &[&str] = &[
    "pop_size",
    "delta",
    "p_rp",
    "p_a2",
    "levy_beta",
    "levy_scale",
    "w_max",
    "w_min",
    "k0",
    "w_lower",
    "w_upper",
    "w_literal",
];

impl NoaConfig {
    /// The reference code's defaults: N = 25, δ = 0.05, P_rp = 0.2, P_a2 = 0.2, Lévy β = 1.5
    /// scaled 0.05, no inertia weight.
    pub fn reference() -> Self {
        Self {
            pop_size: 25,
            delta: 0.05,
            p_rp: 0.2,
            p_a2: 0.2,
            levy_beta: 1.5,
            levy_scale: 0.05,
            inertia: None,
        }
    }

    /// The seed paper's values: as [`NoaConfig::reference`] but P_a2 = 0.4.
    pub fn seed_paper() -> Self {
        Self {
            p_a2: 0.4,
            ..Self::reference()
        }
    }

    /// NOA with the chaotic inertia weight (the optimizer part of MANOA).
    pub fn manoa_weight() -> Self {
        Self {
            inertia: Some(InertiaWeight::paper()),
            ..Self::reference()
        }
    }

    /// Sets one named parameter. The inertia parameters (`w_max`, `w_min`, `k0`, `w_lower`,
    /// `w_upper`, and `w_literal` = 1 for the literal reading of Eq. 24) switch the inertia
    /// weight on.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), OptimError> {
        match name {
            "pop_size" => self.pop_size = params::count(name, value, 1)?,
            "delta" => self.delta = params::probability(name, value)?,
            "p_rp" => self.p_rp = params::probability(name, value)?,
            "p_a2" => self.p_a2 = params::probability(name, value)?,
            "levy_beta" => self.levy_beta = params::in_range(name, value, 0.3, 1.99)?,
            "levy_scale" => self.levy_scale = params::in_range(name, value, 0.0, 10.0)?,
            "w_max" | "w_min" | "k0" | "w_lower" | "w_upper" | "w_literal" => {
                let iw = self.inertia.get_or_insert_with(InertiaWeight::paper);
                match name {
                    "w_max" => iw.w_max = params::in_range(name, value, 0.0, 2.0)?,
                    "w_min" => iw.w_min = params::in_range(name, value, 0.0, 2.0)?,
                    "k0" => iw.k0 = params::in_range(name, value, 0.0, 1.0)?,
                    "w_lower" => iw.lower = params::in_range(name, value, -10.0, 10.0)?,
                    "w_upper" => iw.upper = params::in_range(name, value, -10.0, 10.0)?,
                    _ => {
                        iw.reading = if params::in_range(name, value, 0.0, 1.0)? >= 0.5 {
                            InertiaReading::Literal
                        } else {
                            InertiaReading::ConvexMix
                        }
                    }
                }
                iw.validate()?;
            }
            _ => return Err(params::unknown("noa", name, NOA_PARAMS)),
        }
        Ok(())
    }
}

/// The NOA optimizer (MANOA's optimizer when `config.inertia` is set).
#[derive(Debug, Clone)]
pub struct Noa {
    /// Parameters.
    pub config: NoaConfig,
    levy: Levy,
    /// Current positions = personal bests (Eq. 20 restores `X_i` to `Lbest_i` on failure).
    pop: Vec<Agent>,
    best: Agent,
    rl_row: Vec<f64>,
    mean: Vec<f64>,
    cand: Vec<f64>,
    rp1: Vec<f64>,
    rp2: Vec<f64>,
    k: f64,
}

impl Noa {
    /// A NOA optimizer with the given configuration.
    ///
    /// ```
    /// use manoa_optim::algorithms::noa::{Noa, NoaConfig};
    /// use manoa_optim::Optimizer;
    /// assert_eq!(Noa::new(NoaConfig::seed_paper()).population_size(), 25);
    /// ```
    pub fn new(config: NoaConfig) -> Self {
        Self {
            levy: Levy::new(config.levy_beta, config.levy_scale),
            config,
            pop: Vec::new(),
            best: Agent {
                x: Vec::new(),
                eval: crate::Evaluation::worst(),
            },
            rl_row: Vec::new(),
            mean: Vec::new(),
            cand: Vec::new(),
            rp1: Vec::new(),
            rp2: Vec::new(),
            k: 0.0,
        }
    }

    /// Eq. 20 for agent `i` with candidate `self.cand` evaluated as `e`, then the best update.
    fn greedy(&mut self, i: usize, e: crate::Evaluation) {
        if e.better_than(&self.pop[i].eval) {
            self.pop[i].x.copy_from_slice(&self.cand);
            self.pop[i].eval = e;
            if e.better_than(&self.best.eval) {
                self.best.x.copy_from_slice(&self.cand);
                self.best.eval = e;
            }
        }
    }

    fn foraging_pass(&mut self, ctx: &mut Context<'_>, l: f64, w: f64) -> Result<(), Stop> {
        let b = ctx.bounds();
        let (n, d) = (self.pop.len(), b.dim());
        crate::algorithms::util::column_mean(&self.pop, &mut self.mean);
        let rl00 = self.levy.step(ctx.rng);
        for i in 0..n {
            let a = ctx.rng.index(n);
            let bb = ctx.rng.index(n);
            let p = ctx.progress();
            let s = p.fraction();
            let p_a1 = 1.0 - s;
            self.cand.copy_from_slice(&self.pop[i].x);
            if ctx.rng.uniform() < p_a1 {
                // Eq. 4 (code direction) → Eq. 1, foraging / exploration.
                // Eq. 2: μ = τ3 (U) w.p. ½, τ4 (normal) w.p. ¼, τ5 (Lévy) w.p. ¼.
                let mu = if ctx.rng.coin() {
                    ctx.rng.uniform()
                } else if ctx.rng.coin() {
                    ctx.rng.normal()
                } else {
                    rl00
                };
                let c = ctx.rng.index(n);
                let r = ctx.rng.uniform();
                let early = 2 * p.fes_used < p.fe_budget; // t < T/2
                if early {
                    self.fill_rl_row(i, rl00, ctx.rng);
                }
                for j in 0..d {
                    if !ctx.rng.coin() {
                        continue; // Eq. 1, case τ1 < τ2: keep X_ij
                    }
                    let diff = self.pop[a].x[j] - self.pop[bb].x[j];
                    let reach = r * r * b.high()[j] - b.low()[j];
                    self.cand[j] = if early {
                        // Eq. 1, t <= T/2
                        self.mean[j] + self.rl_row[j] * diff + mu * reach
                    } else {
                        // Eq. 1, otherwise
                        let gate = if ctx.rng.uniform() < self.config.delta {
                            1.0
                        } else {
                            0.0
                        };
                        self.pop[c].x[j] + mu * diff + mu * gate * reach
                    };
                }
            } else {
                // Eq. 3, storage / exploitation, with μ = U.
                let mu = ctx.rng.uniform();
                if ctx.rng.coin() {
                    // Eq. 3 case 1 (λ = RL_ij), inertia weight on X_i^t.
                    let r1 = ctx.rng.uniform();
                    self.fill_rl_row(i, rl00, ctx.rng);
                    for j in 0..d {
                        let xi = self.pop[i].x[j];
                        self.cand[j] = w * xi
                            + mu * self.rl_row[j].abs() * (self.best.x[j] - xi)
                            + r1 * (self.pop[a].x[j] - self.pop[bb].x[j]);
                    }
                } else if ctx.rng.coin() {
                    // Eq. 3 case 2, dimension-wise with probability ½.
                    for j in 0..d {
                        if ctx.rng.coin() {
                            self.cand[j] =
                                self.best.x[j] + mu * (self.pop[a].x[j] - self.pop[bb].x[j]);
                        }
                    }
                } else {
                    // Eq. 3 case 3: X_best·|l|.
                    for j in 0..d {
                        self.cand[j] = self.best.x[j] * l.abs();
                    }
                }
            }
            bound(&mut self.cand, b, ctx.rng);
            let e = ctx.evaluate(&mut self.cand)?;
            self.greedy(i, e); // Eq. 20
        }
        Ok(())
    }

    fn cache_pass(&mut self, ctx: &mut Context<'_>, alpha: f64, w: f64) -> Result<(), Stop> {
        let b = ctx.bounds();
        let (n, d) = (self.pop.len(), b.dim());
        for i in 0..n {
            let theta = std::f64::consts::PI * ctx.rng.uniform();
            let a = ctx.rng.index(n);
            let bb = ctx.rng.index(n);
            let ac = alpha * theta.cos();
            for j in 0..d {
                let xi = w * self.pop[i].x[j];
                // Eq. 6 / 9 (θ ≠ π/2 branch).
                self.rp1[j] = xi + ac * (self.pop[a].x[j] - self.pop[bb].x[j]);
                // Eq. 7 / 10 as coded, with Eq. 8's U2.
                let u2 = if ctx.rng.uniform() < self.config.p_rp {
                    1.0
                } else {
                    0.0
                };
                self.rp2[j] = xi + ac * b.high()[j] * u2;
            }
            bound(&mut self.rp1, b, ctx.rng);
            bound(&mut self.rp2, b, ctx.rng);
            if ctx.rng.uniform() < self.config.p_a2 {
                // Eq. 18 → Eq. 16: recovery via Eq. 13 (RP1) or Eq. 15 (RP2).
                let c = ctx.rng.index(n);
                let use_rp1 = ctx.rng.coin();
                self.cand.copy_from_slice(&self.pop[i].x);
                for j in 0..d {
                    if !ctx.rng.coin() {
                        continue; // Eqs. 13/15, case τ3 < τ4: keep X_ij
                    }
                    let rp = if use_rp1 { self.rp1[j] } else { self.rp2[j] };
                    let xi = self.pop[i].x[j];
                    let r1 = ctx.rng.uniform();
                    let r2 = ctx.rng.uniform();
                    self.cand[j] =
                        w * xi + r1 * (self.best.x[j] - xi) + r2 * (rp - self.pop[c].x[j]);
                }
                bound(&mut self.cand, b, ctx.rng);
                let e = ctx.evaluate(&mut self.cand)?;
                self.greedy(i, e); // Eq. 20
            } else {
                // Eq. 17: cache search, evaluate both RPs (Eqs. 12, 14).
                let e1 = ctx.evaluate(&mut self.rp1)?;
                let e2 = ctx.evaluate(&mut self.rp2)?;
                let (rp, e) = if e2.better_than(&e1) {
                    (&self.rp2, e2)
                } else {
                    (&self.rp1, e1)
                };
                self.cand.copy_from_slice(rp);
                self.greedy(i, e); // Eq. 20
            }
        }
        Ok(())
    }

    /// Agent `i`'s row of `RL = scale·Levy(N×D)`; `RL[0][0]` is the pass's shared value.
    fn fill_rl_row(&mut self, i: usize, rl00: f64, rng: &mut dyn Random) {
        let start = if i == 0 {
            self.rl_row[0] = rl00;
            1
        } else {
            0
        };
        self.levy.fill(&mut self.rl_row[start..], rng);
    }
}

/// NOA's boundary handling: with probability ½ every out-of-range coordinate is redrawn
/// uniformly in its interval, otherwise all are clipped.
fn bound(x: &mut [f64], b: &Bounds, rng: &mut dyn Random) {
    if rng.coin() {
        for (j, v) in x.iter_mut().enumerate() {
            if *v < b.low()[j] || *v > b.high()[j] || v.is_nan() {
                *v = b.low()[j] + rng.uniform() * b.width(j);
            }
        }
    } else {
        b.clamp(x);
    }
}

impl Optimizer for Noa {
    fn name(&self) -> &str {
        if self.config.inertia.is_some() {
            "manoa-weight"
        } else {
            "noa"
        }
    }

    fn population_size(&self) -> usize {
        self.config.pop_size
    }

    fn init(&mut self, agents: Vec<Agent>, ctx: &mut Context<'_>) -> Result<(), Stop> {
        let d = ctx.dim();
        self.levy = Levy::new(self.config.levy_beta, self.config.levy_scale);
        self.best = agents[best_index(&agents)].clone();
        self.pop = agents;
        self.rl_row = vec![0.0; d];
        self.mean = vec![0.0; d];
        self.cand = vec![0.0; d];
        self.rp1 = vec![0.0; d];
        self.rp2 = vec![0.0; d];
        self.k = self.config.inertia.map_or(0.0, |iw| iw.k0);
        Ok(())
    }

    fn step(&mut self, ctx: &mut Context<'_>) -> Result<(), Stop> {
        let p = ctx.progress();
        let s = p.fraction();
        let t = p.fes_used as f64;
        let l = ctx.rng.uniform() * (1.0 - s); // l decreases linearly
        // Eq. 11 (t counts FEs; 0 at t = 0).
        let alpha = if ctx.rng.coin() {
            if t > 0.0 { s.powf(2.0 / t) } else { 0.0 }
        } else {
            (1.0 - s).powf(2.0 * s)
        };
        let w = match self.config.inertia {
            Some(iw) => iw.next_w(&mut self.k, s, ctx.rng), // Eqs. 23–25
            None => 1.0,
        };
        if ctx.rng.coin() {
            self.foraging_pass(ctx, l, w)
        } else {
            self.cache_pass(ctx, alpha, w)
        }
    }

    fn population(&self) -> &[Agent] {
        &self.pop
    }
}
