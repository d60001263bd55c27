//! Search space ([`Bounds`]), objective values ([`Evaluation`]) with the one feasibility-first
//! comparison every algorithm uses, and the [`Problem`] trait.

use std::cmp::Ordering;

use crate::error::{EvalError, OptimError};

/// Per-dimension box bounds `low[j] < high[j]`, all finite, at least one dimension.
#[derive(Debug, Clone, PartialEq)]
pub struct Bounds {
    low: Vec<f64>,
    high: Vec<f64>,
}

impl Bounds {
    /// Validated bounds.
    ///
    /// ```
    /// use manoa_optim::{Bounds, OptimError};
    /// let b = Bounds::new(vec![0.0, -1.0], vec![1.0, 1.0]).unwrap();
    /// assert_eq!(b.dim(), 2);
    /// assert!(matches!(Bounds::new(vec![0.0], vec![0.0]), Err(OptimError::EmptyInterval { dim: 0, .. })));
    /// ```
    pub fn new(low: Vec<f64>, high: Vec<f64>) -> Result<Self, OptimError> {
        if low.len() != high.len() {
            return Err(OptimError::BoundsLengthMismatch {
                low: low.len(),
                high: high.len(),
            });
        }
        if low.is_empty() {
            return Err(OptimError::EmptyBounds);
        }
        for (dim, (&l, &h)) in low.iter().zip(&high).enumerate() {
            if !l.is_finite() || !h.is_finite() {
                return Err(OptimError::NonFiniteBound {
                    dim,
                    low: l,
                    high: h,
                });
            }
            if l >= h {
                return Err(OptimError::EmptyInterval {
                    dim,
                    low: l,
                    high: h,
                });
            }
        }
        Ok(Self { low, high })
    }

    /// The same interval `[low, high]` in each of `dim` dimensions.
    ///
    /// ```
    /// let b = manoa_optim::Bounds::uniform(3, -100.0, 100.0).unwrap();
    /// assert_eq!(b.high(), &[100.0; 3]);
    /// ```
    pub fn uniform(dim: usize, low: f64, high: f64) -> Result<Self, OptimError> {
        Self::new(vec![low; dim], vec![high; dim])
    }

    /// Number of dimensions.
    pub fn dim(&self) -> usize {
        self.low.len()
    }

    /// Lower bounds.
    pub fn low(&self) -> &[f64] {
        &self.low
    }

    /// Upper bounds.
    pub fn high(&self) -> &[f64] {
        &self.high
    }

    /// Width `high[j] - low[j]` of dimension `j`.
    pub fn width(&self, j: usize) -> f64 {
        self.high[j] - self.low[j]
    }

    /// Clips every coordinate into its interval (NaN becomes the lower bound).
    ///
    /// ```
    /// let b = manoa_optim::Bounds::uniform(2, 0.0, 1.0).unwrap();
    /// let mut x = [2.0, -3.0];
    /// b.clamp(&mut x);
    /// assert_eq!(x, [1.0, 0.0]);
    /// ```
    pub fn clamp(&self, x: &mut [f64]) {
        for ((v, &l), &h) in x.iter_mut().zip(&self.low).zip(&self.high) {
            *v = v.max(l).min(h); // NaN → l (`max` returns the non-NaN operand); branch-free
        }
    }

    /// Whether every coordinate lies within its interval.
    pub fn contains(&self, x: &[f64]) -> bool {
        x.len() == self.dim()
            && x.iter()
                .zip(&self.low)
                .zip(&self.high)
                .all(|((v, l), h)| v >= l && v <= h)
    }
}

/// The value of a point: its cost and its constraint violation (`0.0` means feasible).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// Objective value, to be minimised.
    pub cost: f64,
    /// Total constraint violation, `>= 0`; `0.0` means feasible.
    pub violation: f64,
}

impl Evaluation {
    /// A feasible evaluation with the given cost.
    pub fn feasible(cost: f64) -> Self {
        Self {
            cost,
            violation: 0.0,
        }
    }

