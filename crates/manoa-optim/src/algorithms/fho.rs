//! FHO — Fire Hawk Optimizer.
//!
//! **Source.** Azizi, Talatahari, Gandomi, "Fire Hawk Optimizer: a novel metaheuristic
//! algorithm", Artificial Intelligence Review 56 (2023) 287–363, doi
//! 10.1007/s10462-022-10173-w; authors' `FHO.m`. Default N = 30.
//!
//! **Equations** (FHO paper numbering). Sort the population; `HN = randi(⌈N/5⌉)` fire hawks
//! (the best HN), the rest prey (Eqs. 1–3); territories by nearest distance (Eq. 4); fire
//! hawk move `FH_l ← FH_l + (r1·GB − r2·FH_near)` (Eq. 5); prey inside the territory
//! `PR_q + (r3·FH_l − r4·SP_l)` (Eqs. 6–7, `SP_l` the territory's mean prey); prey toward
//! another hawk `PR_q + (r5·FH_alt − r6·SP)` (Eqs. 8–9, `SP` the population mean); keep
//! the best N of all candidates.
//!
//! **Deviations and interpretations.**
//! - The authors' two bugs are fixed: `GB` is the best *position* (the code adds the best
//!   *cost* to every coordinate), and distances are Euclidean (the code uses only the first
//!   coordinate).
//! - `FH_near` and `FH_alt` are uniformly random fire hawks (`randi(HN)`, possibly the hawk
//!   itself), as coded.
//! - Territories as coded: hawk by hawk (best first), hawk `l` takes the `randi(n_left)`
//!   preys nearest to it among those left; preys left over after the last hawk join the last
//!   hawk's territory. Every hawk moves, even one whose territory is empty (the code
//!   drops such hawks), so a pass makes `2N − HN ≥ N` candidates.
//! - The next population is the best N candidates (no elitism beyond that, as coded); the
//!   global best is tracked separately. Ties keep candidate order (stable sort).
//! - `r1..r6` are scalars per candidate (`unifrnd(0,1,1,2)` pairs), as coded; candidates
//!   are clipped to the bounds.

use crate::error::OptimError;
use crate::optimizer::{Context, Optimizer, Stop};
use crate::params;
use crate::problem::{Agent, compare};

/// FHO parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FhoConfig {
    /// Population size (30).
    pub pop_size: usize,
}

impl Default for FhoConfig {
    fn default() -> Self {
        Self { pop_size: 30 }
    }
}

impl FhoConfig {
    /// Sets one named parameter.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), OptimError> {
        match name {
            "pop_size" => self.pop_size = params::count(name, value, 1)?,
            _ => return Err(params::unknown("fho", name, &["pop_size"])),
        }
        Ok(())
    }
}

/// The Fire Hawk Optimizer. The population is kept sorted, best first.
#[derive(Debug, Clone)]
pub struct Fho {
    /// Parameters.
    pub config: FhoConfig,
    pop: Vec<Agent>,
    best: Agent,
    cands: Vec<Agent>,
    territory: Vec<usize>,
    order: Vec<(f64, usize)>,
    sp: Vec<f64>,
    spl: Vec<f64>,
}

impl Fho {
    /// A Fire Hawk Optimizer.
    pub fn new(config: FhoConfig) -> Self {
        Self {
            config,
            pop: Vec::new(),
            best: Agent {
                x: Vec::new(),
                eval: crate::Evaluation::worst(),
            },
            cands: Vec::new(),
            territory: Vec::new(),
            order: Vec::new(),
            sp: Vec::new(),
            spl: Vec::new(),
        }
    }
}

fn sort(pop: &mut [Agent]) {
    pop.sort_by(|a, b| compare(&a.eval, &b.eval));
}

