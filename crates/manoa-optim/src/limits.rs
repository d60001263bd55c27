//! Size limits on what a caller can ask an optimizer run for: the dimension, the population and
//! the FE budget. [`check_run`] is called by [`crate::minimize()`] before anything is allocated
//! and [`crate::functions::TestFunction::new`] checks the dimension before it builds a
//! rotation, so no request aborts the process or runs for hours; each refusal is an
//! [`OptimError::InvalidParameter`] naming the parameter and the limit.
//!
//! The limits are derived from memory and time on a laptop-class machine (a few GB, one core)
//! and sit far above the paper's experiments (D = 30, 30 agents, 15 000 FEs) and the CEC
//! benchmarks' (D ≤ 100, 10⁴ · D FEs).

use crate::error::OptimError;

/// Largest dimension: 10⁵. The bounds, the shift and every agent hold `dim` `f64`s.
pub const MAX_DIM: usize = 100_000;

/// Largest dimension of a **rotated** test function: 1000. The rotation is a dense `dim × dim`
/// matrix (1000² × 8 B = 8 MB, twice while it is built; at the 200 000 dimensions once asked
/// for it would be 320 GB) made by Gram–Schmidt in `O(dim³)` ≈ 10⁹ operations (about a
/// second), and every evaluation costs `dim²` (10⁶).
pub const MAX_ROTATED_DIM: usize = 1_000;

/// Largest population: 10⁵ agents.
pub const MAX_POPULATION: usize = 100_000;

/// Largest population × dimension: 10⁷ coordinates. The optimizers keep a few copies of the
/// population (positions, trial positions, memories: up to about 5), so 10⁷ coordinates
/// take up to about 400 MB.
pub const MAX_POPULATION_COORDS: usize = 10_000_000;

/// Largest FE budget: 10⁹ evaluations.
pub const MAX_EVALUATIONS: u64 = 1_000_000_000;

/// Largest FE budget × dimension: 10¹⁰ coordinate updates. Each evaluation moves and
/// evaluates `dim` coordinates (the optimizer's update plus the function, a few ns each), so a
/// run at the limit takes about a minute, longer on a costly objective.
pub const MAX_EVALUATION_COORDS: f64 = 1e10;

fn too_large(name: &str, value: f64, expected: String) -> OptimError {
    OptimError::InvalidParameter {
        name: name.to_string(),
        value,
        expected,
    }
}

/// Checks a dimension against [`MAX_DIM`] (and [`MAX_ROTATED_DIM`] when `rotated`).
///
/// ```
/// use manoa_optim::limits::check_dim;
/// assert!(check_dim(30, true).is_ok());
/// let e = check_dim(200_000, true).unwrap_err().to_string();
/// assert!(e.starts_with("parameter \"dim\" = 200000 is out of range"), "{e}");
/// ```
pub fn check_dim(dim: usize, rotated: bool) -> Result<(), OptimError> {
    if rotated && dim > MAX_ROTATED_DIM {
        return Err(too_large(
            "dim",
            dim as f64,
            format!(
                "at most the limit of {MAX_ROTATED_DIM} dimensions for a rotated function \
                 (its rotation is a dense dim × dim matrix)"
            ),
        ));
    }
    if dim > MAX_DIM {
        return Err(too_large(
            "dim",
            dim as f64,
            format!("at most the limit of {MAX_DIM} dimensions"),
        ));
    }
    Ok(())
}

/// Checks a run's dimension, population and FE budget against the limits of this module.
///
/// ```
/// use manoa_optim::limits::check_run;
/// assert!(check_run(30, 30, 15_000).is_ok());
/// let e = check_run(30, 1_000_000_000, 15_000).unwrap_err().to_string();
/// assert!(e.contains("\"population\" = 1000000000"), "{e}");
/// ```
pub fn check_run(dim: usize, population: usize, max_evaluations: u64) -> Result<(), OptimError> {
    check_dim(dim, false)?;
    if population > MAX_POPULATION {
        return Err(too_large(
            "population",
            population as f64,
            format!("at most the limit of {MAX_POPULATION} agents"),
        ));
    }
    if population.saturating_mul(dim) > MAX_POPULATION_COORDS {
        return Err(too_large(
            "population",
            population as f64,
            format!(
                "population × dim = {} × {dim} is above the limit of {MAX_POPULATION_COORDS} coordinates",
                population
            ),
        ));
    }
    if max_evaluations > MAX_EVALUATIONS {
        return Err(too_large(
            "fe_budget",
            max_evaluations as f64,
            format!("at most the limit of {MAX_EVALUATIONS} evaluations"),
        ));
    }
    if max_evaluations as f64 * dim as f64 > MAX_EVALUATION_COORDS {
        return Err(too_large(
            "fe_budget",
            max_evaluations as f64,
            format!(
                "fe_budget × dim = {max_evaluations} × {dim} is above the limit of {MAX_EVALUATION_COORDS:.0e} coordinate updates"
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Termination, UniformInit, functions, minimize, registry};

    #[test]
    fn runs_and_functions_are_refused_before_they_allocate() {
        let t0 = std::time::Instant::now();
        let e = functions::by_name("rotated_rastrigin", 200_000, 0).unwrap_err();
        assert!(e.to_string().contains("limit of 1000 dimensions"), "{e}");
        let f = functions::by_name("sphere", 2, 0).unwrap();
        let params = std::collections::BTreeMap::from([("pop_size".to_string(), 1e9)]);
        let mut opt = registry::optimizer("noa", &params).unwrap();
        let term = Termination::evaluations(1_000_000_000);
        let e = minimize(&f, &mut *opt, &UniformInit, &term, 0).unwrap_err();
        assert!(e.to_string().contains("\"population\" = 1000000000"), "{e}");
        let mut opt = registry::optimizer("noa", &Default::default()).unwrap();
        let term = Termination::evaluations(MAX_EVALUATIONS + 1);
        let e = minimize(&f, &mut *opt, &UniformInit, &term, 0).unwrap_err();
        assert!(e.to_string().contains("\"fe_budget\""), "{e}");
        assert!(t0.elapsed() < std::time::Duration::from_secs(2));
    }

    #[test]
    fn each_limit_is_refused_with_its_name() {
        assert!(check_run(MAX_DIM, 2, 1000).is_ok());
        assert!(check_dim(MAX_ROTATED_DIM, true).is_ok());
        for (r, name) in [
            (check_run(MAX_DIM + 1, 2, 10), "dim"),
            (check_dim(MAX_ROTATED_DIM + 1, true), "dim"),
            (check_run(10, MAX_POPULATION + 1, 10), "population"),
            (check_run(10_000, 10_000, 10), "population"),
            (check_run(10, 30, MAX_EVALUATIONS + 1), "fe_budget"),
            (check_run(100_000, 30, 1_000_000), "fe_budget"),
        ] {
            match r {
                Err(OptimError::InvalidParameter { name: n, .. }) => assert_eq!(n, name),
                other => panic!("{other:?}"),
            }
        }
    }
}
