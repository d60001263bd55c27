//! Continuous optimizers with no robotics in them.
//!
//! `Problem`, `Optimizer`, `minimize`, termination by function-evaluation (FE) budget and
//! convergence history; NOA (with the chaotic inertia weight MANOA uses), HHO, WOABAT, FHO
//! and SO; shifted and rotated test functions. Randomness comes only from an explicit,
//! seeded [`Rng`].
#![deny(missing_docs)]

pub mod rng;

pub use rng::{Rng, derive_seed, rng_from_seed};
