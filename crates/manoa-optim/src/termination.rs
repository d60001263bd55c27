//! When a run stops: an FE budget (always), optionally also a maximum number of passes and
//! a target cost, combined with "any".

use crate::error::OptimError;

/// Termination criteria, combined with "any": the run stops at the first one met.
///
/// The FE budget is mandatory: it is also the `T` of every schedule (see
/// [`crate::Progress`]), so that algorithms are compared at equal FE budgets. It counts every
/// evaluation, the initial population included, and is never exceeded.
///
/// ```
/// let t = manoa_optim::Termination::evaluations(15_000).with_target_cost(1e-8);
/// assert_eq!(t.max_evaluations, 15_000);
/// assert!(t.validate().is_ok());
/// assert!(manoa_optim::Termination::evaluations(0).validate().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Termination {
    /// FE budget: the run never evaluates more points than this.
    pub max_evaluations: u64,
    /// Stop after this many passes (calls of `step`), if set.
    pub max_iterations: Option<u64>,
    /// Stop as soon as a feasible point with cost `<= target_cost` is found, if set.
    pub target_cost: Option<f64>,
}

impl Termination {
    /// Stop after `n` function evaluations.
    pub fn evaluations(n: u64) -> Self {
        Self {
            max_evaluations: n,
            max_iterations: None,
            target_cost: None,
        }
    }

    /// Also stop after `k` passes.
    pub fn with_max_iterations(mut self, k: u64) -> Self {
        self.max_iterations = Some(k);
        self
    }

    /// Also stop when a feasible cost `<= target` is reached.
    pub fn with_target_cost(mut self, target: f64) -> Self {
        self.target_cost = Some(target);
        self
    }

    /// Checks the criteria: a budget of at least one FE and a non-NaN target.
    pub fn validate(&self) -> Result<(), OptimError> {
        if self.max_evaluations == 0 {
            return Err(OptimError::InvalidTermination(
                "max_evaluations must be at least 1".into(),
            ));
        }
        if let Some(t) = self.target_cost
            && t.is_nan()
        {
            return Err(OptimError::InvalidTermination("target_cost is NaN".into()));
        }
        Ok(())
    }
}

/// Why a run stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    /// The FE budget was used up (then `nfev == max_evaluations`).
    Budget,
    /// The maximum number of passes was reached.
    MaxIterations,
    /// The target cost was reached.
    Target,
}