    /// The worst possible evaluation (infinite violation); a placeholder, never better than
    /// anything.
    pub fn worst() -> Self {
        Self {
            cost: f64::INFINITY,
            violation: f64::INFINITY,
        }
    }

    /// Whether the point is feasible (violation is exactly 0, or negative).
    pub fn is_feasible(&self) -> bool {
        self.violation <= 0.0
    }

    /// Whether the evaluation contains a NaN (then it ranks below everything else).
    pub fn is_nan(&self) -> bool {
        self.cost.is_nan() || self.violation.is_nan()
    }

    /// `compare(self, other) == Less`: strictly better under the feasibility-first order.
    pub fn better_than(&self, other: &Evaluation) -> bool {
        compare(self, other) == Ordering::Less
    }
}

/// The one feasibility-first total order every algorithm uses (`Less` = better).
///
/// 1. an evaluation containing NaN (cost or violation) is worse than any other;
/// 2. lower violation is better (negative violation counts as 0, i.e. feasible);
/// 3. at equal violation, lower cost is better.
///
/// ```
/// use std::cmp::Ordering;
/// use manoa_optim::{compare, Evaluation};
/// let feasible_but_costly = Evaluation::feasible(1e9);
/// let infeasible_cheap = Evaluation { cost: 0.0, violation: 0.5 };
/// assert_eq!(compare(&feasible_but_costly, &infeasible_cheap), Ordering::Less);
/// let nan = Evaluation::feasible(f64::NAN);
/// assert_eq!(compare(&nan, &Evaluation::worst()), Ordering::Greater);
/// ```
pub fn compare(a: &Evaluation, b: &Evaluation) -> Ordering {
    match (a.is_nan(), b.is_nan()) {
        (true, true) => return Ordering::Equal,
        (true, false) => return Ordering::Greater,
        (false, true) => return Ordering::Less,
        (false, false) => {}
    }
    let va = a.violation.max(0.0);
    let vb = b.violation.max(0.0);
    va.total_cmp(&vb).then_with(|| a.cost.total_cmp(&b.cost))
}

/// A point together with its evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct Agent {
    /// Position.
    pub x: Vec<f64>,
    /// Its evaluation.
    pub eval: Evaluation,
}

/// An optimisation problem: bounds, a pure objective and an optional repair.
///
/// `evaluate` must be pure (never draw random numbers), so results do not depend on the
/// evaluation order or thread count. Fallible objectives (a Python callable that may raise)
/// implement [`Problem::try_evaluate`]; an error aborts [`crate::minimize()`] with
/// [`OptimError::Evaluation`].
///
/// ```
/// use manoa_optim::{Bounds, Evaluation, Problem};
/// struct Parabola(Bounds);
/// impl Problem for Parabola {
///     fn bounds(&self) -> &Bounds { &self.0 }
///     fn evaluate(&self, x: &[f64]) -> Evaluation {
///         Evaluation::feasible(x.iter().map(|v| (v - 1.0).powi(2)).sum())
///     }
/// }
/// let p = Parabola(Bounds::uniform(2, -5.0, 5.0).unwrap());
/// assert_eq!(p.try_evaluate(&[1.0, 1.0]).unwrap().cost, 0.0);
/// ```
pub trait Problem: Sync {
    /// The search space; its length is the problem's dimension.
    fn bounds(&self) -> &Bounds;

    /// Evaluates one point (infallible form).
    fn evaluate(&self, x: &[f64]) -> Evaluation;

    /// Evaluates one point; the default calls [`Problem::evaluate`].
    fn try_evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalError> {
        Ok(self.evaluate(x))
    }

    /// Evaluates several points in order; the default loops over [`Problem::try_evaluate`].
    /// An override may evaluate in parallel but must return the same values.
    fn try_evaluate_batch(&self, xs: &[Vec<f64>]) -> Result<Vec<Evaluation>, EvalError> {
        xs.iter().map(|x| self.try_evaluate(x)).collect()
    }

    /// Makes a point admissible before evaluation (mealpy's `correct_solution`); the default
    /// clips it into the bounds. Called on every point before it is evaluated.
    fn repair(&self, x: &mut [f64]) {
        self.bounds().clamp(x);
    }
}
