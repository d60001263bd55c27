//! The [`Optimizer`] trait (init / step, in the spirit of mealpy's `evolve`) and the
//! [`Context`] through which an algorithm evaluates points and draws random numbers.

use crate::error::EvalError;
use crate::history::Improvement;
use crate::problem::{Agent, Bounds, Evaluation, Problem};
use crate::random::Random;

/// Where a run is: FEs used out of the FE budget. Every schedule of every algorithm (NOA's
/// `t/T`, HHO's `E1`, WOA's `a`, SO's `Temp` and `Q`, the inertia weight) runs on
/// [`Progress::fraction`], i.e. `t` counts FEs as in the NOA reference code, so algorithms
/// are compared fairly at equal FE budgets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Progress {
    /// Evaluations used so far (`t`).
    pub fes_used: u64,
    /// The FE budget (`T`).
    pub fe_budget: u64,
}

impl Progress {
    /// `t / T` in `[0, 1]`.
    ///
    /// ```
    /// let p = manoa_optim::Progress { fes_used: 25, fe_budget: 100 };
    /// assert_eq!(p.fraction(), 0.25);
    /// ```
    pub fn fraction(&self) -> f64 {
        (self.fes_used as f64 / self.fe_budget as f64).clamp(0.0, 1.0)
    }
}

/// Why an evaluation was refused; algorithms propagate it with `?` and stop mid-pass.
#[derive(Debug, Clone, PartialEq)]
pub enum Stop {
    /// The FE budget is used up.
    Budget,
    /// The target cost has been reached.
    Target,
    /// The problem failed on evaluation number `fes` (1-based).
    Failed {
        /// 1-based index of the failing evaluation.
        fes: u64,
        /// The problem's error.
        error: EvalError,
    },
}

/// The algorithm's window on the run: FE-counted evaluation, progress and the random source.
pub struct Context<'a> {
    problem: &'a dyn Problem,
    /// The random source: algorithms draw only from it.
    pub rng: &'a mut dyn Random,
    fes_used: u64,
    fe_budget: u64,
    target: Option<f64>,
    target_reached: bool,
    best: Option<Agent>,
    improvements: Vec<Improvement>,
}

impl<'a> Context<'a> {
    /// A context with a fresh FE counter. Normally built by [`crate::minimize()`]; public so
    /// algorithms can be unit-tested step by step.
    pub fn new(
        problem: &'a dyn Problem,
        rng: &'a mut dyn Random,
        fe_budget: u64,
        target: Option<f64>,
    ) -> Self {
        Self {
            problem,
            rng,
            fes_used: 0,
            fe_budget,
            target,
            target_reached: false,
            best: None,
            improvements: Vec::new(),
        }
    }

    /// The problem's bounds.
    pub fn bounds(&self) -> &'a Bounds {
        self.problem.bounds()
    }

    /// The problem's dimension.
    pub fn dim(&self) -> usize {
        self.problem.bounds().dim()
    }

    /// FEs used and the budget.
    pub fn progress(&self) -> Progress {
        Progress {
            fes_used: self.fes_used,
            fe_budget: self.fe_budget,
        }
    }

    /// Evaluations left in the budget.
    pub fn remaining(&self) -> u64 {
        self.fe_budget - self.fes_used
    }

    /// Repairs `x` in place (the problem's `repair`, by default a clip into the bounds), then
    /// evaluates it, counting one FE. Refused with [`Stop`] when the budget is used up or the
    /// target was reached; a failing problem gives [`Stop::Failed`].
    pub fn evaluate(&mut self, x: &mut [f64]) -> Result<Evaluation, Stop> {
        if self.target_reached {
            return Err(Stop::Target);
        }
        if self.fes_used >= self.fe_budget {
            return Err(Stop::Budget);
        }
        self.problem.repair(x);
        self.fes_used += 1;
        let e = self.problem.try_evaluate(x).map_err(|error| Stop::Failed {
            fes: self.fes_used,
            error,
        })?;
        self.record(x, e);
        Ok(e)
    }

    /// Repairs and evaluates up to `xs.len()` points through the problem's batch evaluation,
    /// never exceeding the budget: returns the evaluations of the first `k` points, `k <=
    /// xs.len()` (fewer when the budget runs out or the target is reached).
    pub fn evaluate_batch(&mut self, xs: &mut [Vec<f64>]) -> Result<Vec<Evaluation>, Stop> {
        if self.target_reached {
            return Err(Stop::Target);
        }
        let k = xs
            .len()
            .min(usize::try_from(self.remaining()).unwrap_or(usize::MAX));
        for x in xs[..k].iter_mut() {
            self.problem.repair(x);
        }
        let evals = self
            .problem
            .try_evaluate_batch(&xs[..k])
            .map_err(|error| Stop::Failed {
                fes: self.fes_used + 1,
                error,
            })?;
        let mut out = Vec::with_capacity(k);
        for (x, e) in xs[..k].iter().zip(evals) {
            self.fes_used += 1;
            self.record(x, e);
            out.push(e);
            if self.target_reached {
                break;
            }
        }
        Ok(out)
    }

    fn record(&mut self, x: &[f64], e: Evaluation) {
        let improved = match &self.best {
            None => !e.is_nan(),
            Some(b) => e.better_than(&b.eval),
        };
        if improved {
            match &mut self.best {
                Some(b) => {
                    b.x.copy_from_slice(x);
                    b.eval = e;
                }
                None => {
                    self.best = Some(Agent {
                        x: x.to_vec(),
                        eval: e,
                    })
                }
            }
            self.improvements.push(Improvement {
                fes: self.fes_used,
                cost: e.cost,
                violation: e.violation,
            });
            if let Some(t) = self.target
                && e.is_feasible()
                && e.cost <= t
            {
                self.target_reached = true;
            }
        }
    }

    /// The best point evaluated so far (over every evaluation, whatever the algorithm kept).
    pub fn best(&self) -> Option<&Agent> {
        self.best.as_ref()
    }

    /// Whether the target cost has been reached.
    pub fn target_reached(&self) -> bool {
        self.target_reached
    }

    pub(crate) fn into_parts(self) -> (u64, Option<Agent>, Vec<Improvement>) {
        (self.fes_used, self.best, self.improvements)
    }
}

/// A population-based optimizer: [`crate::minimize()`] evaluates the initial population, calls
/// `init` once, then `step` (one pass) until a termination criterion is met.
///
/// `step` must evaluate at least one point (else the loop could not end by budget) and must
/// propagate a refused evaluation (`ctx.evaluate(x)?`), which ends the run mid-pass.
/// Implementations keep their state in `self`; `init` resets it, so one value can run
/// several times.
pub trait Optimizer {
    /// Short name, as in the registry (`"noa"`, `"hho"`, …).
    fn name(&self) -> &str;

    /// Number of agents `N`.
    fn population_size(&self) -> usize;

    /// Takes the evaluated initial population (exactly `population_size()` agents).
    fn init(&mut self, agents: Vec<Agent>, ctx: &mut Context<'_>) -> Result<(), Stop>;

    /// One pass (one "iteration" of the reference code).
    fn step(&mut self, ctx: &mut Context<'_>) -> Result<(), Stop>;

    /// The current population (for the diversity measure).
    fn population(&self) -> &[Agent];
}
