//! The crate's error types.

use thiserror::Error;

/// An error raised by a [`crate::Problem`] while evaluating a point (for example a Python
/// callable that raised). It aborts [`crate::minimize()`] cleanly.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("{message}")]
pub struct EvalError {
    /// Human-readable description of what went wrong.
    pub message: String,
}

impl EvalError {
    /// An evaluation error with the given message.
    ///
    /// ```
    /// let e = manoa_optim::EvalError::new("callable raised ValueError");
    /// assert_eq!(e.to_string(), "callable raised ValueError");
    /// ```
    pub fn new(message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
        }
    }
}

/// Every error `manoa-optim` returns. Each variant names the offending item.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum OptimError {
    /// Bounds with no dimension.
    #[error("bounds must have at least one dimension")]
    EmptyBounds,
    /// `low` and `high` have different lengths.
    #[error("bounds length mismatch: {low} lower values, {high} upper values")]
    BoundsLengthMismatch {
        /// Number of lower bounds.
        low: usize,
        /// Number of upper bounds.
        high: usize,
    },
    /// A bound is NaN or infinite.
    #[error("bound of dimension {dim} is not finite: low = {low}, high = {high}")]
    NonFiniteBound {
        /// The dimension (0-based).
        dim: usize,
        /// Its lower bound.
        low: f64,
        /// Its upper bound.
        high: f64,
    },
    /// `low >= high` in some dimension.
    #[error("bound of dimension {dim} is empty: low = {low} is not below high = {high}")]
    EmptyInterval {
        /// The dimension (0-based).
        dim: usize,
        /// Its lower bound.
        low: f64,
        /// Its upper bound.
        high: f64,
    },
    /// A point has the wrong number of coordinates.
    #[error("point {index} has {got} coordinates, the problem has {expected} dimensions")]
    DimensionMismatch {
        /// Which point (for example the index of an initial position).
        index: usize,
        /// Its length.
        got: usize,
        /// The problem's dimension.
        expected: usize,
    },
    /// An initial position contains NaN or infinity.
    #[error("initial position {index} has a non-finite coordinate")]
    NonFinitePosition {
        /// Index of the position.
        index: usize,
    },
    /// Unknown algorithm name in the registry.
    #[error("unknown algorithm {name:?} (known: {known})")]
    UnknownAlgorithm {
        /// The name given.
        name: String,
        /// The registry's algorithms, comma-separated.
        known: String,
    },
    /// Unknown parameter name for an algorithm.
    #[error("algorithm {algorithm:?} has no parameter {name:?} (known: {known})")]
    UnknownParameter {
        /// The algorithm.
        algorithm: String,
        /// The parameter given.
        name: String,
        /// The parameters the algorithm has, comma-separated.
        known: String,
    },
    /// A parameter value outside its documented range.
    #[error("parameter {name:?} = {value} is out of range: {expected}")]
    InvalidParameter {
        /// The parameter.
        name: String,
        /// The value given.
        value: f64,
        /// The allowed range, in words.
        expected: String,
    },
    /// Unknown test-function name.
    #[error(
        "unknown test function {0:?}; names are [shifted_[rotated_]]<base> with base one of sphere, rastrigin, ackley, rosenbrock, bent_cigar, schwefel"
    )]
    UnknownFunction(String),
    /// The termination criterion is unusable.
    #[error("invalid termination: {0}")]
    InvalidTermination(String),
    /// The problem's evaluation failed; the run is aborted.
    #[error("evaluation {fes} failed: {source}")]
    Evaluation {
        /// 1-based index of the failing evaluation.
        fes: u64,
        /// The problem's error.
        source: EvalError,
    },
    /// The initializer failed.
    #[error("initialization failed: {0}")]
    Initialization(String),
}
