//! Continuous optimizers with no robotics in them.
//!
//! `Problem`, `Optimizer`, `minimize`, termination by function-evaluation (FE) budget and
//! convergence history; NOA (with the chaotic inertia weight MANOA uses), HHO, WOABAT, FHO
//! and SO; shifted and rotated test functions. Randomness comes only from an explicit,
//! seeded [`Rng`], drawn through the [`Random`] trait.
//!
//! ```
//! use manoa_optim::{functions, minimize, registry, Termination, UniformInit};
//! let f = functions::by_name("shifted_rastrigin", 10, 0).unwrap();
//! let mut opt = registry::optimizer("noa", &Default::default()).unwrap();
//! let run = minimize(&f, &mut *opt, &UniformInit, &Termination::evaluations(3_000), 1).unwrap();
//! assert!(run.nfev <= 3_000 && run.best.cost.is_finite());
//! ```
#![deny(missing_docs)]

pub mod algorithms;
pub mod error;
pub mod functions;
pub mod history;
pub mod init;
pub mod limits;
pub mod minimize;
pub mod optimizer;
mod params;
pub mod problem;
pub mod random;
pub mod registry;
pub mod rng;
mod scratch;
pub mod strategies;
pub mod termination;

pub use error::{EvalError, OptimError};
pub use history::{History, Improvement, PassRecord, diversity};
pub use init::{ExplicitInit, Initializer, UniformInit};
pub use minimize::{Run, minimize, minimize_with};
pub use optimizer::{Context, Optimizer, Progress, Stop};
pub use problem::{Agent, Bounds, Evaluation, Problem, compare};
pub use random::{Random, Scripted};
pub use rng::{Rng, derive_seed, rng_from_seed};
pub use termination::{StopReason, Termination};
