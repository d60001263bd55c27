//! Optimizers by name, with named f64 parameters (the Python layer's `**params`).
//!
//! | name | optimizer |
//! |---|---|
//! | `noa` | NOA, reference-code defaults ([`NoaConfig::reference`]) |
//! | `noa-seed` | NOA with the seed paper's P_a2 = 0.4 ([`NoaConfig::seed_paper`]) |
//! | `manoa-weight` | NOA + chaotic inertia weight ([`NoaConfig::manoa_weight`]) |
//! | `random` | random search (baseline) |

use std::collections::BTreeMap;

use crate::algorithms::noa::{Noa, NoaConfig};
use crate::algorithms::random_search::RandomSearch;
use crate::error::OptimError;
use crate::optimizer::Optimizer;

/// Registry names.
pub const ALGORITHMS: &[&str] = &["noa", "noa-seed", "manoa-weight", "random"];

/// A boxed optimizer that can move between threads.
pub type BoxedOptimizer = Box<dyn Optimizer + Send>;

/// The optimizer called `name`, with its defaults overridden by `params`. An unknown name
/// or parameter, or an out-of-range value, is an error naming it.
///
/// ```
/// use std::collections::BTreeMap;
/// use manoa_optim::{registry, OptimError};
/// let params = BTreeMap::from([("pop_size".to_string(), 30.0)]);
/// assert_eq!(registry::optimizer("noa", &params).unwrap().population_size(), 30);
/// let bad = BTreeMap::from([("p_a2".to_string(), 2.0)]);
/// assert!(matches!(registry::optimizer("noa", &bad), Err(OptimError::InvalidParameter { .. })));
/// assert!(matches!(registry::optimizer("pso", &params), Err(OptimError::UnknownAlgorithm(_))));
/// ```
pub fn optimizer(name: &str, params: &BTreeMap<String, f64>) -> Result<BoxedOptimizer, OptimError> {
    fn noa(mut c: NoaConfig, params: &BTreeMap<String, f64>) -> Result<BoxedOptimizer, OptimError> {
        for (k, v) in params {
            c.set(k, *v)?;
        }
        Ok(Box::new(Noa::new(c)))
    }
    match name {
        "noa" => noa(NoaConfig::reference(), params),
        "noa-seed" => noa(NoaConfig::seed_paper(), params),
        "manoa-weight" => noa(NoaConfig::manoa_weight(), params),
        "random" => {
            let mut r = RandomSearch::new(30);
            for (k, v) in params {
                r.set(k, *v)?;
            }
            Ok(Box::new(r))
        }
        _ => Err(OptimError::UnknownAlgorithm(name.to_string())),
    }
}