fn dist2(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

impl Optimizer for Fho {
    fn name(&self) -> &str {
        "fho"
    }

    fn population_size(&self) -> usize {
        self.config.pop_size
    }

    fn init(&mut self, mut agents: Vec<Agent>, ctx: &mut Context<'_>) -> Result<(), Stop> {
        sort(&mut agents);
        self.best = agents[0].clone();
        self.pop = agents;
        self.cands.clear();
        self.sp = vec![0.0; ctx.dim()];
        self.spl = vec![0.0; ctx.dim()];
        Ok(())
    }

    fn step(&mut self, ctx: &mut Context<'_>) -> Result<(), Stop> {
        let b = ctx.bounds();
        let (n, d) = (self.pop.len(), b.dim());
        let hn = 1 + ctx.rng.index(n.div_ceil(5)); // HN = randi(⌈N/5⌉)
        crate::algorithms::util::column_mean(&self.pop, &mut self.sp); // SP
        // Territories (Eq. 4): territory[q] = hawk owning prey q (population index hn + q).
        self.territory.clear();
        self.territory.resize(n - hn, usize::MAX);
        let mut left = n - hn;
        for l in 0..hn {
            if left == 0 {
                break;
            }
            self.order.clear();
            for q in 0..n - hn {
                if self.territory[q] == usize::MAX {
                    self.order
                        .push((dist2(&self.pop[l].x, &self.pop[hn + q].x), q));
                }
            }
            self.order
                .sort_by(|a, c| a.0.total_cmp(&c.0).then(a.1.cmp(&c.1)));
            let take = if l + 1 == hn {
                left
            } else {
                1 + ctx.rng.index(left)
            };
            for &(_, q) in &self.order[..take] {
                self.territory[q] = l;
            }
            left -= take;
        }
        // Candidates.
        let mut used = 0;
        let mut next = |cands: &mut Vec<Agent>| -> usize {
            if used == cands.len() {
                cands.push(Agent {
                    x: vec![0.0; d],
                    eval: crate::Evaluation::worst(),
                });
            }
            used += 1;
            used - 1
        };
        for l in 0..hn {
            // Eq. 5: FH_l ← FH_l + (r1·GB − r2·FH_near), GB = best position.
            let near = ctx.rng.index(hn);
            let (r1, r2) = (ctx.rng.uniform(), ctx.rng.uniform());
            let k = next(&mut self.cands);
            for j in 0..d {
                self.cands[k].x[j] =
                    self.pop[l].x[j] + (r1 * self.best.x[j] - r2 * self.pop[near].x[j]);
            }
            // SP_l: mean of the territory's preys.
            self.spl.fill(0.0);
            let mut count: f64 = 0.0;
            for q in 0..n - hn {
                if self.territory[q] == l {
                    count += 1.0;
                    for j in 0..d {
                        self.spl[j] += self.pop[hn + q].x[j];
                    }
                }
            }
            for v in self.spl.iter_mut() {
                *v /= count.max(1.0);
            }
            for q in 0..n - hn {
                if self.territory[q] != l {
                    continue;
                }
                let pr = hn + q;
                // Eq. 6–7: inside the territory.
                let (r3, r4) = (ctx.rng.uniform(), ctx.rng.uniform());
                let k = next(&mut self.cands);
                for j in 0..d {
                    self.cands[k].x[j] =
                        self.pop[pr].x[j] + (r3 * self.pop[l].x[j] - r4 * self.spl[j]);
                }
                // Eq. 8–9: toward another fire hawk.
                let (r5, r6) = (ctx.rng.uniform(), ctx.rng.uniform());
                let alt = ctx.rng.index(hn);
                let k = next(&mut self.cands);
                for j in 0..d {
                    self.cands[k].x[j] =
                        self.pop[pr].x[j] + (r5 * self.pop[alt].x[j] - r6 * self.sp[j]);
                }
            }
        }
        // Evaluate all candidates, then keep the best N.
        for c in self.cands[..used].iter_mut() {
            b.clamp(&mut c.x);
            c.eval = ctx.evaluate(&mut c.x)?;
            if c.eval.better_than(&self.best.eval) {
                self.best.x.copy_from_slice(&c.x);
                self.best.eval = c.eval;
            }
        }
        sort(&mut self.cands[..used]);
        for (p, c) in self.pop.iter_mut().zip(&self.cands[..used]) {
            p.x.copy_from_slice(&c.x);
            p.eval = c.eval;
        }
        Ok(())
    }

    fn population(&self) -> &[Agent] {
        &self.pop
    }
}
