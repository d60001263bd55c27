//! Optimizers by name, with named f64 parameters (the Python layer's `**params`).
//!
//! | name | optimizer |
//! |---|---|
//! | `noa` | NOA, reference-code defaults ([`NoaConfig::reference`]) |
//! | `noa-seed` | NOA with the seed paper's P_a2 = 0.4 ([`NoaConfig::seed_paper`]) |
//! | `manoa-weight` | NOA + chaotic inertia weight ([`NoaConfig::manoa_weight`]) |
//! | `hho` | Harris hawks optimization ([`HhoConfig::original`]) |
//! | `woabat` | WOA–BAT hybrid, our reading ([`WoaBatConfig::original`]) |
//! | `fho` | Fire hawk optimizer without the authors' two bugs ([`FhoConfig`]) |
//! | `so` | Snake optimizer ([`SoConfig::original`]) |
//! | `random` | random search (baseline) |
//!
//! Every optimizer accepts `pop_size`; the other names are the fields of its config.

use std::collections::BTreeMap;

use crate::algorithms::fho::{Fho, FhoConfig};
use crate::algorithms::hho::{Hho, HhoConfig};
use crate::algorithms::noa::{Noa, NoaConfig};
use crate::algorithms::random_search::RandomSearch;
use crate::algorithms::so::{So, SoConfig};
use crate::algorithms::woabat::{WoaBat, WoaBatConfig};
use crate::error::OptimError;
use crate::optimizer::Optimizer;

/// Registry names.
pub const ALGORITHMS: &[&str] = &[
    "noa",
    "noa-seed",
    "manoa-weight",
    "hho",
    "woabat",
    "fho",
    "so",
    "random",
];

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
/// assert!(matches!(registry::optimizer("pso", &params), Err(OptimError::UnknownAlgorithm { .. })));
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
        "hho" => {
            let mut c = HhoConfig::original();
            for (k, v) in params {
                c.set(k, *v)?;
            }
            Ok(Box::new(Hho::new(c)))
        }
        "woabat" => {
            let mut c = WoaBatConfig::original();
            for (k, v) in params {
                c.set(k, *v)?;
            }
            Ok(Box::new(WoaBat::new(c)))
        }
        "fho" => {
            let mut c = FhoConfig::default();
            for (k, v) in params {
                c.set(k, *v)?;
            }
            Ok(Box::new(Fho::new(c)))
        }
        "so" => {
            let mut c = SoConfig::original();
            for (k, v) in params {
                c.set(k, *v)?;
            }
            Ok(Box::new(So::new(c)))
        }
        "random" => {
            let mut r = RandomSearch::new(30);
            for (k, v) in params {
                r.set(k, *v)?;
            }
            Ok(Box::new(r))
        }
        _ => Err(OptimError::UnknownAlgorithm {
            name: name.to_string(),
            known: ALGORITHMS.join(", "),
        }),
    }
}
