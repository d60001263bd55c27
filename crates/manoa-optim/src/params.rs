//! Validation of named f64 parameters (used by the registry and by each config's `set`).

use crate::error::OptimError;

fn invalid(name: &str, value: f64, expected: String) -> OptimError {
    OptimError::InvalidParameter {
        name: name.to_string(),
        value,
        expected,
    }
}

/// `value` in the closed interval `[lo, hi]`.
pub(crate) fn in_range(name: &str, value: f64, lo: f64, hi: f64) -> Result<f64, OptimError> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(value)
    } else {
        Err(invalid(name, value, format!("a number in [{lo}, {hi}]")))
    }
}

/// A probability in `[0, 1]`.
pub(crate) fn probability(name: &str, value: f64) -> Result<f64, OptimError> {
    in_range(name, value, 0.0, 1.0)
}

/// A whole number `>= min` (given as f64, as Python passes it).
pub(crate) fn count(name: &str, value: f64, min: usize) -> Result<usize, OptimError> {
    if value.is_finite() && value.fract() == 0.0 && value >= min as f64 && value <= 1e9 {
        Ok(value as usize)
    } else {
        Err(invalid(name, value, format!("a whole number >= {min}")))
    }
}

/// The error for a parameter name the algorithm does not have.
pub(crate) fn unknown(algorithm: &str, name: &str, known: &[&str]) -> OptimError {
    OptimError::UnknownParameter {
        algorithm: algorithm.to_string(),
        name: name.to_string(),
        known: known.join(", "),
    }
}
