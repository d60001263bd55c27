//! [`minimize`]: the loop every algorithm shares, and its result [`Run`].

use crate::error::OptimError;
use crate::history::{History, PassRecord, diversity};
use crate::init::{Initializer, UniformInit};
use crate::optimizer::{Context, Optimizer, Stop};
use crate::problem::{Agent, Evaluation, Problem};
use crate::random::Random;
use crate::rng::rng_from_seed;
use crate::termination::{StopReason, Termination};

/// The outcome of one run.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// Registry name of the algorithm.
    pub algorithm: String,
    /// The seed, when the run was started from one.
    pub seed: Option<u64>,
    /// Best point found (over all evaluations).
    pub best_x: Vec<f64>,
    /// Its evaluation.
    pub best: Evaluation,
    /// Evaluations used (`<= termination.max_evaluations`, always).
    pub nfev: u64,
    /// Completed passes (calls of `step` that returned normally, plus a final partial pass
    /// if the run stopped mid-pass).
    pub iterations: u64,
    /// Why the run stopped.
    pub stop: StopReason,
    /// Convergence history.
    pub history: History,
}

/// Runs `optimizer` on `problem` from `seed` (a fresh [`crate::Rng`]).
///
/// The initial population (from `initializer`, completed with uniform draws when it returns
/// fewer positions) is evaluated first and counts toward the FE budget. Evaluation errors
/// abort the run with [`OptimError::Evaluation`]. The same seed gives a bit-identical `Run`.
///
/// ```
/// use manoa_optim::{functions, minimize, registry, Termination, UniformInit};
/// let problem = functions::by_name("shifted_sphere", 5, 1).unwrap();
/// let mut noa = registry::optimizer("noa", &Default::default()).unwrap();
/// let run = minimize(&problem, &mut *noa, &UniformInit, &Termination::evaluations(2_000), 7).unwrap();
/// assert_eq!(run.nfev, 2_000);
/// assert!(run.best.cost < 100.0);
/// ```
pub fn minimize(
    problem: &dyn Problem,
    optimizer: &mut dyn Optimizer,
    initializer: &dyn Initializer,
    termination: &Termination,
    seed: u64,
) -> Result<Run, OptimError> {
    let mut rng = rng_from_seed(seed);
    let mut run = minimize_with(problem, optimizer, initializer, termination, &mut rng)?;
    run.seed = Some(seed);
    Ok(run)
}

/// [`minimize`] with a caller-owned random source (for example a [`crate::Scripted`]
/// stream); `Run::seed` is `None`.
pub fn minimize_with(
    problem: &dyn Problem,
    optimizer: &mut dyn Optimizer,
    initializer: &dyn Initializer,
    termination: &Termination,
    rng: &mut dyn Random,
) -> Result<Run, OptimError> {
    termination.validate()?;
    let bounds = problem.bounds();
    let n = optimizer.population_size();
    crate::limits::check_run(bounds.dim(), n, termination.max_evaluations)?;
    let mut xs = initializer.positions(bounds, n, rng)?;
    xs.truncate(n);
    for (index, x) in xs.iter().enumerate() {
        if x.len() != bounds.dim() {
            return Err(OptimError::DimensionMismatch {
                index,
                got: x.len(),
                expected: bounds.dim(),
            });
        }
        if x.iter().any(|v| !v.is_finite()) {
            return Err(OptimError::NonFinitePosition { index });
        }
    }
    while xs.len() < n {
        xs.push(UniformInit::draw(bounds, rng));
    }

    let mut ctx = Context::new(
        problem,
        rng,
        termination.max_evaluations,
        termination.target_cost,
    );
    let mut passes = Vec::new();
    let mut iterations = 0u64;
    let outcome = (|| -> Result<StopReason, Stop> {
        let evals = ctx.evaluate_batch(&mut xs)?;
        let complete = evals.len() == xs.len();
        let agents: Vec<Agent> = xs
            .into_iter()
            .zip(evals)
            .map(|(x, eval)| Agent { x, eval })
            .collect();
        if !complete {
            return Err(if ctx.target_reached() {
                Stop::Target
            } else {
                Stop::Budget
            });
        }
        optimizer.init(agents, &mut ctx)?;
        passes.push(pass_record(&ctx, optimizer, 0));
        loop {
            if ctx.target_reached() {
                return Ok(StopReason::Target);
            }
            if ctx.remaining() == 0 {
                return Ok(StopReason::Budget);
            }
            if termination.max_iterations.is_some_and(|k| iterations >= k) {
                return Ok(StopReason::MaxIterations);
            }
            let before = ctx.progress().fes_used;
            let result = optimizer.step(&mut ctx);
            iterations += 1;
            if ctx.progress().fes_used > before {
                passes.push(pass_record(&ctx, optimizer, iterations));
            }
            result?;
            debug_assert!(
                ctx.progress().fes_used > before,
                "{} made a pass without evaluating",
                optimizer.name()
            );
        }
    })();
    let stop = match outcome {
        Ok(reason) => reason,
        Err(Stop::Budget) => StopReason::Budget,
        Err(Stop::Target) => StopReason::Target,
        Err(Stop::Failed { fes, error }) => {
            return Err(OptimError::Evaluation { fes, source: error });
        }
    };
    let (nfev, best, improvements) = ctx.into_parts();
    let (best_x, best) = match best {
        Some(a) => (a.x, a.eval),
        // Every evaluation returned NaN: report the NaN, never a fake value.
        None => (vec![f64::NAN; bounds.dim()], Evaluation::feasible(f64::NAN)),
    };
    Ok(Run {
        algorithm: optimizer.name().to_string(),
        seed: None,
        best_x,
        best,
        nfev,
        iterations,
        stop,
        history: History {
            improvements,
            passes,
        },
    })
}

fn pass_record(ctx: &Context<'_>, optimizer: &dyn Optimizer, iteration: u64) -> PassRecord {
    let best = ctx
        .best()
        .map_or(Evaluation::feasible(f64::NAN), |a| a.eval);
    PassRecord {
        iteration,
        fes: ctx.progress().fes_used,
        best_cost: best.cost,
        best_violation: best.violation,
        diversity: diversity(optimizer.population(), ctx.bounds()),
    }
}
